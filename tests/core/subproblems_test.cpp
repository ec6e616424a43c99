// Independent subproblems (3.5.3) and --target with the sequence search: decoupled searches
// give the verdicts of the search over all parts, with their plans checked by the test's own
// exact box check; a target is freed from every other part or proven unable to leave.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <utility>

#include "query_test_assemblies.hpp"
#include "tsep/error.hpp"
#include "tsep/query.hpp"

namespace tsep {
namespace {

using test::box;
using test::make;
using test::slots;

QueryResult run(const Assembly& a, Query q, bool decouple, int target = -1) {
  QueryOptions o;
  o.query = q;
  o.decouple = decouple;
  o.target = target;
  return check_assembly(a, o);
}

// k boxes in k closed pockets of a fixed frame (as slots(k, 0, false)), except pocket `open`,
// whose roof is missing (-1: every pocket closed).
Assembly pockets(int k, int open) {
  const double w = 3.0 * k + 1.0;
  Part frame;
  frame.name = "frame";
  frame.fixed = true;
  auto wall = [&frame](double x0, double y0, double x1, double y1) {
    if (x1 > x0) frame.regions.push_back(box("", x0, y0, x1, y1).regions.front());
  };
  wall(0, 0, w, 1);
  wall(0, 1, 1, 4);
  wall(w - 1, 1, w, 4);
  for (int i = 0; i + 1 < k; ++i) wall(3.0 * i + 3.0, 1, 3.0 * i + 4.0, 4);
  if (open < 0) {
    wall(1, 3, w - 1, 4);
  } else {
    wall(1, 3, 3.0 * open + 1.0, 4);
    wall(3.0 * open + 3.0, 3, w - 1, 4);
  }
  std::vector<Part> parts{frame};
  for (int i = 0; i < k; ++i) {
    parts.push_back(box("b" + std::to_string(i), 3.0 * i + 1.0, 1, 3.0 * i + 3.0, 3));
  }
  return make(parts);
}

void expect_plan_free(const Assembly& a, const QueryResult& r) {
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  EXPECT_TRUE(r.verified);
  std::vector<std::array<mpq_class, 2>> pos(a.parts.size(), {mpq_class(0), mpq_class(0)});
  EXPECT_EQ(test::box_plan_problem(a, r.plan, pos), "");
}

// The parts that move in the plan.
std::vector<int> movers(const QueryResult& r) {
  std::vector<int> m;
  for (const PlanStep& s : r.plan.steps) {
    for (const Move& mv : s.moves) m.push_back(mv.part);
  }
  std::sort(m.begin(), m.end());
  m.erase(std::unique(m.begin(), m.end()), m.end());
  return m;
}

TEST(Subproblems, ClosedPocketsAreProvenStuckOnePocketAtATime) {
  // The frame guards every pair of boxes: four subproblems {frame, b_i}, each stuck, prove the
  // whole stuck; over all parts the search combines the pockets' cells (2^k of them when the
  // boxes can move; here each box has one cell).
  const Assembly a = pockets(4, -1);
  const QueryResult split = run(a, Query::kSequence, true);
  const QueryResult whole = run(a, Query::kSequence, false);
  EXPECT_EQ(split.verdict, Verdict::kNotSeparable);
  EXPECT_EQ(whole.verdict, Verdict::kNotSeparable);
  EXPECT_EQ(split.stats.subproblems, 4);
  EXPECT_EQ(whole.stats.subproblems, 0);
}

TEST(Subproblems, BoxesThatMoveInClosedSlotsNeedFewerCellsDecoupled) {
  // The boxes can rise into a shared closed chamber and meet there, but each initial cell is its
  // own slot, so the frame splits the graph: each box alone with the frame is stuck, which
  // proves the whole stuck without combining the boxes' placements.
  for (int k : {2, 3}) {
    const Assembly a = slots(k, 2.0, false);
    const QueryResult split = run(a, Query::kSequence, true);
    const QueryResult whole = run(a, Query::kSequence, false);
    EXPECT_EQ(split.verdict, Verdict::kNotSeparable) << k;
    EXPECT_EQ(whole.verdict, Verdict::kNotSeparable) << k;
    EXPECT_EQ(split.stats.subproblems, k) << k;
    EXPECT_LT(split.stats.cells, whole.stats.cells) << k;
  }
}

TEST(Subproblems, AnOpenPocketFreesItsBoxThroughItsSubproblem) {
  for (int open = 0; open < 3; ++open) {
    const Assembly a = pockets(3, open);
    const QueryResult split = run(a, Query::kSequence, true);
    expect_plan_free(a, split);
    EXPECT_GT(split.stats.subproblems, 0);
    EXPECT_EQ(movers(split), std::vector<int>{1 + open});
    const QueryResult whole = run(a, Query::kSequence, false);
    expect_plan_free(a, whole);
  }
}

TEST(Subproblems, SharedChamberOpenAtTheTopGivesTheSameVerdict) {
  const Assembly a = slots(3, 2.0, true);
  expect_plan_free(a, run(a, Query::kSequence, true));
  expect_plan_free(a, run(a, Query::kSequence, false));
}

TEST(Subproblems, DisassemblyDecouplesEveryGroup) {
  // Pocket 1 open: b1 leaves, then {frame, b0, b2} is stuck (two subproblems).
  const Assembly a = pockets(3, 1);
  const QueryResult r = run(a, Query::kDisassemble, true);
  EXPECT_EQ(r.verdict, Verdict::kNotSeparable);
  ASSERT_TRUE(r.disassembly.has_value());
  ASSERT_EQ(r.disassembly->children.size(), 2u);
  EXPECT_EQ(r.disassembly->verdict, Verdict::kSeparable);
  EXPECT_GT(r.stats.subproblems, 2);  // the tree's sums: the root's and the stuck group's
  const QueryResult whole = run(a, Query::kDisassemble, false);
  EXPECT_EQ(whole.verdict, Verdict::kNotSeparable);
}

TEST(Subproblems, ASidesWayOutThroughTheOtherSideFallsBackToTheWholeSearch) {
  // b1 rises in a shaft and leaves along a corridor that b2 blocks; b2 can only rise into a
  // niche. The frame guards (b1, b2) in the initial D-node (shaft and niche cells), so the
  // search splits; b1's way out in {frame, b1} collides with b2 and is refused; the whole
  // search lifts b2 first.
  Part frame;
  frame.name = "frame";
  frame.fixed = true;
  for (const auto& [x0, y0, x1, y1] : std::vector<std::array<double, 4>>{{0, 0, 13, 1},
                                                                         {0, 1, 1, 11},
                                                                         {3, 1, 13, 5},
                                                                         {1, 7, 6, 11},
                                                                         {6, 10, 8, 11},
                                                                         {8, 7, 13, 11}}) {
    frame.regions.push_back(box("", x0, y0, x1, y1).regions.front());
  }
  const Assembly a = make({frame, box("b1", 1, 1, 3, 3), box("b2", 6, 5, 8, 8)});
  const QueryResult r = run(a, Query::kSequence, true);
  expect_plan_free(a, r);
  EXPECT_GT(r.stats.subproblems, 0);
  EXPECT_EQ(movers(r), (std::vector<int>{1, 2}));
  EXPECT_EQ(r.groups, (std::vector<std::vector<int>>{{0, 2}, {1}}));
}

TEST(Target, AFreeTargetLeavesEveryOtherPart) {
  const Assembly a = pockets(3, 1);
  const QueryResult r = run(a, Query::kSequence, true, 2);  // b1, in the open pocket
  expect_plan_free(a, r);
  ASSERT_EQ(r.groups.size(), 2u);
  EXPECT_TRUE(std::find(r.groups.begin(), r.groups.end(), std::vector<int>{2}) != r.groups.end());
}

TEST(Target, ALockedTargetIsProvenStuckEvenWhenOthersCanLeave) {
  const Assembly a = pockets(3, 1);
  for (int target : {1, 3}) {  // b0, b2: locked; b1 can leave but that does not free them
    EXPECT_EQ(run(a, Query::kSequence, true, target).verdict, Verdict::kNotSeparable) << target;
    EXPECT_EQ(run(a, Query::kExpand, true, target).verdict, Verdict::kNotSeparable) << target;
  }
}

TEST(Target, TheTargetMustLeaveTheOthersNotOnlyTheFrame) {
  // Shared chamber open at the top: every box can leave, each one on its own.
  const Assembly a = slots(3, 2.0, true);
  for (int target = 1; target <= 3; ++target) {
    const QueryResult r = run(a, Query::kSequence, true, target);
    expect_plan_free(a, r);
    EXPECT_TRUE(std::find(r.groups.begin(), r.groups.end(), std::vector<int>{target}) !=
                r.groups.end())
        << target;
  }
}

TEST(Target, TheFrameAsTargetNeedsEveryBoxOut) {
  // The frame (fixed) is freed when every box has left it: all boxes move, each apart from it.
  const Assembly a = pockets(2, 0);
  EXPECT_EQ(run(a, Query::kSequence, true, 0).verdict, Verdict::kNotSeparable);  // b1 locked in
  const Assembly open = slots(2, 2.0, true);
  const QueryResult r = run(open, Query::kSequence, true, 0);
  expect_plan_free(open, r);
  EXPECT_TRUE(std::find(r.groups.begin(), r.groups.end(), std::vector<int>{0}) != r.groups.end());
}

TEST(Target, DisassembleWithATargetAnswersForTheTarget) {
  const Assembly a = pockets(3, 1);
  const QueryResult r = run(a, Query::kDisassemble, true, 2);
  EXPECT_EQ(r.query, Query::kSequence);
  expect_plan_free(a, r);
  EXPECT_FALSE(r.disassembly.has_value());
}

}  // namespace
}  // namespace tsep

