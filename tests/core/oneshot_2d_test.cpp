// Single-handed and m-handed one-shot queries on 2D assemblies with known answers; every
// separable answer carries a plan that passed the independent verification, and the tests
// re-check the motion themselves against the geometry.
#include <gtest/gtest.h>

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <optional>
#include <random>

#include "query_test_assemblies.hpp"
#include "tsep/error.hpp"
#include "tsep/query.hpp"

namespace tsep {
namespace {

// A fixed frame: the square [0,10]^2 with the hole [1,9]x[1,9], open at the top when `open`;
// built from touching boxes so that the test's own box check applies to it.
Part frame(bool open) {
  Part p;
  p.name = "frame";
  p.fixed = true;
  std::vector<std::array<double, 4>> boxes{{0, 0, 10, 1}, {0, 1, 1, 10}, {9, 1, 10, 10}};
  if (!open) boxes.push_back({1, 9, 9, 10});
  for (auto [x0, y0, x1, y1] : boxes) {
    p.regions.push_back(Polygon2{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}});
  }
  return p;
}

using test::box;
using test::make;

QueryResult run(const Assembly& a, Query q) {
  QueryOptions o;
  o.query = q;
  return check_assembly(a, o);
}

using test::as_box;
using test::boxes_collide;

// The test's own check of a one-step plan: along the step and on beyond it (the motion
// continues to infinity), no two parts made of boxes ever have overlapping interiors; fixed
// parts rest; the groups cover the parts. Parts that are not made of boxes are left to the
// library's verifier (verified == true).
void expect_consistent(const Assembly& a, const QueryResult& r) {
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  EXPECT_TRUE(r.verified);
  ASSERT_EQ(r.plan.steps.size(), 1u);
  ASSERT_EQ(r.velocities.size(), a.parts.size());
  std::vector<std::array<mpq_class, 2>> vel(a.parts.size(), {mpq_class(0), mpq_class(0)});
  for (const Move& m : r.plan.steps[0].moves) {
    vel[m.part] = {mpq_class(m.translation[0]), mpq_class(m.translation[1])};
  }
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    if (a.parts[i].fixed) {
      EXPECT_EQ(r.velocities[i][0], 0.0);
      EXPECT_EQ(r.velocities[i][1], 0.0);
      EXPECT_TRUE(sgn(vel[i][0]) == 0 && sgn(vel[i][1]) == 0) << a.parts[i].name << " is fixed";
    }
  }
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    for (std::size_t j = i + 1; j < a.parts.size(); ++j) {
      for (const Polygon2& gi : a.parts[i].regions) {
        for (const Polygon2& gj : a.parts[j].regions) {
          const auto bi = as_box(gi), bj = as_box(gj);
          if (!bi || !bj) continue;
          EXPECT_FALSE(boxes_collide(*bi, *bj, vel[i], vel[j]))
              << a.parts[i].name << " and " << a.parts[j].name << " collide";
        }
      }
    }
  }
  std::size_t in_groups = 0;
  for (const auto& g : r.groups) in_groups += g.size();
  EXPECT_EQ(in_groups, a.parts.size());
  EXPECT_GE(r.groups.size(), 2u);
}

TEST(Oneshot2d, TheTestsOwnBoxCheckSeesCollisions) {
  // The independent check must be able to fail: a block pushed into the table collides, one
  // lifted off does not, one sliding along the table's top does not.
  const std::array<mpq_class, 4> table{0, 10, 0, 1}, block{2, 4, 1, 3};
  const std::array<mpq_class, 2> still{0, 0};
  EXPECT_TRUE(boxes_collide(block, table, {0, -1}, still));
  EXPECT_TRUE(boxes_collide(block, table, {1, -1}, still));
  EXPECT_FALSE(boxes_collide(block, table, {0, 1}, still));
  EXPECT_FALSE(boxes_collide(block, table, {1, 0}, still));
  // Far apart but on a collision course: it happens later, and is still seen.
  EXPECT_TRUE(boxes_collide({20, 21, 0, 1}, {0, 1, 0, 1}, {-1, 0}, still));
}

