#include "exact/rational.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tsep::detail {

Q to_rational(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("to_rational: value is not finite");
  Q q(v);  // mpq_set_d is exact for finite doubles
  return q;
}

double to_double(const Q& q) { return q.get_d(); }

Q dot(std::span<const Q> a, std::span<const Q> x) {
  Q s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (sgn(a[i]) != 0 && sgn(x[i]) != 0) s += a[i] * x[i];
  }
  return s;
}

namespace {

// Row i of [M | rhs] multiplied by the lcm of its denominators: an integer row with the same
// solution set. width = num_cols (+1 when rhs is present).
std::vector<std::vector<Z>> integer_rows(const QMatrix& m, const QVector* rhs, int num_cols) {
  const int width = num_cols + (rhs ? 1 : 0);
  std::vector<std::vector<Z>> rows(m.size(), std::vector<Z>(width));
  for (std::size_t i = 0; i < m.size(); ++i) {
    Z l = 1;
    for (int j = 0; j < num_cols; ++j)
      mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), m[i][j].get_den_mpz_t());
    if (rhs) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), (*rhs)[i].get_den_mpz_t());
    for (int j = 0; j < num_cols; ++j) {
      rows[i][j] = m[i][j].get_num() * (l / m[i][j].get_den());
    }
    if (rhs) rows[i][num_cols] = (*rhs)[i].get_num() * (l / (*rhs)[i].get_den());
  }
  return rows;
}

struct Echelon {
  std::vector<std::vector<Z>> a;  // fraction-free echelon form
  std::vector<int> pivot_cols;    // pivot column of echelon row r
};

// Fraction-free Gaussian elimination (Bareiss) over the first num_cols columns; the columns
// after them (the right-hand side) are carried along. Every entry stays an integer minor, so
// the division by the previous pivot is exact.
Echelon bareiss(std::vector<std::vector<Z>> a, int num_cols) {
  Echelon e;
  const int k = static_cast<int>(a.size());
  const int width = a.empty() ? num_cols : static_cast<int>(a[0].size());
  Z prev = 1;
  Z t;
  int row = 0;
  for (int col = 0; col < num_cols && row < k; ++col) {
    int piv = -1;
    // Prefer the shortest non-zero entry as pivot: smaller numbers, same exactness.
    std::size_t best = 0;
    for (int i = row; i < k; ++i) {
      if (sgn(a[i][col]) != 0) {
        std::size_t sz = mpz_sizeinbase(a[i][col].get_mpz_t(), 2);
        if (piv < 0 || sz < best) {
          piv = i;
          best = sz;
        }
      }
    }
    if (piv < 0) continue;
    std::swap(a[row], a[piv]);
    const Z& p = a[row][col];
    for (int i = row + 1; i < k; ++i) {
      Z& f = a[i][col];
      for (int j = col + 1; j < width; ++j) {
        // a[i][j] = (p * a[i][j] - f * a[row][j]) / prev
        mpz_mul(t.get_mpz_t(), p.get_mpz_t(), a[i][j].get_mpz_t());
        mpz_submul(t.get_mpz_t(), f.get_mpz_t(), a[row][j].get_mpz_t());
        mpz_divexact(a[i][j].get_mpz_t(), t.get_mpz_t(), prev.get_mpz_t());
      }
      f = 0;
    }
    prev = p;
    e.pivot_cols.push_back(col);
    ++row;
  }
  e.a = std::move(a);
  return e;
}

// Back-substitution on the echelon form: pivot variables from the rows, free variables given.
QVector back_substitute(const Echelon& e, int num_cols, QVector x, bool with_rhs) {
  for (int r = static_cast<int>(e.pivot_cols.size()) - 1; r >= 0; --r) {
    const int c = e.pivot_cols[r];
    Q s = with_rhs ? Q(e.a[r][num_cols]) : Q(0);
    for (int j = c + 1; j < num_cols; ++j) {
      if (sgn(e.a[r][j]) != 0 && sgn(x[j]) != 0) s -= Q(e.a[r][j]) * x[j];
    }
    x[c] = s / Q(e.a[r][c]);
  }
  return x;
}

}  // namespace

