// D-node reduction by construction (3.4.4.2, evaluated in 6.3.4): a cell around a placement
// built from scratch, one safety test per (pair, obstacle piece), each decided exactly.
#include "sequence/dnode_construction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include "lp/linear_program.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

// One convex obstacle piece of one pair: the unit a safety test is about.
struct Unit {
  int pair = -1, piece = -1;
  std::vector<int> valid;  // facets with the placement on their outer side (a.r >= c')
  int best = -1;           // the order's closest valid facet (CF/CH)
  Q dist2;                 // its squared distance from the placement
};

QPoint2 relative(const QVector& x, int i, int j) {
  return {x[2 * i] - x[2 * j], x[2 * i + 1] - x[2 * j + 1]};
}

Q dot2(const QPoint2& a, const QPoint2& b) { return a.x * b.x + a.y * b.y; }

// Squared distance from r to the segment [v, w] (CF) and to the line a.x = c (CH), exact.
Q segment_dist2(const QPoint2& r, const QPoint2& v, const QPoint2& w) {
  const QPoint2 e{w.x - v.x, w.y - v.y};
  const QPoint2 d{r.x - v.x, r.y - v.y};
  Q t = dot2(d, e) / dot2(e, e);
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  const QPoint2 off{d.x - t * e.x, d.y - t * e.y};
  return dot2(off, off);
}

Q line_dist2(const QPoint2& r, const QPoint2& a, const Q& c) {
  const Q g = dot2(a, r) - c;
  return g * g / dot2(a, a);
}

// A uniform index below n from the generator (n >= 1); rng() % n keeps the sequence the same
// on every standard library, unlike std::uniform_int_distribution.
int pick(std::mt19937& rng, std::size_t n) { return static_cast<int>(rng() % n); }

template <typename T>
void shuffle(std::vector<T>& v, std::mt19937& rng) {
  for (std::size_t a = v.size(); a > 1; --a) std::swap(v[a - 1], v[pick(rng, a)]);
}

// The (pair, piece) units at the placement, with their valid facets and the closest of them
// for CF or CH. Throws BadInputError when a pair overlaps (no valid facet on some piece).
std::vector<Unit> units_at(const Scene2& sc, const QVector& x, ConstructionOrder order) {
  std::vector<Unit> units;
  for (std::size_t q = 0; q < sc.pairs.size(); ++q) {
    const PairSpace2& pr = sc.pairs[q];
    const QPoint2 r = relative(x, pr.i, pr.j);
    for (std::size_t p = 0; p < pr.obstacle.size(); ++p) {
      const ObstaclePiece2& piece = pr.obstacle[p];
      Unit u;
      u.pair = static_cast<int>(q);
      u.piece = static_cast<int>(p);
      const int m = static_cast<int>(piece.normals.size());
      for (int f = 0; f < m; ++f) {
        const Q c = relaxed_offset(piece, f, pr.tolerance);
        if (dot2(piece.normals[f], r) < c) continue;
        u.valid.push_back(f);
        const Q d2 = order == ConstructionOrder::kClosestFace
                         ? segment_dist2(r, piece.vertices[f], piece.vertices[(f + 1) % m])
                         : line_dist2(r, piece.normals[f], c);
        if (u.best < 0 || d2 < u.dist2) {
          u.best = f;
          u.dist2 = d2;
        }
      }
      if (u.valid.empty()) {
        throw BadInputError("construction: parts " + std::to_string(pr.i) + " and " +
                            std::to_string(pr.j) + " overlap at the placement");
      }
      units.push_back(std::move(u));
    }
  }
  return units;
}

// A row over (x, s, t) (x: the 2k composite coordinates): a.x - b s >= 0 (or = 0) for a cell row
// a.x >= b, the homogenised form in which the safety test sees every row.
struct HRow {
  std::vector<std::pair<int, Q>> entries;
  bool eq = false;
  Q rhs;  // 0 except for t >= 1
};

HRow homogenised(const ExactCellRow& r, int s) {
  HRow h{r.entries, r.type == RowType::kEqual, Q(0)};
  if (sgn(r.b) != 0) h.entries.emplace_back(s, -r.b);
  return h;
}

