// Convex decomposition of 2D parts (CGAL inside geometry/*.cpp only).
#pragma once

#include <vector>

#include "exact/rational.hpp"
#include "tsep/assembly.hpp"

namespace tsep::detail {

struct QPoint2 {
  Q x, y;
};

// A convex polygon with exact vertices in counterclockwise order, no three consecutive
// collinear, at least 3 vertices (non-zero area).
struct ConvexPolygon2 {
  std::vector<QPoint2> vertices;
};

// The part's set (union of its regions, holes excluded) as a union of convex polygons whose
// interiors are disjoint and whose vertices are input vertices (no new coordinates: they stay
// exact doubles). Few, large pieces: a triangulation of each region merged greedily while the
// union stays convex (Hertel-Mehlhorn). Expects a normalized part (normalize_assembly).
std::vector<ConvexPolygon2> convex_pieces_2d(const Part& part);

}  // namespace tsep::detail
