// Random cells whose unboundedness is known by construction (benchmark of Table 6.1 and the
// randomised tests of the unboundedness test, Chapter 4).
//
// Header only; needs nothing beyond the standard library (<random>) and tsep/cell.hpp, so that
// tests/core can include it as well as bench/unboundedness.
//
// Every coefficient is a small integer (uniform in [-coeff_max, coeff_max], 9 by default; the
// few rows derived from others stay below a few hundred). Reasons: (1) the cells of the
// benchmark are re-checked in rational arithmetic, whose cost grows with the bit length of the
// coefficients, and random doubles would make the exact re-check measure GMP rather than the
// algorithm; (2) integer data lets the generator make a.u = 0 hold exactly, so that the ground
// truth does not depend on rounding; (3) integers below 2^53 are exact doubles.
//
// Ground truth, with S0 = {u : a.u >= 0 on the >= rows, a.u = 0 on the = rows}; the cell is
// unbounded iff S0 contains some u != 0 (Lemma 9):
//
//  * Unbounded (make_unbounded_cell): a hidden integer u with a pivot coordinate u_k = 1 is
//    drawn first. Every = row, and a chosen share of the >= rows ("tight" rows), is a random row
//    whose entries are then nudged by +-1 (staying in [-coeff_max, coeff_max]) until a.u = 0
//    holds exactly in integers; every other >= row is a random row, negated when a.u < 0. So
//    u != 0 lies in S0 and the cell is unbounded, whatever the rank.
//
//  * Bounded (make_bounded_cell): (i) the = rows alone have rank d (then a.u = 0 for all = rows
//    forces u = 0), or (ii) the >= rows come in groups g_1..g_s, g_{s+1} where g_1..g_s are random
//    and g_{s+1} = -(w_1 g_1 + ... + w_s g_s) with integer weights w_i in [1, max_weight]. So
//    sum_i mu_i g_i = 0 with every mu_i > 0 over all >= rows. For u in S0 each term mu_i g_i.u is
//    >= 0 and they sum to 0, hence g_i.u = 0 for every >= row; u is then orthogonal to every row
//    of the cell, and if all rows together have rank d, u = 0: the cell is bounded. The rank is
//    certified, not assumed: Gaussian elimination modulo the prime 2^31 - 1 (rank mod p never
//    exceeds the rank over Q, so rank mod p = d proves rank d); a rank-deficient draw (rare) is
//    discarded and drawn again. This covers mixed cells such as Table 6.1 row h (400 = rows of
//    rank 400 and 200 >= rows in d = 500: the >= rows have a strictly positive zero combination
//    and, together with the = rows, rank 500, so S0 = {0}). Weights other than 1 keep
//    a_sum = sum of the >= rows away from 0, so step 2 of Table 4.1 does not decide the
//    benchmark cells trivially (max_weight = 1 makes it 0 on purpose).
//
//  * Trap (make_trap_cell): a bounded cell in dimension k < d with rows r_i, pulled back by an
//    integer k x d matrix M whose rows are orthogonal to a hidden u (as above): rows r_i M.
//    S0 contains the null space of M (u among it), so the cell is unbounded, yet every
//    direction makes every row tight; this is the situation in which step 1 of Table 4.1 is not
//    redundant (the a_sum plane alone can miss it, Section 4.1.3).
//
//  * Non-homogeneous (translate_cell): b = A p for an integer point p; the cell contains p and
//    has the same S0, so the truth is unchanged.
//
//  * Empty (make_empty_two_rows, make_empty_combination): a.x >= a.p + 1 together with
//    -a.x >= -a.p; or a row -(sum_i w_i a_i) with right-hand side -(sum_i w_i b_i) + 1 for some
//    rows i with w_i > 0 on >= rows (any sign on = rows): the positive combination of those rows
//    reads 0 >= 1 (a Farkas certificate), so the cell is empty.
//
// Determinism: std::mt19937_64 is specified bit for bit by the standard and the integer
// sampling below is our own (std::uniform_int_distribution is implementation defined), so a
// seed gives the same cell with any standard library.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tsep/cell.hpp"

