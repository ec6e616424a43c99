#include "lp/linear_program.hpp"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "exact/exact_simplex.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

// A row as the exact checks see it: the given row times a positive scale that makes every
// coefficient an integer (same half-space), so exact dot products are integer multiply-adds.
struct StoredRow {
  std::vector<int> index;  // sorted, distinct, non-zero coefficients only
  std::vector<Z> coef;     // integer coefficients
  LpSense sense;
  Q rhs;  // the right-hand side times the same scale
};

struct Bounds {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

int glpk_bound_type(double lo, double hi) {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) return lo == hi ? GLP_FX : GLP_DB;
  if (has_lo) return GLP_LO;
  if (has_hi) return GLP_UP;
  return GLP_FR;
}

// GLPK reports a failure to solve through return codes and, for hopeless input, through an
// abort hook; the hook turns the latter into an exception instead of a process abort.
// GLPK keeps one environment per thread; it is freed when the thread ends (a host that starts
// many threads would otherwise leak one per thread).
struct GlpkEnvironment {
  ~GlpkEnvironment() { glp_free_env(); }
};

void install_error_hook() {
  thread_local bool installed = false;
  if (installed) return;
  thread_local GlpkEnvironment environment;
  glp_error_hook(
      [](void*) {
        // GLPK calls this on a violated precondition (a bug on our side: input is validated
        // before it reaches GLPK) and aborts if the hook returns; unwinding instead lets the C
        // ABI report an internal error rather than killing the host program.
        throw InternalError("GLPK reported an internal error");
      },
      nullptr);
  glp_term_out(GLP_OFF);
  installed = true;
}

}  // namespace

struct LinearProgram::Impl {
  glp_prob* lp = nullptr;
  int n = 0;
  std::vector<StoredRow> rows;
  std::vector<Bounds> bounds;
  std::vector<double> objective;
  bool maximise = false;
  LpStatus last = LpStatus::kFailed;
  bool has_point = false;
  std::optional<QVector> exact_point;  // set by the exact simplex
  LpCounters counters;

  struct Mark {
    int num_rows;
    std::vector<int> row_stat, col_stat;
  };
  std::vector<Mark> marks;

  explicit Impl(int num_vars) : n(num_vars), bounds(num_vars), objective(num_vars, 0.0) {
    install_error_hook();
    lp = glp_create_prob();
    if (n > 0) glp_add_cols(lp, n);
    for (int j = 1; j <= n; ++j) glp_set_col_bnds(lp, j, GLP_FR, 0.0, 0.0);
  }
  ~Impl() {
    if (lp) glp_delete_prob(lp);
  }

  int glpk_solve() {
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    parm.meth = GLP_DUALP;
    parm.presolve = GLP_OFF;
    ++counters.solves;
    return glp_simplex(lp, &parm);
  }

  LpStatus status_now() const {
    switch (glp_get_status(lp)) {
      case GLP_OPT:
      case GLP_FEAS:
        return LpStatus::kOptimal;
      case GLP_NOFEAS:
        return LpStatus::kInfeasible;
      case GLP_UNBND:
        return LpStatus::kUnbounded;
      default:
        return LpStatus::kFailed;
    }
  }

  // Exact rational simplex on the stored data (objective ignored: feasibility decides).
  void run_exact() {
    ++counters.exact_solves;
    std::vector<ExactRow> er;
    er.reserve(rows.size());
    for (const StoredRow& r : rows) {
      ExactRow x;
      for (std::size_t k = 0; k < r.index.size(); ++k)
        x.entries.emplace_back(r.index[k], Q(r.coef[k]));
      x.sense = r.sense == LpSense::kGreaterEqual ? ExactSense::kGreaterEqual
                : r.sense == LpSense::kEqual      ? ExactSense::kEqual
                                                  : ExactSense::kLessEqual;
      x.rhs = r.rhs;
      er.push_back(std::move(x));
    }
    std::vector<ExactBounds> eb(n);
    for (int j = 0; j < n; ++j) {
      if (std::isfinite(bounds[j].lower)) eb[j].lower = to_rational(bounds[j].lower);
      if (std::isfinite(bounds[j].upper)) eb[j].upper = to_rational(bounds[j].upper);
    }
    exact_point = exact_feasible_point(n, er, eb);
    last = exact_point ? LpStatus::kOptimal : LpStatus::kInfeasible;
    has_point = exact_point.has_value();
  }

