#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "tsep/assembly.hpp"
#include "tsep/error.hpp"

namespace tsep {
namespace {

using Ring = std::vector<Vec2>;

Part polygon_part(const std::string& name, Ring outer, std::vector<Ring> holes = {}) {
  Part p;
  p.name = name;
  p.regions.push_back({std::move(outer), std::move(holes)});
  return p;
}

Assembly assembly_2d(std::vector<Part> parts) {
  Assembly a;
  a.dimension = 2;
  a.parts = std::move(parts);
  return a;
}

// Twice the signed area; the test rings have small integer coordinates, so doubles are exact.
double area2(const Ring& r) {
  double s = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Vec2& a = r[i];
    const Vec2& b = r[(i + 1) % r.size()];
    s += a.x * b.y - b.x * a.y;
  }
  return s;
}

bool same_ring(const Ring& a, const Ring& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].x != b[i].x || a[i].y != b[i].y) return false;
  }
  return true;
}

// normalize_assembly must throw BadInputError naming the part and the problem, on one line.
void expect_bad(Assembly a, std::initializer_list<std::string> fragments) {
  try {
    normalize_assembly(a);
    ADD_FAILURE() << "accepted";
  } catch (const BadInputError& e) {
    const std::string m = e.what();
    for (const std::string& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

void expect_bad_ring(const Ring& outer, std::initializer_list<std::string> fragments,
                     std::vector<Ring> holes = {}) {
  expect_bad(assembly_2d({polygon_part("frame", outer, std::move(holes))}), fragments);
}

const Ring kSquare10 = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};

TEST(PolygonValidate, ContractExampleIsValidAndKeepsItsShape) {
  const Ring outer = {{0, 0}, {10, 0}, {10, 6}, {0, 6}};
  const Ring hole_cw = {{1, 1}, {1, 5}, {9, 5}, {9, 1}};
  Part block = polygon_part("block", {{1, 1}, {4, 1}, {4, 2}, {1, 2}});
  Assembly a = assembly_2d({polygon_part("frame", outer, {hole_cw}), block});
  normalize_assembly(a);
  // Already in normal form: nothing changes.
  EXPECT_TRUE(same_ring(a.parts[0].regions[0].outer, outer));
  EXPECT_TRUE(same_ring(a.parts[0].regions[0].holes[0], hole_cw));
  EXPECT_TRUE(same_ring(a.parts[1].regions[0].outer, block.regions[0].outer));
}

TEST(PolygonValidate, OrientsOuterCounterclockwiseAndHolesClockwise) {
  const Ring outer_cw = {{0, 0}, {0, 10}, {10, 10}, {10, 0}};
  const Ring hole_ccw = {{2, 2}, {4, 2}, {4, 4}, {2, 4}};
  const Ring hole_cw = {{6, 6}, {6, 8}, {8, 8}, {8, 6}};
  Assembly a = assembly_2d({polygon_part("p", outer_cw, {hole_ccw, hole_cw})});
  normalize_assembly(a);
  const Polygon2& r = a.parts[0].regions[0];
  EXPECT_GT(area2(r.outer), 0);
  ASSERT_EQ(r.holes.size(), 2u);
  EXPECT_LT(area2(r.holes[0]), 0);
  EXPECT_LT(area2(r.holes[1]), 0);
  EXPECT_TRUE(same_ring(r.holes[1], hole_cw));  // already clockwise: unchanged
  // Reversal keeps the vertex set.
  EXPECT_EQ(r.outer.size(), 4u);
  EXPECT_DOUBLE_EQ(std::abs(area2(r.outer)), 200.0);
}

TEST(PolygonValidate, RemovesRepeatedAndClosingVertices) {
  Assembly a = assembly_2d({polygon_part(
      "p", {{0, 0}, {0, 0}, {4, 0}, {4, 3}, {4, 3}, {4, 3}, {0, 3}, {0, 0}, {0, 0}})});
  normalize_assembly(a);
  const Ring& r = a.parts[0].regions[0].outer;
  EXPECT_TRUE(same_ring(r, {{0, 0}, {4, 0}, {4, 3}, {0, 3}}));
  // -0 and +0 are the same point.
  Assembly b = assembly_2d({polygon_part("q", {{0, 0}, {1, 0}, {1, 1}, {-0.0, 0}})});
  normalize_assembly(b);
  EXPECT_EQ(b.parts[0].regions[0].outer.size(), 3u);
}

TEST(PolygonValidate, TooFewVerticesAndZeroArea) {
  expect_bad_ring({{0, 0}, {1, 0}, {0, 0}}, {"part \"frame\"", "fewer than 3 distinct"});
  expect_bad_ring({{0, 0}, {0, 0}, {0, 0}, {0, 0}}, {"part \"frame\"", "fewer than 3"});
  expect_bad_ring({}, {"part \"frame\"", "fewer than 3"});
  expect_bad_ring({{0, 0}, {1, 1}, {3, 3}}, {"part \"frame\": outer ring has zero area"});
  expect_bad_ring({{0, 0}, {2, 0}, {1, 0}, {3, 0}}, {"part \"frame\"", "zero area"});
}

TEST(PolygonValidate, BowTieSelfIntersects) {
  expect_bad_ring({{0, 0}, {2, 2}, {2, 0}, {0, 2}},
                  {"part \"frame\": outer ring self-intersects (edges 0 and 2 cross)"});
}

TEST(PolygonValidate, RingTouchingItselfAtAVertex) {
  // Two squares joined at the corner (1,1): the vertex appears twice.
  expect_bad_ring({{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}},
                  {"part \"frame\": outer ring self-intersects (edges 1 and 5 touch)"});
  // A vertex touching a non-adjacent edge (a notch reaching the bottom edge at (3,0)).
  expect_bad_ring({{0, 0}, {6, 0}, {6, 4}, {4, 4}, {3, 0}, {2, 4}, {0, 4}},
                  {"part \"frame\": outer ring self-intersects (edges 0 and 3 touch)"});
}

TEST(PolygonValidate, CollinearSpikeIsRejected) {
  // Up from (4,0) to (4,6), then back down to (4,4): edges 1 and 2 overlap.
  expect_bad_ring({{0, 0}, {4, 0}, {4, 6}, {4, 4}, {0, 4}},
                  {"part \"frame\": outer ring doubles back at vertex 2 (edges 1 and 2"});
  // The input numbering is kept after repeated vertices are removed.
  expect_bad_ring({{0, 0}, {0, 0}, {4, 0}, {4, 6}, {4, 4}, {0, 4}}, {"doubles back at vertex 3"});
  // A straight (180 degree) vertex is fine.
  Assembly a = assembly_2d({polygon_part("ok", {{0, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}})});
  EXPECT_NO_THROW(normalize_assembly(a));
  EXPECT_EQ(a.parts[0].regions[0].outer.size(), 5u);
}

TEST(PolygonValidate, DecisionsAreExact) {
  // A notch whose tip stops one ulp above the bottom edge is simple; at 0 it touches.
  const double up = std::nextafter(0.0, 1.0);
  Assembly ok =
      assembly_2d({polygon_part("ulp", {{0, 0}, {6, 0}, {6, 4}, {4, 4}, {3, up}, {2, 4}, {0, 4}})});
  EXPECT_NO_THROW(normalize_assembly(ok));
  // Three almost collinear points (cross product 2^-51 relative): non-zero area, exactly.
  const double y = std::nextafter(2.0, 3.0);
  Assembly thin = assembly_2d({polygon_part("thin", {{2, y}, {1, 1}, {0, 0}})});
  normalize_assembly(thin);
  const Ring& r = thin.parts[0].regions[0].outer;
  EXPECT_EQ(r[0].x, 0.0);  // (0,0),(1,1),(2,y) is the counterclockwise order
  EXPECT_EQ(r[2].y, y);
  // Coordinates of very different magnitude: a triangle of size 1e30 (the largest magnitude
  // accepted) with a hole of size 1e-15.
  Assembly tiny = assembly_2d({polygon_part("tiny", {{0, 0}, {1e30, 0}, {0, 1e30}},
                                            {{{1, 1}, {1 + 1e-15, 1}, {1, 1 + 1e-15}}})});
  EXPECT_NO_THROW(normalize_assembly(tiny));
}

TEST(PolygonValidate, HolesMustLieStrictlyInsideTheOuterRing) {
  expect_bad_ring(kSquare10, {"part \"frame\": hole 0 is not inside the outer ring"},
                  {{{20, 20}, {21, 20}, {21, 21}}});
  // Crossing the outer boundary.
  expect_bad_ring(kSquare10, {"part \"frame\": hole 0 touches or crosses the outer ring"},
                  {{{8, 8}, {12, 8}, {12, 9}, {8, 9}}});
  // Touching it from inside at a vertex.
  expect_bad_ring(kSquare10, {"part \"frame\": hole 0 touches or crosses the outer ring"},
                  {{{5, 0}, {6, 2}, {4, 2}}});
  // Sharing an edge with it.
  expect_bad_ring(kSquare10, {"hole 0 touches or crosses the outer ring"},
                  {{{0, 2}, {2, 2}, {2, 4}, {0, 4}}});
  // The hole contains the outer ring.
  expect_bad_ring({{4, 4}, {5, 4}, {5, 5}}, {"hole 0 is not inside the outer ring"}, {kSquare10});
  // All hole vertices inside a non-convex outer ring, an edge outside: a crossing.
  const Ring u_shape = {{0, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 3}, {3, 3}, {3, 10}, {0, 10}};
  expect_bad_ring(u_shape, {"hole 0 touches or crosses the outer ring"},
                  {{{1, 8}, {9, 8}, {9, 9}, {1, 9}}});
}

TEST(PolygonValidate, HolesMustBeDisjoint) {
  const Ring a = {{1, 1}, {5, 1}, {5, 5}, {1, 5}};
  expect_bad_ring(kSquare10, {"part \"frame\": holes 0 and 1 overlap or touch"},
                  {a, {{4, 4}, {8, 4}, {8, 8}, {4, 8}}});
  // Touching at a corner: the material between them would be pinched to a point.
  expect_bad_ring(kSquare10, {"holes 0 and 1 overlap or touch"},
                  {a, {{5, 5}, {8, 5}, {8, 8}, {5, 8}}});
  // Nested holes.
  expect_bad_ring(kSquare10, {"part \"frame\": hole 1 lies inside hole 0"},
                  {a, {{2, 2}, {3, 2}, {3, 3}}});
  // A hole is a ring too.
  expect_bad_ring(kSquare10, {"part \"frame\": hole 0 self-intersects"},
                  {{{1, 1}, {3, 3}, {3, 1}, {1, 3}}});
  // Apart: fine.
  Assembly ok = assembly_2d({polygon_part("ok", kSquare10, {a, {{6, 6}, {8, 6}, {8, 8}}})});
  EXPECT_NO_THROW(normalize_assembly(ok));
}

TEST(PolygonValidate, RegionsOfOnePartMayTouchOrOverlap) {
  Part p;
  p.name = "union";
  p.regions.push_back({{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {}});
  p.regions.push_back({{{2, 0}, {4, 0}, {4, 2}, {2, 2}}, {}});  // shares an edge
  p.regions.push_back({{{1, 1}, {3, 1}, {3, 3}, {1, 3}}, {}});  // overlaps both
  p.regions.push_back({{{4, 2}, {5, 3}, {4, 3}}, {}});          // touches at a corner
  Assembly a = assembly_2d({p});
  EXPECT_NO_THROW(normalize_assembly(a));
  EXPECT_EQ(a.parts[0].regions.size(), 4u);
  // An error in one region says which.
  p.regions.push_back({{{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {}});
  expect_bad(assembly_2d({p}), {"part \"union\": region 4: outer ring self-intersects"});
}

TEST(PolygonValidate, NonFiniteCoordinates) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_bad_ring({{0, 0}, {1, 0}, {nan, 1}},
                  {"part \"frame\": outer ring vertex 2 is not finite"});
  expect_bad_ring(kSquare10, {"part \"frame\": hole 0 vertex 1 is not finite"},
                  {{{1, 1}, {std::numeric_limits<double>::infinity(), 1}, {1, 2}}});
}

TEST(PolygonValidate, AssemblyLevelRules) {
  const Part ok = polygon_part("a", {{0, 0}, {1, 0}, {0, 1}});
  expect_bad(assembly_2d({ok, ok}), {"part \"a\" (index 1)", "already used by part 0"});
  Part unnamed = ok;
  unnamed.name = "";
  expect_bad(assembly_2d({ok, unnamed}), {"part 1 has no name"});
  expect_bad(assembly_2d({}), {"no parts"});
  Assembly t = assembly_2d({ok});
  t.tolerance = -1;
  expect_bad(t, {"tolerance"});
  t.tolerance = std::numeric_limits<double>::quiet_NaN();
  expect_bad(t, {"tolerance"});
  Assembly d = assembly_2d({ok});
  d.dimension = 4;
  expect_bad(d, {"dimension"});
  Part mixed = ok;
  mixed.boxes3.push_back({{0, 0, 0}, {1, 1, 1}});
  expect_bad(assembly_2d({mixed}), {"part \"a\": has 3D geometry in a 2D assembly"});
  Part empty;
  empty.name = "e";
  expect_bad(assembly_2d({empty}), {"part \"e\": has no geometry"});
}

TEST(PolygonValidate, RejectedAssemblyIsLeftUnchanged) {
  const Ring cw = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  Assembly a = assembly_2d({polygon_part("first", cw), polygon_part("bad", {{0, 0}, {1, 1}})});
  EXPECT_THROW(normalize_assembly(a), BadInputError);
  EXPECT_TRUE(same_ring(a.parts[0].regions[0].outer, cw));
}

Assembly assembly_3d(Part p) {
  Assembly a;
  a.dimension = 3;
  a.parts.push_back(std::move(p));
  return a;
}

Part tetrahedron_mesh(const std::string& name) {
  Part p;
  p.name = name;
  p.kind = GeometryKind::kMesh;
  p.mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  p.mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  return p;
}

TEST(PolygonValidate, ThreeDimensionalChecks) {
  Assembly ok = assembly_3d(tetrahedron_mesh("tet"));
  EXPECT_NO_THROW(normalize_assembly(ok));

  Part bad_index = tetrahedron_mesh("tet");
  bad_index.mesh.triangles[2][1] = 4;
  expect_bad(assembly_3d(bad_index), {"part \"tet\": triangle 2 refers to vertex 4"});
  Part few = tetrahedron_mesh("tet");
  few.mesh.triangles.pop_back();
  expect_bad(assembly_3d(few), {"part \"tet\": mesh has 3 triangles"});
  Part few_vertices = tetrahedron_mesh("tet");
  few_vertices.mesh.vertices.pop_back();
  few_vertices.mesh.triangles = {{0, 1, 2}, {0, 2, 1}, {0, 1, 2}, {0, 2, 1}};
  expect_bad(assembly_3d(few_vertices), {"part \"tet\": mesh has 3 vertices"});

  Part boxes;
  boxes.name = "bricks";
  boxes.kind = GeometryKind::kBoxes;
  boxes.boxes3 = {{{0, 0, 0}, {1, 1, 1}}, {{0, 0, 2}, {1, 1, 2}}};
  expect_bad(assembly_3d(boxes),
             {"part \"bricks\": box 1: zmin must be less than zmax (got 2 and 2)"});
  boxes.boxes3[1].max.z = 3;
  Assembly boxes_ok = assembly_3d(boxes);
  EXPECT_NO_THROW(normalize_assembly(boxes_ok));

  Part pieces;
  pieces.name = "hull";
  pieces.kind = GeometryKind::kConvexPieces;
  pieces.convex_pieces = {{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
                          {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 2, 0}}}};
  expect_bad(assembly_3d(pieces), {"part \"hull\": convex piece 1 is flat"});
  pieces.convex_pieces[1].vertices.push_back({0.5, 0.5, 1e-300});
  Assembly pieces_ok = assembly_3d(pieces);
  EXPECT_NO_THROW(normalize_assembly(pieces_ok));
  pieces.convex_pieces[0].vertices.resize(3);
  expect_bad(assembly_3d(pieces), {"part \"hull\": convex piece 0 has 3 vertices"});

  Part flat2d = polygon_part("flat", {{0, 0}, {1, 0}, {0, 1}});
  expect_bad(assembly_3d(flat2d), {"part \"flat\": has 2D geometry in a 3D assembly"});
}

}  // namespace
}  // namespace tsep
