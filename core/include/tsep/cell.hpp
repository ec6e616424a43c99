// Convex cells {x : a_i.x >= b_i, a_j.x = b_j} and linear unboundedness testing (Chapter 4).
#pragma once

#include <string>
#include <vector>

namespace tsep {

enum class RowType { kGreaterEqual, kEqual };

// One constraint a.x >= b or a.x = b, dense.
struct CellRow {
  std::vector<double> a;
  double b = 0.0;
  RowType type = RowType::kGreaterEqual;
};

// A cell in R^dimension, given by its rows (an H-representation). Coefficients are finite
// doubles, taken as exact binary rationals.
struct Cell {
  int dimension = 0;
  std::vector<CellRow> rows;
};

enum class UnboundedMethod {
  kNew,     // Table 4.1: rank of the homogeneous system, then one feasibility test
  kSimple,  // Section 4.1.2: feasibility of {A x >= 0, +-e_i.x = 1} for i = 1..d (up to 2d LPs)
};

enum class CellVerdict { kUnbounded, kBounded, kEmpty };

struct UnboundedOptions {
  UnboundedMethod method = UnboundedMethod::kNew;
  // Re-check the answer exactly (certificate in rational arithmetic). Always on for answers a
  // user sees; the benchmark may switch it off to time the float algorithm alone.
  bool exact_check = true;
};

struct UnboundedStats {
  int lp_solves = 0;           // LPs solved (emptiness test and certificate LPs included)
  int feasibility_tests = 0;   // feasibility tests of the homogeneous system (simple: up to 2d)
  int decided_by_step = 0;     // new: 1 (rank), 2 (a_sum = 0) or 3 (feasibility); simple: 0
  int rank = -1;               // rank of the homogeneous system, when computed
  double seconds = 0.0;        // whole test, certificate included
  double seconds_rank = 0.0;   // new: step 1
  double seconds_lp = 0.0;     // LP solves of the method
  double seconds_exact = 0.0;  // exact certificate
};

struct UnboundedResult {
  CellVerdict verdict = CellVerdict::kBounded;
  // Unbounded: a non-zero u with a.u >= 0 for every >= row and a.u = 0 for every = row.
  // direction_exact is the exact u as a primitive integer vector (decimal strings); direction
  // holds the same vector as doubles, scaled so that its largest entry is +-1 unless the integers
  // are exactly representable, in which case they are given as they are (direction_is_exact).
  std::vector<double> direction;
  std::vector<std::string> direction_exact;
  bool direction_is_exact = false;
  // A point of the cell (not empty): doubles nearest to the exact witness.
  std::vector<double> point;
  // The verdict's certificate was re-checked in exact arithmetic.
  bool verified = false;
  UnboundedStats stats;
};

// Checks the cell: every row has `dimension` finite coefficients, dimension >= 1.
// Throws BadInputError naming the row otherwise.
void validate_cell(const Cell& cell);

// Decides whether the cell is empty, bounded or unbounded, with a direction when unbounded.
// Table 4.1 (new) or Section 4.1.2 (simple). With exact_check the answer carries a certificate
// checked in rational arithmetic: a rational point of the cell; for unbounded a direction u that
// satisfies every row homogeneously; for bounded full rank (d rows independent modulo a prime)
// and multipliers mu_i > 0 on the >= rows, free on the = rows, with sum mu_i a_i = 0 (then
// a_i.u >= 0 forces a_i.u = 0 for all rows and u = 0); for empty a Farkas certificate.
// Throws InternalError when an exact re-check fails (a bug, never a verdict).
UnboundedResult test_unboundedness(const Cell& cell, const UnboundedOptions& options = {});

const char* to_string(CellVerdict v);
const char* to_string(UnboundedMethod m);

}  // namespace tsep
