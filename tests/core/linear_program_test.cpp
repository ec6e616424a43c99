#include "lp/linear_program.hpp"

#include "exact/exact_simplex.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace tsep::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(LinearProgram, FeasibleWithExactWitness) {
  LinearProgram lp(2);
  // x + y >= 1, x - y = 0.1, x <= 3
  lp.add_dense_row(std::vector<double>{1, 1}, LpSense::kGreaterEqual, 1);
  lp.add_dense_row(std::vector<double>{1, -1}, LpSense::kEqual, 0.1);
  lp.add_dense_row(std::vector<double>{1, 0}, LpSense::kLessEqual, 3);
  ASSERT_EQ(lp.solve(), LpStatus::kOptimal);
  auto x = lp.exact_witness();
  ASSERT_TRUE(x);
  EXPECT_TRUE(lp.satisfies_exactly(*x));
  // The equality holds exactly in rationals, not only within a float tolerance.
  EXPECT_EQ((*x)[0] - (*x)[1], to_rational(0.1));
}

TEST(LinearProgram, InfeasibleWithExactFarkasCertificate) {
  LinearProgram lp(2);
  lp.add_dense_row(std::vector<double>{1, 0}, LpSense::kGreaterEqual, 1);
  lp.add_dense_row(std::vector<double>{1, 1}, LpSense::kLessEqual, 0.5);
  lp.add_dense_row(std::vector<double>{0, 1}, LpSense::kGreaterEqual, 0);
  ASSERT_EQ(lp.solve(), LpStatus::kInfeasible);
  EXPECT_FALSE(lp.exact_witness());
  auto f = lp.exact_farkas();
  ASSERT_TRUE(f);
  EXPECT_TRUE(lp.is_farkas_certificate(*f));
  // A tampered certificate is rejected.
  FarkasCertificate bad = *f;
  bad.multipliers[0] += 1;
  EXPECT_FALSE(lp.is_farkas_certificate(bad));
}

TEST(LinearProgram, FarkasIsRefusedForFeasibleRows) {
  LinearProgram lp(1);
  lp.add_dense_row(std::vector<double>{1}, LpSense::kGreaterEqual, 1);
  ASSERT_EQ(lp.solve(), LpStatus::kOptimal);
  EXPECT_FALSE(lp.exact_farkas());
}

TEST(LinearProgram, Optimisation) {
  LinearProgram lp(2);
  lp.set_bounds(0, 0, kInf);
  lp.set_bounds(1, 0, kInf);
  lp.add_dense_row(std::vector<double>{1, 2}, LpSense::kLessEqual, 4);
  lp.add_dense_row(std::vector<double>{3, 1}, LpSense::kLessEqual, 6);
  lp.set_objective(std::vector<double>{1, 1}, true);
  ASSERT_EQ(lp.solve(), LpStatus::kOptimal);
  EXPECT_NEAR(lp.objective_value(), 2.8, 1e-9);  // vertex (8/5, 6/5)
  auto x = lp.exact_witness();
  ASSERT_TRUE(x);
  EXPECT_EQ((*x)[0], Q(8, 5));
  EXPECT_EQ((*x)[1], Q(6, 5));
}

TEST(LinearProgram, UnboundedObjective) {
  LinearProgram lp(1);
  lp.add_dense_row(std::vector<double>{1}, LpSense::kGreaterEqual, 0);
  lp.set_objective(std::vector<double>{1}, true);
  EXPECT_EQ(lp.solve(), LpStatus::kUnbounded);
}

TEST(LinearProgram, CheckpointRollbackWarmStart) {
  LinearProgram lp(2);
  lp.add_dense_row(std::vector<double>{1, 0}, LpSense::kGreaterEqual, 0);
  lp.add_dense_row(std::vector<double>{0, 1}, LpSense::kGreaterEqual, 0);
  ASSERT_EQ(lp.solve(), LpStatus::kOptimal);
  const int mark = lp.checkpoint();
  lp.add_dense_row(std::vector<double>{1, 1}, LpSense::kLessEqual, -1);
  EXPECT_EQ(lp.solve(), LpStatus::kInfeasible);
  lp.rollback(mark);
  EXPECT_EQ(lp.num_rows(), 2);
  EXPECT_EQ(lp.solve(), LpStatus::kOptimal);
  const int mark2 = lp.checkpoint();
  lp.add_dense_row(std::vector<double>{1, 1}, LpSense::kEqual, 2);
  ASSERT_EQ(lp.solve(), LpStatus::kOptimal);
  auto x = lp.exact_witness();
  ASSERT_TRUE(x);
  EXPECT_EQ((*x)[0] + (*x)[1], 2);
  lp.rollback(mark2);
  EXPECT_EQ(lp.num_rows(), 2);
  EXPECT_GE(lp.counters().warm_starts, 3);
}

TEST(LinearProgram, RemoveRowsKeepsWorking) {
  LinearProgram lp(1);
  lp.add_dense_row(std::vector<double>{1}, LpSense::kGreaterEqual, 2);
  lp.add_dense_row(std::vector<double>{1}, LpSense::kLessEqual, 1);
  EXPECT_EQ(lp.solve(), LpStatus::kInfeasible);
  lp.remove_rows({1});
  ASSERT_EQ(lp.solve(), LpStatus::kOptimal);
  auto x = lp.exact_witness();
  ASSERT_TRUE(x);
  EXPECT_GE((*x)[0], 2);
}

