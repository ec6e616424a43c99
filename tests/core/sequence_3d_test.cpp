// 3D sequences and disassembly (issue 5, item 4): verdicts with their plans checked by this
// test's own box sweep (axis-parallel boxes: the three axes separate), apart from the library's
// verification.
#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <random>
#include <string>

#include "box_plan_check_3d.hpp"
#include "exact/rational.hpp"
#include "tsep/assembly.hpp"
#include "tsep/error.hpp"
#include "tsep/query.hpp"

namespace tsep {
namespace {

using detail::Q;
using detail::to_rational;
using test::check_plan;

Assembly parse(const std::string& parts) {
  return parse_assembly_json(R"({"format": "tsep-assembly", "version": 1, "dimension": 3,
    "parts": [)" + parts + "]}");
}

const char* kHousingWalls = R"("boxes": [[0,0,0,10,10,1], [0,0,1,10,1,10], [0,2,1,10,10,10],
    [0,1,1,1,2,10], [8,1,1,10,2,10], [1,1,2,7,2,10]])";
const char* kHousingClosed = R"("boxes": [[0,0,0,10,10,1], [0,0,1,10,1,10], [0,2,1,10,10,10],
    [0,1,1,1,2,10], [8,1,1,10,2,10], [1,1,2,8,2,10]])";

TEST(Sequence3d, BlockOnATableLeavesInOneStep) {
  const Assembly a = parse(R"({"name": "table", "fixed": true, "boxes": [[0,0,0,10,10,1]]},
                              {"name": "block", "boxes": [[2,2,1,4,4,3]]})");
  for (Query q : {Query::kSequence, Query::kDisassemble}) {
    QueryOptions o;
    o.query = q;
    const QueryResult r = check_assembly(a, o);
    ASSERT_EQ(r.verdict, Verdict::kSeparable);
    EXPECT_TRUE(r.verified);
    EXPECT_EQ(check_plan(a, r), "");
    EXPECT_EQ(r.groups.size(), 2u);
  }
}

TEST(Sequence3d, BoltThroughAZeroClearanceTunnelAndShaft) {
  // The bolt fills the tunnel's cross-section exactly: it slides 6 along x, then leaves up the
  // shaft. Both moves are along lines of the configuration space (lower-dimensional cells).
  const Assembly a = parse(std::string(R"({"name": "housing", "fixed": true, )") + kHousingWalls +
                           R"(}, {"name": "bolt", "boxes": [[1,1,1,2,2,2]]})");
  QueryOptions o;
  o.query = Query::kSequence;
  const QueryResult r = check_assembly(a, o);
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  EXPECT_TRUE(r.verified);
  EXPECT_EQ(check_plan(a, r), "");
  ASSERT_GE(r.plan.steps.size(), 2u);
  // The last move is up the shaft, from x = 7.
  const Move& out = r.plan.steps.back().moves.front();
  EXPECT_EQ(out.translation[0], 0.0);
  EXPECT_EQ(out.translation[1], 0.0);
  EXPECT_GT(out.translation[2], 0.0);
}

TEST(Sequence3d, BoltInAClosedTunnelIsNotSeparable) {
  const Assembly a = parse(std::string(R"({"name": "housing", "fixed": true, )") + kHousingClosed +
                           R"(}, {"name": "bolt", "boxes": [[1,1,1,2,2,2]]})");
  for (Query q : {Query::kSequence, Query::kExpand, Query::kDisassemble}) {
    QueryOptions o;
    o.query = q;
    const QueryResult r = check_assembly(a, o);
    EXPECT_EQ(r.verdict, Verdict::kNotSeparable) << to_string(q);
    EXPECT_TRUE(r.plan.steps.empty());
  }
}

TEST(Sequence3d, CubeInAClosedBoxIsNotSeparableButTheLidLifts) {
  // A cube in a box with a lid: not separable with the lid held still; separable otherwise (the
  // lid goes up first); the complete disassembly gives three single parts.
  const std::string parts =
      R"({"name": "box", "fixed": true, "boxes": [[0,0,0,4,4,1], [0,0,1,1,4,4],
      [3,0,1,4,4,4], [1,0,1,3,1,4], [1,3,1,3,4,4]]},
    {"name": "lid", "boxes": [[0,0,4,4,4,5]]},
    {"name": "cube", "boxes": [[1,1,1,3,3,3]]})";
  const Assembly a = parse(parts);
  QueryOptions o;
  o.query = Query::kDisassemble;
  const QueryResult r = check_assembly(a, o);
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  ASSERT_TRUE(r.disassembly.has_value());
  EXPECT_EQ(check_plan(a, r), "");
  o.query = Query::kSequence;
  o.target = 2;
  o.extra_fixed = {1};
  EXPECT_EQ(check_assembly(a, o).verdict, Verdict::kNotSeparable);
}

