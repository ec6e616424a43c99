// Difference constraints (5.3): cells of assemblies of axis-parallel parts, whose every row is
// x_a - x_b >= c or x_a - x_b = c (or x_a >= c, x_a = c, x_a <= c), x_a and x_b coordinates of
// the same axis of two parts (composite coordinate dim * part + axis). Such a system is feasible
// iff its constraint graph has no negative cycle [53]; door tests add a few rows to the current
// D-node's feasible system, which an incremental shortest-path algorithm does in
// O(m + n log n) per row [54], and remove them again in O(1) each (5.3). The unboundedness test
// of Chapter 4 becomes reachability in the same graph.
//
// The graph: one vertex per composite coordinate plus one zero vertex per axis (the constant 0,
// for the rows with a single variable). A row x_a - x_b >= c is the edge a -> b of weight -c
// (x_b <= x_a - c); an equality row is two edges, a -> b of weight -c and b -> a of weight c.
// Edges never join two axes, so the system splits per axis without being split in memory.
// Everything is exact (Q): weights, potentials, witnesses, certificates. Rationals given must be
// canonical (GMP's rule for mpq operands; arithmetic results always are).
#pragma once

#include <optional>
#include <vector>

#include "exact/rational.hpp"
#include "tsep/cell.hpp"
#include "unbounded/exact_cell.hpp"

namespace tsep::detail {

// The constant 0 in a DiffRow (the axis's zero vertex).
inline constexpr int kConstant = -1;

// x_plus - x_minus >= c (kGreaterEqual) or = c (kEqual); plus and minus are composite coordinates
// of one axis, or kConstant for the value 0 (x_plus >= c has minus = kConstant). The given
// ExactCellRow equals `scale` times this row (scale > 0, so the same half-space or hyperplane).
// A row without variables (0 >= b) has plus = minus = kConstant; it lives on axis 0.
struct DiffRow {
  int plus = kConstant;
  int minus = kConstant;
  RowType type = RowType::kGreaterEqual;
  Q c = 0;
  Q scale = 1;
};

// The difference form of one row, or nullopt: after adding up repeated indices and dropping zero
// coefficients the row must have no entry, one entry, or two entries +a at i and -a at j
// (a != 0 any rational) with i % dim == j % dim. Divides through by |a|, exactly.
std::optional<DiffRow> as_difference_row(const ExactCellRow& row, int dim);
// The same for every row; nullopt as soon as one row is not a difference row.
std::optional<std::vector<DiffRow>> as_difference_rows(const std::vector<ExactCellRow>& rows,
                                                       int dim);

// One edge of a negative cycle: the row (index in the system) and the sign it is taken with
// (+1: as given; -1: an equality row negated, x_minus - x_plus >= -c).
struct CycleEdge {
  int row = -1;
  int sign = 1;
};

// A Farkas certificate on the given (unscaled) rows from a negative cycle: multiplier
// sign / scale for each cycle row (repeated rows added up), sorted by row. Summing
// multiplier * row gives 0 >= (a positive constant): sum lambda_i a_i = 0, sum lambda_i b_i > 0,
// lambda_i > 0 on >= rows. `rows` are the system's rows (DifferenceSystem::row).
std::vector<std::pair<int, Q>> cycle_multipliers(const std::vector<DiffRow>& rows,
                                                 const std::vector<CycleEdge>& cycle);

struct DifferenceCounters {
  long long rows_added = 0;
  long long repairs = 0;      // additions that violated the potential (a Dijkstra run)
  long long relaxations = 0;  // vertices settled by those runs
  long long negative_cycles = 0;
};

// An incremental system of difference rows over num_vars composite coordinates with dim axes.
// It keeps a potential (a feasible solution) while the rows are feasible; adding a row that
// violates it runs the Cotton-Maler / Ramalingam-Reps repair: Dijkstra on the reduced costs
// from the new edge's head, lowering potentials, which either restores feasibility or reaches
// the new edge's tail (a negative cycle through the new edge). Removing rows (rollback) keeps the
// potential feasible, so it costs nothing but the pops (5.3: deletion in constant time).
// Rows added while infeasible are stored but not processed: the system stays infeasible until a
// rollback removes the row that closed the cycle.
class DifferenceSystem {
 public:
  DifferenceSystem(int num_vars, int dim);