namespace {

using u64d = std::uint64_t;
__extension__ typedef unsigned __int128 u128d;

// t mod p; for the Mersenne prime 2^61 - 1 by folding (2^61 = 1 mod p) instead of a 128-bit
// division, which dominated the lifting loop.
u64d reduce_d(u128d t, u64d p) {
  if (p == kRankPrime) {
    const u128d r = (t & kRankPrime) + (t >> 61);
    u64d r2 = static_cast<u64d>(r & kRankPrime) + static_cast<u64d>(r >> 61);
    while (r2 >= p) r2 -= p;
    return r2;
  }
  return static_cast<u64d>(t % p);
}
u64d mulmod_d(u64d a, u64d b, u64d p) { return reduce_d(static_cast<u128d>(a) * b, p); }
u64d powmod_d(u64d a, u64d e, u64d p) {
  u64d r = 1;
  while (e) {
    if (e & 1) r = mulmod_d(r, a, p);
    a = mulmod_d(a, a, p);
    e >>= 1;
  }
  return r;
}

// Inverse of the k x k matrix a modulo p (Gauss-Jordan); false when singular modulo p.
bool inverse_mod_p(const std::vector<std::vector<Z>>& a, int k, u64d p,
                   std::vector<std::vector<u64d>>& inv) {
  std::vector<std::vector<u64d>> w(k, std::vector<u64d>(2 * k, 0));
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) w[i][j] = mpz_fdiv_ui(a[i][j].get_mpz_t(), p);
    w[i][k + i] = 1;
  }
  for (int c = 0; c < k; ++c) {
    int piv = -1;
    for (int i = c; i < k; ++i) {
      if (w[i][c] != 0) {
        piv = i;
        break;
      }
    }
    if (piv < 0) return false;
    std::swap(w[c], w[piv]);
    const u64d iv = powmod_d(w[c][c], p - 2, p);
    for (u64d& v : w[c]) v = mulmod_d(v, iv, p);
    for (int i = 0; i < k; ++i) {
      if (i == c || w[i][c] == 0) continue;
      const u64d f = w[i][c];
      for (int j = c; j < 2 * k; ++j) {
        if (w[c][j] == 0) continue;
        const u64d s = mulmod_d(f, w[c][j], p);
        w[i][j] = w[i][j] >= s ? w[i][j] - s : w[i][j] + p - s;
      }
    }
  }
  inv.assign(k, std::vector<u64d>(k));
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) inv[i][j] = w[i][k + j];
  }
  return true;
}

// n/d with |n|, d <= bound and n = d x (mod m), or false (half-extended Euclid).
bool rational_reconstruct(const Z& x, const Z& m, const Z& bound, Z& n, Z& d) {
  Z r0 = m, r1 = x, t0 = 0, t1 = 1, q, tmp;
  mpz_fdiv_r(r1.get_mpz_t(), r1.get_mpz_t(), m.get_mpz_t());
  while (r1 > bound) {
    mpz_fdiv_q(q.get_mpz_t(), r0.get_mpz_t(), r1.get_mpz_t());
    tmp = r0 - q * r1;
    r0 = r1;
    r1 = tmp;
    tmp = t0 - q * t1;
    t0 = t1;
    t1 = tmp;
  }
  n = r1;
  d = t1;
  if (sgn(d) < 0) {
    n = -n;
    d = -d;
  }
  if (sgn(d) == 0 || d > bound) return false;
  Z g;
  mpz_gcd(g.get_mpz_t(), n.get_mpz_t(), d.get_mpz_t());
  return g == 1;
}

