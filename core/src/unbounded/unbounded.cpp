// Linear unboundedness testing (Chapter 4): the new test of Table 4.1 and the simple test of
// Section 4.1.2, each with an exactly re-checked certificate.
#include <Eigen/QR>

#include <chrono>
#include <cmath>
#include <limits>

#include "exact/rational.hpp"
#include "lp/linear_program.hpp"
#include "tsep/cell.hpp"
#include "tsep/error.hpp"
#include "unbounded/exact_cell.hpp"

namespace tsep {

namespace detail {

using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

namespace {

LpSense sense_of(RowType t) {
  return t == RowType::kEqual ? LpSense::kEqual : LpSense::kGreaterEqual;
}

// A row in integer form: the given row times a positive scale (same half-space), so that the
// exact checks are integer multiply-adds without gcds.
struct IntRow {
  std::vector<std::pair<int, Z>> entries;
  RowType type = RowType::kGreaterEqual;
  Q b;
};

IntRow integer_form(const ExactCellRow& r) {
  IntRow out;
  out.type = r.type;
  Z l = 1;
  for (const auto& [j, q] : r.entries) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), q.get_den_mpz_t());
  for (const auto& [j, q] : r.entries) {
    if (sgn(q) != 0) out.entries.emplace_back(j, q.get_num() * (l / q.get_den()));
  }
  out.b = r.b * Q(l);
  return out;
}

// The prepared cell: integer rows, their homogeneous exact rows as Q (for the LP), doubles
// (for Eigen).
struct Prepared {
  int d = 0;
  std::vector<IntRow> rows;
  std::vector<std::vector<std::pair<int, Q>>> q_entries;
};

Prepared prepare(const ExactCell& cell) {
  Prepared p;
  p.d = cell.dimension;
  for (const ExactCellRow& r : cell.rows) {
    p.rows.push_back(integer_form(r));
    std::vector<std::pair<int, Q>> q;
    for (const auto& [j, z] : p.rows.back().entries) q.emplace_back(j, Q(z));
    p.q_entries.push_back(std::move(q));
  }
  return p;
}

QVector dense_row(const Prepared& p, int i) {
  QVector q(p.d, Q(0));
  for (const auto& [j, z] : p.rows[i].entries) q[j] += Q(z);
  return q;
}

// sign(a_i . x) for x = num / den, exactly.
int row_sign(const IntRow& r, const ScaledVector& x) {
  Z acc = 0;
  for (const auto& [j, z] : r.entries)
    mpz_addmul(acc.get_mpz_t(), z.get_mpz_t(), x.num[j].get_mpz_t());
  return sgn(acc);
}

// a.u >= 0 for every >= row and a.u = 0 for every = row, exactly, and u != 0 (Lemma 9).
bool is_unbounded_direction(const Prepared& p, const QVector& u) {
  bool nonzero = false;
  for (const Q& v : u) nonzero = nonzero || sgn(v) != 0;
  if (!nonzero) return false;
  const ScaledVector su = to_scaled(u);
  for (const IntRow& r : p.rows) {
    const int s = row_sign(r, su);
    if (s < 0 || (r.type == RowType::kEqual && s != 0)) return false;
  }
  return true;
}

void set_direction(UnboundedResult& res, const QVector& u) {
  const QVector pv = primitive_integer_vector(u);
  res.direction_exact.clear();
  bool fits = true;
  Q largest = 0;
  for (const Q& v : pv) {
    res.direction_exact.push_back(to_string(v));
    Q a = abs(v);
    if (a > largest) largest = a;
    // Integers up to 2^53 are exact doubles.
    if (mpz_sizeinbase(v.get_num_mpz_t(), 2) > 53) fits = false;
  }
  res.direction.clear();
  for (const Q& v : pv) res.direction.push_back(fits ? to_double(v) : to_double(v / largest));
  res.direction_is_exact = fits;
}

void set_float_direction(UnboundedResult& res, std::vector<double> u) {
  double largest = 0.0;
  for (double v : u) largest = std::max(largest, std::abs(v));
  if (largest > 0.0) {
    for (double& v : u) v /= largest;
  }
  res.direction = std::move(u);
  res.direction_exact.clear();
  res.direction_is_exact = false;
}

// Exact proof that the rows span R^d, or an exact non-zero u with A u = 0. `candidates` are
// row indices that float linear algebra found independent (may be empty): d of them with a
// non-zero determinant modulo a prime prove full rank at O(d^3) word operations; only when that
// fails is the whole system eliminated in rational arithmetic.
struct RankProof {
  bool full_rank = false;
  QVector null_vector;  // set when !full_rank
};

RankProof prove_rank(const Prepared& p, const std::vector<int>& candidates) {
  const int d = p.d;
  if (static_cast<int>(candidates.size()) == d) {
    QMatrix m;
    for (int i : candidates) m.push_back(dense_row(p, i));
    if (rank_mod_p(m, d, kRankPrime) == d) return {true, {}};
  }
  QMatrix all;
  for (int i = 0; i < static_cast<int>(p.rows.size()); ++i) all.push_back(dense_row(p, i));
  if (static_cast<int>(all.size()) >= d && rank_mod_p(all, d, kRankPrime) == d) {
    return {true, {}};
  }
  auto u = nullspace_vector(all, d);
  if (!u) return {true, {}};
  return {false, std::move(*u)};
}

// Boundedness certificate (method independent): full rank plus multipliers mu_i >= 1 on the >=
// rows and w_j free on the = rows with sum mu_i a_i + sum w_j a_j = 0. Then every u with
// a_i.u >= 0, a_j.u = 0 has 0 = sum mu_i (a_i.u), so a_i.u = 0 for all rows, and u = 0 by full
// rank. Found by the LP over (mu, w), whose witness is re-derived exactly; the exact simplex
// arbitrates. Returns false if no such multipliers exist (then the cell is unbounded: the
// Farkas alternative).
bool certify_bounded_multipliers(const Prepared& p, UnboundedStats& stats) {
  const int d = p.d;
  const int n = static_cast<int>(p.rows.size());
  LinearProgram lp(n);
  for (int i = 0; i < n; ++i) {
    if (p.rows[i].type == RowType::kGreaterEqual) {
      lp.set_bounds(i, 1.0, std::numeric_limits<double>::infinity());
    }
  }
  std::vector<std::vector<std::pair<int, Q>>> cols(d);
  for (int i = 0; i < n; ++i) {
    for (const auto& [k, z] : p.rows[i].entries) cols[k].emplace_back(i, Q(z));
  }
  for (int k = 0; k < d; ++k) {
    if (!cols[k].empty()) lp.add_row_q(cols[k], LpSense::kEqual, Q(0));
  }
  LpStatus st = lp.solve();
  ++stats.lp_solves;
  std::optional<QVector> z;
  if (st == LpStatus::kOptimal) z = lp.exact_witness();
  if (!z) {
    st = lp.solve_exact();
    if (st == LpStatus::kOptimal) z = lp.exact_witness();
  }
  if (!z) return false;
  // Independent re-check of the multipliers against the cell rows.
  const ScaledVector sz = to_scaled(*z);
  std::vector<Z> combo(d);
  for (int i = 0; i < n; ++i) {
    if (p.rows[i].type == RowType::kGreaterEqual && (*z)[i] < 1) return false;
    for (const auto& [k, c] : p.rows[i].entries) {
      mpz_addmul(combo[k].get_mpz_t(), c.get_mpz_t(), sz.num[i].get_mpz_t());
    }
  }
  for (const Z& c : combo) {
    if (sgn(c) != 0) return false;
  }
  return true;
}

// Homogeneous LP {a_i.x >= 0 (= 0 for = rows)}.
LinearProgram homogeneous_lp(const Prepared& p) {
  LinearProgram lp(p.d);
  for (std::size_t i = 0; i < p.rows.size(); ++i) {
    lp.add_row_q(p.q_entries[i], sense_of(p.rows[i].type), Q(0));
  }
  return lp;
}

// Table 4.1, steps 2 and 3 after full rank has been established (Lemma 10).
void new_method_steps_2_3(const Prepared& p, const UnboundedOptions& opt, UnboundedResult& res) {
  const int d = p.d;
  UnboundedStats& st = res.stats;
  // Step 2: a_sum over the >= rows in integer form (an = row counts as a and -a, which
  // cancel). Lemma 10 holds for any strictly positive combination of the rows, so summing the
  // positively rescaled integer rows is as good as summing the given ones.
  std::vector<Z> sum(d);
  for (const IntRow& r : p.rows) {
    if (r.type != RowType::kGreaterEqual) continue;
    for (const auto& [k, z] : r.entries) sum[k] += z;
  }
  bool zero = true;
  for (const Z& z : sum) zero = zero && sgn(z) == 0;
  if (zero) {
    // The multipliers mu_i = 1 certify boundedness together with full rank.
    st.decided_by_step = 2;
    res.verdict = CellVerdict::kBounded;
    res.verified = opt.exact_check;
    return;
  }
  // Step 3: one feasibility test of C = {a_i.x >= 0, a_j.x = 0, a_sum.x = 1}.
  st.decided_by_step = 3;
  ++st.feasibility_tests;
  auto t_lp = Clock::now();
  LinearProgram lp = homogeneous_lp(p);
  std::vector<std::pair<int, Q>> sum_row;
  for (int k = 0; k < d; ++k) {
    if (sgn(sum[k]) != 0) sum_row.emplace_back(k, Q(sum[k]));
  }
  lp.add_row_q(sum_row, LpSense::kEqual, Q(1));
  LpStatus status = lp.solve();
  ++st.lp_solves;
  st.seconds_lp += since(t_lp);
  auto t_ex = Clock::now();
  if (status == LpStatus::kOptimal && !opt.exact_check) {
    res.verdict = CellVerdict::kUnbounded;
    set_float_direction(res, lp.primal());
    return;
  }
  std::optional<QVector> x;
  if (opt.exact_check) status = lp.confirm_feasible(status, x);
  if (status == LpStatus::kOptimal) {
    res.verdict = CellVerdict::kUnbounded;
    if (x && is_unbounded_direction(p, *x)) {
      set_direction(res, *x);
      res.verified = true;
      st.seconds_exact += since(t_ex);
      return;
    }
    throw InternalError("unboundedness test: the direction of step 3 failed its exact check");
  }
  if (status != LpStatus::kInfeasible) throw InternalError("unboundedness test: LP failed");
  res.verdict = CellVerdict::kBounded;
  if (!opt.exact_check) return;
  if (certify_bounded_multipliers(p, st)) {
    res.verified = true;
    st.seconds_exact += since(t_ex);
    return;
  }
  // Float said infeasible, the exact multiplier LP says the opposite: the exact simplex on the
  // step-3 system decides (it is unbounded, Lemma 10).
  if (lp.solve_exact() == LpStatus::kOptimal) {
    if (auto y = lp.exact_witness(); y && is_unbounded_direction(p, *y)) {
      res.verdict = CellVerdict::kUnbounded;
      set_direction(res, *y);
      res.verified = true;
      st.seconds_exact += since(t_ex);
      return;
    }
  }
  throw InternalError("unboundedness test: no exact certificate for the step-3 answer");
}

void run_new(const Prepared& p, const UnboundedOptions& opt, UnboundedResult& res) {
  const int d = p.d;
  const int n = static_cast<int>(p.rows.size());
  UnboundedStats& st = res.stats;
  // Step 1: rank of the homogeneous system by a rank-revealing QR of A^T (column pivoting picks
  // independent rows of A); if rank < d, the orthogonal complement of the row space is the
  // solution set of A u = 0 and any vector of it is an unbounded direction. Rows are scaled to
  // a largest entry of 1 so that the rank threshold means the same for every row.
  auto t_rank = Clock::now();
  std::vector<int> pivots;
  std::vector<double> u_float;
  int rank = 0;
  if (n > 0) {
    Eigen::MatrixXd at = Eigen::MatrixXd::Zero(d, n);
    for (int i = 0; i < n; ++i) {
      double mx = 0.0;
      for (const auto& [k, q] : p.q_entries[i]) {
        at(k, i) = to_double(q);
        mx = std::max(mx, std::abs(at(k, i)));
      }
      if (mx > 0.0) at.col(i) /= mx;
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(at);
    rank = static_cast<int>(qr.rank());
    for (int k = 0; k < rank; ++k) pivots.push_back(qr.colsPermutation().indices()(k));
    if (rank < d) {
      Eigen::MatrixXd q = qr.householderQ();
      Eigen::VectorXd u = q.col(rank);
      u_float.assign(u.data(), u.data() + d);
    }
  } else {
    u_float.assign(d, 0.0);
    u_float[0] = 1.0;
  }
  st.seconds_rank = since(t_rank);
  st.rank = rank;
  if (!opt.exact_check) {
    if (rank < d) {
      st.decided_by_step = 1;
      res.verdict = CellVerdict::kUnbounded;
      set_float_direction(res, u_float);
      return;
    }
    new_method_steps_2_3(p, opt, res);
    return;
  }
  auto t_ex = Clock::now();
  if (rank < d) {
    // Exact null vector of the independent rows. (If the float rank was too small, u may miss
    // some rows; it still certifies the verdict whenever it satisfies every row
    // homogeneously.)
    QMatrix m;
    for (int i : pivots) m.push_back(dense_row(p, i));
    if (auto u = nullspace_vector(m, d); u && is_unbounded_direction(p, *u)) {
      st.decided_by_step = 1;
      res.verdict = CellVerdict::kUnbounded;
      set_direction(res, *u);
      res.verified = true;
      st.seconds_exact += since(t_ex);
      return;
    }
  }
  RankProof proof = prove_rank(p, rank == d ? pivots : std::vector<int>{});
  st.seconds_exact += since(t_ex);
  if (!proof.full_rank) {
    // Exact rank below d (float may have said otherwise): step 1 answers.
    st.rank = std::min(rank, d - 1);
    st.decided_by_step = 1;
    res.verdict = CellVerdict::kUnbounded;
    set_direction(res, proof.null_vector);
    res.verified = true;
    return;
  }
  st.rank = d;
  new_method_steps_2_3(p, opt, res);
}

// Section 4.1.2: feasibility of {A x >= 0, s e_i.x = 1} for i = 1..d, s = +1, -1, stopping at
// the first feasible one. One LP whose extra row is swapped with checkpoint/rollback, so each
// test warm-starts from the basis of the homogeneous system.
void run_simple(const Prepared& p, const UnboundedOptions& opt, UnboundedResult& res) {
  const int d = p.d;
  UnboundedStats& st = res.stats;
  LinearProgram lp = homogeneous_lp(p);
  for (int i = 0; i < d; ++i) {
    for (double s : {1.0, -1.0}) {
      auto t_lp = Clock::now();
      const int mark = lp.checkpoint();
      const LpRowEntry e{i, s};
      lp.add_row(std::span(&e, 1), LpSense::kEqual, 1.0);
      LpStatus status = lp.solve();
      ++st.lp_solves;
      ++st.feasibility_tests;
      st.seconds_lp += since(t_lp);
      if (status == LpStatus::kOptimal && !opt.exact_check) {
        res.verdict = CellVerdict::kUnbounded;
        set_float_direction(res, lp.primal());
        return;
      }
      auto t_ex = Clock::now();
      std::optional<QVector> x;
      if (opt.exact_check) status = lp.confirm_feasible(status, x);
      st.seconds_exact += since(t_ex);
      if (status == LpStatus::kOptimal) {
        res.verdict = CellVerdict::kUnbounded;
        if (x && is_unbounded_direction(p, *x)) {
          set_direction(res, *x);
          res.verified = true;
          return;
        }
        throw InternalError("simple unboundedness test: direction failed its exact check");
      }
      if (status != LpStatus::kInfeasible) throw InternalError("simple test: LP failed");
      lp.rollback(mark);
    }
  }
  res.verdict = CellVerdict::kBounded;
  if (!opt.exact_check) return;
  // The same certificate as the new method: full rank and positive multipliers.
  auto t_ex = Clock::now();
  RankProof proof = prove_rank(p, {});
  if (!proof.full_rank) {
    res.verdict = CellVerdict::kUnbounded;
    set_direction(res, proof.null_vector);
    res.verified = true;
    st.seconds_exact += since(t_ex);
    return;
  }
  st.rank = d;
  if (!certify_bounded_multipliers(p, st)) {
    throw InternalError("simple unboundedness test: no exact certificate for 'bounded'");
  }
  res.verified = true;
  st.seconds_exact += since(t_ex);
}

}  // namespace

ExactCell to_exact_cell(const Cell& cell) {
  validate_cell(cell);
  ExactCell e;
  e.dimension = cell.dimension;
  for (const CellRow& r : cell.rows) {
    ExactCellRow row;
    row.type = r.type;
    row.b = to_rational(r.b);
    for (int j = 0; j < cell.dimension; ++j) {
      if (r.a[j] != 0.0) row.entries.emplace_back(j, to_rational(r.a[j]));
    }
    e.rows.push_back(std::move(row));
  }
  return e;
}

UnboundedResult test_unboundedness_exact(const ExactCell& cell, const UnboundedOptions& opt) {
  if (cell.dimension < 1) throw BadInputError("cell dimension must be at least 1");
  for (const ExactCellRow& r : cell.rows) {
    for (const auto& [j, q] : r.entries) {
      if (j < 0 || j >= cell.dimension) throw InternalError("exact cell: index out of range");
    }
  }
  const auto t0 = Clock::now();
  UnboundedResult res;
  const int d = cell.dimension;
  const Prepared p = prepare(cell);
  bool homogeneous = true;
  for (const IntRow& r : p.rows) homogeneous = homogeneous && sgn(r.b) == 0;
  // Definition 11 presumes a non-empty cell: test it first (the origin when homogeneous).
  if (homogeneous) {
    res.point.assign(d, 0.0);
  } else {
    auto t_lp = Clock::now();
    LinearProgram lp(d);
    for (std::size_t i = 0; i < p.rows.size(); ++i) {
      lp.add_row_q(p.q_entries[i], sense_of(p.rows[i].type), p.rows[i].b);
    }
    LpStatus status = lp.solve();
    ++res.stats.lp_solves;
    res.stats.seconds_lp += since(t_lp);
    std::optional<QVector> witness;
    if (opt.exact_check) {
      auto t_ex = Clock::now();
      status = lp.confirm_feasible(status, witness);
      res.stats.seconds_exact += since(t_ex);
    }
    if (status == LpStatus::kInfeasible) {
      if (!opt.exact_check) {
        res.verdict = CellVerdict::kEmpty;
        res.stats.seconds = since(t0);
        return res;
      }
      auto t_ex = Clock::now();
      bool certified = lp.exact_farkas().has_value();
      if (!certified) {
        // No exact Farkas certificate: the float answer may be wrong near degeneracy. The exact
        // simplex decides; if the cell is empty after all, its certificate must now exist.
        status = lp.solve_exact();
        if (status == LpStatus::kInfeasible) {
          certified = lp.exact_farkas().has_value();
          if (!certified) throw InternalError("cell emptiness: no exact Farkas certificate");
        }
      }
      res.stats.seconds_exact += since(t_ex);
      if (certified) {
        res.verdict = CellVerdict::kEmpty;
        res.verified = true;
        res.stats.seconds = since(t0);
        return res;
      }
    }
    if (status != LpStatus::kOptimal) throw InternalError("cell feasibility: LP failed");
    if (opt.exact_check) {
      auto t_ex = Clock::now();
      if (!witness) witness = lp.exact_witness();  // feasible after the exact simplex
      if (!witness) throw InternalError("cell feasibility: no exact witness point");
      for (const Q& v : *witness) res.point.push_back(to_double(v));
      res.stats.seconds_exact += since(t_ex);
    } else {
      res.point = lp.primal();
    }
  }
  if (opt.method == UnboundedMethod::kNew) {
    run_new(p, opt, res);
  } else {
    run_simple(p, opt, res);
  }
  res.stats.seconds = since(t0);
  return res;
}

}  // namespace detail

UnboundedResult test_unboundedness(const Cell& cell, const UnboundedOptions& opt) {
  // The conversion to exact rows is part of the test's cost: timed with it.
  const auto t0 = detail::Clock::now();
  const detail::ExactCell exact = detail::to_exact_cell(cell);
  const double convert = detail::since(t0);
  UnboundedResult r = detail::test_unboundedness_exact(exact, opt);
  r.stats.seconds += convert;
  return r;
}

}  // namespace tsep
