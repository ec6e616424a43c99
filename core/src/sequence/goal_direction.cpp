// Directions of a recession cone with a pattern of parts apart and parts still (see
// goal_direction.hpp): per pair that must come apart, a direction of the cone separating it (one
// LP per coordinate and sign, exact), and a positive combination that separates all at once;
// precedence constraints are disjunctions, tried one combination at a time.
#include "sequence/goal_direction.hpp"

#include <algorithm>

#include "lp/linear_program.hpp"
#include "unbounded/double_direction.hpp"

namespace tsep::detail {

namespace {

using Pair = std::pair<int, int>;

bool differs(const QVector& d, int dim, int u, int v) {
  for (int c = 0; c < dim; ++c) {
    if (d[dim * u + c] != d[dim * v + c]) return true;
  }
  return false;
}

bool moves(const QVector& d, int dim, int u) {
  for (int c = 0; c < dim; ++c) {
    if (sgn(d[dim * u + c]) != 0) return true;
  }
  return false;
}

bool in_cone(const ExactCell& cone, const QVector& d) {
  for (const ExactCellRow& r : cone.rows) {
    Q v = 0;
    for (const auto& [j, a] : r.entries) v += a * d[j];
    if (r.type == RowType::kEqual ? sgn(v) != 0 : sgn(v) < 0) return false;
  }
  return true;
}

// A direction of the cone with sign * (d_u,c - d_v,c) >= 1 (v < 0: sign * d_u,c >= 1), exactly;
// nullopt when none.
std::optional<QVector> separating(const ExactCell& cone, int dim, int u, int v, int c, int sign,
                                  long& lp_solves) {
  LinearProgram lp(cone.dimension);
  for (const ExactCellRow& r : cone.rows) {
    lp.add_row_q(r.entries, r.type == RowType::kEqual ? LpSense::kEqual : LpSense::kGreaterEqual,
                 Q(0));
  }
  std::vector<std::pair<int, Q>> gap{{dim * u + c, Q(sign)}};
  if (v >= 0) gap.emplace_back(dim * v + c, Q(-sign));
  lp.add_row_q(gap, LpSense::kGreaterEqual, Q(1));
  ++lp_solves;
  std::optional<QVector> w;
  if (lp.confirm_feasible(lp.solve(), w) == LpStatus::kOptimal && w) return w;
  ++lp_solves;
  if (lp.solve_exact() == LpStatus::kOptimal) return lp.exact_witness();
  return std::nullopt;
}

std::optional<QVector> separating_any(const ExactCell& cone, int dim, int u, int v,
                                      long& lp_solves) {
  for (int c = 0; c < dim; ++c) {
    for (int sign : {1, -1}) {
      if (auto w = separating(cone, dim, u, v, c, sign, lp_solves)) return w;
    }
  }
  return std::nullopt;
}

// Whether d separates the pair (v = -1: u moves).
bool apart(const QVector& d, int dim, const Pair& p) {
  return p.second < 0 ? moves(d, dim, p.first) : differs(d, dim, p.first, p.second);
}

QVector primitive(const QVector& d) {
  mpz_class l = 1, g = 0;
  for (const Q& v : d) l = lcm(l, v.get_den());
  QVector out(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    out[i] = d[i] * Q(l);
    g = gcd(g, out[i].get_num());
  }
  if (g > 1) {
    for (Q& v : out) v /= Q(g);
  }
  return out;
}

bool all_doubles(const QVector& x) {
  return std::all_of(x.begin(), x.end(), [](const Q& v) { return to_rational(to_double(v)) == v; });
}

// A direction of `cone` that separates every pair of `pairs` (some part moving when `pairs` is
// empty), in doubles; nullopt when there is none.
std::optional<QVector> direction_apart(const ExactCell& cone, int dim, std::vector<Pair> pairs,
                                       const QVector& hint, long& lp_solves) {
  const int parts = cone.dimension / dim;
  QVector d = in_cone(cone, hint) ? hint : QVector(cone.dimension, Q(0));
  if (pairs.empty()) {
    // Any split: some part moves (the fixed ones have direction 0).
    bool any = false;
    for (int q = 0; q < parts && !any; ++q) any = moves(d, dim, q);
    if (!any) {
      for (int q = 0; q < parts && !any; ++q) {
        if (auto w = separating_any(cone, dim, q, -1, lp_solves)) {
          d = std::move(*w);
          any = true;
        }
      }
      if (!any) return std::nullopt;
    }
    pairs.clear();
    for (int q = 0; q < parts; ++q) {
      if (moves(d, dim, q)) pairs.emplace_back(q, -1);  // keep what moves moving
    }
  }
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (apart(d, dim, pairs[k])) continue;
    auto w = separating_any(cone, dim, pairs[k].first, pairs[k].second, lp_solves);
    if (!w) return std::nullopt;  // the cone keeps this pair together
    // d + lambda w: separates pair k (w does, and d does not), and every pair d separated
    // already, for all but one lambda per pair; powers of two until it does.
    for (Q lambda = 1;; lambda *= 2) {
      QVector e(d.size());
      for (std::size_t i = 0; i < d.size(); ++i) e[i] = d[i] + lambda * (*w)[i];
      bool ok = apart(e, dim, pairs[k]);
      for (std::size_t r = 0; r < pairs.size() && ok; ++r) {
        if (r != k && apart(d, dim, pairs[r])) ok = apart(e, dim, pairs[r]);
      }
      if (ok) {
        d = std::move(e);
        break;
      }
    }
  }
  auto meets = [&](const QVector& e) {
    return in_cone(cone, e) &&
           std::all_of(pairs.begin(), pairs.end(), [&](const Pair& p) { return apart(e, dim, p); });
  };
  d = primitive(d);
  if (all_doubles(d) && meets(d)) return d;
  if (auto e = double_direction(cone, d); e && meets(*e)) return e;
  return std::nullopt;
}

}  // namespace

std::optional<QVector> goal_direction(const ExactCell& cell, const GoalRequest& request,
                                      const QVector& hint, long& lp_solves) {
  const int dim = request.dim;
  const int parts = cell.dimension / dim;
  int base = -1;
  for (int q = 0; q < parts && base < 0; ++q) {
    if (request.fixed[q]) base = q;
  }
  const std::size_t m = request.before.size();
  // Each precedence constraint: B stays (bit 0), or A leaves in a group of its own (bit 1).
  for (unsigned long mask = 0; mask < (1ul << m); ++mask) {
    ExactCell cone = cell;
    for (ExactCellRow& r : cone.rows) r.b = 0;
    std::vector<Pair> pairs;
    if (request.target >= 0) {
      for (int q = 0; q < parts; ++q) {
        if (q != request.target) pairs.emplace_back(request.target, q);
      }
    }
    for (std::size_t i = 0; i < m; ++i) {
      const auto [a, b] = request.before[i];
      if ((mask >> i & 1ul) == 0) {
        for (int c = 0; c < dim; ++c) {
          cone.rows.push_back({{{dim * b + c, Q(1)}}, RowType::kEqual, Q(0)});
        }
      } else {
        pairs.emplace_back(a, base >= 0 ? base : -1);
        pairs.emplace_back(a, b);
      }
    }
    if (auto d = direction_apart(cone, dim, pairs, hint, lp_solves)) return d;
  }
  return std::nullopt;
}

}  // namespace tsep::detail
