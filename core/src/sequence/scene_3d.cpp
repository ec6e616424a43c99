// The 3D scene: pieces, pair spaces, composite rows, and the helpers of 3D plans.
#include "sequence/scene_3d.hpp"

#include "plan/motion.hpp"

#include <algorithm>
#include <stdexcept>

#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

Q dot3(const QPoint3& a, const QPoint3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
QPoint3 sub3(const QPoint3& a, const QPoint3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
bool is_zero3(const QPoint3& a) { return sgn(a.x) == 0 && sgn(a.y) == 0 && sgn(a.z) == 0; }

}  // namespace

ExactCellRow pair_row_3d(int i, int j, const QPoint3& n, const Q& b, RowType t) {
  ExactCellRow r;
  r.type = t;
  r.b = b;
  const Q* c[3] = {&n.x, &n.y, &n.z};
  for (int a = 0; a < 3; ++a) {
    if (sgn(*c[a]) == 0) continue;
    r.entries.emplace_back(3 * i + a, *c[a]);
    r.entries.emplace_back(3 * j + a, -*c[a]);
  }
  return r;
}

double apart_scale_3d(const Scene3& sc, const std::vector<QPoint3>& start,
                      const std::vector<QPoint3>& vel) {
  return apart_scale(sc.pairs, start, vel);
}

std::vector<std::vector<int>> groups_by_velocity_3d(const std::vector<QPoint3>& vel) {
  return groups_of_equal_velocity(vel);
}

void add_pair_spaces_3d(Scene3& sc) {
  sc.pairs.clear();
  if (std::none_of(sc.fixed.begin(), sc.fixed.end(), [](char f) { return f != 0; }) && sc.k > 0) {
    sc.fixed[0] = 1;
  }
  for (int i = 0; i < sc.k; ++i) {
    for (int j = i + 1; j < sc.k; ++j) {
      sc.pairs.push_back(build_pair_space_3d(i, j, sc.pieces[i], sc.pieces[j]));
    }
  }
}

Scene3 build_scene_3d(const Assembly& a, const QueryOptions& opt) {
  const double tol = opt.tolerance >= 0.0 ? opt.tolerance : a.tolerance;
  Scene3 sc;
  sc.k = static_cast<int>(a.parts.size());
  sc.fixed.assign(sc.k, 0);
  for (int i = 0; i < sc.k; ++i) sc.fixed[i] = a.parts[i].fixed;
  for (int i : opt.extra_fixed) {
    if (i < 0 || i >= sc.k) throw std::invalid_argument("fixed part out of range");
    sc.fixed[i] = 1;
  }
  for (const Part& p : a.parts) sc.pieces.push_back(convex_pieces_3d(p));
  add_pair_spaces_3d(sc);
  for (int p = 0; p < sc.k; ++p) {
    sc.root.push_back(p);
    sc.offset.push_back({Q(0), Q(0), Q(0)});
  }
  sc.cache = std::make_shared<FloorgraphCache>();
  sc.cache->k = sc.k;
  sc.cache->pairs.resize(sc.pairs.size());
  // Overlaps beyond the tolerance are bad input whatever is asked; within it, the queries
  // cannot run yet.
  throw_if_overlapping_3d(a, sc.pairs, tol);
  if (tol > 0.0) {
    throw UnsupportedError(
        "a contact tolerance is not available with 3D assemblies yet (the file or --tolerance "
        "gives " +
        std::to_string(tol) + "); 3D parts may touch exactly without one");
  }
  return sc;
}

Floorgraph3 scene_floorgraph_3d(const Scene3& sc, int i, int j) {
  const int ri = sc.root[i], rj = sc.root[j];
  if (ri >= rj) throw InternalError("scene_floorgraph_3d: group parts out of root order");
  const int rk = sc.cache->k;
  const int index = ri * rk - ri * (ri + 1) / 2 + (rj - ri - 1);
  std::optional<Floorgraph3>& cached = sc.cache->pairs[index];
  const QPoint3 d = sub3(sc.offset[i], sc.offset[j]);
  if (!cached) {
    // Built from this scene's pair, moved back to the root's placement.
    PairSpace3 at_root = sc.pair(i, j);
    for (ObstaclePiece3& piece : at_root.obstacle) {
      for (QPoint3& v : piece.vertices) v = {v.x + d.x, v.y + d.y, v.z + d.z};
      for (std::size_t f = 0; f < piece.normals.size(); ++f) {
        piece.offsets[f] += dot3(piece.normals[f], d);
      }
    }
    cached = build_floorgraph_3d(at_root);
  }
  if (is_zero3(d)) return *cached;
  // Root relative position X = x + d: a row n . X >= c is n . x >= c - n . d.
  Floorgraph3 g = *cached;
  for (FloorCell3& cell : g.cells) {
    for (auto& r : cell.ge) r.c -= dot3(r.n, d);
    for (auto& r : cell.eq) r.c -= dot3(r.n, d);
  }
  return g;
}

}  // namespace tsep::detail
