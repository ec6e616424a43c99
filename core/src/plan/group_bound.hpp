// A bound on the number of moving groups per plan step (--max-groups, 3.5.1 "user-defined
// constraints"), for the plans of the sequence search in 2D and 3D. A step moves a group of
// parts for every distinct non-zero translation vector; a step with more groups than the bound
// is rewritten as a staircase of steps that move at most the bound's number of groups each.
#pragma once

#include <chrono>
#include <functional>
#include <string>

#include "tsep/query.hpp"
#include "unbounded/exact_cell.hpp"

namespace tsep::detail {

// What the rewriting needs of the geometry, on composite placements (part p's coordinates at
// dim*p ... dim*p + dim - 1, translations from the initial placement).
struct GroupBoundGeometry {
  int parts = 0;
  int dim = 2;
  // Exact: the straight motion from one placement to the other is free of collisions.
  std::function<bool(const QVector& from, const QVector& to)> segment_free;
  // A scale T >= 1 after which, from `start`, every pair with distinct velocities in `vel` lies
  // beyond its obstacle along its relative velocity (apart_scale_2d / apart_scale_3d).
  std::function<double(const QVector& start, const QVector& vel)> apart_scale;
  // The independent verification of a whole plan ("" when it holds): the final judge of every
  // rewritten plan.
  std::function<std::string(const QueryResult& result)> verify;
  // True when the query must stop (time limit, cancel).
  std::function<bool()> stop;
  // Exact, optional: no step with at most max_groups groups can even start from the initial
  // placement (the one-shot query on the pieces that touch there: single-handed for one group,
  // the fewest hands for more). Then no plan within the bound exists at all.
  std::function<bool(int max_groups)> locked;
};

// The pieces the parts touch at the initial placement decide which motions can start; the
// single query (one group) or the fewest hands (oneshot) on them, for GroupBoundGeometry::locked.
// `local`: the one-shot result on a scene of the touching pieces only.
bool locked_by_contacts(const QueryResult& local, int max_groups);
// The options of that one-shot query: single for one group, oneshot with the fewest hands for
// more; no target, precedence or bound (a motion that cannot start serves no goal).
QueryOptions contact_query_options(const QueryOptions& options, int max_groups);

// The number of moving groups of a step: its distinct non-zero translation vectors.
int moving_groups(const PlanStep& step);

enum class GroupBound {
  kHolds,      // every step already moves at most max_groups groups: result unchanged
  kRewritten,  // result.plan and result.groups rewritten, verified by geometry.verify
  kNotFound,   // no staircase within the bound was found: result unchanged
  kStopped,    // geometry.stop() said so: result unchanged
};

// Rewrites the plan of a separable result so that every step moves at most max_groups (>= 1)
// groups. A finite step with more is replaced by its groups moved one chunk of at most
// max_groups groups after the other (every order of the groups is tried, up to a budget), then,
// when none is free, by its two halves rewritten in turn (up to 2^6 pieces). The last step
// (the one that takes the groups apart) becomes chunks moved by their translations and a last
// chunk that leaves along its own velocity, scaled anew. Every motion is checked exactly, and
// the whole plan by geometry.verify. Sound, not complete: kNotFound does not mean that no plan
// within the bound exists.
GroupBound bound_moving_groups(QueryResult& result, int max_groups,
                               const GroupBoundGeometry& geometry);

// QueryOptions::max_groups applied to a query's result (sequence and expand): a separable
// result whose plan cannot be rewritten within the bound becomes not_separable when
// geometry.locked proves that no bounded step can start, else undecided with the reason
// "group_bound" (no plan within the bound was found, none is excluded either); the query's time
// limit and progress callback stop the rewriting ("time_limit", "cancelled"). geometry.stop is
// set here. Without a bound, or for other verdicts, nothing changes.
void apply_group_bound(QueryResult& result, const QueryOptions& options,
                       GroupBoundGeometry geometry, std::chrono::steady_clock::time_point start);

}  // namespace tsep::detail
