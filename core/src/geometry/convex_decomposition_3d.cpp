// Exact convex decomposition and self-intersection test of closed triangle meshes: the only
// Nef-polyhedron translation unit (TOOLCHAIN.md: convex_decomposition_3 costs about 90 s to
// compile), so it compiles once and nothing else includes these headers.
//
// Exactness: the mesh vertices are doubles, so Epeck holds them exactly; the decomposition's
// new vertices (intersections of the mesh planes) are exact rationals in Epeck's exact kernel,
// which with CGAL_USE_GMPXX is mpq_class. Self-intersection runs on Epick: its predicates are
// exact and the input needs no construction.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_decomposition_3.h>

#include <string>
#include <vector>

#include "geometry/convex_pieces_3d.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {
namespace {

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Nef = CGAL::Nef_polyhedron_3<Epeck>;

Q to_q(const mpq_class& x) { return x; }
[[maybe_unused]] Q to_q(const CGAL::Gmpq& x) { return Q(x.mpq()); }

QPoint3 to_qpoint(const Epeck::Point_3& p) {
  return {to_q(CGAL::exact(p.x())), to_q(CGAL::exact(p.y())), to_q(CGAL::exact(p.z()))};
}

// The mesh as a Surface_mesh; UnsupportedError when a vertex is non-manifold (two fans of
// triangles meeting only there), which Surface_mesh cannot represent.
template <class Kernel>
CGAL::Surface_mesh<typename Kernel::Point_3> to_surface_mesh(const Mesh3& mesh,
                                                             const std::string& what) {
  using SM = CGAL::Surface_mesh<typename Kernel::Point_3>;
  SM sm;
  std::vector<typename SM::Vertex_index> vs;
  vs.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) vs.push_back(sm.add_vertex({v.x, v.y, v.z}));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    if (sm.add_face(vs[tri[0]], vs[tri[1]], vs[tri[2]]) == SM::null_face())
      throw UnsupportedError(what + ": triangle " + std::to_string(t) +
                             " makes a non-manifold vertex or edge (not supported)");
  }
  return sm;
}

// Collects the vertices of one shell of the Nef polyhedron.
struct VertexCollector {
  std::vector<QPoint3>* out;
  void visit(Nef::Vertex_const_handle v) { out->push_back(to_qpoint(v->point())); }
  void visit(Nef::Halfedge_const_handle) {}
  void visit(Nef::Halffacet_const_handle) {}
  void visit(Nef::SHalfedge_const_handle) {}
  void visit(Nef::SHalfloop_const_handle) {}
  void visit(Nef::SFace_const_handle) {}
};

}  // namespace

bool mesh_self_intersects_3d(const Mesh3& mesh, const std::string& what) {
  return CGAL::Polygon_mesh_processing::does_self_intersect(to_surface_mesh<Epick>(mesh, what));
}

std::vector<std::vector<QPoint3>> convex_decomposition_3d(const Mesh3& mesh,
                                                          const std::string& what) {
  const auto sm = to_surface_mesh<Epeck>(mesh, what);
  Nef nef(sm);
  CGAL::convex_decomposition_3(nef);
  std::vector<std::vector<QPoint3>> out;
  // The first volume is the unbounded outer one; unmarked volumes are outside the part.
  auto c = nef.volumes_begin();
  for (++c; c != nef.volumes_end(); ++c) {
    if (!c->mark()) continue;
    std::vector<QPoint3> points;
    VertexCollector collector{&points};
    for (auto sh = c->shells_begin(); sh != c->shells_end(); ++sh)
      nef.visit_shell_objects(Nef::SFace_const_handle(sh), collector);
    out.push_back(std::move(points));
  }
  return out;
}

}  // namespace tsep::detail
