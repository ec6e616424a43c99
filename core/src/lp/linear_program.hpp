// The LP facade (5.3): the one place that talks to GLPK. Feasibility with a witness,
// optimisation, rows added and removed with a warm start, and exact certificates.
//
// Variables are free unless bounded with set_bounds. Rows are a.x >= b, a.x = b or a.x <= b.
// Float answers come from GLPK's simplex; every answer that reaches a user is re-checked in
// rational arithmetic by exact_witness / exact_farkas (never trust the solver, as CGAL's LP
// example verifies its Farkas certificates).
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "exact/rational.hpp"

namespace tsep::detail {

enum class LpSense { kGreaterEqual, kEqual, kLessEqual };
enum class LpStatus {
  kOptimal,     // feasible; optimal for the objective (feasible point for a zero objective)
  kInfeasible,  // no point satisfies the rows
  kUnbounded,   // feasible, objective unbounded
  kFailed,      // the solver gave up (numerical trouble); never a verdict
};

struct LpRowEntry {
  int index;
  double value;
};

struct LpCounters {
  int solves = 0;        // simplex calls
  int exact_solves = 0;  // exact-simplex fallbacks
  int warm_starts = 0;   // solves that started from a kept basis
};

// An exact Farkas certificate of infeasibility: multipliers z, one per row, z_i >= 0 for >=
// rows, z_i <= 0 for <= rows, free for = rows, with sum z_i a_i = 0 and sum z_i b_i = 1 > 0.
// The rows are those stored: each given row times a positive scale (its integer form).
struct FarkasCertificate {
  QVector multipliers;
};

class LinearProgram {
 public:
  explicit LinearProgram(int num_vars);
  ~LinearProgram();
  LinearProgram(LinearProgram&&) noexcept;
  LinearProgram& operator=(LinearProgram&&) noexcept;
  LinearProgram(const LinearProgram&) = delete;
  LinearProgram& operator=(const LinearProgram&) = delete;

  int num_vars() const;
  int num_rows() const;

  // Bounds of variable j (use +-infinity for none). Default: free.
  void set_bounds(int j, double lower, double upper);

  // Appends a row; returns its index. Entries with index outside [0, num_vars) throw.
  int add_row(std::span<const LpRowEntry> entries, LpSense sense, double rhs);
  int add_dense_row(std::span<const double> a, LpSense sense, double rhs);
  // The same with an exact right-hand side: the simplex sees its nearest double, the exact
  // witness and the exact checks use the rational value.
  int add_row_exact_rhs(std::span<const LpRowEntry> entries, LpSense sense, const Q& rhs);
  // A row with exact rational coefficients (repeated indices add up). The simplex sees the
  // nearest doubles of a power-of-two rescaling; every exact answer uses the rational row.
  int add_row_q(std::span<const std::pair<int, Q>> entries, LpSense sense, const Q& rhs);
  // Removes rows (indices); later rows move down. The basis is repaired if it became invalid.
  void remove_rows(std::vector<int> rows);

  // Checkpoint / rollback: rollback(mark) removes the rows added after checkpoint() returned
  // mark and restores the basis of that moment, so the next solve warm-starts from it (door
  // tests differ from the current D-node by a few rows: 5.3).
  int checkpoint();
  void rollback(int mark);

  // Objective (minimised unless maximise); zero by default (pure feasibility).
  void set_objective(std::span<const double> c, bool maximise = false);

  // Simplex from the current basis (dual simplex first: adding rows keeps dual feasibility).
  LpStatus solve();
  // Feasibility decided by an exact rational simplex on the stored data (the objective is
  // ignored): the arbiter when float answers and their exact certificates disagree.
  // kOptimal means feasible; exact_witness() then returns the exact point.
  LpStatus solve_exact();

  // Float solution of the last solve (valid when kOptimal/kUnbounded gave a point).
  std::vector<double> primal() const;
  double objective_value() const;

  // Exact witness: a rational x satisfying every row and bound exactly, derived from the final
  // basis (its tight rows solved exactly), with a glp_exact fallback. nullopt when the last solve
  // did not report a feasible point or no exact witness could be confirmed.
  std::optional<QVector> exact_witness();

  // The exact answer behind the float status of the last solve: kOptimal with `witness` set to
  // an exact point, or kInfeasible when the exact simplex refutes a float "feasible" (the float
  // vertex was feasible only within tolerance) or the float answer was infeasible already; the
  // caller then certifies infeasibility its own way (exact_farkas, or a problem-specific
  // certificate). Other statuses are returned unchanged.
  LpStatus confirm_feasible(LpStatus status, std::optional<QVector>& witness);

  // Exact Farkas certificate, from an auxiliary LP over the multipliers (its exact witness).
  // nullopt when the rows are feasible or the certificate could not be confirmed. Variable bounds
  // other than free are not supported here (throws InternalError).
  std::optional<FarkasCertificate> exact_farkas();

  // Exact checks of candidate answers against the rows (shared by tests and callers).
  bool satisfies_exactly(const QVector& x) const;
  bool is_farkas_certificate(const FarkasCertificate& f) const;

  const LpCounters& counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The exact feasibility verdict of lp's rows: the float simplex, its answer confirmed (an exact
// witness, or an exact Farkas certificate), else the exact simplex as the arbiter. `solves`
// counts the simplex calls; `witness` (optional) receives an exact point when feasible (when
// one could be derived).
bool decide_feasible(LinearProgram& lp, long& solves, std::optional<QVector>* witness = nullptr);

}  // namespace tsep::detail