TEST(Oneshot2d, BlockOnTableLiftsOff) {
  Assembly a = make({box("table", 0, 0, 10, 1, true), box("block", 2, 1, 4, 3)});
  for (Query q : {Query::kSingle, Query::kOneshot}) {
    auto r = run(a, q);
    expect_consistent(a, r);
    EXPECT_EQ(r.hands, 1);
    ASSERT_EQ(r.plan.steps[0].moves.size(), 1u);
    EXPECT_EQ(r.plan.steps[0].moves[0].part, 1);
    // The block leaves the table upwards or sideways-up, never into it.
    EXPECT_GE(r.velocities[1][1], 0.0);
  }
}

TEST(Oneshot2d, BlockInClosedFrameIsStuck) {
  Assembly a = make({frame(false), box("block", 3, 3, 5, 5)});
  for (Query q : {Query::kSingle, Query::kOneshot}) {
    auto r = run(a, q);
    EXPECT_EQ(r.verdict, Verdict::kNotSeparable) << to_string(q);
    EXPECT_TRUE(r.plan.steps.empty());
  }
  // The geometry agrees: whichever way the block moves (the frame is fixed, so relative motion
  // is the block's own), it runs into one of the frame's boxes.
  const auto block = as_box(a.parts[1].regions[0]);
  ASSERT_TRUE(block);
  const std::array<mpq_class, 2> still{0, 0};
  for (int dx = -3; dx <= 3; ++dx) {
    for (int dy = -3; dy <= 3; ++dy) {
      if (dx == 0 && dy == 0) continue;
      bool hits = false;
      for (const Polygon2& g : a.parts[0].regions) {
        hits = hits || boxes_collide(*block, *as_box(g), {dx, dy}, still);
      }
      EXPECT_TRUE(hits) << "the block escapes along (" << dx << ", " << dy << ")";
    }
  }
}

TEST(Oneshot2d, TouchingBlockInClosedFrameIsStuck) {
  // The block fills the cavity exactly (zero clearance on all sides).
  Assembly a = make({frame(false), box("block", 1, 1, 9, 9)});
  EXPECT_EQ(run(a, Query::kSingle).verdict, Verdict::kNotSeparable);
  EXPECT_EQ(run(a, Query::kOneshot).verdict, Verdict::kNotSeparable);
}

TEST(Oneshot2d, OpenFrameLetsTheBlockOutUpwardsOnly) {
  Assembly a = make({frame(true), box("block", 1, 1, 9, 4)});
  for (Query q : {Query::kSingle, Query::kOneshot}) {
    auto r = run(a, q);
    expect_consistent(a, r);
    EXPECT_EQ(r.velocities[1][0], 0.0);  // the walls touch both sides: straight up
    EXPECT_GT(r.velocities[1][1], 0.0);
  }
}

TEST(Oneshot2d, StackInOpenFrame) {
  // Two blocks stacked in the open frame, filling its width: they come out upwards.
  Assembly a = make({frame(true), box("low", 1, 1, 9, 3), box("high", 1, 3, 9, 5)});
  auto s = run(a, Query::kSingle);
  expect_consistent(a, s);
  auto o = run(a, Query::kOneshot);
  expect_consistent(a, o);
}

TEST(Oneshot2d, InitialOverlapIsBadInputNamingThePair) {
  Assembly a = make({box("a", 0, 0, 2, 2, true), box("b", 1, 1, 3, 3)});
  try {
    run(a, Query::kOneshot);
    ADD_FAILURE() << "accepted an overlapping placement";
  } catch (const BadInputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("\"a\""), std::string::npos) << m;
    EXPECT_NE(m.find("\"b\""), std::string::npos) << m;
  }
  // Within the tolerance the same placement is a contact.
  a.tolerance = 1.5;
  EXPECT_NO_THROW(run(a, Query::kOneshot));
}