// Dixon's p-adic lifting for a square non-singular integer system A x = b: one inverse modulo
// p, then O(k^2) word-sized work per p-adic digit and a rational reconstruction. Far cheaper
// than fraction-free elimination for large k, where the entries of the Bareiss matrix grow to
// the size of the determinant. nullopt when A is singular modulo the primes tried (the caller
// falls back to elimination).
std::optional<QVector> solve_dixon(const std::vector<std::vector<Z>>& a, const std::vector<Z>& b) {
  const int k = static_cast<int>(a.size());
  // Primes below 2^62 (p^2 must fit the 128-bit products; mpz_*_ui take 64-bit operands).
  constexpr u64d kPrimes[] = {kRankPrime, 4611686018427387847ULL, 4611686018427387817ULL};
  u64d p = 0;
  std::vector<std::vector<u64d>> inv;
  for (u64d cand : kPrimes) {
    if (inverse_mod_p(a, k, cand, inv)) {
      p = cand;
      break;
    }
  }
  if (p == 0) return std::nullopt;
  // Hadamard bound: |det| and every Cramer numerator are at most prod of row norms (with b).
  double log2_h = 0.0, log2_b = 0.0;
  for (int i = 0; i < k; ++i) {
    double mx = 0.0;
    for (int j = 0; j < k; ++j) {
      const double l = static_cast<double>(mpz_sizeinbase(a[i][j].get_mpz_t(), 2));
      if (sgn(a[i][j]) != 0) mx = std::max(mx, l);
    }
    log2_h += mx + 0.5 * std::log2(static_cast<double>(k) + 1.0);
    if (sgn(b[i]) != 0) {
      log2_b = std::max(log2_b, static_cast<double>(mpz_sizeinbase(b[i].get_mpz_t(), 2)));
    }
  }
  const double needed_bits = 2.0 * (log2_h + log2_b) + 4.0;
  const int max_steps = static_cast<int>(needed_bits / 61.0) + 2;

  std::vector<Z> r = b;
  std::vector<Z> acc(k, Z(0));
  Z pk = 1;
  std::vector<u64d> rm(k), xi(k);
  int next_try = 4;
  for (int step = 1; step <= max_steps; ++step) {
    for (int i = 0; i < k; ++i) rm[i] = mpz_fdiv_ui(r[i].get_mpz_t(), p);
    for (int i = 0; i < k; ++i) {
      u128d s = 0;
      for (int j = 0; j < k; ++j) {
        s += static_cast<u128d>(inv[i][j]) * rm[j];
        // Reduce before the 128-bit sum can overflow (each product < 2^124).
        if ((j & 7) == 7) s = reduce_d(s, p);
      }
      xi[i] = reduce_d(s, p);
    }
    for (int i = 0; i < k; ++i) {
      for (int j = 0; j < k; ++j) {
        if (xi[j] != 0 && sgn(a[i][j]) != 0) {
          mpz_submul_ui(r[i].get_mpz_t(), a[i][j].get_mpz_t(), xi[j]);
        }
      }
      mpz_divexact_ui(r[i].get_mpz_t(), r[i].get_mpz_t(), p);
    }
    for (int i = 0; i < k; ++i) mpz_addmul_ui(acc[i].get_mpz_t(), pk.get_mpz_t(), xi[i]);
    pk *= p;
    if (step != next_try && step != max_steps) continue;
    next_try *= 2;
    // Reconstruct with a common denominator, then verify A n = D b exactly.
    Z bound;
    mpz_fdiv_q_2exp(bound.get_mpz_t(), pk.get_mpz_t(), 1);
    mpz_sqrt(bound.get_mpz_t(), bound.get_mpz_t());
    Z den = 1, half = pk / 2;
    std::vector<Z> num(k);
    bool ok = true;
    for (int i = 0; i < k && ok; ++i) {
      Z y = (acc[i] * den) % pk;
      if (sgn(y) < 0) y += pk;
      if (y > half) y -= pk;
      if (abs(y) <= bound) {
        num[i] = y;
        continue;
      }
      Z n, d;
      if (!rational_reconstruct(y, pk, bound, n, d)) {
        ok = false;
        break;
      }
      for (int t = 0; t < i; ++t) num[t] *= d;
      den *= d;
      num[i] = n;
    }
    if (!ok) continue;
    bool verified = true;
    Z s;
    for (int i = 0; i < k && verified; ++i) {
      s = 0;
      for (int j = 0; j < k; ++j) {
        if (sgn(a[i][j]) != 0 && sgn(num[j]) != 0) {
          mpz_addmul(s.get_mpz_t(), a[i][j].get_mpz_t(), num[j].get_mpz_t());
        }
      }
      verified = s == den * b[i];
    }
    if (!verified) continue;
    QVector x(k);
    for (int i = 0; i < k; ++i) {
      x[i] = Q(num[i], den);
      x[i].canonicalize();
    }
    return x;
  }
  return std::nullopt;
}

}  // namespace

