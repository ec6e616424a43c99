// The D-graph search of Table 3.1 (basic incremental algorithm): depth first over D-nodes, door
// tests by LP warm-started from the current D-node (5.3), the unboundedness test of Chapter 4 on
// every new D-node, exact certificates for every verdict.
#include "sequence/dgraph_search.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_map>

#include "lp/linear_program.hpp"
#include "tsep/error.hpp"
#include "unbounded/double_direction.hpp"

namespace tsep::detail {

namespace {

using Clock = std::chrono::steady_clock;
using Tuple = std::vector<int>;  // one floorgraph node per pair

struct TupleHash {
  std::size_t operator()(const Tuple& t) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (int v : t) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
    return h;
  }
};

// Multiples of 2^-40 below 2^12 in magnitude: differences of such points are exact doubles.
bool on_grid(const QVector& x) {
  const Q unit = Q(mpz_class(1) << 40);
  return std::all_of(x.begin(), x.end(), [&](const Q& v) {
    const Q s = v * unit;
    return s.get_den() == 1 && abs(v) < Q(4096);
  });
}

bool all_doubles(const QVector& x) {
  return std::all_of(x.begin(), x.end(), [](const Q& v) { return to_rational(to_double(v)) == v; });
}

LpSense sense_of(RowType t) {
  return t == RowType::kEqual ? LpSense::kEqual : LpSense::kGreaterEqual;
}

class Search {
 public:
  Search(const DgraphProblem& p, const QueryOptions& o, Clock::time_point t0)
      : p_(p), opt_(o), t0_(t0) {
    const int n = p.parts * p.dim;
    for (int q = 0; q < p.parts; ++q) {
      if (!p.fixed[q]) continue;
      for (int c = 0; c < p.dim; ++c) {
        fixed_rows_.push_back({{{p.dim * q + c, Q(1)}}, RowType::kEqual, Q(0)});
      }
    }
    dimension_ = n;
    expand_ = o.query == Query::kExpand;
  }

  DgraphResult run() {
    Tuple s0;
    for (const EmbeddedFloorgraph& g : p_.pairs) {
      if (g.initial < 0)
        throw InternalError("D-graph: a pair has no cell for the initial placement");
      s0.push_back(g.initial);
    }
    nodes_.push_back({s0, -1});
    index_.emplace(s0, 0);
    ++res_.stats.cells;
    if (!expand_ && unbounded(0)) {
      if (finish(0)) return res_;
      unfinished_ = true;
    }
    std::deque<int> list{0};
    while (!list.empty()) {
      if (over_limit()) return limit();
      const int s = list.front();
      list.pop_front();
      const Tuple tuple = nodes_[s].tuple;  // copied: nodes_ grows below
      LinearProgram lp = cell_lp(tuple);
      std::vector<int> fresh;
      for (std::size_t q = 0; q < p_.pairs.size(); ++q) {
        const EmbeddedFloorgraph& g = p_.pairs[q];
        for (int next : g.neighbors[tuple[q]]) {
          Tuple t = tuple;
          t[q] = next;
          if (index_.count(t)) {
            ++res_.stats.visited;
            continue;
          }
          if (over_limit()) return limit();
          ++res_.stats.door_tests;
          if (!door_open(lp, g.cells[next])) continue;
          const int id = static_cast<int>(nodes_.size());
          nodes_.push_back({t, s});
          index_.emplace(std::move(t), id);
          ++res_.stats.cells;
          if (!expand_ && unbounded(id)) {
            if (finish(id)) return res_;
            unfinished_ = true;  // no plan in doubles through it: look for another one
          }
          fresh.push_back(id);
        }
      }
      // The new successors go to the front, in the order found (depth first, Table 3.1).
      list.insert(list.begin(), fresh.begin(), fresh.end());
    }
    if (expand_) {
      // The whole reachable component is known: it is unbounded iff one of its cells is.
      for (int id = 0; id < static_cast<int>(nodes_.size()); ++id) {
        if (over_limit()) return limit();
        if (unbounded(id)) {
          if (finish(id)) return res_;
          unfinished_ = true;
        }
      }
    }
    if (unfinished_) {
      throw InternalError("sequence: no plan with waypoints representable in doubles was found");
    }
    res_.status = DgraphResult::Status::kNotSeparable;
    return res_;
  }

 private:
  struct Node {
    Tuple tuple;
    int pred;
  };

  std::vector<ExactCellRow> rows_of(const Tuple& t) const {
    std::vector<ExactCellRow> rows = fixed_rows_;
    for (std::size_t q = 0; q < t.size(); ++q) {
      const auto& cell = p_.pairs[q].cells[t[q]];
      rows.insert(rows.end(), cell.begin(), cell.end());
    }
    return rows;
  }

