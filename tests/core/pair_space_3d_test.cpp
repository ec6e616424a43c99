#include "cspace/pair_space_3d.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <set>
#include <string>

#include "geometry/convex_pieces_3d.hpp"
#include "geometry_test_shapes_3d.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {
namespace {

using test::box;
using test::box_part;
using test::dot3;
using test::pair_of;
using test::pieces_part;

const ConvexPiece3 kTetra{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

QPoint3 qp(long x, long y, long z) { return {Q(x), Q(y), Q(z)}; }
QPoint3 cross(const QPoint3& a, const QPoint3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
QPoint3 sub(const QPoint3& a, const QPoint3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
using Key = std::array<Q, 3>;
Key key(const QPoint3& p) { return {p.x, p.y, p.z}; }

// Independent facet normals of conv(points) by brute force: every plane through three
// non-collinear points with all points on one side, normal made primitive and outward.
std::set<Key> brute_force_facets(const std::vector<QPoint3>& pts) {
  std::set<Key> out;
  const std::size_t n = pts.size();
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c) {
        QPoint3 nrm = cross(sub(pts[b], pts[a]), sub(pts[c], pts[a]));
        if (sgn(nrm.x) == 0 && sgn(nrm.y) == 0 && sgn(nrm.z) == 0) continue;
        const Q off = dot3(nrm, pts[a]);
        int above = 0, below = 0;
        for (const QPoint3& p : pts) {
          const int s = cmp(dot3(nrm, p), off);
          above += s > 0;
          below += s < 0;
        }
        if (above > 0 && below > 0) continue;
        if (above > 0) nrm = {-nrm.x, -nrm.y, -nrm.z};
        const QVector v = primitive_integer_vector({nrm.x, nrm.y, nrm.z});
        out.insert({v[0], v[1], v[2]});
      }
  return out;
}

TEST(ConvexPieces3, BoxHasSixFacetsAndEightVertices) {
  const auto pieces = convex_pieces_3d(box_part({box(0, 0, 0, 1, 2, 3)}));
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].vertices.size(), 8u);
  ASSERT_EQ(pieces[0].normals.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    const QPoint3& n = pieces[0].normals[k];
    EXPECT_EQ(abs(n.x) + abs(n.y) + abs(n.z), 1);  // a unit axis vector
    // Upper faces at 1, 2, 3; lower faces at 0.
    const Q expected = sgn(n.x + n.y + n.z) > 0 ? Q(n.x + 2 * n.y + 3 * n.z) : Q(0);
    EXPECT_EQ(pieces[0].offsets[k], expected);
  }
}

TEST(ConvexPieces3, HullDropsInteriorAndCoplanarPoints) {
  // The cube's corners plus its centre, face centres and edge midpoints: still 8 vertices.
  ConvexPiece3 piece;
  for (int x = 0; x <= 2; ++x)
    for (int y = 0; y <= 2; ++y)
      for (int z = 0; z <= 2; ++z) piece.vertices.push_back({double(x), double(y), double(z)});
  const auto pieces = convex_pieces_3d(pieces_part({piece}));
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].vertices.size(), 8u);
  EXPECT_EQ(pieces[0].normals.size(), 6u);
}

TEST(ConvexPieces3, TwoBoxesGiveTwoPieces) {
  const auto pieces = convex_pieces_3d(box_part({box(0, 0, 0, 1, 1, 1), box(1, 0, 0, 3, 1, 1)}));
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[1].vertices.size(), 8u);
  EXPECT_EQ(pieces[1].normals.size(), 6u);
}

TEST(ConvexPieces3, FlatPiecesAreBadInputNamingThePart) {
  try {
    convex_pieces_3d(box_part({box(0, 0, 0, 1, 1, 1), box(0, 0, 0, 1, 1, 0)}, "lid"));
    FAIL() << "flat box accepted";
  } catch (const BadInputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"lid\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("box 1"), std::string::npos) << e.what();
  }
  const ConvexPiece3 square{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0}}};
  try {
    convex_pieces_3d(pieces_part({kTetra, kTetra, square}, "plate"));
    FAIL() << "coplanar piece accepted";
  } catch (const BadInputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"plate\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("convex piece 2"), std::string::npos) << e.what();
  }
  const ConvexPiece3 collinear{{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}};
  EXPECT_THROW(convex_pieces_3d(pieces_part({collinear})), BadInputError);
}

