// One-shot separability of polygons (Chapter 2): single-handed by the non-directional blocking
// graph over the critical directions, m-handed by unboundedness tests in composite space
// (Table 2.1) and branch-and-bound over the disjunctions of separated pairs (2.2.5).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include "lp/linear_program.hpp"
#include "oneshot/scene_2d.hpp"
#include "tsep/error.hpp"
#include "unbounded/exact_cell.hpp"

namespace tsep::detail {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

QPoint2 neg(const QPoint2& a) { return {-a.x, -a.y}; }
QPoint2 add(const QPoint2& a, const QPoint2& b) { return {a.x + b.x, a.y + b.y}; }
QPoint2 sub(const QPoint2& a, const QPoint2& b) { return {a.x - b.x, a.y - b.y}; }
Q cross(const QPoint2& a, const QPoint2& b) { return a.x * b.y - a.y * b.x; }
Q dotp(const QPoint2& a, const QPoint2& b) { return a.x * b.x + a.y * b.y; }
bool is_zero(const QPoint2& a) { return sgn(a.x) == 0 && sgn(a.y) == 0; }
bool same(const QPoint2& a, const QPoint2& b) { return a.x == b.x && a.y == b.y; }

// Angular order from (1, 0) counterclockwise, exact.
int half(const QPoint2& u) { return (sgn(u.y) > 0 || (sgn(u.y) == 0 && sgn(u.x) > 0)) ? 0 : 1; }
bool angle_less(const QPoint2& a, const QPoint2& b) {
  const int ha = half(a), hb = half(b);
  if (ha != hb) return ha < hb;
  return sgn(cross(a, b)) > 0;
}
bool same_direction(const QPoint2& a, const QPoint2& b) {
  return sgn(cross(a, b)) == 0 && sgn(dotp(a, b)) > 0;
}

// Relative motion of a pair (a, b), a < b, when a moves by va and b by vb: x = p_a - p_b.
bool relative_ok(const PairSpace2& pr, const QPoint2& w) {
  return is_zero(w) || direction_in(pr.separating, w);
}

// max over the obstacle's vertices of w.v: beyond it along w the pair is apart.
Q extent_along(const PairSpace2& pr, const QPoint2& w) {
  bool first = true;
  Q best = 0;
  for (const ObstaclePiece2& piece : pr.obstacle) {
    for (const QPoint2& v : piece.vertices) {
      Q s = dotp(w, v);
      if (first || s > best) best = s;
      first = false;
    }
  }
  return best;
}

// The smallest power of two T >= 1 with T |w|^2 > extent for every moving pair: after moving
// by T times the velocities, every pair with distinct velocities is apart.
double apart_scale(const Scene2& sc, const std::vector<QPoint2>& vel) {
  Q need = 1;
  for (const PairSpace2& pr : sc.pairs) {
    const QPoint2 w = sub(vel[pr.i], vel[pr.j]);
    if (is_zero(w)) continue;
    Q t = extent_along(pr, w) / dotp(w, w);
    if (t >= need) need = t;
  }
  double scale = 1.0;
  while (Q(scale) <= need) scale *= 2.0;
  return scale;
}

std::vector<double> to_doubles(const QPoint2& p) { return {to_double(p.x), to_double(p.y)}; }

// Exact validity of one-shot velocities (doubles): fixed parts rest, every pair's relative
// velocity is zero or a separating direction, some pair moves apart.
bool velocities_valid(const Scene2& sc, const std::vector<QPoint2>& vel) {
  bool moving = false;
  for (int i = 0; i < sc.k; ++i) {
    if (sc.fixed[i] && !is_zero(vel[i])) return false;
  }
  for (const PairSpace2& pr : sc.pairs) {
    const QPoint2 w = sub(vel[pr.i], vel[pr.j]);
    if (!relative_ok(pr, w)) return false;
    moving = moving || !is_zero(w);
  }
  return moving;
}

// Nearest doubles of exact velocities that are still valid: the exact integers when they fit,
// else the vector scaled by powers of two and rounded, checked exactly.
std::optional<std::vector<QPoint2>> double_velocities(const Scene2& sc,
                                                      const std::vector<QPoint2>& exact) {
  auto rounded = [&](const Q& scale) {
    std::vector<QPoint2> v(exact.size());
    for (std::size_t i = 0; i < exact.size(); ++i) {
      v[i] = {to_rational(to_double(exact[i].x * scale)),
              to_rational(to_double(exact[i].y * scale))};
    }
    return v;
  };
  Q largest = 0;
  for (const QPoint2& p : exact) largest = std::max({largest, Q(abs(p.x)), Q(abs(p.y))});
  if (sgn(largest) == 0) return std::nullopt;
  const Q one(1);
  const Q inv = one / largest;
  for (const Q* scale : {&one, &inv}) {
    auto v = rounded(*scale);
    if (velocities_valid(sc, v)) return v;
  }
  return std::nullopt;
}

// The result fields common to single and oneshot, from valid double velocities.
void fill_motion(const Scene2& sc, const std::vector<QPoint2>& vel, QueryResult& res) {
  const double scale = apart_scale(sc, vel);
  res.velocities.clear();
  PlanStep step;
  std::vector<QPoint2> distinct;
  for (int i = 0; i < sc.k; ++i) {
    res.velocities.push_back(to_doubles(vel[i]));
    if (!is_zero(vel[i])) {
      step.moves.push_back({i, {to_double(vel[i].x) * scale, to_double(vel[i].y) * scale}});
      if (std::none_of(distinct.begin(), distinct.end(),
                       [&](const QPoint2& d) { return same(d, vel[i]); })) {
        distinct.push_back(vel[i]);
      }
    }
  }
  res.hands = static_cast<int>(distinct.size());
  res.plan.steps = {step};
  // Groups: parts with equal velocities stay together; the resting parts first.
  res.groups.clear();
  std::vector<char> done(sc.k, 0);
  for (int i = 0; i < sc.k; ++i) {
    if (done[i]) continue;
    std::vector<int> g;
    for (int j = i; j < sc.k; ++j) {
      if (!done[j] && same(vel[i], vel[j])) {
        g.push_back(j);
        done[j] = 1;
      }
    }
    res.groups.push_back(std::move(g));
  }
  std::stable_partition(res.groups.begin(), res.groups.end(),
                        [&](const std::vector<int>& g) { return is_zero(vel[g[0]]); });
}

bool out_of_time(const QueryOptions& o, Clock::time_point t0) {
  return o.time_limit > 0.0 && since(t0) > o.time_limit;
}

}  // namespace

