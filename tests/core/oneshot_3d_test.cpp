// One-shot separability of polyhedra (issue 5, item 3): the separating directions of 3D pairs as
// complements of open cones (non-convex for the box in a cage, lower-dimensional for a pin in a
// tube), the single-handed query against a brute force over directions and moving sets checked
// by this test's own box sweep, and the m-handed query with two hands needed.
#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "box_plan_check_3d.hpp"
#include "cspace/separate_3d.hpp"
#include "geometry_test_shapes_3d.hpp"
#include "tsep/assembly.hpp"
#include "tsep/error.hpp"
#include "tsep/query.hpp"

namespace tsep {
namespace {

using detail::BlockingCone3;
using detail::make_dir3;
using detail::Q;
using detail::QPoint3;
using detail::separates_3d;
using detail::test::box;
using detail::test::box_part;
using detail::test::pair_of;
using test::check_plan;
using test::random_voxels;

Assembly parse(const std::string& parts) {
  return parse_assembly_json(R"({"format": "tsep-assembly", "version": 1, "dimension": 3,
    "parts": [)" + parts + "]}");
}

QueryResult run(const Assembly& a, Query q, bool min_hands = false) {
  QueryOptions o;
  o.query = q;
  o.min_hands = min_hands;
  return check_assembly(a, o);
}

// Whether moving part i along (x, y, z) relative to part j separates them, by the pair's cones.
bool frees(const std::vector<BlockingCone3>& cones, Q x, Q y, Q z) {
  return separates_3d(cones, make_dir3(QPoint3{x, y, z}));
}

const char* kCage = R"({"name": "cage", "fixed": true, "boxes": [[0, 0, 0, 12, 12, 1],
    [0, 0, 1, 1, 12, 12], [11, 0, 1, 12, 1, 12], [11, 5, 1, 12, 7, 12], [11, 11, 1, 12, 12, 12],
    [1, 0, 11, 11, 1, 12], [11, 1, 11, 12, 5, 12], [11, 7, 11, 12, 11, 12],
    [1, 11, 11, 11, 12, 12]]}, {"name": "box", "boxes": [[5, 5, 1, 7, 7, 3]]})";

TEST(Separate3d, BlockOnATableMayLeaveAlongEveryDirectionButIntoIt) {
  const auto cones = detail::blocking_cones_3d(
      pair_of(box_part({box(2, 2, 1, 4, 4, 3)}), box_part({box(0, 0, 0, 10, 10, 1)})));
  EXPECT_TRUE(frees(cones, 0, 0, 1));
  EXPECT_TRUE(frees(cones, 1, 0, 0));  // sliding along the top face: touching is allowed
  EXPECT_TRUE(frees(cones, -3, 2, 1));
  EXPECT_FALSE(frees(cones, 0, 0, -1));
  EXPECT_FALSE(frees(cones, 5, 0, -1));  // any downward component enters the table
}

TEST(Separate3d, TheBoxInACageHasNonConvexSeparatingDirections) {
  // Fig. 2.11: the separating directions are five convex cones, one per opening.
  const Assembly a = parse(kCage);
  const auto cones = detail::blocking_cones_3d(pair_of(a.parts[1], a.parts[0]));
  EXPECT_TRUE(frees(cones, 1, Q(9, 16), 0));
  EXPECT_TRUE(frees(cones, 1, Q(-9, 16), 0));
  EXPECT_FALSE(frees(cones, 1, 0, 0));  // their mean hits the middle bar
  // Through the upper +x window exactly (1, a, 0) with 1/2 <= a <= 4/7.
  EXPECT_TRUE(frees(cones, 1, Q(1, 2), 0));
  EXPECT_TRUE(frees(cones, 1, Q(4, 7), 0));
  EXPECT_FALSE(frees(cones, 1, Q(49, 100), 0));
  EXPECT_FALSE(frees(cones, 1, Q(58, 100), 0));
  EXPECT_TRUE(frees(cones, 0, 0, 1));
  EXPECT_TRUE(frees(cones, 0, 1, 0));
  EXPECT_FALSE(frees(cones, 0, 0, -1));
  EXPECT_FALSE(frees(cones, -1, 0, 0));
}

