// Floorgraphs of 3D pairs (3.3.1 in space): closed convex cells that cover the free relative
// placements of a pair of parts, with their adjacency. Exact rationals; no CGAL.
#pragma once

#include <functional>
#include <vector>

#include "cspace/pair_space_3d.hpp"

namespace tsep::detail {

// A closed convex cell of relative placements x = p_i - p_j of a pair (i, j):
// {x : n.x >= c for every (n, c) in ge, n.x = c for every (n, c) in eq}. It may be unbounded or
// lower-dimensional (a facet between two touching pieces, an edge, a point: zero-clearance
// slots and contacts) but never empty.
struct FloorCell3 {
  struct Row {
    QPoint3 n;
    Q c;
  };
  std::vector<Row> ge;
  std::vector<Row> eq;
  bool bounded = true;
};

// The floorgraph of a pair: every placement whose parts' interiors do not meet (the complement
// of the union of the open obstacle pieces of PairSpace3) lies in some cell, and every cell lies
// in that complement, exactly. neighbors[a] lists, ascending, the cells b != a whose closed
// intersection with cell a is non-empty. A pair with no obstacle pieces gets one cell: R^3.
struct Floorgraph3 {
  std::vector<FloorCell3> cells;
  std::vector<std::vector<int>> neighbors;
};

// The stages after the binary space partition, for tests and comparisons; all on by default.
// grow: cells drop rows (equations become inequalities) while they stay free, so they overlap
// (a covering, 3.3.1). prune: cells contained in another cell are dropped. With both off the
// cells are the leaves of the partition (full-dimensional leaves have disjoint interiors; the
// lower-dimensional ones lie on the boundaries of pieces, only where no full-dimensional leaf
// covers them).
struct Floorgraph3Options {
  bool grow = true;
  bool prune = true;
  // Called once per region of the partition, per grown cell and per cell compared while
  // pruning; it may throw to stop the construction (a time limit, a cancel).
  std::function<void()> tick;
};

// Builds the floorgraph of a pair space (its pieces as given: relaxed by the pair's tolerance,
// the cells cover the relaxed model's free placements exactly). The partition:
// a region R with no piece whose interior meets R is a cell; otherwise R is split by the facet
// plane of such a piece that cuts R and straddles the fewest of them, both closed halves in
// turn; when no facet plane of those pieces cuts R, R lies inside each of them, and its free
// points lie on their boundaries: once the full-dimensional cells are known (and grown), the
// recursion goes on in R's intersections with the facet planes of one of them that those cells
// do not cover (this is how the lower-dimensional cells of zero-clearance contacts arise). Every
// test is exact: intervals for axis-parallel rows, else a confirmed LP.
Floorgraph3 build_floorgraph_3d(const PairSpace3& pair,
                                const Floorgraph3Options& options = Floorgraph3Options{});

// Whether the cell contains x (exact; x canonical, as arithmetic results are).
bool cell_contains(const FloorCell3& cell, const QPoint3& x);

// The cells containing x, ascending (empty when x is not free).
std::vector<int> cells_containing(const Floorgraph3& graph, const QPoint3& x);

}  // namespace tsep::detail
