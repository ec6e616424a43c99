// The pairwise data of a 3D assembly that the 3D queries share: convex pieces of the parts and
// the configuration obstacle of every pair (2.2.7), the counterpart of oneshot/scene_2d.hpp.
#pragma once

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cspace/floorgraph_3d.hpp"
#include "cspace/lazy_obstacle_3d.hpp"
#include "cspace/pair_space_3d.hpp"
#include "limits.hpp"
#include "pair_rules.hpp"
#include "tsep/query.hpp"
#include "unbounded/exact_cell.hpp"

namespace tsep::detail {

// The floorgraphs of the pairs of a root assembly, built when a query first needs them and
// shared by the scenes of its groups (a disassembly tree), which see them translated.
struct FloorgraphCache {
  int k = 0;  // parts of the root
  std::vector<std::optional<Floorgraph3>> pairs;
};

struct Scene3 {
  int k = 0;                                           // parts
  std::vector<std::vector<ConvexPolyhedron3>> pieces;  // per part
  // (i, j), i < j, row by row. The scenes of a disassembly's groups build them only when a
  // query needs them (ensure_pair_spaces_3d): the grid search and the verification of its plans
  // do without (pairs_built false).
  mutable std::vector<PairSpace3> pairs;
  mutable bool pairs_built = true;
  std::vector<char> fixed;  // held still
  // Part p is part root[p] of the root assembly translated by offset[p]; its pairs' floorgraphs
  // are the root's, translated (cache).
  std::vector<int> root;
  std::vector<QPoint3> offset;
  std::shared_ptr<FloorgraphCache> cache;
  // The root's pair obstacles piece by piece (cspace/lazy_obstacle_3d.hpp), shared by the
  // scenes of its groups: what the straight motions, their plans' verification and the initial
  // overlap check use while `pairs` are not built (scene_motion_enters_3d).
  std::shared_ptr<const LazyObstacles3> lazy;
  // The contact tolerance every pair space is relaxed by (the query's, else the assembly's),
  // unless the pair has its own (Assembly::pair_rules): root_tolerance holds every root pair's
  // (upper_pair_index order over the root's parts), null when no pair has its own.
  double tolerance = 0.0;
  std::shared_ptr<const std::vector<double>> root_tolerance;
  double tolerance_of(int i, int j) const {
    if (!root_tolerance) return tolerance;
    return (*root_tolerance)[upper_pair_index(cache->k, std::min(root[i], root[j]),
                                              std::max(root[i], root[j]))];
  }
  // The clearance each root pair must keep (PairRule::clearance; the same order), null when no
  // pair has one. The lazy pieces are built with it.
  std::shared_ptr<const std::vector<double>> root_clearance;
  double clearance_of(int i, int j) const {
    if (!root_clearance) return 0.0;
    return (*root_clearance)[upper_pair_index(cache->k, std::min(root[i], root[j]),
                                              std::max(root[i], root[j]))];
  }
  // Called while pair spaces are built (ensure_pair_spaces_3d): throws BuildStopped when the
  // query's time limit passes or its progress callback cancels, so that a model too large to
  // prepare ends undecided instead of running on. Empty: no limit.
  mutable std::function<void()> build_tick;

