// D-node reduction (3.4.4.1) and the queries built on the sequence search (disassemble,
// expand): the reduced search gives the basic search's verdicts with fewer or equal D-node
// entries, eliminates exactly the pairs a guard keeps apart, and every plan passes the
// independent verification (check_assembly throws otherwise).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>

#include "query_test_assemblies.hpp"
#include "tsep/assembly.hpp"
#include "tsep/query.hpp"

namespace tsep {
namespace {

using test::box;
using test::make;
using test::slots;

QueryResult run(const Assembly& a, Query q, DnodeReduction red, double time_limit = 0.0) {
  QueryOptions o;
  o.query = q;
  o.dnode_reduction = red;
  o.time_limit = time_limit;
  o.decouple = false;  // the reduction of one search over all parts (subproblems_test.cpp)
  return check_assembly(a, o);
}

// The test's own check of a separable answer's plan (the library's verifier passed already).
void expect_plan_free(const Assembly& a, const QueryResult& r) {
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  EXPECT_TRUE(r.verified);
  std::vector<std::array<mpq_class, 2>> pos(a.parts.size(), {mpq_class(0), mpq_class(0)});
  EXPECT_EQ(test::box_plan_problem(a, r.plan, pos), "");
}

TEST(DnodeReduction, TheTestsOwnPlanCheckSeesCollisions) {
  const Assembly a = slots(2, 2.0, true);
  Plan sideways;
  sideways.steps.push_back({{{1, {1.0, 0.0}}}});  // b0 into the divider
  std::vector<std::array<mpq_class, 2>> pos(a.parts.size(), {mpq_class(0), mpq_class(0)});
  EXPECT_NE(test::box_plan_problem(a, sideways, pos), "");
  Plan up_then_right;
  up_then_right.steps.push_back({{{1, {0.0, 2.0}}}});
  up_then_right.steps.push_back({{{1, {1.0, 0.0}}}});  // in the chamber, b0 may slide right
  pos.assign(a.parts.size(), {mpq_class(0), mpq_class(0)});
  EXPECT_NE(test::box_plan_problem(a, up_then_right, pos), "");  // forever: into the side wall
  up_then_right.steps.push_back({{{1, {0.0, 5.0}}}});
  pos.assign(a.parts.size(), {mpq_class(0), mpq_class(0)});
  EXPECT_EQ(test::box_plan_problem(a, up_then_right, pos), "");
}

TEST(DnodeReduction, ClosedPocketsNeedOnlyTheContainerPairs) {
  // Four boxes, each locked in its own pocket: the container guards every pair of boxes, so the
  // reduced D-node keeps the 4 container pairs of the 10.
  const Assembly a = slots(4, 0.0, false);
  const QueryResult basic = run(a, Query::kSequence, DnodeReduction::kNone);
  const QueryResult reduced = run(a, Query::kSequence, DnodeReduction::kTriples);
  EXPECT_EQ(basic.verdict, Verdict::kNotSeparable);
  EXPECT_EQ(reduced.verdict, Verdict::kNotSeparable);
  EXPECT_EQ(basic.stats.dnode_entries, 10 * basic.stats.cells);
  ASSERT_EQ(reduced.stats.cells, 1);
  EXPECT_EQ(reduced.stats.dnode_entries, 4);
  EXPECT_GT(reduced.stats.guard_tests, 0);
}

TEST(DnodeReduction, ConstructionKeepsOnlyThePairsThePlacementNeeds) {
  // The closed pockets again, by construction (3.4.4.2): only the 4 container pairs enter the
  // first D-node (the pockets keep every pair of boxes apart), and no switch brings one back.
  const Assembly a = slots(4, 0.0, false);
  const QueryResult built = run(a, Query::kSequence, DnodeReduction::kConstruction);
  EXPECT_EQ(built.verdict, Verdict::kNotSeparable);
  ASSERT_EQ(built.stats.cells, 1);
  EXPECT_EQ(built.stats.dnode_entries, 4);
  EXPECT_GT(built.stats.guard_tests, 0);
}

TEST(DnodeReduction, SameVerdictsAsTheBasicSearch) {
  for (int k : {2, 3}) {
    for (const bool open : {false, true}) {
      if (k == 3 && !open) continue;  // 3 closed: ~15 s, for bench/sequence
      SCOPED_TRACE(testing::Message() << "k " << k << (open ? " open" : " closed"));
      const Assembly a = slots(k, 2.0, open);
      for (const Query q : {Query::kSequence, Query::kExpand}) {
        const QueryResult basic = run(a, q, DnodeReduction::kNone);
        const QueryResult reduced = run(a, q, DnodeReduction::kTriples);
        ASSERT_NE(basic.verdict, Verdict::kUndecided);
        EXPECT_EQ(basic.verdict, open ? Verdict::kSeparable : Verdict::kNotSeparable);
        EXPECT_EQ(reduced.verdict, basic.verdict);
        EXPECT_LE(reduced.stats.dnode_entries, basic.stats.dnode_entries);
        if (reduced.verdict == Verdict::kSeparable) {
          expect_plan_free(a, basic);
          expect_plan_free(a, reduced);
        }
        // Construction: an LP per eliminated entry and switch; 3 open slots expanded take 17 s
        // (13918 D-nodes, entries that came back are not eliminated again), so k = 2 only.
        if (k == 2) {
          const QueryResult built = run(a, q, DnodeReduction::kConstruction);
          EXPECT_EQ(built.verdict, basic.verdict);
          if (built.verdict == Verdict::kSeparable) expect_plan_free(a, built);
        }
      }
    }
  }
}

// Covering lookups and re-added entries found from the door's point: the complete expansion of
// the Towers of Hanoi (bolt fixed) keeps its verdict with fewer D-nodes, and the reduced search
// needs at most half the door tests of the basic one (the dissertation's claim for its
// combinatorial examples; measured in bench/sequence).
TEST(DnodeReduction, CoveredCandidatesHalveTheDoorTestsOfHanoi) {
  const Assembly a = read_assembly_file(std::string(TSEP_EXAMPLES_DIR) + "/2d/hanoi_3.json");
  QueryOptions o;
  o.query = Query::kExpand;
  o.dnode_reduction = DnodeReduction::kNone;
  const QueryResult basic = check_assembly(a, o);
  o.dnode_reduction = DnodeReduction::kTriples;
  const QueryResult covered = check_assembly(a, o);
  o.cover = false;
  const QueryResult equal_only = check_assembly(a, o);
  EXPECT_EQ(basic.verdict, Verdict::kNotSeparable);
  EXPECT_EQ(covered.verdict, Verdict::kNotSeparable);
  EXPECT_EQ(equal_only.verdict, Verdict::kNotSeparable);
  EXPECT_GT(covered.stats.covered, 0);
  EXPECT_EQ(equal_only.stats.covered, 0);
  EXPECT_LT(covered.stats.cells, equal_only.stats.cells);
  EXPECT_LE(2 * covered.stats.door_tests, basic.stats.door_tests);
}

TEST(DnodeReduction, ExpandCoversAtLeastWhatSequenceSaw) {
  const Assembly a = slots(2, 2.0, false);
  const QueryResult seq = run(a, Query::kSequence, DnodeReduction::kTriples);
  const QueryResult all = run(a, Query::kExpand, DnodeReduction::kTriples);
  EXPECT_EQ(all.query, Query::kExpand);
  EXPECT_EQ(seq.verdict, Verdict::kNotSeparable);
  EXPECT_EQ(all.verdict, Verdict::kNotSeparable);
  EXPECT_EQ(all.stats.cells, seq.stats.cells);  // not separable: both see the whole component
  EXPECT_EQ(all.stats.unboundedness_tests, all.stats.cells);
}

// Every node's parts are its children's parts together; leaves are single parts or stuck; every
// node's plan, applied to its parts alone from where the parent's plan left them, is free (the
// test's own box check).
void check_tree(const Assembly& a, const DisassemblyNode& n, std::set<int>& leaves,
                std::vector<std::array<mpq_class, 2>> pos) {
  if (!n.plan.steps.empty()) {
    Assembly alone = a;
    for (std::size_t p = 0; p < a.parts.size(); ++p) {
      if (std::find(n.parts.begin(), n.parts.end(), static_cast<int>(p)) == n.parts.end()) {
        alone.parts[p].regions.clear();
      }
    }
    EXPECT_EQ(test::box_plan_problem(alone, n.plan, pos), "");
  }
  if (n.children.empty()) {
    if (n.verdict == Verdict::kSeparable) {
      ASSERT_EQ(n.parts.size(), 1u);
    }
    for (int p : n.parts) EXPECT_TRUE(leaves.insert(p).second);
    return;
  }
  EXPECT_EQ(n.verdict, Verdict::kSeparable);
  EXPECT_FALSE(n.plan.steps.empty());
  ASSERT_EQ(n.children.size(), n.groups.size());
  std::set<int> below;
  for (std::size_t c = 0; c < n.children.size(); ++c) {
    EXPECT_EQ(n.children[c].parts, n.groups[c]);
    for (int p : n.children[c].parts) EXPECT_TRUE(below.insert(p).second);
    check_tree(a, n.children[c], leaves, pos);
  }
  EXPECT_EQ(below, std::set<int>(n.parts.begin(), n.parts.end()));
}

std::vector<std::array<mpq_class, 2>> origin(const Assembly& a) {
  return std::vector<std::array<mpq_class, 2>>(a.parts.size(), {mpq_class(0), mpq_class(0)});
}

TEST(Disassemble, OpenSlotsComeApartIntoSingleParts) {
  const Assembly a = slots(3, 2.0, true);
  QueryOptions o;
  o.query = Query::kDisassemble;
  const QueryResult r = check_assembly(a, o);
  EXPECT_EQ(r.verdict, Verdict::kSeparable);
  ASSERT_TRUE(r.disassembly.has_value());
  std::set<int> leaves;
  check_tree(a, *r.disassembly, leaves, origin(a));
  EXPECT_EQ(leaves.size(), 4u);
}

TEST(Disassemble, AStuckGroupMakesItNotSeparable) {
  // A box locked in a closed pocket of a block that itself lies free on a table: the block and
  // its prisoner leave the table together, then stay stuck.
  Part block;  // [0, 4] x [1, 5] around the pocket [1, 3] x [2, 4], made of four boxes
  block.name = "block";
  for (const auto& [x0, y0, x1, y1] :
       std::vector<std::array<double, 4>>{{0, 1, 4, 2}, {0, 4, 4, 5}, {0, 2, 1, 4}, {3, 2, 4, 4}}) {
    block.regions.push_back(box("", x0, y0, x1, y1).regions.front());
  }
  const Assembly a = make({box("table", -5, 0, 10, 1, true), block, box("prisoner", 1, 2, 3, 4)});
  QueryOptions o;
  o.query = Query::kDisassemble;
  const QueryResult r = check_assembly(a, o);
  EXPECT_EQ(r.verdict, Verdict::kNotSeparable);
  ASSERT_TRUE(r.disassembly.has_value());
  const DisassemblyNode& root = *r.disassembly;
  EXPECT_EQ(root.verdict, Verdict::kSeparable);
  ASSERT_EQ(root.children.size(), 2u);
  std::set<int> leaves;
  check_tree(a, root, leaves, origin(a));
  EXPECT_EQ(leaves.size(), 3u);
  bool stuck = false;
  for (const DisassemblyNode& c : root.children) {
    if (c.parts == std::vector<int>{1, 2}) stuck = c.verdict == Verdict::kNotSeparable;
  }
  EXPECT_TRUE(stuck);
}

TEST(Sequence, ProgressCallbackCancels) {
  const Assembly a = slots(4, 2.0, false);
  QueryOptions o;
  o.query = Query::kExpand;
  o.dnode_reduction = DnodeReduction::kNone;
  int calls = 0;
  o.progress = [&calls](const QueryStats&) { return ++calls < 2; };
  const QueryResult r = check_assembly(a, o);
  EXPECT_EQ(r.verdict, Verdict::kUndecided);
  EXPECT_EQ(r.reason, "cancelled");
  EXPECT_EQ(calls, 2);
}

}  // namespace
}  // namespace tsep