const char* kTube = R"({"name": "tube", "fixed": true, "boxes": [[0, 0, 0, 1, 3, 10],
    [2, 0, 0, 3, 3, 10], [1, 0, 0, 2, 1, 10], [1, 2, 0, 2, 3, 10]]},
    {"name": "pin", "boxes": [[1, 1, 2, 2, 2, 8]]})";

TEST(Separate3d, APinInATubeLeavesAlongTheAxisOnly) {
  // The separating set is two opposite rays: lower-dimensional cones.
  const Assembly a = parse(kTube);
  const auto cones = detail::blocking_cones_3d(pair_of(a.parts[1], a.parts[0]));
  EXPECT_TRUE(frees(cones, 0, 0, 1));
  EXPECT_TRUE(frees(cones, 0, 0, -1));
  EXPECT_FALSE(frees(cones, 0, 1, 100));
  EXPECT_FALSE(frees(cones, Q(1, 1000), 0, 1));
  EXPECT_FALSE(frees(cones, 1, 0, 0));
  const QueryResult s = run(a, Query::kSingle);
  ASSERT_EQ(s.verdict, Verdict::kSeparable);
  EXPECT_TRUE(s.verified);
  EXPECT_EQ(check_plan(a, s), "");
  EXPECT_EQ(s.velocities[1][0], 0.0);
  EXPECT_EQ(s.velocities[1][1], 0.0);
  EXPECT_NE(s.velocities[1][2], 0.0);
  const QueryResult o = run(a, Query::kOneshot);
  ASSERT_EQ(o.verdict, Verdict::kSeparable);
  EXPECT_EQ(check_plan(a, o), "");
  EXPECT_EQ(o.hands, 1);
}

TEST(Separate3d, TheRayTestAgreesWithTheCones) {
  // Two ways to the same relation: a ray against the pieces' facets (the axis directions of the
  // single-handed query, before any cone is built) and the open cones; on the pairs of the cage
  // and of the tube (both ways round), along random small integer directions.
  std::vector<detail::PairSpace3> pairs;
  for (const char* parts : {kCage, kTube}) {
    const Assembly a = parse(parts);
    pairs.push_back(pair_of(a.parts[1], a.parts[0]));
    pairs.push_back(pair_of(a.parts[0], a.parts[1]));
  }
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> c(-3, 3);
  int blocked = 0, free = 0;
  for (const detail::PairSpace3& pr : pairs) {
    const auto cones = detail::blocking_cones_3d(pr);
    for (int n = 0; n < 300; ++n) {
      const QPoint3 u{Q(c(rng)), Q(c(rng)), Q(c(rng))};
      if (sgn(u.x) == 0 && sgn(u.y) == 0 && sgn(u.z) == 0) continue;
      const bool ray = detail::ray_enters_obstacle_3d(pr, u);
      EXPECT_EQ(ray, !separates_3d(cones, make_dir3(u)))
          << detail::to_string(u.x) << " " << detail::to_string(u.y) << " "
          << detail::to_string(u.z);
      (ray ? blocked : free) += 1;
    }
  }
  EXPECT_GT(blocked, 0);
  EXPECT_GT(free, 0);
}

TEST(Oneshot3d, TheBoxLeavesItsCageByOneTranslation) {
  const Assembly a = parse(kCage);
  for (Query q : {Query::kSingle, Query::kOneshot}) {
    const QueryResult r = run(a, q);
    ASSERT_EQ(r.verdict, Verdict::kSeparable) << to_string(q);
    EXPECT_TRUE(r.verified);
    EXPECT_EQ(check_plan(a, r), "") << to_string(q);
    EXPECT_EQ(r.hands, 1);
    ASSERT_EQ(r.velocities.size(), 2u);
    EXPECT_EQ(r.velocities[0], std::vector<double>({0.0, 0.0, 0.0}));  // the fixed cage rests
    ASSERT_EQ(r.groups.size(), 2u);
  }
}