  int pair_index(int i, int j) const { return i * k - i * (i + 1) / 2 + (j - i - 1); }
  const PairSpace3& pair(int i, int j) const { return pairs[pair_index(i, j)]; }
};

// The build_tick of a query's options: throws BuildStopped once the time limit has passed
// (counted from `start`, by default this call) or the progress callback cancels; empty when
// neither is set.
std::function<void()> build_tick_3d(
    const QueryOptions& options,
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now());

// The row n.(p_i - p_j) (sense t, right-hand side b) in the composite coordinates (p_q at 3q,
// 3q + 1, 3q + 2).
ExactCellRow pair_row_3d(int i, int j, const QPoint3& n, const Q& b, RowType t);

// Whether the relative motion x(t) = from + t dir of part i against part j (x = p_i - p_j in
// the scene's coordinates, i != j) enters the interior of their obstacle, t in [0, 1] (ray
// false) or t > 0 (ray true), exactly, on the lazy pieces (the answer of the pair spaces).
// `limited`: building lazy pieces calls the scene's build_tick (a search; a plan's verification is
// not cut short).
bool scene_motion_enters_3d(const Scene3& scene, int i, int j, const QPoint3& from,
                            const QPoint3& dir, bool ray, bool limited = false);

// The smallest power of two T >= 1 such that, from `start`, moving every part on by T times its
// velocity puts every pair with distinct velocities beyond its obstacle along their relative
// velocity (so moving on never brings them back). Without pair spaces (pairs_built false) the
// obstacle is bounded by the parts' own piece vertices, CO(i, j) inside
// conv(P_j) (+) (-conv(P_i)), as verify_plan_3d then checks it.
double apart_scale_3d(const Scene3& scene, const std::vector<QPoint3>& start,
                      const std::vector<QPoint3>& velocities);

// Parts with equal velocities (exact), in part order; the resting group first.
std::vector<std::vector<int>> groups_by_velocity_3d(const std::vector<QPoint3>& velocities);

// The pair spaces of every pair of sc.pieces, replacing sc.pairs; when no part is fixed, the
// first one is held still (only relative motion matters).
void add_pair_spaces_3d(Scene3& sc);

// When no part of the scene is fixed, the first one is held still.
void hold_first_if_none_fixed_3d(Scene3& sc);

// sc.pairs built now if they were left for later (pairs_built false).
void ensure_pair_spaces_3d(const Scene3& sc);

// Pieces and pair spaces of a normalized 3D assembly (its fixed parts and options.extra_fixed
// held still), with the contact tolerance of the options (>= 0), else the assembly's: every
// obstacle piece relaxed by it (build_pair_space_3d). BadInputError for bad geometry
// (convex_pieces_3d) and for every pair that overlaps initially beyond the tolerance (the
// origin strictly inside a relaxed piece).
Scene3 build_scene_3d(const Assembly& assembly, const QueryOptions& options);

// The floorgraph of pair (i, j) of the scene: the root pair's (built on first use) translated
// by the parts' offsets. Exactly what build_floorgraph_3d would give for the translated pair.
// `tick`, when set, is called while a floorgraph is built and may throw (BuildStopped) to stop;
// nothing is cached then.
Floorgraph3 scene_floorgraph_3d(const Scene3& scene, int i, int j,
                                const std::function<void()>& tick = {});

// Single-handed (one subset along one direction) and m-handed one-shot separability of polyhedra
// (2.2.7, oneshot/oneshot_3d.cpp). The result's plan is one step; velocities and hands are set.
QueryResult single_3d(const Assembly& assembly, const Scene3& scene, const QueryOptions& options);
QueryResult oneshot_3d(const Assembly& assembly, const Scene3& scene, const QueryOptions& options);

// One subset of parts straight out for ever along one of the six axis directions or of the
// pieces' most frequent facet normals (the single query's first candidates), on the lazy
// pieces: the single query's result when one is found, an undecided one when a limit was hit,
// else nullopt (which proves nothing).
std::optional<QueryResult> straight_removal_3d(const Assembly& assembly, const Scene3& scene,
                                               const QueryOptions& options);

// Separability by sequences of translations (Chapter 3) in 3D: the pairs' floorgraphs
// (cspace/floorgraph_3d.hpp) and the D-graph search of the 2D query, unchanged.
// options.query kExpand: the whole reachable component first.
QueryResult sequence_3d(const Assembly& assembly, const Scene3& scene, const QueryOptions& options);

// QueryResult::axis_blocking of a 3D answer that is not separable (single, sequence,
// disassemble; the others are left alone), on the lazy pieces of `root`, the scene the query ran
// on: for disassemble the first group of the tree that stayed together, in its placement there.
// With a time limit it may take a tenth of that (at least 1 s) more, else it is left empty.
void add_axis_blocking_3d(const Assembly& assembly, const Scene3& root, const QueryOptions& options,
                          QueryResult& result);

// Complete disassembly in 3D (sequence/disassembler.hpp).
QueryResult disassemble_3d(const Assembly& assembly, const Scene3& scene,
                           const QueryOptions& options);

// Independent exact check of a 3D plan (plan/verify_3d.cpp), as verify_plan_2d: along every
// step the relative motion of every pair avoids the interior of its obstacle, and after the last
// step parts of different groups are apart along the last step's relative directions. Empty
// when valid, else what is wrong.
std::string verify_plan_3d(const Scene3& scene, const QueryResult& result);

}  // namespace tsep::detail
