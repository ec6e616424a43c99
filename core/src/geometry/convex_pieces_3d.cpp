// Convex pieces of 3D parts and exact 3D convex hulls. The only CGAL translation unit of the 3D
// pipeline so far (TOOLCHAIN.md: convex_hull_3 costs about 16 s to compile), so nothing else
// includes these headers; pair_space_3d.cpp calls convex_hull_3d for its Minkowski pieces.
//
// Exactness: the hull runs on Simple_cartesian<mpq_class>, so every predicate is exact on the
// exact input (Minkowski differences of doubles are not doubles, which rules out Epick).
// The facet planes are then recomputed here in Q from three hull vertices of each triangle,
// scaled to primitive integer normals, and coplanar triangles merge by equal normals (distinct
// facets of a convex polytope have distinct outward normals). The inputs here are small (tens
// of points), so the unfiltered rational kernel costs little.
#include "geometry/convex_pieces_3d.hpp"

// clang-format off
#include <CGAL/gmpxx.h>
// clang-format on
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "tsep/error.hpp"

namespace tsep::detail {
namespace {

using Kernel = CGAL::Simple_cartesian<mpq_class>;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

QPoint3 sub(const QPoint3& a, const QPoint3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
QPoint3 cross(const QPoint3& a, const QPoint3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Q dot3(const QPoint3& a, const QPoint3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
bool is_zero(const QPoint3& a) { return sgn(a.x) == 0 && sgn(a.y) == 0 && sgn(a.z) == 0; }

using Key = std::array<Q, 3>;
Key key(const QPoint3& p) { return {p.x, p.y, p.z}; }
QPoint3 point(const Key& k) { return {k[0], k[1], k[2]}; }

QPoint3 primitive(const QPoint3& d) {
  const QVector v = primitive_integer_vector({d.x, d.y, d.z});
  return {v[0], v[1], v[2]};
}

QPoint3 exact(const Vec3& v, const std::string& what) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    throw BadInputError(what + " has a coordinate that is not finite");
  return {to_rational(v.x), to_rational(v.y), to_rational(v.z)};
}

}  // namespace

std::optional<ConvexPolyhedron3> convex_hull_3d(const std::vector<QPoint3>& points) {
  std::vector<Key> pts;
  pts.reserve(points.size());
  for (const QPoint3& p : points) pts.push_back(key(p));
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  // Four affinely independent points (exact), else no volume. Their centroid is strictly inside
  // the hull and orients the facet normals, whatever orientation CGAL's triangles have.
  std::vector<QPoint3> q;
  q.reserve(pts.size());
  for (const Key& k : pts) q.push_back(point(k));
  if (q.size() < 4) return std::nullopt;
  std::size_t i1 = 1, i2, i3;
  for (i2 = 2; i2 < q.size(); ++i2)
    if (!is_zero(cross(sub(q[i1], q[0]), sub(q[i2], q[0])))) break;
  if (i2 == q.size()) return std::nullopt;
  const QPoint3 n012 = cross(sub(q[i1], q[0]), sub(q[i2], q[0]));
  for (i3 = 2; i3 < q.size(); ++i3)
    if (sgn(dot3(n012, sub(q[i3], q[0]))) != 0) break;
  if (i3 == q.size()) return std::nullopt;
  const QPoint3 inner{(q[0].x + q[i1].x + q[i2].x + q[i3].x) / 4,
                      (q[0].y + q[i1].y + q[i2].y + q[i3].y) / 4,
                      (q[0].z + q[i1].z + q[i2].z + q[i3].z) / 4};

  std::vector<Point> cgal_points;
  cgal_points.reserve(q.size());
  for (const QPoint3& p : q) cgal_points.emplace_back(p.x, p.y, p.z);
  Mesh mesh;
  CGAL::convex_hull_3(cgal_points.begin(), cgal_points.end(), mesh);

  std::map<Key, Q> facets;  // primitive outward normal -> offset
  std::vector<QPoint3> hull_points;
  for (Mesh::Vertex_index v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    hull_points.push_back({p.x(), p.y(), p.z()});
  }
  for (Mesh::Face_index f : mesh.faces()) {
    std::vector<QPoint3> tri;
    for (Mesh::Vertex_index v : mesh.vertices_around_face(mesh.halfedge(f))) {
      const Point& p = mesh.point(v);
      tri.push_back({p.x(), p.y(), p.z()});
    }
    if (tri.size() != 3) throw InternalError("convex_hull_3d: hull face is not a triangle");
    QPoint3 n = cross(sub(tri[1], tri[0]), sub(tri[2], tri[0]));
    if (is_zero(n)) throw InternalError("convex_hull_3d: degenerate hull triangle");
    n = primitive(n);
    Q c = dot3(n, tri[0]);
    const int side = cmp(dot3(n, inner), c);
    if (side == 0) throw InternalError("convex_hull_3d: interior point on a hull facet");
    if (side > 0) {  // the centroid must satisfy n.x < c: flip
      n = {-n.x, -n.y, -n.z};
      c = -c;
    }
    auto [it, inserted] = facets.emplace(key(n), c);
    if (!inserted && it->second != c) throw InternalError("convex_hull_3d: parallel facets");
  }

  ConvexPolyhedron3 out;
  for (const auto& [n, c] : facets) {
    out.normals.push_back(point(n));
    out.offsets.push_back(c);
  }
  // Extreme points lie on at least three facets; a point inside an edge lies on two, inside a
  // facet on one (CGAL may keep such coplanar points as mesh vertices).
  // Filtered: a point clearly inside a facet's plane in doubles (by more than 1e-12 of the
  // magnitudes, far above the rounding) is not on it; only the others are decided exactly.
  struct Approx {
    double x, y, z, c;
  };
  std::vector<Approx> planes;
  planes.reserve(out.normals.size());
  for (std::size_t k = 0; k < out.normals.size(); ++k) {
    const QPoint3& n = out.normals[k];
    double ax = to_double(n.x), ay = to_double(n.y), az = to_double(n.z);
    const double big = std::max({std::fabs(ax), std::fabs(ay), std::fabs(az)});
    planes.push_back({ax / big, ay / big, az / big, to_double(out.offsets[k]) / big});
  }
  std::vector<Key> vertices;
  for (const QPoint3& p : hull_points) {
    const double px = to_double(p.x), py = to_double(p.y), pz = to_double(p.z);
    int on = 0;
    for (std::size_t k = 0; k < out.normals.size(); ++k) {
      const Approx& h = planes[k];
      const double gap = h.x * px + h.y * py + h.z * pz - h.c;
      const double mag =
          std::fabs(h.x * px) + std::fabs(h.y * py) + std::fabs(h.z * pz) + std::fabs(h.c);
      if (std::isfinite(gap) && std::isfinite(mag) && gap < -1e-12 * mag) continue;
      const int s = cmp(dot3(out.normals[k], p), out.offsets[k]);
      if (s > 0) throw InternalError("convex_hull_3d: hull vertex outside a facet");
      on += s == 0 ? 1 : 0;
    }
    if (on >= 3) vertices.push_back(key(p));
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  for (const Key& k : vertices) out.vertices.push_back(point(k));
  return out;
}

Q volume_3d(const ConvexPolyhedron3& piece) {
  // The vertices are extreme and span a volume, so their centroid is strictly inside.
  const std::vector<QPoint3>& v = piece.vertices;
  if (v.size() < 4) return Q(0);
  QPoint3 inner{0, 0, 0};
  for (const QPoint3& p : v) inner = {inner.x + p.x, inner.y + p.y, inner.z + p.z};
  const Q n(static_cast<long>(v.size()));
  inner = {inner.x / n, inner.y / n, inner.z / n};
  std::vector<Point> cgal_points;
  for (const QPoint3& p : v) cgal_points.emplace_back(p.x, p.y, p.z);
  Mesh mesh;
  CGAL::convex_hull_3(cgal_points.begin(), cgal_points.end(), mesh);
  Q six_volume = 0;
  for (Mesh::Face_index f : mesh.faces()) {
    std::vector<QPoint3> tri;
    for (Mesh::Vertex_index u : mesh.vertices_around_face(mesh.halfedge(f))) {
      const Point& p = mesh.point(u);
      tri.push_back(sub({p.x(), p.y(), p.z()}, inner));
    }
    six_volume += abs(dot3(tri[0], cross(tri[1], tri[2])));
  }
  return six_volume / 6;
}

namespace {

// Checks a closed triangle mesh (the cheap combinatorial checks here, exact in Q; the
// self-intersection test in the Nef unit) and returns its exact vertices and volume.
std::vector<QPoint3> validated_mesh(const Mesh3& mesh, const std::string& name, Q& volume) {
  const int nv = static_cast<int>(mesh.vertices.size());
  if (mesh.triangles.empty()) throw BadInputError(name + ": the mesh has no triangles");
  std::vector<QPoint3> v;
  v.reserve(mesh.vertices.size());
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k)
    v.push_back(exact(mesh.vertices[k], name + ": mesh vertex " + std::to_string(k)));
  // Directed edge (a, b) -> number of triangles using it in that direction.
  std::map<std::pair<int, int>, int> directed;
  Q six_volume = 0;
  long first_flat = -1;
  std::size_t flat = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const std::string what = name + ": mesh triangle " + std::to_string(t);
    for (int i : tri)
      if (i < 0 || i >= nv)
        throw BadInputError(what + " has vertex index " + std::to_string(i) +
                            " out of range (the mesh has " + std::to_string(nv) + " vertices)");
    const QPoint3 n = cross(sub(v[tri[1]], v[tri[0]]), sub(v[tri[2]], v[tri[0]]));
    if (is_zero(n)) {
      if (first_flat < 0) first_flat = static_cast<long>(t);
      ++flat;
    }
    six_volume += dot3(v[tri[0]], cross(v[tri[1]], v[tri[2]]));
    for (int e = 0; e < 3; ++e) ++directed[{tri[e], tri[(e + 1) % 3]}];
  }
  // A solid flat as a sheet (a B-rep box of zero thickness) has nothing but such triangles.
  if (flat == mesh.triangles.size())
    throw BadInputError(name + ": the mesh has zero volume (every triangle has zero area)");
  if (first_flat >= 0) {
    throw BadInputError(name + ": mesh triangle " + std::to_string(first_flat) +
                        " is degenerate (zero area)");
  }
  // Closed: every edge in exactly two triangles; consistently oriented: once each way.
  for (const auto& [edge, count] : directed) {
    const auto [a, b] = edge;
    const auto back = directed.find({b, a});
    const int reverse = back == directed.end() ? 0 : back->second;
    const std::string e = "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")";
    if (count + reverse != 2)
      throw BadInputError(name + ": the mesh is not closed: " + e +
                          " is not shared by exactly two triangles (it is in " +
                          std::to_string(count + reverse) + ")");
    if (count != 1)
      throw BadInputError(name + ": the mesh is not consistently oriented: " + e +
                          " is used twice in the same direction");
  }
  if (sgn(six_volume) < 0)
    throw BadInputError(name + ": the mesh has inward-facing normals (negative volume)");
  if (sgn(six_volume) == 0) throw BadInputError(name + ": the mesh has zero volume");
  std::pair<int, int> crossing{-1, -1};
  if (mesh_self_intersects_3d(mesh, name, &crossing)) {
    throw BadInputError(name + ": the mesh intersects itself" +
                        (crossing.first >= 0
                             ? " (triangles " + std::to_string(crossing.first) + " and " +
                                   std::to_string(crossing.second) + " meet)"
                             : std::string()));
  }
  volume = six_volume / 6;
  return v;
}

std::vector<ConvexPolyhedron3> mesh_pieces(const Mesh3& mesh, const std::string& name,
                                           const std::function<void()>& tick) {
  Q volume;
  validated_mesh(mesh, name, volume);
  // A convex mesh comes out as one piece (every triangle's plane leaves the solid on one side),
  // so it needs no test of its own (an exact one costs triangles x vertices).
  Q total = 0;
  std::vector<ConvexPolyhedron3> out = bsp_decomposition_3d(mesh, tick, &total);
  // The pieces tile the mesh: equal volumes is a cheap exact check of the decomposition.
  if (total != volume)
    throw InternalError(name + ": the convex pieces' volume " + to_string(total) +
                        " differs from the mesh volume " + to_string(volume));
  return out;
}

}  // namespace

std::vector<Mesh3> mesh_components_3d(const Mesh3& mesh) {
  const int nv = static_cast<int>(mesh.vertices.size());
  std::vector<int> parent(static_cast<std::size_t>(nv));
  for (int v = 0; v < nv; ++v) parent[v] = v;
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& tri : mesh.triangles) {
    for (int i : tri) {
      if (i < 0 || i >= nv) return {mesh};  // reported by the checks of the whole mesh
    }
    parent[find(tri[1])] = find(tri[0]);
    parent[find(tri[2])] = find(tri[0]);
  }
  std::map<int, std::size_t> component;
  std::vector<Mesh3> out;
  std::vector<std::vector<int>> index;  // old vertex -> new, per component
  for (const auto& tri : mesh.triangles) {
    const auto [it, added] = component.emplace(find(tri[0]), out.size());
    if (added) {
      out.emplace_back();
      index.emplace_back(static_cast<std::size_t>(nv), -1);
    }
    Mesh3& m = out[it->second];
    std::vector<int>& map = index[it->second];
    std::array<int, 3> t{};
    for (int e = 0; e < 3; ++e) {
      int& k = map[tri[e]];
      if (k < 0) {
        k = static_cast<int>(m.vertices.size());
        m.vertices.push_back(mesh.vertices[tri[e]]);
      }
      t[e] = k;
    }
    m.triangles.push_back(t);
  }
  return out;
}

