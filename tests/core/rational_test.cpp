#include "exact/rational.hpp"

#include <gtest/gtest.h>

namespace tsep::detail {
namespace {

QMatrix from_ints(std::initializer_list<std::initializer_list<int>> rows) {
  QMatrix m;
  for (auto r : rows) {
    QVector v;
    for (int x : r) v.push_back(Q(x));
    m.push_back(v);
  }
  return m;
}

TEST(Rational, DoublesConvertExactly) {
  EXPECT_EQ(to_rational(0.5), Q(1, 2));
  EXPECT_EQ(to_rational(0.1), Q(3602879701896397, Z("36028797018963968")));
  EXPECT_THROW(to_rational(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(Rational, SolveAnyFindsTheUniqueSolution) {
  // 2x + y = 3, x - y = 0 -> x = y = 1
  auto x = solve_any(from_ints({{2, 1}, {1, -1}}), {Q(3), Q(0)}, 2);
  ASSERT_TRUE(x);
  EXPECT_EQ((*x)[0], 1);
  EXPECT_EQ((*x)[1], 1);
}

TEST(Rational, SolveAnyWithFractionsAndFreeVariables) {
  // x + 2y + 3z = 1 (one equation, three unknowns): free y, z are 0.
  QMatrix m{{Q(1, 3), Q(2), Q(3)}};
  auto x = solve_any(m, {Q(1)}, 3);
  ASSERT_TRUE(x);
  EXPECT_EQ(dot(m[0], *x), 1);
}

TEST(Rational, SolveAnyDetectsInconsistency) {
  EXPECT_FALSE(solve_any(from_ints({{1, 1}, {2, 2}}), {Q(1), Q(3)}, 2));
  // Consistent dependent rows are fine.
  EXPECT_TRUE(solve_any(from_ints({{1, 1}, {2, 2}}), {Q(1), Q(2)}, 2));
}

TEST(Rational, SolveAnyWithZeroRowsAndNoRows) {
  EXPECT_TRUE(solve_any(from_ints({{0, 0}}), {Q(0)}, 2));
  EXPECT_FALSE(solve_any(from_ints({{0, 0}}), {Q(1)}, 2));
  auto x = solve_any({}, {}, 3);
  ASSERT_TRUE(x);
  EXPECT_EQ(x->size(), 3u);
}

TEST(Rational, NullspaceVector) {
  QMatrix m = from_ints({{1, 2, 3}, {2, 4, 6}, {1, 0, 1}});
  auto u = nullspace_vector(m, 3);
  ASSERT_TRUE(u);
  bool nonzero = false;
  for (const Q& v : *u) nonzero = nonzero || sgn(v) != 0;
  EXPECT_TRUE(nonzero);
  for (const QVector& row : m) EXPECT_EQ(sgn(dot(row, *u)), 0);
  EXPECT_FALSE(nullspace_vector(from_ints({{1, 0}, {0, 1}}), 2));
  // No rows: every vector is in the null space.
  EXPECT_TRUE(nullspace_vector({}, 2));
}

TEST(Rational, RankModP) {
  EXPECT_EQ(rank_mod_p(from_ints({{1, 2}, {2, 4}}), 2, kRankPrime), 1);
  EXPECT_EQ(rank_mod_p(from_ints({{1, 2}, {2, 5}, {0, 0}}), 2, kRankPrime), 2);
  EXPECT_EQ(rank_mod_p({{Q(1, 2), Q(1, 4)}, {Q(2), Q(1)}}, 2, kRankPrime), 1);
  EXPECT_EQ(rank_mod_p({}, 3, kRankPrime), 0);
  // A small prime where the rational rank 2 collapses: det = 5.
  EXPECT_EQ(rank_mod_p(from_ints({{1, 2}, {2, 9}}), 2, 5), 1);
  EXPECT_EQ(rank_mod_p(from_ints({{1, 2}, {2, 9}}), 2, 7), 2);
}

TEST(Rational, PrimitiveIntegerVector) {
  QVector p = primitive_integer_vector({Q(1, 2), Q(-3, 4), Q(0)});
  EXPECT_EQ(p[0], 2);
  EXPECT_EQ(p[1], -3);
  EXPECT_EQ(p[2], 0);
  QVector z = primitive_integer_vector({Q(0), Q(0)});
  EXPECT_EQ(z[0], 0);
  EXPECT_EQ(to_string(Q(-3, 4)), "-3/4");
}

}  // namespace
}  // namespace tsep::detail

namespace tsep::detail {
namespace {

TEST(Rational, LargeSystemsByDixonLifting) {
  // A 40 x 40 system (above the Dixon threshold) with fractional entries: exact solution.
  const int k = 40;
  QMatrix m(k, QVector(k));
  QVector rhs(k);
  unsigned s = 12345;
  auto next = [&s] {
    s = s * 1103515245u + 12345u;
    return static_cast<int>((s >> 16) % 19) - 9;
  };
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) {
      m[i][j] = Q(next(), 4);
      m[i][j].canonicalize();
    }
    m[i][i] += 50;  // diagonally dominant: non-singular
    rhs[i] = Q(next(), 8);
    rhs[i].canonicalize();
  }
  auto x = solve_any(m, rhs, k);
  ASSERT_TRUE(x);
  for (int i = 0; i < k; ++i) EXPECT_EQ(dot(m[i], *x), rhs[i]);
  // A null vector of a rank-deficient 39 x 40 system, also above the threshold.
  QMatrix n(m.begin(), m.begin() + 39);
  auto u = nullspace_vector(n, k);
  ASSERT_TRUE(u);
  bool nonzero = false;
  for (const Q& v : *u) nonzero = nonzero || sgn(v) != 0;
  EXPECT_TRUE(nonzero);
  for (const QVector& row : n) EXPECT_EQ(sgn(dot(row, *u)), 0);
  // Dependent rows: row 39 = row 0 + row 1; full column count, still a null vector exists.
  QMatrix dep = n;
  dep.push_back(QVector(k));
  for (int j = 0; j < k; ++j) dep.back()[j] = n[0][j] + n[1][j];
  auto w = nullspace_vector(dep, k);
  ASSERT_TRUE(w);
  for (const QVector& row : dep) EXPECT_EQ(sgn(dot(row, *w)), 0);
}

}  // namespace
}  // namespace tsep::detail