  int num_vars() const { return n_; }
  int dim() const { return dim_; }
  int num_rows() const { return static_cast<int>(rows_.size()); }
  const DiffRow& row(int i) const { return rows_[i]; }
  const std::vector<DiffRow>& rows() const { return rows_; }

  // Appends a row and returns its index. Coordinates outside [0, num_vars), or two coordinates
  // of different axes, throw InternalError.
  int add(const DiffRow& row);
  // as_difference_row + add for each row; false (nothing added) if some row is not a
  // difference row.
  bool add_rows(const std::vector<ExactCellRow>& rows);

  // Stack discipline: rollback(checkpoint()) removes every row added since. Cheap: O(rows
  // removed), the potential stays valid (fewer rows).
  int checkpoint() const { return num_rows(); }
  void rollback(int mark);

  // No negative cycle: the rows have a solution.
  bool feasible() const { return infeasible_row_ < 0; }

  // Feasible: a rational x satisfying every row exactly (entries are sums of the rows'
  // constants c). Throws InternalError when infeasible.
  QVector witness() const;

  // Infeasible: the negative cycle found, each edge once; summing sign * row over it gives
  // 0 >= -(cycle weight) > 0 (see cycle_multipliers). Empty when feasible.
  const std::vector<CycleEdge>& negative_cycle() const { return cycle_; }

  // A non-zero u with every row homogeneous (u_plus - u_minus >= 0 for >= rows, = 0 for = rows,
  // u of kConstant is 0): Definition 11's direction, so the cell is unbounded iff feasible() and
  // this is set (the recession cone does not depend on the constants; test feasible() first).
  // Entries in {-1, 0, 1}, a primitive integer vector, non-zero on one axis only: u = +1 on
  // the ancestors of the lowest coordinate not reachable from the axis's zero vertex (u_a >= u_b
  // along every edge a -> b), else u = -1 on the descendants of the lowest coordinate that
  // cannot reach it, trying axis 0 first. nullopt when every axis's graph (zero vertex included)
  // is strongly connected: the recession cone is {0} and the cell bounded.
  std::optional<QVector> unbounded_direction() const;

  const DifferenceCounters& counters() const { return counters_; }

 private:
  struct Edge {
    int from, to;
    Q w;  // x_to <= x_from + w
    int row, sign;
  };

  int vertex(int coordinate, int axis) const {
    return coordinate == kConstant ? n_ + axis : coordinate;
  }
  void push_edge(int from, int to, const Q& w, int row, int sign);
  // Adds the potential constraint of edge e; false (and cycle_ set) on a negative cycle.
  bool insert_edge(int e);
  // Vertices reachable from v forward (along edges) or backward, within v's axis.
  std::vector<char> reach(int v, bool forward) const;

  int n_, dim_;
  std::vector<DiffRow> rows_;
  std::vector<int> row_first_edge_;  // first edge of each row
  std::vector<Edge> edges_;
  std::vector<std::vector<int>> out_, in_;  // edge ids per vertex, in the order added
  QVector pi_;                              // potential: pi_to <= pi_from + w for every edge
  int infeasible_row_ = -1;                 // the row that closed cycle_, or -1
  std::vector<CycleEdge> cycle_;
  DifferenceCounters counters_;

  // Scratch of the repair (kept to avoid allocations): lowering gamma_ of each touched vertex.
  QVector gamma_;
  std::vector<int> pred_edge_;
  std::vector<char> settled_;
  std::vector<int> heap_, heap_pos_;
  std::vector<int> touched_;
  Q tmp_;
};

// The verdict of test_unboundedness_exact for a cell of difference rows, from the graph.
struct DifferenceCellResult {
  CellVerdict verdict = CellVerdict::kBounded;
  QVector point;                 // not kEmpty: a point of the cell (witness)
  QVector direction;             // kUnbounded: unbounded_direction()
  std::vector<CycleEdge> cycle;  // kEmpty: the negative cycle over cell.rows (indices)
  std::vector<DiffRow> rows;     // the difference form of cell.rows, for cycle_multipliers
};

// Definition 11 for a cell whose rows are all difference rows (dim axes): kEmpty with a negative
// cycle, else a point and kUnbounded with a direction, or kBounded (strong connectivity per
// axis: every coordinate is forced above and below by the zero vertex, a certificate in itself).
// nullopt when some row is not a difference row (then use test_unboundedness_exact).
std::optional<DifferenceCellResult> test_unboundedness_difference(const ExactCell& cell, int dim);

}  // namespace tsep::detail
