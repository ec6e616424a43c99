// One-shot separability of polygons (Chapter 2): single-handed by the non-directional blocking
// graph over the critical directions, m-handed by unboundedness tests in composite space
// (Table 2.1) and branch-and-bound over the disjunctions of separated pairs (2.2.5).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include "io/io_util.hpp"
#include "limits.hpp"
#include "lp/linear_program.hpp"
#include "oneshot/fewest_hands.hpp"
#include "oneshot/scene_2d.hpp"
#include "pair_rules.hpp"
#include "plan/motion.hpp"
#include "tsep/error.hpp"
#include "unbounded/double_direction.hpp"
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
  const double scale = apart_scale_2d(sc, std::vector<QPoint2>(sc.k, QPoint2{Q(0), Q(0)}), vel);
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
  res.groups = groups_by_velocity(vel);
}

// The time limit, or the memory limit (limits.hpp: limit_reason tells them apart).
bool out_of_time(const QueryOptions& o, Clock::time_point t0) {
  return (o.time_limit > 0.0 && since(t0) > o.time_limit) || memory_exceeded(o);
}

const char* time_or_memory() { return memory_limit_hit() ? "memory_limit" : "time_limit"; }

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
  // Sorting millions of exact directions (a thousand parts) takes longer than a time limit may
  // allow: the comparisons look at the clock now and then.
  struct OutOfTime {};
  std::size_t compared = 0;
  try {
    std::sort(crit.begin(), crit.end(), [&](const QPoint2& a, const QPoint2& b) {
      if ((++compared & 0xFFFF) == 0 && out_of_time(opt, t0)) throw OutOfTime{};
      return angle_less(a, b);
    });
  } catch (const OutOfTime&) {
    res.verdict = Verdict::kUndecided;
    res.reason = time_or_memory();
    res.stats.seconds = since(t0);
    return res;
  }
  crit.erase(std::unique(crit.begin(), crit.end(), same_direction), crit.end());
  // Candidates: one direction inside each open region first, then the critical directions
  // themselves. A region's candidate may be any direction strictly inside it (the blocking graph
  // is constant there), so it is rounded to doubles and kept if still inside; a critical
  // direction must be exact: its primitive integer vector, when that is a double vector.
  struct Candidate {
    QPoint2 u;
    bool region;
    QPoint2 lo, hi;  // region: strictly between lo and hi (counterclockwise); lo == hi: all but lo
  };
  std::vector<Candidate> cand;
  if (crit.empty()) {
    cand.push_back({{Q(1), Q(0)}, false, {}, {}});
  } else {
    for (std::size_t a = 0; a < crit.size(); ++a) {
      const QPoint2& c0 = crit[a];
      const QPoint2& c1 = crit[(a + 1) % crit.size()];
      if (crit.size() > 1 && sgn(cross(c0, c1)) > 0) {
        cand.push_back({add(c0, c1), true, c0, c1});  // between two directions less than pi apart
      } else {
        cand.push_back({{-c0.y, c0.x}, true, c0, c1});  // a quarter turn: a region of at least pi
      }
    }
    for (const QPoint2& c : crit) cand.push_back({c, false, {}, {}});
  }
  // Strictly inside the open region from lo to hi (counterclockwise; lo == hi: all but lo).
  auto inside = [](const QPoint2& u, const QPoint2& lo, const QPoint2& hi) {
    if (same_direction(u, lo) || same_direction(u, hi)) return false;
    if (same_direction(lo, hi)) return true;
    // Angles measured from lo: u must come before hi.
    auto rel = [&](const QPoint2& v) { return QPoint2{dotp(lo, v), cross(lo, v)}; };
    return angle_less(rel(u), rel(hi));
  };
  bool unrepresentable = false;  // a critical direction that separates has no double form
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
  for (const Candidate& c : cand) {
    if (out_of_time(opt, t0)) {
      res.verdict = Verdict::kUndecided;
      res.reason = time_or_memory();
      res.stats.seconds = since(t0);
      return res;
    }
    const QPoint2& u0 = c.u;
    QPoint2 u;
    bool exact_only = false;  // evaluated exactly, but not representable as doubles
    if (c.region) {
      const Q largest = std::max(Q(abs(u0.x)), Q(abs(u0.y)));
      u = {to_rational(to_double(u0.x / largest)), to_rational(to_double(u0.y / largest))};
      if (!inside(u, c.lo, c.hi)) {
        u = u0;
        exact_only = true;
      }
    } else {
      const QVector p = primitive_integer_vector(QVector{u0.x, u0.y});
      u = {p[0], p[1]};
      exact_only = to_rational(to_double(u.x)) != u.x || to_rational(to_double(u.y)) != u.y;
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
      if (!set.empty() && exact_only) {
        unrepresentable = true;
      } else if (!set.empty() && better(set, u)) {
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
      if (exact_only) {
        unrepresentable = true;
      } else if (better(set, u)) {
        best_set = set;
        best_dir = u;
      }
    }
  }
  res.stats.seconds = since(t0);
  if (best_set.empty() && unrepresentable) {
    // Never a wrong "not separable": a separating direction exists, only not in doubles.
    throw InternalError("single: the only separating directions have no double representation");
  }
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

// A convex cone of relative velocities w = v_i - v_j: {w : n.w >= 0 for n in ge, n.w = 0 for
// n in eq}.
struct Cone {
  std::vector<QPoint2> ge;
  std::vector<QPoint2> eq;
};

QPoint2 perp(const QPoint2& a) { return {-a.y, a.x}; }   // perp(a).w = cross(a, w)
QPoint2 rperp(const QPoint2& a) { return {a.y, -a.x}; }  // rperp(a).w = cross(w, a)

// The counterclockwise arc from f to t: one direction, less than pi, exactly pi, more than pi.
enum class ArcKind { kRay, kSmall, kHalf, kLarge };
ArcKind kind_of(const QPoint2& f, const QPoint2& t) {
  const int c = sgn(cross(f, t));
  if (c > 0) return ArcKind::kSmall;
  if (c < 0) return ArcKind::kLarge;
  return sgn(dotp(f, t)) > 0 ? ArcKind::kRay : ArcKind::kHalf;
}

// The closed cone of an arc of at most pi (or of one direction).
Cone small_cone(const QPoint2& f, const QPoint2& t) {
  switch (kind_of(f, t)) {
    case ArcKind::kRay:
      return Cone{{f}, {perp(f)}};
    case ArcKind::kHalf:
      return Cone{{perp(f)}, {}};
    default:
      return Cone{{perp(f), rperp(t)}, {}};
  }
}

// The alternatives whose union is a closed arc: the arc's cone, or for an arc of more than pi
// the two half-planes (a1.w >= 0) or (a2.w >= 0) of the dissertation (2.2.1) whose union it is.
std::vector<Cone> alternatives(const DirectionArc& a) {
  if (kind_of(a.from, a.to) != ArcKind::kLarge) return {small_cone(a.from, a.to)};
  return {Cone{{perp(a.from)}, {}}, Cone{{rperp(a.to)}, {}}};
}

// A region of relative velocities {w : n.w > 0 (strict), n.w >= 0 (ge), n.w = 0 (eq)}. Since
// every constraint of the base cell is homogeneous, the base cell meets such a region iff it
// meets it with n.w >= 1 for the strict rows (scale any solution): one LP.
struct Region {
  std::vector<QPoint2> strict, ge, eq;
};

// The non-zero directions of a closed arc as regions of pointed cones (each with a strict row
// g.w > 0 that excludes w = 0): arcs of pi and more are cut into pieces of less than pi.
std::vector<Region> nonzero_regions(const DirectionArc& a) {
  auto pointed = [](const QPoint2& f, const QPoint2& t) {
    if (kind_of(f, t) == ArcKind::kRay) return Region{{f}, {}, {perp(f)}};
    return Region{{add(perp(f), rperp(t))}, {perp(f), rperp(t)}, {}};
  };
  switch (kind_of(a.from, a.to)) {
    case ArcKind::kRay:
    case ArcKind::kSmall:
      return {pointed(a.from, a.to)};
    case ArcKind::kHalf: {
      const QPoint2 m = perp(a.from);
      return {pointed(a.from, m), pointed(m, a.to)};
    }
    case ArcKind::kLarge: {
      const QPoint2 m =
          neg(add(a.from, a.to));  // strictly inside the arc, less than pi from either end
      return {pointed(a.from, m), pointed(m, a.to)};
    }
  }
  return {};
}

// The open arc of directions strictly between g0 and g1 (counterclockwise) as regions; g0 and
// g1 the same direction means everything but that direction.
std::vector<Region> open_arc_regions(const QPoint2& g0, const QPoint2& g1) {
  auto open_small = [](const QPoint2& f, const QPoint2& t) {
    if (kind_of(f, t) == ArcKind::kHalf) return Region{{perp(f)}, {}, {}};
    return Region{{perp(f), rperp(t)}, {}, {}};
  };
  const ArcKind kind = kind_of(g0, g1);
  if (kind == ArcKind::kSmall || kind == ArcKind::kHalf) return {open_small(g0, g1)};
  const QPoint2 m = kind == ArcKind::kRay ? neg(g0) : neg(add(g0, g1));
  return {open_small(g0, m), Region{{m}, {}, {perp(m)}}, open_small(m, g1)};
}

// The conjunction of a pair whose separate(i,j) is convex (or empty).
Cone conjunction_of(const PairSpace2& pr) {
  // Every direction blocked: the relative velocity must be zero, as two equalities (the rank
  // step of the unboundedness test decides them without an LP, unlike the three inequalities
  // of the pair space's cone {0}).
  if (pr.separating.empty()) return Cone{{}, {{Q(1), Q(0)}, {Q(0), Q(1)}}};
  // Any other convex separate(i,j) (one arc of at most pi, or one direction) comes with its
  // cone from the pair space.
  return Cone{pr.cone_normals, {}};
}

// Rows n.(v_i - v_j) (sense t, right-hand side b) appended to a list.
void add_pair_row(std::vector<ExactCellRow>& rows, int i, int j, const QPoint2& n, RowType t,
                  const Q& b) {
  rows.push_back(pair_row_2d(i, j, n, b, t));
}

void add_cone_rows(ExactCell& cell, int i, int j, const Cone& cone) {
  for (const QPoint2& n : cone.ge) add_pair_row(cell.rows, i, j, n, RowType::kGreaterEqual, 0);
  for (const QPoint2& n : cone.eq) add_pair_row(cell.rows, i, j, n, RowType::kEqual, 0);
}

// separate(i,j) made of two opposite single directions (a part in a straight channel open at
// both ends): with w = 0 the line through them, a conjunction n.w = 0.
std::optional<Cone> line_of(const PairSpace2& pr) {
  if (pr.separating.size() != 2) return std::nullopt;
  const DirectionArc& a = pr.separating[0];
  const DirectionArc& b = pr.separating[1];
  if (a.full || b.full || kind_of(a.from, a.to) != ArcKind::kRay ||
      kind_of(b.from, b.to) != ArcKind::kRay || kind_of(a.from, b.from) != ArcKind::kHalf) {
    return std::nullopt;
  }
  return Cone{{}, {perp(a.from)}};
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

enum class Compat { kCompatible, kIncompatible, kUnknown };

LpSense sense_of(RowType t) {
  return t == RowType::kEqual ? LpSense::kEqual : LpSense::kGreaterEqual;
}

// The base cell as an LP, kept while regions are tested against it: each test adds its rows
// after a checkpoint and rolls back, so it warm-starts from the base basis.
LinearProgram base_lp(const ExactCell& base) {
  LinearProgram lp(base.dimension);
  for (const ExactCellRow& r : base.rows) lp.add_row_q(r.entries, sense_of(r.type), r.b);
  return lp;
}

// Whether the base cell allows the pair (i, j) a relative velocity in the region, decided by
// LP and certified exactly (a witness or a Farkas certificate); kUnknown when neither
// certificate could be confirmed (callers then keep what they would have dropped).
Compat meets(LinearProgram& lp, int i, int j, const Region& reg, long& lp_solves) {
  const int mark = lp.checkpoint();
  std::vector<ExactCellRow> rows;
  for (const QPoint2& n : reg.strict) add_pair_row(rows, i, j, n, RowType::kGreaterEqual, 1);
  for (const QPoint2& n : reg.ge) add_pair_row(rows, i, j, n, RowType::kGreaterEqual, 0);
  for (const QPoint2& n : reg.eq) add_pair_row(rows, i, j, n, RowType::kEqual, 0);
  for (const ExactCellRow& r : rows) lp.add_row_q(r.entries, sense_of(r.type), r.b);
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

bool misses_all(LinearProgram& lp, int i, int j, const std::vector<Region>& regs, long& n) {
  return std::all_of(regs.begin(), regs.end(), [&](const Region& r) {
    return meets(lp, i, j, r, n) == Compat::kIncompatible;
  });
}

// A separated pair's disjunction: the arcs of separate(i,j) still possible.
struct Disjunction {
  int pair;
  std::vector<DirectionArc> arcs;
  double distance;
};

// What the base cell leaves of a disjunction (2.2.4; the projection proj of the base cell into
// the pair's space, intersected with separate(i,j), decided with cone LPs instead of computing
// proj): kDrop when proj lies inside separate(i,j) (the pair can never collide, Fig. 2.6 a),
// kConjunction with the cone when proj meets separate(i,j) in a convex set (Fig. 2.6 b), else
// kKeep with the arcs that proj meets (Fig. 2.6 c).
struct Reduced {
  enum Kind { kDrop, kConjunction, kKeep } kind = kKeep;
  Cone cone;
  std::vector<DirectionArc> arcs;
};

Reduced reduce(LinearProgram& lp, const PairSpace2& pr, const std::vector<DirectionArc>& arcs,
               long& n) {
  const int i = pr.i, j = pr.j;
  Reduced out;
  // proj inside separate(i,j): proj meets none of the open gaps between the arcs (the arcs
  // still listed; proj meets the dropped ones in w = 0 only).
  bool gap_met = false;
  for (std::size_t a = 0; a < arcs.size() && !gap_met; ++a) {
    const QPoint2& g0 = arcs[a].to;
    const QPoint2& g1 = arcs[(a + 1) % arcs.size()].from;
    gap_met = !misses_all(lp, i, j, open_arc_regions(g0, g1), n);
  }
  if (!gap_met) {
    out.kind = Reduced::kDrop;
    return out;
  }
  for (const DirectionArc& a : arcs) {
    if (!misses_all(lp, i, j, nonzero_regions(a), n)) out.arcs.push_back(a);
  }
  if (out.arcs.empty()) {
    // proj meets separate(i,j) in w = 0 only: the pair keeps its relative position.
    out.kind = Reduced::kConjunction;
    out.cone = Cone{{}, {{Q(1), Q(0)}, {Q(0), Q(1)}}};
    return out;
  }
  if (out.arcs.size() > 1) return out;
  const DirectionArc& a = out.arcs[0];
  if (kind_of(a.from, a.to) != ArcKind::kLarge) {
    out.kind = Reduced::kConjunction;
    out.cone = small_cone(a.from, a.to);
    return out;
  }
  // One arc of more than pi, the union of H1 = {cross(f, w) >= 0} and H2 = {cross(w, t) >= 0}.
  // proj meets it convexly iff proj misses H2 minus H1 (then the arc's part is proj n H1) or
  // H1 minus H2; otherwise proj contains the whole gap and both sides of it.
  const QPoint2 n1 = perp(a.from), n2 = rperp(a.to);
  const bool only_h1 = misses_all(lp, i, j, {Region{{neg(n1)}, {n2}, {}}}, n);
  const bool only_h2 = misses_all(lp, i, j, {Region{{neg(n2)}, {n1}, {}}}, n);
  if (only_h1 || only_h2) {
    out.kind = Reduced::kConjunction;
    if (only_h1) out.cone.ge.push_back(n1);
    if (only_h2) out.cone.ge.push_back(n2);
  }
  return out;
}

// One run of the m-handed search: Table 2.2 on the scene with extra homogeneous rows.
struct OneshotRun {
  std::optional<std::vector<QPoint2>> velocities;  // exact
  bool limit = false;
  long disjunctions = 0, disjunctions_left = 0;
};

bool over_limit(const QueryOptions& opt, Clock::time_point t0, const QueryStats& stats) {
  return out_of_time(opt, t0) || (opt.max_cells > 0 && stats.unboundedness_tests >= opt.max_cells);
}

OneshotRun run_oneshot(const Scene2& sc, const QueryOptions& opt, Clock::time_point t0,
                       const std::vector<ExactCellRow>& extra, QueryStats& stats) {
  OneshotRun run;
  // Base cell: the fixed parts rest, the convex pairs (conjunctions) hold.
  ExactCell base;
  base.dimension = 2 * sc.k;
  for (int i = 0; i < sc.k; ++i) {
    if (!sc.fixed[i]) continue;
    for (int c = 0; c < 2; ++c) base.rows.push_back({{{2 * i + c, Q(1)}}, RowType::kEqual, Q(0)});
  }
  base.rows.insert(base.rows.end(), extra.begin(), extra.end());
  std::vector<Disjunction> disj;
  for (std::size_t p = 0; p < sc.pairs.size(); ++p) {
    const PairSpace2& pr = sc.pairs[p];
    if (full_pair(pr)) continue;
    if (pr.convex || pr.separating.empty()) {
      add_cone_rows(base, pr.i, pr.j, conjunction_of(pr));
    } else if (const auto line = line_of(pr)) {
      add_cone_rows(base, pr.i, pr.j, *line);  // two opposite directions: a line, convex
    } else {
      disj.push_back({static_cast<int>(p), pr.separating, pair_distance(pr)});
    }
  }
  run.disjunctions = static_cast<long>(disj.size());
  // Reduction by the base cell (2.2.4, Table 2.2 step 3), repeated until nothing changes: a
  // disjunction that became a conjunction joins the base cell, which may reduce others. Sound:
  // no solution of the whole expression is lost, and every reduction rests on exact Farkas
  // certificates.
  for (bool changed = opt.reduction; changed && !disj.empty();) {
    changed = false;
    LinearProgram lp = base_lp(base);
    for (std::size_t q = 0; q < disj.size();) {
      if (over_limit(opt, t0, stats)) break;
      const PairSpace2& pr = sc.pairs[disj[q].pair];
      Reduced r = reduce(lp, pr, disj[q].arcs, stats.lp_solves);
      if (r.kind == Reduced::kKeep) {
        if (r.arcs.size() < disj[q].arcs.size()) changed = true;
        disj[q].arcs = std::move(r.arcs);
        ++q;
        continue;
      }
      if (r.kind == Reduced::kConjunction) {
        const std::size_t first = base.rows.size();
        add_cone_rows(base, pr.i, pr.j, r.cone);
        // The base grew: the kept LP grows with it (rows only added, so its basis stays valid).
        for (std::size_t k = first; k < base.rows.size(); ++k) {
          lp.add_row_q(base.rows[k].entries, sense_of(base.rows[k].type), base.rows[k].b);
        }
      }
      disj.erase(disj.begin() + static_cast<long>(q));
      changed = true;
    }
  }
  run.disjunctions_left = static_cast<long>(disj.size());
  // Velocities in doubles for the exact direction found in `cell`: its own nearest doubles when
  // they stay valid, else the most interior direction of the cell narrowed to alternatives that
  // the exact direction satisfies (so that every disjunction still holds), checked exactly.
  auto representable = [&](const ExactCell& cell, const std::vector<QPoint2>& vel) {
    if (auto v = double_velocities(sc, vel)) return *v;
    ExactCell c = cell;
    for (const Disjunction& d : disj) {
      const PairSpace2& pr = sc.pairs[d.pair];
      const QPoint2 w = sub(vel[pr.i], vel[pr.j]);
      for (const DirectionArc& arc : d.arcs) {
        for (const Cone& alt : alternatives(arc)) {
          const bool holds = std::all_of(alt.ge.begin(), alt.ge.end(),
                                         [&](const QPoint2& n) { return sgn(dotp(n, w)) >= 0; }) &&
                             std::all_of(alt.eq.begin(), alt.eq.end(),
                                         [&](const QPoint2& n) { return sgn(dotp(n, w)) == 0; });
          if (holds) {
            add_cone_rows(c, pr.i, pr.j, alt);
            goto next_disjunction;
          }
        }
      }
    next_disjunction:;
    }
    QVector hint(2 * sc.k);
    for (int i = 0; i < sc.k; ++i) {
      hint[2 * i] = vel[i].x;
      hint[2 * i + 1] = vel[i].y;
    }
    if (auto d = double_direction(c, hint)) {
      std::vector<QPoint2> v(sc.k);
      for (int i = 0; i < sc.k; ++i) v[i] = {(*d)[2 * i], (*d)[2 * i + 1]};
      if (velocities_valid(sc, v)) return v;
    }
    return vel;
  };
  std::stable_sort(disj.begin(), disj.end(), [](const Disjunction& a, const Disjunction& b) {
    return a.distance < b.distance;
  });
  // Depth-first over the violated disjunctions only: a node's cell is tested; if its direction
  // satisfies every remaining disjunction the search is over, else every solution inside the
  // cell lies in one of the alternatives of the first violated disjunction, which are branched
  // on (complete: the union of the children is the cell intersected with that disjunction).
  std::function<bool(ExactCell&, std::vector<char>&)> dfs = [&](ExactCell& cell,
                                                                std::vector<char>& used) -> bool {
    if (over_limit(opt, t0, stats)) {
      run.limit = true;
      return false;
    }
    ++stats.unboundedness_tests;  // one per node of the branch-and-bound tree
    UnboundedResult u = test_unboundedness_exact(cell, {});
    stats.lp_solves += u.stats.lp_solves;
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
      run.velocities = representable(cell, vel);
      return true;
    }
    used[violated] = 1;
    const PairSpace2& pr = sc.pairs[disj[violated].pair];
    bool ok = false;
    for (const DirectionArc& arc : disj[violated].arcs) {
      for (const Cone& c : alternatives(arc)) {
        const std::size_t mark = cell.rows.size();
        add_cone_rows(cell, pr.i, pr.j, c);
        ok = dfs(cell, used);
        cell.rows.resize(mark);
        if (ok || run.limit) break;
      }
      if (ok || run.limit) break;
    }
    used[violated] = 0;
    return ok;
  };
  if (over_limit(opt, t0, stats)) {
    run.limit = true;
    return run;
  }
  if (!opt.branch_and_bound) {
    // The naive evaluation, for comparison only: every cell of the disjunctive normal form (one
    // alternative per disjunction) is tested until one is unbounded; 2^n cells for n
    // disjunctions when none is.
    std::function<bool(ExactCell&, std::size_t)> leaves = [&](ExactCell& cell,
                                                              std::size_t q) -> bool {
      if (q == disj.size()) {
        if (over_limit(opt, t0, stats)) {
          run.limit = true;
          return false;
        }
        ++stats.unboundedness_tests;
        UnboundedResult u = test_unboundedness_exact(cell, {});
        stats.lp_solves += u.stats.lp_solves;
        if (u.verdict != CellVerdict::kUnbounded) return false;
        std::vector<QPoint2> vel(sc.k);
        for (int i = 0; i < sc.k; ++i) {
          vel[i] = {Q(u.direction_exact[2 * i]), Q(u.direction_exact[2 * i + 1])};
        }
        run.velocities = representable(cell, vel);
        return true;
      }
      const PairSpace2& pr = sc.pairs[disj[q].pair];
      for (const DirectionArc& arc : disj[q].arcs) {
        for (const Cone& c : alternatives(arc)) {
          const std::size_t mark = cell.rows.size();
          add_cone_rows(cell, pr.i, pr.j, c);
          const bool ok = leaves(cell, q + 1);
          cell.rows.resize(mark);
          if (ok || run.limit) return ok;
        }
      }
      return false;
    };
    leaves(base, 0);
    return run;
  }
  std::vector<char> used(disj.size(), 0);
  dfs(base, used);
  return run;
}

int hands_of(const std::vector<QPoint2>& vel) {
  std::vector<QPoint2> distinct;
  for (const QPoint2& v : vel) {
    if (is_zero(v)) continue;
    if (std::none_of(distinct.begin(), distinct.end(),
                     [&](const QPoint2& d) { return same(d, v); })) {
      distinct.push_back(v);
    }
  }
  return static_cast<int>(distinct.size());
}

}  // namespace

QueryResult oneshot_2d(const Assembly& assembly, const Scene2& sc, const QueryOptions& opt) {
  const auto t0 = Clock::now();
  QueryResult res;
  res.query = Query::kOneshot;
  OneshotRun run = run_oneshot(sc, opt, t0, {}, res.stats);
  res.stats.disjunctions = run.disjunctions;
  res.stats.disjunctions_left = run.disjunctions_left;
  if (!run.velocities) {
    res.stats.seconds = since(t0);
    if (run.limit) {
      res.verdict = Verdict::kUndecided;
      res.reason = opt.max_cells > 0 && res.stats.unboundedness_tests >= opt.max_cells
                       ? "cell_limit"
                       : time_or_memory();
    } else {
      res.verdict = Verdict::kNotSeparable;
    }
    return res;
  }
  std::vector<QPoint2> best = *run.velocities;
  if (opt.min_hands) {
    // Fewest hands: a motion with h hands is known; look for one with at most h - 1 until
    // there is none (then h is the minimum) or a limit is hit (then h is only an upper bound).
    // Two hands: the single-handed query decides.
    const std::function<int(const std::vector<QPoint2>&)> hands = hands_of;
    auto single = [&](bool& limit) {
      QueryOptions o1 = opt;
      o1.query = Query::kSingle;
      return motion_of_single<QPoint2>(single_2d(assembly, sc, o1), limit);
    };
    auto fewer = [&](int m, bool& limit) {
      return fewer_hands<QPoint2>(
          sc.k, 2, sc.fixed, m,
          [&](const std::vector<ExactCellRow>& rows) {
            OneshotRun r = run_oneshot(sc, opt, t0, rows, res.stats);
            return HandsRun<QPoint2>{r.velocities, r.limit};
          },
          hands, limit);
    };
    res.hands_minimal = lower_hands<QPoint2>(best, hands, single, fewer) ? 1 : 0;
  }
  auto vel = double_velocities(sc, best);
  if (!vel) throw InternalError("oneshot: no double velocities for the exact direction");
  res.verdict = Verdict::kSeparable;
  fill_motion(sc, *vel, res);
  res.stats.seconds = since(t0);
  return res;
}

// ---- Scene ------------------------------------------------------------------------------

double apart_scale_2d(const Scene2& sc, const std::vector<QPoint2>& start,
                      const std::vector<QPoint2>& vel) {
  return apart_scale(sc.pairs, start, vel);
}

std::vector<std::vector<int>> groups_by_velocity(const std::vector<QPoint2>& vel) {
  return groups_of_equal_velocity(vel);
}

ExactCellRow pair_row_2d(int i, int j, const QPoint2& n, const Q& b, RowType t) {
  ExactCellRow r;
  r.type = t;
  r.b = b;
  if (sgn(n.x) != 0) {
    r.entries.emplace_back(2 * i, n.x);
    r.entries.emplace_back(2 * j, -n.x);
  }
  if (sgn(n.y) != 0) {
    r.entries.emplace_back(2 * i + 1, n.y);
    r.entries.emplace_back(2 * j + 1, -n.y);
  }
  return r;
}

void add_pair_spaces_2d(Scene2& sc, const std::function<void()>& tick) {
  sc.pairs.clear();
  if (std::none_of(sc.fixed.begin(), sc.fixed.end(), [](char f) { return f != 0; }) && sc.k > 0) {
    sc.fixed[0] = 1;
  }
  for (int i = 0; i < sc.k; ++i) {
    for (int j = i + 1; j < sc.k; ++j) {
      if (tick) tick();
      sc.pairs.push_back(build_pair_space_2d(i, j, sc.pieces[i], sc.pieces[j],
                                             sc.tolerance_of(i, j), false, sc.clearance_of(i, j)));
    }
  }
}

Scene2 build_scene_2d(const Assembly& a, const QueryOptions& opt) {
  Scene2 sc;
  sc.k = static_cast<int>(a.parts.size());
  sc.tolerance = opt.tolerance >= 0.0 ? opt.tolerance : a.tolerance;
  if (!a.pair_rules.empty()) {
    sc.pair_tolerance = pair_tolerances(a, sc.tolerance);
    sc.pair_clearance = pair_clearances(a);
  }
  sc.fixed.assign(sc.k, 0);
  for (int i = 0; i < sc.k; ++i) sc.fixed[i] = a.parts[i].fixed;
  for (int i : opt.extra_fixed) {
    if (i < 0 || i >= sc.k) throw std::invalid_argument("fixed part out of range");
    sc.fixed[i] = 1;
  }
  for (const Part& p : a.parts) sc.pieces.push_back(convex_pieces_2d(p));
  add_pair_spaces_2d(sc, build_tick(opt));
  std::ostringstream overlaps;
  int n_overlap = 0;
  std::ostringstream close;
  int n_close = 0;
  for (const PairSpace2& pr : sc.pairs) {
    if (pr.overlapping && pr.clearance > 0) {
      if (n_close++ < 10) {
        close << (n_close > 1 ? "; " : "") << '"' << a.parts[pr.i].name << "\" and \""
              << a.parts[pr.j].name << "\" (clearance " << number_text(pr.clearance) << ' '
              << a.units << ')';
      }
      continue;
    }
    if (pr.overlapping && n_overlap++ < 10) {
      overlaps << (n_overlap > 1 ? "; " : "") << '"' << a.parts[pr.i].name << "\" and \""
               << a.parts[pr.j].name << "\" by " << pr.overlap_depth << ' ' << a.units;
      if (!sc.pair_tolerance.empty()) overlaps << " (tolerance " << pr.tolerance << ')';
    }
  }
  if (n_overlap > 0) {
    std::ostringstream msg;
    msg << "initial placement overlaps beyond the tolerance";
    if (sc.pair_tolerance.empty()) msg << ' ' << sc.tolerance;
    msg << ": " << overlaps.str();
    if (n_overlap > 10) msg << " (and " << n_overlap - 10 << " more pairs)";
    throw BadInputError(msg.str());
  }
  if (n_close > 0) {
    std::ostringstream msg;
    msg << "initial placement: parts closer than their clearance: " << close.str();
    if (n_close > 10) msg << " (and " << n_close - 10 << " more pairs)";
    throw BadInputError(msg.str());
  }
  return sc;
}

}  // namespace tsep::detail
