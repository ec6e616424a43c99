// Tests of the difference-constraint engine (5.3): the difference form of rows, incremental
// feasibility with checkpoint / rollback, witnesses, negative-cycle certificates and the
// unboundedness test by reachability. Oracles: the LP facade's exact simplex
// (LinearProgram::solve_exact), test_unboundedness_exact (Table 4.1) and a plain Bellman-Ford
// in this file. Every certificate is re-checked here against the given rows in GMP arithmetic.
#include "sequence/difference_constraints.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "lp/linear_program.hpp"
#include "tsep/error.hpp"
#include "unbounded/exact_cell.hpp"

namespace tsep::detail {
namespace {

ExactCellRow row(std::vector<std::pair<int, Q>> e, RowType t, Q b) {
  return {std::move(e), t, std::move(b)};
}
ExactCellRow ge(std::vector<std::pair<int, Q>> e, Q b) {
  return row(std::move(e), RowType::kGreaterEqual, std::move(b));
}
ExactCellRow eq(std::vector<std::pair<int, Q>> e, Q b) {
  return row(std::move(e), RowType::kEqual, std::move(b));
}

Q dot(const ExactCellRow& r, const QVector& x) {
  Q s = 0;
  for (const auto& [j, q] : r.entries) s += q * x[j];
  return s;
}

bool satisfies(const std::vector<ExactCellRow>& rows, const QVector& x) {
  for (const ExactCellRow& r : rows) {
    const Q v = dot(r, x);
    if (r.type == RowType::kEqual ? v != r.b : v < r.b) return false;
  }
  return true;
}

// u != 0 and every row homogeneous (Definition 11's direction).
bool is_direction(const std::vector<ExactCellRow>& rows, const QVector& u) {
  bool nonzero = false;
  for (const Q& v : u) nonzero = nonzero || sgn(v) != 0;
  if (!nonzero) return false;
  for (const ExactCellRow& r : rows) {
    const int s = sgn(dot(r, u));
    if (s < 0 || (r.type == RowType::kEqual && s != 0)) return false;
  }
  return true;
}

// The cycle's multipliers on the given rows: >= 0 on >= rows, sum lambda a = 0, sum lambda b > 0.
bool is_infeasibility_certificate(const std::vector<ExactCellRow>& rows, int num_vars,
                                  const std::vector<DiffRow>& diff,
                                  const std::vector<CycleEdge>& cycle) {
  if (cycle.empty()) return false;
  QVector combo(num_vars, Q(0));
  Q rhs = 0;
  for (const auto& [i, lambda] : cycle_multipliers(diff, cycle)) {
    if (rows[i].type == RowType::kGreaterEqual && sgn(lambda) < 0) return false;
    for (const auto& [j, q] : rows[i].entries) combo[j] += lambda * q;
    rhs += lambda * rows[i].b;
  }
  for (const Q& v : combo) {
    if (sgn(v) != 0) return false;
  }
  return sgn(rhs) > 0;
}

LpStatus lp_exact(const std::vector<ExactCellRow>& rows, int num_vars) {
  LinearProgram lp(num_vars);
  for (const ExactCellRow& r : rows) {
    lp.add_row_q(r.entries, r.type == RowType::kEqual ? LpSense::kEqual : LpSense::kGreaterEqual,
                 r.b);
  }
  return lp.solve_exact();
}

// Independent oracle: Bellman-Ford from a virtual source on the edges of the difference rows.
bool bellman_ford_feasible(const std::vector<DiffRow>& rows, int num_vars, int dim) {
  struct E {
    int from, to;
    Q w;
  };
  std::vector<E> edges;
  auto v = [&](int k, int axis) { return k == kConstant ? num_vars + axis : k; };
  for (const DiffRow& r : rows) {
    const int axis =
        r.plus != kConstant ? r.plus % dim : (r.minus != kConstant ? r.minus % dim : 0);
    edges.push_back({v(r.plus, axis), v(r.minus, axis), -r.c});
    if (r.type == RowType::kEqual) edges.push_back({v(r.minus, axis), v(r.plus, axis), r.c});
  }
  const int n = num_vars + dim;
  QVector d(n, Q(0));
  for (int it = 0; it <= n; ++it) {
    bool changed = false;
    for (const E& e : edges) {
      if (d[e.from] + e.w < d[e.to]) {
        d[e.to] = d[e.from] + e.w;
        changed = true;
      }
    }
    if (!changed) return true;
  }
  return false;
}

TEST(DifferenceRows, ScalesAndOrientsRows) {
  // 3 x_0 - 3 x_2 >= 1 (dim 2: both on axis 0) -> x_0 - x_2 >= 1/3, scale 3.
  auto d = as_difference_row(ge({{0, Q(3)}, {2, Q(-3)}}, Q(1)), 2);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->plus, 0);
  EXPECT_EQ(d->minus, 2);
  EXPECT_EQ(d->c, Q(1, 3));
  EXPECT_EQ(d->scale, Q(3));
  // -1/2 x_0 + 1/2 x_2 = 5 -> x_2 - x_0 = 10.
  d = as_difference_row(eq({{0, Q(-1, 2)}, {2, Q(1, 2)}}, Q(5)), 2);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->plus, 2);
  EXPECT_EQ(d->minus, 0);
  EXPECT_EQ(d->c, Q(10));
  EXPECT_EQ(d->type, RowType::kEqual);
  // -2 x_3 >= 4 -> 0 - x_3 >= 2.
  d = as_difference_row(ge({{3, Q(-2)}}, Q(4)), 2);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->plus, kConstant);
  EXPECT_EQ(d->minus, 3);
  EXPECT_EQ(d->c, Q(2));
  // Repeated indices add up: x_1 + x_1 - x_1 >= 2 is x_1 >= 2; x_1 - x_1 >= -1 is 0 >= -1.
  d = as_difference_row(ge({{1, Q(1)}, {1, Q(1)}, {1, Q(-1)}}, Q(2)), 2);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->plus, 1);
  EXPECT_EQ(d->minus, kConstant);
  d = as_difference_row(ge({{1, Q(1)}, {1, Q(-1)}}, Q(-1)), 2);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->plus, kConstant);
  EXPECT_EQ(d->minus, kConstant);
  // Not difference rows: two axes, unequal magnitudes, equal signs, three variables.
  EXPECT_FALSE(as_difference_row(ge({{0, Q(1)}, {3, Q(-1)}}, Q(0)), 2));
  EXPECT_FALSE(as_difference_row(ge({{0, Q(1)}, {2, Q(-2)}}, Q(0)), 2));
  EXPECT_FALSE(as_difference_row(ge({{0, Q(1)}, {2, Q(1)}}, Q(0)), 2));
  EXPECT_FALSE(as_difference_row(ge({{0, Q(1)}, {2, Q(-1)}, {4, Q(1)}}, Q(0)), 2));
  EXPECT_FALSE(as_difference_rows({ge({{0, Q(1)}}, Q(0)), ge({{0, Q(1)}, {1, Q(-1)}}, Q(0))}, 2));
  EXPECT_TRUE(as_difference_rows({ge({{0, Q(1)}}, Q(0)), ge({{0, Q(1)}, {1, Q(-1)}}, Q(0))}, 1));
}