// The prism over a counterclockwise polygon (z in [0, h]) as a closed outward mesh: bottom
// vertices 0..n-1, top n..2n-1, caps fanned from vertex `fan` (it must see the whole polygon).
Part prism_mesh(const std::vector<std::pair<double, double>>& poly, double h, int fan = 0,
                std::string name = "m") {
  Part p;
  p.name = std::move(name);
  p.kind = GeometryKind::kMesh;
  const int n = static_cast<int>(poly.size());
  for (double z : {0.0, h})
    for (const auto& [x, y] : poly) p.mesh.vertices.push_back({x, y, z});
  for (int k = 1; k + 1 < n; ++k) {
    const int a = fan, b = (fan + k) % n, c = (fan + k + 1) % n;
    p.mesh.triangles.push_back({a, c, b});              // bottom, normal -z
    p.mesh.triangles.push_back({a + n, b + n, c + n});  // top, normal +z
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    p.mesh.triangles.push_back({i, j, j + n});
    p.mesh.triangles.push_back({i, j + n, i + n});
  }
  return p;
}

Part cube_mesh(std::string name = "m") {
  return prism_mesh({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 1, 0, std::move(name));
}
// The L: [0,2]x[0,2] minus the notch (1,2]x(1,2], times [0,1]; volume 3. Fanned from the
// reflex vertex (1,1), index 3.
Part l_mesh(std::string name = "m") {
  return prism_mesh({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 1, 3, std::move(name));
}

bool in_piece(const ConvexPolyhedron3& p, const QPoint3& x) {
  for (std::size_t k = 0; k < p.normals.size(); ++k)
    if (cmp(dot3(p.normals[k], x), p.offsets[k]) > 0) return false;
  return true;
}
bool in_some_piece(const std::vector<ConvexPolyhedron3>& ps, const QPoint3& x) {
  return std::any_of(ps.begin(), ps.end(), [&](const auto& p) { return in_piece(p, x); });
}

TEST(ConvexPieces3, TetrahedronMeshIsOnePiece) {
  Part p;
  p.name = "m";
  p.kind = GeometryKind::kMesh;
  p.mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  p.mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const auto pieces = convex_pieces_3d(p);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].vertices.size(), 4u);
  EXPECT_EQ(pieces[0].normals.size(), 4u);
  EXPECT_EQ(volume_3d(pieces[0]), Q(1, 6));
}

TEST(ConvexPieces3, CubeMeshEqualsTheBox) {
  const Part m = cube_mesh();
  ASSERT_EQ(m.mesh.triangles.size(), 12u);
  const auto pieces = convex_pieces_3d(m);
  const auto boxes = convex_pieces_3d(box_part({box(0, 0, 0, 1, 1, 1)}));
  ASSERT_EQ(pieces.size(), 1u);
  ASSERT_EQ(pieces[0].vertices.size(), 8u);
  for (std::size_t k = 0; k < 8; ++k)
    EXPECT_EQ(key(pieces[0].vertices[k]), key(boxes[0].vertices[k]));
  ASSERT_EQ(pieces[0].normals.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(key(pieces[0].normals[k]), key(boxes[0].normals[k]));
    EXPECT_EQ(pieces[0].offsets[k], boxes[0].offsets[k]);
  }
  EXPECT_EQ(volume_3d(pieces[0]), 1);
}

TEST(ConvexPieces3, LShapedMeshIsDecomposedExactly) {
  const auto pieces = convex_pieces_3d(l_mesh());
  ASSERT_GE(pieces.size(), 2u);  // non-convex: more than one piece
  Q total = 0;
  for (const ConvexPolyhedron3& p : pieces) {
    total += volume_3d(p);
    EXPECT_GT(volume_3d(p), 0);
    for (const QPoint3& v : p.vertices) {  // inside the bounding box, not inside the notch
      EXPECT_TRUE(v.x >= 0 && v.x <= 2 && v.y >= 0 && v.y <= 2 && v.z >= 0 && v.z <= 1);
      EXPECT_FALSE(v.x > 1 && v.y > 1);
      EXPECT_TRUE(in_piece(p, v));  // each piece is the hull of its vertices: convex
    }
  }
  EXPECT_EQ(total, 3);
  const Q h(1, 2), e(1, 1000);
  for (const QPoint3& x : {QPoint3{h, h, h}, QPoint3{Q(3, 2), h, h}, QPoint3{h, Q(3, 2), h},
                           QPoint3{Q(19, 10), Q(99, 100), e}, QPoint3{Q(1), Q(1), h},
                           QPoint3{e, Q(1999, 1000), Q(999, 1000)}})
    EXPECT_TRUE(in_some_piece(pieces, x)) << to_string(x.x) << " " << to_string(x.y);
  for (const QPoint3& x : {QPoint3{Q(3, 2), Q(3, 2), h}, QPoint3{1 + e, 1 + e, h},
                           QPoint3{Q(2), Q(2), Q(0)}, QPoint3{h, h, 1 + e}, QPoint3{-e, h, h}})
    EXPECT_FALSE(in_some_piece(pieces, x)) << to_string(x.x) << " " << to_string(x.y);
}

