// The exact convex decomposition by binary space partition (core/src/geometry/
// bsp_decomposition_3d.cpp): on meshes with holes, cavities, coplanar faces of opposite sides and
// planes in general position, the pieces must be convex polyhedra in normal form (as
// convex_hull_3d makes them), have disjoint interiors, add up to the mesh's volume exactly, and
// cover exactly the points inside the mesh (tested against an independent ray-parity test).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/convex_pieces_3d.hpp"
#include "tsep/assembly.hpp"

namespace tsep::detail {
namespace {

using Key = std::array<Q, 3>;
Key key(const QPoint3& p) { return {p.x, p.y, p.z}; }
Q dot(const QPoint3& a, const QPoint3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// A closed mesh from quads and triangles given as vertex loops (outward, counterclockwise seen
// from outside); quads are split into two triangles.
struct MeshMaker {
  Mesh3 mesh;
  int add(Vec3 v) {
    mesh.vertices.push_back(v);
    return static_cast<int>(mesh.vertices.size()) - 1;
  }
  void face(std::vector<int> loop) {
    for (std::size_t i = 1; i + 1 < loop.size(); ++i)
      mesh.triangles.push_back({loop[0], loop[i], loop[i + 1]});
  }
};

// An n-gon prism tube: outer radius R, inner radius r (0: solid prism), height h, turned by
// `turn` radians about the axis (x, y, z) = (1, 2, 3) normalised, so that its planes are in
// general position.
Mesh3 tube(int n, double R, double r, double h, double turn) {
  MeshMaker m;
  const double pi = std::acos(-1.0);
  auto place = [&](double x, double y, double z) {
    const double ax = 1 / std::sqrt(14.0), ay = 2 / std::sqrt(14.0), az = 3 / std::sqrt(14.0);
    const double c = std::cos(turn), s = std::sin(turn), d = ax * x + ay * y + az * z;
    // Rodrigues' rotation of (x, y, z) about (ax, ay, az).
    return Vec3{x * c + (ay * z - az * y) * s + ax * d * (1 - c),
                y * c + (az * x - ax * z) * s + ay * d * (1 - c),
                z * c + (ax * y - ay * x) * s + az * d * (1 - c)};
  };
  std::vector<int> ob, ot, ib, it;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * pi * k / n;
    ob.push_back(m.add(place(R * std::cos(a), R * std::sin(a), 0)));
    ot.push_back(m.add(place(R * std::cos(a), R * std::sin(a), h)));
    if (r > 0) {
      ib.push_back(m.add(place(r * std::cos(a), r * std::sin(a), 0)));
      it.push_back(m.add(place(r * std::cos(a), r * std::sin(a), h)));
    }
  }
  for (int k = 0; k < n; ++k) {
    const int j = (k + 1) % n;
    m.face({ob[k], ob[j], ot[j], ot[k]});  // outer wall
    if (r > 0) {
      m.face({ib[j], ib[k], it[k], it[j]});  // inner wall, facing the axis
      m.face({ob[j], ob[k], ib[k], ib[j]});  // bottom ring
      m.face({ot[k], ot[j], it[j], it[k]});  // top ring
    }
  }
  if (r == 0) {
    std::vector<int> bottom(ob.rbegin(), ob.rend());
    m.face(bottom);
    m.face(ot);
  }
  return m.mesh;
}

// An axis box as a closed mesh, outward (inward when `inward`: a cavity's shell).
void add_box(MeshMaker& m, Vec3 lo, Vec3 hi, bool inward = false) {
  int v[8];
  for (int c = 0; c < 8; ++c)
    v[c] = m.add({c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z});
  const int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    if (inward) {
      m.face({v[f[3]], v[f[2]], v[f[1]], v[f[0]]});
    } else {
      m.face({v[f[0]], v[f[1]], v[f[2]], v[f[3]]});
    }
  }
}

// A Z profile extruded along y: its top-left face and its bottom-right face lie in one plane
// (z = 1) and face opposite ways.
Mesh3 z_profile() {
  // Cross-section in (x, z), counterclockwise: (0,0) (2,0) (2,1) (3,1) (3,2) (1,2) (1,1) (0,1).
  const double xs[8] = {0, 2, 2, 3, 3, 1, 1, 0}, zs[8] = {0, 0, 1, 1, 2, 2, 1, 1};
  MeshMaker m;
  int front[8], back[8];
  for (int k = 0; k < 8; ++k) {
    front[k] = m.add({xs[k], 0, zs[k]});
    back[k] = m.add({xs[k], 1, zs[k]});
  }
  // The section at y = 0 faces -y (the loop is counterclockwise seen from there), the one at
  // y = 1 faces +y; both triangulated by hand.
  const int tris[6][3] = {{0, 1, 2}, {0, 2, 6}, {0, 6, 7}, {2, 3, 4}, {2, 4, 5}, {2, 5, 6}};
  for (const auto& t : tris) {
    m.mesh.triangles.push_back({front[t[0]], front[t[1]], front[t[2]]});
    m.mesh.triangles.push_back({back[t[0]], back[t[2]], back[t[1]]});
  }
  for (int k = 0; k < 8; ++k) {
    const int j = (k + 1) % 8;
    m.face({front[j], front[k], back[k], back[j]});
  }
  return m.mesh;
}

// Whether the point is inside the closed mesh, by the parity of crossings of a ray in a fixed
// irrational-looking direction (independent of the decomposition; points are random, so rays
// through edges do not happen in practice).
bool inside(const Mesh3& m, double px, double py, double pz) {
  const double dx = 0.5773, dy = 0.2113, dz = 0.7887;
  int crossings = 0;
  for (const auto& t : m.triangles) {
    const Vec3& a = m.vertices[t[0]];
    const Vec3& b = m.vertices[t[1]];
    const Vec3& c = m.vertices[t[2]];
    const double e1x = b.x - a.x, e1y = b.y - a.y, e1z = b.z - a.z;
    const double e2x = c.x - a.x, e2y = c.y - a.y, e2z = c.z - a.z;
    const double hx = dy * e2z - dz * e2y, hy = dz * e2x - dx * e2z, hz = dx * e2y - dy * e2x;
    const double det = e1x * hx + e1y * hy + e1z * hz;
    if (std::abs(det) < 1e-15) continue;
    const double sx = px - a.x, sy = py - a.y, sz = pz - a.z;
    const double u = (sx * hx + sy * hy + sz * hz) / det;
    if (u < 0 || u > 1) continue;
    const double qx = sy * e1z - sz * e1y, qy = sz * e1x - sx * e1z, qz = sx * e1y - sy * e1x;
    const double v = (dx * qx + dy * qy + dz * qz) / det;
    if (v < 0 || u + v > 1) continue;
    const double t_ray = (e2x * qx + e2y * qy + e2z * qz) / det;
    if (t_ray > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

Q mesh_volume(const Mesh3& m) {
  Q six = 0;
  for (const auto& t : m.triangles) {
    const Vec3& a = m.vertices[t[0]];
    const Vec3& b = m.vertices[t[1]];
    const Vec3& c = m.vertices[t[2]];
    const QPoint3 p{to_rational(a.x), to_rational(a.y), to_rational(a.z)};
    const QPoint3 q{to_rational(b.x), to_rational(b.y), to_rational(b.z)};
    const QPoint3 r{to_rational(c.x), to_rational(c.y), to_rational(c.z)};
    six += p.x * (q.y * r.z - q.z * r.y) + p.y * (q.z * r.x - q.x * r.z) +
           p.z * (q.x * r.y - q.y * r.x);
  }
  return six / 6;
}

// Everything the decomposition promises, for one mesh.
void expect_exact_tiling(const Mesh3& mesh, const std::string& what) {
  SCOPED_TRACE(what);
  Q total = -1;
  const std::vector<ConvexPolyhedron3> pieces = bsp_decomposition_3d(mesh, {}, &total);
  ASSERT_FALSE(pieces.empty());
  EXPECT_EQ(total, mesh_volume(mesh));
  Q sum = 0;
  for (const ConvexPolyhedron3& p : pieces) {
    // Normal form: the piece is the hull of its vertices, facet for facet.
    const std::optional<ConvexPolyhedron3> hull = convex_hull_3d(p.vertices);
    ASSERT_TRUE(hull.has_value());
    ASSERT_EQ(hull->vertices.size(), p.vertices.size());
    for (std::size_t k = 0; k < p.vertices.size(); ++k)
      EXPECT_EQ(key(hull->vertices[k]), key(p.vertices[k]));
    ASSERT_EQ(hull->normals.size(), p.normals.size());
    for (std::size_t k = 0; k < p.normals.size(); ++k) {
      EXPECT_EQ(key(hull->normals[k]), key(p.normals[k]));
      EXPECT_EQ(hull->offsets[k], p.offsets[k]);
    }
    sum += volume_3d(p);
  }
  EXPECT_EQ(sum, total);
  // Disjoint interiors: some facet plane of one piece has the other on its outer side.
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    for (std::size_t j = i + 1; j < pieces.size(); ++j) {
      bool apart = false;
      for (int side = 0; side < 2 && !apart; ++side) {
        const ConvexPolyhedron3& a = side == 0 ? pieces[i] : pieces[j];
        const ConvexPolyhedron3& b = side == 0 ? pieces[j] : pieces[i];
        for (std::size_t k = 0; k < a.normals.size() && !apart; ++k) {
          bool all = true;
          for (const QPoint3& v : b.vertices) all = all && dot(a.normals[k], v) >= a.offsets[k];
          apart = all;
        }
      }
      EXPECT_TRUE(apart) << "pieces " << i << " and " << j << " overlap";
    }
  }
  // Coverage: random points are in a piece exactly when they are inside the mesh.
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const Vec3& v : mesh.vertices) {
    const double c[3] = {v.x, v.y, v.z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], c[k]);
      hi[k] = std::max(hi[k], c[k]);
    }
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int in = 0, mismatches = 0;
  for (int s = 0; s < 400; ++s) {
    const double x = lo[0] + (hi[0] - lo[0]) * u(rng), y = lo[1] + (hi[1] - lo[1]) * u(rng),
                 z = lo[2] + (hi[2] - lo[2]) * u(rng);
    const QPoint3 q{to_rational(x), to_rational(y), to_rational(z)};
    bool covered = false;
    for (const ConvexPolyhedron3& p : pieces) {
      bool all = true;
      for (std::size_t k = 0; k < p.normals.size() && all; ++k)
        all = dot(p.normals[k], q) <= p.offsets[k];
      covered = covered || all;
    }
    const bool expected = inside(mesh, x, y, z);
    in += expected ? 1 : 0;
    mismatches += covered != expected ? 1 : 0;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(in, 0);
}

TEST(BspDecomposition3, OctagonalTubeInGeneralPositionTilesExactly) {
  expect_exact_tiling(tube(8, 2.0, 1.0, 3.0, 0.7), "tube");
}

TEST(BspDecomposition3, ConvexPrismIsOnePiece) {
  // Unturned, its caps are exactly planar (z = 0 and z = 1.5) and its walls vertical: convex.
  const Mesh3 m = tube(7, 2.0, 0.0, 1.5, 0.0);
  expect_exact_tiling(m, "prism");
  EXPECT_EQ(bsp_decomposition_3d(m, {}, nullptr).size(), 1u);
  // Turned, the coordinates are rounded: the fan triangles of a cap are no longer exactly in
  // one plane, the solid is not exactly convex, and the pieces say so, still tiling it exactly.
  const Mesh3 turned = tube(7, 2.0, 0.0, 1.5, 1.1);
  expect_exact_tiling(turned, "turned prism");
  EXPECT_GT(bsp_decomposition_3d(turned, {}, nullptr).size(), 1u);
}

TEST(BspDecomposition3, BoxWithACavityTilesTheShellOnly) {
  MeshMaker m;
  add_box(m, {0, 0, 0}, {4, 4, 4});
  add_box(m, {1, 1, 1}, {3, 2, 3}, true);
  expect_exact_tiling(m.mesh, "hollow box");
  EXPECT_EQ(mesh_volume(m.mesh), Q(64 - 4));
}

TEST(BspDecomposition3, OppositeFacesInOnePlane) { expect_exact_tiling(z_profile(), "Z profile"); }

TEST(BspDecomposition3, ThreeTurnedTubesInOneMesh) {
  // Three square tubes side by side, turned against each other: the planes of one tube's walls
  // cut the others'.
  MeshMaker m;
  const double pi = std::acos(-1.0);
  for (int k = 0; k < 3; ++k) {
    const Mesh3 t = tube(4, 1.0, 0.5, 1.0, pi / 7 * k);
    const int base = static_cast<int>(m.mesh.vertices.size());
    for (const Vec3& v : t.vertices) m.mesh.vertices.push_back({v.x + 3.0 * k, v.y, v.z});
    for (const auto& tri : t.triangles)
      m.mesh.triangles.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
  }
  expect_exact_tiling(m.mesh, "three tubes");
}

TEST(BspDecomposition3, TickCanStopIt) {
  int calls = 0;
  auto tick = [&] {
    if (++calls == 3) throw std::runtime_error("stop");
  };
  EXPECT_THROW(bsp_decomposition_3d(tube(8, 2.0, 1.0, 3.0, 0.7), tick, nullptr),
               std::runtime_error);
  EXPECT_EQ(calls, 3);
}

}  // namespace
}  // namespace tsep::detail
