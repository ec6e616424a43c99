// Pairwise configuration spaces of 2D parts (3.2, 2.2.1): the obstacle CO(i,j) as a union of
// convex pieces, and the set separate(i,j) of one-shot separating directions.
#pragma once

#include <vector>

#include "exact/rational.hpp"
#include "geometry/convex_pieces_2d.hpp"

namespace tsep::detail {

// A closed arc of directions on the circle, counterclockwise from `from` to `to` (both
// non-zero, exact, not normalised). full == true: every direction (from/to unused).
// An arc may span more than pi; from == to (same direction) with !full is a single direction.
struct DirectionArc {
  QPoint2 from, to;
  bool full = false;
};

// One convex piece of CO: {x : a_k . x <= c_k for every k} (outward normals a_k, exact),
// with its vertices for drawing and distances. Built from a piece A of P_j and B of P_i as
// conv(A (+) (-B)).
struct ObstaclePiece2 {
  std::vector<QPoint2> vertices;  // counterclockwise
  std::vector<QPoint2> normals;   // a_k, one per edge (edge k from vertex k to k+1)
  std::vector<Q> offsets;         // c_k
};

struct PairSpace2 {
  int i = -1, j = -1;  // relative position x = p_i - p_j (part i moves, part j is the frame)
  std::vector<ObstaclePiece2> obstacle;  // CO(i,j) = P_j (+) (-P_i), only its interior forbidden
  // separate(i,j): the closed set of directions u whose ray {t u : t > 0} never meets the
  // interior of CO (with the tolerance applied), as disjoint arcs sorted by angle; empty when
  // every direction is blocked.
  std::vector<DirectionArc> separating;
  // True when separate(i,j) is one arc of at most pi (or a single direction): then it is the
  // convex cone {u : n1.u >= 0, n2.u >= 0} given by cone_normals (the dissertation's
  // non-separated case, a conjunction). False: a union needing disjunctions.
  bool convex = false;
  QPoint2 cone_normals[2];
  // Initial overlap: the largest depth by which the origin lies inside a piece of CO (the
  // minimum over its edges of c_k / |a_k|), as a double; <= tolerance means valid.
  double overlap_depth = 0.0;
  bool overlapping = false;  // overlap_depth > tolerance (decided exactly)
  int pieces_i = 0, pieces_j = 0;  // convex pieces of the two parts
};

// CO(i,j) and separate(i,j) for parts i, j with convex pieces given. Tolerance tol >= 0
// relaxes every obstacle constraint a.x <= c to a.x <= c - tol * |a|_up (|a|_up: the Euclidean
// norm rounded up to a double, so the relaxed model stays rational and exact).
PairSpace2 build_pair_space_2d(int i, int j, const std::vector<ConvexPolygon2>& pieces_i,
                               const std::vector<ConvexPolygon2>& pieces_j, double tol);

// Whether direction u lies in the closed set separate (exact).
bool direction_in(const std::vector<DirectionArc>& arcs, const QPoint2& u);

// Whether the segment {t d : 0 <= t <= 1} of relative motion avoids the interior of every
// (relaxed) obstacle piece, exactly: the independent check used for plan verification.
bool segment_avoids_obstacle(const std::vector<ObstaclePiece2>& obstacle, const QPoint2& start,
                             const QPoint2& end, double tol);

}  // namespace tsep::detail
