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

// The integer solutions y of A y = beta (A m x n integer): y = base + sum_k z_k kernel[k] for
// integer z. Column echelon form by unimodular column operations (extended gcd), applied to an
// identity U alongside, so that A U is lower trapezoidal; nullopt when there is no integer
// solution.
struct IntLattice {
  std::vector<Z> base;
  std::vector<std::vector<Z>> kernel;
};

std::optional<IntLattice> integer_solutions(std::vector<std::vector<Z>> a,
                                            const std::vector<Z>& beta, int n) {
  const int m = static_cast<int>(a.size());
  std::vector<std::vector<Z>> u(n, std::vector<Z>(n, Z(0)));
  for (int i = 0; i < n; ++i) u[i][i] = 1;
  std::vector<int> pivot(m, -1);
  int rank = 0;
  auto combine = [&](std::vector<std::vector<Z>>& mat, int p, int j, const Z& s, const Z& t,
                     const Z& ag, const Z& bg) {
    for (auto& row : mat) {
      const Z x = row[p], y = row[j];
      row[p] = s * x + t * y;
      row[j] = ag * y - bg * x;
    }
  };
  for (int r = 0; r < m && rank < n; ++r) {
    for (int j = rank + 1; j < n; ++j) {
      if (sgn(a[r][j]) == 0) continue;
      Z g, s, t;
      mpz_gcdext(g.get_mpz_t(), s.get_mpz_t(), t.get_mpz_t(), a[r][rank].get_mpz_t(),
                 a[r][j].get_mpz_t());
      const Z ag = a[r][rank] / g, bg = a[r][j] / g;  // exact divisions
      combine(a, rank, j, s, t, ag, bg);
      combine(u, rank, j, s, t, ag, bg);
    }
    if (sgn(a[r][rank]) != 0) {
      pivot[r] = rank;
      ++rank;
    }
  }
  std::vector<Z> z(n, Z(0));
  for (int r = 0; r < m; ++r) {
    Z rest = beta[r];
    const int upto = pivot[r] >= 0 ? pivot[r] : rank;
    for (int c = 0; c < upto; ++c) rest -= a[r][c] * z[c];
    if (pivot[r] >= 0) {
      if (!mpz_divisible_p(rest.get_mpz_t(), a[r][pivot[r]].get_mpz_t())) return std::nullopt;
      z[pivot[r]] = rest / a[r][pivot[r]];
    } else if (sgn(rest) != 0) {
      return std::nullopt;
    }
  }
  IntLattice l;
  l.base.assign(n, Z(0));
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < rank; ++c) l.base[i] += u[i][c] * z[c];
  }
  for (int c = rank; c < n; ++c) {
    std::vector<Z> col(n);
    for (int i = 0; i < n; ++i) col[i] = u[i][c];
    l.kernel.push_back(std::move(col));
  }
  return l;
}

Z round_q(const Q& v) {
  const Q h = v + Q(1, 2);
  Z f;
  mpz_fdiv_q(f.get_mpz_t(), h.get_num_mpz_t(), h.get_den_mpz_t());
  return f;
}