// The cell under construction and its exact safety test, over the homogenised system
//   fixed rows x_p - P_p s = 0, cell rows a.x - b s >= 0 (or = 0), s >= 0, t >= 1,
// with, for one test, the rows -a_k.(x_i - x_j) + c_k s - t >= 0 of the piece on top: feasible
// iff some point x/s of the cell puts p_i - p_j strictly inside the piece (s = 0 is impossible:
// the piece is bounded, no direction gains on all its rows). The pattern of apart() in
// dgraph_search.cpp. Every verdict is exact, by the cheapest proof that works:
//  1. unsafe: i and j in different components of the row graph (no LP);
//  2. safe: a chain of rows of one normal direction g from j to i whose offsets add up to
//     g.(x_i - x_j) >= L with L at least a piece facet's offset along g (a longest path in the
//     difference system of that direction; complete for axis-parallel parts);
//  3. unsafe: the system's float point, pulled a hair towards the placement (which satisfies
//     every cell row), checked exactly; else the facade's exact witness (confirm_feasible);
//  4. safe: a Farkas certificate (z >= 0 on >= rows, sum z_i a_i = 0, sum z_i b_i > 0) from the
//     multiplier LP of the subsystem of the parts near i and j (the rows that keep two parts
//     apart form short chains through their neighbours in the row graph), then of all parts:
//     the float vertex gives the support, the multipliers are solved exactly on it and
//     checked; the facade's exact Farkas, and the exact simplex as the arbiter.
class Builder {
 public:
  Builder(const Scene2& sc, const QVector& x, bool exact, const std::vector<Unit>& units,
          const std::vector<std::vector<ExactCellRow>>& candidates)
      : sc_(sc),
        x_(x),
        units_(units),
        candidates_(candidates),
        exact_(exact),
        n_(2 * sc.k),
        s_(n_),
        t_(n_ + 1),
        lp_(n_ + 2),
        parent_(sc.k + 1),
        rows_at_(sc.k),
        needed_(sc.pairs.size(), 0) {
    std::iota(parent_.begin(), parent_.end(), 0);
    out_.dimension = n_;
    for (int p = 0; p < sc.k; ++p) {
      if (!sc.fixed[p]) continue;
      unite(p, sc.k);  // the fixed parts hang together through the ground node k
      for (int c = 0; c < 2; ++c) {
        out_.fixed_rows.push_back({{{2 * p + c, Q(1)}}, RowType::kEqual, x[2 * p + c]});
        rows_at_[p].push_back(static_cast<int>(sys_.size()));
        push(homogenised(out_.fixed_rows.back(), s_), p, -1);
      }
    }
    push({{{s_, Q(1)}}, false, Q(0)}, -1, -1);
    push({{{t_, Q(1)}}, false, Q(1)}, -1, -1);
  }

  // Whether no point of the cell so far puts unit u's relative position in the interior of its
  // piece (exact unless !exact: then the float simplex's verdict).
  bool safe(int u) {
    const Unit& unit = units_[u];
    const PairSpace2& pr = sc_.pairs[unit.pair];
    ++out_.stats.safety_tests;
    // Different components of the row graph (fixed parts joined through the ground): the
    // component without the ground may be translated freely within the cell, so the relative
    // position takes every value, the piece's (non-empty at tolerance 0) interior included.
    if (pr.tolerance == 0.0 && find(pr.i) != find(pr.j)) return false;
    if (chain_certificate(unit)) {
      ++out_.stats.chain_proofs;
      return true;
    }
    ++out_.stats.lp_tests;
    const std::vector<SysRow> piece = piece_rows(unit);
    const int mark = lp_.checkpoint();
    for (const SysRow& r : piece) lp_.add_row_q(r.h.entries, LpSense::kGreaterEqual, r.h.rhs);
    const bool meets = piece_met(unit, piece);
    lp_.rollback(mark);
    return !meets;
  }

