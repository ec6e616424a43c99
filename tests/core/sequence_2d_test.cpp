// Separability by sequences of translations (Chapter 3) on 2D assemblies with known answers:
// non-monotone plans through zero-clearance channels, closed pockets proved not separable by a
// complete expansion, limits. Every separable answer carries a plan that passed the independent
// verification; the tests also re-check where the plan goes.
#include <gtest/gtest.h>

#include <array>

#include "query_test_assemblies.hpp"
#include "tsep/error.hpp"
#include "tsep/query.hpp"

namespace tsep {
namespace {

using test::box;
using test::make;

QueryResult run(const Assembly& a, Query q, long max_cells = 0) {
  QueryOptions o;
  o.query = q;
  o.max_cells = max_cells;
  return check_assembly(a, o);
}

// A block [1,3]^2 in an L-shaped channel of exactly its size: along y = 1..3 to the bend at
// x = 5..7, then up; open at the top unless `closed` (then the vertical arm ends at y = 9).
Assembly l_channel(bool closed) {
  Part frame;
  frame.name = "frame";
  frame.fixed = true;
  if (closed) {
    frame.regions.push_back(Polygon2{{{0, 0}, {10, 0}, {10, 10}, {0, 10}},
                                     {{{1, 1}, {1, 3}, {5, 3}, {5, 9}, {7, 9}, {7, 1}}}});
  } else {
    frame.regions.push_back(Polygon2{
        {{0, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 1}, {1, 1}, {1, 3}, {5, 3}, {5, 10}, {0, 10}},
        {}});
  }
  return make({frame, box("block", 1, 1, 3, 3)});
}

// Where the plan puts every part after each step (the sum of the translations so far).
std::vector<std::vector<std::array<double, 2>>> positions(const QueryResult& r, std::size_t k) {
  std::vector<std::array<double, 2>> pos(k, {0.0, 0.0});
  std::vector<std::vector<std::array<double, 2>>> out;
  for (const PlanStep& s : r.plan.steps) {
    for (const Move& m : s.moves) {
      pos[m.part][0] += m.translation[0];
      pos[m.part][1] += m.translation[1];
    }
    out.push_back(pos);
  }
  return out;
}

TEST(Sequence2d, LChannelNeedsTwoTranslations) {
  const Assembly a = l_channel(false);
  EXPECT_EQ(run(a, Query::kOneshot).verdict, Verdict::kNotSeparable);
  const QueryResult r = run(a, Query::kSequence);
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  EXPECT_TRUE(r.verified);
  ASSERT_GE(r.plan.steps.size(), 2u);
  // The block must reach the bend (x + 4) before it can rise; it ends above the frame.
  const auto pos = positions(r, 2);
  bool at_bend = false;
  for (const auto& p : pos) at_bend = at_bend || (p[1][0] == 4.0 && p[1][1] == 0.0);
  EXPECT_TRUE(at_bend);
  EXPECT_EQ(pos.back()[1][0], 4.0);
  EXPECT_GE(pos.back()[1][1], 7.0);
  EXPECT_EQ(r.groups.size(), 2u);
  EXPECT_GE(r.stats.cells, 2);
  EXPECT_GE(r.stats.door_tests, 1);
  EXPECT_GE(r.stats.unboundedness_tests, 2);
}

// The assembly under the linear map (x, y) -> (a x + b y, c x + d y) (determinant > 0, so the
// orientation of the rings is kept); integer entries keep every vertex an integer.
Assembly mapped(Assembly a, double m00, double m01, double m10, double m11) {
  auto f = [&](Vec2& v) { v = Vec2{m00 * v.x + m01 * v.y, m10 * v.x + m11 * v.y}; };
  for (Part& p : a.parts) {
    for (Polygon2& poly : p.regions) {
      for (Vec2& v : poly.outer) f(v);
      for (auto& h : poly.holes) {
        for (Vec2& v : h) f(v);
      }
    }
  }
  return a;
}

// The L-channel rotated by atan(4/3) and scaled by 5: every wall slanted, the block's free
// placements are segments on lines like 3x + 4y = c (implicit equalities no rounding keeps).
TEST(Sequence2d, RotatedLChannelPlanIsExact) {
  const Assembly a = mapped(l_channel(false), 3, -4, 4, 3);
  const QueryResult r = run(a, Query::kSequence);
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  EXPECT_TRUE(r.verified);
  ASSERT_GE(r.plan.steps.size(), 2u);
  const auto pos = positions(r, 2);
  bool at_bend = false;  // the bend (4, 0) rotated: (12, 16)
  for (const auto& p : pos) at_bend = at_bend || (p[1][0] == 12.0 && p[1][1] == 16.0);
  EXPECT_TRUE(at_bend);
  // Back in the channel's own coordinates: x = 4 (the vertical arm), y >= 7 (above the frame).
  const double x = (3 * pos.back()[1][0] + 4 * pos.back()[1][1]) / 25;
  const double y = (-4 * pos.back()[1][0] + 3 * pos.back()[1][1]) / 25;
  EXPECT_NEAR(x, 4.0, 1e-9);
  EXPECT_GE(y, 7.0 - 1e-9);
  for (const auto& p : pos) EXPECT_EQ(p[0][0] == 0.0 && p[0][1] == 0.0, true);  // frame fixed
}

// A parallelogram block in a zero-clearance slot along the 3-4-5 direction (4, 3) that bends
// upwards: the L-channel under (x, y) -> (4x, 3x + 5y). The block slides by (16, 12) to the bend,
// then up; its free placements in the slanted arm satisfy 3x - 4y = 0 exactly.
TEST(Sequence2d, ParallelogramInSlantedSlotBends) {
  const Assembly a = mapped(l_channel(false), 4, 0, 3, 5);
  EXPECT_EQ(run(a, Query::kOneshot).verdict, Verdict::kNotSeparable);
  const QueryResult r = run(a, Query::kSequence);
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  EXPECT_TRUE(r.verified);
  ASSERT_GE(r.plan.steps.size(), 2u);
  const auto pos = positions(r, 2);
  bool at_bend = false;
  for (const auto& p : pos) {
    at_bend = at_bend || (p[1][0] == 16.0 && p[1][1] == 12.0);
    // Inside the slanted arm the block stays on the line 3x = 4y; in the vertical arm x = 16.
    EXPECT_TRUE(3 * p[1][0] == 4 * p[1][1] || p[1][0] == 16.0);
  }
  EXPECT_TRUE(at_bend);
  EXPECT_EQ(pos.back()[1][0], 16.0);
  EXPECT_GE(pos.back()[1][1], 47.0);
  // The closed version is proved stuck.
  EXPECT_EQ(run(mapped(l_channel(true), 4, 0, 3, 5), Query::kSequence).verdict,
            Verdict::kNotSeparable);
}

TEST(Sequence2d, ClosedLPocketIsProvedNotSeparable) {
  const Assembly a = l_channel(true);
  const QueryResult r = run(a, Query::kSequence);
  EXPECT_EQ(r.verdict, Verdict::kNotSeparable);
  EXPECT_TRUE(r.plan.steps.empty());
  // The block can move inside the pocket: more than the initial D-node was expanded.
  EXPECT_GE(r.stats.cells, 2);
  EXPECT_EQ(r.stats.unboundedness_tests, r.stats.cells);
}

TEST(Sequence2d, CellLimitGivesUndecided) {
  const QueryResult r = run(l_channel(true), Query::kSequence, 1);
  EXPECT_EQ(r.verdict, Verdict::kUndecided);
  EXPECT_EQ(r.reason, "cell_limit");
}

TEST(Sequence2d, BlockOnTableLeavesInOneStep) {
  const Assembly a = make({box("table", 0, 0, 10, 1, true), box("block", 2, 1, 4, 3)});
  const QueryResult r = run(a, Query::kSequence);
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  EXPECT_TRUE(r.verified);
  ASSERT_EQ(r.plan.steps.size(), 1u);
  ASSERT_EQ(r.plan.steps[0].moves.size(), 1u);
  EXPECT_EQ(r.plan.steps[0].moves[0].part, 1);
  EXPECT_GE(r.plan.steps[0].moves[0].translation[1], 0.0);  // never into the table
  EXPECT_EQ(r.stats.cells, 1);                              // the initial D-node is unbounded
}

TEST(Sequence2d, BlockInClosedFrameIsStuck) {
  Part frame;
  frame.name = "frame";
  frame.fixed = true;
  frame.regions.push_back(
      Polygon2{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{1, 1}, {1, 9}, {9, 9}, {9, 1}}}});
  const QueryResult r = run(make({frame, box("block", 3, 3, 5, 5)}), Query::kSequence);
  EXPECT_EQ(r.verdict, Verdict::kNotSeparable);
}

TEST(Sequence2d, StackInAShaftComesOutTopFirstOrTogether) {
  // Two blocks stacked in a shaft of their width, open at the top: a sequence frees them.
  Part frame;
  frame.name = "frame";
  frame.fixed = true;
  for (auto [x0, y0, x1, y1] :
       std::vector<std::array<double, 4>>{{0, 0, 4, 1}, {0, 1, 1, 8}, {3, 1, 4, 8}}) {
    frame.regions.push_back(Polygon2{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}});
  }
  const Assembly a = make({frame, box("low", 1, 1, 3, 3), box("high", 1, 3, 3, 5)});
  const QueryResult r = run(a, Query::kSequence);
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  EXPECT_TRUE(r.verified);
  for (const PlanStep& s : r.plan.steps) {
    for (const Move& m : s.moves) EXPECT_EQ(m.translation[0], 0.0);  // the shaft is exact
  }
}

}  // namespace
}  // namespace tsep
