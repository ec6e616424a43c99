// Self-intersection test of closed triangle meshes (CGAL Polygon_mesh_processing), in its own
// translation unit. It runs on Epick: its predicates are exact and the input needs no
// construction. (Convex decomposition is bsp_decomposition_3d.cpp, without CGAL.)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <iterator>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "geometry/convex_pieces_3d.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

// The mesh as a Surface_mesh; UnsupportedError when a face cannot be added (a vertex with two
// fans, which split_pinches has split already, or an edge of more than two triangles, which the
// mesh checks have refused already).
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

// Each non-manifold vertex (two or more fans of triangles meeting only there: two solids of one
// part touching at a corner, a B-rep vertex where two faces pinch) split into one copy per fan,
// which Surface_mesh can hold; origin[k] is the input vertex of vertex k. Expects a mesh whose
// every edge is in exactly two triangles (validated before).
Mesh3 split_pinches(const Mesh3& mesh, std::vector<int>& origin) {
  const std::size_t nv = mesh.vertices.size();
  origin.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) origin[v] = static_cast<int>(v);
  // Triangle corners per vertex: (triangle, corner).
  std::vector<std::vector<std::pair<std::size_t, int>>> corners(nv);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int c = 0; c < 3; ++c)
      corners[static_cast<std::size_t>(mesh.triangles[t][c])].push_back({t, c});
  }
  Mesh3 out = mesh;
  for (std::size_t v = 0; v < nv; ++v) {
    const auto& around = corners[v];
    if (around.size() < 2) continue;
    // Fans: corners joined when their triangles share an edge (v, w).
    std::vector<std::size_t> parent(around.size());
    for (std::size_t k = 0; k < parent.size(); ++k) parent[k] = k;
    auto find = [&](std::size_t k) {
      while (parent[k] != k) k = parent[k] = parent[parent[k]];
      return k;
    };
    std::map<int, std::size_t> first_with;  // neighbour w -> a corner whose triangle has (v, w)
    for (std::size_t k = 0; k < around.size(); ++k) {
      const auto& tri = mesh.triangles[around[k].first];
      for (const int w : {tri[(around[k].second + 1) % 3], tri[(around[k].second + 2) % 3]}) {
        const auto [it, fresh] = first_with.emplace(w, k);
        if (!fresh) parent[find(k)] = find(it->second);
      }
    }
    std::map<std::size_t, int> copy_of_fan;
    for (std::size_t k = 0; k < around.size(); ++k) {
      const std::size_t fan = find(k);
      if (copy_of_fan.empty()) copy_of_fan[fan] = static_cast<int>(v);  // the first keeps v
      auto it = copy_of_fan.find(fan);
      if (it == copy_of_fan.end()) {
        out.vertices.push_back(mesh.vertices[v]);
        origin.push_back(static_cast<int>(v));
        it = copy_of_fan.emplace(fan, static_cast<int>(out.vertices.size()) - 1).first;
      }
      out.triangles[around[k].first][around[k].second] = it->second;
    }
  }
  return out;
}

}  // namespace

bool mesh_self_intersects_3d(const Mesh3& mesh, const std::string& what,
                             std::pair<int, int>* pair) {
  using SM = CGAL::Surface_mesh<Epick::Point_3>;
  std::vector<int> origin;
  const Mesh3 split = split_pinches(mesh, origin);
  const SM sm = to_surface_mesh<Epick>(split, what);
  if (!CGAL::Polygon_mesh_processing::does_self_intersect(sm)) return false;
  const bool pinched = split.vertices.size() != mesh.vertices.size();
  if (pair == nullptr && !pinched) return true;
  // Every pair: for the message, and where the mesh has pinches, to tell the copies of a pinch
  // vertex, which touch and are reported, from real intersections. Face k is triangle k (added
  // in order, none failed).
  std::vector<std::pair<SM::Face_index, SM::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(sm, std::back_inserter(pairs));
  std::pair<int, int> first{-1, -1};
  for (const auto& [f, g] : pairs) {
    std::pair<int, int> p{static_cast<int>(f.idx()), static_cast<int>(g.idx())};
    if (p.first > p.second) std::swap(p.first, p.second);
    const auto& a = split.triangles[static_cast<std::size_t>(p.first)];
    const auto& b = split.triangles[static_cast<std::size_t>(p.second)];
    // Copies of one input vertex in both, never the same vertex: they meet at that point, and
    // the question is whether they meet anywhere else. The two alone, that vertex shared, as
    // a mesh of two faces (a manifold one) answer it.
    int copies = 0;
    bool shares_index = false;
    for (const int i : a) {
      for (const int j : b) {
        shares_index = shares_index || i == j;
        copies +=
            i != j && origin[static_cast<std::size_t>(i)] == origin[static_cast<std::size_t>(j)];
      }
    }
    if (copies == 1 && !shares_index) {
      SM two;
      std::map<int, SM::Vertex_index> vs;
      auto vertex = [&](int i) {
        const int o = origin[static_cast<std::size_t>(i)];
        auto it = vs.find(o);
        if (it == vs.end()) {
          const Vec3& v = mesh.vertices[static_cast<std::size_t>(o)];
          it = vs.emplace(o, two.add_vertex({v.x, v.y, v.z})).first;
        }
        return it->second;
      };
      const bool built =
          two.add_face(vertex(a[0]), vertex(a[1]), vertex(a[2])) != SM::null_face() &&
          two.add_face(vertex(b[0]), vertex(b[1]), vertex(b[2])) != SM::null_face();
      if (built && !CGAL::Polygon_mesh_processing::does_self_intersect(two)) continue;
    }
    if (first.first < 0 || p < first) first = p;
  }
  if (first.first < 0) return false;
  if (pair != nullptr) *pair = first;
  return true;
}

}  // namespace tsep::detail