std::optional<QVector> solve_any(const QMatrix& m, const QVector& rhs, int num_cols) {
  if (rhs.size() != m.size()) throw std::invalid_argument("solve_any: rhs size differs");
  auto rows = integer_rows(m, &rhs, num_cols);
  if (static_cast<int>(m.size()) == num_cols && num_cols >= kDixonThreshold) {
    std::vector<std::vector<Z>> a(num_cols);
    std::vector<Z> b(num_cols);
    for (int i = 0; i < num_cols; ++i) {
      b[i] = rows[i][num_cols];
      a[i].assign(rows[i].begin(), rows[i].begin() + num_cols);
    }
    if (auto x = solve_dixon(a, b)) return x;
  }
  Echelon e = bareiss(std::move(rows), num_cols);
  const std::size_t rank = e.pivot_cols.size();
  for (std::size_t r = rank; r < e.a.size(); ++r) {
    if (sgn(e.a[r][num_cols]) != 0) return std::nullopt;  // 0 = non-zero: inconsistent
  }
  return back_substitute(e, num_cols, QVector(num_cols, Q(0)), true);
}

namespace {
// Pivot rows and columns of an echelon form modulo p (original row indices).
void pivots_mod_p(const std::vector<std::vector<Z>>& rows, int num_cols, u64d p,
                  std::vector<int>& prow, std::vector<int>& pcol) {
  const int k = static_cast<int>(rows.size());
  std::vector<std::vector<u64d>> a(k, std::vector<u64d>(num_cols));
  std::vector<int> orig(k);
  for (int i = 0; i < k; ++i) {
    orig[i] = i;
    for (int j = 0; j < num_cols; ++j) a[i][j] = mpz_fdiv_ui(rows[i][j].get_mpz_t(), p);
  }
  int row = 0;
  for (int col = 0; col < num_cols && row < k; ++col) {
    int piv = -1;
    for (int i = row; i < k; ++i) {
      if (a[i][col] != 0) {
        piv = i;
        break;
      }
    }
    if (piv < 0) continue;
    std::swap(a[row], a[piv]);
    std::swap(orig[row], orig[piv]);
    const u64d inv = powmod_d(a[row][col], p - 2, p);
    for (int i = row + 1; i < k; ++i) {
      if (a[i][col] == 0) continue;
      const u64d f = mulmod_d(a[i][col], inv, p);
      for (int j = col; j < num_cols; ++j) {
        if (a[row][j] == 0) continue;
        const u64d t = mulmod_d(f, a[row][j], p);
        a[i][j] = a[i][j] >= t ? a[i][j] - t : a[i][j] + p - t;
      }
    }
    prow.push_back(orig[row]);
    pcol.push_back(col);
    ++row;
  }
}
}  // namespace