void expect_bad_mesh(const Part& p, const std::string& text) {
  try {
    convex_pieces_3d(p);
    ADD_FAILURE() << "accepted, expected: " << text;
  } catch (const BadInputError& e) {
    EXPECT_NE(std::string(e.what()).find("part \"" + p.name + "\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

// The triangle with directed edge (a, b), rotated so that it starts with a.
std::size_t triangle_with(const Mesh3& m, int a, int b) {
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    for (int e = 0; e < 3; ++e) {
      if (m.triangles[t][e] == a && m.triangles[t][(e + 1) % 3] == b) return t;
    }
  }
  throw InternalError("test: no triangle with that edge");
}
std::array<int, 3> rotated_to(const std::array<int, 3>& t, int a) {
  int e = 0;
  while (t[e] != a) ++e;
  return {t[e], t[(e + 1) % 3], t[(e + 2) % 3]};
}

// A sliver, as tessellations leave them where a face meets an edge: the midpoint m of edge (a, b)
// splits the triangle on one side, and the zero-area (b, m, a) closes the mesh again.
// Returns m; `mid` >= 0: that vertex is the midpoint (the same one on both sides of an edge).
int insert_sliver(Mesh3& m, int a, int b, int mid = -1) {
  if (mid < 0) {
    const Vec3 &p = m.vertices[a], &q = m.vertices[b];
    m.vertices.push_back({(p.x + q.x) / 2, (p.y + q.y) / 2, (p.z + q.z) / 2});
    mid = static_cast<int>(m.vertices.size()) - 1;
  }
  const std::size_t t = triangle_with(m, a, b);
  const int x = rotated_to(m.triangles[t], a)[2];
  m.triangles[t] = {a, mid, x};
  m.triangles.push_back({mid, b, x});
  m.triangles.push_back({b, mid, a});
  return mid;
}

// A vertex under two indices, as at a pole or apex of a tessellated B-rep: the triangle (a, v, x)
// takes a copy a' of a, and the zero-area (a, v, a') and (a, a', x) close the mesh again.
void split_vertex(Mesh3& m, int a, int v) {
  m.vertices.push_back(m.vertices[a]);
  const int copy = static_cast<int>(m.vertices.size()) - 1;
  const std::size_t t = triangle_with(m, a, v);
  const int x = rotated_to(m.triangles[t], a)[2];
  m.triangles[t] = {copy, v, x};
  m.triangles.push_back({a, v, copy});
  m.triangles.push_back({a, copy, x});
}

Q total_volume(const std::vector<ConvexPolyhedron3>& pieces) {
  Q total = 0;
  for (const ConvexPolyhedron3& p : pieces) total += volume_3d(p);
  return total;
}

// Zero-area triangles of a closed mesh are removed exactly (docs/step.md): C_Elec_3x5.4.step and
// brl-cad_test.brep were refused for them at every deflection.
TEST(ConvexPieces3, ZeroAreaTrianglesOfAClosedMeshAreRemoved) {
  for (const bool l_shape : {false, true}) {
    Part p = l_shape ? l_mesh("lid") : cube_mesh("lid");
    const Q volume = l_shape ? Q(3) : Q(1);
    const Mesh3 clean = p.mesh;
    insert_sliver(p.mesh, p.mesh.triangles[0][0], p.mesh.triangles[0][1]);
    split_vertex(p.mesh, p.mesh.triangles[5][0], p.mesh.triangles[5][1]);
    insert_sliver(p.mesh, p.mesh.triangles[8][1], p.mesh.triangles[8][2]);
    ASSERT_EQ(p.mesh.triangles.size(), clean.triangles.size() + 6);
    EXPECT_NO_THROW(validate_part_3d(p));
    const std::vector<ConvexPolyhedron3> pieces = convex_pieces_3d(p);
    EXPECT_EQ(total_volume(pieces), volume);
    // The same set: the pieces of the clean mesh, point for point at the corners and midpoints.
    Part q = p;
    q.mesh = clean;
    const std::vector<ConvexPolyhedron3> reference = convex_pieces_3d(q);
    for (const ConvexPolyhedron3& r : reference) {
      for (const QPoint3& v : r.vertices) EXPECT_TRUE(in_some_piece(pieces, v));
    }
    for (const ConvexPolyhedron3& r : pieces) {
      for (const QPoint3& v : r.vertices) EXPECT_TRUE(in_some_piece(reference, v));
    }
    // Slivers on both sides of one edge, with one midpoint: the split of the first across the
    // second leaves two triangles that repeat it.
    Part twice = l_shape ? l_mesh("lid") : cube_mesh("lid");
    const int a = twice.mesh.triangles[2][0], b = twice.mesh.triangles[2][1];
    insert_sliver(twice.mesh, b, a, insert_sliver(twice.mesh, a, b));
    EXPECT_EQ(total_volume(convex_pieces_3d(twice)), volume);
  }
  // Messages about a repaired mesh say that its numbering is the repaired one.
  Part crossing = cube_mesh("lid");
  insert_sliver(crossing.mesh, crossing.mesh.triangles[0][0], crossing.mesh.triangles[0][1]);
  crossing.mesh.vertices[6] = {1, 1, -0.5};
  expect_bad_mesh(crossing,
                  "part \"lid\" (its zero-area triangles removed): the mesh intersects itself");
  // A needle (brl-cad_test.brep's solid 2 snapped flat): every triangle has zero area, and the
  // message says so rather than naming one of them.
  Part sheet = cube_mesh("sheet");
  for (Vec3& v : sheet.mesh.vertices) v = {v.x + 2 * v.y + 4 * v.z, 0, 0};
  expect_bad_mesh(sheet, "the mesh has zero volume (every triangle has zero area)");
}

TEST(ConvexPieces3, BadMeshesAreBadInputNamingThePart) {
  Part p = cube_mesh("lid");
  p.mesh.triangles[4][2] = 99;
  expect_bad_mesh(p, "mesh triangle 4 has vertex index 99 out of range (the mesh has 8 vertices)");
  p = cube_mesh("lid");
  p.mesh.triangles[5][2] = -1;
  expect_bad_mesh(p, "vertex index -1 out of range");
  p = cube_mesh("lid");
  p.mesh.triangles[3] = {1, 2, 1};
  expect_bad_mesh(p, "mesh triangle 3 is degenerate (zero area)");
  p = cube_mesh("lid");
  p.mesh.vertices.push_back({0.5, 0, 0});  // on the edge (0, 1): collinear with it
  p.mesh.triangles[0] = {0, 8, 1};
  expect_bad_mesh(p, "mesh triangle 0 is degenerate (zero area)");
  p = cube_mesh("lid");
  p.mesh.triangles.pop_back();  // {3, 4, 7} of the last side quad
  expect_bad_mesh(p, "the mesh is not closed: edge (");
  expect_bad_mesh(p, "is not shared by exactly two triangles (it is in 1)");
  p = cube_mesh("lid");
  std::swap(p.mesh.triangles[6][1], p.mesh.triangles[6][2]);
  expect_bad_mesh(p, "the mesh is not consistently oriented: edge (");
  p = cube_mesh("lid");
  for (auto& t : p.mesh.triangles) std::swap(t[1], t[2]);
  expect_bad_mesh(p, "inward-facing normals (negative volume)");
  p = cube_mesh("lid");
  p.mesh.vertices[2].z = std::nan("");
  expect_bad_mesh(p, "mesh vertex 2 has a coordinate that is not finite");
  p.mesh.vertices[2].z = std::numeric_limits<double>::infinity();
  expect_bad_mesh(p, "mesh vertex 2 has a coordinate that is not finite");
  // One closed, outward surface that passes through itself: the top corner (1, 1, 1) pushed
  // down through the bottom face.
  p = cube_mesh("lid");
  p.mesh.vertices[6] = {1, 1, -0.5};
  expect_bad_mesh(p, "the mesh intersects itself (triangles ");
  // The message names a pair that meets: one of the two has the moved corner.
  try {
    convex_pieces_3d(p);
  } catch (const BadInputError& e) {
    int first = -1, second = -1;
    const std::string m = e.what();
    ASSERT_EQ(std::sscanf(m.c_str() + m.find("(triangles "), "(triangles %d and %d meet)", &first,
                          &second),
              2)
        << m;
    ASSERT_LT(first, second);
    ASSERT_LT(second, static_cast<int>(p.mesh.triangles.size()));
    const auto has6 = [&](int t) {
      const auto& tri = p.mesh.triangles[static_cast<std::size_t>(t)];
      return tri[0] == 6 || tri[1] == 6 || tri[2] == 6;
    };
    EXPECT_TRUE(has6(first) || has6(second)) << m;
  }
  p.mesh.triangles.clear();
  expect_bad_mesh(p, "the mesh has no triangles");
}

// Two cubes of one mesh meeting only at a corner, one vertex index for both: a non-manifold
// vertex, as BRepMesh leaves where two faces of a B-rep pinch (the AnalysisSitus joystick's lid,
// KiCad's battery holder). Its fans are tested as touching there only, and the part is their
// union; a real crossing elsewhere is still found.
TEST(ConvexPieces3, PinchedVertexOfTwoFansIsFine) {
  Part p = cube_mesh("pinch");
  const Part q = cube_mesh();
  auto index_of = [](const Mesh3& m, const Vec3& v) {
    for (std::size_t k = 0; k < m.vertices.size(); ++k) {
      if (m.vertices[k].x == v.x && m.vertices[k].y == v.y && m.vertices[k].z == v.z)
        return static_cast<int>(k);
    }
    throw InternalError("test: no such vertex");
  };
  const int pinch = index_of(p.mesh, {1, 1, 1});
  const int origin = index_of(q.mesh, {0, 0, 0});
  std::vector<int> map(q.mesh.vertices.size());
  for (std::size_t k = 0; k < q.mesh.vertices.size(); ++k) {
    if (static_cast<int>(k) == origin) {
      map[k] = pinch;
      continue;
    }
    const Vec3& v = q.mesh.vertices[k];
    p.mesh.vertices.push_back({v.x + 1, v.y + 1, v.z + 1});
    map[k] = static_cast<int>(p.mesh.vertices.size()) - 1;
  }
  for (const auto& t : q.mesh.triangles)
    p.mesh.triangles.push_back({map[t[0]], map[t[1]], map[t[2]]});
  EXPECT_NO_THROW(validate_part_3d(p));
  const auto pieces = convex_pieces_3d(p);
  EXPECT_EQ(total_volume(pieces), Q(2));
  EXPECT_TRUE(in_some_piece(pieces, {Q(1, 2), Q(1, 2), Q(1, 2)}));
  EXPECT_TRUE(in_some_piece(pieces, {Q(3, 2), Q(3, 2), Q(3, 2)}));
  EXPECT_FALSE(in_some_piece(pieces, {Q(3, 2), Q(1, 2), Q(1, 2)}));
  // The second cube's corner (2, 2, 2) pulled to (0.5, 0.5, 0.5), into the first: its faces
  // cross the first cube's beyond the pinch.
  Part crossing = p;
  crossing.mesh.vertices[static_cast<std::size_t>(index_of(p.mesh, {2, 2, 2}))] = {0.5, 0.5, 0.5};
  expect_bad_mesh(crossing, "the mesh intersects itself (triangles ");
}

TEST(ConvexPieces3, OverlappingSolidsInOneMeshAreTheirUnion) {
  // Two closed outward cubes in one mesh (a rigid union, as of boxes or pieces, or the solids of
  // a rigid sub-assembly), overlapping: each is checked and decomposed on its own, and the part
  // is their union. Defects are still found in each, named by the solid.
  Part p = cube_mesh("pair");
  const Part q = cube_mesh();
  for (const Vec3& v : q.mesh.vertices) p.mesh.vertices.push_back({v.x + 0.5, v.y + 0.5, v.z});
  for (const auto& t : q.mesh.triangles) p.mesh.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  const auto pieces = convex_pieces_3d(p);
  ASSERT_EQ(pieces.size(), 2u);
  for (const ConvexPolyhedron3& piece : pieces) EXPECT_EQ(volume_3d(piece), Q(1));
  EXPECT_TRUE(in_some_piece(pieces, {Q(1, 4), Q(1, 4), Q(1, 2)}));   // only in the first cube
  EXPECT_TRUE(in_some_piece(pieces, {Q(5, 4), Q(5, 4), Q(1, 2)}));   // only in the second
  EXPECT_FALSE(in_some_piece(pieces, {Q(5, 4), Q(1, 4), Q(1, 2)}));  // in neither
  p.mesh.vertices[8 + 6] = {1.5, 1.5, -0.5};  // the second passes through itself
  expect_bad_mesh(p, "(solid 2): the mesh intersects itself");
}

TEST(ConvexPieces3, DisjointCubesInOneMeshArePieces) {
  // Two components, so not convex: the decomposition keeps them apart.
  Part p = cube_mesh();
  const Part q = cube_mesh();
  for (const Vec3& v : q.mesh.vertices) p.mesh.vertices.push_back({v.x + 3, v.y, v.z});
  for (const auto& t : q.mesh.triangles) p.mesh.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  const auto pieces = convex_pieces_3d(p);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(volume_3d(pieces[0]) + volume_3d(pieces[1]), 2);
}

TEST(PairSpace3, TwoUnitCubesGiveTheBoxMinusOneToOne) {
  // Part i at [0,1]^3, part j at [0,1]^3 as well: CO = [0,1]^3 (+) -[0,1]^3 = [-1,1]^3.
  const PairSpace3 ps =
      pair_of(box_part({box(0, 0, 0, 1, 1, 1)}), box_part({box(0, 0, 0, 1, 1, 1)}));
  ASSERT_EQ(ps.obstacle.size(), 1u);
  const ObstaclePiece3& piece = ps.obstacle[0];
  ASSERT_EQ(piece.vertices.size(), 8u);
  for (const QPoint3& v : piece.vertices) {
    EXPECT_EQ(abs(v.x), 1);
    EXPECT_EQ(abs(v.y), 1);
    EXPECT_EQ(abs(v.z), 1);
  }
  ASSERT_EQ(piece.normals.size(), 6u);
  std::set<Key> normals;
  for (std::size_t k = 0; k < 6; ++k) {
    normals.insert(key(piece.normals[k]));
    EXPECT_EQ(piece.offsets[k], 1);
  }
  EXPECT_EQ(normals.size(), 6u);
  EXPECT_TRUE(normals.count(key(qp(0, 0, -1))));
  EXPECT_TRUE(normals.count(key(qp(1, 0, 0))));
  // Same placement: overlapping by the half-width 1.
  EXPECT_TRUE(ps.overlapping);
  EXPECT_DOUBLE_EQ(ps.overlap_depth, 1.0);
}

TEST(PairSpace3, CubeAndTetrahedronMatchBruteForceHull) {
  const Part cube = box_part({box(2, 0, 0, 3, 1, 1)});
  const Part tetra = pieces_part({kTetra});
  const PairSpace3 ps = pair_of(tetra, cube);  // tetra moves, cube is the frame
  ASSERT_EQ(ps.obstacle.size(), 1u);
  const ObstaclePiece3& piece = ps.obstacle[0];
  std::vector<QPoint3> diffs;
  const auto cube_pieces = convex_pieces_3d(cube), tetra_pieces = convex_pieces_3d(tetra);
  for (const QPoint3& a : cube_pieces[0].vertices)
    for (const QPoint3& b : tetra_pieces[0].vertices) diffs.push_back(sub(a, b));
  ASSERT_EQ(diffs.size(), 32u);
  // Every vertex difference satisfies every facet, and each facet is tight at >= 3 of them.
  for (std::size_t k = 0; k < piece.normals.size(); ++k) {
    int tight = 0;
    for (const QPoint3& d : diffs) {
      const int s = cmp(dot3(piece.normals[k], d), piece.offsets[k]);
      EXPECT_LE(s, 0);
      tight += s == 0;
    }
    EXPECT_GE(tight, 3);
  }
  std::set<Key> normals;
  for (const QPoint3& n : piece.normals) normals.insert(key(n));
  EXPECT_EQ(normals.size(), piece.normals.size());  // each facet once
  EXPECT_EQ(normals, brute_force_facets(diffs));
  // More than the cube's 6 facets and the slanted one: edge-edge facets appear too.
  EXPECT_EQ(piece.normals.size(), brute_force_facets(diffs).size());
  // 6 cube + (-1,-1,-1) + (-1,-1,0), (-1,0,-1), (0,-1,-1) (checked by hand with a separate
  // script as well).
  EXPECT_EQ(piece.normals.size(), 10u);
  // Vertices: the extreme differences, each tight on >= 3 facets, all among the differences.
  for (const QPoint3& v : piece.vertices) {
    EXPECT_NE(std::find_if(diffs.begin(), diffs.end(),
                           [&](const QPoint3& d) { return key(d) == key(v); }),
              diffs.end());
  }
  EXPECT_FALSE(ps.overlapping);  // disjoint parts (the cube starts at x = 2)
  EXPECT_EQ(ps.overlap_depth, 0.0);
}

TEST(PairSpace3, PiecesOfBothPartsMultiply) {
  const PairSpace3 ps = pair_of(box_part({box(0, 0, 0, 1, 1, 1), box(1, 0, 0, 2, 1, 1)}),
                                box_part({box(5, 0, 0, 6, 1, 1)}));
  EXPECT_EQ(ps.pieces_i, 2);
  EXPECT_EQ(ps.pieces_j, 1);
  EXPECT_EQ(ps.obstacle.size(), 2u);
  EXPECT_FALSE(ps.overlapping);
}

TEST(PairSpace3, LMeshAgainstABox) {
  const Part l = l_mesh("l");
  const Part b = box_part({box(3, 0, 0, 4, 1, 1)}, "b");
  const std::size_t n = convex_pieces_3d(l).size();
  const PairSpace3 ps = pair_of(l, b);
  EXPECT_EQ(ps.pieces_i, static_cast<int>(n));
  EXPECT_EQ(ps.pieces_j, 1);
  EXPECT_EQ(ps.obstacle.size(), n);
  EXPECT_FALSE(ps.overlapping);
  // Moving the L by +1.5 in x puts its arm x in [1.5, 3.5] into the box [3, 4]: overlap.
  EXPECT_FALSE(segment_avoids_obstacle_3d(ps.obstacle, qp(0, 0, 0), qp(2, 0, 0)));
  // Moving it up by 2 first clears the box (heights [0, 1]).
  EXPECT_TRUE(segment_avoids_obstacle_3d(ps.obstacle, qp(0, 0, 0), qp(0, 0, 2)));
  // A box part moving against the L.
  const PairSpace3 rev = pair_of(box_part({box(1.25, 1.25, 0, 1.75, 1.75, 1)}), l);
  EXPECT_FALSE(rev.overlapping);  // a box inside the notch does not overlap the L
}

TEST(PairSpace3, OverlapDepth) {
  // [0,4]^3 against [3,5] x [1,3] x [1,3]: CO = [3,5]x[1,3]x[1,3] (+) [-4,0]^3 =
  // [-1,5] x [-3,3] x [-3,3]; the origin is 1 from the x = -1 face.
  const PairSpace3 ps =
      pair_of(box_part({box(0, 0, 0, 4, 4, 4)}), box_part({box(3, 1, 1, 5, 3, 3)}));
  EXPECT_TRUE(ps.overlapping);
  EXPECT_DOUBLE_EQ(ps.overlap_depth, 1.0);
  // A tetrahedron with a small box at its corner: the slanted and edge-edge facets count with
  // the lengths of their normals.
  const PairSpace3 pt = pair_of(pieces_part({kTetra}), box_part({box(0, 0, 0, 0.5, 0.5, 0.5)}));
  // CO = [0,.5]^3 (+) -T: x,y,z <= 0.5 (depth 0.5), x,y,z >= -1, x+y+z >= -1 (1/sqrt 3) and
  // edge-edge facets such as x+y <= 1 (1/sqrt 2): the depth is 0.5.
  EXPECT_TRUE(pt.overlapping);
  double expected = 1e300;
  for (std::size_t k = 0; k < pt.obstacle[0].normals.size(); ++k) {
    const QPoint3& n = pt.obstacle[0].normals[k];
    expected =
        std::min(expected, to_double(pt.obstacle[0].offsets[k]) / std::sqrt(to_double(dot3(n, n))));
  }
  EXPECT_DOUBLE_EQ(pt.overlap_depth, expected);
  EXPECT_DOUBLE_EQ(pt.overlap_depth, 0.5);
}

TEST(PairSpace3, TouchingIsNotOverlapping) {
  // Face contact, edge contact, vertex contact.
  for (const Box3& b : {box(1, 0, 0, 2, 1, 1), box(1, 1, 0, 2, 2, 1), box(1, 1, 1, 2, 2, 2)}) {
    const PairSpace3 ps = pair_of(box_part({box(0, 0, 0, 1, 1, 1)}), box_part({b}));
    EXPECT_FALSE(ps.overlapping);
    EXPECT_EQ(ps.overlap_depth, 0.0);
  }
  // The tetrahedron against its mirror image across x + y + z = 1: they share that face.
  const PairSpace3 ps =
      pair_of(pieces_part({kTetra}),
              pieces_part({ConvexPiece3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}}}}));
  EXPECT_FALSE(ps.overlapping);
}