TEST(Oneshot2d, PairwiseSeparatedAssembliesAreAlwaysSeparable) {
  // Section 2.2.3 A: if all pairs are initially separated there is always an m-handed
  // separating translation. Random disjoint boxes on a grid with gaps.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Part> parts;
    std::uniform_int_distribution<int> size(1, 3);
    int n = 3 + trial % 4;
    for (int i = 0; i < n; ++i) {
      const double x = 5.0 * (i % 3), y = 5.0 * (i / 3);
      parts.push_back(box("p" + std::to_string(i), x, y, x + size(rng), y + size(rng)));
    }
    Assembly a = make(parts);
    auto r = run(a, Query::kOneshot);
    expect_consistent(a, r);
  }
}

TEST(Oneshot2d, SingleSeparableImpliesOneshotSeparable) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 15; ++trial) {
    // Boxes resting in columns on a table, some touching: random heights.
    std::vector<Part> parts{box("table", 0, 0, 12, 1, true)};
    std::uniform_int_distribution<int> h(1, 2);
    for (int c = 0; c < 3; ++c) {
      double y = 1;
      for (int s = 0; s < 1 + (trial + c) % 3; ++s) {
        const double top = y + h(rng);
        parts.push_back(
            box("b" + std::to_string(c) + std::to_string(s), 4.0 * c, y, 4.0 * c + 3, top));
        y = top;
      }
    }
    Assembly a = make(parts);
    auto s = run(a, Query::kSingle);
    auto o = run(a, Query::kOneshot);
    if (s.verdict == Verdict::kSeparable) {
      expect_consistent(a, s);
      EXPECT_EQ(o.verdict, Verdict::kSeparable);
    }
    if (o.verdict == Verdict::kSeparable) expect_consistent(a, o);
  }
}

// Two hands needed: A sits in a vertical slot of the fixed frame F (it can only move up), B in
// a horizontal channel (only right), and A's tip fills a V-notch of B whose cone of relative
// directions is spanned by (-2, 1) and (-1, 2). A alone up, B alone right, or both along one
// direction: all blocked. A up and B right together: relative (-1, 1), inside the notch.
Assembly two_hands() {
  Part f;
  f.name = "F";
  f.fixed = true;
  for (auto [x0, y0, x1, y1] : std::vector<std::array<double, 4>>{
           {-1, -1, 10, 0}, {-1, 0, 0, 9}, {0, 2, 1, 9}, {2.5, 2, 10, 9}}) {
    f.regions.push_back(Polygon2{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}});
  }
  Part a;
  a.name = "A";
  a.regions.push_back(Polygon2{{{1, 2}, {2.5, 1.25}, {2.125, 2}, {2.5, 2}, {2.5, 8}, {1, 8}}, {}});
  Part b;
  b.name = "B";
  b.regions.push_back(
      Polygon2{{{0, 0}, {6, 0}, {6, 2}, {2.125, 2}, {2.5, 1.25}, {1, 2}, {0, 2}}, {}});
  return make({f, a, b});
}

TEST(Oneshot2d, TwoHandsNeeded) {
  Assembly a = two_hands();
  EXPECT_EQ(run(a, Query::kSingle).verdict, Verdict::kNotSeparable);
  auto r = run(a, Query::kOneshot);
  expect_consistent(a, r);
  EXPECT_EQ(r.hands, 2);
  // A moves straight up, B straight right.
  EXPECT_EQ(r.velocities[1][0], 0.0);
  EXPECT_GT(r.velocities[1][1], 0.0);
  EXPECT_GT(r.velocities[2][0], 0.0);
  EXPECT_EQ(r.velocities[2][1], 0.0);
}

TEST(Oneshot2d, OverlapDisassembleAndExpandRun) {
  Assembly a = make({box("table", 0, 0, 10, 1, true), box("block", 2, 1, 4, 3)});
  // Disassemble, expand and overlap are available now (sequence search): the block lifts off
  // (overlap: without any, docs/overlap.md).
  for (const Query q : {Query::kDisassemble, Query::kExpand, Query::kOverlap}) {
    const QueryResult r = run(a, q);
    EXPECT_EQ(r.verdict, Verdict::kSeparable);
    std::vector<std::array<mpq_class, 2>> pos(2, {mpq_class(0), mpq_class(0)});
    EXPECT_EQ(test::box_plan_problem(a, r.plan, pos), "");
  }
  Assembly one = make({box("only", 0, 0, 1, 1)});
  auto r = run(one, Query::kOneshot);
  EXPECT_EQ(r.verdict, Verdict::kSeparable);
}

}  // namespace
}  // namespace tsep