  // Rational value of a bound given by a GLPK status for a row or column.
  static Q stat_value(int stat, const Q& lo, const Q& hi) {
    switch (stat) {
      case GLP_NL:
      case GLP_NS:
        return lo;
      case GLP_NU:
        return hi;
      default:  // GLP_NF: a free non-basic variable rests at zero
        return Q(0);
    }
  }

  // The vertex of the current basis in exact arithmetic: non-basic columns at their bounds,
  // non-basic rows tight; the basic columns solve a square system (basis matrix restricted).
  std::optional<QVector> basis_point() const {
    QVector x(n, Q(0));
    std::vector<int> basic_cols;
    std::vector<int> col_pos(n, -1);
    for (int j = 0; j < n; ++j) {
      const int st = glp_get_col_stat(lp, j + 1);
      if (st == GLP_BS) {
        col_pos[j] = static_cast<int>(basic_cols.size());
        basic_cols.push_back(j);
      } else {
        const Bounds& b = bounds[j];
        Q lo = std::isfinite(b.lower) ? to_rational(b.lower) : Q(0);
        Q hi = std::isfinite(b.upper) ? to_rational(b.upper) : Q(0);
        x[j] = stat_value(st, lo, hi);
      }
    }
    const int k = static_cast<int>(basic_cols.size());
    QMatrix m;
    QVector rhs;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const int st = glp_get_row_stat(lp, static_cast<int>(i) + 1);
      if (st == GLP_BS) continue;
      QVector row(k, Q(0));
      Q r = rows[i].rhs;
      for (std::size_t t = 0; t < rows[i].index.size(); ++t) {
        const int v = rows[i].index[t];
        if (col_pos[v] >= 0) {
          row[col_pos[v]] += Q(rows[i].coef[t]);
        } else if (sgn(x[v]) != 0) {
          r -= Q(rows[i].coef[t]) * x[v];
        }
      }
      m.push_back(std::move(row));
      rhs.push_back(std::move(r));
    }
    auto sol = solve_any(m, rhs, k);
    if (!sol) return std::nullopt;
    for (int c = 0; c < k; ++c) x[basic_cols[c]] = (*sol)[c];
    return x;
  }

  bool satisfies(const QVector& x) const {
    if (static_cast<int>(x.size()) != n) return false;
    for (int j = 0; j < n; ++j) {
      if (std::isfinite(bounds[j].lower) && x[j] < to_rational(bounds[j].lower)) return false;
      if (std::isfinite(bounds[j].upper) && x[j] > to_rational(bounds[j].upper)) return false;
    }
    const ScaledVector sx = to_scaled(x);
    Z acc;
    for (const StoredRow& r : rows) {
      acc = 0;
      for (std::size_t t = 0; t < r.index.size(); ++t) {
        mpz_addmul(acc.get_mpz_t(), r.coef[t].get_mpz_t(), sx.num[r.index[t]].get_mpz_t());
      }
      // a.x = acc / den against rhs: compare acc with rhs * den (den > 0).
      const int c = cmp(Q(acc), r.rhs * Q(sx.den));
      if (r.sense == LpSense::kGreaterEqual && c < 0) return false;
      if (r.sense == LpSense::kLessEqual && c > 0) return false;
      if (r.sense == LpSense::kEqual && c != 0) return false;
    }
    return true;
  }
};

LinearProgram::LinearProgram(int num_vars) {
  if (num_vars < 0) throw std::invalid_argument("LinearProgram: negative number of variables");
  impl_ = std::make_unique<Impl>(num_vars);
}
LinearProgram::~LinearProgram() = default;
LinearProgram::LinearProgram(LinearProgram&&) noexcept = default;
LinearProgram& LinearProgram::operator=(LinearProgram&&) noexcept = default;