namespace {

// Every directed edge once, and its reverse once: the combinatorics of a closed oriented mesh.
bool edges_pair_up(const std::vector<std::array<int, 3>>& tris) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : tris) {
    for (int e = 0; e < 3; ++e) {
      if (++directed[{t[e], t[(e + 1) % 3]}] > 1) return false;
    }
  }
  for (const auto& [edge, count] : directed) {
    if (directed.count({edge.second, edge.first}) == 0) return false;
  }
  return true;
}

// The mesh without its zero-area triangles, the same closed surface (docs/step.md). Exact: no
// coordinate changes.
// 1. An edge of length zero (two indices of one point, as a tessellation leaves them where a
//    B-rep edge degenerates) is collapsed: its ends become one index, and the triangles that
//    then repeat an index, which had zero area, go.
// 2. A triangle whose three vertices lie on one line, the middle one c strictly between the ends
//    a and b (a sliver where a face meets an edge), goes, and the triangle across its long edge,
//    (a, b, d), becomes (a, c, d) and (c, b, d).
// The mesh as it was when a zero-area triangle cannot be removed so, or when the result is not
// closed and consistently oriented: the checks then report the mesh in the user's numbering.
Mesh3 without_zero_area_triangles(const Mesh3& mesh) {
  const int nv = static_cast<int>(mesh.vertices.size());
  for (const auto& tri : mesh.triangles) {
    for (int i : tri) {
      if (i < 0 || i >= nv) return mesh;  // reported by the checks
    }
  }
  for (const Vec3& v : mesh.vertices) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return mesh;
  }
  auto q = [&](int i) {
    const Vec3& v = mesh.vertices[static_cast<std::size_t>(i)];
    return QPoint3{Q(v.x), Q(v.y), Q(v.z)};
  };
  auto same_point = [&](int i, int j) {
    const Vec3 &u = mesh.vertices[static_cast<std::size_t>(i)],
               &v = mesh.vertices[static_cast<std::size_t>(j)];
    return u.x == v.x && u.y == v.y && u.z == v.z;
  };
  auto flat = [&](const std::array<int, 3>& t) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
    const QPoint3 a = q(t[0]);
    return is_zero(cross(sub(q(t[1]), a), sub(q(t[2]), a)));
  };
  bool any = false;
  for (const auto& t : mesh.triangles) any = any || flat(t);
  if (!any) return mesh;

  // 1. Zero-length edges collapse (union-find over their ends, the smallest index kept).
  std::vector<int> parent(static_cast<std::size_t>(nv));
  for (int v = 0; v < nv; ++v) parent[static_cast<std::size_t>(v)] = v;
  auto find = [&](int v) {
    while (parent[static_cast<std::size_t>(v)] != v) {
      v = parent[static_cast<std::size_t>(v)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
    }
    return v;
  };
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      const int i = t[e], j = t[(e + 1) % 3];
      if (i != j && same_point(i, j)) {
        const int a = find(i), b = find(j);
        if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
      }
    }
  }
  std::vector<std::array<int, 3>> tris;
  tris.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> r = {find(t[0]), find(t[1]), find(t[2])};
    if (r[0] != r[1] && r[1] != r[2] && r[0] != r[2]) tris.push_back(r);
  }

  // 2. Collinear slivers.
  std::vector<char> alive(tris.size(), 1);
  std::map<std::pair<int, int>, std::size_t> edge_of;  // directed edge -> its triangle
  auto index_edges = [&](std::size_t t) {
    for (int e = 0; e < 3; ++e) edge_of[{tris[t][e], tris[t][(e + 1) % 3]}] = t;
  };
  auto drop_edges = [&](std::size_t t) {
    for (int e = 0; e < 3; ++e) {
      const auto it = edge_of.find({tris[t][e], tris[t][(e + 1) % 3]});
      if (it != edge_of.end() && it->second == t) edge_of.erase(it);
    }
  };
  std::vector<std::size_t> slivers;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    index_edges(t);
    if (flat(tris[t])) slivers.push_back(t);
  }
  // Each round removes one sliver; a split makes new ones only when d is on the line too.
  std::size_t rounds = 0;
  while (!slivers.empty()) {
    if (++rounds > 4 * mesh.triangles.size() + 16) return mesh;
    const std::size_t t = slivers.back();
    slivers.pop_back();
    if (!alive[t]) continue;
    const std::array<int, 3> tri = tris[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      // A split of a sliver across another whose middle is the same vertex: (x, y, y) has the
      // edges x -> y and y -> x, which partner each other, and goes.
      drop_edges(t);
      alive[t] = 0;
      continue;
    }
    // The middle vertex: (a - c) . (b - c) < 0 on a line puts c strictly between a and b.
    int m = -1;
    for (int k = 0; k < 3 && m < 0; ++k) {
      const QPoint3 c = q(tri[k]);
      if (sgn(dot3(sub(q(tri[(k + 2) % 3]), c), sub(q(tri[(k + 1) % 3]), c))) < 0) m = k;
    }
    if (m < 0) return mesh;  // two indices of one point that no edge joins
    const int c = tri[m], b = tri[(m + 1) % 3], a = tri[(m + 2) % 3];
    // The sliver is (a, c, b): its long edge runs b -> a, so its neighbour there has a -> b.
    const auto across = edge_of.find({a, b});
    if (across == edge_of.end() || across->second == t || !alive[across->second]) return mesh;
    const std::size_t n = across->second;
    const std::array<int, 3> nt = tris[n];
    int k = 0;
    while (!(nt[k] == a && nt[(k + 1) % 3] == b)) ++k;
    const int d = nt[(k + 2) % 3];
    drop_edges(t);
    drop_edges(n);
    alive[t] = 0;
    tris[n] = {a, c, d};
    tris.push_back({c, b, d});
    alive.push_back(1);
    index_edges(n);
    index_edges(tris.size() - 1);
    if (flat(tris[n])) slivers.push_back(n);
    if (flat(tris.back())) slivers.push_back(tris.size() - 1);
  }
  Mesh3 out;
  out.vertices = mesh.vertices;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    if (alive[t]) out.triangles.push_back(tris[t]);
  }
  // Nothing left (a solid of no volume), or a mesh open anyway: the checks say more on the mesh
  // as it was.
  if (out.triangles.empty() || !edges_pair_up(out.triangles)) return mesh;
  return out;
}

