// The bound on moving groups per plan step (QueryOptions::max_groups): rewritten plans move at
// most that many groups per step and still end where the search's plan ended; a bound no
// staircase meets is not_separable only when the contacts at the start admit no bounded step,
// else undecided "group_bound"; not_separable of the search stays a proof; oneshot answers by
// the fewest hands.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "plan/group_bound.hpp"
#include "query_test_assemblies.hpp"
#include "tsep/assembly.hpp"
#include "tsep/query.hpp"

namespace tsep {
namespace {

using test::box_plan_problem;

std::string example(const std::string& name) {
  return std::string(TSEP_EXAMPLES_DIR) + "/2d/" + name + ".json";
}

QueryResult run(const Assembly& a, Query q, int max_groups) {
  QueryOptions o;
  o.query = q;
  o.max_groups = max_groups;
  o.time_limit = 120.0;
  return check_assembly(a, o);
}

// The test's own count: distinct non-zero translations of a step.
int groups_in(const PlanStep& s) {
  std::set<std::vector<double>> seen;
  for (const Move& m : s.moves) {
    if (std::any_of(m.translation.begin(), m.translation.end(), [](double c) { return c != 0; }))
      seen.insert(m.translation);
  }
  return static_cast<int>(seen.size());
}

int most_groups(const Plan& plan) {
  int most = 0;
  for (const PlanStep& s : plan.steps) most = std::max(most, groups_in(s));
  return most;
}

// Where every moved part is after the first n steps of the plan (exact sums of translations).
std::map<int, std::array<mpq_class, 2>> ends(const Plan& plan, std::size_t n) {
  std::map<int, std::array<mpq_class, 2>> e;
  for (std::size_t s = 0; s < n; ++s) {
    for (const Move& m : plan.steps[s].moves) {
      e[m.part][0] += mpq_class(m.translation[0]);
      e[m.part][1] += mpq_class(m.translation[1]);
    }
  }
  return e;
}

// A plane of `parts` parts where every motion is `free` or none is, every plan verifies, and
// the last step is apart once scaled by `scale`: the rewriting's mechanics alone.
detail::GroupBoundGeometry plane(int parts, bool free, double scale) {
  detail::GroupBoundGeometry g;
  g.parts = parts;
  g.dim = 2;
  g.segment_free = [free](const detail::QVector&, const detail::QVector&) { return free; };
  g.apart_scale = [scale](const detail::QVector&, const detail::QVector&) { return scale; };
  g.verify = [](const QueryResult&) { return std::string(); };
  return g;
}

TEST(GroupBound, RewritesAStepIntoChunksThatEndWhereItEnded) {
  // Four parts on a free plane: the first step moves two groups, the last three; with every
  // motion free, the first order tried is taken: one group per step, the same end placement.
  detail::GroupBoundGeometry g = plane(4, true, 4.0);
  QueryResult r;
  r.verdict = Verdict::kSeparable;
  PlanStep first;
  first.moves = {{1, {1.0, 0.0}}, {2, {1.0, 0.0}}, {3, {0.0, 2.0}}};
  PlanStep last;
  last.moves = {{1, {0.5, 0.0}}, {2, {0.0, -3.0}}, {3, {0.25, 0.25}}};
  r.plan.steps = {first, last};
  const Plan before = r.plan;
  ASSERT_EQ(detail::bound_moving_groups(r, 1, g), detail::GroupBound::kRewritten);
  EXPECT_EQ(most_groups(r.plan), 1);
  // The finite part ends where it ended: the first step's chunks sum to its translations.
  ASSERT_EQ(r.plan.steps.size(), 2u + 3u);
  EXPECT_EQ(ends(r.plan, 2), ends(before, 1));
  // The last step is one group leaving; the groups are the resting parts and that group.
  EXPECT_EQ(groups_in(r.plan.steps.back()), 1);
  ASSERT_EQ(r.groups.size(), 2u);
  EXPECT_EQ(r.groups[0].size() + r.groups[1].size(), 4u);
  // Already within the bound: nothing changes.
  QueryResult same;
  same.verdict = Verdict::kSeparable;
  same.plan = before;
  EXPECT_EQ(detail::bound_moving_groups(same, 3, g), detail::GroupBound::kHolds);
  EXPECT_EQ(same.plan.steps.size(), 2u);
  // Nothing free: no staircase.
  g.segment_free = [](const detail::QVector&, const detail::QVector&) { return false; };
  QueryResult stuck;
  stuck.verdict = Verdict::kSeparable;
  stuck.plan = before;
  EXPECT_EQ(detail::bound_moving_groups(stuck, 1, g), detail::GroupBound::kNotFound);
}

TEST(GroupBound, HanoiOneGroupAtATime) {
  // The Towers of Hanoi are solved one piece at a time; the search's plan moves up to three
  // groups at once.
  const Assembly a = read_assembly_file(example("hanoi_3_free_bolt"));
  const QueryResult free_plan = run(a, Query::kSequence, 0);
  ASSERT_EQ(free_plan.verdict, Verdict::kSeparable);
  EXPECT_GT(most_groups(free_plan.plan), 1);
  const QueryResult r = run(a, Query::kSequence, 1);
  ASSERT_EQ(r.verdict, Verdict::kSeparable) << r.reason;
  EXPECT_TRUE(r.verified);
  EXPECT_EQ(most_groups(r.plan), 1);
  const QueryResult two = run(a, Query::kSequence, 2);
  ASSERT_EQ(two.verdict, Verdict::kSeparable);
  EXPECT_LE(most_groups(two.plan), 2);
}

TEST(GroupBound, DisassemblyTreeWithinTheBound) {
  // fig6_4c comes apart completely; its search plans move up to three groups at once.
  const Assembly a = read_assembly_file(example("fig6_4c"));
  ASSERT_GT(most_groups(run(a, Query::kDisassemble, 0).plan), 1);
  const QueryResult r = run(a, Query::kDisassemble, 1);
  ASSERT_EQ(r.verdict, Verdict::kSeparable) << r.reason;
  ASSERT_TRUE(r.disassembly.has_value());
  std::vector<const DisassemblyNode*> stack{&*r.disassembly};
  int plans = 0;
  while (!stack.empty()) {
    const DisassemblyNode* n = stack.back();
    stack.pop_back();
    if (!n->plan.steps.empty()) {
      ++plans;
      EXPECT_EQ(most_groups(n->plan), 1);
    }
    for (const DisassemblyNode& c : n->children) stack.push_back(&c);
  }
  EXPECT_GT(plans, 1);
}

// A box container [0, w] x [0, 8] with walls 1 thick and a roof with an opening at its right
// end, 2 wide; n boxes 2 x 2 in a row on its floor.
Assembly container_with_roof_gap(double w, int n) {
  Part frame;
  frame.name = "frame";
  frame.fixed = true;
  auto wall = [&frame](double x0, double y0, double x1, double y1) {
    frame.regions.push_back(test::box("", x0, y0, x1, y1).regions.front());
  };
  wall(-1, -1, w + 1, 0);
  wall(-1, 0, 0, 8);
  wall(w, 0, w + 1, 8);
  wall(-1, 8, w - 2, 9);
  std::vector<Part> parts{frame};
  for (int i = 0; i < n; ++i) {
    parts.push_back(test::box("b" + std::to_string(i), 2.0 * i, 0, 2.0 * i + 2.0, 2));
  }
  return test::make(parts);
}

TEST(GroupBound, BoxesCheckedByTheTestsOwnBoxSweep) {
  // All parts boxes: the rewritten plan is checked by the test's own exact box sweep.
  for (const auto& [w, n] : {std::pair{8.0, 3}, std::pair{10.0, 4}, std::pair{6.0, 2}}) {
    const Assembly a = container_with_roof_gap(w, n);
    EXPECT_GT(most_groups(run(a, Query::kSequence, 0).plan), 1) << w;
    const QueryResult r = run(a, Query::kSequence, 1);
    ASSERT_EQ(r.verdict, Verdict::kSeparable) << w;
    EXPECT_EQ(most_groups(r.plan), 1);
    std::vector<std::array<mpq_class, 2>> pos(a.parts.size(), {mpq_class(0), mpq_class(0)});
    EXPECT_EQ(box_plan_problem(a, r.plan, pos), "") << w;
  }
}

TEST(GroupBound, ASimultaneousMotionIsProvenStuckWithinTheBound) {
  // two_hands: A and B must move at once (each alone runs into the notch). No staircase exists,
  // and the contacts at the start admit no single-group motion at all (the single query on the
  // touching pieces): not separable with one group per step, a proof.
  const Assembly a = read_assembly_file(example("two_hands"));
  const QueryResult one = run(a, Query::kSequence, 1);
  EXPECT_EQ(one.verdict, Verdict::kNotSeparable);
  EXPECT_TRUE(one.plan.steps.empty());
  const QueryResult two = run(a, Query::kSequence, 2);
  ASSERT_EQ(two.verdict, Verdict::kSeparable);
  EXPECT_EQ(most_groups(two.plan), 2);
  // fig2_2_three_hands and fig6_1_four_hands: the fewest hands of a motion that can start are
  // proven 3 and 4, so fewer groups per step cannot start either; that many can.
  const Assembly three = read_assembly_file(example("fig2_2_three_hands"));
  EXPECT_EQ(run(three, Query::kSequence, 2).verdict, Verdict::kNotSeparable);
  EXPECT_EQ(run(three, Query::kSequence, 3).verdict, Verdict::kSeparable);
  const Assembly four = read_assembly_file(example("fig6_1_four_hands"));
  EXPECT_EQ(run(four, Query::kSequence, 3).verdict, Verdict::kNotSeparable);
  const QueryResult four_ok = run(four, Query::kSequence, 4);
  ASSERT_EQ(four_ok.verdict, Verdict::kSeparable);
  EXPECT_LE(most_groups(four_ok.plan), 4);
  // A stuck assembly stays stuck: the search's proof holds for every bound.
  EXPECT_EQ(run(read_assembly_file(example("hanoi_2")), Query::kSequence, 1).verdict,
            Verdict::kNotSeparable);
}

TEST(GroupBound, NoStaircaseAndNoProofIsUndecided) {
  // apply_group_bound on a plan whose steps cannot be cut (nothing free): undecided,
  // "group_bound", unless the contacts prove that no bounded step can start.
  detail::GroupBoundGeometry g = plane(3, false, 1.0);
  QueryResult r;
  r.verdict = Verdict::kSeparable;
  PlanStep both;
  both.moves = {{1, {1.0, 0.0}}, {2, {0.0, 1.0}}};
  r.plan.steps = {both};
  r.groups = {{0}, {1}, {2}};
  QueryOptions o;
  o.max_groups = 1;
  QueryResult undecided = r;
  detail::apply_group_bound(undecided, o, g, std::chrono::steady_clock::now());
  EXPECT_EQ(undecided.verdict, Verdict::kUndecided);
  EXPECT_EQ(undecided.reason, "group_bound");
  EXPECT_TRUE(undecided.plan.steps.empty());
  g.locked = [](int) { return true; };
  QueryResult stuck = r;
  detail::apply_group_bound(stuck, o, g, std::chrono::steady_clock::now());
  EXPECT_EQ(stuck.verdict, Verdict::kNotSeparable);
  EXPECT_EQ(stuck.reason, "");
  // locked_by_contacts: not separable, or the fewest hands proven above the bound.
  QueryResult local;
  local.verdict = Verdict::kSeparable;
  local.hands = 3;
  local.hands_minimal = 1;
  EXPECT_TRUE(detail::locked_by_contacts(local, 2));
  EXPECT_FALSE(detail::locked_by_contacts(local, 3));
  local.hands_minimal = 0;  // not proven minimal
  EXPECT_FALSE(detail::locked_by_contacts(local, 2));
  local.verdict = Verdict::kNotSeparable;
  EXPECT_TRUE(detail::locked_by_contacts(local, 1));
}

TEST(GroupBound, OneshotByTheFewestHands) {
  const Assembly a = read_assembly_file(example("fig2_2_three_hands"));
  const QueryResult two = run(a, Query::kOneshot, 2);
  EXPECT_EQ(two.verdict, Verdict::kNotSeparable);  // the fewest hands, 3, are proven
  EXPECT_TRUE(two.plan.steps.empty());
  const QueryResult three = run(a, Query::kOneshot, 3);
  ASSERT_EQ(three.verdict, Verdict::kSeparable);
  EXPECT_EQ(three.hands, 3);
  EXPECT_EQ(most_groups(three.plan), 3);
  QueryOptions bad;
  bad.max_groups = -1;
  EXPECT_THROW(check_assembly(a, bad), std::invalid_argument);
}

}  // namespace
}  // namespace tsep