int LinearProgram::num_vars() const { return impl_->n; }
int LinearProgram::num_rows() const { return static_cast<int>(impl_->rows.size()); }
const LpCounters& LinearProgram::counters() const { return impl_->counters; }

void LinearProgram::set_bounds(int j, double lower, double upper) {
  if (j < 0 || j >= impl_->n) throw std::invalid_argument("set_bounds: variable out of range");
  if (std::isnan(lower) || std::isnan(upper) || lower > upper) {
    throw std::invalid_argument("set_bounds: invalid bounds");
  }
  impl_->bounds[j] = {lower, upper};
  glp_set_col_bnds(impl_->lp, j + 1, glpk_bound_type(lower, upper),
                   std::isfinite(lower) ? lower : 0.0, std::isfinite(upper) ? upper : 0.0);
}

int LinearProgram::add_row_q(std::span<const std::pair<int, Q>> entries, LpSense sense,
                             const Q& rhs) {
  Impl& m = *impl_;
  std::vector<std::pair<int, Q>> sorted(entries.begin(), entries.end());
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<int, Q>> merged;
  for (auto& e : sorted) {
    if (e.first < 0 || e.first >= m.n) throw std::invalid_argument("add_row: index out of range");
    if (!merged.empty() && merged.back().first == e.first) {
      merged.back().second += e.second;  // repeated variables add up, exactly
    } else {
      merged.push_back(std::move(e));
    }
  }
  std::erase_if(merged, [](const auto& e) { return sgn(e.second) == 0; });
  // Integer form: times the lcm of the denominators, divided by the gcd of the numerators.
  StoredRow row;
  row.sense = sense;
  Z l = 1, g = 0;
  for (const auto& e : merged) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), e.second.get_den_mpz_t());
  for (const auto& e : merged) {
    row.index.push_back(e.first);
    row.coef.push_back(e.second.get_num() * (l / e.second.get_den()));
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), row.coef.back().get_mpz_t());
  }
  Q scale(l);
  if (sgn(g) != 0) {
    for (Z& c : row.coef) mpz_divexact(c.get_mpz_t(), c.get_mpz_t(), g.get_mpz_t());
    scale /= Q(g);
  }
  row.rhs = rhs * scale;
  // GLPK sees the integer row divided by a power of two near its largest entry: exact doubles
  // whenever the integers fit in 53 bits (always for rows given as doubles of similar size),
  // well scaled otherwise.
  long shift = 0;
  for (const Z& c : row.coef) {
    shift = std::max<long>(shift, static_cast<long>(mpz_sizeinbase(c.get_mpz_t(), 2)));
  }
  Q down = 1;
  mpq_div_2exp(down.get_mpq_t(), down.get_mpq_t(), static_cast<mp_bitcnt_t>(shift));
  std::vector<int> ind(row.index.size() + 1);
  std::vector<double> val(row.index.size() + 1);
  for (std::size_t k = 0; k < row.index.size(); ++k) {
    ind[k + 1] = row.index[k] + 1;
    val[k + 1] = to_double(Q(row.coef[k]) * down);
  }
  const double r = to_double(row.rhs * down);
  if (!std::isfinite(r)) throw std::invalid_argument("add_row: right-hand side not finite");
  const int i = glp_add_rows(m.lp, 1);
  glp_set_mat_row(m.lp, i, static_cast<int>(row.index.size()), ind.data(), val.data());
  switch (sense) {
    case LpSense::kGreaterEqual:
      glp_set_row_bnds(m.lp, i, GLP_LO, r, 0.0);
      break;
    case LpSense::kLessEqual:
      glp_set_row_bnds(m.lp, i, GLP_UP, 0.0, r);
      break;
    case LpSense::kEqual:
      glp_set_row_bnds(m.lp, i, GLP_FX, r, r);
      break;
  }
  m.rows.push_back(std::move(row));
  return i - 1;
}