// ---- Single-handed: non-directional blocking graph (Schweikard and Wilson) -------------

QueryResult single_2d(const Assembly&, const Scene2& sc, const QueryOptions& opt) {
  const auto t0 = Clock::now();
  QueryResult res;
  res.query = Query::kSingle;
  // Critical directions: where some pair's separating set begins or ends, for either part
  // moving. Between two consecutive ones the blocking graph is constant.
  std::vector<QPoint2> crit;
  for (const PairSpace2& pr : sc.pairs) {
    for (const DirectionArc& a : pr.separating) {
      if (a.full) continue;
      for (const QPoint2& d : {a.from, a.to}) {
        crit.push_back(d);
        crit.push_back(neg(d));
      }
    }
  }
  std::sort(crit.begin(), crit.end(), angle_less);
  crit.erase(std::unique(crit.begin(), crit.end(), same_direction), crit.end());
  // Candidates: one direction inside each open region first (its doubles are robust), then the
  // critical directions themselves.
  std::vector<QPoint2> cand;
  if (crit.empty()) {
    cand.push_back({Q(1), Q(0)});
  } else {
    for (std::size_t a = 0; a < crit.size(); ++a) {
      const QPoint2& c0 = crit[a];
      const QPoint2& c1 = crit[(a + 1) % crit.size()];
      if (crit.size() > 1 && sgn(cross(c0, c1)) > 0) {
        cand.push_back(add(c0, c1));  // strictly between two directions less than pi apart
      } else {
        cand.push_back({-c0.y, c0.x});  // a quarter turn: inside a region of at least pi
      }
    }
    cand.insert(cand.end(), crit.begin(), crit.end());
  }
  auto blocked = [&](int mover, int rest, const QPoint2& u) {
    return mover < rest ? !direction_in(sc.pair(mover, rest).separating, u)
                        : !direction_in(sc.pair(rest, mover).separating, neg(u));
  };
  std::vector<int> best_set;
  QPoint2 best_dir;
  // The smallest moving set wins; among equally small ones an axis direction (what a person
  // would try first) beats a slanted one.
  auto axis = [](const QPoint2& d) { return sgn(d.x) == 0 || sgn(d.y) == 0; };
  auto better = [&](const std::vector<int>& set, const QPoint2& u) {
    if (best_set.empty() || set.size() < best_set.size()) return true;
    return set.size() == best_set.size() && axis(u) && !axis(best_dir);
  };
  for (const QPoint2& u0 : cand) {
    if (out_of_time(opt, t0)) {
      res.verdict = Verdict::kUndecided;
      res.reason = "time_limit";
      res.stats.seconds = since(t0);
      return res;
    }
    // A double direction for the candidate, checked below exactly as the exact one would be.
    Q largest = std::max(Q(abs(u0.x)), Q(abs(u0.y)));
    QPoint2 u{to_rational(to_double(u0.x / largest)), to_rational(to_double(u0.y / largest))};
    if (!same_direction(u, u0)) {
      // Rounding moved a critical direction: keep the exact one if it is a double already.
      u = {to_rational(to_double(u0.x)), to_rational(to_double(u0.y))};
      if (!same(u, u0)) continue;
    }
    if (opt.target >= 0) {
      // The target must end up alone: it leaves by itself, or everything else leaves it.
      const int t = opt.target;
      bool alone = !sc.fixed[t];
      bool rest = true;
      for (int b = 0; b < sc.k; ++b) {
        if (b == t) continue;
        alone = alone && !blocked(t, b, u);
        rest = rest && !sc.fixed[b] && !blocked(b, t, u);
      }
      std::vector<int> set;
      if (alone) {
        set = {t};
      } else if (rest) {
        for (int b = 0; b < sc.k; ++b) {
          if (b != t) set.push_back(b);
        }
      }
      if (!set.empty() && better(set, u)) {
        best_set = set;
        best_dir = u;
      }
      continue;
    }
    // The blocking relation for u, computed at most once per pair of parts (each test is an
    // exact comparison of directions) and shared by the closures of all parts.
    std::vector<signed char> memo(static_cast<std::size_t>(sc.k) * sc.k, -1);
    auto blk = [&](int a, int b) {
      signed char& m = memo[static_cast<std::size_t>(a) * sc.k + b];
      if (m < 0) m = blocked(a, b, u) ? 1 : 0;
      return m == 1;
    };
    for (int s = 0; s < sc.k; ++s) {
      if (sc.fixed[s]) continue;
      // The closure of s under "is blocked by": everything that must move with s.
      std::vector<char> in(sc.k, 0);
      std::vector<int> stack{s};
      in[s] = 1;
      bool hits_fixed = false;
      while (!stack.empty() && !hits_fixed) {
        const int a = stack.back();
        stack.pop_back();
        for (int b = 0; b < sc.k; ++b) {
          if (in[b] || b == a) continue;
          if (blk(a, b)) {
            if (sc.fixed[b]) {
              hits_fixed = true;
              break;
            }
            in[b] = 1;
            stack.push_back(b);
          }
        }
      }
      if (hits_fixed) continue;
      std::vector<int> set;
      for (int b = 0; b < sc.k; ++b) {
        if (in[b]) set.push_back(b);
      }
      if (static_cast<int>(set.size()) == sc.k) continue;
      if (better(set, u)) {
        best_set = set;
        best_dir = u;
      }
    }
  }
  res.stats.seconds = since(t0);
  if (best_set.empty()) {
    res.verdict = Verdict::kNotSeparable;
    res.groups = {};
    return res;
  }
  std::vector<QPoint2> vel(sc.k, QPoint2{Q(0), Q(0)});
  for (int i : best_set) vel[i] = best_dir;
  res.verdict = Verdict::kSeparable;
  fill_motion(sc, vel, res);
  res.stats.seconds = since(t0);
  return res;
}

