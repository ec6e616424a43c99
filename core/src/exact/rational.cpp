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

Q dot(std::span<const double> a, std::span<const Q> x) {
  Q s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] != 0.0 && sgn(x[i]) != 0) s += Q(a[i]) * x[i];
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

std::optional<QVector> solve_any(const QMatrix& m, const QVector& rhs, int num_cols) {
  if (rhs.size() != m.size()) throw std::invalid_argument("solve_any: rhs size differs");
  Echelon e = bareiss(integer_rows(m, &rhs, num_cols), num_cols);
  const std::size_t rank = e.pivot_cols.size();
  for (std::size_t r = rank; r < e.a.size(); ++r) {
    if (sgn(e.a[r][num_cols]) != 0) return std::nullopt;  // 0 = non-zero: inconsistent
  }
  return back_substitute(e, num_cols, QVector(num_cols, Q(0)), true);
}

std::optional<QVector> nullspace_vector(const QMatrix& m, int num_cols) {
  Echelon e = bareiss(integer_rows(m, nullptr, num_cols), num_cols);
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

namespace {
using u64 = std::uint64_t;
__extension__ typedef unsigned __int128 u128;

u64 mul_mod(u64 a, u64 b, u64 p) {
  const u128 t = static_cast<u128>(a) * b;
  if (p == kRankPrime) {
    // Mersenne reduction: 2^61 = 1 (mod p), so fold the high bits onto the low ones.
    u64 r = static_cast<u64>(t & kRankPrime) + static_cast<u64>(t >> 61);
    r = (r & kRankPrime) + (r >> 61);
    return r >= p ? r - p : r;
  }
  return static_cast<u64>(t % p);
}

u64 pow_mod(u64 a, u64 e, u64 p) {
  u64 r = 1;
  while (e) {
    if (e & 1) r = mul_mod(r, a, p);
    a = mul_mod(a, a, p);
    e >>= 1;
  }
  return r;
}

// unsigned long is 64 bits on the LP64 targets tsep supports.
static_assert(sizeof(unsigned long) == 8);
u64 z_mod(const Z& z, u64 p) { return mpz_fdiv_ui(z.get_mpz_t(), p); }
}  // namespace

int rank_mod_p(const QMatrix& m, int num_cols, std::uint64_t p) {
  const int k = static_cast<int>(m.size());
  std::vector<std::vector<u64>> a(k, std::vector<u64>(num_cols));
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < num_cols; ++j) {
      if (sgn(m[i][j]) == 0) continue;
      u64 den = z_mod(m[i][j].get_den(), p);
      if (den == 0) throw std::domain_error("rank_mod_p: denominator divisible by p");
      a[i][j] = mul_mod(z_mod(m[i][j].get_num(), p), pow_mod(den, p - 2, p), p);
    }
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
    const u64 inv = pow_mod(a[row][col], p - 2, p);
    for (int i = row + 1; i < k; ++i) {
      if (a[i][col] == 0) continue;
      const u64 f = mul_mod(a[i][col], inv, p);
      for (int j = col; j < num_cols; ++j) {
        if (a[row][j] == 0) continue;
        const u64 s = mul_mod(f, a[row][j], p);
        a[i][j] = a[i][j] >= s ? a[i][j] - s : a[i][j] + p - s;
      }
    }
    ++row;
  }
  return row;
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

std::string to_string(const Q& q) { return q.get_str(); }

}  // namespace tsep::detail