// The connected components of a mesh (triangles sharing vertices), each with its own vertex
// numbering, when there are several and each encloses a positive volume: a union of closed
// solids (a rigid sub-assembly, several shells in one file part), which may touch or overlap as
// boxes and pieces may. Otherwise (one component, or one of negative volume: the inner shell of
// a cavity, which belongs with the shell around it) the mesh whole. All of it after
// without_zero_area_triangles; *repaired says whether that changed the mesh.
std::vector<Mesh3> solids_of(const Mesh3& input, bool* repaired) {
  const Mesh3 mesh = without_zero_area_triangles(input);
  *repaired = mesh.triangles != input.triangles;
  const std::vector<Mesh3> out = mesh_components_3d(mesh);
  if (out.size() < 2) return {mesh};
  for (const Vec3& v : mesh.vertices) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return {mesh};
  }
  for (const Mesh3& m : out) {
    Q six_volume = 0;
    for (const auto& tri : m.triangles) {
      const QPoint3 a = exact(m.vertices[tri[0]], "vertex"),
                    b = exact(m.vertices[tri[1]], "vertex"),
                    c = exact(m.vertices[tri[2]], "vertex");
      six_volume += dot3(a, cross(b, c));
    }
    if (sgn(six_volume) <= 0) return {mesh};
  }
  return out;
}

