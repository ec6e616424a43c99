// Hand-made cells with known answers, for both methods of Chapter 4.
#include <gtest/gtest.h>

#include <cmath>

#include "exact/rational.hpp"
#include "tsep/cell.hpp"
#include "tsep/error.hpp"

namespace tsep {
namespace {

using detail::Q;

CellRow ge(std::vector<double> a, double b = 0) {
  return {std::move(a), b, RowType::kGreaterEqual};
}
CellRow eq(std::vector<double> a, double b = 0) { return {std::move(a), b, RowType::kEqual}; }

// The exact direction satisfies every row homogeneously and is non-zero; the doubles agree.
void expect_valid_direction(const Cell& cell, const UnboundedResult& r) {
  ASSERT_EQ(r.verdict, CellVerdict::kUnbounded);
  ASSERT_TRUE(r.verified);
  ASSERT_EQ(static_cast<int>(r.direction_exact.size()), cell.dimension);
  ASSERT_EQ(static_cast<int>(r.direction.size()), cell.dimension);
  std::vector<Q> u;
  bool nonzero = false;
  for (const std::string& s : r.direction_exact) {
    u.emplace_back(s);
    nonzero = nonzero || sgn(u.back()) != 0;
  }
  EXPECT_TRUE(nonzero);
  for (const CellRow& row : cell.rows) {
    Q v = 0;
    for (int k = 0; k < cell.dimension; ++k) v += Q(row.a[k]) * u[k];
    if (row.type == RowType::kEqual) {
      EXPECT_EQ(sgn(v), 0);
    } else {
      EXPECT_GE(sgn(v), 0);
    }
  }
  if (r.direction_is_exact) {
    for (int k = 0; k < cell.dimension; ++k) EXPECT_EQ(Q(r.direction[k]), u[k]);
  }
}

class BothMethods : public ::testing::TestWithParam<UnboundedMethod> {
 protected:
  UnboundedResult run(const Cell& c) { return test_unboundedness(c, {GetParam(), true}); }
};

TEST_P(BothMethods, Section413ExampleNeedsStep1) {
  // a1 = (-1, 0), a2 = (2, 0), b = (-2, 2): unbounded along (0, +-1), but a_sum = (1, 0) makes
  // the feasibility test of step 3 alone fail. Step 1 must catch it.
  Cell c{2, {ge({-1, 0}, -2), ge({2, 0}, 2)}};
  auto r = run(c);
  expect_valid_direction(c, r);
  EXPECT_EQ(r.direction[0], 0.0);
  EXPECT_NE(r.direction[1], 0.0);
  if (GetParam() == UnboundedMethod::kNew) {
    EXPECT_EQ(r.stats.decided_by_step, 1);
    EXPECT_EQ(r.stats.rank, 1);
  }
}

TEST_P(BothMethods, BoundedTriangle) {
  Cell c{2, {ge({1, 0}), ge({0, 1}), ge({-1, -1}, -1)}};
  auto r = run(c);
  EXPECT_EQ(r.verdict, CellVerdict::kBounded);
  EXPECT_TRUE(r.verified);
  EXPECT_TRUE(r.direction.empty());
  if (GetParam() == UnboundedMethod::kSimple) {
    EXPECT_EQ(r.stats.feasibility_tests, 4);
  }
}

TEST_P(BothMethods, UnboundedConeFoundByFeasibility) {
  // x >= 0, y >= 0, z >= x + y: unbounded, full rank, so step 3 decides.
  Cell c{3, {ge({1, 0, 0}), ge({0, 1, 0}), ge({-1, -1, 1})}};
  auto r = run(c);
  expect_valid_direction(c, r);
  if (GetParam() == UnboundedMethod::kNew) {
    EXPECT_EQ(r.stats.decided_by_step, 3);
  }
}

TEST_P(BothMethods, EmptyCell) {
  Cell c{2, {ge({1, 0}, 1), ge({-1, 0}, 0)}};
  auto r = run(c);
  EXPECT_EQ(r.verdict, CellVerdict::kEmpty);
  EXPECT_TRUE(r.verified);
}

TEST_P(BothMethods, EmptyByEqualities) {
  Cell c{2, {eq({1, 1}, 1), eq({2, 2}, 3)}};
  EXPECT_EQ(run(c).verdict, CellVerdict::kEmpty);
}

TEST_P(BothMethods, PureEqualitiesUnbounded) {
  Cell c{3, {eq({1, 2, 3}, 6), eq({0, 1, -1}, 0)}};
  auto r = run(c);
  expect_valid_direction(c, r);
}

TEST_P(BothMethods, PureEqualitiesBounded) {
  Cell c{2, {eq({1, 2}, 3), eq({3, -1}, 2)}};
  auto r = run(c);
  EXPECT_EQ(r.verdict, CellVerdict::kBounded);
  EXPECT_TRUE(r.verified);
  if (GetParam() == UnboundedMethod::kNew) {
    EXPECT_EQ(r.stats.decided_by_step, 2);
  }
}

TEST_P(BothMethods, DimensionOne) {
  Cell up{1, {ge({1}, 5)}};
  auto r = run(up);
  expect_valid_direction(up, r);
  EXPECT_GT(r.direction[0], 0.0);
  Cell interval{1, {ge({1}, 0), ge({-1}, -1)}};
  EXPECT_EQ(run(interval).verdict, CellVerdict::kBounded);
  Cell point{1, {eq({2}, 1)}};
  EXPECT_EQ(run(point).verdict, CellVerdict::kBounded);
}

TEST_P(BothMethods, DuplicatedAndZeroRows) {
  // The triangle again with a duplicated row and a zero row 0.x >= -1 (always true).
  Cell c{2, {ge({1, 0}), ge({1, 0}), ge({0, 1}), ge({0, 0}, -1), ge({-1, -1}, -1)}};
  EXPECT_EQ(run(c).verdict, CellVerdict::kBounded);
  // A zero row 0.x >= 1 empties any cell.
  Cell e{2, {ge({1, 0}), ge({0, 0}, 1)}};
  EXPECT_EQ(run(e).verdict, CellVerdict::kEmpty);
  // Only zero rows: everything is a direction.
  Cell z{2, {ge({0, 0}), eq({0, 0})}};
  expect_valid_direction(z, run(z));
}

TEST_P(BothMethods, NoRowsAtAll) {
  Cell c{4, {}};
  expect_valid_direction(c, run(c));
}

TEST_P(BothMethods, HalfPlaneFromSection412) {
  // y - x >= 1: a maximisation along e1 is unbounded, yet e1 is no direction of the cell.
  Cell c{2, {ge({-1, 1}, 1)}};
  auto r = run(c);
  expect_valid_direction(c, r);
}

TEST_P(BothMethods, InexactRowSum) {
  // Rows whose sum is not a double (0.1 + 0.2 + 1e-17 ...): the exact certificate must hold.
  Cell c{2, {ge({0.1, 1e-17}), ge({0.2, 3.0}), ge({-0.3, -3.0000000000000004})}};
  auto r = run(c);
  if (r.verdict == CellVerdict::kUnbounded) {
    expect_valid_direction(c, r);
  } else {
    EXPECT_EQ(r.verdict, CellVerdict::kBounded);
    EXPECT_TRUE(r.verified);
  }
  // Both methods must agree on it.
  auto other = test_unboundedness(
      c, {GetParam() == UnboundedMethod::kNew ? UnboundedMethod::kSimple : UnboundedMethod::kNew});
  EXPECT_EQ(other.verdict, r.verdict);
}

TEST_P(BothMethods, EqualityDirectionIsExact) {
  // x - 0.1 y = 0 with the double 0.1: the direction must satisfy it in exact arithmetic.
  Cell c{2, {eq({1, -0.1})}};
  auto r = run(c);
  expect_valid_direction(c, r);
}

INSTANTIATE_TEST_SUITE_P(Methods, BothMethods,
                         ::testing::Values(UnboundedMethod::kNew, UnboundedMethod::kSimple),
                         [](const auto& param_info) {
                           return std::string(to_string(param_info.param));
                         });

TEST(Unbounded, RejectsInvalidCells) {
  EXPECT_THROW(test_unboundedness(Cell{0, {}}), BadInputError);
  EXPECT_THROW(test_unboundedness(Cell{2, {ge({1})}}), BadInputError);
  EXPECT_THROW(test_unboundedness(Cell{1, {ge({NAN})}}), BadInputError);
  EXPECT_THROW(test_unboundedness(Cell{1, {ge({1}, INFINITY)}}), BadInputError);
}

TEST(Unbounded, FloatOnlyModeStillAnswers) {
  Cell c{2, {ge({1, 0}), ge({0, 1})}};
  auto r = test_unboundedness(c, {UnboundedMethod::kNew, false});
  EXPECT_EQ(r.verdict, CellVerdict::kUnbounded);
  EXPECT_FALSE(r.verified);
  ASSERT_EQ(r.direction.size(), 2u);
  EXPECT_GE(r.direction[0], -1e-9);
  EXPECT_GE(r.direction[1], -1e-9);
}

}  // namespace
}  // namespace tsep

