// Pairwise configuration obstacles of 3D parts (2.2.7, 5.1): CO(i,j) as a union of convex
// polyhedra, exact, relaxed by the contact tolerance. The 3D counterpart of pair_space_2d.hpp
// (separating directions: separate_3d.hpp).
#pragma once

#include <functional>
#include <optional>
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
  // CO(i,j) = P_j (+) (-P_i), every piece relaxed by `tolerance` (relax_obstacle_piece_3d).
  // Piece (a, b) for piece a of P_j and b of P_i, in the order a * pieces_i + b; at tolerance 0
  // that is its index, with a tolerance the pieces relaxed away are left out. Only the interior
  // (the union of the open pieces) is forbidden: touching is allowed.
  std::vector<ObstaclePiece3> obstacle;
  int pieces_i = 0, pieces_j = 0;  // convex pieces of the two parts
  // The origin lies strictly inside some relaxed piece (every c'_k > 0, exact): the initial
  // placement is invalid.
  bool overlapping = false;
  // The largest depth by which the origin lies inside an unrelaxed piece: max over pieces
  // containing it strictly of min_k c_k / |a_k|, rounded up to a double (exactly: c_k over |a_k|
  // rounded down), 0 when inside none. Since the relaxation uses |a|_up >= |a|, overlap_depth <=
  // tolerance implies !overlapping; the converse holds up to the roundings of |a|.
  double overlap_depth = 0.0;
  double tolerance = 0.0;  // the tol the pair space was built with
  // The clearance it was built with (PairRule::clearance): > 0, the obstacle is
  // P_j (+) [-c, c]^3 (+) (-P_i), and `overlapping` means closer than that.
  double clearance = 0.0;
};

// conv(A (+) (-B)) for convex polyhedra A (of the frame part j) and B (of the moving part i),
// exact (the hull of the vertex differences).
ObstaclePiece3 obstacle_piece_3d(const ConvexPolyhedron3& a, const ConvexPolyhedron3& b);

// |a|_up: the smallest double >= the Euclidean norm of a (exact: sqrt_up), as norm_up in 2D.
// std::overflow_error when the norm is beyond the doubles.
double norm_up_3d(const QPoint3& a);
// |a|_down: the largest double <= the Euclidean norm of a (exact: sqrt_down).
double norm_down_3d(const QPoint3& a);
// The same bounds as exact rationals, for vectors of any magnitude: the integer normals of pieces
// whose vertices mix magnitudes far apart (1 and 1e-300) have entries beyond the doubles. a is
// scaled by a power of two so that its largest entry is near 1, its norm bounded there as above,
// and the bound scaled back exactly: within the doubles, the same value as norm_up_3d.
Q norm_up_3d_q(const QPoint3& a);
Q norm_down_3d_q(const QPoint3& a);

// The piece relaxed by a contact tolerance tol >= 0: every constraint a_k.x <= c_k becomes
// a_k.x <= c'_k = c_k - tol * |a_k|_up (an exact rational model that never relaxes less than
// tol * |a_k|), with the exact vertices of the relaxed polytope and only the constraints that
// are still facets (a facet can shrink to an edge or a vertex, or vanish); nullopt when the
// relaxed polytope has no interior (empty or flat: it blocks nothing). Normals keep their
// order, vertices are sorted. tol == 0 returns the piece unchanged.
std::optional<ObstaclePiece3> relax_obstacle_piece_3d(const ObstaclePiece3& piece, double tol);

// The relaxation's half-spaces only: every offset c_k lowered to c_k - tol * |a_k|_up, the
// normals kept, vertices dropped. The open set {x : a_k.x < c'_k} is that of
// relax_obstacle_piece_3d (empty when that returns nullopt), without the polar dual's hull:
// what the segment and ray tests need (LazyObstacles3).
void relax_offsets_3d(ObstaclePiece3& piece, double tol);

// How deep the origin lies in the unrelaxed piece, as PairSpace3::overlap_depth counts it: the
// distance to the nearest facet plane rounded up when every c_k > 0, else 0.
double origin_depth_3d(const ObstaclePiece3& piece);

// CO(i,j) for parts i, j with convex pieces given, each piece relaxed by the contact tolerance
// tol >= 0 on its own (relax_obstacle_piece_3d; BadInputError for a negative or non-finite tol).
// As in 2D, parts may then overlap by up to tol per pair of convex pieces; an overlap spread
// over several pieces can be deeper in the union.
// `tick`, when set, is called after every pair of pieces: it may throw to stop a long build.
// clearance > 0 (a pair that must keep it, PairRule::clearance; tol must be 0 then): the
// pieces of P_j grown by the cube [-c, c]^3 first (grow_pieces_3d).
PairSpace3 build_pair_space_3d(int i, int j, const std::vector<ConvexPolyhedron3>& pieces_i,
                               const std::vector<ConvexPolyhedron3>& pieces_j, double tol = 0.0,
                               const std::function<void()>& tick = {}, double clearance = 0.0);

// Every piece grown by the cube [-c, c]^3 (c > 0): its exact Minkowski sum with the cube (the
// hull of the vertices moved to the cube's corners).
std::vector<ConvexPolyhedron3> grow_pieces_3d(const std::vector<ConvexPolyhedron3>& pieces,
                                              double c);

// Whether the segment {start + t (end - start) : 0 <= t <= 1} of relative motion avoids the
// interior {x : a_k.x < c_k for every k} of every obstacle piece, exactly (touching a facet,
// edge or vertex counts as avoiding). The independent check for plan verification: it uses
// only the pieces' H-representation (relaxed by the pair's tolerance when built with one).
bool segment_avoids_obstacle_3d(const std::vector<ObstaclePiece3>& obstacle, const QPoint3& start,
                                const QPoint3& end);

// BadInputError naming every pair (at most 10 listed) that is `overlapping` (exact, with the
// tolerance the pairs were built with: `tolerance`, given for the message), with its depth in
// the assembly's units.
void throw_if_overlapping_3d(const Assembly& assembly, const std::vector<PairSpace3>& pairs,
                             double tolerance);

}  // namespace tsep::detail
