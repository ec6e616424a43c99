// Shapes and exact helpers shared by the 3D geometry, pair-space and floorgraph tests.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cspace/pair_space_3d.hpp"
#include "geometry/convex_pieces_3d.hpp"
#include "tsep/assembly.hpp"

namespace tsep::detail::test {

// A part that is the union of the hulls of the given vertex sets.
inline Part pieces_part(std::vector<ConvexPiece3> pieces, std::string name = "p") {
  Part p;
  p.name = std::move(name);
  p.kind = GeometryKind::kConvexPieces;
  p.convex_pieces = std::move(pieces);
  return p;
}

inline Part box_part(std::vector<Box3> boxes, std::string name = "p") {
  Part p;
  p.name = std::move(name);
  p.kind = GeometryKind::kBoxes;
  p.boxes3 = std::move(boxes);
  return p;
}

inline Box3 box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return {{x0, y0, z0}, {x1, y1, z1}};
}

// Part i moves relative to the fixed part j.
inline PairSpace3 pair_of(const Part& i, const Part& j) {
  return build_pair_space_3d(0, 1, convex_pieces_3d(i), convex_pieces_3d(j));
}

inline Q dot3(const QPoint3& a, const QPoint3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

}  // namespace tsep::detail::test
