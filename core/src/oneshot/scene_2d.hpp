// The pairwise data of a 2D assembly that every query shares: convex pieces of the parts and
// the configuration space of every pair (2.2.1).
#pragma once

#include <functional>

#include <vector>

#include "cspace/pair_space_2d.hpp"
#include "tsep/query.hpp"
#include "unbounded/exact_cell.hpp"

namespace tsep::detail {

struct Scene2 {
  int k = 0;                                        // parts
  std::vector<std::vector<ConvexPolygon2>> pieces;  // per part
  std::vector<PairSpace2> pairs;                    // (i, j), i < j, row by row
  std::vector<char> fixed;                          // held still
  double tolerance = 0.0;  // the contact tolerance of pairs without one of their own
  // The contact tolerance of each pair (pair_index order; Assembly::pair_rules), with which its
  // pair space is built; empty: `tolerance` for every pair.
  std::vector<double> pair_tolerance;
  // The clearance each pair must keep (pair_index order; PairRule::clearance), 0 for none;
  // empty: none does.
  std::vector<double> pair_clearance;
  // The sequence query's model of a tolerance: false, the floorgraph at tolerance 0 dilated by
  // the diamond (a placement is allowed when its penetration depth is at most the tolerance);
  // true, the floorgraph of the pieces relaxed one by one, as in 3D (every contact may be
  // penetrated by up to it: the overlap query's model, docs/overlap.md).
  bool per_piece = false;

  // Index of pair (i, j), i < j, in `pairs`.
  int pair_index(int i, int j) const { return i * k - i * (i + 1) / 2 + (j - i - 1); }
  double tolerance_of(int i, int j) const {
    return pair_tolerance.empty() ? tolerance : pair_tolerance[pair_index(i, j)];
  }
  double clearance_of(int i, int j) const {
    return pair_clearance.empty() ? 0.0 : pair_clearance[pair_index(i, j)];
  }
  const PairSpace2& pair(int i, int j) const { return pairs[pair_index(i, j)]; }
};

// The row n.(p_i - p_j) (sense t, right-hand side b) of a pair's constraint, embedded in the
// composite coordinates (p_q at 2q, 2q + 1): how pairwise constraints enter composite space
// (2.2.2, 3.2).
ExactCellRow pair_row_2d(int i, int j, const QPoint2& n, const Q& b, RowType t);

// The smallest power of two T >= 1 such that, from the placement `start` (per part), moving
// every part on by T times its velocity puts every pair with distinct velocities beyond its
// obstacle along their relative velocity (so moving on never brings them back).
double apart_scale_2d(const Scene2& scene, const std::vector<QPoint2>& start,
                      const std::vector<QPoint2>& velocities);

// Parts with equal velocities (exact), in part order; the resting group first.
std::vector<std::vector<int>> groups_by_velocity(const std::vector<QPoint2>& velocities);

// The pair spaces of every pair of sc.pieces (with sc.tolerance_of and sc.clearance_of the
// pair), replacing sc.pairs;
// when no part is fixed, the first one is held still (only relative motion matters). `tick` (may be
// empty) is called before each pair and may throw (BuildStopped) to stop.
void add_pair_spaces_2d(Scene2& sc, const std::function<void()>& tick = {});

// Pieces and pair spaces of a normalized 2D assembly. The file's fixed parts and
// options.extra_fixed are held still; when none is, the first part is (only relative motion
// matters). Throws BadInputError naming every overlapping pair with its depth.
Scene2 build_scene_2d(const Assembly& assembly, const QueryOptions& options);

// Single-handed (one subset along one direction) and m-handed one-shot separability
// (Chapter 2) on a scene. The result's plan is one step; velocities and hands are set.
QueryResult single_2d(const Assembly& assembly, const Scene2& scene, const QueryOptions& options);
QueryResult oneshot_2d(const Assembly& assembly, const Scene2& scene, const QueryOptions& options);

// Separability by any sequence of translations (Chapter 3, sequence/sequence_2d.cpp): the
// D-graph search over the pairs' floorgraphs; the plan goes through the door cells and out along
// the last cell's unbounded direction.
// options.query kExpand: the whole reachable component first, the cells tested after.
QueryResult sequence_2d(const Assembly& assembly, const Scene2& scene, const QueryOptions& options);

// Complete disassembly (sequence/disassemble_2d.cpp): sequence_2d, then recursively on every
// group from the placement the plan left it in; every plan of the tree verified exactly.
QueryResult disassemble_2d(const Assembly& assembly, const Scene2& scene,
                           const QueryOptions& options);

// Independent exact check of a plan (plan/verify_2d.cpp): along every step, the relative
// motion of every pair avoids the interior of its obstacle (with the tolerance), and after the
// last step parts of different groups are apart along the last step's relative directions.
// Returns an empty string when the plan is valid, else what is wrong.
std::string verify_plan_2d(const Scene2& scene, const QueryResult& result);

}  // namespace tsep::detail