// ---- M-handed one-shot: composite space, Table 2.1 and branch-and-bound ----------------

namespace {

// The convex cones whose union is an arc of directions (closed), each as normals n with the
// cone = {x : n.x >= 0 for every n}, plus a flag for the line equality of a single direction.
struct Cone {
  std::vector<QPoint2> ge;  // n.x >= 0
  std::vector<QPoint2> eq;  // n.x = 0
};

std::vector<Cone> cones_of_arc(const DirectionArc& a) {
  if (a.full) return {Cone{}};
  const QPoint2& f = a.from;
  const QPoint2& t = a.to;
  const int c = sgn(cross(f, t));
  if (c == 0 && sgn(dotp(f, t)) > 0) {
    // A single direction d: the ray {s d : s >= 0}.
    return {Cone{{f}, {{-f.y, f.x}}}};
  }
  auto small = [](const QPoint2& s, const QPoint2& e) {
    // An arc of at most pi from s to e: cross(s, x) >= 0 and cross(x, e) >= 0.
    return Cone{{{-s.y, s.x}, {e.y, -e.x}}, {}};
  };
  if (c > 0 || (c == 0 && sgn(dotp(f, t)) < 0)) return {small(f, t)};
  // More than pi: split at m = -(f + t), which lies strictly inside the arc (f + t points into
  // the blocked complement, an arc of less than pi).
  const QPoint2 m = neg(add(f, t));
  return {small(f, m), small(m, t)};
}

std::vector<Cone> cones_of(const PairSpace2& pr) {
  // Every direction blocked: the relative velocity must be zero, as two equalities (the rank
  // step of the unboundedness test decides them without an LP, unlike the three inequalities
  // of the pair space's cone {0}).
  if (pr.separating.empty()) return {Cone{{}, {{Q(1), Q(0)}, {Q(0), Q(1)}}}};
  // Any other convex separate(i,j) (one arc of at most pi, or one direction) comes with its
  // cone from the pair space; only the remaining pairs are cut into cones here.
  if (pr.convex) return {Cone{pr.cone_normals, {}}};
  std::vector<Cone> out;
  for (const DirectionArc& a : pr.separating) {
    for (Cone& c : cones_of_arc(a)) out.push_back(std::move(c));
  }
  return out;
}

void add_cone_rows(ExactCell& cell, int i, int j, const Cone& cone) {
  auto row = [&](const QPoint2& n, RowType t) {
    ExactCellRow r;
    r.type = t;
    if (sgn(n.x) != 0) {
      r.entries.emplace_back(2 * i, n.x);
      r.entries.emplace_back(2 * j, -n.x);
    }
    if (sgn(n.y) != 0) {
      r.entries.emplace_back(2 * i + 1, n.y);
      r.entries.emplace_back(2 * j + 1, -n.y);
    }
    cell.rows.push_back(std::move(r));
  };
  for (const QPoint2& n : cone.ge) row(n, RowType::kGreaterEqual);
  for (const QPoint2& n : cone.eq) row(n, RowType::kEqual);
}

bool full_pair(const PairSpace2& pr) {
  return std::any_of(pr.separating.begin(), pr.separating.end(),
                     [](const DirectionArc& a) { return a.full; });
}

// Lower bound of the distance between the parts of a pair (the origin to the obstacle), for
// ordering: closer pairs constrain more (2.2.5).
double pair_distance(const PairSpace2& pr) {
  double best = std::numeric_limits<double>::infinity();
  for (const ObstaclePiece2& piece : pr.obstacle) {
    double d = 0.0;
    for (std::size_t e = 0; e < piece.normals.size(); ++e) {
      d = std::max(d, -to_double(piece.offsets[e]) / std::max(piece.norms_up[e], 1e-300));
    }
    best = std::min(best, d);
  }
  return best;
}

}  // namespace

