// Difference constraints (5.3): negative-cycle feasibility with an incremental potential, and
// Definition 11's unboundedness test by reachability.
#include "sequence/difference_constraints.hpp"

#include <algorithm>
#include <string>

#include "tsep/error.hpp"

namespace tsep::detail {

std::optional<DiffRow> as_difference_row(const ExactCellRow& row, int dim) {
  if (dim < 1) throw InternalError("difference rows: dim must be at least 1");
  std::vector<std::pair<int, Q>> e;
  for (const auto& [j, q] : row.entries) {
    auto it = std::find_if(e.begin(), e.end(), [j = j](const auto& p) { return p.first == j; });
    if (it == e.end()) {
      e.emplace_back(j, q);
    } else {
      it->second += q;
    }
  }
  std::erase_if(e, [](const auto& p) { return sgn(p.second) == 0; });
  DiffRow d;
  d.type = row.type;
  if (e.empty()) {
    d.c = row.b;
    return d;
  }
  if (e.size() == 1) {
    const auto& [j, a] = e[0];
    if (j < 0) return std::nullopt;
    // a x_j >= b: x_j - 0 >= b / a when a > 0, 0 - x_j >= b / |a| when a < 0.
    d.scale = abs(a);
    d.c = row.b / d.scale;
    (sgn(a) > 0 ? d.plus : d.minus) = j;
    return d;
  }
  if (e.size() != 2) return std::nullopt;
  const auto& [i, a] = e[0];
  const auto& [j, b] = e[1];
  if (i < 0 || j < 0 || i % dim != j % dim || a != -b) return std::nullopt;
  d.scale = abs(a);
  d.c = row.b / d.scale;
  d.plus = sgn(a) > 0 ? i : j;
  d.minus = sgn(a) > 0 ? j : i;
  return d;
}

std::optional<std::vector<DiffRow>> as_difference_rows(const std::vector<ExactCellRow>& rows,
                                                       int dim) {
  std::vector<DiffRow> out;
  out.reserve(rows.size());
  for (const ExactCellRow& r : rows) {
    auto d = as_difference_row(r, dim);
    if (!d) return std::nullopt;
    out.push_back(std::move(*d));
  }
  return out;
}

std::vector<std::pair<int, Q>> cycle_multipliers(const std::vector<DiffRow>& rows,
                                                 const std::vector<CycleEdge>& cycle) {
  std::vector<std::pair<int, Q>> m;
  for (const CycleEdge& e : cycle) {
    // sign * DiffRow = sign / scale * (given row).
    Q lambda = Q(e.sign) / rows.at(e.row).scale;
    auto it = std::find_if(m.begin(), m.end(), [&](const auto& p) { return p.first == e.row; });
    if (it == m.end()) {
      m.emplace_back(e.row, std::move(lambda));
    } else {
      it->second += lambda;
    }
  }
  std::sort(m.begin(), m.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  return m;
}

DifferenceSystem::DifferenceSystem(int num_vars, int dim) : n_(num_vars), dim_(dim) {
  if (num_vars < 0 || dim < 1) throw InternalError("difference system: bad dimensions");
  const int v = n_ + dim_;
  out_.resize(v);
  in_.resize(v);
  pi_.assign(v, Q(0));
  gamma_.assign(v, Q(0));
  pred_edge_.assign(v, -1);
  settled_.assign(v, 0);
  heap_pos_.assign(v, -1);
}

void DifferenceSystem::push_edge(int from, int to, const Q& w, int row, int sign) {
  const int id = static_cast<int>(edges_.size());
  edges_.push_back({from, to, w, row, sign});
  out_[from].push_back(id);
  in_[to].push_back(id);
}

int DifferenceSystem::add(const DiffRow& r) {
  auto check = [&](int k) {
    if (k != kConstant && (k < 0 || k >= n_)) {
      throw InternalError("difference system: coordinate " + std::to_string(k) + " out of range");
    }
  };
  check(r.plus);
  check(r.minus);
  if (r.plus != kConstant && r.minus != kConstant && r.plus % dim_ != r.minus % dim_) {
    throw InternalError("difference system: a row joins two axes");
  }
  const int axis =
      r.plus != kConstant ? r.plus % dim_ : (r.minus != kConstant ? r.minus % dim_ : 0);
  const int p = vertex(r.plus, axis);
  const int m = vertex(r.minus, axis);
  const int id = num_rows();
  rows_.push_back(r);
  row_first_edge_.push_back(static_cast<int>(edges_.size()));
  ++counters_.rows_added;
  // x_p - x_m >= c  <=>  x_m <= x_p - c: edge p -> m of weight -c; equality also m -> p, c.
  push_edge(p, m, -r.c, id, 1);
  if (r.type == RowType::kEqual) push_edge(m, p, r.c, id, -1);
  if (!feasible()) return id;  // unprocessed until a rollback removes the cycle
  for (int e = row_first_edge_.back(); e < static_cast<int>(edges_.size()); ++e) {
    if (!insert_edge(e)) {
      infeasible_row_ = id;
      ++counters_.negative_cycles;
      break;
    }
  }
  return id;
}

bool DifferenceSystem::add_rows(const std::vector<ExactCellRow>& rows) {
  auto d = as_difference_rows(rows, dim_);
  if (!d) return false;
  for (const DiffRow& r : *d) add(r);
  return true;
}

void DifferenceSystem::rollback(int mark) {
  if (mark < 0 || mark > num_rows()) throw InternalError("difference system: bad rollback mark");
  if (mark == num_rows()) return;
  const int first = row_first_edge_[mark];
  while (static_cast<int>(edges_.size()) > first) {
    const Edge& e = edges_.back();
    // Edges are appended in order, so the last edge is last in both adjacency lists.
    out_[e.from].pop_back();
    in_[e.to].pop_back();
    edges_.pop_back();
  }
  rows_.resize(mark);
  row_first_edge_.resize(mark);
  if (infeasible_row_ >= mark) {
    // The potential satisfies every edge processed before the cycle closed: a superset of the
    // remaining ones.
    infeasible_row_ = -1;
    cycle_.clear();
  }
}

// Cotton & Maler (2006) / Ramalingam & Reps: with pi feasible for the old edges, their reduced
// costs pi_from + w - pi_to are >= 0, so Dijkstra from the new edge's head over the lowering
// gamma (new pi - old pi, negative) settles each vertex at its final value. A vertex whose gamma
// would become negative at the new edge's tail closes a negative cycle: tail -> head -> ... ->
// tail has weight pi_tail + gamma_tail - pi_tail < 0. Heap keys are exact rationals.
bool DifferenceSystem::insert_edge(int e_id) {
  const Edge& e = edges_[e_id];
  const int u = e.from;
  const int v = e.to;
  tmp_ = pi_[u];
  tmp_ += e.w;
  if (tmp_ >= pi_[v]) return true;
  ++counters_.repairs;
  if (u == v) {  // a self-loop of negative weight: a constant row 0 >= c > 0
    cycle_ = {{e.row, e.sign}};
    return false;
  }
  auto less = [&](int a, int b) { return gamma_[a] < gamma_[b]; };
  auto sift_up = [&](int i) {
    while (i > 0) {
      const int parent = (i - 1) / 2;
      if (!less(heap_[i], heap_[parent])) break;
      std::swap(heap_[i], heap_[parent]);
      heap_pos_[heap_[i]] = i;
      heap_pos_[heap_[parent]] = parent;
      i = parent;
    }
  };
  auto sift_down = [&](int i) {
    const int size = static_cast<int>(heap_.size());
    for (;;) {
      int best = i;
      const int l = 2 * i + 1;
      const int r = l + 1;
      if (l < size && less(heap_[l], heap_[best])) best = l;
      if (r < size && less(heap_[r], heap_[best])) best = r;
      if (best == i) break;
      std::swap(heap_[i], heap_[best]);
      heap_pos_[heap_[i]] = i;
      heap_pos_[heap_[best]] = best;
      i = best;
    }
  };
  auto lower = [&](int t, int via) {  // gamma_[t] already lowered to tmp_
    if (heap_pos_[t] < 0 && !settled_[t]) {
      if (pred_edge_[t] < 0 && sgn(gamma_[t]) == 0) touched_.push_back(t);
      heap_.push_back(t);
      heap_pos_[t] = static_cast<int>(heap_.size()) - 1;
    }
    swap(gamma_[t], tmp_);
    pred_edge_[t] = via;
    sift_up(heap_pos_[t]);
  };
  tmp_ -= pi_[v];
  lower(v, e_id);
  bool cycle = false;
  while (!heap_.empty() && !cycle) {
    const int s = heap_.front();
    heap_pos_[s] = -1;
    heap_.front() = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_pos_[heap_.front()] = 0;
      sift_down(0);
    }
    settled_[s] = 1;
    ++counters_.relaxations;
    // New pi_s = pi_s + gamma_s; relax its out-edges on reduced costs.
    for (int f : out_[s]) {
      // Later edges (the second edge of an equality row) are not in the potential yet; their
      // reduced costs may be negative, which Dijkstra must not see.
      if (f > e_id) continue;
      const Edge& g = edges_[f];
      const int t = g.to;
      if (settled_[t]) continue;
      tmp_ = pi_[s];
      tmp_ += gamma_[s];
      tmp_ += g.w;
      tmp_ -= pi_[t];
      if (tmp_ >= gamma_[t]) continue;
      lower(t, f);
      if (t == u) {
        cycle = true;
        break;
      }
    }
  }
  if (cycle) {
    // u <- ... <- v <- u along the predecessor edges (each settled before its successor).
    cycle_.clear();
    int x = u;
    for (;;) {
      const Edge& g = edges_[pred_edge_[x]];
      cycle_.push_back({g.row, g.sign});
      if (pred_edge_[x] == e_id) break;
      x = g.from;
    }
    std::reverse(cycle_.begin(), cycle_.end());
  } else {
    for (int t : touched_) pi_[t] += gamma_[t];
  }
  for (int t : touched_) {
    gamma_[t] = 0;
    pred_edge_[t] = -1;
    settled_[t] = 0;
    heap_pos_[t] = -1;
  }
  heap_.clear();
  touched_.clear();
  return !cycle;
}

QVector DifferenceSystem::witness() const {
  if (!feasible()) throw InternalError("difference system: no witness of an infeasible system");
  QVector x(n_);
  for (int k = 0; k < n_; ++k) x[k] = pi_[k] - pi_[n_ + k % dim_];
  return x;
}

std::vector<char> DifferenceSystem::reach(int v, bool forward) const {
  std::vector<char> seen(n_ + dim_, 0);
  std::vector<int> stack{v};
  seen[v] = 1;
  while (!stack.empty()) {
    const int x = stack.back();
    stack.pop_back();
    for (int f : forward ? out_[x] : in_[x]) {
      const int y = forward ? edges_[f].to : edges_[f].from;
      if (!seen[y]) {
        seen[y] = 1;
        stack.push_back(y);
      }
    }
  }
  return seen;
}

// Homogeneous rows: u_a >= u_b along every edge a -> b, u = 0 at the zero vertex. If z cannot
// reach v, the ancestors of v (u_a >= u_v forced) exclude z and u = 1 on them and v satisfies
// every edge (an edge into the set starts in it). Symmetrically for a v that cannot reach z with
// u = -1 on its descendants. Conversely u_v > 0 forces u > 0 on every ancestor of v, so z is
// none, and u_v < 0 likewise on descendants: no such v means the cone is {0}.
std::optional<QVector> DifferenceSystem::unbounded_direction() const {
  for (int axis = 0; axis < dim_; ++axis) {
    const int z = n_ + axis;
    for (bool forward : {true, false}) {
      const std::vector<char> linked = reach(z, forward);
      for (int k = axis; k < n_; k += dim_) {
        if (linked[k]) continue;
        const std::vector<char> set = reach(k, !forward);
        QVector u(n_, Q(0));
        for (int j = axis; j < n_; j += dim_) {
          if (set[j]) u[j] = forward ? 1 : -1;
        }
        return u;
      }
    }
  }
  return std::nullopt;
}

std::optional<DifferenceCellResult> test_unboundedness_difference(const ExactCell& cell, int dim) {
  auto rows = as_difference_rows(cell.rows, dim);
  if (!rows) return std::nullopt;
  DifferenceSystem sys(cell.dimension, dim);
  for (const DiffRow& r : *rows) sys.add(r);
  DifferenceCellResult res;
  if (!sys.feasible()) {
    res.verdict = CellVerdict::kEmpty;
    res.cycle = sys.negative_cycle();
  } else {
    res.point = sys.witness();
    if (auto u = sys.unbounded_direction()) {
      res.verdict = CellVerdict::kUnbounded;
      res.direction = std::move(*u);
    } else {
      res.verdict = CellVerdict::kBounded;
    }
  }
  res.rows = std::move(*rows);
  return res;
}

}  // namespace tsep::detail
