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
  std::vector<Q> offsets;         // c_k (not relaxed: apply the tolerance with relaxed_offset)
  std::vector<double> norms_up;   // |a_k|_up (norm_up), cached for the relaxation
};

struct PairSpace2 {
  int i = -1, j = -1;  // relative position x = p_i - p_j (part i moves, part j is the frame)
  std::vector<ObstaclePiece2> obstacle;  // CO(i,j) = P_j (+) (-P_i), only its interior forbidden
  // separate(i,j): the closed set of directions u whose ray {t u : t > 0} never meets the
  // interior of CO (with the tolerance applied), as disjoint arcs sorted by the angle of
  // `from` (counterclockwise from (1,0)), endpoints as primitive integer vectors; empty when
  // every direction is blocked (and when overlapping). "Interior of CO" is the union of the
  // open pieces, int P_j (+) (-int P_i): the placements where the open parts meet. It can be
  // smaller than int(CO) by segments (a zero-clearance slot), which is the physics wanted.
  std::vector<DirectionArc> separating;
  // True when separate(i,j) is one arc of at most pi, a single direction, or empty: then
  // separate(i,j) u {0} is the convex cone {u : n.u >= 0 for every n in cone_normals} (the
  // dissertation's non-separated case, a conjunction). cone_normals[0] = perp(from) =
  // (-from.y, from.x), cone_normals[1] = (to.y, -to.x); a single direction d adds a third
  // normal d (the first two only confine u to the line of d); an empty separate(i,j) (every
  // direction blocked: the pair must keep its relative position) is the cone {0}, given by
  // the three normals (1,0), (-1,1), (-1,-1) (so also when overlapping: test that first).
  // False: more than pi, the full circle or several arcs, a union needing disjunctions
  // (cone_normals empty).
  bool convex = false;
  std::vector<QPoint2> cone_normals;
  // Initial overlap: the largest depth by which the origin lies inside an unrelaxed piece of
  // CO (the minimum over its edges of c_k / |a_k|), as a double, 0 when inside none.
  double overlap_depth = 0.0;
  // The origin lies strictly inside a relaxed piece (all c'_k > 0, exact): the placement is
  // invalid. Since |a|_up >= |a|, overlap_depth <= tolerance implies !overlapping; the converse
  // holds up to the rounding of the double depth.
  bool overlapping = false;
  int pieces_i = 0, pieces_j = 0;  // convex pieces of the two parts
  double tolerance = 0.0;          // the tol the pair space was built with
  // The clearance it was built with (PairRule::clearance): > 0, the obstacle is
  // P_j (+) [-c, c]^2 (+) (-P_i), and `overlapping` means closer than that.
  double clearance = 0.0;
};

// |a|_up: the smallest double >= the Euclidean norm of a (exactly: its square is compared in
// Q), so that tol * |a|_up never undercuts the true tol * |a|.
double norm_up(const QPoint2& a);

// The relaxed offset c - tol * |a|_up of the constraint a.x <= c (exact in Q).
Q relaxed_offset(const QPoint2& a, const Q& c, double tol);
Q relaxed_offset(const ObstaclePiece2& piece, int k, double tol);  // uses the cached norm

// conv(A (+) (-B)) = A (+) (-B) for convex A, B (counterclockwise, strictly convex): the
// obstacle piece of the pair (A of the frame part j, B of the moving part i), by merging the
// edge sequences by angle (exact, no collinear vertices in the result).
ObstaclePiece2 obstacle_piece_2d(const ConvexPolygon2& a, const ConvexPolygon2& b);

// CO(i,j) and separate(i,j) for parts i, j with convex pieces given. Tolerance tol >= 0
// relaxes every obstacle constraint a.x <= c to a.x <= c - tol * |a|_up (|a|_up: the Euclidean
// norm rounded up to a double, so the relaxed model stays rational and exact).
// touching_only: only the pieces whose closure contains the origin (the parts' pieces that touch
// at the placement), as for motions that only start: a piece the origin lies outside blocks no
// small motion, and a ray from a point of a convex piece meets its interior at once or never.
// clearance > 0 (a pair that must keep it, PairRule::clearance; tol must be 0 then): the
// pieces of P_j grown by the square [-c, c]^2 first (grow_pieces_2d).
PairSpace2 build_pair_space_2d(int i, int j, const std::vector<ConvexPolygon2>& pieces_i,
                               const std::vector<ConvexPolygon2>& pieces_j, double tol,
                               bool touching_only = false, double clearance = 0.0);

// Every piece grown by the square [-c, c]^2 (c > 0): its exact Minkowski sum with the square.
std::vector<ConvexPolygon2> grow_pieces_2d(const std::vector<ConvexPolygon2>& pieces, double c);

// Whether direction u lies in the closed set separate (exact). u must be non-zero (the zero
// vector is no direction: false).
bool direction_in(const std::vector<DirectionArc>& arcs, const QPoint2& u);

// Whether the segment {start + t (end - start) : 0 <= t <= 1} of relative motion avoids the
// interior {x : a_k.x < c'_k for every k} of every (relaxed) obstacle piece, exactly: the
// independent check used for plan verification (it shares only the pieces' H-representation
// with build_pair_space_2d).
bool segment_avoids_obstacle(const std::vector<ObstaclePiece2>& obstacle, const QPoint2& start,
                             const QPoint2& end, double tol);

}  // namespace tsep::detail