namespace tsep {
namespace {

// Every example of examples/2d that both searches decide quickly: the same verdict with and
// without decoupling (plans verified by check_assembly).
TEST(Subproblems, TheExamplesKeepTheirVerdicts) {
  struct Case {
    const char* file;
    Verdict verdict;
  };
  const Case cases[] = {
      {"lock_bolt_removable", Verdict::kSeparable},
      {"lock_bolt_locked", Verdict::kNotSeparable},
      {"partition_13356", Verdict::kSeparable},
      {"hanoi_2", Verdict::kNotSeparable},
      {"hanoi_3_free_bolt", Verdict::kSeparable},
      {"boxes_in_slots_4", Verdict::kSeparable},
      {"boxes_in_slots_3_closed", Verdict::kNotSeparable},
      {"boxes_in_slots_4_closed", Verdict::kNotSeparable},
      {"fig3_4", Verdict::kNotSeparable},
      {"fig3_13", Verdict::kNotSeparable},
      {"fig6_4a", Verdict::kNotSeparable},
      {"fig6_4b", Verdict::kSeparable},
      {"fig6_4c", Verdict::kSeparable},
      {"fig6_4d", Verdict::kNotSeparable},
      {"fig6_4e", Verdict::kNotSeparable},
      {"fig6_4e_separable", Verdict::kSeparable},
      {"fig6_4f", Verdict::kNotSeparable},
      {"fig6_4f_nocenter", Verdict::kSeparable},
  };
  for (const Case& c : cases) {
    const Assembly a =
        read_assembly_file(std::string(TSEP_EXAMPLES_DIR) + "/2d/" + c.file + ".json");
    for (const bool decouple : {true, false}) {
      const QueryResult r = run(a, Query::kSequence, decouple);
      EXPECT_EQ(r.verdict, c.verdict) << c.file << (decouple ? " decoupled" : " whole");
      // A separable answer carries a plan that passed the library's independent exact check
      // (check_assembly throws otherwise), and the test's own check between the parts made of
      // boxes (polygon parts are skipped by it).
      EXPECT_EQ(r.verified, c.verdict == Verdict::kSeparable) << c.file;
      EXPECT_EQ(r.plan.steps.empty(), c.verdict != Verdict::kSeparable) << c.file;
      if (c.verdict == Verdict::kSeparable) {
        std::vector<std::array<mpq_class, 2>> pos(a.parts.size(), {mpq_class(0), mpq_class(0)});
        EXPECT_EQ(test::box_plan_problem(a, r.plan, pos), "") << c.file;
      }
    }
  }
}

}  // namespace
}  // namespace tsep