int LinearProgram::add_row_exact_rhs(std::span<const LpRowEntry> entries, LpSense sense,
                                     const Q& rhs) {
  std::vector<std::pair<int, Q>> q;
  q.reserve(entries.size());
  for (const LpRowEntry& e : entries) {
    if (!std::isfinite(e.value)) throw std::invalid_argument("add_row: coefficient not finite");
    q.emplace_back(e.index, to_rational(e.value));
  }
  return add_row_q(q, sense, rhs);
}

int LinearProgram::add_row(std::span<const LpRowEntry> entries, LpSense sense, double rhs) {
  if (!std::isfinite(rhs)) throw std::invalid_argument("add_row: right-hand side not finite");
  return add_row_exact_rhs(entries, sense, to_rational(rhs));
}

int LinearProgram::add_dense_row(std::span<const double> a, LpSense sense, double rhs) {
  if (static_cast<int>(a.size()) != impl_->n) {
    throw std::invalid_argument("add_dense_row: wrong number of coefficients");
  }
  std::vector<LpRowEntry> e;
  for (int j = 0; j < impl_->n; ++j) {
    if (a[j] != 0.0) e.push_back({j, a[j]});
  }
  return add_row(e, sense, rhs);
}

void LinearProgram::remove_rows(std::vector<int> list) {
  Impl& m = *impl_;
  std::sort(list.begin(), list.end());
  list.erase(std::unique(list.begin(), list.end()), list.end());
  if (list.empty()) return;
  std::vector<int> num(list.size() + 1);
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (list[k] < 0 || list[k] >= num_rows()) throw std::invalid_argument("remove_rows: range");
    num[k + 1] = list[k] + 1;
  }
  glp_del_rows(m.lp, static_cast<int>(list.size()), num.data());
  for (auto it = list.rbegin(); it != list.rend(); ++it) m.rows.erase(m.rows.begin() + *it);
  // Removing a tight (non-basic) row leaves too many basic variables: start afresh then.
  int basic = 0;
  for (int i = 1; i <= num_rows(); ++i) basic += glp_get_row_stat(m.lp, i) == GLP_BS;
  for (int j = 1; j <= m.n; ++j) basic += glp_get_col_stat(m.lp, j) == GLP_BS;
  if (basic != num_rows()) glp_std_basis(m.lp);
  m.marks.clear();
}

int LinearProgram::checkpoint() {
  Impl& m = *impl_;
  Impl::Mark mk{num_rows(), {}, {}};
  for (int i = 1; i <= num_rows(); ++i) mk.row_stat.push_back(glp_get_row_stat(m.lp, i));
  for (int j = 1; j <= m.n; ++j) mk.col_stat.push_back(glp_get_col_stat(m.lp, j));
  m.marks.push_back(std::move(mk));
  return static_cast<int>(m.marks.size()) - 1;
}

void LinearProgram::rollback(int mark) {
  Impl& m = *impl_;
  if (mark < 0 || mark >= static_cast<int>(m.marks.size())) {
    throw std::invalid_argument("rollback: unknown mark");
  }
  Impl::Mark mk = std::move(m.marks[mark]);
  m.marks.resize(mark);
  const int extra = num_rows() - mk.num_rows;
  if (extra > 0) {
    std::vector<int> num(extra + 1);
    for (int k = 0; k < extra; ++k) num[k + 1] = mk.num_rows + k + 1;
    glp_del_rows(m.lp, extra, num.data());
    m.rows.resize(mk.num_rows);
  }
  for (int i = 1; i <= mk.num_rows; ++i) glp_set_row_stat(m.lp, i, mk.row_stat[i - 1]);
  for (int j = 1; j <= m.n; ++j) glp_set_col_stat(m.lp, j, mk.col_stat[j - 1]);
}

void LinearProgram::set_objective(std::span<const double> c, bool maximise) {
  Impl& m = *impl_;
  if (static_cast<int>(c.size()) != m.n) throw std::invalid_argument("set_objective: size");
  glp_set_obj_dir(m.lp, maximise ? GLP_MAX : GLP_MIN);
  for (int j = 0; j < m.n; ++j) {
    if (!std::isfinite(c[j])) throw std::invalid_argument("set_objective: not finite");
    glp_set_obj_coef(m.lp, j + 1, c[j]);
  }
  m.objective.assign(c.begin(), c.end());
  m.maximise = maximise;
}