namespace {

// A vector g with g.w > 0 for every non-zero w of a pointed cone (n1 + n2 for a sector below
// pi, the direction itself for a ray); nullopt for a cone that is not pointed.
std::optional<QPoint2> pointed_normal(const Cone& c) {
  if (!c.eq.empty()) {
    if (c.eq.size() == 1 && c.ge.size() == 1) return c.ge[0];  // a ray
    return std::nullopt;                                       // {0}
  }
  if (c.ge.size() != 2) return std::nullopt;
  if (sgn(cross(c.ge[0], c.ge[1])) == 0) return std::nullopt;  // a half-plane
  return add(c.ge[0], c.ge[1]);
}

// Splits half-planes into two quarter-planes so that every cone is pointed (or {0}).
std::vector<Cone> pointed_cones(std::vector<Cone> cones) {
  std::vector<Cone> out;
  for (Cone& c : cones) {
    if (c.eq.empty() && c.ge.size() == 2 && sgn(cross(c.ge[0], c.ge[1])) == 0 &&
        sgn(dotp(c.ge[0], c.ge[1])) > 0) {
      // {n.w >= 0}: the quarter-planes on either side of n.
      const QPoint2 n = c.ge[0];
      const QPoint2 t{-n.y, n.x};  // along the boundary line
      out.push_back(Cone{{n, t}, {}});
      out.push_back(Cone{{n, neg(t)}, {}});
    } else {
      out.push_back(std::move(c));
    }
  }
  return out;
}

enum class Compat { kCompatible, kIncompatible, kUnknown };

LpSense sense_of(RowType t) {
  return t == RowType::kEqual ? LpSense::kEqual : LpSense::kGreaterEqual;
}

// The base cell as an LP, kept while the cones of the disjunctions are tested against it: each
// test adds its rows after a checkpoint and rolls back, so it warm-starts from the base basis.
LinearProgram base_lp(const ExactCell& base) {
  LinearProgram lp(base.dimension);
  for (const ExactCellRow& r : base.rows) lp.add_row_q(r.entries, sense_of(r.type), r.b);
  return lp;
}

// Whether the base cell allows the pair a non-zero relative velocity inside the cone: the
// feasibility of base, cone, g.w = 1, decided by LP and certified exactly (a witness or a
// Farkas certificate); kUnknown when neither certificate could be confirmed.
Compat compatible(LinearProgram& lp, int i, int j, const Cone& c, long& lp_solves) {
  const auto g = pointed_normal(c);
  if (!g) return Compat::kCompatible;  // {0} or not pointed: keep it (conservative)
  const int mark = lp.checkpoint();
  ExactCell extra;
  extra.dimension = lp.num_vars();
  add_cone_rows(extra, i, j, c);
  for (const ExactCellRow& r : extra.rows) lp.add_row_q(r.entries, sense_of(r.type), r.b);
  std::vector<std::pair<int, Q>> norm;
  if (sgn(g->x) != 0) {
    norm.emplace_back(2 * i, g->x);
    norm.emplace_back(2 * j, -g->x);
  }
  if (sgn(g->y) != 0) {
    norm.emplace_back(2 * i + 1, g->y);
    norm.emplace_back(2 * j + 1, -g->y);
  }
  lp.add_row_q(norm, LpSense::kEqual, Q(1));
  ++lp_solves;
  std::optional<QVector> witness;
  const LpStatus st = lp.confirm_feasible(lp.solve(), witness);
  Compat answer = Compat::kUnknown;
  if (st == LpStatus::kOptimal) {
    answer = Compat::kCompatible;
  } else if (st == LpStatus::kInfeasible && lp.exact_farkas()) {
    answer = Compat::kIncompatible;
  }
  lp.rollback(mark);
  return answer;
}

}  // namespace

