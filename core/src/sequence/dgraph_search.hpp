// C-space expansion (Chapter 3): the D-graph search over tuples of floorgraph nodes, one per
// pair of parts. Dimension-independent: a pair's floorgraph cells come as rows over the
// composite coordinates (dim per part), so 2D and 3D assemblies share this search unchanged.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "tsep/query.hpp"
#include "unbounded/exact_cell.hpp"

namespace tsep::detail {

// The floorgraph of one pair, embedded in composite space (3.3.2): every cell is a set of rows
// over the composite coordinates x (part p's coordinates at dim*p ... dim*p + dim - 1).
struct EmbeddedFloorgraph {
  int i = -1, j = -1;                            // the pair's parts
  std::vector<std::vector<ExactCellRow>> cells;  // rows of each cell
  std::vector<std::vector<int>> neighbors;       // cells that intersect (floorgraph edges)
  int initial = -1;                              // a cell containing the initial placement
  // The pair's configuration obstacle CO(i, j) as convex pieces over the composite coordinates:
  // each piece is {x : every row holds}, closed and bounded; only its interior (every row
  // strict) is forbidden. The free set is the complement of the union of the interiors, which
  // the cells cover. Used by the D-node reduction to prove that the pair cannot collide.
  std::vector<std::vector<ExactCellRow>> obstacle;
};

struct DgraphProblem {
  int parts = 0;
  int dim = 2;
  std::vector<char> fixed;                // held still (rows x_p = 0)
  std::vector<EmbeddedFloorgraph> pairs;  // one per pair of parts
  // Exact collision check of the straight motion between two composite placements (the
  // geometry's own test), used when a door point must be moved off its door cell onto a grid
  // of doubles; empty: such moves are not tried.
  std::function<bool(const QVector&, const QVector&)> segment_free;
  // Whether `obstacle` describes exactly what the cells avoid (false with a contact tolerance:
  // the cells are then dilated); the D-node reduction needs it.
  bool reducible = true;
  // --target: the search ends only at a D-node whose cell lets this part leave every other part
  // (goal_direction); -1: at the first unbounded one.
  int target = -1;
  // --before (A, B): only splits in which B stays with the fixed parts, or A leaves in a group of
  // its own, end the search (goal_direction).
  std::vector<std::pair<int, int>> before;
  // Waypoints in the relative interior of their door cells (most interior grid points) rather
  // than at vertices: plans that a bound on moving groups per step can cut into staircases.
  bool central_waypoints = false;
};

struct DgraphResult {
  enum class Status { kSeparable, kNotSeparable, kLimit } status = Status::kNotSeparable;
  std::string reason;  // kLimit: time_limit or cell_limit
  // kSeparable: the placements threaded through the door cells, waypoints[0] = 0 (the initial
  // placement), each consecutive pair inside one D-node cell, and the unbounded direction of the
  // last D-node's cell (a primitive integer vector: every row holds homogeneously), which the
  // last waypoint may follow forever.
  std::vector<QVector> waypoints;
  QVector direction;
  QueryStats stats;  // cells (T), door_tests (D), visited (V), unboundedness_tests, lp_solves
};

// Depth-first D-graph search (Table 3.1): from the D-node of the initial placement, every
// successor (one floorgraph node switched to a neighbour) not seen before whose door cell is
// non-empty is a new D-node, tested for unboundedness at once; the first unbounded one ends the
// search. Every door verdict is exact (a rational witness, or exact infeasibility), every cell
// verdict carries the certificate of the unboundedness test, so "not separable" is a proof that
// the free component of the initial placement is bounded. Limits give kLimit, never kNotSeparable.
// Waypoints are on the grid of multiples of 2^-40 below 2^12 (their differences are exact
// doubles), found exactly also in lower-dimensional doors (grid_point: implicit equalities and
// integer linear algebra); when an unbounded D-node has no such plan (a door that is a single
// non-dyadic point on every path found), the search goes on for another one, and InternalError
// is thrown if it ends without a plan (never kNotSeparable: the component is unbounded).
// QueryOptions::order chooses the order of expansion (3.5.1 A; the verdict never depends on
// it), QueryOptions::visited the visited store (5.2).
DgraphResult search_dgraph(const DgraphProblem& problem, const QueryOptions& options,
                           std::chrono::steady_clock::time_point start);

// For bench/sequence: the visited stores of the searches on this thread since the previous
// take: the largest number of bytes held at the end of a search, and, when timing is on (off by
// default: two clock reads per operation), the seconds spent in lookups and insertions and
// their number.
struct VisitedStoreReport {
  std::size_t bytes = 0;
  double seconds = 0.0;
  long operations = 0;
};
void time_visited_store(bool on);
VisitedStoreReport take_visited_store_report();

// The counts of two searches added (T, D, V, cell tests, LPs, entries, guard tests, re-added
// entries, subproblems; not the seconds): disassembly trees and decoupled searches.
QueryStats add_stats(QueryStats a, const QueryStats& b);

// The initial D-node reduced by triples (3.4.4.1): one entry per pair, its initial floorgraph
// cell, or -1 where the pair's constraints are implied by a guard's (the pair needs no edge in
// the D-node's graph, Fig. 6.10 b). Without reduction (a tolerance, fewer than three parts)
// every entry is present.
std::vector<int> initial_dnode(const DgraphProblem& problem);

}  // namespace tsep::detail
