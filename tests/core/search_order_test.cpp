// Search orders (3.5.1 A) and visited stores (5.2) of the sequence search: every order gives the
// same verdict (the same reachable component is expanded, only the order differs), every plan
// passes the library's verification (check_assembly throws otherwise) and the test's own exact
// check of box plans, expand counts the same D-nodes with every order, and the hash table and
// the trie give identical statistics.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "query_test_assemblies.hpp"
#include "sequence/visited_store.hpp"
#include "tsep/assembly.hpp"
#include "tsep/error.hpp"
#include "tsep/query.hpp"

namespace tsep {
namespace {

using test::box;
using test::make;

const std::vector<SearchOrder> kOrders{SearchOrder::kDepthFirst, SearchOrder::kNearCurrent,
                                       SearchOrder::kNearInitial, SearchOrder::kCounters,
                                       SearchOrder::kActiveParts};

// An example file of examples/2d.
std::string example(const std::string& name) {
#ifdef TSEP_EXAMPLES_DIR
  const std::string dir = TSEP_EXAMPLES_DIR;
#else  // this file is tests/core/search_order_test.cpp in the source tree
  const std::string here = __FILE__;
  const std::string dir = here.substr(0, here.rfind("tests/core/")) + "examples";
#endif
  return dir + "/2d/" + name + ".json";
}

QueryResult run(const Assembly& a, SearchOrder order, Query q = Query::kSequence,
                DnodeReduction red = DnodeReduction::kAuto,
                VisitedStore store = VisitedStore::kHash) {
  QueryOptions o;
  o.query = q;
  o.order = order;
  o.visited = store;
  o.dnode_reduction = red;
  o.time_limit = 60.0;  // a safety net only: every run here ends in well under a second
  return check_assembly(a, o);
}

bool all_boxes(const Assembly& a) {
  for (const Part& p : a.parts) {
    for (const Polygon2& g : p.regions) {
      if (!test::as_box(g)) return false;
    }
  }
  return true;
}

// The verdict, and for a separable one the plan: verified by the library, and by the test's
// own exact check when every part is made of boxes.
void expect_answer(const Assembly& a, const QueryResult& r, Verdict expected,
                   const std::string& what) {
  ASSERT_EQ(r.verdict, expected) << what;
  if (expected != Verdict::kSeparable) {
    EXPECT_TRUE(r.plan.steps.empty()) << what;
    return;
  }
  EXPECT_TRUE(r.verified) << what;
  EXPECT_FALSE(r.plan.steps.empty()) << what;
  if (all_boxes(a)) {
    std::vector<std::array<mpq_class, 2>> pos(a.parts.size(), {mpq_class(0), mpq_class(0)});
    EXPECT_EQ(test::box_plan_problem(a, r.plan, pos), "") << what;
  }
}

TEST(SearchOrder, NamesRoundTrip) {
  for (SearchOrder o : kOrders) EXPECT_EQ(search_order_from_string(to_string(o)), o);
  EXPECT_STREQ(to_string(SearchOrder::kNearInitial), "h0");
  EXPECT_FALSE(search_order_from_string("breadth_first").has_value());
  EXPECT_EQ(visited_store_from_string("trie"), VisitedStore::kTrie);
  EXPECT_EQ(visited_store_from_string(to_string(VisitedStore::kHash)), VisitedStore::kHash);
  EXPECT_FALSE(visited_store_from_string("tree").has_value());
  EXPECT_EQ(QueryOptions{}.order, SearchOrder::kDepthFirst);
}

// A box in a slot of a fixed container, exactly as wide as the box; the slot opens into a
// chamber above, closed at the top (not separable) or open (separable: up and out).
Assembly box_in_slot(bool open) {
  Part frame;
  frame.name = "frame";
  frame.fixed = true;
  auto wall = [&frame](double x0, double y0, double x1, double y1) {
    frame.regions.push_back(box("", x0, y0, x1, y1).regions.front());
  };
  wall(0, 0, 9, 1);  // floor
  wall(0, 1, 1, 7);  // left wall
  wall(8, 1, 9, 7);  // right wall
  wall(1, 1, 3, 3);  // slot: [3, 5] x [1, 3]
  wall(5, 1, 8, 3);
  if (!open) wall(1, 6, 8, 7);  // roof
  return make({frame, box("b", 3, 1, 5, 3), box("c", 6, 3, 7, 4)});
}

TEST(SearchOrder, EveryOrderGivesTheSameVerdictOnSmallAssemblies) {
  const Assembly closed = box_in_slot(false), open = box_in_slot(true);
  for (SearchOrder o : kOrders) {
    expect_answer(closed, run(closed, o), Verdict::kNotSeparable, to_string(o));
    expect_answer(open, run(open, o), Verdict::kSeparable, to_string(o));
  }
}

TEST(SearchOrder, EveryOrderGivesTheSameVerdictOnExamples) {
  const std::vector<std::pair<std::string, Verdict>> cases{
      {"lock_bolt_removable", Verdict::kSeparable},
      {"lock_bolt_locked", Verdict::kNotSeparable},
      {"hanoi_3_free_bolt", Verdict::kSeparable},
      {"fig6_4c", Verdict::kSeparable},
      {"fig6_4d", Verdict::kNotSeparable},
      {"fig3_13", Verdict::kNotSeparable},
      // partition_13356 takes a million door tests with the active-parts order: in
      // NearCurrentAndNearInitialNeedFewerDoorTestsWhereMeasured and bench/sequence instead.
      {"fig6_4b", Verdict::kSeparable},
      {"fig6_4f_nocenter", Verdict::kSeparable},
      {"boxes_in_slots_3_closed", Verdict::kNotSeparable},
      {"boxes_in_slots_4", Verdict::kSeparable},
      {"random_boxes_4", Verdict::kSeparable},
  };
  for (const auto& [name, verdict] : cases) {
    const Assembly a = read_assembly_file(example(name));
    for (SearchOrder o : kOrders) {
      expect_answer(a, run(a, o), verdict, name + " " + to_string(o));
    }
  }
}

// Without D-node reduction the D-nodes are the non-empty tuples reachable through open doors,
// whatever the order: the same T, and every D-node tries the same successors (D + V).
TEST(SearchOrder, ExpandCountsTheSameComponentWithEveryOrder) {
  for (const std::string name : {"fig3_13", "random_boxes_4", "lock_bolt_removable"}) {
    const Assembly a = read_assembly_file(example(name));
    const QueryResult base =
        run(a, SearchOrder::kDepthFirst, Query::kExpand, DnodeReduction::kNone);
    ASSERT_NE(base.verdict, Verdict::kUndecided) << name;
    EXPECT_GT(base.stats.cells, 1) << name;
    for (SearchOrder o : kOrders) {
      const QueryResult r = run(a, o, Query::kExpand, DnodeReduction::kNone);
      EXPECT_EQ(r.verdict, base.verdict) << name << " " << to_string(o);
      EXPECT_EQ(r.stats.cells, base.stats.cells) << name << " " << to_string(o);
      EXPECT_EQ(r.stats.door_tests + r.stats.visited, base.stats.door_tests + base.stats.visited)
          << name << " " << to_string(o);
    }
  }
}

// The door counts measured in docs/bench-sequence.md ("Orderings"), where an order helps; the
// counts are deterministic (exact door tests; the simplex's vertices for the LP engine).
TEST(SearchOrder, NearCurrentAndNearInitialNeedFewerDoorTestsWhereMeasured) {
  const auto door_tests = [](const Assembly& a, SearchOrder o, DnodeReduction red, bool difference,
                             bool cover = true) {
    QueryOptions opt;
    opt.cover = cover;
    opt.query = Query::kSequence;
    opt.order = o;
    opt.dnode_reduction = red;
    opt.difference_constraints = difference;
    opt.time_limit = 60.0;
    const QueryResult r = check_assembly(a, opt);
    EXPECT_EQ(r.verdict, Verdict::kSeparable) << to_string(o);
    EXPECT_TRUE(r.verified) << to_string(o);
    return r.stats.door_tests;
  };
  // Hanoi with a free bolt, difference engine, no reduction (kAuto): 2404 door tests depth
  // first, 883 with H, 1401 with H0.
  const Assembly hanoi = read_assembly_file(example("hanoi_3_free_bolt"));
  const long hanoi_df = door_tests(hanoi, SearchOrder::kDepthFirst, DnodeReduction::kAuto, true);
  EXPECT_LT(door_tests(hanoi, SearchOrder::kNearCurrent, DnodeReduction::kAuto, true), hanoi_df);
  EXPECT_LT(door_tests(hanoi, SearchOrder::kNearInitial, DnodeReduction::kAuto, true), hanoi_df);
  // Fig. 6.4c with triples: 138 depth first, 66 with H and with H0.
  const Assembly c = read_assembly_file(example("fig6_4c"));
  const long c_df = door_tests(c, SearchOrder::kDepthFirst, DnodeReduction::kTriples, true);
  EXPECT_LT(door_tests(c, SearchOrder::kNearInitial, DnodeReduction::kTriples, true), c_df);
  // PARTITION {1,3,3,5,6} (Table 6.2, row S9) with the simplex's door points (the LP engine,
  // triples) and equal tuples only as visited (as in the dissertation): 7635 door tests depth
  // first, 6025 with H0. (With the difference engine's door points, or with covering lookups,
  // H0 needs more, see docs/bench-sequence.md: not asserted.)
  const Assembly part = read_assembly_file(example("partition_13356"));
  const long part_df =
      door_tests(part, SearchOrder::kDepthFirst, DnodeReduction::kAuto, false, false);
  EXPECT_LT(door_tests(part, SearchOrder::kNearInitial, DnodeReduction::kAuto, false, false),
            part_df);
}

TEST(VisitedStore, HashAndTrieGiveIdenticalStatistics) {
  for (const std::string name :
       {"hanoi_3_free_bolt", "fig3_13", "fig6_4c", "lock_bolt_removable"}) {
    const Assembly a = read_assembly_file(example(name));
    for (SearchOrder o : kOrders) {
      for (DnodeReduction red : {DnodeReduction::kNone, DnodeReduction::kTriples}) {
        const QueryResult h = run(a, o, Query::kSequence, red, VisitedStore::kHash);
        const QueryResult t = run(a, o, Query::kSequence, red, VisitedStore::kTrie);
        const std::string what = name + " " + to_string(o);
        EXPECT_EQ(h.verdict, t.verdict) << what;
        EXPECT_EQ(h.stats.cells, t.stats.cells) << what;
        EXPECT_EQ(h.stats.door_tests, t.stats.door_tests) << what;
        EXPECT_EQ(h.stats.visited, t.stats.visited) << what;
        EXPECT_EQ(h.stats.lp_solves, t.stats.lp_solves) << what;
        EXPECT_EQ(h.stats.readded, t.stats.readded) << what;
        EXPECT_EQ(h.plan.steps.size(), t.plan.steps.size()) << what;
      }
    }
  }
}

// The two stores against std::map on random tuples with eliminated entries (-1), one entry
// of a floorgraph with more than 255 cells (two bytes per packed entry), and long shared
// prefixes (the trie pushes suffixes down).
TEST(VisitedStore, BothStoresAgreeWithAMap) {
  const std::vector<int> cells{3, 1, 300, 2, 5, 2, 4};
  for (VisitedStore kind : {VisitedStore::kHash, VisitedStore::kTrie}) {
    detail::VisitedTuples store(kind, cells);
    std::map<std::vector<int>, int> ref;
    std::mt19937 rng(7);
    for (int k = 0; k < 20000; ++k) {
      std::vector<int> t(cells.size());
      for (std::size_t q = 0; q < cells.size(); ++q) {
        // Mostly small values, so that tuples repeat and share prefixes.
        const int range = q == 2 && rng() % 8 == 0 ? cells[q] + 1 : std::min(cells[q] + 1, 3);
        t[q] = static_cast<int>(rng() % range) - 1;
      }
      const auto it = ref.find(t);
      ASSERT_EQ(store.find(t), it == ref.end() ? -1 : it->second) << to_string(kind);
      const int id = store.insert(t, k);
      if (it == ref.end()) {
        ref.emplace(t, k);
        EXPECT_EQ(id, k);
      } else {
        EXPECT_EQ(id, it->second);  // the first id stays
      }
      ASSERT_EQ(store.size(), ref.size());
    }
    for (const auto& [t, id] : ref) ASSERT_EQ(store.find(t), id) << to_string(kind);
    EXPECT_GT(store.bytes(), 0u);
  }
}

// Covering lookups (reduced D-nodes): a stored tuple covers t when each of its entries is -1 or
// t's; the trie finds one exactly when a brute force over the stored tuples does (with a budget
// large enough), and what it returns does cover t; a small budget may miss, never err.
TEST(VisitedStore, CoveringLookupAgreesWithABruteForce) {
  const std::vector<int> cells{3, 2, 4, 2, 3, 2};
  detail::VisitedTuples store(VisitedStore::kTrie, cells);
  std::vector<std::vector<int>> stored;
  std::mt19937 rng(11);
  auto random_tuple = [&](int wildcard_one_in) {
    std::vector<int> t(cells.size());
    for (std::size_t q = 0; q < cells.size(); ++q) {
      t[q] = rng() % wildcard_one_in == 0 ? -1 : static_cast<int>(rng() % cells[q]);
    }
    return t;
  };
  auto covers = [](const std::vector<int>& c, const std::vector<int>& t) {
    for (std::size_t q = 0; q < t.size(); ++q) {
      if (c[q] != -1 && c[q] != t[q]) return false;
    }
    return true;
  };
  for (int k = 0; k < 150; ++k) {
    const std::vector<int> t = random_tuple(4);
    if (store.find(t) < 0) {
      store.insert(t, static_cast<int>(stored.size()));
      stored.push_back(t);
    }
  }
  int found = 0, missed = 0;
  for (int k = 0; k < 3000; ++k) {
    const std::vector<int> t = random_tuple(5);
    const bool any = std::any_of(stored.begin(), stored.end(),
                                 [&](const std::vector<int>& c) { return covers(c, t); });
    long budget = 1L << 30;
    const int id = store.find_covering(t, budget);
    ASSERT_EQ(id >= 0, any);
    if (id >= 0) {
      ASSERT_TRUE(covers(stored[id], t));
      ++found;
    } else {
      ++missed;
    }
    long small = 2;
    const int quick = store.find_covering(t, small);
    if (quick >= 0) {
      ASSERT_TRUE(covers(stored[quick], t));
    }
  }
  EXPECT_GT(found, 100);
  EXPECT_GT(missed, 100);
  // The hash store has no covering lookup.
  detail::VisitedTuples hash(VisitedStore::kHash, cells);
  long budget = 10;
  EXPECT_THROW(hash.find_covering(std::vector<int>(cells.size(), 0), budget), InternalError);
}

}  // namespace
}  // namespace tsep
