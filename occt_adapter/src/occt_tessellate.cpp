// Tessellation of B-rep solids into closed, outward-oriented, welded triangle meshes.
//
// BRepMesh discretises every edge once and reuses those points in the triangulations of both
// faces that share the edge (Poly_PolygonOnTriangulation names them in each face). Welding
// through that topology first: B-rep vertex -> one mesh vertex, k-th point of a B-rep edge ->
// one mesh vertex, the rest per face. It keeps apart what only touches: a solid whose boundary
// meets itself along a line (two tangent cylinders of one battery holder, seams that coincide)
// stays a 2-manifold, where welding by coordinates would make an edge of four triangles.
// When the topology does not close the mesh (a polygon missing, counts that disagree), the
// points are welded by exact coordinates, which agree bit for bit after the same
// transformation, and last within 1e-9 of the solid's diagonal, far below any deflection.
#include <BRepAdaptor_Curve.hxx>
#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Poly_PolygonOnTriangulation.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>
#include <gp_Trsf.hxx>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <map>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "occt_internal.hpp"
#include "tsep/error.hpp"

namespace tsep::occt::detail {

namespace {

// Triangles as point triples, before welding.
using Triangle = std::array<Vec3, 3>;

std::vector<Triangle> face_triangles(const TopoDS_Shape& solid, const std::string& part_name,
                                     std::vector<int>& face_of) {
  std::vector<Triangle> triangles;
  face_of.clear();
  int face_number = 0;
  for (TopExp_Explorer it(solid, TopAbs_FACE); it.More(); it.Next()) {
    ++face_number;
    const TopoDS_Face& face = TopoDS::Face(it.Current());
    TopLoc_Location location;
    const Handle(Poly_Triangulation) mesh = BRep_Tool::Triangulation(face, location);
    if (mesh.IsNull()) {
      throw BadInputError("part " + part_name + ": face " + std::to_string(face_number) +
                          " could not be tessellated");
    }
    const gp_Trsf trsf = location.Transformation();
    std::vector<Vec3> nodes(static_cast<size_t>(mesh->NbNodes()));
    for (int i = 1; i <= mesh->NbNodes(); ++i) {
      const gp_Pnt p = mesh->Node(i).Transformed(trsf);
      nodes[static_cast<size_t>(i - 1)] = Vec3{p.X(), p.Y(), p.Z()};
    }
    // Triangles follow the surface's parametrisation; a REVERSED face has its material on the
    // other side, so its triangles turn the other way to point outward.
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (int i = 1; i <= mesh->NbTriangles(); ++i) {
      int a = 0, b = 0, c = 0;
      mesh->Triangle(i).Get(a, b, c);
      if (reversed) std::swap(b, c);
      triangles.push_back({nodes[static_cast<size_t>(a - 1)], nodes[static_cast<size_t>(b - 1)],
                           nodes[static_cast<size_t>(c - 1)]});
      face_of.push_back(face_number);
    }
  }
  return triangles;
}

// The topological weld (above). False when the face triangulations and edge polygons do not
// fit together; the caller then welds by coordinates. face_of[t]: the face triangle t is from.
bool weld_by_topology(const TopoDS_Shape& solid, Mesh3& mesh, std::vector<int>& face_of) {
  mesh = Mesh3();
  face_of.clear();
  TopTools_IndexedMapOfShape vertices, edges;  // IsSame: TShape and location
  std::vector<int> vertex_id;                  // per vertex index - 1
  std::vector<std::vector<int>> edge_ids;      // per edge index - 1: ids of the interior points
  int face_number = 1;                         // as face_triangles counts them
  for (TopExp_Explorer it(solid, TopAbs_FACE); it.More(); it.Next(), ++face_number) {
    const TopoDS_Face& face = TopoDS::Face(it.Current());
    TopLoc_Location location;
    const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, location);
    if (tri.IsNull()) return false;
    const gp_Trsf trsf = location.Transformation();
    std::vector<int> ids(static_cast<size_t>(tri->NbNodes()), -1);
    auto new_vertex = [&](int node) {
      const gp_Pnt p = tri->Node(node).Transformed(trsf);
      mesh.vertices.push_back(Vec3{p.X(), p.Y(), p.Z()});
      return static_cast<int>(mesh.vertices.size()) - 1;
    };
    // Gives node (1-based) the shared id in `slot`, creating it from this face's node first.
    auto bind = [&](int node, int& slot) {
      if (node < 1 || node > tri->NbNodes()) return false;
      if (slot < 0) slot = new_vertex(node);
      int& id = ids[static_cast<size_t>(node - 1)];
      if (id >= 0 && id != slot) return false;  // one node, two B-rep entities
      id = slot;
      return true;
    };
    auto vertex_slot = [&](const TopoDS_Vertex& v) -> int& {
      const int index = vertices.Add(v);
      if (static_cast<size_t>(index) > vertex_id.size()) vertex_id.resize(index, -1);
      return vertex_id[static_cast<size_t>(index - 1)];
    };
    for (TopExp_Explorer e(face, TopAbs_EDGE); e.More(); e.Next()) {
      const TopoDS_Edge& edge = TopoDS::Edge(e.Current());
      const Handle(Poly_PolygonOnTriangulation)& polygon =
          BRep_Tool::PolygonOnTriangulation(edge, tri, location);
      if (polygon.IsNull() || polygon->NbNodes() < 2) return false;
      const int n = polygon->NbNodes();
      // The polygon runs in the edge's parameter order, from its FORWARD vertex.
      TopoDS_Vertex first, last;
      TopExp::Vertices(edge, first, last);
      if (first.IsNull() || last.IsNull()) return false;
      if (!bind(polygon->Node(1), vertex_slot(first))) return false;
      if (!bind(polygon->Node(n), vertex_slot(last))) return false;
      if (BRep_Tool::Degenerated(edge)) {
        // A pole or apex: every point of it is the one vertex.
        for (int k = 2; k < n; ++k) {
          if (!bind(polygon->Node(k), vertex_slot(first))) return false;
        }
        continue;
      }
      const int index = edges.Add(edge);
      if (static_cast<size_t>(index) > edge_ids.size()) edge_ids.resize(index);
      std::vector<int>& interior = edge_ids[static_cast<size_t>(index - 1)];
      if (interior.empty()) interior.assign(static_cast<size_t>(n - 2), -1);
      if (interior.size() != static_cast<size_t>(n - 2)) return false;
      for (int k = 2; k < n; ++k) {
        if (!bind(polygon->Node(k), interior[static_cast<size_t>(k - 2)])) return false;
      }
    }
    for (int node = 1; node <= tri->NbNodes(); ++node) {
      int& id = ids[static_cast<size_t>(node - 1)];
      if (id < 0) id = new_vertex(node);
    }
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (int i = 1; i <= tri->NbTriangles(); ++i) {
      int a = 0, b = 0, c = 0;
      tri->Triangle(i).Get(a, b, c);
      if (reversed) std::swap(b, c);
      const std::array<int, 3> t = {ids[static_cast<size_t>(a - 1)],
                                    ids[static_cast<size_t>(b - 1)],
                                    ids[static_cast<size_t>(c - 1)]};
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;  // collapsed at a pole
      mesh.triangles.push_back(t);
      face_of.push_back(face_number);
    }
  }
  return !mesh.triangles.empty();
}

// A segment of more than two triangles where the solid meets itself: voxels fused along an
// edge only (one B-rep edge of four faces), the coinciding seams of two tangent cylinders (one
// edge that is a seam of two faces), two faces of a sliver that BRepMesh triangulated alike.
// Its triangles are paired, each pair bounding one wedge of material: per face when every face
// there has one triangle on either side (seams, slivers: their pairs lie in almost the same
// plane), else by angle around the segment. Every pair but the first gets the segment's
// midpoint as a new vertex, and its two triangles are split at it: each segment then has two
// triangles, and the geometry is unchanged (the mesh still touches itself where the solid does).
using SegmentKey = std::uint64_t;

SegmentKey segment_key(int a, int b) {
  return static_cast<SegmentKey>(std::min(a, b)) << 32 | static_cast<SegmentKey>(std::max(a, b));
}

// True when triangle t runs a -> b (false: b -> a).
bool runs_forward(const std::array<int, 3>& t, int a, int b) {
  return (t[0] == a && t[1] == b) || (t[1] == a && t[2] == b) || (t[2] == a && t[0] == b);
}

// Pairs {a -> b triangle, b -> a triangle} bounding one wedge each, or empty when the
// triangles around the segment do not pair up.
std::vector<std::array<int, 2>> pair_triangles(const Mesh3& mesh, const std::vector<int>& face_of,
                                               const std::vector<int>& triangles, int a, int b) {
  std::vector<std::array<int, 2>> pairs;
  std::map<int, std::array<int, 2>> by_face;
  bool per_face = true;
  for (int t : triangles) {
    auto [slot, inserted] =
        by_face.try_emplace(face_of[static_cast<size_t>(t)], std::array<int, 2>{-1, -1});
    int& side = slot->second[runs_forward(mesh.triangles[static_cast<size_t>(t)], a, b) ? 0 : 1];
    per_face = per_face && side < 0;
    side = t;
  }
  for (const auto& [face, sides] : by_face) per_face = per_face && sides[0] >= 0 && sides[1] >= 0;
  if (per_face) {
    for (const auto& [face, sides] : by_face) pairs.push_back(sides);
    return pairs;
  }
  // Around the segment (direction d = b - a), a triangle a -> b has its outward normal turned
  // +90 degrees from the direction to its third corner, so its material lies at smaller
  // angles; a triangle b -> a has it at larger angles. In angular order, a wedge of material
  // runs from a b -> a triangle to the next, a -> b one.
  const Vec3& pa = mesh.vertices[static_cast<size_t>(a)];
  const Vec3& pb = mesh.vertices[static_cast<size_t>(b)];
  const double dx = pb.x - pa.x, dy = pb.y - pa.y, dz = pb.z - pa.z;
  // e1: perpendicular to d, from the coordinate axis least aligned with it; e2 = d x e1.
  double ex = 0, ey = 0, ez = 0;
  if (std::abs(dx) <= std::abs(dy) && std::abs(dx) <= std::abs(dz)) {
    ey = -dz, ez = dy;
  } else if (std::abs(dy) <= std::abs(dz)) {
    ex = dz, ez = -dx;
  } else {
    ex = -dy, ey = dx;
  }
  const double fx = dy * ez - dz * ey, fy = dz * ex - dx * ez, fz = dx * ey - dy * ex;
  std::vector<std::pair<double, int>> around;
  for (int t : triangles) {
    const auto& tr = mesh.triangles[static_cast<size_t>(t)];
    const int r = tr[0] != a && tr[0] != b ? tr[0] : (tr[1] != a && tr[1] != b ? tr[1] : tr[2]);
    const Vec3& pr = mesh.vertices[static_cast<size_t>(r)];
    const double wx = pr.x - pa.x, wy = pr.y - pa.y, wz = pr.z - pa.z;
    around.emplace_back(std::atan2(wx * fx + wy * fy + wz * fz, wx * ex + wy * ey + wz * ez), t);
  }
  std::sort(around.begin(), around.end());
  const size_t n = around.size();
  for (size_t k = 0; k < n; ++k) {
    const int t = around[k].second, next = around[(k + 1) % n].second;
    const bool t_forward = runs_forward(mesh.triangles[static_cast<size_t>(t)], a, b);
    const bool next_forward = runs_forward(mesh.triangles[static_cast<size_t>(next)], a, b);
    if (t_forward == next_forward) return {};  // not alternating: no consistent wedges
    if (!t_forward) pairs.push_back({next, t});
  }
  return pairs;
}

void split_segments_shared_by_faces(Mesh3& mesh, std::vector<int>& face_of) {
  // A pass splits every such segment whose triangles it has not touched yet; a triangle on
  // two of them waits for the next pass. A few passes suffice: each clears at least one.
  for (int pass = 0; pass < 8; ++pass) {
    std::unordered_map<SegmentKey, std::vector<int>> uses;
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tr = mesh.triangles[t];
      for (size_t e = 0; e < 3; ++e) {
        uses[segment_key(tr[e], tr[(e + 1) % 3])].push_back(static_cast<int>(t));
      }
    }
    std::vector<bool> touched(mesh.triangles.size(), false);
    bool changed = false;
    for (const auto& [segment, triangles] : uses) {
      if (triangles.size() <= 2 || triangles.size() % 2 != 0) continue;
      if (std::any_of(triangles.begin(), triangles.end(),
                      [&](int t) { return touched[static_cast<size_t>(t)]; })) {
        continue;
      }
      const int a = static_cast<int>(segment >> 32), b = static_cast<int>(segment & 0xffffffffU);
      const std::vector<std::array<int, 2>> pairs = pair_triangles(mesh, face_of, triangles, a, b);
      if (pairs.size() * 2 != triangles.size()) continue;
      const Vec3 pa = mesh.vertices[static_cast<size_t>(a)];
      const Vec3 pb = mesh.vertices[static_cast<size_t>(b)];
      for (size_t k = 1; k < pairs.size(); ++k) {
        const int m = static_cast<int>(mesh.vertices.size());
        mesh.vertices.push_back(
            Vec3{0.5 * (pa.x + pb.x), 0.5 * (pa.y + pb.y), 0.5 * (pa.z + pb.z)});
        for (int t : pairs[k]) {
          const std::array<int, 3> tr = mesh.triangles[static_cast<size_t>(t)];
          for (size_t e = 0; e < 3; ++e) {
            const int p = tr[e], q = tr[(e + 1) % 3], r = tr[(e + 2) % 3];
            if (segment_key(p, q) != segment) continue;
            mesh.triangles[static_cast<size_t>(t)] = {p, m, r};
            mesh.triangles.push_back({m, q, r});
            face_of.push_back(face_of[static_cast<size_t>(t)]);
            break;
          }
        }
      }
      for (int t : triangles) touched[static_cast<size_t>(t)] = true;
      changed = true;
    }
    if (!changed) return;
  }
}

