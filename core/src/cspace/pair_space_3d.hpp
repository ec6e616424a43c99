// Pairwise configuration obstacles of 3D parts (2.2.7, 5.1): CO(i,j) as a union of convex
// polyhedra, exact. The 3D counterpart of pair_space_2d.hpp (no separating directions yet).
#pragma once

#include <vector>

#include "exact/rational.hpp"
#include "geometry/convex_pieces_3d.hpp"
#include "tsep/assembly.hpp"

namespace tsep::detail {

// One convex piece of CO: {x : a_k . x <= c_k for every k}, a_k outward primitive integer
// normals (one per facet, coplanar triangles merged), exact; vertices are the extreme points.
// Built from a piece A of P_j and B of P_i as conv(A (+) (-B)) = conv{a - b}.
struct ObstaclePiece3 {
  std::vector<QPoint3> vertices;
  std::vector<QPoint3> normals;  // a_k
  std::vector<Q> offsets;        // c_k
};

struct PairSpace3 {
  int i = -1, j = -1;  // relative position x = p_i - p_j (part i moves, part j is the frame)
  // CO(i,j) = P_j (+) (-P_i), piece (a, b) at index a * pieces_i + b for piece a of P_j and b of
  // P_i. Only the interior (the union of the open pieces) is forbidden: touching is allowed.
  std::vector<ObstaclePiece3> obstacle;
  int pieces_i = 0, pieces_j = 0;  // convex pieces of the two parts
  // The origin lies strictly inside some piece (every c_k > 0, exact): the initial placement
  // has the open parts overlapping.
  bool overlapping = false;
  // The largest depth by which the origin lies inside a piece: max over pieces containing it
  // strictly of min_k c_k / |a_k|, as a double; 0 when inside none.
  double overlap_depth = 0.0;
};

// conv(A (+) (-B)) for convex polyhedra A (of the frame part j) and B (of the moving part i),
// exact (the hull of the vertex differences).
ObstaclePiece3 obstacle_piece_3d(const ConvexPolyhedron3& a, const ConvexPolyhedron3& b);

// CO(i,j) for parts i, j with convex pieces given (tolerance 0: no relaxation yet).
PairSpace3 build_pair_space_3d(int i, int j, const std::vector<ConvexPolyhedron3>& pieces_i,
                               const std::vector<ConvexPolyhedron3>& pieces_j);

// Whether the segment {start + t (end - start) : 0 <= t <= 1} of relative motion avoids the
// interior {x : a_k.x < c_k for every k} of every obstacle piece, exactly (touching a facet,
// edge or vertex counts as avoiding). The independent check for plan verification: it uses
// only the pieces' H-representation.
bool segment_avoids_obstacle_3d(const std::vector<ObstaclePiece3>& obstacle, const QPoint3& start,
                                const QPoint3& end);

// The checks every 3D query starts with: each part's geometry (convex_pieces_3d: meshes
// validated and decomposed), then the initial placement: BadInputError naming every pair that
// overlaps by more than the assembly's tolerance (depths in its units, at most 10 listed).
void check_assembly_3d(const Assembly& assembly);

// BadInputError naming every pair (at most 10 listed) whose initial overlap depth exceeds the
// tolerance, in the assembly's units.
void throw_if_overlapping_3d(const Assembly& assembly, const std::vector<PairSpace3>& pairs,
                             double tolerance);

}  // namespace tsep::detail