TEST(LinearProgram, ExactRhsIsUsedByTheWitness) {
  LinearProgram lp(1);
  const Q third(1, 3);  // not a double: the simplex sees its rounding
  lp.add_row_exact_rhs(std::vector<LpRowEntry>{{0, 3.0}}, LpSense::kEqual, Q(1));
  lp.add_row_exact_rhs(std::vector<LpRowEntry>{{0, 1.0}}, LpSense::kGreaterEqual, third);
  ASSERT_EQ(lp.solve(), LpStatus::kOptimal);
  auto x = lp.exact_witness();
  ASSERT_TRUE(x);
  EXPECT_EQ((*x)[0], third);
}

TEST(LinearProgram, RejectsBadRows) {
  LinearProgram lp(2);
  EXPECT_THROW(lp.add_dense_row(std::vector<double>{1}, LpSense::kEqual, 0), std::invalid_argument);
  EXPECT_THROW(lp.add_row(std::vector<LpRowEntry>{{5, 1.0}}, LpSense::kEqual, 0),
               std::invalid_argument);
  EXPECT_THROW(lp.add_row(std::vector<LpRowEntry>{{0, NAN}}, LpSense::kEqual, 0),
               std::invalid_argument);
  EXPECT_THROW(lp.add_dense_row(std::vector<double>{1, 0}, LpSense::kEqual, kInf),
               std::invalid_argument);
}

TEST(LinearProgram, NoRowsIsFeasible) {
  LinearProgram lp(3);
  ASSERT_EQ(lp.solve(), LpStatus::kOptimal);
  auto x = lp.exact_witness();
  ASSERT_TRUE(x);
  EXPECT_EQ(x->size(), 3u);
}

TEST(LinearProgram, DuplicateIndicesAreMerged) {
  LinearProgram lp(1);
  lp.add_row(std::vector<LpRowEntry>{{0, 1.0}, {0, 1.0}}, LpSense::kEqual, 4);
  ASSERT_EQ(lp.solve(), LpStatus::kOptimal);
  auto x = lp.exact_witness();
  ASSERT_TRUE(x);
  EXPECT_EQ((*x)[0], 2);
}

}  // namespace
}  // namespace tsep::detail

namespace tsep::detail {
namespace {

TEST(ExactSimplex, DecidesWhereFloatCannot) {
  // mu_i >= 1, sum mu_i a_i = 0 for three rows that positively span R^2 only by a margin below
  // double precision: the float vertex (1, 1, 1) is not exactly feasible; the exact one is.
  const double a[3][2] = {{0.1, 1e-17}, {0.2, 3.0}, {-0.3, -3.0000000000000004}};
  LinearProgram lp(3);
  for (int i = 0; i < 3; ++i) lp.set_bounds(i, 1.0, std::numeric_limits<double>::infinity());
  for (int k = 0; k < 2; ++k) {
    std::vector<LpRowEntry> e;
    for (int i = 0; i < 3; ++i) e.push_back({i, a[i][k]});
    lp.add_row(e, LpSense::kEqual, 0.0);
  }
  ASSERT_EQ(lp.solve(), LpStatus::kOptimal);
  auto x = lp.exact_witness();
  ASSERT_TRUE(x);
  EXPECT_TRUE(lp.satisfies_exactly(*x));
  EXPECT_GE(lp.counters().exact_solves, 1);
}

TEST(ExactSimplex, InfeasibleAndBounds) {
  std::vector<ExactRow> rows{{{{0, Q(1)}, {1, Q(1)}}, ExactSense::kLessEqual, Q(1)}};
  std::vector<ExactBounds> b(2);
  b[0].lower = Q(1, 2);
  b[1].lower = Q(1, 2);
  auto x = exact_feasible_point(2, rows, b);
  ASSERT_TRUE(x);
  EXPECT_EQ((*x)[0], Q(1, 2));
  EXPECT_EQ((*x)[1], Q(1, 2));
  b[1].lower = Q(2, 3);
  EXPECT_FALSE(exact_feasible_point(2, rows, b));
  // Upper bounds only and free variables: x0 <= -3, x1 free, x0 - x1 = 0 -> x1 = x0 <= -3.
  std::vector<ExactRow> r2{{{{0, Q(1)}, {1, Q(-1)}}, ExactSense::kEqual, Q(0)}};
  std::vector<ExactBounds> b2(2);
  b2[0].upper = Q(-3);
  auto y = exact_feasible_point(2, r2, b2);
  ASSERT_TRUE(y);
  EXPECT_LE((*y)[0], -3);
  EXPECT_EQ((*y)[0], (*y)[1]);
}

}  // namespace
}  // namespace tsep::detail

namespace tsep::detail {
namespace {

TEST(LinearProgram, RationalRowsAreExact) {
  // x/3 + y/5 = 1, x - y = 0: x = y = 15/8 exactly, although 1/3 and 1/5 are no doubles.
  LinearProgram lp(2);
  lp.add_row_q(std::vector<std::pair<int, Q>>{{0, Q(1, 3)}, {1, Q(1, 5)}}, LpSense::kEqual, Q(1));
  lp.add_row_q(std::vector<std::pair<int, Q>>{{0, Q(1)}, {1, Q(-1)}, {1, Q(0)}}, LpSense::kEqual,
               Q(0));
  ASSERT_EQ(lp.solve(), LpStatus::kOptimal);
  auto x = lp.exact_witness();
  ASSERT_TRUE(x);
  EXPECT_EQ((*x)[0], Q(15, 8));
  EXPECT_EQ((*x)[1], Q(15, 8));
  // Add x >= 2: infeasible, with a Farkas certificate over the rational rows.
  lp.add_row_q(std::vector<std::pair<int, Q>>{{0, Q(1)}}, LpSense::kGreaterEqual, Q(2));
  ASSERT_EQ(lp.solve(), LpStatus::kInfeasible);
  auto f = lp.exact_farkas();
  ASSERT_TRUE(f);
  EXPECT_TRUE(lp.is_farkas_certificate(*f));
}

}  // namespace
}  // namespace tsep::detail