double diagonal_of(const std::vector<Triangle>& triangles) {
  if (triangles.empty()) return 0.0;
  Vec3 lo = triangles[0][0], hi = lo;
  for (const Triangle& t : triangles) {
    for (const Vec3& p : t) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  }
  return std::sqrt((hi.x - lo.x) * (hi.x - lo.x) + (hi.y - lo.y) * (hi.y - lo.y) +
                   (hi.z - lo.z) * (hi.z - lo.z));
}

// Welds the points: exactly (tolerance 0) or those within `tolerance` of a first-seen
// representative (grid hashing; the 27 neighbouring cells cover every point within it).
// Triangles that collapse (two equal corners, e.g. at a pole) are dropped; face_of follows.
Mesh3 weld(const std::vector<Triangle>& triangles, const std::vector<int>& triangle_face,
           double tolerance, std::vector<int>& face_of) {
  Mesh3 mesh;
  face_of.clear();
  std::map<std::tuple<double, double, double>, int> exact;
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  auto cell_key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    // Hash of the cell's integer coordinates; collisions only cost extra distance checks.
    return static_cast<std::uint64_t>(i) * 73856093ULL ^
           static_cast<std::uint64_t>(j) * 19349663ULL ^
           static_cast<std::uint64_t>(k) * 83492791ULL;
  };
  auto index_of = [&](const Vec3& p) {
    if (tolerance <= 0.0) {
      const auto [it, inserted] =
          exact.try_emplace({p.x, p.y, p.z}, static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.push_back(p);
      return it->second;
    }
    const auto ci = static_cast<std::int64_t>(std::floor(p.x / tolerance));
    const auto cj = static_cast<std::int64_t>(std::floor(p.y / tolerance));
    const auto ck = static_cast<std::int64_t>(std::floor(p.z / tolerance));
    for (std::int64_t di = -1; di <= 1; ++di) {
      for (std::int64_t dj = -1; dj <= 1; ++dj) {
        for (std::int64_t dk = -1; dk <= 1; ++dk) {
          const auto found = grid.find(cell_key(ci + di, cj + dj, ck + dk));
          if (found == grid.end()) continue;
          for (int v : found->second) {
            const Vec3& q = mesh.vertices[static_cast<size_t>(v)];
            if (std::abs(q.x - p.x) <= tolerance && std::abs(q.y - p.y) <= tolerance &&
                std::abs(q.z - p.z) <= tolerance) {
              return v;
            }
          }
        }
      }
    }
    const int v = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(p);
    grid[cell_key(ci, cj, ck)].push_back(v);
    return v;
  };
  for (size_t i = 0; i < triangles.size(); ++i) {
    const Triangle& t = triangles[i];
    const std::array<int, 3> tri = {index_of(t[0]), index_of(t[1]), index_of(t[2])};
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
    mesh.triangles.push_back(tri);
    face_of.push_back(triangle_face[i]);
  }
  return mesh;
}