LpStatus LinearProgram::solve() {
  Impl& m = *impl_;
  m.has_point = false;
  m.exact_point.reset();
  if (glp_get_num_rows(m.lp) > 0 && glp_get_num_cols(m.lp) > 0) {
    bool warm = true;
    int ret = m.glpk_solve();
    if (ret == GLP_EBADB || ret == GLP_ESING || ret == GLP_ECOND) {
      // The kept basis is unusable (singular after row changes): an advanced basis instead.
      warm = false;
      glp_adv_basis(m.lp, 0);
      ret = m.glpk_solve();
      if (ret != 0) {
        glp_std_basis(m.lp);
        ret = m.glpk_solve();
      }
    }
    if (warm) ++m.counters.warm_starts;
    m.last = ret == 0 ? m.status_now() : LpStatus::kFailed;
    // Numerical trouble in floating point: the exact simplex decides feasibility.
    if (m.last == LpStatus::kFailed) m.run_exact();
  } else {
    // No rows or no columns: GLPK refuses; the answer is immediate.
    m.last = LpStatus::kOptimal;
    for (const StoredRow& r : m.rows) {
      const int c = cmp(Q(0), r.rhs);
      if ((r.sense == LpSense::kGreaterEqual && c < 0) ||
          (r.sense == LpSense::kLessEqual && c > 0) || (r.sense == LpSense::kEqual && c != 0)) {
        m.last = LpStatus::kInfeasible;
      }
    }
  }
  m.has_point = m.last == LpStatus::kOptimal || m.last == LpStatus::kUnbounded;
  return m.last;
}

LpStatus LinearProgram::solve_exact() {
  impl_->run_exact();
  return impl_->last;
}

std::vector<double> LinearProgram::primal() const {
  std::vector<double> x(impl_->n, 0.0);
  if (glp_get_num_rows(impl_->lp) == 0) return x;
  for (int j = 0; j < impl_->n; ++j) x[j] = glp_get_col_prim(impl_->lp, j + 1);
  return x;
}

double LinearProgram::objective_value() const { return glp_get_obj_val(impl_->lp); }

bool LinearProgram::satisfies_exactly(const QVector& x) const { return impl_->satisfies(x); }

std::optional<QVector> LinearProgram::exact_witness() {
  Impl& m = *impl_;
  if (!m.has_point) return std::nullopt;
  if (glp_get_num_rows(m.lp) == 0 || m.n == 0) {
    QVector zero(m.n, Q(0));
    if (m.satisfies(zero)) return zero;
    return std::nullopt;
  }
  if (m.exact_point) return m.exact_point;
  // Fast path: the float basis, solved exactly. It fails only when the float basis is not
  // exactly feasible (rounding at a near-degenerate vertex); the exact simplex decides then.
  if (auto x = m.basis_point(); x && m.satisfies(*x)) return x;
  m.run_exact();
  if (m.exact_point && m.satisfies(*m.exact_point)) return m.exact_point;
  return std::nullopt;
}

LpStatus LinearProgram::confirm_feasible(LpStatus st, std::optional<QVector>& witness) {
  witness.reset();
  if (st != LpStatus::kOptimal) return st;
  witness = exact_witness();  // falls back to the exact simplex itself
  if (witness) return LpStatus::kOptimal;
  if (solve_exact() == LpStatus::kOptimal) {
    witness = exact_witness();
    if (witness) return LpStatus::kOptimal;
    throw InternalError("exact simplex: feasible without a checkable point");
  }
  return LpStatus::kInfeasible;
}