// Points x = y / 2^g with y integer, every row of `on` holding as an equality exactly (right-hand
// sides zero unless use_rhs), nearest the guide; the candidates (nearest and a small
// neighbourhood in the lattice) that satisfy the whole cell exactly, in order.
std::optional<QVector> lattice_point(const ExactCell& cell, const std::vector<int>& on,
                                     const std::vector<double>& guide, int g, bool use_rhs) {
  const int n = cell.dimension;
  const Z unit = Z(1) << g;
  std::vector<std::vector<Z>> a;
  std::vector<Z> beta;
  for (int idx : on) {
    const ExactCellRow& r = cell.rows[idx];
    Z l = 1;
    for (const auto& [j, v] : r.entries) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), v.get_den_mpz_t());
    std::vector<Z> row(n, Z(0));
    for (const auto& [j, v] : r.entries) row[j] += Z(v * Q(l));
    if (std::all_of(row.begin(), row.end(), [](const Z& x) { return sgn(x) == 0; })) continue;
    const Q b = use_rhs ? Q(r.b * Q(l) * Q(unit)) : Q(0);
    if (b.get_den() != 1) return std::nullopt;  // no grid point of this size on the row
    a.push_back(std::move(row));
    beta.push_back(b.get_num());
  }
  const auto lat = integer_solutions(std::move(a), beta, n);
  if (!lat) return std::nullopt;
  const int k = static_cast<int>(lat->kernel.size());
  // The nearest lattice point in the least-squares sense: (K^T K) z = K^T (T - base).
  QVector rest(n);
  for (int i = 0; i < n; ++i) rest[i] = to_rational(guide[i]) * Q(unit) - Q(lat->base[i]);
  QVector zq(k, Q(0));
  if (k > 0) {
    QMatrix gram(k, QVector(k, Q(0)));
    QVector h(k, Q(0));
    for (int p = 0; p < k; ++p) {
      for (int q = 0; q < k; ++q) {
        Z s = 0;
        for (int i = 0; i < n; ++i) s += lat->kernel[p][i] * lat->kernel[q][i];
        gram[p][q] = Q(s);
      }
      for (int i = 0; i < n; ++i) h[p] += Q(lat->kernel[p][i]) * rest[i];
    }
    const auto sol = solve_any(gram, h, k);
    if (!sol) return std::nullopt;
    zq = *sol;
  }
  std::vector<std::vector<Z>> candidates;
  std::vector<Z> zr(k);
  for (int p = 0; p < k; ++p) zr[p] = round_q(zq[p]);
  candidates.push_back(zr);
  if (k <= 4) {
    for (int mask = 1; mask < (1 << k); ++mask) {  // the other corners of the unit cube around zq
      std::vector<Z> c(k);
      for (int p = 0; p < k; ++p) {
        Z f;
        mpz_fdiv_q(f.get_mpz_t(), zq[p].get_num_mpz_t(), zq[p].get_den_mpz_t());
        c[p] = (mask >> p & 1) ? Z(f + 1) : f;
      }
      if (c != zr) candidates.push_back(std::move(c));
    }
  }
  for (int p = 0; p < k; ++p) {
    for (int d : {-1, 1}) {
      std::vector<Z> c = zr;
      c[p] += d;
      candidates.push_back(std::move(c));
    }
  }
  for (const std::vector<Z>& c : candidates) {
    QVector x(n);
    for (int i = 0; i < n; ++i) {
      Z y = lat->base[i];
      for (int p = 0; p < k; ++p) y += c[p] * lat->kernel[p][i];
      x[i] = Q(y) / Q(unit);
    }
    if (satisfies(cell, x, use_rhs)) return x;
  }
  return std::nullopt;
}

// Slack of row r at x (a.x - b, or a.x for the recession cone).
Q slack(const ExactCellRow& r, const QVector& x, bool use_rhs) {
  Q s = use_rhs ? Q(-r.b) : Q(0);
  for (const auto& [j, a] : r.entries) s += a * x[j];
  return s;
}