  // Adds candidate c's rows (pair q; piece: the facet's piece, -1 for a floorgraph cell).
  void add(int c, int q, int piece) {
    const PairSpace2& pr = sc_.pairs[q];
    for (const ExactCellRow& r : candidates_[c]) {
      rows_at_[pr.i].push_back(static_cast<int>(sys_.size()));
      rows_at_[pr.j].push_back(static_cast<int>(sys_.size()));
      push(homogenised(r, s_), pr.i, pr.j);
      add_chain_row(pr.i, r);
      out_.rows.push_back(r);
      out_.pair_of_row.push_back(q);
      out_.piece_of_row.push_back(piece);
    }
    if (!candidates_[c].empty()) {
      unite(pr.i, pr.j);
      if (!needed_[q]) out_.needed_pairs.push_back(q);
      needed_[q] = 1;
    }
  }

  ConstructedCell take() { return std::move(out_); }

 private:
  // A row of the homogenised system and the parts it involves (-1: none).
  struct SysRow {
    HRow h;
    int a = -1, b = -1;
  };

  void push(HRow h, int a, int b) {
    lp_.add_row_q(h.entries, h.eq ? LpSense::kEqual : LpSense::kGreaterEqual, h.rhs);
    sys_.push_back({std::move(h), a, b});
  }

  // The piece's rows -a_k.(x_i - x_j) + c_k s - t >= 0 (strict by t >= 1).
  std::vector<SysRow> piece_rows(const Unit& u) const {
    const PairSpace2& pr = sc_.pairs[u.pair];
    const ObstaclePiece2& piece = pr.obstacle[u.piece];
    std::vector<SysRow> rows;
    for (std::size_t f = 0; f < piece.normals.size(); ++f) {
      const QPoint2 m{-piece.normals[f].x, -piece.normals[f].y};
      const ExactCellRow r =
          pair_row_2d(pr.i, pr.j, m, -relaxed_offset(piece, static_cast<int>(f), pr.tolerance),
                      RowType::kGreaterEqual);
      HRow h = homogenised(r, s_);
      h.entries.emplace_back(t_, Q(-1));
      rows.push_back({std::move(h), pr.i, pr.j});
    }
    return rows;
  }

  // Step 4: a certificate from the subsystem of the parts within `radius` steps of i or j in
  // the row graph, the fixed parts adjacent to each other (its rows among those parts, their
  // fixed rows, s >= 0, t >= 1, the piece). whole: the neighbourhood is i's and j's component.
  bool local_certificate(const PairSpace2& pr, const std::vector<SysRow>& piece, int radius,
                         bool& whole) {
    std::vector<char> near(sc_.k, 0);
    std::vector<int> frontier;
    auto reach = [&](int q, std::vector<int>& into) {
      if (near[q]) return;
      near[q] = 1;
      into.push_back(q);
      if (!sc_.fixed[q]) return;
      for (int f = 0; f < sc_.k; ++f) {
        if (sc_.fixed[f] && !near[f]) near[f] = 1, into.push_back(f);
      }
    };
    reach(pr.i, frontier);
    reach(pr.j, frontier);
    for (int step = 0; step < radius && !frontier.empty(); ++step) {
      std::vector<int> next;
      for (int p : frontier) {
        for (int r : rows_at_[p]) {
          for (int q : {sys_[r].a, sys_[r].b}) {
            if (q >= 0) reach(q, next);
          }
        }
      }
      frontier = std::move(next);
    }
    whole = frontier.empty();
    std::vector<const SysRow*> rows;
    for (const SysRow& r : sys_) {
      if ((r.a < 0 || near[r.a]) && (r.b < 0 || near[r.b])) rows.push_back(&r);
    }
    for (const SysRow& r : piece) rows.push_back(&r);
    // The multiplier LP: z_r >= 0 (free on equations), sum_r z_r a_r = 0, sum_r z_r b_r = 1.
    const int m = static_cast<int>(rows.size());
    LinearProgram aux(m);
    std::vector<std::vector<std::pair<int, Q>>> by_var(n_ + 2);
    std::vector<std::pair<int, Q>> brow;
    for (int r = 0; r < m; ++r) {
      if (!rows[r]->h.eq) aux.set_bounds(r, 0.0, std::numeric_limits<double>::infinity());
      for (const auto& [v, a] : rows[r]->h.entries) by_var[v].emplace_back(r, a);
      if (sgn(rows[r]->h.rhs) != 0) brow.emplace_back(r, rows[r]->h.rhs);
    }
    for (const auto& e : by_var) {
      if (!e.empty()) aux.add_row_q(e, LpSense::kEqual, Q(0));
    }
    aux.add_row_q(brow, LpSense::kEqual, Q(1));
    ++out_.stats.lp_solves;
    if (aux.solve() != LpStatus::kOptimal) return false;
    const std::vector<double> zf = aux.primal();
    std::vector<const HRow*> support;
    for (int r = 0; r < m; ++r) {
      if (std::abs(zf[r]) > 1e-9) support.push_back(&rows[r]->h);
    }
    return certificate_on_support(support);
  }

