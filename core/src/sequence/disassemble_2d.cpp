// Complete disassembly of 2D assemblies (query disassemble): sequence/disassembler.hpp on the 2D
// scene.
#include <algorithm>
#include <string>
#include <vector>

#include "oneshot/scene_2d.hpp"
#include "sequence/disassembler.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

// The scene of a group of parts of `root` (original indices), each translated by pos[p]:
// pieces moved exactly, pair spaces rebuilt. Fixed: the user's fixed parts of the group, else
// its first part (only relative motion matters).
Scene2 group_scene_2d(const Scene2& root, const std::vector<char>& user_fixed,
                      const std::vector<int>& parts, const std::vector<QVector>& pos,
                      const QueryOptions& opt) {
  Scene2 sc;
  sc.k = static_cast<int>(parts.size());
  sc.tolerance = root.tolerance;
  for (std::size_t a = 0; a < parts.size(); ++a) {
    for (std::size_t b = a + 1; b < parts.size(); ++b) {
      // Groups list their parts in root order.
      const int i = std::min(parts[a], parts[b]), j = std::max(parts[a], parts[b]);
      if (!root.pair_tolerance.empty()) sc.pair_tolerance.push_back(root.tolerance_of(i, j));
      if (!root.pair_clearance.empty()) sc.pair_clearance.push_back(root.clearance_of(i, j));
    }
  }
  for (int p : parts) {
    sc.fixed.push_back(user_fixed[p]);
    std::vector<ConvexPolygon2> moved = root.pieces[p];
    for (ConvexPolygon2& piece : moved) {
      for (QPoint2& v : piece.vertices) v = {v.x + pos[p][0], v.y + pos[p][1]};
    }
    sc.pieces.push_back(std::move(moved));
  }
  add_pair_spaces_2d(sc, build_tick(opt));
  for (const PairSpace2& pr : sc.pairs) {
    if (pr.overlapping)
      throw InternalError("disassemble: a verified plan left two parts overlapping");
  }
  return sc;
}

struct Geo2 {
  static constexpr int kDim = 2;
  using Scene = Scene2;
  static Scene2 group_scene(const Scene2& root, const std::vector<char>& user_fixed,
                            const std::vector<int>& parts, const std::vector<QVector>& pos,
                            const QueryOptions& opt) {
    return group_scene_2d(root, user_fixed, parts, pos, opt);
  }
  static QueryResult sequence(const Assembly& a, const Scene2& sc, const QueryOptions& o) {
    return sequence_2d(a, sc, o);
  }
  static std::string verify(const Scene2& sc, const QueryResult& r) {
    return verify_plan_2d(sc, r);
  }
};

}  // namespace

QueryResult disassemble_2d(const Assembly& assembly, const Scene2& scene,
                           const QueryOptions& options) {
  return disassemble<Geo2>(assembly, scene, options);
}

}  // namespace tsep::detail