namespace tsep {
namespace {

TEST(PlanSvg2d, DrawsEveryPartInEveryFrameWithArrows) {
  Assembly a = two_hands();
  QueryOptions o;
  o.query = Query::kOneshot;
  auto r = check_assembly(a, o);
  const std::string svg = plan_svg_2d(a, r);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = svg.find(what); p != std::string::npos; p = svg.find(what, p + 1)) ++n;
    return n;
  };
  // 3 parts in 2 frames, plus the arrow marker's own path; one arrow per moving part.
  EXPECT_EQ(count("<path d="), 3u * 2u + 1u);
  EXPECT_EQ(count("<line "), 2u);
  EXPECT_NE(svg.find("2 hands"), std::string::npos);
  for (const char* name : {">F<", ">A<", ">B<"}) EXPECT_NE(svg.find(name), std::string::npos);
}

}  // namespace
}  // namespace tsep

namespace tsep {
namespace {

TEST(Oneshot2d, TargetMustEndUpAlone) {
  // Two blocks stacked in the open frame: "low" cannot leave alone (high is above it) and the
  // rest cannot leave it (the frame is fixed); "high" can.
  Assembly a = make({frame(true), box("low", 1, 1, 9, 3), box("high", 1, 3, 9, 5)});
  QueryOptions o;
  o.query = Query::kSingle;
  o.target = 1;
  EXPECT_EQ(check_assembly(a, o).verdict, Verdict::kNotSeparable);
  o.target = 2;
  auto r = check_assembly(a, o);
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  ASSERT_EQ(r.plan.steps[0].moves.size(), 1u);
  EXPECT_EQ(r.plan.steps[0].moves[0].part, 2);
  // A fixed target is freed when everything else can leave it together.
  Assembly t = make({box("table", 0, 0, 10, 1, true), box("block", 2, 1, 4, 3)});
  o.target = 0;
  auto rt = check_assembly(t, o);
  ASSERT_EQ(rt.verdict, Verdict::kSeparable);
  EXPECT_EQ(rt.plan.steps[0].moves[0].part, 1);
  // Not available with oneshot yet: refused, never silently ignored.
  o.query = Query::kOneshot;
  EXPECT_THROW(check_assembly(a, o), UnsupportedError);
}

}  // namespace
}  // namespace tsep