  // The multipliers solved exactly on the support, then checked exactly: any point would give
  // 0 = z.(A x) >= z.b > 0.
  bool certificate_on_support(const std::vector<const HRow*>& rows) const {
    const int ns = static_cast<int>(rows.size());
    std::vector<int> row_of(n_ + 2, -1);
    QMatrix eqs;
    for (int k = 0; k < ns; ++k) {
      for (const auto& [v, a] : rows[k]->entries) {
        if (row_of[v] < 0) {
          row_of[v] = static_cast<int>(eqs.size());
          eqs.emplace_back(ns, Q(0));
        }
        eqs[row_of[v]][k] += a;
      }
    }
    QVector rhs(eqs.size(), Q(0));
    QVector norm(ns, Q(0));
    for (int k = 0; k < ns; ++k) norm[k] = rows[k]->rhs;
    eqs.push_back(std::move(norm));
    rhs.push_back(Q(1));
    const std::optional<QVector> zs = solve_any(eqs, rhs, ns);
    if (!zs) return false;
    QVector combo(n_ + 2, Q(0));
    Q zb = 0;
    for (int k = 0; k < ns; ++k) {
      const Q& z = (*zs)[k];
      if (!rows[k]->eq && sgn(z) < 0) return false;
      for (const auto& [v, a] : rows[k]->entries) combo[v] += z * a;
      zb += z * rows[k]->rhs;
    }
    return sgn(zb) > 0 &&
           std::all_of(combo.begin(), combo.end(), [](const Q& c) { return sgn(c) == 0; });
  }

  // Steps 2 and 3, with the piece's rows in the LP: whether the system is feasible (float mode:
  // the simplex's verdict).
  bool piece_met(const Unit& unit, const std::vector<SysRow>& piece) {
    ++out_.stats.lp_solves;
    const LpStatus st = lp_.solve();
    // solve() runs the exact simplex itself when GLPK fails, so st is never kFailed here.
    if (!exact_) return st == LpStatus::kOptimal;
    if (st == LpStatus::kOptimal) {
      if (pulled_point_meets(lp_.primal(), unit)) return true;
      ++out_.stats.exact_fallbacks;
      std::optional<QVector> witness;
      if (lp_.confirm_feasible(st, witness) == LpStatus::kOptimal) return true;
    }
    const PairSpace2& pr = sc_.pairs[unit.pair];
    bool whole = false;  // the neighbourhood is the pair's whole component already
    if (local_certificate(pr, piece, 2, whole) ||
        (!whole && local_certificate(pr, piece, sc_.k, whole))) {
      return false;
    }
    ++out_.stats.exact_fallbacks;
    if (lp_.exact_farkas()) return false;
    ++out_.stats.lp_solves;
    return lp_.solve_exact() == LpStatus::kOptimal;
  }