// Independent segment test for boxes: the open Minkowski box (lo, hi) meets the segment
// s + t d, t in [0,1], iff the open t-intervals of the three axes and [0,1] intersect.
bool segment_hits_open_box(const QPoint3& lo, const QPoint3& hi, const QPoint3& s,
                           const QPoint3& e) {
  Q t_lo = 0, t_hi = 1;  // running intersection; open on a side once an axis bounds it
  bool open_lo = false, open_hi = false;
  const Q ls[3] = {lo.x, lo.y, lo.z}, hs[3] = {hi.x, hi.y, hi.z};
  const Q ss[3] = {s.x, s.y, s.z}, es[3] = {e.x, e.y, e.z};
  for (int a = 0; a < 3; ++a) {
    const Q d = es[a] - ss[a];
    if (sgn(d) == 0) {
      if (!(ls[a] < ss[a] && ss[a] < hs[a])) return false;
      continue;
    }
    Q t0 = (ls[a] - ss[a]) / d, t1 = (hs[a] - ss[a]) / d;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 >= t_lo) t_lo = t0, open_lo = true;
    if (t1 <= t_hi) t_hi = t1, open_hi = true;
  }
  return (open_lo || open_hi) ? t_lo < t_hi : t_lo <= t_hi;
}

TEST(PairSpace3, SegmentAvoidsObstacleMatchesBoxCheck) {
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> coord(-3, 3), size(1, 3), pt(-5, 5);
  int hits = 0, misses = 0, touches = 0;
  for (int round = 0; round < 40; ++round) {
    std::vector<Box3> bi, bj;
    for (int n = 1 + round % 2; n > 0; --n) {
      const int x = coord(rng), y = coord(rng), z = coord(rng);
      bi.push_back(box(x, y, z, x + size(rng), y + size(rng), z + size(rng)));
    }
    const int x = coord(rng), y = coord(rng), z = coord(rng);
    bj.push_back(box(x, y, z, x + size(rng), y + size(rng), z + size(rng)));
    const PairSpace3 ps = pair_of(box_part(bi), box_part(bj));
    ASSERT_EQ(ps.obstacle.size(), bi.size());
    for (int seg = 0; seg < 10; ++seg) {
      const QPoint3 s = qp(pt(rng), pt(rng), pt(rng));
      // Every third segment is degenerate in some axis (lies in an axis plane): many of those
      // slide along faces or edges of the Minkowski boxes.
      QPoint3 e = qp(pt(rng), pt(rng), pt(rng));
      if (seg % 3 == 0) e.x = s.x;
      if (seg % 6 == 0) e.y = s.y;
      bool hit = false, closed_hit = false;
      for (std::size_t b = 0; b < bi.size(); ++b) {
        // CO piece of box B (moving) and A (frame): [A.min - B.max, A.max - B.min].
        const Box3& A = bj[0];
        const Box3& B = bi[b];
        const QPoint3 lo{Q(A.min.x - B.max.x), Q(A.min.y - B.max.y), Q(A.min.z - B.max.z)};
        const QPoint3 hi{Q(A.max.x - B.min.x), Q(A.max.y - B.min.y), Q(A.max.z - B.min.z)};
        hit = hit || segment_hits_open_box(lo, hi, s, e);
        // The closed box, by slightly growing it: hits it but not the open one = touching.
        const Q eps(1, 1000);
        closed_hit =
            closed_hit || segment_hits_open_box({lo.x - eps, lo.y - eps, lo.z - eps},
                                                {hi.x + eps, hi.y + eps, hi.z + eps}, s, e);
      }
      EXPECT_EQ(segment_avoids_obstacle_3d(ps.obstacle, s, e), !hit);
      hits += hit;
      misses += !hit;
      touches += !hit && closed_hit;
    }
  }
  EXPECT_GT(hits, 50);
  EXPECT_GT(misses, 50);
  EXPECT_GT(touches, 5);  // grazing segments were exercised
}

