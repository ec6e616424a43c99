// Double-valued directions of recession cones (see double_direction.hpp).
#include "unbounded/double_direction.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "lp/linear_program.hpp"

namespace tsep::detail {

namespace {

// d in the cell (use_rhs) or in its recession cone (non-zero, right-hand sides zero).
bool satisfies(const ExactCell& cell, const QVector& d, bool use_rhs) {
  if (!use_rhs && std::all_of(d.begin(), d.end(), [](const Q& v) { return sgn(v) == 0; })) {
    return false;
  }
  for (const ExactCellRow& r : cell.rows) {
    Q s = use_rhs ? Q(-r.b) : Q(0);
    for (const auto& [j, a] : r.entries) s += a * d[j];
    if (r.type == RowType::kEqual ? sgn(s) != 0 : sgn(s) < 0) return false;
  }
  return true;
}

// x rounded to the grid of multiples of 2^-g (exact): coarse grids keep differences of
// points exact in doubles.
QVector snapped(const QVector& x, int g) {
  const Q unit = Q(mpz_class(1) << g);
  QVector r(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Q scaled = x[i] * unit + Q(1, 2);
    mpz_class f;
    mpz_fdiv_q(f.get_mpz_t(), scaled.get_num_mpz_t(), scaled.get_den_mpz_t());
    r[i] = Q(f) / unit;
  }
  return r;
}

QVector rounded(const QVector& x, const Q& scale) {
  QVector r(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) r[i] = to_rational(to_double(x[i] * scale));
  return r;
}

std::optional<QVector> interior(const ExactCell& cell, const QVector& hint, bool use_rhs) {
  const int n = cell.dimension;
  Q largest = 0;
  for (const Q& v : hint) largest = std::max(largest, Q(abs(v)));
  if (use_rhs) {
    for (int g : {0, 8, 16, 24, 32, 40}) {
      QVector r = snapped(hint, g);
      if (satisfies(cell, r, true)) return r;
    }
  } else if (sgn(largest) > 0) {
    for (const Q& scale : std::vector<Q>{Q(1), Q(Q(1) / largest), Q(Q(1 << 20) / largest)}) {
      QVector r = rounded(hint, scale);
      if (satisfies(cell, r, false)) return r;
    }
  }
  // Simple equalities become shared variables (x_a = x_b) or zeros (x_a = 0), so that rounding
  // cannot break them.
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  std::vector<char> zero(n, 0);
  for (const ExactCellRow& r : cell.rows) {
    if (r.type != RowType::kEqual || (use_rhs && sgn(r.b) != 0)) continue;
    if (r.entries.size() == 1) zero[r.entries[0].first] = 1;
    if (r.entries.size() == 2 && r.entries[0].second == -r.entries[1].second) {
      parent[find(r.entries[0].first)] = find(r.entries[1].first);
    }
  }
  for (int a = 0; a < n; ++a) {
    if (zero[a]) zero[find(a)] = 1;
  }
  std::vector<int> var(n, -1);
  int m = 0;
  for (int a = 0; a < n; ++a) {
    const int c = find(a);
    if (zero[c]) continue;
    if (var[c] < 0) var[c] = m++;
    var[a] = var[c];
  }
  if (m == 0) {
    QVector z(n, Q(0));
    if (satisfies(cell, z, use_rhs)) return z;
    return std::nullopt;
  }
  // Maximise t subject to a.y >= b + t |a|_max for the >= rows, a.y = b for the other
  // equalities (b = 0 for directions), y in a box (directions: [-1, 1]; points: around the
  // hint), 0 <= t <= 1.
  LinearProgram lp(m + 1);
  const double radius = use_rhs ? 1.0 + 2.0 * to_double(largest) : 1.0;
  for (int a = 0; a < n; ++a) {
    if (var[a] < 0) continue;
    const double centre = use_rhs ? to_double(hint[a]) : 0.0;
    lp.set_bounds(var[a], centre - radius, centre + radius);
  }
  lp.set_bounds(m, 0.0, 1.0);
  for (const ExactCellRow& r : cell.rows) {
    std::vector<std::pair<int, Q>> e;
    Q biggest = 0;
    for (const auto& [j, a] : r.entries) {
      if (var[j] < 0) continue;
      e.emplace_back(var[j], a);
      biggest = std::max(biggest, Q(abs(a)));
    }
    if (e.empty()) continue;
    const Q b = use_rhs ? r.b : Q(0);
    if (r.type == RowType::kEqual) {
      if (sgn(b) == 0 && r.entries.size() <= 2 && var[r.entries[0].first] >= 0 &&
          (r.entries.size() == 1 || var[r.entries[0].first] == var[r.entries[1].first])) {
        continue;  // substituted above
      }
      lp.add_row_q(e, LpSense::kEqual, b);
    } else {
      for (auto& [j, a] : e) a /= biggest;
      e.emplace_back(m, Q(-1));
      lp.add_row_q(e, LpSense::kGreaterEqual, Q(b / biggest));
    }
  }
  std::vector<double> c(m + 1, 0.0);
  c[m] = 1.0;
  lp.set_objective(c, true);
  if (lp.solve() != LpStatus::kOptimal) return std::nullopt;
  const std::vector<double> y = lp.primal();
  QVector d(n, Q(0));
  for (int a = 0; a < n; ++a) {
    if (var[a] >= 0) d[a] = to_rational(y[var[a]]);
  }
  if (use_rhs) {
    for (int g : {0, 8, 16, 24, 32, 40}) {
      QVector r = snapped(d, g);
      if (satisfies(cell, r, true)) return r;
    }
  }
  if (satisfies(cell, d, use_rhs)) return d;
  return std::nullopt;
}

}  // namespace

std::optional<QVector> double_direction(const ExactCell& cell, const QVector& hint) {
  return interior(cell, hint, false);
}

std::optional<QVector> double_point(const ExactCell& cell, const QVector& hint) {
  return interior(cell, hint, true);
}

QVector snap_to_grid(const QVector& x, int g) { return snapped(x, g); }

bool in_cell(const ExactCell& cell, const QVector& x) { return satisfies(cell, x, true); }

}  // namespace tsep::detail
