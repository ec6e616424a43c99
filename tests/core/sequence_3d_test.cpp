// 3D sequences and disassembly (issue 5, item 4): verdicts with their plans checked by this
// test's own box sweep (axis-parallel boxes: the three axes separate), apart from the library's
// verification.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "exact/rational.hpp"
#include "tsep/assembly.hpp"
#include "tsep/error.hpp"
#include "tsep/query.hpp"

namespace tsep {
namespace {

using detail::Q;
using detail::to_rational;

Assembly parse(const std::string& parts) {
  return parse_assembly_json(R"({"format": "tsep-assembly", "version": 1, "dimension": 3,
    "parts": [)" + parts + "]}");
}

double coord(const Vec3& v, int c) { return c == 0 ? v.x : (c == 1 ? v.y : v.z); }

// Whether the open boxes a + t wa and b + t wb meet for some t in [t0, t1] (t1 < 0: infinity).
bool boxes_meet(const Box3& a, const Q (&pa)[3], const Q (&wa)[3], const Box3& b, const Q (&pb)[3],
                const Q (&wb)[3], bool ray) {
  // Per axis: the open interval of t where the projections overlap.
  Q lo(0), hi(1);
  bool hi_inf = ray;
  for (int c = 0; c < 3; ++c) {
    const Q amin = to_rational(coord(a.min, c)) + pa[c],
            amax = to_rational(coord(a.max, c)) + pa[c];
    const Q bmin = to_rational(coord(b.min, c)) + pb[c],
            bmax = to_rational(coord(b.max, c)) + pb[c];
    const Q w = wa[c] - wb[c];
    // overlap iff bmin - amax < t w < bmax - amin
    if (sgn(w) == 0) {
      if (!(bmin - amax < 0 && 0 < bmax - amin)) return false;
      continue;
    }
    Q l = (sgn(w) > 0 ? bmin - amax : bmax - amin) / w;
    Q h = (sgn(w) > 0 ? bmax - amin : bmin - amax) / w;
    if (l > lo) lo = l;
    if (hi_inf || h < hi) {
      hi = h;
      hi_inf = false;
    }
  }
  // The open interval (lo', hi') meets [0, 1] (or [0, inf)): here lo, hi include the clamps.
  return hi_inf || lo < hi;
}

// The plan of r on assembly a, checked step by step and along the final ray.
std::string check_plan(const Assembly& a, const QueryResult& r) {
  const int k = static_cast<int>(a.parts.size());
  std::vector<std::array<Q, 3>> pos(k, {Q(0), Q(0), Q(0)});
  std::vector<std::array<Q, 3>> last;
  for (std::size_t s = 0; s < r.plan.steps.size(); ++s) {
    std::vector<std::array<Q, 3>> w(k, {Q(0), Q(0), Q(0)});
    for (const Move& m : r.plan.steps[s].moves) {
      if (a.parts[m.part].fixed) return "fixed part moves";
      for (int c = 0; c < 3; ++c) w[m.part][c] = to_rational(m.translation[c]);
    }
    const bool ray = s + 1 == r.plan.steps.size();
    for (int i = 0; i < k; ++i) {
      for (int j = i + 1; j < k; ++j) {
        if (ray) {
          bool same = true;
          for (int c = 0; c < 3; ++c) same = same && w[i][c] == w[j][c];
          if (same) continue;  // same velocity: their relative placement stays as checked
        }
        for (const Box3& bi : a.parts[i].boxes3) {
          for (const Box3& bj : a.parts[j].boxes3) {
            const Q pi[3] = {pos[i][0], pos[i][1], pos[i][2]};
            const Q pj[3] = {pos[j][0], pos[j][1], pos[j][2]};
            const Q wi[3] = {w[i][0], w[i][1], w[i][2]};
            const Q wj[3] = {w[j][0], w[j][1], w[j][2]};
            if (boxes_meet(bi, pi, wi, bj, pj, wj, ray)) {
              return "step " + std::to_string(s) + ": " + a.parts[i].name + " meets " +
                     a.parts[j].name;
            }
          }
        }
      }
    }
    for (int p = 0; p < k; ++p)
      for (int c = 0; c < 3; ++c) pos[p][c] += w[p][c];
  }
  return {};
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

TEST(Sequence3d, OneshotAndToleranceAreRefusedClearly) {
  const Assembly a = parse(R"({"name": "table", "fixed": true, "boxes": [[0,0,0,10,10,1]]},
                              {"name": "block", "boxes": [[2,2,1,4,4,3]]})");
  QueryOptions o;
  o.query = Query::kOneshot;
  EXPECT_THROW(check_assembly(a, o), UnsupportedError);
  o.query = Query::kSequence;
  o.tolerance = 0.01;
  EXPECT_THROW(check_assembly(a, o), UnsupportedError);
}

}  // namespace
}  // namespace tsep