TEST(PairSpace3, SegmentsTouchingFacesEdgesAndVerticesAvoid) {
  const PairSpace3 ps =
      pair_of(box_part({box(0, 0, 0, 1, 1, 1)}), box_part({box(0, 0, 0, 1, 1, 1)}));
  const auto& co = ps.obstacle;                                              // [-1,1]^3
  EXPECT_TRUE(segment_avoids_obstacle_3d(co, qp(1, -3, 0), qp(1, 3, 0)));    // along a face
  EXPECT_TRUE(segment_avoids_obstacle_3d(co, qp(1, 1, -3), qp(1, 1, 3)));    // along an edge
  EXPECT_TRUE(segment_avoids_obstacle_3d(co, qp(3, 3, -1), qp(-1, -1, 3)));  // through an edge
  EXPECT_TRUE(segment_avoids_obstacle_3d(co, qp(2, 2, 2), qp(1, 1, 1)));     // ends at a vertex
  EXPECT_TRUE(segment_avoids_obstacle_3d(co, qp(0, 0, 1), qp(0, 0, 5)));     // leaves from a face
  EXPECT_TRUE(segment_avoids_obstacle_3d(co, qp(2, 0, 0), qp(3, 0, 0)));     // far away
  EXPECT_FALSE(segment_avoids_obstacle_3d(co, qp(0, 0, 1), qp(0, 0, 0)));    // enters
  EXPECT_FALSE(segment_avoids_obstacle_3d(co, qp(2, 0, 0), qp(-2, 0, 0)));   // crosses
  EXPECT_FALSE(segment_avoids_obstacle_3d(co, qp(0, 0, 0), qp(0, 0, 0)));    // inside, at rest
  EXPECT_TRUE(segment_avoids_obstacle_3d(co, qp(1, 0, 0), qp(1, 0, 0)));     // on a face, at rest
  const QPoint3 a{Q(1), Q(1), Q(-3)}, b{Q(999, 1000), Q(999, 1000), Q(3)};   // just inside the edge
  EXPECT_FALSE(segment_avoids_obstacle_3d(co, a, b));
}

}  // namespace
}  // namespace tsep::detail