std::optional<QVector> nullspace_vector(const QMatrix& m, int num_cols) {
  auto rows = integer_rows(m, nullptr, num_cols);
  if (static_cast<int>(rows.size()) >= kDixonThreshold) {
    // Large systems: pivots modulo p, then one square solve by Dixon lifting for the free
    // column set to 1; the candidate is accepted only if it annihilates every row exactly.
    std::vector<int> prow, pcol;
    pivots_mod_p(rows, num_cols, kRankPrime, prow, pcol);
    const int r = static_cast<int>(pcol.size());
    if (r < num_cols) {
      std::vector<char> is_p(num_cols, 0);
      for (int c : pcol) is_p[c] = 1;
      int f = 0;
      while (is_p[f]) ++f;
      std::vector<std::vector<Z>> a(r, std::vector<Z>(r));
      std::vector<Z> b(r);
      for (int i = 0; i < r; ++i) {
        for (int j = 0; j < r; ++j) a[i][j] = rows[prow[i]][pcol[j]];
        b[i] = -rows[prow[i]][f];
      }
      std::optional<QVector> y = r == 0 ? std::optional<QVector>(QVector{}) : solve_dixon(a, b);
      if (y) {
        QVector x(num_cols, Q(0));
        x[f] = 1;
        for (int j = 0; j < r; ++j) x[pcol[j]] = (*y)[j];
        // Check against every (integer-scaled) row with one common denominator: no gcds.
        const ScaledVector sx = to_scaled(x);
        bool ok = true;
        Z acc;
        for (std::size_t i = 0; i < rows.size() && ok; ++i) {
          acc = 0;
          for (int j = 0; j < num_cols; ++j) {
            if (sgn(rows[i][j]) != 0 && sgn(sx.num[j]) != 0) {
              mpz_addmul(acc.get_mpz_t(), rows[i][j].get_mpz_t(), sx.num[j].get_mpz_t());
            }
          }
          ok = sgn(acc) == 0;
        }
        if (ok) return x;
      }
    }
  }
  Echelon e = bareiss(std::move(rows), num_cols);
  std::vector<char> is_pivot(num_cols, 0);
  for (int c : e.pivot_cols) is_pivot[c] = 1;
  int free_col = -1;
  for (int c = 0; c < num_cols; ++c) {
    if (!is_pivot[c]) {
      free_col = c;
      break;
    }
  }
  if (free_col < 0) return std::nullopt;
  QVector x(num_cols, Q(0));
  x[free_col] = 1;
  return back_substitute(e, num_cols, std::move(x), false);
}

int rank_mod_p(const QMatrix& m, int num_cols, std::uint64_t p) {
  // The rows scaled to integers have the same rational rank, and the rank of an integer
  // matrix modulo p never exceeds it.
  std::vector<int> prow, pcol;
  pivots_mod_p(integer_rows(m, nullptr, num_cols), num_cols, p, prow, pcol);
  return static_cast<int>(pcol.size());
}

QVector primitive_integer_vector(const QVector& x) {
  Z l = 1;
  for (const Q& v : x) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), v.get_den_mpz_t());
  std::vector<Z> n(x.size());
  Z g = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    n[i] = x[i].get_num() * (l / x[i].get_den());
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), n[i].get_mpz_t());
  }
  if (sgn(g) == 0) return x;
  QVector out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = Q(Z(n[i] / g));
  return out;
}

ScaledVector to_scaled(const QVector& x) {
  ScaledVector s;
  s.den = 1;
  for (const Q& v : x) {
    if (v.get_den() != s.den) mpz_lcm(s.den.get_mpz_t(), s.den.get_mpz_t(), v.get_den_mpz_t());
  }
  s.num.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i].get_den() == s.den) {
      s.num[i] = x[i].get_num();
    } else {
      mpz_divexact(s.num[i].get_mpz_t(), s.den.get_mpz_t(), x[i].get_den_mpz_t());
      s.num[i] *= x[i].get_num();
    }
  }
  return s;
}

std::string to_string(const Q& q) { return q.get_str(); }

}  // namespace tsep::detail
