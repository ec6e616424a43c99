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

// The floorgraph g of a pair at tolerance 0 dilated by the diamond K = {|k_x| + |k_y| <= tol}
// (tol > 0; tol = 0 returns g): cell k of the result is cell k of g (+) K, exactly, with the
// same indices. The sound model of a contact tolerance: a placement is allowed iff its
// penetration depth dist(x, F) <= tol (F: the free set at tolerance 0), and every point of a
// dilated cell is within |k|_2 <= |k|_1 <= tol of its cell, so of F. K is inscribed in the disk
// of radius tol (rational, unlike the disk): conservative, it allows the full tol along the
// axes but only tol/sqrt(2) diagonally. (Relaxing each convex obstacle piece separately instead
// is not sound: an overlap straddling two pieces can be deeper than tol.) Rows: the cell's
// normals and K's four (+-1, +-1), each at offset min over the cell of n.x - tol max(|n_x|, |n_y|)
// (normals unbounded below on the cell give no row; an equation gives two rows); the minima
// are taken exactly over the cell's vertices and recession rays. bounded, the adjacency
// (exact) and the drawing vertices are recomputed. Every dilated cell is 2D.
Floorgraph2 dilate_floorgraph_2d(const Floorgraph2& g, const Q& tol);

// A start cell for a placement x in no cell of dilated (the dilation of base by tol) but within
// Euclidean distance tol of F: the segment from x to a nearest point f of the cells of base
// (exact: a vertex or a projection on a row's line; every point of the segment is within
// |x - f| <= tol of F), appended to dilated with its adjacency. Returns true when x already lies
// in a cell or the segment was added; false when dist(x, F) > tol (x overlaps beyond the
// tolerance), leaving dilated unchanged.
bool add_start_cell_2d(Floorgraph2& dilated, const Floorgraph2& base, const QPoint2& x,
                       const Q& tol);

// Whether the cell contains x (exact).
bool cell_contains(const FloorCell2& cell, const QPoint2& x);

// The cells containing x, ascending (empty when x is not free).
std::vector<int> cells_containing(const Floorgraph2& graph, const QPoint2& x);

}  // namespace tsep::detail