#include "unbounded/exact_cell.hpp"

namespace tsep::detail {
namespace {

ExactCellRow qrow(std::vector<std::pair<int, Q>> e, RowType t = RowType::kGreaterEqual, Q b = 0) {
  return {std::move(e), t, std::move(b)};
}

TEST(UnboundedExact, RationalCoefficientsThatAreNotDoubles) {
  // x/3 - y >= 0, -x/3 + y/7 >= 0 and y >= 0 give y <= x/3 and y >= 7x/3 with y >= 0, so the
  // cone is {0}: bounded.
  ExactCell bounded{
      2,
      {qrow({{0, Q(1, 3)}, {1, Q(-1)}}), qrow({{0, Q(-1, 3)}, {1, Q(1, 7)}}), qrow({{1, Q(1)}})}};
  for (auto method : {UnboundedMethod::kNew, UnboundedMethod::kSimple}) {
    auto r = test_unboundedness_exact(bounded, {method, true});
    EXPECT_EQ(r.verdict, CellVerdict::kBounded) << to_string(method);
    EXPECT_TRUE(r.verified);
  }
  // x/3 - y = 0 only: the exact direction is (3, 1) up to sign, not representable by rounding
  // 1/3 to a double.
  ExactCell line{2, {qrow({{0, Q(1, 3)}, {1, Q(-1)}}, RowType::kEqual)}};
  for (auto method : {UnboundedMethod::kNew, UnboundedMethod::kSimple}) {
    auto r = test_unboundedness_exact(line, {method, true});
    ASSERT_EQ(r.verdict, CellVerdict::kUnbounded);
    ASSERT_EQ(r.direction_exact.size(), 2u);
    Q u0(r.direction_exact[0]), u1(r.direction_exact[1]);
    EXPECT_EQ(u0, 3 * u1);
    EXPECT_NE(sgn(u1), 0);
  }
  // Non-homogeneous with a rational right-hand side: x >= 1/3 and -x >= -1/3 is one point.
  ExactCell point{1,
                  {qrow({{0, Q(1)}}, RowType::kGreaterEqual, Q(1, 3)),
                   qrow({{0, Q(-1)}}, RowType::kGreaterEqual, Q(-1, 3))}};
  auto r = test_unboundedness_exact(point, {});
  EXPECT_EQ(r.verdict, CellVerdict::kBounded);
  ExactCell empty{1,
                  {qrow({{0, Q(1)}}, RowType::kGreaterEqual, Q(1, 3)),
                   qrow({{0, Q(-1)}}, RowType::kGreaterEqual, Q(-1, 5))}};
  EXPECT_EQ(test_unboundedness_exact(empty, {}).verdict, CellVerdict::kEmpty);
}

}  // namespace
}  // namespace tsep::detail
