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

namespace tsep {

namespace {

using detail::LinearProgram;
using detail::LpRowEntry;
using detail::LpSense;
using detail::LpStatus;
using detail::Q;
using detail::QMatrix;
using detail::QVector;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

LpSense sense_of(RowType t) {
  return t == RowType::kEqual ? LpSense::kEqual : LpSense::kGreaterEqual;
}

std::vector<LpRowEntry> entries_of(const std::vector<double>& a) {
  std::vector<LpRowEntry> e;
  for (int j = 0; j < static_cast<int>(a.size()); ++j) {
    if (a[j] != 0.0) e.push_back({j, a[j]});
  }
  return e;
}

QVector exact_row(const CellRow& r) {
  QVector q(r.a.size());
  for (std::size_t j = 0; j < r.a.size(); ++j) q[j] = detail::to_rational(r.a[j]);
  return q;
}

// a.u >= 0 for every >= row and a.u = 0 for every = row, exactly, and u != 0 (Lemma 9).
bool is_unbounded_direction(const Cell& cell, const QVector& u) {
  bool nonzero = false;
  for (const Q& v : u) nonzero = nonzero || sgn(v) != 0;
  if (!nonzero) return false;
  const detail::ScaledVector su = detail::to_scaled(u);
  for (const CellRow& r : cell.rows) {
    const int s = sgn(detail::dot(r.a, su));
    if (s < 0 || (r.type == RowType::kEqual && s != 0)) return false;
  }
  return true;
}

void set_direction(UnboundedResult& res, const QVector& u) {
  const QVector p = detail::primitive_integer_vector(u);
  res.direction_exact.clear();
  bool fits = true;
  Q largest = 0;
  for (const Q& v : p) {
    res.direction_exact.push_back(detail::to_string(v));
    Q a = abs(v);
    if (a > largest) largest = a;
    // Integers up to 2^53 are exact doubles.
    if (mpz_sizeinbase(v.get_num_mpz_t(), 2) > 53) fits = false;
  }
  res.direction.clear();
  for (const Q& v : p)
    res.direction.push_back(fits ? detail::to_double(v) : detail::to_double(v / largest));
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

RankProof prove_rank(const Cell& cell, const std::vector<int>& candidates) {
  const int d = cell.dimension;
  if (static_cast<int>(candidates.size()) == d) {
    QMatrix m;
    for (int i : candidates) m.push_back(exact_row(cell.rows[i]));
    if (detail::rank_mod_p(m, d, detail::kRankPrime) == d) return {true, {}};
  }
  QMatrix all;
  for (const CellRow& r : cell.rows) all.push_back(exact_row(r));
  if (static_cast<int>(all.size()) >= d && detail::rank_mod_p(all, d, detail::kRankPrime) == d) {
    return {true, {}};
  }
  auto u = detail::nullspace_vector(all, d);
  if (!u) return {true, {}};
  return {false, std::move(*u)};
}

// Boundedness certificate (method independent): full rank plus multipliers mu_i >= 1 on the >=
// rows and w_j free on the = rows with sum mu_i a_i + sum w_j a_j = 0. Then every u with
// a_i.u >= 0, a_j.u = 0 has 0 = sum mu_i (a_i.u), so a_i.u = 0 for all rows, and u = 0 by full
// rank. Found by the LP over (mu, w), whose data are the exact doubles of the cell, so its
// witness is re-derived exactly and glp_exact can arbitrate. Returns false if no such
// multipliers exist (then the cell is unbounded: the Farkas alternative).
bool certify_bounded_multipliers(const Cell& cell, UnboundedStats& stats) {
  const int d = cell.dimension;
  const int n = static_cast<int>(cell.rows.size());
  LinearProgram lp(n);
  for (int i = 0; i < n; ++i) {
    if (cell.rows[i].type == RowType::kGreaterEqual) {
      lp.set_bounds(i, 1.0, std::numeric_limits<double>::infinity());
    }
  }
  for (int k = 0; k < d; ++k) {
    std::vector<LpRowEntry> e;
    for (int i = 0; i < n; ++i) {
      if (cell.rows[i].a[k] != 0.0) e.push_back({i, cell.rows[i].a[k]});
    }
    if (!e.empty()) lp.add_row(e, LpSense::kEqual, 0.0);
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
  const detail::ScaledVector sz = detail::to_scaled(*z);
  std::vector<detail::DyadicAccumulator> combo(d);
  for (int i = 0; i < n; ++i) {
    if (cell.rows[i].type == RowType::kGreaterEqual && (*z)[i] < 1) return false;
    for (int k = 0; k < d; ++k) combo[k].add(cell.rows[i].a[k], sz.num[i]);
  }
  for (const detail::DyadicAccumulator& c : combo) {
    if (c.sign() != 0) return false;
  }
  return true;
}

// Homogeneous LP {a_i.x >= 0 (= 0 for = rows)} plus extra rows added by the caller.
LinearProgram homogeneous_lp(const Cell& cell) {
  LinearProgram lp(cell.dimension);
  for (const CellRow& r : cell.rows) lp.add_row(entries_of(r.a), sense_of(r.type), 0.0);
  return lp;
}

std::optional<QVector> witness_or_exact(LinearProgram& lp, LpStatus st) {
  if (st == LpStatus::kOptimal) {
    if (auto x = lp.exact_witness()) return x;
  }
  if (lp.solve_exact() == LpStatus::kOptimal) return lp.exact_witness();
  return std::nullopt;
}

// Table 4.1, steps 2 and 3 after full rank has been established (Lemma 10).
void new_method_steps_2_3(const Cell& cell, const UnboundedOptions& opt, UnboundedResult& res) {
  const int d = cell.dimension;
  UnboundedStats& st = res.stats;
  // Step 2: a_sum over the >= rows (an = row counts as a and -a, which cancel).
  QVector sum_exact(d, Q(0));
  for (const CellRow& r : cell.rows) {
    if (r.type != RowType::kGreaterEqual) continue;
    for (int k = 0; k < d; ++k) sum_exact[k] += detail::to_rational(r.a[k]);
  }
  bool zero = true, representable = true;
  std::vector<double> sum(d);
  for (int k = 0; k < d; ++k) {
    zero = zero && sgn(sum_exact[k]) == 0;
    sum[k] = detail::to_double(sum_exact[k]);
    representable = representable && detail::to_rational(sum[k]) == sum_exact[k];
  }
  if (zero) {
    // The multipliers mu_i = 1 certify boundedness together with full rank.
    st.decided_by_step = 2;
    res.verdict = CellVerdict::kBounded;
    res.verified = opt.exact_check;
    return;
  }
  // Step 3: one feasibility test of {a_i.x >= 0, a_sum.x = 1}. When the sum of the rows is not
  // a double, the same set is written with slack variables s_i = a_i.x >= 0, sum s_i = 1, so
  // that the LP data stay exact.
  st.decided_by_step = 3;
  ++st.feasibility_tests;
  auto t_lp = Clock::now();
  std::optional<LinearProgram> lp;
  if (representable) {
    lp.emplace(homogeneous_lp(cell));
    lp->add_row(entries_of(sum), LpSense::kEqual, 1.0);
  } else {
    int n_ge = 0;
    for (const CellRow& r : cell.rows) n_ge += r.type == RowType::kGreaterEqual;
    lp.emplace(d + n_ge);
    std::vector<LpRowEntry> norm;
    int s = d;
    for (const CellRow& r : cell.rows) {
      auto e = entries_of(r.a);
      if (r.type == RowType::kGreaterEqual) {
        lp->set_bounds(s, 0.0, std::numeric_limits<double>::infinity());
        e.push_back({s, -1.0});
        norm.push_back({s, 1.0});
        ++s;
      }
      lp->add_row(e, LpSense::kEqual, 0.0);
    }
    lp->add_row(norm, LpSense::kEqual, 1.0);
  }
  const LpStatus status = lp->solve();
  ++st.lp_solves;
  st.seconds_lp += since(t_lp);
  auto t_ex = Clock::now();
  if (status == LpStatus::kOptimal) {
    res.verdict = CellVerdict::kUnbounded;
    if (!opt.exact_check) {
      auto x = lp->primal();
      x.resize(d);
      set_float_direction(res, x);
      return;
    }
    auto x = witness_or_exact(*lp, status);
    if (x) {
      x->resize(d);
      if (is_unbounded_direction(cell, *x)) {
        set_direction(res, *x);
        res.verified = true;
        st.seconds_exact += since(t_ex);
        return;
      }
    }
    throw InternalError("unboundedness test: the direction of step 3 failed its exact check");
  }
  if (status != LpStatus::kInfeasible) throw InternalError("unboundedness test: LP failed");
  res.verdict = CellVerdict::kBounded;
  if (!opt.exact_check) return;
  if (certify_bounded_multipliers(cell, st)) {
    res.verified = true;
    st.seconds_exact += since(t_ex);
    return;
  }
  // Float said infeasible, the exact multiplier LP says the opposite: the exact simplex on the
  // step-3 system decides (it is unbounded, Lemma 10).
  if (lp->solve_exact() == LpStatus::kOptimal) {
    if (auto x = lp->exact_witness()) {
      x->resize(d);
      if (is_unbounded_direction(cell, *x)) {
        res.verdict = CellVerdict::kUnbounded;
        set_direction(res, *x);
        res.verified = true;
        st.seconds_exact += since(t_ex);
        return;
      }
    }
  }
  throw InternalError("unboundedness test: no exact certificate for the step-3 answer");
}

void run_new(const Cell& cell, const UnboundedOptions& opt, UnboundedResult& res) {
  const int d = cell.dimension;
  const int n = static_cast<int>(cell.rows.size());
  UnboundedStats& st = res.stats;
  // Step 1: rank of the homogeneous system by a rank-revealing QR of A^T (column pivoting picks
  // independent rows of A); if rank < d, the orthogonal complement of the row space is the
  // solution set of A u = 0 and any vector of it is an unbounded direction.
  auto t_rank = Clock::now();
  std::vector<int> pivots;
  std::vector<double> u_float;
  int rank = 0;
  if (n > 0) {
    Eigen::MatrixXd at(d, n);
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < d; ++k) at(k, i) = cell.rows[i].a[k];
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
    new_method_steps_2_3(cell, opt, res);
    return;
  }
  auto t_ex = Clock::now();
  if (rank < d) {
    // Exact null vector of the independent rows, checked against all rows.
    QMatrix m;
    for (int i : pivots) m.push_back(exact_row(cell.rows[i]));
    // (If the float rank was too small, u may miss some rows; it still certifies the verdict
    // whenever it satisfies every row homogeneously.)
    if (auto u = detail::nullspace_vector(m, d); u && is_unbounded_direction(cell, *u)) {
      st.decided_by_step = 1;
      res.verdict = CellVerdict::kUnbounded;
      set_direction(res, *u);
      res.verified = true;
      st.seconds_exact += since(t_ex);
      return;
    }
  }
  RankProof proof = prove_rank(cell, rank == d ? pivots : std::vector<int>{});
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
  new_method_steps_2_3(cell, opt, res);
}

// Section 4.1.2: feasibility of {A x >= 0, s e_i.x = 1} for i = 1..d, s = +1, -1, stopping at
// the first feasible one. One LP whose extra row is swapped with checkpoint/rollback, so each
// test warm-starts from the basis of the homogeneous system.
void run_simple(const Cell& cell, const UnboundedOptions& opt, UnboundedResult& res) {
  const int d = cell.dimension;
  UnboundedStats& st = res.stats;
  LinearProgram lp = homogeneous_lp(cell);
  for (int i = 0; i < d; ++i) {
    for (double s : {1.0, -1.0}) {
      auto t_lp = Clock::now();
      const int mark = lp.checkpoint();
      const LpRowEntry e{i, s};
      lp.add_row(std::span(&e, 1), LpSense::kEqual, 1.0);
      const LpStatus status = lp.solve();
      ++st.lp_solves;
      ++st.feasibility_tests;
      st.seconds_lp += since(t_lp);
      if (status == LpStatus::kOptimal) {
        res.verdict = CellVerdict::kUnbounded;
        if (!opt.exact_check) {
          set_float_direction(res, lp.primal());
          return;
        }
        auto t_ex = Clock::now();
        auto x = witness_or_exact(lp, status);
        if (x && is_unbounded_direction(cell, *x)) {
          set_direction(res, *x);
          res.verified = true;
          st.seconds_exact += since(t_ex);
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
  RankProof proof = prove_rank(cell, {});
  if (!proof.full_rank) {
    res.verdict = CellVerdict::kUnbounded;
    set_direction(res, proof.null_vector);
    res.verified = true;
    st.seconds_exact += since(t_ex);
    return;
  }
  st.rank = d;
  if (!certify_bounded_multipliers(cell, st)) {
    throw InternalError("simple unboundedness test: no exact certificate for 'bounded'");
  }
  res.verified = true;
  st.seconds_exact += since(t_ex);
}

}  // namespace

UnboundedResult test_unboundedness(const Cell& cell, const UnboundedOptions& opt) {
  validate_cell(cell);
  const auto t0 = Clock::now();
  UnboundedResult res;
  const int d = cell.dimension;
  bool homogeneous = true;
  for (const CellRow& r : cell.rows) homogeneous = homogeneous && r.b == 0.0;
  // Definition 11 presumes a non-empty cell: test it first (the origin when homogeneous).
  if (homogeneous) {
    res.point.assign(d, 0.0);
  } else {
    auto t_lp = Clock::now();
    LinearProgram lp(d);
    for (const CellRow& r : cell.rows) lp.add_row(entries_of(r.a), sense_of(r.type), r.b);
    LpStatus status = lp.solve();
    ++res.stats.lp_solves;
    res.stats.seconds_lp += since(t_lp);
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
      auto x = witness_or_exact(lp, status);
      if (!x) throw InternalError("cell feasibility: no exact witness point");
      for (const Q& v : *x) res.point.push_back(detail::to_double(v));
      res.stats.seconds_exact += since(t_ex);
    } else {
      res.point = lp.primal();
    }
  }
  if (opt.method == UnboundedMethod::kNew) {
    run_new(cell, opt, res);
  } else {
    run_simple(cell, opt, res);
  }
  res.stats.seconds = since(t0);
  return res;
}

}  // namespace tsep