// Undirected edges not used exactly once in each direction: 0 for a closed, consistently
// oriented surface.
int open_edge_count(const Mesh3& mesh) {
  std::unordered_map<std::uint64_t, std::array<int, 2>> uses;
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      const int a = t[static_cast<size_t>(e)], b = t[static_cast<size_t>((e + 1) % 3)];
      const auto lo = static_cast<std::uint64_t>(std::min(a, b));
      const auto hi = static_cast<std::uint64_t>(std::max(a, b));
      ++uses[lo << 32 | hi][a < b ? 0 : 1];
    }
  }
  int open = 0;
  for (const auto& [edge, count] : uses) {
    if (count[0] != 1 || count[1] != 1) ++open;
  }
  return open;
}

double signed_volume(const Mesh3& mesh) {
  if (mesh.vertices.empty()) return 0.0;
  // Relative to a vertex of the mesh: keeps the products small for parts far from the origin.
  const Vec3 o = mesh.vertices.front();
  double six_v = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3& p = mesh.vertices[static_cast<size_t>(t[0])];
    const Vec3& q = mesh.vertices[static_cast<size_t>(t[1])];
    const Vec3& r = mesh.vertices[static_cast<size_t>(t[2])];
    const double ax = p.x - o.x, ay = p.y - o.y, az = p.z - o.z;
    const double bx = q.x - o.x, by = q.y - o.y, bz = q.z - o.z;
    const double cx = r.x - o.x, cy = r.y - o.y, cz = r.z - o.z;
    six_v += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
  }
  return six_v / 6.0;
}

}  // namespace

