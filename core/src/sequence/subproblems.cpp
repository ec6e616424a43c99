// Independent subproblems (3.5.3): split at an articulation part of the reduced initial D-node's
// graph, search every side with that part, and combine exactly (see subproblems.hpp).
#include "sequence/subproblems.hpp"

#include <algorithm>
#include <utility>

#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

using Clock = std::chrono::steady_clock;

std::vector<ExactCellRow> remap_rows(const std::vector<ExactCellRow>& rows,
                                     const std::vector<int>& local, int dim) {
  std::vector<ExactCellRow> out = rows;
  for (ExactCellRow& r : out) {
    for (auto& [index, v] : r.entries) {
      const int p = local[index / dim];
      if (p < 0) throw InternalError("subproblem: a pair row involves a third part");
      index = dim * p + index % dim;
    }
  }
  return out;
}

class Decoupler {
 public:
  Decoupler(const DgraphProblem& p, const SubproblemGeometry& g, const QueryOptions& o,
            Clock::time_point t0)
      : p_(p), geo_(g), opt_(o), t0_(t0) {}

  DgraphResult run() {
    std::vector<int> all(p_.parts);
    for (int q = 0; q < p_.parts; ++q) all[q] = q;
    DgraphResult r = decide(all, -1);
    r.stats = stats_;
    return r;
  }

 private:
  // The search on the parts S (sorted): decoupled when its reduced initial D-node has an
  // articulation part, else as one. Result over all parts of p_ (zero outside S).
  DgraphResult decide(const std::vector<int>& s, int anchor) {
    DgraphProblem sub = restrict_problem(p_, s, anchor < 0 ? s.front() : anchor);
    if (s.size() >= 3) {
      std::vector<std::vector<int>> sides;
      const int v = split(sub, sides);
      if (v >= 0) return combine(s, s[v], sides);
    }
    return search(s, std::move(sub));
  }

  // The articulation part of the graph of sub's reduced initial D-node whose largest side is
  // smallest, with its sides (local indices, without it); -1 when there is none.
  int split(const DgraphProblem& sub, std::vector<std::vector<int>>& sides) const {
    const std::vector<int> entries = initial_dnode(sub);
    const int k = sub.parts;
    std::vector<std::vector<int>> adj(k);
    for (std::size_t q = 0; q < sub.pairs.size(); ++q) {
      if (entries[q] < 0) continue;
      adj[sub.pairs[q].i].push_back(sub.pairs[q].j);
      adj[sub.pairs[q].j].push_back(sub.pairs[q].i);
    }
    int best = -1;
    std::size_t best_size = static_cast<std::size_t>(k);
    for (int v = 0; v < k; ++v) {
      std::vector<int> comp(k, -1);
      std::vector<std::vector<int>> found;
      for (int a = 0; a < k; ++a) {
        if (a == v || comp[a] >= 0) continue;
        std::vector<int> members{a};
        comp[a] = static_cast<int>(found.size());
        for (std::size_t at = 0; at < members.size(); ++at) {
          for (int b : adj[members[at]]) {
            if (b != v && comp[b] < 0) {
              comp[b] = comp[a];
              members.push_back(b);
            }
          }
        }
        std::sort(members.begin(), members.end());
        found.push_back(std::move(members));
      }
      if (found.size() < 2) continue;
      std::size_t largest = 0;
      for (const auto& f : found) largest = std::max(largest, f.size());
      if (largest < best_size) {
        best = v;
        best_size = largest;
        sides = std::move(found);
      }
    }
    return best;
  }

  // Every side with the articulation part v, smallest first (indices into p_).
  DgraphResult combine(const std::vector<int>& s, int v,
                       const std::vector<std::vector<int>>& sides_local) {
    std::vector<std::vector<int>> sides;
    for (const auto& side : sides_local) {
      std::vector<int> t{v};
      for (int a : side) t.push_back(s[a]);
      std::sort(t.begin(), t.end());
      sides.push_back(std::move(t));
    }
    std::stable_sort(sides.begin(), sides.end(),
                     [](const auto& a, const auto& b) { return a.size() < b.size(); });
    for (const std::vector<int>& t : sides) {
      ++stats_.subproblems;
      DgraphResult r = decide(t, v);
      if (r.status == DgraphResult::Status::kLimit) return r;
      if (r.status == DgraphResult::Status::kSeparable) {
        if (holds_on(s, r)) return r;
        return search(
            s,
            restrict_problem(
                p_, s, s.front()));  // the side's way out collides with the rest: search S as one
      }
    }
    DgraphResult stuck;
    stuck.status = DgraphResult::Status::kNotSeparable;
    return stuck;
  }

