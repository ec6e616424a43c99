#include "exact/exact_simplex.hpp"

#include <stdexcept>

namespace tsep::detail {

std::optional<QVector> exact_feasible_point(int n, const std::vector<ExactRow>& rows,
                                            const std::vector<ExactBounds>& bounds) {
  if (static_cast<int>(bounds.size()) != n) throw std::invalid_argument("exact simplex: bounds");
  // Substitution x_j = off_j + sum_k c_jk y_k with y >= 0:
  //   [l, u]: x = l + y (and y <= u - l as a row);  [l, inf): x = l + y;
  //   (-inf, u]: x = u - y;  free: x = y+ - y-.
  struct Map {
    Q offset;
    int pos = -1, neg = -1;
  };
  std::vector<Map> map(n);
  int ny = 0;
  std::vector<ExactRow> all = rows;
  for (int j = 0; j < n; ++j) {
    const ExactBounds& b = bounds[j];
    if (b.lower && b.upper && *b.lower > *b.upper) return std::nullopt;
    if (b.lower) {
      map[j].offset = *b.lower;
      map[j].pos = ny++;
      if (b.upper) all.push_back({{{j, Q(1)}}, ExactSense::kLessEqual, *b.upper});
    } else if (b.upper) {
      map[j].offset = *b.upper;
      map[j].neg = ny++;
    } else {
      map[j].pos = ny++;
      map[j].neg = ny++;
    }
  }
  const int m = static_cast<int>(all.size());
  // Tableau columns: y (ny), one slack per inequality row, one artificial per row; then rhs.
  int num_slack = 0;
  for (const ExactRow& r : all) num_slack += r.sense != ExactSense::kEqual;
  const int art0 = ny + num_slack;
  const int width = art0 + m + 1;
  const int rhs_col = width - 1;
  std::vector<QVector> t(m, QVector(width, Q(0)));
  std::vector<int> basis(m);
  int slack = ny;
  for (int i = 0; i < m; ++i) {
    const ExactRow& r = all[i];
    Q b = r.rhs;
    for (const auto& [j, a] : r.entries) {
      if (j < 0 || j >= n) throw std::invalid_argument("exact simplex: variable out of range");
      b -= a * map[j].offset;
      if (map[j].pos >= 0) t[i][map[j].pos] += a;
      if (map[j].neg >= 0) t[i][map[j].neg] -= a;
    }
    if (r.sense == ExactSense::kGreaterEqual) t[i][slack++] = -1;
    if (r.sense == ExactSense::kLessEqual) t[i][slack++] = 1;
    t[i][rhs_col] = b;
    if (sgn(b) < 0) {
      for (Q& v : t[i]) v = -v;
    }
    t[i][art0 + i] = 1;
    basis[i] = art0 + i;
  }
  // Phase 1: minimise the sum of artificials. Reduced costs of the objective row.
  QVector obj(width, Q(0));
  for (int i = 0; i < m; ++i) {
    for (int c = 0; c < art0; ++c) obj[c] -= t[i][c];
    obj[rhs_col] -= t[i][rhs_col];
  }
  auto pivot = [&](int r, int c) {
    const Q p = t[r][c];
    for (Q& v : t[r]) v /= p;
    for (int i = 0; i < m; ++i) {
      if (i == r || sgn(t[i][c]) == 0) continue;
      const Q f = t[i][c];
      for (int k = 0; k < width; ++k) {
        if (sgn(t[r][k]) != 0) t[i][k] -= f * t[r][k];
      }
    }
    if (sgn(obj[c]) != 0) {
      const Q f = obj[c];
      for (int k = 0; k < width; ++k) {
        if (sgn(t[r][k]) != 0) obj[k] -= f * t[r][k];
      }
    }
    basis[r] = c;
  };
  for (;;) {
    // Bland's rule: the lowest-index improving column, the lowest-index basic on ties.
    int enter = -1;
    for (int c = 0; c < art0 + m; ++c) {
      if (sgn(obj[c]) < 0) {
        enter = c;
        break;
      }
    }
    if (enter < 0) break;
    int leave = -1;
    Q best;
    for (int i = 0; i < m; ++i) {
      if (sgn(t[i][enter]) <= 0) continue;
      Q ratio = t[i][rhs_col] / t[i][enter];
      if (leave < 0 || ratio < best || (ratio == best && basis[i] < basis[leave])) {
        leave = i;
        best = ratio;
      }
    }
    if (leave < 0) break;  // cannot happen in phase 1 (bounded below by 0)
    pivot(leave, enter);
  }
  if (sgn(obj[rhs_col]) != 0) return std::nullopt;  // minimum sum of artificials > 0
  QVector y(ny, Q(0));
  for (int i = 0; i < m; ++i) {
    if (basis[i] < ny) y[basis[i]] = t[i][rhs_col];
  }
  QVector x(n);
  for (int j = 0; j < n; ++j) {
    x[j] = map[j].offset;
    if (map[j].pos >= 0) x[j] += y[map[j].pos];
    if (map[j].neg >= 0) x[j] -= y[map[j].neg];
  }
  return x;
}

}  // namespace tsep::detail
