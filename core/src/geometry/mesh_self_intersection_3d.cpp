// Self-intersection test of closed triangle meshes (CGAL Polygon_mesh_processing), in its own
// translation unit. It runs on Epick: its predicates are exact and the input needs no
// construction. (Convex decomposition is bsp_decomposition_3d.cpp, without CGAL.)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "geometry/convex_pieces_3d.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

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

}  // namespace

bool mesh_self_intersects_3d(const Mesh3& mesh, const std::string& what,
                             std::pair<int, int>* pair) {
  using SM = CGAL::Surface_mesh<Epick::Point_3>;
  const SM sm = to_surface_mesh<Epick>(mesh, what);
  if (!CGAL::Polygon_mesh_processing::does_self_intersect(sm)) return false;
  if (pair != nullptr) {
    // Every pair only now, for the message: face k is triangle k (added in order, none failed).
    std::vector<std::pair<SM::Face_index, SM::Face_index>> pairs;
    CGAL::Polygon_mesh_processing::self_intersections(sm, std::back_inserter(pairs));
    *pair = {-1, -1};
    for (const auto& [f, g] : pairs) {
      std::pair<int, int> p{static_cast<int>(f.idx()), static_cast<int>(g.idx())};
      if (p.first > p.second) std::swap(p.first, p.second);
      if (pair->first < 0 || p < *pair) *pair = p;
    }
  }
  return true;
}

}  // namespace tsep::detail
