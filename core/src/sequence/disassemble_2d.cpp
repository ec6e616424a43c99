// Complete disassembly of 2D assemblies (query disassemble): the sequence query, then the same
// recursively on every group it leaves, each from the placement the plan left it in.
#include <algorithm>
#include <chrono>
#include <string>

#include "oneshot/scene_2d.hpp"
#include "sequence/dgraph_search.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

using Clock = std::chrono::steady_clock;

// The scene of a group of parts of `root` (original indices), each translated by pos[p]:
// pieces moved exactly, pair spaces rebuilt. Fixed: the user's fixed parts of the group, else
// its first part (only relative motion matters).
Scene2 group_scene(const Scene2& root, const std::vector<char>& user_fixed,
                   const std::vector<int>& parts, const std::vector<QPoint2>& pos) {
  Scene2 sc;
  sc.k = static_cast<int>(parts.size());
  sc.tolerance = root.tolerance;
  for (int p : parts) {
    sc.fixed.push_back(user_fixed[p]);
    std::vector<ConvexPolygon2> moved = root.pieces[p];
    for (ConvexPolygon2& piece : moved) {
      for (QPoint2& v : piece.vertices) v = {v.x + pos[p].x, v.y + pos[p].y};
    }
    sc.pieces.push_back(std::move(moved));
  }
  add_pair_spaces_2d(sc);
  for (const PairSpace2& pr : sc.pairs) {
    if (pr.overlapping)
      throw InternalError("disassemble: a verified plan left two parts overlapping");
  }
  return sc;
}

class Disassembler {
 public:
  Disassembler(const Assembly& a, const Scene2& root, const QueryOptions& opt)
      : a_(a), root_(root), opt_(opt), t0_(Clock::now()) {
    user_fixed_.assign(root.k, 0);
    for (int p = 0; p < root.k; ++p) user_fixed_[p] = a.parts[p].fixed;
    for (int p : opt.extra_fixed) user_fixed_[p] = 1;
  }

  DisassemblyNode run() {
    std::vector<int> all(root_.k);
    for (int p = 0; p < root_.k; ++p) all[p] = p;
    return node(all, std::vector<QPoint2>(root_.k, QPoint2{Q(0), Q(0)}), &root_);
  }

  QueryStats stats;

 private:
  // `pos`: every original part's placement (translation from its initial one); `given`: the
  // group's scene when already built (the root).
  DisassemblyNode node(const std::vector<int>& parts, const std::vector<QPoint2>& pos,
                       const Scene2* given) {
    DisassemblyNode n;
    n.parts = parts;
    if (parts.size() == 1) {
      n.verdict = Verdict::kSeparable;
      n.groups = {parts};
      return n;
    }
    // A cancel ends the whole disassembly, not only the group being searched.
    if (cancelled_) return undecided(std::move(n), "cancelled");
    QueryOptions sub = opt_;
    sub.query = Query::kSequence;
    // The precedence constraints between parts of this group, in its own numbering.
    sub.before.clear();
    for (const auto& [first, then] : opt_.before) {
      const auto a = std::find(parts.begin(), parts.end(), first);
      const auto b = std::find(parts.begin(), parts.end(), then);
      if (a != parts.end() && b != parts.end()) {
        sub.before.emplace_back(static_cast<int>(a - parts.begin()),
                                static_cast<int>(b - parts.begin()));
      }
    }
    const double used = std::chrono::duration<double>(Clock::now() - t0_).count();
    if (opt_.time_limit > 0.0) {
      if (used >= opt_.time_limit) return undecided(std::move(n), "time_limit");
      sub.time_limit = opt_.time_limit - used;
    }
    if (opt_.max_cells > 0) {
      if (stats.cells >= opt_.max_cells) return undecided(std::move(n), "cell_limit");
      sub.max_cells = opt_.max_cells - stats.cells;
    }
    if (opt_.progress) {
      const QueryStats before = stats;
      const auto outer = opt_.progress;
      sub.progress = [before, outer, this](const QueryStats& s) {
        QueryStats sum = add_stats(before, s);
        sum.seconds = std::chrono::duration<double>(Clock::now() - t0_).count();
        return outer(sum);
      };
    }
    Scene2 local;
    if (!given) local = group_scene(root_, user_fixed_, parts, pos);
    const Scene2& sc = given ? *given : local;
    Assembly part_names;
    part_names.dimension = 2;
    part_names.units = a_.units;
    for (int p : parts) part_names.parts.push_back(a_.parts[p]);
    QueryResult r = sequence_2d(part_names, sc, sub);
    stats = add_stats(stats, r.stats);
    n.verdict = r.verdict;
    n.reason = r.reason;
    cancelled_ = cancelled_ || r.reason == "cancelled";
    if (r.verdict != Verdict::kSeparable) return n;
    const std::string problem = verify_plan_2d(sc, r);
    if (!problem.empty()) {
      throw InternalError("a disassembly plan failed its independent verification: " + problem);
    }
    // Back to original part indices, and every part's placement at the end of the plan.
    std::vector<QPoint2> end = pos;
    for (PlanStep& step : r.plan.steps) {
      for (Move& m : step.moves) {
        const int p = parts[m.part];
        end[p] = {end[p].x + to_rational(m.translation[0]),
                  end[p].y + to_rational(m.translation[1])};
        m.part = p;
      }
    }
    n.plan = std::move(r.plan);
    for (const std::vector<int>& g : r.groups) {
      std::vector<int> members;
      for (int a : g) members.push_back(parts[a]);
      n.groups.push_back(members);
    }
    for (const std::vector<int>& g : n.groups) n.children.push_back(node(g, end, nullptr));
    return n;
  }

  static DisassemblyNode undecided(DisassemblyNode n, const char* reason) {
    n.verdict = Verdict::kUndecided;
    n.reason = reason;
    return n;
  }

  const Assembly& a_;
  const Scene2& root_;
  const QueryOptions& opt_;
  Clock::time_point t0_;
  std::vector<char> user_fixed_;
  bool cancelled_ = false;
};

// separable: every leaf a single part; not_separable: some leaf stuck; else undecided (the
// first limit's reason).
void tree_verdict(const DisassemblyNode& n, bool& stuck, std::string& limit) {
  if (n.verdict == Verdict::kNotSeparable) stuck = true;
  if (n.verdict == Verdict::kUndecided && limit.empty()) limit = n.reason;
  for (const DisassemblyNode& c : n.children) tree_verdict(c, stuck, limit);
}

}  // namespace

QueryResult disassemble_2d(const Assembly& assembly, const Scene2& scene,
                           const QueryOptions& options) {
  const auto t0 = Clock::now();
  Disassembler d(assembly, scene, options);
  DisassemblyNode tree = d.run();
  QueryResult res;
  res.query = Query::kDisassemble;
  res.stats = d.stats;
  bool stuck = false;
  std::string limit;
  tree_verdict(tree, stuck, limit);
  res.verdict = stuck           ? Verdict::kNotSeparable
                : limit.empty() ? Verdict::kSeparable
                                : Verdict::kUndecided;
  if (res.verdict == Verdict::kUndecided) res.reason = limit;
  res.groups = tree.groups;
  res.plan = tree.plan;
  res.verified = !res.plan.steps.empty();  // every plan of the tree was verified above
  res.disassembly = std::move(tree);
  res.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return res;
}

}  // namespace tsep::detail
