// Convex pieces of 3D parts and exact convex hulls in 3D (CGAL inside geometry/*.cpp only).
#pragma once

#include <optional>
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

// The part's set as convex polyhedra: one per box of `boxes3` (its 8 corners), one per entry of
// `convex_pieces` (the hull of its vertices). Input doubles are taken exactly. BadInputError
// naming the part and the piece index when a piece has no volume (flat box, coplanar vertices)
// or a coordinate is not finite; UnsupportedError for a mesh (needs a convex decomposition).
std::vector<ConvexPolyhedron3> convex_pieces_3d(const Part& part);

}  // namespace tsep::detail