// The most interior point (direction) of the cell with the rows of `on` as equalities: maximise
// t with a.x >= b + t |a|_max on the other >= rows, in a box around the centre (float; a guide).
std::optional<std::vector<double>> guide_within(const ExactCell& cell, const std::vector<char>& on,
                                                const QVector& centre, bool use_rhs) {
  const int n = cell.dimension;
  LinearProgram lp(n + 1);
  double largest = 0.0;
  for (const Q& v : centre) largest = std::max(largest, std::abs(to_double(v)));
  const double radius = use_rhs ? 1.0 + 2.0 * largest : 1.0;
  for (int a = 0; a < n; ++a) {
    const double c = use_rhs ? to_double(centre[a]) : 0.0;
    lp.set_bounds(a, c - radius, c + radius);
  }
  lp.set_bounds(n, 0.0, 1.0);
  for (std::size_t idx = 0; idx < cell.rows.size(); ++idx) {
    const ExactCellRow& r = cell.rows[idx];
    if (r.entries.empty()) continue;
    const Q b = use_rhs ? r.b : Q(0);
    if (on[idx]) {
      lp.add_row_q(r.entries, LpSense::kEqual, b);
      continue;
    }
    Q biggest = 0;
    for (const auto& [j, a] : r.entries) biggest = std::max(biggest, Q(abs(a)));
    std::vector<std::pair<int, Q>> e;
    for (const auto& [j, a] : r.entries) e.emplace_back(j, Q(a / biggest));
    e.emplace_back(n, Q(-1));
    lp.add_row_q(e, LpSense::kGreaterEqual, Q(b / biggest));
  }
  std::vector<double> c(n + 1, 0.0);
  c[n] = 1.0;
  lp.set_objective(c, true);
  if (lp.solve() != LpStatus::kOptimal) return std::nullopt;
  std::vector<double> y = lp.primal();
  y.resize(n);
  return y;
}

// Lattice points for the rows of `on`: guided by the most interior point within them, then by
// the centre itself; grids g in `grids`.
std::optional<QVector> on_lattice(const ExactCell& cell, const std::vector<char>& on,
                                  const QVector& centre, bool use_rhs,
                                  const std::vector<int>& grids) {
  std::vector<int> idx;
  for (std::size_t r = 0; r < cell.rows.size(); ++r) {
    if (on[r]) idx.push_back(static_cast<int>(r));
  }
  std::vector<std::vector<double>> guides;
  if (auto gd = guide_within(cell, on, centre, use_rhs)) guides.push_back(std::move(*gd));
  std::vector<double> c(centre.size());
  for (std::size_t i = 0; i < centre.size(); ++i) c[i] = to_double(centre[i]);
  guides.push_back(std::move(c));
  for (const auto& gd : guides) {
    for (int g : grids) {
      if (auto x = lattice_point(cell, idx, gd, g, use_rhs)) return x;
    }
  }
  return std::nullopt;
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

bool doubles_only(const QVector& x) {
  return std::all_of(x.begin(), x.end(), [](const Q& v) { return to_rational(to_double(v)) == v; });
}

}  // namespace

std::optional<QVector> double_direction(const ExactCell& cell, const QVector& hint) {
  if (auto d = interior(cell, hint, false)) return d;
  // Implicit equalities that are not simple (e.g. 3(x_a - x_b) + 4(y_a - y_b) = 0): the integer
  // directions exactly on the rows the hint is tight at, near the hint scaled to 2^g, checked
  // exactly (integers below 2^53 are doubles).
  if (!satisfies(cell, hint, false)) return std::nullopt;
  std::vector<char> on(cell.rows.size(), 0);
  for (std::size_t r = 0; r < cell.rows.size(); ++r) {
    on[r] = cell.rows[r].type == RowType::kEqual || sgn(slack(cell.rows[r], hint, false)) == 0;
  }
  Q largest = 0;
  for (const Q& v : hint) largest = std::max(largest, Q(abs(v)));
  if (sgn(largest) == 0) return std::nullopt;
  QVector unit_hint(hint.size());
  for (std::size_t i = 0; i < hint.size(); ++i) unit_hint[i] = hint[i] / largest;
  // Integer points y (g = 0) near 2^e times the guide: the guide is scaled here.
  std::vector<std::vector<double>> guides;
  if (auto gd = guide_within(cell, on, unit_hint, false)) guides.push_back(std::move(*gd));
  std::vector<double> uh(hint.size());
  for (std::size_t i = 0; i < hint.size(); ++i) uh[i] = to_double(unit_hint[i]);
  guides.push_back(std::move(uh));
  std::vector<int> idx;
  for (std::size_t r = 0; r < cell.rows.size(); ++r) {
    if (on[r]) idx.push_back(static_cast<int>(r));
  }
  for (const auto& gd : guides) {
    for (int e : {8, 16, 24, 32, 40}) {
      std::vector<double> scaled(gd.size());
      for (std::size_t i = 0; i < gd.size(); ++i) scaled[i] = std::ldexp(gd[i], e);
      auto d = lattice_point(cell, idx, scaled, 0, false);
      if (d && doubles_only(*d)) return primitive_integer_vector(*d);
    }
  }
  return std::nullopt;
}