double choose_deflection(const std::vector<PartSource>& parts, double requested) {
  if (requested > 0.0) return requested;
  Bnd_Box box;
  for (const PartSource& part : parts) {
    for (const TopoDS_Shape& s : part.solids) BRepBndLib::Add(s, box, Standard_False);
  }
  if (box.IsVoid()) return kMinAutoDeflection;
  const double diagonal = std::sqrt(box.SquareExtent());
  return std::clamp(0.001 * diagonal, kMinAutoDeflection, kMaxAutoDeflection);
}

void mesh_parts(const std::vector<PartSource>& parts, double deflection,
                double angular_deflection) {
  TopoDS_Compound all;
  BRep_Builder builder;
  builder.MakeCompound(all);
  for (const PartSource& part : parts) {
    for (const TopoDS_Shape& s : part.solids) builder.Add(all, s);
  }
  // A BREP file may carry triangulations of unknown quality: mesh afresh with our deflection.
  // Instances of one prototype share their faces, so each prototype is meshed once.
  BRepTools::Clean(all);
  BRepMesh_IncrementalMesh mesher(all, deflection, Standard_False, angular_deflection,
                                  Standard_True);
  (void)mesher;
}

Mesh3 solid_to_mesh(const TopoDS_Shape& solid, const std::string& part_name,
                    std::vector<int>* faces) {
  Mesh3 mesh;
  std::vector<int> face_of;
  int open = -1;
  if (weld_by_topology(solid, mesh, face_of)) {
    open = open_edge_count(mesh);
    if (open != 0) {
      split_segments_shared_by_faces(mesh, face_of);
      open = open_edge_count(mesh);
    }
  }
  if (open != 0) {
    std::vector<int> triangle_face;
    const std::vector<Triangle> triangles = face_triangles(solid, part_name, triangle_face);
    const double diagonal = diagonal_of(triangles);
    for (const double tolerance : {0.0, 1e-9 * diagonal}) {
      if (tolerance == 0.0 && diagonal == 0.0) break;
      std::vector<int> welded_face_of;
      Mesh3 welded = weld(triangles, triangle_face, tolerance, welded_face_of);
      int welded_open = open_edge_count(welded);
      if (welded_open != 0) {
        split_segments_shared_by_faces(welded, welded_face_of);
        welded_open = open_edge_count(welded);
      }
      if (open < 0 || welded_open < open) {
        mesh = std::move(welded);
        face_of = std::move(welded_face_of);
        open = welded_open;
      }
      if (open == 0) break;
    }
  }
  if (open < 0) throw BadInputError("part " + part_name + ": the tessellation has no triangles");
  if (open != 0) {
    throw BadInputError("part " + part_name + ": tessellated mesh is not closed (" +
                        std::to_string(open) + " open edges)");
  }
  if (!(signed_volume(mesh) > 0.0)) {
    throw BadInputError("part " + part_name +
                        ": tessellated mesh has no positive volume (inside-out solid?)");
  }
  if (faces != nullptr) *faces = std::move(face_of);
  return mesh;
}

int count_faces(const TopoDS_Shape& shape) {
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  return faces.Extent();
}

}  // namespace tsep::occt::detail