bool LinearProgram::is_farkas_certificate(const FarkasCertificate& f) const {
  const Impl& m = *impl_;
  if (f.multipliers.size() != m.rows.size()) return false;
  const ScaledVector sz = to_scaled(f.multipliers);
  std::vector<Z> combo(m.n);
  Q rhs = 0;
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    const Q& z = f.multipliers[i];
    const StoredRow& r = m.rows[i];
    if (r.sense == LpSense::kGreaterEqual && sgn(z) < 0) return false;
    if (r.sense == LpSense::kLessEqual && sgn(z) > 0) return false;
    if (sgn(z) == 0) continue;
    for (std::size_t t = 0; t < r.index.size(); ++t) {
      mpz_addmul(combo[r.index[t]].get_mpz_t(), r.coef[t].get_mpz_t(), sz.num[i].get_mpz_t());
    }
    rhs += z * r.rhs;
  }
  for (const Z& c : combo) {
    if (sgn(c) != 0) return false;
  }
  // sum z_i a_i = 0 but sum z_i b_i > 0: any x would give 0 = z.(A x) >= z.b > 0.
  return sgn(rhs) > 0;
}

std::optional<FarkasCertificate> LinearProgram::exact_farkas() {
  const Impl& m = *impl_;
  for (const Bounds& b : m.bounds) {
    if (std::isfinite(b.lower) || std::isfinite(b.upper)) {
      throw InternalError("exact_farkas: bounded variables are not supported");
    }
  }
  // Multiplier LP: z_i >= 0 (>= rows), <= 0 (<= rows), free (= rows);
  // sum_i z_i a_ij = 0 for every variable j, sum_i z_i b_i = 1.
  const int k = static_cast<int>(m.rows.size());
  if (k == 0) return std::nullopt;
  LinearProgram aux(k);
  for (int i = 0; i < k; ++i) {
    switch (m.rows[i].sense) {
      case LpSense::kGreaterEqual:
        aux.set_bounds(i, 0.0, std::numeric_limits<double>::infinity());
        break;
      case LpSense::kLessEqual:
        aux.set_bounds(i, -std::numeric_limits<double>::infinity(), 0.0);
        break;
      case LpSense::kEqual:
        break;
    }
  }
  std::vector<std::vector<std::pair<int, Q>>> cols(m.n);
  for (int i = 0; i < k; ++i) {
    const StoredRow& r = m.rows[i];
    for (std::size_t t = 0; t < r.index.size(); ++t) cols[r.index[t]].emplace_back(i, Q(r.coef[t]));
  }
  for (int j = 0; j < m.n; ++j) {
    if (!cols[j].empty()) aux.add_row_q(cols[j], LpSense::kEqual, Q(0));
  }
  std::vector<std::pair<int, Q>> brow;
  for (int i = 0; i < k; ++i) {
    if (sgn(m.rows[i].rhs) != 0) brow.emplace_back(i, m.rows[i].rhs);
  }
  if (brow.empty()) return std::nullopt;  // b = 0: the origin is feasible
  aux.add_row_q(brow, LpSense::kEqual, Q(1));
  std::optional<QVector> z;
  if (aux.solve() == LpStatus::kOptimal) z = aux.exact_witness();
  if (!z && aux.solve_exact() == LpStatus::kOptimal) z = aux.exact_witness();
  impl_->counters.solves += aux.counters().solves;
  impl_->counters.exact_solves += aux.counters().exact_solves;
  if (!z) return std::nullopt;
  FarkasCertificate f{std::move(*z)};
  if (!is_farkas_certificate(f)) return std::nullopt;
  return f;
}

bool decide_feasible(LinearProgram& lp, long& solves, std::optional<QVector>* witness) {
  ++solves;
  std::optional<QVector> w;
  const LpStatus st = lp.confirm_feasible(lp.solve(), w);
  if (st == LpStatus::kOptimal) {
    if (witness != nullptr) *witness = std::move(w);
    return true;
  }
  if (st == LpStatus::kInfeasible && lp.exact_farkas()) return false;
  ++solves;
  if (lp.solve_exact() != LpStatus::kOptimal) return false;
  if (witness != nullptr) *witness = lp.exact_witness();
  return true;
}

}  // namespace tsep::detail