TEST(Oneshot3d, AClosedCageHoldsTheBox) {
  const Assembly a = parse(R"({"name": "cage", "fixed": true, "boxes": [[0, 0, 0, 12, 12, 1],
      [0, 0, 11, 12, 12, 12], [0, 0, 1, 1, 12, 11], [11, 0, 1, 12, 12, 11], [1, 0, 1, 11, 1, 11],
      [1, 11, 1, 11, 12, 11]]}, {"name": "box", "boxes": [[5, 5, 1, 7, 7, 3]]})");
  for (Query q : {Query::kSingle, Query::kOneshot}) {
    const QueryResult r = run(a, q);
    EXPECT_EQ(r.verdict, Verdict::kNotSeparable) << to_string(q);
    EXPECT_TRUE(r.plan.steps.empty());
    EXPECT_FALSE(r.verified);
  }
}

// Two hands needed (the 2D two_hands of oneshot_2d_test.cpp extruded, between a bottom and a top
// plate of the fixed frame that keep every motion in the plane z = const): A can only move up
// (+y), B only right (+x), and A's tip fills a V-notch of B; each alone, or both along one
// direction, is blocked; A up and B right together separate.
Assembly two_hands_3d() {
  auto prism = [](std::vector<std::array<double, 2>> poly) {
    std::ostringstream s;
    s << R"({"vertices": [)";
    const char* sep = "";
    for (int z = 0; z < 2; ++z) {
      for (const auto& p : poly) {
        s << sep << '[' << p[0] << ',' << p[1] << ',' << z << ']';
        sep = ",";
      }
    }
    s << "]}";
    return s.str();
  };
  const std::string a =
      prism({{1, 2}, {2.5, 2}, {2.5, 8}, {1, 8}}) + "," + prism({{1, 2}, {2.5, 1.25}, {2.125, 2}});
  const std::string b = prism({{0, 0}, {6, 0}, {6, 1.25}, {0, 1.25}}) + "," +
                        prism({{0, 1.25}, {2.5, 1.25}, {1, 2}, {0, 2}}) + "," +
                        prism({{2.5, 1.25}, {6, 1.25}, {6, 2}, {2.125, 2}});
  return parse(std::string(R"({"name": "F", "fixed": true, "boxes": [[-1, -1, 0, 10, 0, 1],
      [-1, 0, 0, 0, 9, 1], [0, 2, 0, 1, 9, 1], [2.5, 2, 0, 10, 9, 1], [-1, -1, -1, 10, 9, 0],
      [-1, -1, 1, 10, 9, 2]]}, {"name": "A", "convex_pieces": [)") +
               a + R"(]}, {"name": "B", "convex_pieces": [)" + b + "]}");
}

TEST(Oneshot3d, TwoHandsNeeded) {
  const Assembly a = two_hands_3d();
  EXPECT_EQ(run(a, Query::kSingle).verdict, Verdict::kNotSeparable);
  for (bool min_hands : {false, true}) {
    const QueryResult r = run(a, Query::kOneshot, min_hands);
    ASSERT_EQ(r.verdict, Verdict::kSeparable);
    EXPECT_TRUE(r.verified);
    EXPECT_EQ(r.hands, 2);
    EXPECT_EQ(r.hands_minimal, min_hands ? 1 : -1);
    // A moves straight up, B straight right, both in the plane.
    EXPECT_EQ(r.velocities[1][0], 0.0);
    EXPECT_GT(r.velocities[1][1], 0.0);
    EXPECT_GT(r.velocities[2][0], 0.0);
    EXPECT_EQ(r.velocities[2][1], 0.0);
    EXPECT_EQ(r.velocities[1][2], 0.0);
    EXPECT_EQ(r.velocities[2][2], 0.0);
  }
}

