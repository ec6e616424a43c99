// Complete disassembly (query disassemble), in 2D and 3D: the sequence query, then the same
// recursively on every group it leaves, each from the placement the plan left it in; every plan
// of the tree verified independently. Geo gives the dimension's scene and functions:
//   Geo::kDim, Geo::Scene (with k, the number of parts),
//   Geo::group_scene(root, user_fixed, parts, pos, options): the scene of a group, built under the
//   options' limits (BuildStopped when one is hit), part p of the root
//     translated by pos[p] (kDim rationals), its pair spaces rebuilt;
//   Geo::sequence(assembly, scene, options), Geo::verify(scene, result).
#pragma once

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "exact/rational.hpp"
#include "limits.hpp"
#include "sequence/dgraph_search.hpp"
#include "tsep/error.hpp"
#include "tsep/query.hpp"

namespace tsep::detail {

namespace disassembly {

using Clock = std::chrono::steady_clock;

template <class Geo>
class Disassembler {
 public:
  using Scene = typename Geo::Scene;

  Disassembler(const Assembly& a, const Scene& root, const QueryOptions& opt)
      : a_(a), root_(root), opt_(opt), t0_(Clock::now()) {
    user_fixed_.assign(root.k, 0);
    for (int p = 0; p < root.k; ++p) user_fixed_[p] = a.parts[p].fixed;
    for (int p : opt.extra_fixed) user_fixed_[p] = 1;
  }

  DisassemblyNode run() {
    std::vector<int> all(root_.k);
    for (int p = 0; p < root_.k; ++p) all[p] = p;
    return node(all, std::vector<QVector>(root_.k, QVector(Geo::kDim, Q(0))), &root_);
  }

  QueryStats stats;

 private:
  // `pos`: every original part's placement (translation from its initial one); `given`: the
  // group's scene when already built (the root).
  DisassemblyNode node(const std::vector<int>& parts, const std::vector<QVector>& pos,
                       const Scene* given) {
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
    if (memory_exceeded(opt_)) return undecided(std::move(n), "memory_limit");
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
    Scene local;
    if (!given) {
      try {
        local = Geo::group_scene(root_, user_fixed_, parts, pos, sub);
      } catch (const BuildStopped& stopped) {
        cancelled_ = cancelled_ || stopped.reason == "cancelled";
        return undecided(std::move(n), stopped.reason);
      }
    }
    const Scene& sc = given ? *given : local;
    Assembly part_names;
    part_names.dimension = Geo::kDim;
    part_names.units = a_.units;
    for (int p : parts) part_names.parts.push_back(a_.parts[p]);
    QueryResult r = Geo::sequence(part_names, sc, sub);
    stats = add_stats(stats, r.stats);
    n.verdict = r.verdict;
    n.reason = r.reason;
    cancelled_ = cancelled_ || r.reason == "cancelled";
    if (r.verdict != Verdict::kSeparable) return n;
    const std::string problem = Geo::verify(sc, r);
    if (!problem.empty()) {
      throw InternalError("a disassembly plan failed its independent verification: " + problem);
    }
    // Back to original part indices, and every part's placement at the end of the plan.
    std::vector<QVector> end = pos;
    for (PlanStep& step : r.plan.steps) {
      for (Move& m : step.moves) {
        const int p = parts[m.part];
        for (int c = 0; c < Geo::kDim; ++c) end[p][c] += to_rational(m.translation[c]);
        m.part = p;
      }
    }
    n.plan = std::move(r.plan);
    for (const std::vector<int>& g : r.groups) {
      std::vector<int> members;
      for (int a : g) members.push_back(parts[a]);
      n.groups.push_back(members);
    }
    // The group's own scene is not needed below (each child builds its own): freed first, so
    // that a deep tree (one part peeled off at a time) holds one scene per level at most once.
    local = Scene();
    for (const std::vector<int>& g : n.groups) n.children.push_back(node(g, end, nullptr));
    return n;
  }

  static DisassemblyNode undecided(DisassemblyNode n, const std::string& reason) {
    n.verdict = Verdict::kUndecided;
    n.reason = reason;
    return n;
  }

  const Assembly& a_;
  const Scene& root_;
  const QueryOptions& opt_;
  Clock::time_point t0_;
  std::vector<char> user_fixed_;
  bool cancelled_ = false;
};

// separable: every leaf a single part; not_separable: some leaf stuck; else undecided (the
// first limit's reason).
inline void tree_verdict(const DisassemblyNode& n, bool& stuck, std::string& limit) {
  if (n.verdict == Verdict::kNotSeparable) stuck = true;
  if (n.verdict == Verdict::kUndecided && limit.empty()) limit = n.reason;
  for (const DisassemblyNode& c : n.children) tree_verdict(c, stuck, limit);
}

}  // namespace disassembly

template <class Geo>
QueryResult disassemble(const Assembly& assembly, const typename Geo::Scene& scene,
                        const QueryOptions& options) {
  const auto t0 = disassembly::Clock::now();
  disassembly::Disassembler<Geo> d(assembly, scene, options);
  DisassemblyNode tree = d.run();
  QueryResult res;
  res.query = Query::kDisassemble;
  res.stats = d.stats;
  bool stuck = false;
  std::string limit;
  disassembly::tree_verdict(tree, stuck, limit);
  res.verdict = stuck           ? Verdict::kNotSeparable
                : limit.empty() ? Verdict::kSeparable
                                : Verdict::kUndecided;
  if (res.verdict == Verdict::kUndecided) res.reason = limit;
  res.groups = tree.groups;
  res.plan = tree.plan;
  res.verified = !res.plan.steps.empty();  // every plan of the tree was verified on the way
  res.disassembly = std::move(tree);
  res.stats.seconds = std::chrono::duration<double>(disassembly::Clock::now() - t0).count();
  return res;
}

}  // namespace tsep::detail