TEST(Sequence3d, ANonConvexMeshIsDecomposedAndItsPlanHolds) {
  // An L-shaped mesh (decomposed into convex pieces by the Nef unit) with a cube in its inner
  // corner. The plan is checked on the same L given as its two boxes.
  const std::string mesh = R"({"name": "L", "fixed": true, "mesh": {"vertices": [
      [0,0,0], [3,0,0], [3,1,0], [1,1,0], [1,3,0], [0,3,0],
      [0,0,1], [3,0,1], [3,1,1], [1,1,1], [1,3,1], [0,3,1]],
    "triangles": [[0,2,1], [0,3,2], [0,4,3], [0,5,4], [6,7,8], [6,8,9], [6,9,10], [6,10,11],
      [0,1,7], [0,7,6], [1,2,8], [1,8,7], [2,3,9], [2,9,8], [3,4,10], [3,10,9], [4,5,11],
      [4,11,10], [5,0,6], [5,6,11]]}})";
  const std::string cube = R"({"name": "cube", "boxes": [[1,1,0,2,2,1]]})";
  const Assembly a = parse(mesh + ", " + cube);
  const Assembly as_boxes =
      parse(R"({"name": "L", "fixed": true, "boxes": [[0,0,0,3,1,1], [0,1,0,1,3,1]]}, )" + cube);
  for (Query q : {Query::kSequence, Query::kDisassemble}) {
    QueryOptions o;
    o.query = q;
    const QueryResult r = check_assembly(a, o);
    ASSERT_EQ(r.verdict, Verdict::kSeparable) << to_string(q);
    EXPECT_TRUE(r.verified);
    EXPECT_EQ(check_plan(as_boxes, r), "");
  }
}

QueryResult sequence(const Assembly& a, bool grid) {
  QueryOptions o;
  o.query = Query::kSequence;
  o.grid_search = grid;
  return check_assembly(a, o);
}

TEST(GridSearch3d, TheBoltLeavesByTwoAxisMoves) {
  // Integer boxes: the grid search answers (no door test), with BurrTools' moves: the bolt
  // slides 6 along x (one move), then leaves up the shaft.
  const Assembly a = parse(std::string(R"({"name": "housing", "fixed": true, )") + kHousingWalls +
                           R"(}, {"name": "bolt", "boxes": [[1,1,1,2,2,2]]})");
  const QueryResult r = sequence(a, true);
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  EXPECT_TRUE(r.verified);
  EXPECT_EQ(check_plan(a, r), "");
  EXPECT_EQ(r.stats.door_tests, 0);
  ASSERT_EQ(r.plan.steps.size(), 2u);
  EXPECT_EQ(r.plan.steps[0].moves[0].translation, std::vector<double>({6.0, 0.0, 0.0}));
  EXPECT_EQ(r.plan.steps[1].moves[0].translation[0], 0.0);
  EXPECT_GT(r.plan.steps[1].moves[0].translation[2], 0.0);
  // The exact search alone finds a plan too.
  const QueryResult exact = sequence(a, false);
  ASSERT_EQ(exact.verdict, Verdict::kSeparable);
  EXPECT_GT(exact.stats.door_tests, 0);
  EXPECT_EQ(check_plan(a, exact), "");
}

TEST(GridSearch3d, MovesOnTheModelsOwnGrid) {
  // The same housing and bolt in units ten times smaller: the grid is the corners' greatest
  // common divisor, so the search meets the same placements and the plan is ten times longer.
  auto scaled = [](const std::string& boxes, int f) {
    std::string out;
    for (std::size_t i = 0; i < boxes.size();) {
      if (std::isdigit(static_cast<unsigned char>(boxes[i]))) {
        std::size_t j = i;
        while (j < boxes.size() && std::isdigit(static_cast<unsigned char>(boxes[j]))) ++j;
        out += std::to_string(std::stoi(boxes.substr(i, j - i)) * f);
        i = j;
      } else {
        out += boxes[i++];
      }
    }
    return out;
  };
  const std::string parts = std::string(R"({"name": "housing", "fixed": true, )") + kHousingWalls +
                            R"(}, {"name": "bolt", "boxes": [[1,1,1,2,2,2]]})";
  const Assembly a = parse(parts);
  const Assembly a10 = parse(scaled(parts, 10));
  const QueryResult r = sequence(a, true);
  const QueryResult r10 = sequence(a10, true);
  ASSERT_EQ(r10.verdict, Verdict::kSeparable);
  EXPECT_EQ(check_plan(a10, r10), "");
  EXPECT_EQ(r10.stats.cells, r.stats.cells);
  ASSERT_EQ(r10.plan.steps.size(), 2u);
  EXPECT_EQ(r10.plan.steps[0].moves[0].translation, std::vector<double>({60.0, 0.0, 0.0}));
}

