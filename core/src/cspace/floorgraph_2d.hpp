// Floorgraphs of 2D pairs (3.3.1): closed convex cells that cover the free relative placements
// of a pair of parts, with their adjacency. Exact rationals; no CGAL.
#pragma once

#include <vector>

#include "cspace/pair_space_2d.hpp"

namespace tsep::detail {

// A closed convex cell of relative placements x = p_i - p_j of a pair (i, j):
// {x : n.x >= c for every (n, c) in ge, n.x = c for every (n, c) in eq}. It may be unbounded,
// lower-dimensional (a segment or a point: zero-clearance slots and contacts) but never empty.
struct FloorCell2 {
  struct Row {
    QPoint2 n;
    Q c;
  };
  std::vector<Row> ge;
  std::vector<Row> eq;
  bool bounded = true;
  // For drawing only: the cell's vertices counterclockwise, unbounded cells clipped to a box
  // around the obstacle; a segment or a point has 2 or 1 vertices.
  std::vector<QPoint2> vertices;
};

// The floorgraph of a pair: every placement whose parts' interiors do not meet (the complement
// of the union of the open, relaxed obstacle pieces of PairSpace2) lies in some cell, and every
// cell lies in that complement, exactly. neighbors[a] lists, ascending, the cells b != a whose
// (closed) intersection with cell a is non-empty.
struct Floorgraph2 {
  std::vector<FloorCell2> cells;
  std::vector<std::vector<int>> neighbors;
};

// Builds the floorgraph of a pair space (its obstacle pieces, relaxed by its tolerance). Few,
// large cells, which may overlap (a covering). A pair with no obstacle pieces gets one cell:
// the whole plane.
Floorgraph2 build_floorgraph_2d(const PairSpace2& pair);

// The stages after the slab decomposition and its Hertel-Mehlhorn merge, for tests and
// comparisons; all on by default. grow: cells drop rows (vertical walls first) while they stay
// free, so they overlap (a covering, 3.3.1). prune: cells covered by the union of the others are
// dropped. shrink: overlapping cells give up parts the others cover, so that they meet mostly on
// boundaries again (fewer neighbours). With all off the cells are the merged slab partition
// (disjoint interiors).
struct Floorgraph2Options {
  bool grow = true;
  bool prune = true;
  bool shrink = true;
};
Floorgraph2 build_floorgraph_2d(const PairSpace2& pair, const Floorgraph2Options& options);

// Whether the cell contains x (exact).
bool cell_contains(const FloorCell2& cell, const QPoint2& x);

// The cells containing x, ascending (empty when x is not free).
std::vector<int> cells_containing(const Floorgraph2& graph, const QPoint2& x);

}  // namespace tsep::detail
