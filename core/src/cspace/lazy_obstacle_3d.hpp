// The configuration obstacles of a 3D assembly's pairs built piece by piece, when a motion first
// needs them (Section 5.1): a relative motion is tested only against the pieces whose bounding
// box it meets, and a piece, once built, is kept for the rest of the query and for the scenes
// of its groups. The answers are those of the complete pair spaces (pair_space_3d.hpp), exactly:
// the same pieces, relaxed by the same tolerance, tested by the same strict clip.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "cspace/pair_space_3d.hpp"
#include "pair_rules.hpp"

namespace tsep::detail {

// A convex piece in doubles: vertices rounded to nearest, each facet normal scaled to a largest
// component of 1 with its offset scaled alike; ok is false when something is not finite (then
// no double filter is used for it).
struct ApproxPiece3 {
  bool ok = false;
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<double, 3>> normals;
  std::vector<double> offsets;
};
ApproxPiece3 approx_piece_3d(const ConvexPolyhedron3& piece);

class LazyObstacles3 {
 public:
  // The convex pieces of every part in the placement the relative positions are measured from,
  // and the contact tolerance every piece is relaxed by (>= 0).
  LazyObstacles3(std::vector<std::vector<ConvexPolyhedron3>> pieces, double tolerance);
  // The same with a tolerance per pair (i < j, upper_pair_index order of pair_rules.hpp; empty:
  // `tolerance` for every pair) and a clearance per pair (the same order; empty: none): the
  // pieces of part j of a pair (i, j) with clearance c > 0 are grown by the cube [-c, c]^3
  // (grow_pieces_3d) for that pair, whose tolerance must be 0.
  LazyObstacles3(std::vector<std::vector<ConvexPolyhedron3>> pieces,
                 std::vector<double> pair_tolerances, double tolerance,
                 std::vector<double> pair_clearances = {});

  int parts() const { return static_cast<int>(parts_.size()); }

  // Whether the relative motion x(t) = from + t dir of part i against part j (x = p_i - p_j,
  // i != j) enters the interior of CO(i, j) relaxed by the tolerance: for some t in [0, 1]
  // (ray false: the segment from `from` to from + dir) or some t > 0 (ray true; dir not zero).
  // Exact. `tick`, when set, is called after every piece built and every 64 pieces tested (it
  // may throw to stop).
  bool enters(int i, int j, const QPoint3& from, const QPoint3& dir, bool ray,
              const std::function<void()>& tick = {}) const;

  // The initial placement of pair (i, j), i < j, as build_pair_space_3d reports it: only i, j,
  // overlapping, overlap_depth, tolerance and clearance are set (obstacle stays empty). Only the
  // pieces whose open bounding boxes overlap can contain the origin; only those are built.
  PairSpace3 initial_overlap(int i, int j, const std::function<void()>& tick = {}) const;

  // Pieces built so far, pieces a box test culled, pieces the facet test spared.
  long built() const { return built_; }
  long culled() const { return culled_; }
  long spared() const { return spared_; }

 private:
  struct Box {
    std::array<double, 3> lo, hi;  // rounded outwards
  };
  // A part's pieces as the tests read them: exact, in doubles, their boxes and the part's.
  struct Side {
    std::vector<ConvexPolyhedron3> pieces;
    std::vector<ApproxPiece3> approx;
    std::vector<Box> boxes;
    Box part;
  };
  static Side side_of(std::vector<ConvexPolyhedron3> pieces);
  struct PairCache {
    // Per piece (a of part j, b of part i), index a * pieces_i + b: 0 not built, else 1 + the
    // index into `pieces`.
    std::vector<int> slot;
    std::vector<ObstaclePiece3> pieces;  // H-representation, offsets relaxed; no vertices
  };
  PairCache& pair_cache(int i, int j) const;
  bool built_piece(int i, int j, std::size_t a, std::size_t b) const;
  const ObstaclePiece3& piece(int i, int j, std::size_t a, std::size_t b,
                              const std::function<void()>& tick) const;
  // Keeps a built piece (relaxed) unless one is kept already; the one kept.
  const ObstaclePiece3& store(int i, int j, std::size_t a, std::size_t b,
                              ObstaclePiece3 relaxed) const;
  bool enters_ordered(int i, int j, const QPoint3& from, const QPoint3& dir, bool ray,
                      const std::function<void()>& tick) const;

  std::vector<Side> parts_;  // per part
  // Per pair (pair_slot) with a clearance, its part j grown by it; null for the others.
  std::vector<std::shared_ptr<const Side>> grown_;
  // Part j of pair (i, j), i < j, as the pair's obstacle is built from: grown or its own.
  const Side& frame(int i, int j) const {
    const std::shared_ptr<const Side>& g = grown_[pair_slot(i, j)];
    return g ? *g : parts_[j];
  }
  // The tolerance of pair (i, j), i < j.
  std::size_t pair_slot(int i, int j) const {
    return static_cast<std::size_t>(upper_pair_index(static_cast<int>(parts_.size()), i, j));
  }
  double tol(int i, int j) const { return tolerance_[pair_slot(i, j)]; }
  std::vector<double> tolerance_;  // per pair
  std::vector<double> clearance_;  // per pair, 0 for none
  std::vector<Q> tol_q_;
  double scale_ = 1.0;  // 1 + the largest |coordinate|: the culling margin's scale
  mutable std::vector<std::unique_ptr<PairCache>> cache_;  // (i, j), i < j, i * k + j
  mutable long built_ = 0, culled_ = 0, spared_ = 0;
};

}  // namespace tsep::detail