TEST(DifferenceSystem, WitnessSatisfiesRows) {
  // One axis, parts 0..3: x_1 >= x_0 + 2, x_2 >= x_1 + 1/3, x_3 = x_2 - 5, x_0 = 0, x_3 <= 7.
  const std::vector<ExactCellRow> rows = {
      ge({{1, Q(1)}, {0, Q(-1)}}, Q(2)),
      ge({{2, Q(2)}, {1, Q(-2)}}, Q(2, 3)),
      eq({{3, Q(1)}, {2, Q(-1)}}, Q(-5)),
      eq({{0, Q(1)}}, Q(0)),
      ge({{3, Q(-1)}}, Q(-7)),
  };
  DifferenceSystem sys(4, 1);
  ASSERT_TRUE(sys.add_rows(rows));
  ASSERT_TRUE(sys.feasible());
  EXPECT_TRUE(sys.negative_cycle().empty());
  const QVector x = sys.witness();
  EXPECT_TRUE(satisfies(rows, x));
  EXPECT_EQ(x[0], Q(0));
  // 0 = x_0 <= x_1 - 2 <= x_2 - 7/3 and x_2 = x_3 + 5 <= 12: bounded.
  EXPECT_FALSE(sys.unbounded_direction());
  // Without x_3 <= 7, parts 1..3 move up together: u = +1 on the ancestors of x_1.
  sys.rollback(4);
  auto u = sys.unbounded_direction();
  ASSERT_TRUE(u);
  EXPECT_EQ(*u, (QVector{0, 1, 1, 1}));
  EXPECT_TRUE(is_direction({rows.begin(), rows.begin() + 4}, *u));
}