  // The float solution (x, s, t) as the point y = x / s, moved to P + mu (y - P) with mu just
  // below 1: rows that P satisfies with slack absorb y's rounding errors, and the pair stays
  // inside the piece. Checked exactly on every cell row and the piece (strictly).
  bool pulled_point_meets(const std::vector<double>& xf, const Unit& unit) const {
    if (!(xf[s_] > 0.0)) return false;
    const Q s = to_rational(xf[s_]);
    QVector y(n_);
    for (int v = 0; v < n_; ++v) y[v] = to_rational(xf[v]) / s;
    const PairSpace2& pr = sc_.pairs[unit.pair];
    const ObstaclePiece2& piece = pr.obstacle[unit.piece];
    for (int e : {30, 20, 10, 4}) {
      const Q mu = 1 - Q(1) / Q(mpz_class(1) << e);
      QVector z(n_);
      // Fixed parts exactly where their rows hold them (the float point may be off by a hair).
      for (int v = 0; v < n_; ++v) z[v] = sc_.fixed[v / 2] ? x_[v] : x_[v] + mu * (y[v] - x_[v]);
      auto holds = [&](const ExactCellRow& r) {
        Q a = 0;
        for (const auto& [v, c] : r.entries) a += c * z[v];
        return r.type == RowType::kEqual ? a == r.b : a >= r.b;
      };
      if (!std::all_of(out_.fixed_rows.begin(), out_.fixed_rows.end(), holds) ||
          !std::all_of(out_.rows.begin(), out_.rows.end(), holds)) {
        continue;
      }
      const QPoint2 d{z[2 * pr.i] - z[2 * pr.j], z[2 * pr.i + 1] - z[2 * pr.j + 1]};
      bool inside = true;
      for (std::size_t f = 0; f < piece.normals.size() && inside; ++f) {
        inside =
            dot2(piece.normals[f], d) < relaxed_offset(piece, static_cast<int>(f), pr.tolerance);
      }
      if (inside) return true;
    }
    return false;
  }

  // Step 2. A row n.(x_a - x_b) >= b (or = b) with n = lambda g (g the canonical normal of its
  // line of directions) is an edge of the difference system of u_p = g.x_p: for lambda > 0,
  // u_a >= u_b + b / lambda (an edge b -> a), for lambda < 0, u_b >= u_a + b / |lambda| (a -> b).
  // Fixed parts hang at u_p = g.P_p from the ground.
  struct Edge {
    int from, to;
    Q w;
    double wd;
  };
  struct Direction {
    QPoint2 g;
    std::vector<Edge> edges;
  };

  // The class of the line of n (lambda: n = lambda g, either sign), -1 when there is none and
  // !create.
  int direction_of(const QPoint2& n, Q& lambda, bool create) {
    for (std::size_t d = 0; d < dirs_.size(); ++d) {
      const QPoint2& g = dirs_[d].g;
      if (n.x * g.y - n.y * g.x != 0) continue;
      lambda = sgn(g.x) != 0 ? n.x / g.x : n.y / g.y;
      return static_cast<int>(d);
    }
    if (!create) return -1;
    Direction dir{n, {}};
    for (int p = 0; p < sc_.k; ++p) {
      if (!sc_.fixed[p]) continue;
      const Q u = n.x * x_[2 * p] + n.y * x_[2 * p + 1];
      dir.edges.push_back({sc_.k, p, u, to_double(u)});
      dir.edges.push_back({p, sc_.k, -u, to_double(-u)});
    }
    dirs_.push_back(std::move(dir));
    lambda = 1;
    return static_cast<int>(dirs_.size()) - 1;
  }

  void add_edge(int d, int from, int to, const Q& w) {
    dirs_[d].edges.push_back({from, to, w, to_double(w)});
  }

  // A pair row of parts (i, j) as made by pair_row_2d: n from the coefficients of part i.
  void add_chain_row(int i, const ExactCellRow& r) {
    QPoint2 n{Q(0), Q(0)};
    int j = -1;
    for (const auto& [v, a] : r.entries) {
      if (v / 2 == i) {
        (v % 2 == 0 ? n.x : n.y) = a;
      } else {
        j = v / 2;
      }
    }
    if (j < 0) return;
    Q lambda;
    const int d = direction_of(n, lambda, true);
    const Q w = r.b / abs(lambda);
    const int from = sgn(lambda) > 0 ? j : i, to = sgn(lambda) > 0 ? i : j;
    add_edge(d, from, to, w);
    if (r.type == RowType::kEqual) add_edge(d, to, from, -w);
  }