TEST(Oneshot3d, TargetAndPrecedenceOptions) {
  const Assembly a = parse(R"({"name": "table", "fixed": true, "boxes": [[0, 0, 0, 10, 10, 1]]},
      {"name": "b1", "boxes": [[1, 1, 1, 3, 3, 3]]}, {"name": "b2", "boxes": [[1, 1, 3, 3, 3, 5]]})");
  QueryOptions o;
  o.query = Query::kSingle;
  o.target = 1;  // b1 under b2: it leaves sideways alone
  const QueryResult r = check_assembly(a, o);
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  EXPECT_EQ(check_plan(a, r), "");
  ASSERT_EQ(r.plan.steps.size(), 1u);
  ASSERT_EQ(r.plan.steps[0].moves.size(), 1u);
  EXPECT_EQ(r.plan.steps[0].moves[0].part, 1);
  o.query = Query::kOneshot;
  EXPECT_THROW(check_assembly(a, o), UnsupportedError);
  o.target = -1;
  o.before = {{1, 2}};
  EXPECT_THROW(check_assembly(a, o), UnsupportedError);
}

// Some subset moving along some direction with components in [-2, 2] separates, by this test's
// own box sweep: the brute force that the single-handed query must never contradict.
// only_set: the moving set must be exactly this one (a bit mask; 0: any).
bool brute_force_single(const Assembly& a, int only_set = 0) {
  const int k = static_cast<int>(a.parts.size());
  for (int x = -2; x <= 2; ++x) {
    for (int y = -2; y <= 2; ++y) {
      for (int z = -2; z <= 2; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        for (int set = 1; set < (1 << k) - 1; ++set) {
          if (set & 1) continue;  // part 0 is fixed
          if (only_set != 0 && set != only_set) continue;
          QueryResult r;
          PlanStep step;
          for (int p = 0; p < k; ++p) {
            if (set & (1 << p)) step.moves.push_back({p, {double(x), double(y), double(z)}});
          }
          r.plan.steps = {step};
          if (check_plan(a, r).empty()) return true;
        }
      }
    }
  }
  return false;
}

TEST(Oneshot3d, SingleAgreesWithABruteForceOnRandomVoxelAssemblies) {
  std::mt19937 rng(20261215);
  int separable = 0, stuck = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Assembly a = random_voxels(rng, 3 + trial % 2);
    const QueryResult s = run(a, Query::kSingle);
    const QueryResult o = run(a, Query::kOneshot);
    const bool brute = brute_force_single(a);
    SCOPED_TRACE("trial " + std::to_string(trial));
    if (s.verdict == Verdict::kSeparable) {
      ++separable;
      EXPECT_EQ(check_plan(a, s), "");
      EXPECT_EQ(s.hands, 1);
      // One-shot with one hand is single-handed: oneshot finds a motion whenever single does.
      EXPECT_EQ(o.verdict, Verdict::kSeparable);
    } else {
      ++stuck;
      ASSERT_EQ(s.verdict, Verdict::kNotSeparable);
      // The brute force must not find a single-handed motion that the query missed.
      EXPECT_FALSE(brute);
    }
    if (o.verdict == Verdict::kSeparable) {
      EXPECT_EQ(check_plan(a, o), "");
      if (o.hands == 1) {
        EXPECT_EQ(s.verdict, Verdict::kSeparable);
      }
    }
    if (brute) {
      EXPECT_EQ(s.verdict, Verdict::kSeparable);
    }
    // With part 1 as the target (part 0 is fixed, so part 1 must leave alone): the target's
    // own pairs decide, against the brute force of part 1 alone.
    QueryOptions ot;
    ot.query = Query::kSingle;
    ot.target = 1;
    const QueryResult t = check_assembly(a, ot);
    const bool brute_t = brute_force_single(a, 1 << 1);
    if (t.verdict == Verdict::kSeparable) {
      EXPECT_EQ(check_plan(a, t), "");
      ASSERT_EQ(t.plan.steps.size(), 1u);
      ASSERT_EQ(t.plan.steps[0].moves.size(), 1u);
      EXPECT_EQ(t.plan.steps[0].moves[0].part, 1);
    } else {
      EXPECT_EQ(t.verdict, Verdict::kNotSeparable);
      EXPECT_FALSE(brute_t);
    }
    if (brute_t) {
      EXPECT_EQ(t.verdict, Verdict::kSeparable);
    }
  }
  // Both answers occur, so that the comparison means something.
  EXPECT_GT(separable, 0);
  EXPECT_GT(stuck, 0);
}

}  // namespace
}  // namespace tsep