// The name of solid k of n in messages: its triangles and vertices are numbered in it, and when
// zero-area triangles were removed, in the mesh without them.
std::string solid_name(const std::string& part, std::size_t k, std::size_t n, bool repaired) {
  std::string name = "part \"" + part + "\"";
  if (n > 1) name += " (solid " + std::to_string(k + 1) + ")";
  if (repaired) name += " (its zero-area triangles removed)";
  return name;
}

}  // namespace

void validate_part_3d(const Part& part) {
  if (part.kind != GeometryKind::kMesh) return;
  bool repaired = false;
  const std::vector<Mesh3> solids = solids_of(part.mesh, &repaired);
  for (std::size_t k = 0; k < solids.size(); ++k) {
    Q volume;
    validated_mesh(solids[k], solid_name(part.name, k, solids.size(), repaired), volume);
  }
}

std::vector<ConvexPolyhedron3> convex_pieces_3d(const Part& part) {
  return convex_pieces_3d(part, {});
}

std::vector<ConvexPolyhedron3> convex_pieces_3d(const Part& part,
                                                const std::function<void()>& tick) {
  const std::string name = "part \"" + part.name + "\"";
  std::vector<ConvexPolyhedron3> out;
  auto add = [&](const std::vector<QPoint3>& points, const std::string& what) {
    std::optional<ConvexPolyhedron3> hull = convex_hull_3d(points);
    if (!hull)
      throw BadInputError(name + ": " + what + " has no volume (its vertices are coplanar)");
    out.push_back(std::move(*hull));
  };
  switch (part.kind) {
    case GeometryKind::kMesh: {
      bool repaired = false;
      const std::vector<Mesh3> solids = solids_of(part.mesh, &repaired);
      for (std::size_t k = 0; k < solids.size(); ++k) {
        std::vector<ConvexPolyhedron3> pieces =
            mesh_pieces(solids[k], solid_name(part.name, k, solids.size(), repaired), tick);
        for (ConvexPolyhedron3& p : pieces) out.push_back(std::move(p));
      }
      break;
    }
    case GeometryKind::kBoxes:
      for (std::size_t b = 0; b < part.boxes3.size(); ++b) {
        const std::string what = "box " + std::to_string(b);
        const std::string full = name + ": " + what;
        const QPoint3 lo = exact(part.boxes3[b].min, full), hi = exact(part.boxes3[b].max, full);
        std::vector<QPoint3> corners;
        for (int c = 0; c < 8; ++c)
          corners.push_back({(c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z});
        add(corners, what);
      }
      break;
    case GeometryKind::kConvexPieces:
      for (std::size_t k = 0; k < part.convex_pieces.size(); ++k) {
        const std::string what = "convex piece " + std::to_string(k);
        std::vector<QPoint3> points;
        for (const Vec3& v : part.convex_pieces[k].vertices)
          points.push_back(exact(v, name + ": " + what));
        add(points, what);
      }
      break;
    case GeometryKind::kPolygons:
      throw BadInputError(name + " has 2D geometry, not a 3D mesh, boxes or convex pieces");
  }
  return out;
}

}  // namespace tsep::detail