TEST(DifferenceSystem, NegativeCycleCertificateAndRollback) {
  // dim 2, parts 0, 1: x-coordinates 0 and 2. x_2 - x_0 >= 1 feasible; then x_0 - x_2 >= -1/2
  // closes the cycle 0 -> 2 -> 0 of weight -1 + 1/2 < 0.
  std::vector<ExactCellRow> rows = {ge({{2, Q(1)}, {0, Q(-1)}}, Q(1)),
                                    ge({{0, Q(4)}, {2, Q(-4)}}, Q(-2))};
  DifferenceSystem sys(4, 2);
  sys.add(*as_difference_row(rows[0], 2));
  const int mark = sys.checkpoint();
  sys.add(*as_difference_row(rows[1], 2));
  ASSERT_FALSE(sys.feasible());
  EXPECT_THROW(sys.witness(), InternalError);
  ASSERT_EQ(sys.negative_cycle().size(), 2u);
  EXPECT_TRUE(is_infeasibility_certificate(rows, 4, sys.rows(), sys.negative_cycle()));
  // Rows added while infeasible stay unprocessed; the system stays infeasible.
  sys.add(*as_difference_row(ge({{1, Q(1)}}, Q(3)), 2));
  EXPECT_FALSE(sys.feasible());
  sys.rollback(mark);
  EXPECT_TRUE(sys.feasible());
  EXPECT_EQ(sys.num_rows(), 1);
  EXPECT_TRUE(satisfies({rows[0]}, sys.witness()));
}

TEST(DifferenceSystem, EqualityCycleUsesNegatedRow) {
  // x_1 = x_0 + 2 and x_1 - x_0 >= 3: the cycle uses the equality negated.
  const std::vector<ExactCellRow> rows = {eq({{1, Q(1)}, {0, Q(-1)}}, Q(2)),
                                          ge({{1, Q(1)}, {0, Q(-1)}}, Q(3))};
  DifferenceSystem sys(2, 1);
  ASSERT_TRUE(sys.add_rows(rows));
  ASSERT_FALSE(sys.feasible());
  bool negated = false;
  for (const CycleEdge& e : sys.negative_cycle()) negated = negated || (e.row == 0 && e.sign < 0);
  EXPECT_TRUE(negated);
  EXPECT_TRUE(is_infeasibility_certificate(rows, 2, sys.rows(), sys.negative_cycle()));
  // An equality that contradicts itself with a single-variable row: x_0 = 1, x_0 >= 2.
  DifferenceSystem s2(2, 1);
  const std::vector<ExactCellRow> r2 = {eq({{0, Q(1)}}, Q(1)), ge({{0, Q(1)}}, Q(2))};
  ASSERT_TRUE(s2.add_rows(r2));
  ASSERT_FALSE(s2.feasible());
  EXPECT_TRUE(is_infeasibility_certificate(r2, 2, s2.rows(), s2.negative_cycle()));
}

TEST(DifferenceSystem, ConstantRows) {
  DifferenceSystem sys(2, 2);
  sys.add(*as_difference_row(ge({}, Q(-1)), 2));  // 0 >= -1
  EXPECT_TRUE(sys.feasible());
  const std::vector<ExactCellRow> rows = {ge({}, Q(-1)), ge({}, Q(1))};
  sys.add(*as_difference_row(rows[1], 2));  // 0 >= 1
  ASSERT_FALSE(sys.feasible());
  ASSERT_EQ(sys.negative_cycle().size(), 1u);
  EXPECT_EQ(sys.negative_cycle()[0].row, 1);
  EXPECT_TRUE(is_infeasibility_certificate(rows, 2, sys.rows(), sys.negative_cycle()));
}

TEST(DifferenceSystem, RejectsBadRows) {
  DifferenceSystem sys(4, 2);
  DiffRow r;
  r.plus = 4;
  EXPECT_THROW(sys.add(r), InternalError);
  r.plus = 0;
  r.minus = 1;  // axis 0 against axis 1
  EXPECT_THROW(sys.add(r), InternalError);
  EXPECT_FALSE(sys.add_rows({ge({{0, Q(1)}, {1, Q(1)}}, Q(0))}));
  EXPECT_EQ(sys.num_rows(), 0);
  EXPECT_THROW(sys.rollback(1), InternalError);
}

