// The target part's own way out of a cell (see target_direction.hpp): per other part q, a
// direction of the recession cone separating target and q (one LP per coordinate and sign), and
// a positive combination of them that separates target from all at once.
#include "sequence/target_direction.hpp"

#include <algorithm>

#include "lp/linear_program.hpp"
#include "unbounded/double_direction.hpp"

namespace tsep::detail {

namespace {

bool differs(const QVector& d, int dim, int t, int q) {
  for (int c = 0; c < dim; ++c) {
    if (d[dim * t + c] != d[dim * q + c]) return true;
  }
  return false;
}

bool in_cone(const ExactCell& cell, const QVector& d) {
  for (const ExactCellRow& r : cell.rows) {
    Q v = 0;
    for (const auto& [j, a] : r.entries) v += a * d[j];
    if (r.type == RowType::kEqual ? sgn(v) != 0 : sgn(v) < 0) return false;
  }
  return true;
}

bool frees_target(const ExactCell& cell, int dim, int t, const QVector& d) {
  if (!in_cone(cell, d)) return false;
  const int parts = cell.dimension / dim;
  for (int q = 0; q < parts; ++q) {
    if (q != t && !differs(d, dim, t, q)) return false;
  }
  return true;
}

// A direction of the cone with sign * (d_target,c - d_q,c) >= 1, exactly; nullopt when none.
std::optional<QVector> separating(const ExactCell& cell, int dim, int t, int q, int c, int sign,
                                  long& lp_solves) {
  LinearProgram lp(cell.dimension);
  for (const ExactCellRow& r : cell.rows) {
    lp.add_row_q(r.entries, r.type == RowType::kEqual ? LpSense::kEqual : LpSense::kGreaterEqual,
                 Q(0));
  }
  const std::vector<std::pair<int, Q>> gap{{dim * t + c, Q(sign)}, {dim * q + c, Q(-sign)}};
  lp.add_row_q(gap, LpSense::kGreaterEqual, Q(1));
  ++lp_solves;
  std::optional<QVector> w;
  if (lp.confirm_feasible(lp.solve(), w) == LpStatus::kOptimal && w) return w;
  ++lp_solves;
  if (lp.solve_exact() == LpStatus::kOptimal) return lp.exact_witness();
  return std::nullopt;
}

// d scaled to a primitive integer vector (same direction).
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

}  // namespace

std::optional<QVector> target_direction(const ExactCell& cell, int dim, int target,
                                        const QVector& hint, long& lp_solves) {
  const int parts = cell.dimension / dim;
  QVector d = in_cone(cell, hint) ? hint : QVector(cell.dimension, Q(0));
  for (int q = 0; q < parts; ++q) {
    if (q == target || differs(d, dim, target, q)) continue;
    std::optional<QVector> w;
    for (int c = 0; c < dim && !w; ++c) {
      for (int sign : {1, -1}) {
        w = separating(cell, dim, target, q, c, sign, lp_solves);
        if (w) break;
      }
    }
    if (!w) return std::nullopt;  // the cone lies in {d_target = d_q}: target cannot leave q
    // d + lambda w: separates target from q (w does, and d does not), and from every part d
    // separated already, for all but one lambda per part; powers of two until it does.
    for (Q lambda = 1;; lambda *= 2) {
      QVector e(d.size());
      for (std::size_t i = 0; i < d.size(); ++i) e[i] = d[i] + lambda * (*w)[i];
      bool ok = differs(e, dim, target, q);
      for (int r = 0; r < parts && ok; ++r) {
        if (r != target && r != q && differs(d, dim, target, r)) ok = differs(e, dim, target, r);
      }
      if (ok) {
        d = std::move(e);
        break;
      }
    }
  }
  d = primitive(d);
  if (all_doubles(d) && frees_target(cell, dim, target, d)) return d;
  if (auto e = double_direction(cell, d); e && frees_target(cell, dim, target, *e)) return e;
  return std::nullopt;
}

}  // namespace tsep::detail