  // Whether some facet a.x <= c of the unit's piece has a chain of its direction from j to i
  // with a_f.(x_i - x_j) >= c implied: then the cell misses the piece's interior. The longest
  // path by Bellman-Ford in doubles, the path's sum checked exactly.
  bool chain_certificate(const Unit& unit) {
    const PairSpace2& pr = sc_.pairs[unit.pair];
    const ObstaclePiece2& piece = pr.obstacle[unit.piece];
    const int nodes = sc_.k + 1;
    for (std::size_t f = 0; f < piece.normals.size(); ++f) {
      Q lambda;
      const int d = direction_of(piece.normals[f], lambda, false);
      if (d < 0) continue;
      // a_f.(x_i - x_j) >= c_f: a path j -> i of length c_f / lambda (lambda > 0), else i -> j
      // of length c_f / |lambda|.
      const Q need = relaxed_offset(piece, static_cast<int>(f), pr.tolerance) / abs(lambda);
      const int source = sgn(lambda) > 0 ? pr.j : pr.i, target = sgn(lambda) > 0 ? pr.i : pr.j;
      const std::vector<Edge>& edges = dirs_[d].edges;
      std::vector<double> dist(nodes, -std::numeric_limits<double>::infinity());
      std::vector<int> pred(nodes, -1);
      dist[source] = 0.0;
      for (int round = 0; round < nodes; ++round) {
        bool changed = false;
        for (std::size_t e = 0; e < edges.size(); ++e) {
          const Edge& ed = edges[e];
          if (dist[ed.from] + ed.wd > dist[ed.to] + 1e-12) {
            dist[ed.to] = dist[ed.from] + ed.wd;
            pred[ed.to] = static_cast<int>(e);
            changed = true;
          }
        }
        if (!changed) break;
      }
      if (!(dist[target] >= to_double(need) - 1e-9)) continue;
      Q sum = 0;
      int at = target, steps = 0;
      while (at != source && pred[at] >= 0 && steps++ < nodes) {
        sum += edges[pred[at]].w;
        at = edges[pred[at]].from;
      }
      if (at == source && sum >= need) return true;
    }
    return false;
  }

  int find(int a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  void unite(int a, int b) { parent_[find(a)] = find(b); }

  const Scene2& sc_;
  const QVector& x_;
  const std::vector<Unit>& units_;
  const std::vector<std::vector<ExactCellRow>>& candidates_;
  bool exact_;
  int n_, s_, t_;
  LinearProgram lp_;                       // the system: base rows and the cell rows so far
  std::vector<SysRow> sys_;                // the same rows, with their parts
  std::vector<int> parent_;                // union-find over parts and the ground (index k)
  std::vector<std::vector<int>> rows_at_;  // rows of sys_ touching each part
  std::vector<Direction> dirs_;            // the cell rows by normal direction
  std::vector<char> needed_;               // pairs with rows
  ConstructedCell out_;
};

void check_placement(const Scene2& sc, const QVector& x) {
  if (static_cast<int>(x.size()) != 2 * sc.k) {
    throw std::invalid_argument("construction: the placement needs 2k coordinates");
  }
}

}  // namespace

ExactCell ConstructedCell::cell() const {
  ExactCell c;
  c.dimension = dimension;
  c.rows = fixed_rows;
  c.rows.insert(c.rows.end(), rows.begin(), rows.end());
  return c;
}

ConstructedCell construct_cell_2d(const Scene2& sc, const QVector& x,
                                  const ConstructionOptions& opt) {
  check_placement(sc, x);
  std::vector<Unit> units = units_at(sc, x, opt.order);
  std::vector<int> order(units.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(opt.seed);
  if (opt.order == ConstructionOrder::kRandom) {
    shuffle(order, rng);
  } else {
    // Every unit's closest valid facet, closest first: the global order of faces (6.3.4), in
    // which a unit's later faces are shadowed once its first one was tested.
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return units[a].dist2 < units[b].dist2; });
  }
  // Each unit's candidate row, known up front (RH draws its facets first): the multiplier LP
  // of the safety test gets a column for each.
  std::vector<std::vector<ExactCellRow>> candidates;
  for (const Unit& u : units) {
    const int f =
        opt.order == ConstructionOrder::kRandom ? u.valid[pick(rng, u.valid.size())] : u.best;
    const PairSpace2& pr = sc.pairs[u.pair];
    const ObstaclePiece2& piece = pr.obstacle[u.piece];
    candidates.push_back(
        {pair_row_2d(pr.i, pr.j, piece.normals[f], relaxed_offset(piece, f, pr.tolerance),
                     RowType::kGreaterEqual)});
  }
  Builder b(sc, x, opt.exact, units, candidates);
  for (int id : order) {
    if (!b.safe(id)) b.add(id, units[id].pair, units[id].piece);
  }
  return b.take();
}