TEST(DifferenceSystem, BoundedWhenEveryCoordinateIsPinnedBothWays) {
  // 2D, part 0 fixed, part 1 in the box 1 <= x - x0 <= 2, -1 <= y - y0 <= 3: bounded.
  std::vector<ExactCellRow> rows = {
      eq({{0, Q(1)}}, Q(0)),
      eq({{1, Q(1)}}, Q(0)),
      ge({{2, Q(1)}, {0, Q(-1)}}, Q(1)),
      ge({{0, Q(1)}, {2, Q(-1)}}, Q(-2)),
      ge({{3, Q(1)}, {1, Q(-1)}}, Q(-1)),
  };
  DifferenceSystem sys(4, 2);
  ASSERT_TRUE(sys.add_rows(rows));
  ASSERT_TRUE(sys.feasible());
  // y of part 1 is free above: u = +e_3.
  auto u = sys.unbounded_direction();
  ASSERT_TRUE(u);
  EXPECT_EQ(*u, (QVector{0, 0, 0, 1}));
  EXPECT_TRUE(is_direction(rows, *u));
  const int mark = sys.checkpoint();
  rows.push_back(ge({{1, Q(1)}, {3, Q(-1)}}, Q(-3)));
  sys.add(*as_difference_row(rows.back(), 2));
  EXPECT_FALSE(sys.unbounded_direction());
  sys.rollback(mark);
  EXPECT_TRUE(sys.unbounded_direction());
  // Free from below only: u = -e_3 (descendants of 3).
  DifferenceSystem below(4, 2);
  std::vector<ExactCellRow> rb(rows.begin(), rows.begin() + 4);
  rb.push_back(rows.back());
  ASSERT_TRUE(below.add_rows(rb));
  u = below.unbounded_direction();
  ASSERT_TRUE(u);
  EXPECT_EQ(*u, (QVector{0, 0, 0, -1}));
  // Nothing fixed, one row per axis: the whole assembly translates (u = +1 on axis 0).
  DifferenceSystem loose(4, 2);
  ASSERT_TRUE(
      loose.add_rows({ge({{2, Q(1)}, {0, Q(-1)}}, Q(1)), ge({{3, Q(1)}, {1, Q(-1)}}, Q(1))}));
  u = loose.unbounded_direction();
  ASSERT_TRUE(u);
  EXPECT_EQ(*u, (QVector{1, 0, 1, 0}));
}

// Random cells of difference rows over `parts` parts and `dim` axes: a hidden point p with small
// rational coordinates; rows through p with random slack (feasible), sometimes a row cut off
// past p (then maybe empty); each row multiplied by a random positive rational; sometimes
// part 0 fixed (x_0 = 0 on every axis, as in the search); single-variable rows now and then.
struct RandomCell {
  int parts, dim;
  std::vector<ExactCellRow> rows;
};

RandomCell random_cell(std::mt19937_64& rng) {
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  // mpq_class(p, q) is not canonical: GMP requires canonical operands.
  auto frac = [](int p, int q) {
    Q v(p, q);
    v.canonicalize();
    return v;
  };
  RandomCell c;
  c.parts = uni(2, 6);
  c.dim = uni(1, 2);
  const int n = c.parts * c.dim;
  QVector p(n);
  for (Q& v : p) v = frac(uni(-12, 12), uni(1, 3));
  const bool fixed = uni(0, 2) > 0;
  if (fixed) {
    for (int a = 0; a < c.dim; ++a) {
      p[a] = 0;
      c.rows.push_back(eq({{a, Q(1)}}, Q(0)));
    }
  }
  const int m = uni(1, 3 * n);
  const bool cut = uni(0, 2) == 0;
  for (int r = 0; r < m; ++r) {
    const int axis = uni(0, c.dim - 1);
    const int i = c.dim * uni(0, c.parts - 1) + axis;
    int j = c.dim * uni(0, c.parts - 1) + axis;
    const bool single = uni(0, 5) == 0;
    if (!single && j == i) j = c.dim * ((j / c.dim + 1) % c.parts) + axis;
    const Q scale = frac(uni(1, 7), uni(1, 4));
    const int sign = uni(0, 1) ? 1 : -1;
    ExactCellRow row;
    Q value = single ? p[i] : p[i] - p[j];
    row.entries.emplace_back(i, Q(sign) * scale);
    if (!single) row.entries.emplace_back(j, Q(-sign) * scale);
    value *= Q(sign);
    row.type = uni(0, 6) == 0 ? RowType::kEqual : RowType::kGreaterEqual;
    Q slack = row.type == RowType::kEqual ? Q(0) : frac(uni(0, 4), uni(1, 2));
    if (cut && r == m - 1) slack = -frac(uni(1, 6), uni(1, 2));  // past p: maybe empty
    row.b = (value - slack) * scale;
    c.rows.push_back(std::move(row));
  }
  std::shuffle(c.rows.begin(), c.rows.end(), rng);
  return c;
}

