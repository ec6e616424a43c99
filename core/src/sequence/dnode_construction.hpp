// D-node reduction by construction (3.4.4.2): instead of eliminating redundant constraints from
// a complete D-node, a cell around a given placement of a 2D assembly is built from scratch,
// adding constraint hyperplanes (or whole floorgraph cells) only for the pairs of parts that the
// cell built so far does not keep apart. Orders CF, CH and RH of 6.3.4 (Tables 6.5, 6.6).
#pragma once

#include <vector>

#include "cspace/floorgraph_2d.hpp"
#include "oneshot/scene_2d.hpp"
#include "unbounded/exact_cell.hpp"

namespace tsep::detail {

// The order in which constraints enter the cell (6.3.4).
enum class ConstructionOrder {
  kClosestFace,        // CF: the obstacle facet (as a segment) closest to the placement first
  kClosestHyperplane,  // CH: the facet whose supporting line is closest to the placement first
  kRandom,             // RH: pairs (pieces) in random order, a random valid facet each
};

struct ConstructionOptions {
  ConstructionOrder order = ConstructionOrder::kClosestHyperplane;
  unsigned seed = 0;  // kRandom: the same seed gives the same cell
  // true: every safety verdict exact (a rational witness, or an exact Farkas certificate).
  // false: the float simplex's verdict alone (for timing comparisons in bench/construction).
  bool exact = true;
};

struct ConstructionStats {
  long safety_tests = 0;     // (pair, piece) tests
  long chain_proofs = 0;     // of these, proved safe by a chain of one direction (no LP)
  long lp_tests = 0;         // of these, decided by LPs (the others: row graph or chain)
  long lp_solves = 0;        // simplex calls, the certificate LPs included
  long exact_fallbacks = 0;  // verdicts that needed the LP facade's exact witness, exact
                             // Farkas or exact simplex (the cheap proofs did not settle them)
};

// A cell of composite space (part p's (x, y) at 2p, 2p + 1) around a placement: every point of
// it keeps every pair of parts out of the interior of its configuration obstacle.
struct ConstructedCell {
  int dimension = 0;                     // 2k
  std::vector<ExactCellRow> fixed_rows;  // x_p = placement_p for the fixed parts
  // The constraints in the order added: hyperplane mode, one row per constraint (a facet of an
  // obstacle piece, n.(p_i - p_j) >= c with the placement on its outer side); floorgraph mode,
  // the rows of every added floorgraph cell.
  std::vector<ExactCellRow> rows;
  std::vector<int> pair_of_row;   // index into scene.pairs
  std::vector<int> piece_of_row;  // the obstacle piece whose facet it is; -1 in floorgraph mode
  std::vector<int> needed_pairs;  // pairs that contributed rows, in the order they did
  // Floorgraph mode: per pair, the floorgraph cell added (containing the placement) or -1 where
  // the pair was already safe (the reduced D-node tuple a search stores). Empty otherwise.
  std::vector<int> tuple;
  ConstructionStats stats;

  ExactCell cell() const;  // fixed rows and constraint rows
};

// Hyperplane mode (6.3.4): starting with no constraint, the (pair, piece) units in the order's
// sequence are tested against the cell so far; an unsafe one (a point of the cell puts the
// pair's relative position p_i - p_j in the open piece) gets one facet row of its piece (the
// order's closest valid facet, or a random valid one), after which it is safe. Each unit is
// tested once, so convex parts give at most k(k-1)/2 rows. `placement` has 2k entries,
// displacements from the assembly's placement (zero: the assembly as given). Throws
// BadInputError when a pair overlaps there, std::invalid_argument on a wrong size. The pieces
// are taken with the scene's tolerance relaxation (their interiors are what is forbidden).
ConstructedCell construct_cell_2d(const Scene2& scene, const QVector& placement,
                                  const ConstructionOptions& options);
ConstructedCell construct_cell_2d(const Scene2& scene, const QVector& placement,
                                  ConstructionOrder order, unsigned seed = 0);

// Floorgraph mode (3.4.4.2): pairs in the order of their closest valid facet (CF or CH
// distance) or at random; a pair the cell so far does not keep safe (some piece unsafe) gets
// the whole cell of its floorgraph that contains its relative position (the first such cell),
// so each pair is tested once (O(k^2) tests) and the result is a reduced D-node tuple.
// `floorgraphs`: one per scene pair (build_floorgraph_2d); empty: built here.
ConstructedCell construct_floorgraph_node_2d(const Scene2& scene,
                                             const std::vector<Floorgraph2>& floorgraphs,
                                             const QVector& placement,
                                             const ConstructionOptions& options);

}  // namespace tsep::detail