  LinearProgram cell_lp(const Tuple& t) const {
    LinearProgram lp(dimension_);
    for (const ExactCellRow& r : rows_of(t)) lp.add_row_q(r.entries, sense_of(r.type), r.b);
    return lp;
  }

  // Feasibility of the current D-node's rows plus the cell's rows, exact either way.
  bool door_open(LinearProgram& lp, const std::vector<ExactCellRow>& cell) {
    const int mark = lp.checkpoint();
    for (const ExactCellRow& r : cell) lp.add_row_q(r.entries, sense_of(r.type), r.b);
    ++res_.stats.lp_solves;
    std::optional<QVector> witness;
    LpStatus st = lp.confirm_feasible(lp.solve(), witness);
    bool open;
    if (st == LpStatus::kOptimal) {
      open = true;
    } else if (st == LpStatus::kInfeasible && lp.exact_farkas()) {
      open = false;
    } else {
      // Neither certificate: the exact simplex decides.
      ++res_.stats.lp_solves;
      open = lp.solve_exact() == LpStatus::kOptimal;
    }
    lp.rollback(mark);
    return open;
  }

  bool unbounded(int id) {
    ExactCell cell;
    cell.dimension = dimension_;
    cell.rows = rows_of(nodes_[id].tuple);
    ++res_.stats.unboundedness_tests;
    UnboundedResult u = test_unboundedness_exact(cell, {});
    res_.stats.lp_solves += u.stats.lp_solves;
    if (u.verdict == CellVerdict::kEmpty) {
      throw InternalError("D-graph: a D-node reached through an open door is empty");
    }
    if (u.verdict != CellVerdict::kUnbounded) return false;
    res_.direction.assign(dimension_, Q(0));
    for (int c = 0; c < dimension_; ++c) res_.direction[c] = Q(u.direction_exact[c]);
    // The plan is written in doubles: a direction of the same recession cone that is one.
    if (!all_doubles(res_.direction)) {
      if (auto d = double_direction(cell, res_.direction)) res_.direction = std::move(*d);
    }
    return true;
  }

  // Limits and the progress callback (about every 0.2 s; false from it cancels the search).
  bool over_limit() {
    if (cancelled_) return true;
    const double t = std::chrono::duration<double>(Clock::now() - t0_).count();
    if (opt_.progress && t >= next_report_) {
      next_report_ = t + 0.2;
      res_.stats.seconds = t;
      if (!opt_.progress(res_.stats)) {
        cancelled_ = true;
        return true;
      }
    }
    if (opt_.time_limit > 0.0 && t > opt_.time_limit) return true;
    return opt_.max_cells > 0 && res_.stats.cells >= opt_.max_cells;
  }

  DgraphResult limit() {
    res_.status = DgraphResult::Status::kLimit;
    res_.reason = cancelled_                                                 ? "cancelled"
                  : opt_.max_cells > 0 && res_.stats.cells >= opt_.max_cells ? "cell_limit"
                                                                             : "time_limit";
    return res_;
  }

  // A point of the door cell between two D-nodes, preferring one whose coordinates are doubles
  // on a coarse grid (the plan is written in doubles, as differences of waypoints, and must be
  // exactly the plan that is verified). `prev` is the waypoint before it.
  // nullopt when no such point is found (e.g. the door is a single non-dyadic point) or the door
  // is empty.
  std::optional<QVector> door_point(const Tuple& a, const Tuple& b, const QVector& prev) {
    LinearProgram lp = cell_lp(a);
    const std::vector<ExactCellRow> rows_b = rows_of(b);
    for (const ExactCellRow& r : rows_b) lp.add_row_q(r.entries, sense_of(r.type), r.b);
    std::optional<QVector> exact;
    // Objectives: none, then a few deterministic sign patterns (other vertices of the door).
    for (int attempt = 0; attempt < 6; ++attempt) {
      if (attempt > 0) {
        std::vector<double> c(dimension_);
        for (int v = 0; v < dimension_; ++v) c[v] = ((v * 7 + attempt * 3) % 5) - 2.0;
        lp.set_objective(c);
      }
      ++res_.stats.lp_solves;
      std::optional<QVector> w;
      const LpStatus st = lp.confirm_feasible(lp.solve(), w);
      if (st != LpStatus::kOptimal || !w) continue;
      if (all_doubles(*w) && on_grid(*w)) return *w;
      if (!exact) exact = std::move(*w);
    }
    if (!exact) {
      ++res_.stats.lp_solves;
      if (lp.solve_exact() == LpStatus::kOptimal) exact = lp.exact_witness();
    }
    if (!exact) return std::nullopt;
    // No vertex was on the grid. First the most interior grid point of the door cell itself.
    ExactCell door;
    door.dimension = dimension_;
    door.rows = rows_of(a);
    door.rows.insert(door.rows.end(), rows_b.begin(), rows_b.end());
    ++res_.stats.lp_solves;
    if (auto d = double_point(door, *exact); d && on_grid(*d)) return *d;
    // A lower-dimensional door (zero-clearance contacts, facets between cells): a grid point
    // exactly on the door's implicit equalities, by integer linear algebra, checked exactly.
    if (auto d = grid_point(door, *exact, 40, &res_.stats.lp_solves); d && on_grid(*d)) return *d;
    // A lower-dimensional door (a facet between two cells): step just past it into the next
    // D-node's cell, towards that cell's most interior point, onto the grid, and check the
    // motion from the previous waypoint with the geometry's own exact collision test.
    if (p_.segment_free) {
      ExactCell next;
      next.dimension = dimension_;
      next.rows = rows_b;
      ++res_.stats.lp_solves;
      if (auto centre = double_point(next, *exact)) {
        for (int e : {30, 20, 12, 6, 2}) {
          const Q lambda = Q(1) / Q(mpz_class(1) << e);
          QVector p(dimension_);
          for (int v = 0; v < dimension_; ++v) {
            p[v] = (*exact)[v] + lambda * ((*centre)[v] - (*exact)[v]);
          }
          for (int g : {40, 32, 24, 16}) {
            QVector q = snap_to_grid(p, g);
            if (on_grid(q) && in_cell(next, q) && p_.segment_free(prev, q)) return q;
          }
        }
      }
    }
    return std::nullopt;
  }