TEST(GridSearch3d, AClosedHousingIsLeftToTheExactSearch) {
  // No way out on the grid proves nothing: the exact search gives the verdict.
  const Assembly a = parse(std::string(R"({"name": "housing", "fixed": true, )") + kHousingClosed +
                           R"(}, {"name": "bolt", "boxes": [[1,1,1,2,2,2]]})");
  const QueryResult r = sequence(a, true);
  EXPECT_EQ(r.verdict, Verdict::kNotSeparable);
  EXPECT_GT(r.stats.door_tests + r.stats.unboundedness_tests, 0);
}

TEST(GridSearch3d, AgreesWithTheExactSearchOnRandomVoxelAssemblies) {
  std::mt19937 rng(1215);
  int separable = 0, stuck = 0;
  for (int trial = 0; trial < 30; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Assembly a = test::random_voxels(rng, 3 + trial % 2);
    const QueryResult grid = sequence(a, true);
    const QueryResult exact = sequence(a, false);
    ASSERT_NE(exact.verdict, Verdict::kUndecided);
    EXPECT_EQ(grid.verdict, exact.verdict);
    for (const QueryResult* r : {&grid, &exact}) {
      if (r->verdict == Verdict::kSeparable) {
        EXPECT_EQ(check_plan(a, *r), "");
      }
    }
    (exact.verdict == Verdict::kSeparable ? separable : stuck) += 1;
  }
  EXPECT_GT(separable, 0);
  EXPECT_GT(stuck, 0);
}

TEST(Sequence3d, OverlapsOfBoxPartsAreReportedAsFromThePairSpaces) {
  // Parts made of boxes are checked box by box (their pair spaces wait until needed); a part
  // that is not a box sends the scene through the pair spaces. Both report the same.
  const std::string boxes = R"({"name": "table", "fixed": true, "boxes": [[0,0,0,10,10,1]]},
      {"name": "sunk", "boxes": [[2,2,0.5,4,4,3], [6,6,0.75,7,7,2]]},
      {"name": "peg", "boxes": [[3,3,2,3.5,3.5,5]]})";
  const std::string tetra = R"(, {"name": "far", "convex_pieces": [{"vertices":
      [[50,50,50],[51,50,50],[50,51,50],[50,50,51]]}]})";
  std::string by_boxes, by_pairs;
  for (auto [parts, out] : {std::pair{boxes, &by_boxes}, std::pair{boxes + tetra, &by_pairs}}) {
    try {
      sequence(parse(parts), true);
    } catch (const BadInputError& e) {
      *out = e.what();
    }
  }
  EXPECT_NE(by_boxes.find(R"("table" and "sunk" by 0.5)"), std::string::npos) << by_boxes;
  EXPECT_NE(by_boxes.find(R"("sunk" and "peg" by 1)"), std::string::npos) << by_boxes;
  EXPECT_EQ(by_boxes, by_pairs);
}

TEST(Sequence3d, OverlapQueryRunsAndAToleranceIsAccepted) {
  const Assembly a = parse(R"({"name": "table", "fixed": true, "boxes": [[0,0,0,10,10,1]]},
                              {"name": "block", "boxes": [[2,2,1,4,4,3]]})");
  QueryOptions o;
  o.query = Query::kOverlap;
  {
    const QueryResult r = check_assembly(a, o);  // nothing to overlap (docs/overlap.md)
    EXPECT_EQ(r.verdict, Verdict::kSeparable);
    ASSERT_TRUE(r.overlap);
    EXPECT_TRUE(r.overlap->pairs.empty());
    EXPECT_EQ(check_plan(a, r), "");
  }
  // A contact tolerance was refused before 3D pieces could be relaxed (tolerance_3d_test.cpp);
  // now the block leaves the table as without one.
  for (Query q : {Query::kSequence, Query::kSingle, Query::kOneshot}) {
    o.query = q;
    o.tolerance = 0.01;
    const QueryResult r = check_assembly(a, o);
    ASSERT_EQ(r.verdict, Verdict::kSeparable) << to_string(q);
    EXPECT_TRUE(r.verified);
    EXPECT_EQ(check_plan(a, r), "");
  }
}

}  // namespace
}  // namespace tsep