std::optional<QVector> grid_point(const ExactCell& cell, const QVector& witness, int max_g,
                                  long* lp_solves) {
  const int n = cell.dimension;
  if (!satisfies(cell, witness, true)) return std::nullopt;
  std::vector<int> grids;
  for (int g = 0; g <= max_g; g += 4) grids.push_back(g);
  if (grids.back() != max_g) grids.push_back(max_g);
  // Rows tight at the witness are candidates for implicit equalities; a row is loose once an
  // exact point of the cell has positive slack on it. The loose witnesses' centroid is a point
  // of the cell with positive slack on every loose row (exact).
  std::vector<char> on(cell.rows.size(), 0), loose(cell.rows.size(), 0);
  for (std::size_t r = 0; r < cell.rows.size(); ++r) {
    if (cell.rows[r].type == RowType::kEqual) {
      on[r] = 1;
    } else {
      loose[r] = sgn(slack(cell.rows[r], witness, true)) > 0;
    }
  }
  QVector centre = witness;
  int points = 1;
  std::optional<LinearProgram> lp;
  for (std::size_t r = 0; r < cell.rows.size(); ++r) {
    if (on[r] || loose[r]) continue;
    if (!lp) {
      lp.emplace(n);
      double largest = 0.0;
      for (const Q& v : witness) largest = std::max(largest, std::abs(to_double(v)));
      const double radius = 1.0 + 2.0 * largest;
      for (int a = 0; a < n; ++a) {
        const double c = to_double(witness[a]);
        lp->set_bounds(a, c - radius, c + radius);
      }
      for (const ExactCellRow& row : cell.rows) {
        lp->add_row_q(row.entries,
                      row.type == RowType::kEqual ? LpSense::kEqual : LpSense::kGreaterEqual,
                      row.b);
      }
    }
    std::vector<double> c(n, 0.0);
    for (const auto& [j, a] : cell.rows[r].entries) c[j] += to_double(a);
    lp->set_objective(c, true);
    if (lp_solves) ++*lp_solves;
    std::optional<QVector> w;
    if (lp->confirm_feasible(lp->solve(), w) != LpStatus::kOptimal || !w) continue;
    if (!satisfies(cell, *w, true)) continue;
    bool useful = false;
    for (std::size_t q = 0; q < cell.rows.size(); ++q) {
      if (on[q] || loose[q] || sgn(slack(cell.rows[q], *w, true)) <= 0) continue;
      loose[q] = 1;
      useful = true;
    }
    if (useful) {
      for (int a = 0; a < n; ++a) centre[a] += (*w)[a];
      ++points;
    }
  }
  for (int a = 0; a < n; ++a) centre[a] /= Q(points);
  for (std::size_t r = 0; r < cell.rows.size(); ++r) {
    if (!loose[r]) on[r] = 1;
  }
  if (lp_solves) ++*lp_solves;
  if (auto x = on_lattice(cell, on, centre, true, grids)) return x;
  return std::nullopt;
}

std::optional<QVector> double_point(const ExactCell& cell, const QVector& hint) {
  return interior(cell, hint, true);
}

QVector snap_to_grid(const QVector& x, int g) { return snapped(x, g); }

bool in_cell(const ExactCell& cell, const QVector& x) { return satisfies(cell, x, true); }

}  // namespace tsep::detail