  // The plan of a side, checked exactly on the parts S: every step and the final ray.
  bool holds_on(const std::vector<int>& s, const DgraphResult& r) const {
    std::vector<char> among(p_.parts, 0);
    for (int q : s) among[q] = 1;
    for (std::size_t a = 1; a < r.waypoints.size(); ++a) {
      if (!geo_.segment_free(r.waypoints[a - 1], r.waypoints[a], among)) return false;
    }
    return geo_.ray_free(r.waypoints.back(), r.direction, among);
  }

  // One D-graph search on the parts S, restricted to them in `sub` (the remaining limits;
  // progress with the sums so far).
  DgraphResult search(const std::vector<int>& s, DgraphProblem sub) {
    if (p_.segment_free) {
      std::vector<char> among(p_.parts, 0);
      for (int q : s) among[q] = 1;
      sub.segment_free = [this, &s, among](const QVector& from, const QVector& to) {
        return geo_.segment_free(embed(s, from), embed(s, to), among);
      };
    }
    QueryOptions o = opt_;
    if (opt_.max_cells > 0) {
      o.max_cells = opt_.max_cells - stats_.cells;
      if (o.max_cells <= 0) {
        DgraphResult r;
        r.status = DgraphResult::Status::kLimit;
        r.reason = "cell_limit";
        return r;
      }
    }
    if (opt_.progress) {
      const QueryStats before = stats_;
      o.progress = [before, this](const QueryStats& st) {
        QueryStats sum = add_stats(before, st);
        sum.seconds = st.seconds;
        return opt_.progress(sum);
      };
    }
    DgraphResult r = search_dgraph(sub, o, t0_);
    stats_ = add_stats(stats_, r.stats);
    if (r.status == DgraphResult::Status::kSeparable) {
      for (QVector& w : r.waypoints) w = embed(s, w);
      r.direction = embed(s, r.direction);
    }
    return r;
  }

  // A placement of the parts S as one of all parts (the others at their initial placement).
  QVector embed(const std::vector<int>& s, const QVector& x) const {
    QVector out(static_cast<std::size_t>(p_.parts) * p_.dim, Q(0));
    for (std::size_t a = 0; a < s.size(); ++a) {
      for (int c = 0; c < p_.dim; ++c) out[p_.dim * s[a] + c] = x[p_.dim * a + c];
    }
    return out;
  }

  const DgraphProblem& p_;
  const SubproblemGeometry& geo_;
  const QueryOptions& opt_;
  Clock::time_point t0_;
  QueryStats stats_;
};

}  // namespace

DgraphProblem restrict_problem(const DgraphProblem& p, const std::vector<int>& parts, int anchor) {
  DgraphProblem sub;
  sub.parts = static_cast<int>(parts.size());
  sub.dim = p.dim;
  sub.reducible = p.reducible;
  sub.central_waypoints = p.central_waypoints;
  sub.target = -1;
  std::vector<int> local(p.parts, -1);
  for (std::size_t a = 0; a < parts.size(); ++a) local[parts[a]] = static_cast<int>(a);
  if (p.target >= 0) sub.target = local[p.target];
  for (const auto& [a, b] : p.before) {
    if (local[a] >= 0 && local[b] >= 0) sub.before.emplace_back(local[a], local[b]);
  }
  bool any_fixed = false;
  for (int q : parts) {
    sub.fixed.push_back(p.fixed[q]);
    any_fixed = any_fixed || p.fixed[q];
  }
  if (!any_fixed) sub.fixed[local[anchor]] = 1;
  for (const EmbeddedFloorgraph& g : p.pairs) {
    if (local[g.i] < 0 || local[g.j] < 0) continue;
    EmbeddedFloorgraph e;
    e.i = local[g.i];
    e.j = local[g.j];
    for (const auto& cell : g.cells) e.cells.push_back(remap_rows(cell, local, p.dim));
    e.neighbors = g.neighbors;
    e.initial = g.initial;
    for (const auto& piece : g.obstacle) e.obstacle.push_back(remap_rows(piece, local, p.dim));
    sub.pairs.push_back(std::move(e));
  }
  return sub;
}

DgraphResult search_decoupled(const DgraphProblem& problem, const SubproblemGeometry& geometry,
                              const QueryOptions& options, Clock::time_point start) {
  Decoupler d(problem, geometry, options, start);
  return d.run();
}

}  // namespace tsep::detail