  // The plan to the unbounded D-node `id`: the waypoints along the search tree's path; when a
  // door on it has no grid point, a shortest path over the D-nodes found so far whose every door
  // has one (breadth first, each door's point found from the waypoint before it). false when
  // neither works or the cell's direction has no double form (the search then goes on for
  // another unbounded D-node).
  bool finish(int id) {
    if (!all_doubles(res_.direction)) return false;  // double_direction found none
    std::vector<int> path;
    for (int v = id; v >= 0; v = nodes_[v].pred) path.push_back(v);
    std::reverse(path.begin(), path.end());
    std::vector<QVector> wp(1, QVector(dimension_, Q(0)));
    bool ok = true;
    for (std::size_t a = 1; a < path.size() && ok; ++a) {
      auto d = door_point(nodes_[path[a - 1]].tuple, nodes_[path[a]].tuple, wp.back());
      if (d) {
        wp.push_back(std::move(*d));
      } else {
        ok = false;
      }
    }
    if (!ok) {
      std::vector<int> from(nodes_.size(), -2);
      std::vector<QVector> at(nodes_.size());
      from[0] = -1;
      at[0] = QVector(dimension_, Q(0));
      std::deque<int> queue{0};
      while (!queue.empty() && from[id] == -2) {
        if (over_limit()) return false;
        const int u = queue.front();
        queue.pop_front();
        const Tuple tuple = nodes_[u].tuple;
        for (std::size_t q = 0; q < p_.pairs.size() && from[id] == -2; ++q) {
          for (int next : p_.pairs[q].neighbors[tuple[q]]) {
            Tuple t = tuple;
            t[q] = next;
            const auto it = index_.find(t);
            if (it == index_.end() || from[it->second] != -2) continue;
            auto d = door_point(tuple, t, at[u]);
            if (!d) continue;
            from[it->second] = u;
            at[it->second] = std::move(*d);
            queue.push_back(it->second);
            if (it->second == id) break;
          }
        }
      }
      if (from[id] == -2) return false;
      path.clear();
      for (int v = id; v >= 0; v = from[v]) path.push_back(v);
      std::reverse(path.begin(), path.end());
      wp.clear();
      for (int v : path) wp.push_back(at[v]);
    }
    res_.waypoints = std::move(wp);
    res_.status = DgraphResult::Status::kSeparable;
    return true;
  }

  const DgraphProblem& p_;
  const QueryOptions& opt_;
  Clock::time_point t0_;
  int dimension_ = 0;
  std::vector<ExactCellRow> fixed_rows_;
  std::vector<Node> nodes_;
  std::unordered_map<Tuple, int, TupleHash> index_;
  DgraphResult res_;
  bool unfinished_ = false;  // an unbounded D-node was found but no plan in doubles through it
  bool expand_ = false;      // Query::kExpand: the whole component first, cell tests after
  bool cancelled_ = false;
  double next_report_ = 0.2;
};

}  // namespace

DgraphResult search_dgraph(const DgraphProblem& problem, const QueryOptions& options,
                           std::chrono::steady_clock::time_point start) {
  Search s(problem, options, start);
  return s.run();
}

}  // namespace tsep::detail