namespace tsep {
namespace {

using test::box;
using test::make;
using test::slots;

QueryResult run_before(const Assembly& a, Query q, std::vector<std::pair<int, int>> before) {
  QueryOptions o;
  o.query = q;
  o.before = std::move(before);
  return check_assembly(a, o);
}

// The base of a group: its fixed parts, else its first part (what the search holds still).
int base_of(const Assembly& a, const std::vector<int>& parts) {
  for (int p : parts) {
    if (a.parts[p].fixed) return p;
  }
  return parts.front();
}

// Every split honours (A, B): when B's group is not the base group, A is a group of its own.
void expect_order(const Assembly& a, const std::vector<int>& parts,
                  const std::vector<std::vector<int>>& groups,
                  const std::vector<std::pair<int, int>>& before) {
  const int base = base_of(a, parts);
  auto group_of = [&](int p) {
    for (const auto& g : groups) {
      if (std::find(g.begin(), g.end(), p) != g.end()) return g;
    }
    return std::vector<int>{};
  };
  for (const auto& [first, then] : before) {
    if (std::find(parts.begin(), parts.end(), first) == parts.end() ||
        std::find(parts.begin(), parts.end(), then) == parts.end()) {
      continue;
    }
    const std::vector<int> g = group_of(then);
    if (std::find(g.begin(), g.end(), base) != g.end()) continue;
    EXPECT_EQ(group_of(first), std::vector<int>{first})
        << a.parts[then].name << " left before " << a.parts[first].name;
  }
}

void expect_tree_order(const Assembly& a, const DisassemblyNode& n,
                       const std::vector<std::pair<int, int>>& before) {
  if (n.verdict == Verdict::kSeparable && n.parts.size() > 1) {
    expect_order(a, n.parts, n.groups, before);
  }
  for (const DisassemblyNode& c : n.children) expect_tree_order(a, c, before);
}

TEST(Before, TheSecondPartLeavesOnlyAfterTheFirst) {
  // Two boxes in slots under a common chamber open at the top: each can leave first.
  const Assembly a = slots(2, 2.0, true);
  for (const std::pair<int, int>& order : {std::pair{1, 2}, std::pair{2, 1}}) {
    const QueryResult r = run_before(a, Query::kSequence, {order});
    ASSERT_EQ(r.verdict, Verdict::kSeparable);
    expect_order(a, {0, 1, 2}, r.groups, {order});
    const QueryResult d = run_before(a, Query::kDisassemble, {order});
    EXPECT_EQ(d.verdict, Verdict::kSeparable);
    ASSERT_TRUE(d.disassembly.has_value());
    expect_tree_order(a, *d.disassembly, {order});
  }
}

TEST(Before, APartThatNeverLeavesHoldsTheOtherBack) {
  // Pocket 1 open: b1 can leave, b0 cannot; "b0 before b1" leaves no way out at all.
  Part frame;
  frame.name = "frame";
  frame.fixed = true;
  for (const auto& [x0, y0, x1, y1] : std::vector<std::array<double, 4>>{{0, 0, 10, 1},
                                                                         {0, 1, 1, 4},
                                                                         {9, 1, 10, 4},
                                                                         {3, 1, 4, 4},
                                                                         {6, 1, 7, 4},
                                                                         {1, 3, 3, 4},
                                                                         {7, 3, 9, 4}}) {
    frame.regions.push_back(box("", x0, y0, x1, y1).regions.front());
  }
  const Assembly p =
      make({frame, box("b0", 1, 1, 3, 3), box("b1", 4, 1, 6, 3), box("b2", 7, 1, 9, 3)});
  EXPECT_EQ(run_before(p, Query::kSequence, {}).verdict, Verdict::kSeparable);
  EXPECT_EQ(run_before(p, Query::kSequence, {{1, 2}}).verdict, Verdict::kNotSeparable);
  EXPECT_EQ(run_before(p, Query::kExpand, {{1, 2}}).verdict, Verdict::kNotSeparable);
  // b1 before b0: b1 leaves alone first, as asked.
  const QueryResult r = run_before(p, Query::kSequence, {{2, 1}});
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  expect_order(p, {0, 1, 2, 3}, r.groups, {{2, 1}});
}

TEST(Before, RefusedWhereItCannotBeHonoured) {
  const Assembly a = slots(2, 2.0, true);
  QueryOptions o;
  o.query = Query::kSingle;
  o.before = {{1, 2}};
  EXPECT_THROW(check_assembly(a, o), UnsupportedError);
  o.query = Query::kSequence;
  o.before = {{1, 1}};
  EXPECT_THROW(check_assembly(a, o), std::invalid_argument);
  o.before = {{1, 7}};
  EXPECT_THROW(check_assembly(a, o), std::invalid_argument);
}

}  // namespace
}  // namespace tsep