ConstructedCell construct_cell_2d(const Scene2& sc, const QVector& x, ConstructionOrder order,
                                  unsigned seed) {
  ConstructionOptions opt;
  opt.order = order;
  opt.seed = seed;
  return construct_cell_2d(sc, x, opt);
}

ConstructedCell construct_floorgraph_node_2d(const Scene2& sc,
                                             const std::vector<Floorgraph2>& floorgraphs,
                                             const QVector& x, const ConstructionOptions& opt) {
  check_placement(sc, x);
  if (!floorgraphs.empty() && floorgraphs.size() != sc.pairs.size()) {
    throw std::invalid_argument("construction: one floorgraph per pair is needed");
  }
  std::vector<Floorgraph2> built;
  if (floorgraphs.empty()) {
    for (const PairSpace2& pr : sc.pairs) built.push_back(build_floorgraph_2d(pr));
  }
  const std::vector<Floorgraph2>& fgs = floorgraphs.empty() ? built : floorgraphs;
  // A kRandom order still needs the units (the overlap check); CH distances rank nothing then.
  const std::vector<Unit> units = units_at(sc, x, opt.order);
  const int np = static_cast<int>(sc.pairs.size());
  std::vector<std::vector<int>> units_of(np);
  for (std::size_t id = 0; id < units.size(); ++id) units_of[units[id].pair].push_back(id);
  std::vector<int> order(np);
  std::iota(order.begin(), order.end(), 0);
  if (opt.order == ConstructionOrder::kRandom) {
    std::mt19937 rng(opt.seed);
    shuffle(order, rng);
  } else {
    // A pair's distance: its closest valid facet over all its pieces; pairs without pieces
    // (nothing to collide with) last.
    std::vector<std::optional<Q>> dist(np);
    for (const Unit& u : units) {
      if (!dist[u.pair] || u.dist2 < *dist[u.pair]) dist[u.pair] = u.dist2;
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      if (!dist[a] || !dist[b]) return dist[a].has_value() && !dist[b].has_value();
      return *dist[a] < *dist[b];
    });
  }
  // The cell of every pair's floorgraph that contains its relative position, up front (the
  // multiplier LP of the safety test gets a column for each of their rows).
  std::vector<int> cell_of(np);
  std::vector<std::vector<ExactCellRow>> candidates(np);
  for (int q = 0; q < np; ++q) {
    const PairSpace2& pr = sc.pairs[q];
    const std::vector<int> at = cells_containing(fgs[q], relative(x, pr.i, pr.j));
    if (at.empty()) {
      throw BadInputError("construction: the placement of parts " + std::to_string(pr.i) + " and " +
                          std::to_string(pr.j) + " lies in no floorgraph cell");
    }
    cell_of[q] = at.front();
    for (const FloorCell2::Row& r : fgs[q].cells[at.front()].ge) {
      candidates[q].push_back(pair_row_2d(pr.i, pr.j, r.n, r.c, RowType::kGreaterEqual));
    }
    for (const FloorCell2::Row& r : fgs[q].cells[at.front()].eq) {
      candidates[q].push_back(pair_row_2d(pr.i, pr.j, r.n, r.c, RowType::kEqual));
    }
  }
  Builder b(sc, x, opt.exact, units, candidates);
  std::vector<int> tuple(np, -1);
  for (int q : order) {
    const bool safe =
        std::all_of(units_of[q].begin(), units_of[q].end(), [&](int id) { return b.safe(id); });
    if (safe) continue;
    tuple[q] = cell_of[q];
    b.add(q, q, -1);
  }
  ConstructedCell out = b.take();
  out.tuple = std::move(tuple);
  return out;
}

}  // namespace tsep::detail