QueryResult oneshot_2d(const Assembly&, const Scene2& sc, const QueryOptions& opt) {
  const auto t0 = Clock::now();
  QueryResult res;
  res.query = Query::kOneshot;
  // Base cell: the fixed parts rest, the convex pairs (conjunctions) hold.
  ExactCell base;
  base.dimension = 2 * sc.k;
  for (int i = 0; i < sc.k; ++i) {
    if (!sc.fixed[i]) continue;
    for (int c = 0; c < 2; ++c) base.rows.push_back({{{2 * i + c, Q(1)}}, RowType::kEqual, Q(0)});
  }
  struct Disjunction {
    int pair;
    std::vector<Cone> cones;
    double distance;
  };
  std::vector<Disjunction> disj;
  for (std::size_t p = 0; p < sc.pairs.size(); ++p) {
    const PairSpace2& pr = sc.pairs[p];
    if (full_pair(pr)) continue;
    std::vector<Cone> cones = cones_of(pr);
    if (cones.size() == 1) {
      add_cone_rows(base, pr.i, pr.j, cones[0]);
    } else {
      disj.push_back({static_cast<int>(p), std::move(cones), pair_distance(pr)});
    }
  }
  // Reduction by the base cell (2.2.4, Table 2.2 step 3): a cone of a disjunction in which the
  // base cell allows the pair no non-zero relative velocity can be dropped (w = 0 lies in every
  // cone); a disjunction left with one cone becomes a conjunction and joins the base cell,
  // which may in turn reduce others. Repeated until nothing changes. Sound: no solution of the
  // whole expression is lost, and every dropped cone is backed by an exact Farkas certificate.
  for (auto& d : disj) d.cones = pointed_cones(std::move(d.cones));
  for (bool changed = true; changed && !disj.empty();) {
    changed = false;
    LinearProgram lp = base_lp(base);
    for (std::size_t q = 0; q < disj.size();) {
      const PairSpace2& pr = sc.pairs[disj[q].pair];
      std::vector<Cone> keep;
      for (const Cone& c : disj[q].cones) {
        if (compatible(lp, pr.i, pr.j, c, res.stats.lp_solves) != Compat::kIncompatible) {
          keep.push_back(c);
        }
      }
      if (keep.size() <= 1) {
        // One cone left: a conjunction. None: the pair must keep its relative position.
        const Cone fixed = keep.empty() ? Cone{{}, {{Q(1), Q(0)}, {Q(0), Q(1)}}} : keep[0];
        const std::size_t first = base.rows.size();
        add_cone_rows(base, pr.i, pr.j, fixed);
        // The base grew: the kept LP grows with it (rows only added, so its basis stays valid).
        for (std::size_t r = first; r < base.rows.size(); ++r) {
          lp.add_row_q(base.rows[r].entries, sense_of(base.rows[r].type), base.rows[r].b);
        }
        disj.erase(disj.begin() + static_cast<long>(q));
        changed = true;
        continue;
      }
      if (keep.size() < disj[q].cones.size()) changed = true;
      disj[q].cones = std::move(keep);
      ++q;
    }
  }
  std::stable_sort(disj.begin(), disj.end(), [](const Disjunction& a, const Disjunction& b) {
    return a.distance < b.distance;
  });
  std::optional<std::vector<QPoint2>> found;
  bool limit = false;
  // Depth-first over the violated disjunctions only: a node's cell is tested; if its direction
  // satisfies every remaining disjunction the search is over, else every solution inside the
  // cell lies in one of the cones of the first violated disjunction, which are branched on
  // (complete: the union of the children is the cell intersected with that disjunction).
  std::function<bool(ExactCell&, std::vector<char>&)> dfs = [&](ExactCell& cell,
                                                                std::vector<char>& used) -> bool {
    if (out_of_time(opt, t0) ||
        (opt.max_cells > 0 && res.stats.unboundedness_tests >= opt.max_cells)) {
      limit = true;
      return false;
    }
    ++res.stats.unboundedness_tests;  // one per node of the branch-and-bound tree
    UnboundedResult u = test_unboundedness_exact(cell, {});
    res.stats.lp_solves += u.stats.lp_solves;
    if (u.verdict != CellVerdict::kUnbounded) return false;
    std::vector<QPoint2> vel(sc.k);
    for (int i = 0; i < sc.k; ++i) {
      vel[i] = {Q(u.direction_exact[2 * i]), Q(u.direction_exact[2 * i + 1])};
    }
    int violated = -1;
    for (std::size_t q = 0; q < disj.size(); ++q) {
      if (used[q]) continue;
      const PairSpace2& pr = sc.pairs[disj[q].pair];
      if (!relative_ok(pr, sub(vel[pr.i], vel[pr.j]))) {
        violated = static_cast<int>(q);
        break;
      }
    }
    if (violated < 0) {
      found = vel;
      return true;
    }
    used[violated] = 1;
    const PairSpace2& pr = sc.pairs[disj[violated].pair];
    for (const Cone& c : disj[violated].cones) {
      const std::size_t mark = cell.rows.size();
      add_cone_rows(cell, pr.i, pr.j, c);
      const bool ok = dfs(cell, used);
      cell.rows.resize(mark);
      if (ok || limit) {
        used[violated] = 0;
        return ok;
      }
    }
    used[violated] = 0;
    return false;
  };
  std::vector<char> used(disj.size(), 0);
  dfs(base, used);
  res.stats.seconds = since(t0);
  if (!found) {
    if (limit) {
      res.verdict = Verdict::kUndecided;
      res.reason = opt.max_cells > 0 && res.stats.unboundedness_tests >= opt.max_cells
                       ? "cell_limit"
                       : "time_limit";
    } else {
      res.verdict = Verdict::kNotSeparable;
    }
    return res;
  }
  auto vel = double_velocities(sc, *found);
  if (!vel) throw InternalError("oneshot: no double velocities for the exact direction");
  res.verdict = Verdict::kSeparable;
  fill_motion(sc, *vel, res);
  res.stats.seconds = since(t0);
  return res;
}

