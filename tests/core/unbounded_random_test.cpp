// Randomised tests of the unboundedness test (Table 4.1 and Section 4.1.2) on cells whose answer
// is known by construction (bench/unboundedness/random_cells.hpp): a hidden u with A u >= 0 for
// unbounded cells, >= rows with a strictly positive zero combination plus certified full rank for
// bounded ones, pulled-back bounded cells whose every direction is tight ("trap"), translated
// cells (b = A p) and empty cells (contradicting rows). Dimensions 1..30, both methods.
//
// Everything a result claims is re-checked here independently, in GMP arithmetic: the direction
// (direction_exact) satisfies every row homogeneously and is non-zero; the rank reported by the
// new method is the exact rank; the point lies in the cell (up to rounding of its doubles).
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "../../bench/unboundedness/random_cells.hpp"
#include "tsep/cell.hpp"

namespace tsep::bench {
namespace {

constexpr int kMaxDimension = 30;

// Exact rank of the rows' coefficient vectors (doubles are exact binary rationals).
int exact_rank(const Cell& cell) {
  std::vector<std::vector<mpq_class>> m;
  for (const CellRow& row : cell.rows) {
    std::vector<mpq_class> v;
    for (double x : row.a) v.emplace_back(x);
    m.push_back(std::move(v));
  }
  const int n = static_cast<int>(m.size());
  int rank = 0;
  for (int col = 0; col < cell.dimension && rank < n; ++col) {
    int pivot = -1;
    for (int i = rank; i < n; ++i) {
      if (m[i][col] != 0) {
        pivot = i;
        break;
      }
    }
    if (pivot < 0) continue;
    std::swap(m[pivot], m[rank]);
    for (int i = rank + 1; i < n; ++i) {
      if (m[i][col] == 0) continue;
      const mpq_class f = m[i][col] / m[rank][col];
      for (int j = col; j < cell.dimension; ++j) m[i][j] -= f * m[rank][j];
    }
    ++rank;
  }
  return rank;
}

// a.u in exact arithmetic.
mpq_class exact_dot(const std::vector<double>& a, const std::vector<mpz_class>& u) {
  mpq_class s = 0;
  for (std::size_t j = 0; j < a.size(); ++j) s += mpq_class(a[j]) * u[j];
  return s;
}

std::string describe(const Cell& cell) {
  int ge = 0, eq = 0;
  for (const CellRow& r : cell.rows) (r.type == RowType::kEqual ? eq : ge)++;
  return "d=" + std::to_string(cell.dimension) + " n_ge=" + std::to_string(ge) +
         " n_eq=" + std::to_string(eq);
}

// The generator's own claim, checked before the core is asked.
void check_ground_truth(const GeneratedCell& g) {
  if (g.truth == CellVerdict::kUnbounded && !g.direction.empty()) {
    std::vector<mpz_class> u;
    for (auto v : g.direction) u.emplace_back(static_cast<long>(v));
    for (const CellRow& row : g.cell.rows) {
      const mpq_class s = exact_dot(row.a, u);
      if (row.type == RowType::kEqual) {
        ASSERT_EQ(s, 0) << "generator: hidden u not orthogonal to a = row";
      } else {
        ASSERT_GE(s, 0) << "generator: hidden u violates a >= row";
      }
    }
  }
  if (g.truth == CellVerdict::kBounded) {
    ASSERT_EQ(g.certified_rank, g.cell.dimension);
    ASSERT_EQ(exact_rank(g.cell), g.cell.dimension);
  }
  if (g.truth != CellVerdict::kEmpty) {
    ASSERT_EQ(static_cast<int>(g.point.size()), g.cell.dimension);
    for (const CellRow& row : g.cell.rows) {
      std::int64_t s = 0;
      for (int j = 0; j < g.cell.dimension; ++j) {
        s += static_cast<std::int64_t>(row.a[j]) * g.point[j];
      }
      if (row.type == RowType::kEqual) {
        ASSERT_EQ(static_cast<double>(s), row.b);
      } else {
        ASSERT_GE(static_cast<double>(s), row.b);
      }
    }
  }
}

void check_method(const GeneratedCell& g, UnboundedMethod method, int rank) {
  SCOPED_TRACE(std::string("method ") + to_string(method));
  const Cell& cell = g.cell;
  const int d = cell.dimension;
  UnboundedResult r;
  ASSERT_NO_THROW(r = test_unboundedness(cell, UnboundedOptions{method, true}));
  ASSERT_EQ(r.verdict, g.truth) << "got " << to_string(r.verdict) << ", truth "
                                << to_string(g.truth);
  EXPECT_TRUE(r.verified);

  if (g.truth == CellVerdict::kUnbounded) {
    ASSERT_EQ(static_cast<int>(r.direction_exact.size()), d);
    ASSERT_EQ(static_cast<int>(r.direction.size()), d);
    std::vector<mpz_class> u;
    mpz_class max_abs = 0;
    for (const std::string& s : r.direction_exact) {
      mpz_class z;
      ASSERT_EQ(z.set_str(s, 10), 0) << "direction_exact entry '" << s << "' is not an integer";
      if (abs(z) > max_abs) max_abs = abs(z);
      u.push_back(z);
    }
    ASSERT_NE(max_abs, 0) << "direction is zero";
    mpz_class g_all = 0;
    for (const auto& z : u) g_all = gcd(g_all, z);
    EXPECT_EQ(g_all, 1) << "direction_exact is not primitive";
    for (std::size_t i = 0; i < cell.rows.size(); ++i) {
      const mpq_class s = exact_dot(cell.rows[i].a, u);
      if (cell.rows[i].type == RowType::kEqual) {
        ASSERT_EQ(s, 0) << "direction violates = row " << i;
      } else {
        ASSERT_GE(s, 0) << "direction violates >= row " << i;
      }
    }
    // The doubles carry the same direction: the integers themselves or scaled to max |u_j| = 1.
    for (int j = 0; j < d; ++j) {
      if (r.direction_is_exact) {
        EXPECT_EQ(mpq_class(r.direction[j]), mpq_class(u[j])) << "coordinate " << j;
      } else {
        const double expected = mpq_class(u[j] / mpq_class(max_abs)).get_d();
        EXPECT_NEAR(r.direction[j], expected, 1e-12) << "coordinate " << j;
      }
    }
  }

  if (g.truth != CellVerdict::kEmpty) {
    ASSERT_EQ(static_cast<int>(r.point.size()), d);
    for (std::size_t i = 0; i < cell.rows.size(); ++i) {
      const CellRow& row = cell.rows[i];
      double s = 0.0, scale = std::fabs(row.b) + 1.0;
      for (int j = 0; j < d; ++j) {
        s += row.a[j] * r.point[j];
        scale += std::fabs(row.a[j] * r.point[j]);
      }
      const double tol = 1e-9 * scale;
      if (row.type == RowType::kEqual) {
        EXPECT_NEAR(s, row.b, tol) << "point violates = row " << i;
      } else {
        EXPECT_GE(s, row.b - tol) << "point violates >= row " << i;
      }
    }
  }

  const UnboundedStats& st = r.stats;
  if (method == UnboundedMethod::kNew) {
    EXPECT_LE(st.feasibility_tests, 1);
    if (g.truth != CellVerdict::kEmpty) {
      // Step 1 decides exactly when the homogeneous system is underdetermined.
      EXPECT_EQ(st.rank, rank);
      EXPECT_EQ(st.decided_by_step == 1, rank < d) << "decided_by_step " << st.decided_by_step;
      EXPECT_GE(st.decided_by_step, 1);
      EXPECT_LE(st.decided_by_step, 3);
      if (st.decided_by_step == 2) {
        EXPECT_EQ(g.truth, CellVerdict::kBounded);
      }
    }
  } else {
    EXPECT_EQ(st.decided_by_step, 0);
    if (g.truth == CellVerdict::kBounded) {
      EXPECT_EQ(st.feasibility_tests, 2 * d);  // every +-e_i test fails
    } else if (g.truth == CellVerdict::kUnbounded) {
      EXPECT_GE(st.feasibility_tests, 1);
      EXPECT_LE(st.feasibility_tests, 2 * d);
    }
  }
  EXPECT_GE(st.lp_solves, 0);
  EXPECT_GE(st.seconds, 0.0);
}

void check_cell(const GeneratedCell& g, const std::string& label, std::uint64_t seed) {
  SCOPED_TRACE(label + " " + describe(g.cell) + " seed " + std::to_string(seed));
  ASSERT_NO_FATAL_FAILURE(check_ground_truth(g));
  const int rank = exact_rank(g.cell);
  check_method(g, UnboundedMethod::kNew, rank);
  check_method(g, UnboundedMethod::kSimple, rank);
}

std::uint64_t seed_for(int test, int d, int variant) {
  return mix_seed(0x7365705f74657374ULL + test, static_cast<std::uint64_t>(d) * 64 + variant);
}

CellParams params(int d, int n_ge, int n_eq) {
  CellParams p;
  p.dimension = d;
  p.n_ge = n_ge;
  p.n_eq = n_eq;
  return p;
}

TEST(UnboundedRandom, UnboundedHalfSpaces) {
  for (int d = 1; d <= kMaxDimension; ++d) {
    const int sizes[] = {d / 2, d, 2 * d + 1};
    for (int v = 0; v < 3; ++v) {
      const std::uint64_t seed = seed_for(1, d, v);
      Rng rng(seed);
      CellParams p = params(d, sizes[v], 0);
      p.tight_fraction = 0.3;
      p.direction_zero_fraction = v == 2 ? 0.5 : 0.0;
      check_cell(make_unbounded_cell(p, rng), "unbounded >=", seed);
    }
  }
}

TEST(UnboundedRandom, UnboundedWithEqualities) {
  for (int d = 1; d <= kMaxDimension; ++d) {
    // (n_ge, n_eq): mixed; equalities only of rank d-1; more equalities than d, all through u.
    const int sizes[][2] = {{d + 2, d / 3}, {0, d - 1}, {d / 2, d + 2}};
    for (int v = 0; v < 3; ++v) {
      const std::uint64_t seed = seed_for(2, d, v);
      Rng rng(seed);
      CellParams p = params(d, sizes[v][0], sizes[v][1]);
      p.tight_fraction = 0.5;
      p.direction_zero_fraction = v == 1 ? 0.3 : 0.0;
      check_cell(make_unbounded_cell(p, rng), "unbounded mixed", seed);
    }
  }
}

TEST(UnboundedRandom, Bounded) {
  for (int d = 1; d <= kMaxDimension; ++d) {
    // (n_ge, n_eq, max_weight): minimal positive spanning set (d + 1 rows), many >= rows,
    // equalities of full rank, mixed, and unit weights (a_sum = 0: step 2 of Table 4.1).
    const int sizes[][3] = {
        {d + 1, 0, 2}, {2 * d + 3, 0, 3}, {0, d, 2}, {d - d / 2 + 2, d / 2, 2}, {d + 3, 0, 1}};
    for (int v = 0; v < 5; ++v) {
      const std::uint64_t seed = seed_for(3, d, v);
      Rng rng(seed);
      CellParams p = params(d, sizes[v][0], sizes[v][1]);
      p.max_weight = sizes[v][2];
      p.group_size = 2 + v;
      check_cell(make_bounded_cell(p, rng), "bounded", seed);
    }
  }
}

TEST(UnboundedRandom, TrapRankDeficient) {
  for (int d = 2; d <= kMaxDimension; ++d) {
    const int subs[] = {d - 1, (d + 1) / 2};
    for (int v = 0; v < 2; ++v) {
      const std::uint64_t seed = seed_for(4, d, v);
      Rng rng(seed);
      const int k = subs[v];
      CellParams p = params(d, k + 2, v);  // bounded in dimension k; one = row for v = 1
      p.coeff_max = 5;
      const GeneratedCell g = make_trap_cell(p, k, rng);
      ASSERT_LT(exact_rank(g.cell), d);
      check_cell(g, "trap", seed);
    }
  }
}

TEST(UnboundedRandom, Translated) {
  for (int d = 1; d <= kMaxDimension; ++d) {
    for (int v = 0; v < 4; ++v) {
      const std::uint64_t seed = seed_for(5, d, v);
      Rng rng(seed);
      GeneratedCell g;
      if (v == 0) {
        CellParams p = params(d, 2 * d, 0);
        p.tight_fraction = 0.3;
        g = make_unbounded_cell(p, rng);
      } else if (v == 1) {
        CellParams p = params(d, d, d / 2);
        p.tight_fraction = 0.5;
        g = make_unbounded_cell(p, rng);
      } else if (v == 2) {
        g = make_bounded_cell(params(d, 2 * d + 1, 0), rng);
      } else {
        g = make_bounded_cell(params(d, d / 2 + 2, d - d / 2), rng);
      }
      translate_cell(g, rng, v + 2);
      check_cell(g, "translated", seed);
    }
  }
}

TEST(UnboundedRandom, Empty) {
  for (int d = 1; d <= kMaxDimension; ++d) {
    for (int v = 0; v < 4; ++v) {
      const std::uint64_t seed = seed_for(6, d, v);
      Rng rng(seed);
      GeneratedCell g;
      if (v % 2 == 0) {
        CellParams p = params(d, d + 1, d / 3);
        p.tight_fraction = 0.3;
        g = make_unbounded_cell(p, rng);
      } else {
        g = make_bounded_cell(params(d, d + 2, d / 4), rng);
      }
      translate_cell(g, rng, 4);
      if (v < 2) {
        make_empty_two_rows(g, rng);
      } else {
        make_empty_combination(g, rng, 2 + d % 4);
      }
      check_cell(g, "empty", seed);
    }
  }
}

// The example of Section 4.1.3 (step 1 is not redundant), then random cells with no rows at all.
TEST(UnboundedRandom, PaperExampleAndNoRows) {
  GeneratedCell g;
  g.truth = CellVerdict::kUnbounded;
  g.cell.dimension = 2;
  g.cell.rows = {{{-1.0, 0.0}, -2.0, RowType::kGreaterEqual},
                 {{2.0, 0.0}, 2.0, RowType::kGreaterEqual}};
  g.point = {1, 0};
  check_cell(g, "paper example", 0);
  for (int d = 1; d <= 5; ++d) {
    GeneratedCell none;
    none.truth = CellVerdict::kUnbounded;
    none.cell.dimension = d;
    none.point.assign(d, 0);
    check_cell(none, "no rows", 0);
  }
}

}  // namespace
}  // namespace tsep::bench