namespace tsep {
namespace {

TEST(Oneshot2d, BaseCellReducesTheSeparatedPair) {
  // Fig. 2.6 a: the fixed C lets A move only up and B only down; A and B are separated (a wall
  // between them), so their pair is a disjunction, but the base cell allows them only relative
  // motions upwards, all of which separate them: the reduction drops the pair's constraints
  // altogether and a single unboundedness test decides.
  Part c;
  c.name = "C";
  c.fixed = true;
  for (auto [x0, y0, x1, y1] : std::vector<std::array<double, 4>>{
           {0, 0, 1, 4}, {2, 0, 3, 4}, {4, 0, 5, 4}, {1, 0, 2, 1}, {3, 3, 4, 4}}) {
    c.regions.push_back(Polygon2{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}});
  }
  Assembly a = make({c, box("A", 1, 1, 2, 3), box("B", 3, 1, 4, 3)});
  auto r = run(a, Query::kOneshot);
  expect_consistent(a, r);
  EXPECT_EQ(r.stats.unboundedness_tests, 1);
  EXPECT_EQ(r.stats.disjunctions, 1);
  EXPECT_EQ(r.stats.disjunctions_left, 0);
  EXPECT_GE(r.stats.lp_solves, 2);  // the gap test of the reduction, then the cell
  // Without the reduction the same answer, from the same single cell here (the base cell's
  // direction happens to satisfy the disjunction), but the pair stays a disjunction.
  QueryOptions o;
  o.query = Query::kOneshot;
  o.reduction = false;
  auto plain = check_assembly(a, o);
  EXPECT_EQ(plain.verdict, Verdict::kSeparable);
  EXPECT_EQ(plain.stats.disjunctions_left, 1);
  EXPECT_GE(r.velocities[1][1], 0.0);  // A never moves down
  EXPECT_LE(r.velocities[2][1], 0.0);  // B never moves up
}

TEST(Oneshot2d, ReductionDropsAPairWhoseAllowedDirectionsStraddleTheArcsMiddle) {
  // The fixed C has a V-notch opening to the left, filled by the triangle A: A can only leave
  // to the left, within about 31 degrees of (-1, 0). The fixed B lies far to the right of C, so
  // A and B are separated: separate(A, B) is everything but a narrow gap towards B. The base
  // cell's projection (A's cone) lies inside separate(A, B) around the middle of the arc, so the
  // pair can never collide and its disjunction is dropped (a split of the arc at its middle
  // into two cones would have kept both). The fixed pair (C, B) is dropped as well.
  Part c;
  c.name = "C";
  c.fixed = true;
  c.regions.push_back(Polygon2{{{0, -3}, {10, -3}, {10, 3}, {0, 3}, {5, 0}}, {}});
  Part a_part;
  a_part.name = "A";
  a_part.regions.push_back(Polygon2{{{0, 3}, {0, -3}, {5, 0}}, {}});
  Assembly a = make({c, a_part, box("B", 12, -1, 14, 1, true)});
  auto r = run(a, Query::kOneshot);
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  EXPECT_TRUE(r.verified);
  EXPECT_EQ(r.stats.disjunctions, 2);
  EXPECT_EQ(r.stats.disjunctions_left, 0);
  EXPECT_EQ(r.stats.unboundedness_tests, 1);
  EXPECT_LT(r.velocities[1][0], 0.0);                                        // A leaves to the left
  EXPECT_LE(std::abs(r.velocities[1][1]) * 5.0, -r.velocities[1][0] * 3.0);  // inside the V
}

TEST(Oneshot2d, FewestHandsOfFreeBlocksIsOne) {
  // Three free blocks on a fixed table, pairwise separated: any one of them leaves alone, so
  // the fewest hands are one, whatever the first motion found had.
  Assembly a = make({box("table", 0, 0, 12, 1, true), box("a", 1, 1, 3, 3), box("b", 4, 1, 6, 3),
                     box("c", 7, 1, 9, 2)});
  QueryOptions o;
  o.query = Query::kOneshot;
  o.min_hands = true;
  auto r = check_assembly(a, o);
  expect_consistent(a, r);
  EXPECT_EQ(r.hands, 1);
  EXPECT_EQ(r.hands_minimal, 1);
  auto plain = run(a, Query::kOneshot);
  EXPECT_EQ(plain.hands_minimal, -1);
  EXPECT_GE(plain.hands, 1);
}

TEST(Oneshot2d, StraightChannelOpenAtBothEndsIsAConjunction) {
  // A block between two fixed rails can leave to the left or to the right: separate(block,
  // rails) is two opposite directions, whose cone with w = 0 is a line, so the pair is a
  // conjunction (n.w = 0), not a disjunction.
  Part rails = box("rails", 0, 0, 10, 1, true);
  rails.regions.push_back(Polygon2{{{0, 3}, {10, 3}, {10, 4}, {0, 4}}, {}});
  Assembly a = make({rails, box("block", 2, 1, 4, 3)});
  auto r = run(a, Query::kOneshot);
  expect_consistent(a, r);
  EXPECT_EQ(r.stats.disjunctions, 0);
  EXPECT_EQ(r.stats.unboundedness_tests, 1);
  EXPECT_EQ(r.velocities[1][1], 0.0);  // along the channel
  EXPECT_NE(r.velocities[1][0], 0.0);
}

}  // namespace
}  // namespace tsep