namespace tsep::detail {
namespace {

TEST(PairSpace3Boxes, BoxDifferenceEqualsTheHullOfTheVertexDifferences) {
  // The box fast path of obstacle_piece_3d gives exactly what the hull gives.
  const auto a = convex_pieces_3d(box_part({box(0, 1, 2, 3, 5, 4.5)}));
  const auto b = convex_pieces_3d(box_part({box(-1, 0.25, 7, 2, 1, 9)}));
  const ObstaclePiece3 fast = obstacle_piece_3d(a.front(), b.front());
  std::vector<QPoint3> diffs;
  for (const QPoint3& p : a.front().vertices)
    for (const QPoint3& q : b.front().vertices) diffs.push_back({p.x - q.x, p.y - q.y, p.z - q.z});
  const auto hull = convex_hull_3d(diffs);
  ASSERT_TRUE(hull.has_value());
  ASSERT_EQ(fast.vertices.size(), hull->vertices.size());
  for (std::size_t k = 0; k < fast.vertices.size(); ++k) {
    EXPECT_EQ(fast.vertices[k].x, hull->vertices[k].x);
    EXPECT_EQ(fast.vertices[k].y, hull->vertices[k].y);
    EXPECT_EQ(fast.vertices[k].z, hull->vertices[k].z);
  }
  ASSERT_EQ(fast.normals.size(), hull->normals.size());
  for (std::size_t k = 0; k < fast.normals.size(); ++k) {
    EXPECT_EQ(fast.normals[k].x, hull->normals[k].x);
    EXPECT_EQ(fast.normals[k].y, hull->normals[k].y);
    EXPECT_EQ(fast.normals[k].z, hull->normals[k].z);
    EXPECT_EQ(fast.offsets[k], hull->offsets[k]);
  }
}

}  // namespace
}  // namespace tsep::detail