namespace tsep::bench {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  // Uniform integer in [lo, hi] (rejection sampling, no modulo bias).
  std::int64_t uniform(std::int64_t lo, std::int64_t hi) {
    if (hi < lo) throw std::invalid_argument("Rng::uniform: empty range");
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
    if (span == 0) return static_cast<std::int64_t>(engine_());  // the full 64-bit range
    const std::uint64_t limit = (~std::uint64_t{0}) - ((~std::uint64_t{0}) % span + 1) % span;
    std::uint64_t x;
    do {
      x = engine_();
    } while (x > limit);
    return lo + static_cast<std::int64_t>(x % span);
  }

  // True with probability p (53-bit resolution).
  bool chance(double p) {
    const double x = static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0);
    return x < p;
  }

  // Uniform non-zero integer in [-m, m], m >= 1.
  std::int64_t nonzero(std::int64_t m) {
    const std::int64_t v = uniform(1, m);
    return chance(0.5) ? v : -v;
  }

 private:
  std::mt19937_64 engine_;
};

// SplitMix64 finaliser: derives independent per-cell seeds from (base seed, row, repetition).
inline std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = a + 0x9e3779b97f4a7c15ULL * (b + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

using IntVector = std::vector<std::int64_t>;

struct CellParams {
  int dimension = 1;
  int n_ge = 0;  // rows a.x >= 0
  int n_eq = 0;  // rows a.x = 0
  // Random entries are uniform in [-coeff_max, coeff_max].
  int coeff_max = 9;
  // Unbounded: share of the >= rows made tight (a.u = 0 exactly) for the hidden u.
  double tight_fraction = 0.0;
  // Unbounded: entries of u other than the pivot (u_k = 1) are non-zero in [-direction_max,
  // direction_max], except a share direction_zero_fraction of them set to 0.
  int direction_max = 2;
  double direction_zero_fraction = 0.0;
  // Bounded: the >= rows form groups of about group_size rows with a strictly positive zero
  // combination, weights in [1, max_weight].
  int group_size = 6;
  int max_weight = 2;
};

struct GeneratedCell {
  Cell cell;
  CellVerdict truth = CellVerdict::kBounded;
  // Unbounded: the hidden direction u (a.u >= 0 on >= rows, a.u = 0 on = rows). Else empty.
  IntVector direction;
  // A point of the cell (b = A point); zero for homogeneous cells; empty when truth is kEmpty.
  IntVector point;
  // Bounded: the certified rank modulo 2^31 - 1 (= dimension). Else -1 (not computed).
  int certified_rank = -1;
  // Draws needed to get a certified rank (bounded cells).
  int attempts = 1;
};

namespace detail {

inline constexpr std::uint64_t kPrime = 2147483647ULL;  // 2^31 - 1

inline std::int64_t dot(const IntVector& a, const IntVector& x) {
  std::int64_t s = 0;
  for (std::size_t j = 0; j < a.size(); ++j) s += a[j] * x[j];
  return s;
}

inline IntVector random_row(int d, int coeff_max, Rng& rng) {
  IntVector a(d);
  for (auto& v : a) v = rng.uniform(-coeff_max, coeff_max);
  return a;
}

// Nudges entries of a by +-1 (within [-bound, bound]) until a.u = 0. Needs a coordinate of u
// equal to +-1 among those it may move. False if it got stuck (the caller draws a new row).
inline bool make_orthogonal(IntVector& a, const IntVector& u, int bound, Rng& rng) {
  std::vector<int> support;
  for (int j = 0; j < static_cast<int>(u.size()); ++j) {
    if (u[j] != 0) support.push_back(j);
  }
  if (support.empty()) return false;
  std::int64_t s = dot(a, u);
  long failures = 0;
  const long max_failures = 64L * static_cast<long>(u.size()) + 1000;
  while (s != 0) {
    const int j = support[rng.uniform(0, static_cast<std::int64_t>(support.size()) - 1)];
    const std::int64_t magnitude = std::llabs(u[j]);
    // Moving a_j by delta changes s by delta * u_j; pick the sign that reduces |s|.
    const std::int64_t delta = ((s > 0) == (u[j] > 0)) ? -1 : 1;
    if (magnitude <= std::llabs(s) && std::llabs(a[j] + delta) <= bound) {
      a[j] += delta;
      s += delta * u[j];
    } else if (++failures > max_failures) {
      return false;
    }
  }
  return true;
}

inline IntVector to_int_row(const std::vector<double>& a) {
  IntVector r(a.size());
  for (std::size_t j = 0; j < a.size(); ++j) {
    const double v = a[j];
    if (!(v <= 9.0e15 && v >= -9.0e15) || v != static_cast<double>(static_cast<std::int64_t>(v))) {
      throw std::invalid_argument("random cell: coefficient is not a small integer");
    }
    r[j] = static_cast<std::int64_t>(v);
  }
  return r;
}

inline void shuffle_rows(std::vector<CellRow>& rows, Rng& rng) {
  for (std::size_t i = rows.size(); i > 1; --i) {
    const auto j = static_cast<std::size_t>(rng.uniform(0, static_cast<std::int64_t>(i) - 1));
    std::swap(rows[i - 1], rows[j]);
  }
}

inline CellRow make_row(const IntVector& a, RowType type, std::int64_t b = 0) {
  CellRow r;
  r.a.assign(a.begin(), a.end());
  r.b = static_cast<double>(b);
  r.type = type;
  return r;
}

inline IntVector hidden_direction(const CellParams& p, Rng& rng) {
  IntVector u(p.dimension);
  for (auto& v : u) {
    v = rng.chance(p.direction_zero_fraction) ? 0 : rng.nonzero(p.direction_max);
  }
  u[rng.uniform(0, p.dimension - 1)] = 1;  // the pivot: make_orthogonal can always use it
  return u;
}

// A random row orthogonal to u (redrawn when the nudging gets stuck, which is rare).
inline IntVector orthogonal_row(const IntVector& u, int coeff_max, Rng& rng) {
  for (;;) {
    IntVector a = random_row(static_cast<int>(u.size()), coeff_max, rng);
    if (make_orthogonal(a, u, coeff_max, rng)) return a;
  }
}

inline void check_params(const CellParams& p) {
  if (p.dimension < 1 || p.n_ge < 0 || p.n_eq < 0 || p.coeff_max < 1 || p.direction_max < 1 ||
      p.group_size < 2 || p.max_weight < 1) {
    throw std::invalid_argument("random cell: bad parameters");
  }
}

}  // namespace detail

// Rank modulo 2^31 - 1 of the rows' coefficient vectors (integers of magnitude < 9e15 required).
// Never exceeds the rank over Q; equal to the dimension it proves full rank.
inline int rank_mod_prime(const Cell& cell) {
  const std::uint64_t p = detail::kPrime;
  const int d = cell.dimension;
  std::vector<std::vector<std::uint64_t>> m;
  m.reserve(cell.rows.size());
  for (const CellRow& row : cell.rows) {
    const IntVector r = detail::to_int_row(row.a);
    std::vector<std::uint64_t> v(d);
    for (int j = 0; j < d; ++j) {
      const std::int64_t x = r[j] % static_cast<std::int64_t>(p);
      v[j] = static_cast<std::uint64_t>(x < 0 ? x + static_cast<std::int64_t>(p) : x);
    }
    m.push_back(std::move(v));
  }
  auto power = [p](std::uint64_t b, std::uint64_t e) {
    std::uint64_t r = 1;
    b %= p;
    while (e > 0) {
      if (e & 1) r = r * b % p;
      b = b * b % p;
      e >>= 1;
    }
    return r;
  };
  int rank = 0;
  const int n = static_cast<int>(m.size());
  for (int col = 0; col < d && rank < n; ++col) {
    int pivot = -1;
    for (int i = rank; i < n; ++i) {
      if (m[i][col] != 0) {
        pivot = i;
        break;
      }
    }
    if (pivot < 0) continue;
    std::swap(m[pivot], m[rank]);
    const std::uint64_t inv = power(m[rank][col], p - 2);
    for (int j = col; j < d; ++j) m[rank][j] = m[rank][j] * inv % p;
    for (int i = rank + 1; i < n; ++i) {
      const std::uint64_t f = m[i][col];
      if (f == 0) continue;
      const std::uint64_t g = p - f;
      std::uint64_t* ri = m[i].data();
      const std::uint64_t* rr = m[rank].data();
      for (int j = col; j < d; ++j) ri[j] = (ri[j] + g * rr[j]) % p;
    }
    ++rank;
  }
  return rank;
}

// Unbounded homogeneous cell with n_ge >= rows and n_eq = rows (any sizes).
inline GeneratedCell make_unbounded_cell(const CellParams& p, Rng& rng) {
  detail::check_params(p);
  GeneratedCell g;
  g.truth = CellVerdict::kUnbounded;
  g.cell.dimension = p.dimension;
  g.direction = detail::hidden_direction(p, rng);
  g.point.assign(p.dimension, 0);
  for (int i = 0; i < p.n_eq; ++i) {
    g.cell.rows.push_back(
        detail::make_row(detail::orthogonal_row(g.direction, p.coeff_max, rng), RowType::kEqual));
  }
  for (int i = 0; i < p.n_ge; ++i) {
    IntVector a;
    if (rng.chance(p.tight_fraction)) {
      a = detail::orthogonal_row(g.direction, p.coeff_max, rng);
    } else {
      a = detail::random_row(p.dimension, p.coeff_max, rng);
      if (detail::dot(a, g.direction) < 0) {
        for (auto& v : a) v = -v;
      }
    }
    g.cell.rows.push_back(detail::make_row(a, RowType::kGreaterEqual));
  }
  detail::shuffle_rows(g.cell.rows, rng);
  return g;
}

// True when make_bounded_cell can build a bounded cell of these sizes.
inline bool bounded_possible(int dimension, int n_ge, int n_eq) {
  if (n_ge <= 1) return n_eq >= dimension;
  return n_ge + n_eq - 1 >= dimension;
}

// Bounded homogeneous cell (see the construction at the top). Throws std::invalid_argument when
// the sizes admit none (bounded_possible false) and std::runtime_error when no draw of full rank
// was found (never seen for random data).
inline GeneratedCell make_bounded_cell(const CellParams& p, Rng& rng) {
  detail::check_params(p);
  const int d = p.dimension;
  if (!bounded_possible(d, p.n_ge, p.n_eq)) {
    throw std::invalid_argument("make_bounded_cell: no bounded cell with d=" + std::to_string(d) +
                                ", n_ge=" + std::to_string(p.n_ge) +
                                ", n_eq=" + std::to_string(p.n_eq));
  }
  // Groups of >= rows: each has size >= 2 (s random rows and their negative combination); the
  // last row of a group depends on the others, so rank <= n_eq + n_ge - groups must stay >= d.
  int groups = 0;
  if (p.n_ge >= 2) {
    const int max_groups = std::min(p.n_ge / 2, p.n_ge + p.n_eq - d);
    groups = std::clamp((p.n_ge + p.group_size - 1) / p.group_size, 1, std::max(1, max_groups));
  }
  for (int attempt = 1; attempt <= 50; ++attempt) {
    GeneratedCell g;
    g.truth = CellVerdict::kBounded;
    g.cell.dimension = d;
    g.point.assign(d, 0);
    g.attempts = attempt;
    for (int i = 0; i < p.n_eq; ++i) {
      g.cell.rows.push_back(
          detail::make_row(detail::random_row(d, p.coeff_max, rng), RowType::kEqual));
    }
    if (groups == 0) {
      for (int i = 0; i < p.n_ge; ++i) {
        g.cell.rows.push_back(
            detail::make_row(detail::random_row(d, p.coeff_max, rng), RowType::kGreaterEqual));
      }
    } else {
      for (int k = 0; k < groups; ++k) {
        // Sizes as equal as possible, each >= 2, summing to n_ge.
        const int size = p.n_ge / groups + (k < p.n_ge % groups ? 1 : 0);
        IntVector last(d, 0);
        for (int i = 0; i + 1 < size; ++i) {
          const IntVector a = detail::random_row(d, p.coeff_max, rng);
          const std::int64_t w = rng.uniform(1, p.max_weight);
          for (int j = 0; j < d; ++j) last[j] -= w * a[j];
          g.cell.rows.push_back(detail::make_row(a, RowType::kGreaterEqual));
        }
        g.cell.rows.push_back(detail::make_row(last, RowType::kGreaterEqual));
      }
    }
    g.certified_rank = rank_mod_prime(g.cell);
    if (g.certified_rank == d) {
      detail::shuffle_rows(g.cell.rows, rng);
      return g;
    }
  }
  throw std::runtime_error("make_bounded_cell: no full-rank draw in 50 attempts");
}

// Unbounded cell whose every direction makes every row tight: a bounded cell of dimension
// sub_dimension (0 < sub_dimension < dimension, sizes as for make_bounded_cell) pulled back by
// an integer sub_dimension x dimension matrix M with entries in [-2, 2] and M u = 0.
inline GeneratedCell make_trap_cell(const CellParams& p, int sub_dimension, Rng& rng) {
  detail::check_params(p);
  if (sub_dimension < 1 || sub_dimension >= p.dimension) {
    throw std::invalid_argument("make_trap_cell: need 0 < sub_dimension < dimension");
  }
  CellParams sub = p;
  sub.dimension = sub_dimension;
  const GeneratedCell inner = make_bounded_cell(sub, rng);
  CellParams outer = p;
  outer.direction_max = std::min(p.direction_max, 2);
  GeneratedCell g;
  g.truth = CellVerdict::kUnbounded;
  g.cell.dimension = p.dimension;
  g.direction = detail::hidden_direction(outer, rng);
  g.point.assign(p.dimension, 0);
  std::vector<IntVector> m;
  for (int k = 0; k < sub_dimension; ++k) m.push_back(detail::orthogonal_row(g.direction, 2, rng));
  for (const CellRow& row : inner.cell.rows) {
    const IntVector r = detail::to_int_row(row.a);
    IntVector a(p.dimension, 0);
    for (int k = 0; k < sub_dimension; ++k) {
      for (int j = 0; j < p.dimension; ++j) a[j] += r[k] * m[k][j];
    }
    g.cell.rows.push_back(detail::make_row(a, row.type));
  }
  return g;
}

// b = A p for a random integer point p in [-point_max, point_max]^d: same S0, same truth.
inline void translate_cell(GeneratedCell& g, Rng& rng, int point_max = 5) {
  IntVector pt(g.cell.dimension);
  for (auto& v : pt) v = rng.uniform(-point_max, point_max);
  for (CellRow& row : g.cell.rows) {
    row.b = static_cast<double>(detail::dot(detail::to_int_row(row.a), pt));
  }
  g.point = pt;
}

// Adds a.x >= a.p + 1 and -a.x >= -a.p (a random, p the cell's point): empty.
inline void make_empty_two_rows(GeneratedCell& g, Rng& rng, int coeff_max = 9) {
  const IntVector a = detail::random_row(g.cell.dimension, coeff_max, rng);
  const IntVector pt = g.point.empty() ? IntVector(g.cell.dimension, 0) : g.point;
  const std::int64_t beta = detail::dot(a, pt);
  IntVector neg(a.size());
  for (std::size_t j = 0; j < a.size(); ++j) neg[j] = -a[j];
  g.cell.rows.push_back(detail::make_row(a, RowType::kGreaterEqual, beta + 1));
  g.cell.rows.push_back(detail::make_row(neg, RowType::kGreaterEqual, -beta));
  detail::shuffle_rows(g.cell.rows, rng);
  g.truth = CellVerdict::kEmpty;
  g.direction.clear();
  g.point.clear();
  g.certified_rank = -1;
}

// Adds -(sum_i w_i a_i).x >= -(sum_i w_i b_i) + 1 over up to `count` existing rows (w_i in
// [1, 3] on >= rows, non-zero in [-3, 3] on = rows): the combination reads 0 >= 1, empty.
// The cell needs at least one row.
inline void make_empty_combination(GeneratedCell& g, Rng& rng, int count = 3) {
  if (g.cell.rows.empty()) throw std::invalid_argument("make_empty_combination: no rows");
  const int d = g.cell.dimension;
  IntVector a(d, 0);
  std::int64_t b = 1;
  const int n = static_cast<int>(g.cell.rows.size());
  for (int k = 0; k < count; ++k) {
    const CellRow& row = g.cell.rows[rng.uniform(0, n - 1)];
    const std::int64_t w = row.type == RowType::kEqual ? rng.nonzero(3) : rng.uniform(1, 3);
    const IntVector r = detail::to_int_row(row.a);
    for (int j = 0; j < d; ++j) a[j] -= w * r[j];
    b -= w * static_cast<std::int64_t>(row.b);
  }
  g.cell.rows.push_back(detail::make_row(a, RowType::kGreaterEqual, b));
  detail::shuffle_rows(g.cell.rows, rng);
  g.truth = CellVerdict::kEmpty;
  g.direction.clear();
  g.point.clear();
  g.certified_rank = -1;
}

}  // namespace tsep::bench