// Feasibility against the exact simplex, the witness, the negative-cycle certificate, and the
// verdict of Table 4.1's test (test_unboundedness_exact) with both directions checked.
TEST(DifferenceSystem, AgreesWithLpAndUnboundednessTestOnRandomCells) {
  std::mt19937_64 rng(20240611);
  int counts[3] = {0, 0, 0};
  for (int trial = 0; trial < 400; ++trial) {
    SCOPED_TRACE(trial);
    const RandomCell c = random_cell(rng);
    const int n = c.parts * c.dim;
    ExactCell cell{n, c.rows};
    auto res = test_unboundedness_difference(cell, c.dim);
    ASSERT_TRUE(res);
    const LpStatus lp = lp_exact(c.rows, n);
    ASSERT_TRUE(lp == LpStatus::kOptimal || lp == LpStatus::kInfeasible);
    ASSERT_EQ(res->verdict == CellVerdict::kEmpty, lp == LpStatus::kInfeasible);
    ASSERT_EQ(res->verdict == CellVerdict::kEmpty, !bellman_ford_feasible(res->rows, n, c.dim));
    if (res->verdict == CellVerdict::kEmpty) {
      EXPECT_TRUE(is_infeasibility_certificate(c.rows, n, res->rows, res->cycle));
    } else {
      EXPECT_TRUE(satisfies(c.rows, res->point));
    }
    if (res->verdict == CellVerdict::kUnbounded) {
      EXPECT_TRUE(is_direction(c.rows, res->direction));
      for (const Q& v : res->direction) EXPECT_TRUE(v == 0 || v == 1 || v == -1);
    }
    const UnboundedResult ref = test_unboundedness_exact(cell, {});
    ASSERT_EQ(ref.verdict, res->verdict)
        << to_string(ref.verdict) << " vs " << to_string(res->verdict);
    if (ref.verdict == CellVerdict::kUnbounded) {
      QVector u;
      for (const std::string& s : ref.direction_exact) u.emplace_back(s);
      EXPECT_TRUE(is_direction(c.rows, u));
    }
    ++counts[static_cast<int>(res->verdict)];
  }
  // The generator covers every verdict.
  EXPECT_GE(counts[static_cast<int>(CellVerdict::kUnbounded)], 40);
  EXPECT_GE(counts[static_cast<int>(CellVerdict::kBounded)], 40);
  EXPECT_GE(counts[static_cast<int>(CellVerdict::kEmpty)], 40);
}

// The door-test pattern of the search: a feasible base, then many (checkpoint, add a few rows,
// feasible?, rollback) rounds, nested now and then; after each step the verdict matches a
// Bellman-Ford on the rows present, and the witness satisfies them.
TEST(DifferenceSystem, CheckpointRollbackMatchesFromScratch) {
  std::mt19937_64 rng(77);
  int infeasible = 0;
  for (int trial = 0; trial < 60; ++trial) {
    SCOPED_TRACE(trial);
    RandomCell base = random_cell(rng);
    const int n = base.parts * base.dim;
    DifferenceSystem sys(n, base.dim);
    std::vector<ExactCellRow> present;
    std::vector<int> marks;
    for (int step = 0; step < 40; ++step) {
      const int op = std::uniform_int_distribution<int>(0, 3)(rng);
      if (op == 0 && !marks.empty()) {
        sys.rollback(marks.back());
        present.resize(marks.back());
        marks.pop_back();
      } else {
        if (op == 1) marks.push_back(sys.checkpoint());
        // A few rows of another random cell of the same shape.
        RandomCell more;
        do {
          more = random_cell(rng);
        } while (more.parts != base.parts || more.dim != base.dim);
        const int k = std::uniform_int_distribution<int>(1, 3)(rng);
        for (int r = 0; r < k && r < static_cast<int>(more.rows.size()); ++r) {
          present.push_back(more.rows[r]);
          ASSERT_TRUE(sys.add_rows({more.rows[r]}));
        }
      }
      ASSERT_EQ(sys.num_rows(), static_cast<int>(present.size()));
      const auto diff = as_difference_rows(present, base.dim);
      ASSERT_TRUE(diff);
      ASSERT_EQ(sys.feasible(), bellman_ford_feasible(*diff, n, base.dim));
      if (sys.feasible()) {
        EXPECT_TRUE(satisfies(present, sys.witness()));
      } else {
        ++infeasible;
        EXPECT_TRUE(is_infeasibility_certificate(present, n, sys.rows(), sys.negative_cycle()));
      }
    }
  }
  EXPECT_GT(infeasible, 50);
}

}  // namespace
}  // namespace tsep::detail