// ---- Scene ------------------------------------------------------------------------------

Scene2 build_scene_2d(const Assembly& a, const QueryOptions& opt) {
  Scene2 sc;
  sc.k = static_cast<int>(a.parts.size());
  sc.tolerance = opt.tolerance >= 0.0 ? opt.tolerance : a.tolerance;
  sc.fixed.assign(sc.k, 0);
  bool any = false;
  for (int i = 0; i < sc.k; ++i) {
    sc.fixed[i] = a.parts[i].fixed;
    any = any || a.parts[i].fixed;
  }
  for (int i : opt.extra_fixed) {
    if (i < 0 || i >= sc.k) throw std::invalid_argument("fixed part out of range");
    sc.fixed[i] = 1;
    any = true;
  }
  if (!any && sc.k > 0) sc.fixed[0] = 1;
  for (const Part& p : a.parts) sc.pieces.push_back(convex_pieces_2d(p));
  std::ostringstream overlaps;
  int n_overlap = 0;
  for (int i = 0; i < sc.k; ++i) {
    for (int j = i + 1; j < sc.k; ++j) {
      sc.pairs.push_back(build_pair_space_2d(i, j, sc.pieces[i], sc.pieces[j], sc.tolerance));
      const PairSpace2& pr = sc.pairs.back();
      if (pr.overlapping) {
        if (n_overlap++ < 10) {
          overlaps << (n_overlap > 1 ? "; " : "") << '"' << a.parts[i].name << "\" and \""
                   << a.parts[j].name << "\" by " << pr.overlap_depth << ' ' << a.units;
        }
      }
    }
  }
  if (n_overlap > 0) {
    std::ostringstream msg;
    msg << "initial placement overlaps beyond the tolerance " << sc.tolerance << ": "
        << overlaps.str();
    if (n_overlap > 10) msg << " (and " << n_overlap - 10 << " more pairs)";
    throw BadInputError(msg.str());
  }
  return sc;
}

}  // namespace tsep::detail
