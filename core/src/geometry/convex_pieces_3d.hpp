// Convex pieces of 3D parts and exact convex hulls in 3D (CGAL inside geometry/*.cpp only).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "exact/rational.hpp"
#include "tsep/assembly.hpp"

namespace tsep::detail {

struct QPoint3 {
  Q x, y, z;
};

// A convex polyhedron with volume, exact: {x : normals[k] . x <= offsets[k] for every k}, one
// inequality per facet (coplanar triangles of the hull merged, so each facet appears once).
// Normals are outward primitive integer vectors (equal planes compare equal), vertices are the
// extreme points only, each once, sorted lexicographically; facets are sorted by their normal.
struct ConvexPolyhedron3 {
  std::vector<QPoint3> vertices;
  std::vector<QPoint3> normals;  // a_k
  std::vector<Q> offsets;        // c_k = a_k . v for every vertex v of facet k
};

// The exact convex hull of points (CGAL convex_hull_3 on an exact rational kernel), or nullopt
// when the points span no volume (all coplanar, fewer than 4 distinct points).
std::optional<ConvexPolyhedron3> convex_hull_3d(const std::vector<QPoint3>& points);

// The exact volume of a convex polyhedron (the sum of the tetrahedra from an interior point to
// its hull triangles).
Q volume_3d(const ConvexPolyhedron3& piece);

// The part's set as convex polyhedra: one per box of `boxes3` (its 8 corners), one per entry of
// `convex_pieces` (the hull of its vertices), and for a mesh the cells of bsp_decomposition_3d,
// one for a convex mesh; their volumes must add up to the mesh volume exactly, else
// InternalError. Input doubles are taken exactly. BadInputError
// naming the part and the piece index when a piece has no volume (flat box, coplanar vertices)
// or a coordinate is not finite; for a mesh naming the part and the first defect: index out of
// range, zero-area triangle, open edge, inconsistent orientation, inward-facing normals
// (negative volume), self-intersection. A mesh of several connected components that each
// enclose a positive volume is a union of solids (they may touch or overlap, as boxes and
// pieces may): each is checked and decomposed on its own ("(solid k)" in messages); a component
// of negative volume (a cavity's inner shell) keeps the mesh whole.
std::vector<ConvexPolyhedron3> convex_pieces_3d(const Part& part);
// The same; `tick` (may be empty) is called during a mesh's decomposition and may throw to stop.
std::vector<ConvexPolyhedron3> convex_pieces_3d(const Part& part,
                                                const std::function<void()>& tick);

// The connected components of a mesh (triangles sharing a vertex), each with its own vertex
// numbering, in the order of their first triangles; the mesh whole when an index is out of range
// (the mesh checks report it).
std::vector<Mesh3> mesh_components_3d(const Mesh3& mesh);

// The mesh checks of convex_pieces_3d alone, with the same errors (nothing for other parts):
// cheap next to the decomposition (sorting the edges, CGAL's self-intersection test), so that
// a bad mesh of the last part is reported before the others are decomposed.
void validate_part_3d(const Part& part);

// Implemented in mesh_self_intersection_3d.cpp, on a mesh that convex_pieces_3d
// has validated; `what` prefixes error messages. A non-manifold vertex (fans of triangles that
// meet only there) is fine: its fans are tested as touching there only.
// Whether two triangles meet other than in their shared vertices and edges (CGAL
// Polygon_mesh_processing::does_self_intersect, exact predicates); when they do, the pair of
// triangle indices that comes first (the smaller index first) in *pair (when not null).
bool mesh_self_intersects_3d(const Mesh3& mesh, const std::string& what,
                             std::pair<int, int>* pair = nullptr);
// Convex pieces that tile the solid of a validated mesh, by binary space partition along the
// triangles' planes (bsp_decomposition_3d.cpp; exact, no CGAL), and *volume (when not null)
// their total volume. `tick` (may be empty) is called once per cell and may throw to stop.
std::vector<ConvexPolyhedron3> bsp_decomposition_3d(const Mesh3& mesh,
                                                    const std::function<void()>& tick, Q* volume);

}  // namespace tsep::detail
