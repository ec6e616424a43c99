// One-shot separability of polyhedra (2.2.7): single-handed over the vertices of the
// arrangement of the pairs' blocking cones on the sphere (non-directional blocking graph),
// m-handed by the branch-and-bound of the 2D query with n-ary disjunctions: a pair's separating
// directions are the complement of open cones, each cone one disjunction "some facet of it is
// not crossed", so a pair may need several convex sets (the box in a cage, Fig. 2.11).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "cspace/separate_3d.hpp"
#include "limits.hpp"
#include "lp/linear_program.hpp"
#include "oneshot/fewest_hands.hpp"
#include "plan/motion.hpp"
#include "sequence/scene_3d.hpp"
#include "tsep/error.hpp"
#include "unbounded/double_direction.hpp"
#include "unbounded/exact_cell.hpp"

namespace tsep::detail {

namespace {

using Clock = std::chrono::steady_clock;
using Ops = PointOps<QPoint3>;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The time limit and the progress callback (about every 0.2 s; false cancels): `reason` says
// which stopped the query.
struct Limits {
  explicit Limits(const QueryOptions& o) : opt(o) {}
  const QueryOptions& opt;
  Clock::time_point t0 = Clock::now();
  Clock::time_point last = t0;
  std::string reason;
  bool hit(const QueryStats& stats) {
    if (!reason.empty()) return true;
    if (opt.max_cells > 0 && stats.unboundedness_tests >= opt.max_cells) reason = "cell_limit";
    const auto now = Clock::now();
    if (opt.time_limit > 0.0 && std::chrono::duration<double>(now - t0).count() > opt.time_limit) {
      reason = "time_limit";
    }
    if (reason.empty() && memory_exceeded(opt)) reason = "memory_limit";
    if (reason.empty() && opt.progress &&
        std::chrono::duration<double>(now - last).count() >= 0.2) {
      last = now;
      QueryStats s = stats;
      s.seconds = since(t0);
      if (!opt.progress(s)) reason = "cancelled";
    }
    return !reason.empty();
  }
};

QPoint3 neg(const QPoint3& a) { return {-a.x, -a.y, -a.z}; }
bool representable(const Q& q) { return to_rational(to_double(q)) == q; }
bool representable(const QPoint3& p) {
  return representable(p.x) && representable(p.y) && representable(p.z);
}

// The blocking cones of every pair of the scene, in the scene's pair order.
struct Cones3 {
  std::vector<std::vector<BlockingCone3>> of_pair;
};

// nullopt when a limit was hit while the cones were built.
std::optional<Cones3> all_cones(const Scene3& sc, Limits& lim) {
  ensure_pair_spaces_3d(sc);
  Cones3 c;
  c.of_pair.reserve(sc.pairs.size());
  for (const PairSpace3& pr : sc.pairs) {
    if (lim.hit({})) return std::nullopt;
    c.of_pair.push_back(blocking_cones_3d(pr));
  }
  return c;
}

// Whether a relative velocity w of pair p is allowed: zero, or separating.
bool relative_ok(const Cones3& cones, int p, const QPoint3& w) {
  return Ops::zero(w) || separates_3d(cones.of_pair[p], make_dir3(w));
}

// Exact validity of one-shot velocities: fixed parts rest, every pair's relative velocity is
// zero or separating, some pair moves apart.
bool velocities_valid(const Scene3& sc, const Cones3& cones, const std::vector<QPoint3>& vel) {
  for (int i = 0; i < sc.k; ++i) {
    if (sc.fixed[i] && !Ops::zero(vel[i])) return false;
  }
  bool moving = false;
  for (std::size_t p = 0; p < sc.pairs.size(); ++p) {
    const QPoint3 w = Ops::sub(vel[sc.pairs[p].i], vel[sc.pairs[p].j]);
    if (!relative_ok(cones, static_cast<int>(p), w)) return false;
    moving = moving || !Ops::zero(w);
  }
  return moving;
}

// Nearest doubles of exact velocities that are still valid (the exact values when they are
// doubles, else scaled by the largest coordinate and rounded), checked exactly.
std::optional<std::vector<QPoint3>> double_velocities(const Scene3& sc, const Cones3& cones,
                                                      const std::vector<QPoint3>& exact) {
  Q largest = 0;
  for (const QPoint3& p : exact)
    largest = std::max({largest, Q(abs(p.x)), Q(abs(p.y)), Q(abs(p.z))});
  if (sgn(largest) == 0) return std::nullopt;
  const Q one(1);
  const Q inv = one / largest;
  for (const Q* scale : {&one, &inv}) {
    std::vector<QPoint3> v(exact.size());
    for (std::size_t i = 0; i < exact.size(); ++i) {
      v[i] = {to_rational(to_double(exact[i].x * *scale)),
              to_rational(to_double(exact[i].y * *scale)),
              to_rational(to_double(exact[i].z * *scale))};
    }
    if (velocities_valid(sc, cones, v)) return v;
  }
  return std::nullopt;
}

int hands_of(const std::vector<QPoint3>& vel) {
  std::vector<QPoint3> distinct;
  for (const QPoint3& v : vel) {
    if (Ops::zero(v)) continue;
    if (std::none_of(distinct.begin(), distinct.end(),
                     [&](const QPoint3& d) { return Ops::equal(d, v); })) {
      distinct.push_back(v);
    }
  }
  return static_cast<int>(distinct.size());
}

// The result fields common to single and oneshot, from valid double velocities.
void fill_motion(const Scene3& sc, const std::vector<QPoint3>& vel, QueryResult& res) {
  const double scale =
      apart_scale_3d(sc, std::vector<QPoint3>(sc.k, QPoint3{Q(0), Q(0), Q(0)}), vel);
  res.velocities.clear();
  PlanStep step;
  for (int i = 0; i < sc.k; ++i) {
    const std::vector<double> v{to_double(vel[i].x), to_double(vel[i].y), to_double(vel[i].z)};
    res.velocities.push_back(v);
    if (!Ops::zero(vel[i])) step.moves.push_back({i, {v[0] * scale, v[1] * scale, v[2] * scale}});
  }
  res.hands = hands_of(vel);
  res.plan.steps = {step};
  res.groups = groups_by_velocity_3d(vel);
}

QueryResult limit_result(Query q, const Limits& lim, const QueryStats& stats) {
  QueryResult res;
  res.query = q;
  res.verdict = Verdict::kUndecided;
  res.reason = lim.reason;
  res.stats = stats;
  res.stats.seconds = since(lim.t0);
  return res;
}

}  // namespace

// ---- Single-handed: the non-directional blocking graph over the arrangement's vertices ----

namespace {

// The `most` facet normals that occur most often among the pieces of all parts, other than the
// six axis directions, each with its opposite (integer vectors that doubles hold exactly;
// ties in the order of the normals, for determinism).
constexpr std::size_t kFacetDirections = 12;
std::vector<Dir3> facet_directions(const Scene3& sc, std::size_t most) {
  std::map<std::array<Q, 3>, long> count;
  for (const std::vector<ConvexPolyhedron3>& part : sc.pieces) {
    for (const ConvexPolyhedron3& piece : part) {
      for (const QPoint3& n : piece.normals) {
        if ((sgn(n.x) != 0) + (sgn(n.y) != 0) + (sgn(n.z) != 0) < 2 || !representable(n)) continue;
        // n and -n are one candidate pair: counted under the lexicographically larger.
        const std::array<Q, 3> a{n.x, n.y, n.z}, b{-n.x, -n.y, -n.z};
        ++count[std::max(a, b)];
      }
    }
  }
  std::vector<std::pair<long, std::array<Q, 3>>> ranked;
  for (const auto& [n, k] : count) ranked.emplace_back(k, n);
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& x, const auto& y) { return x.first > y.first; });
  std::vector<Dir3> out;
  for (std::size_t r = 0; r < ranked.size() && r < most; ++r) {
    const std::array<Q, 3>& n = ranked[r].second;
    const Dir3 d = make_dir3({n[0], n[1], n[2]});
    out.push_back(d);
    out.push_back(negate_3d(d));
  }
  return out;
}

// What the single-handed search found: the moving set (empty: none) and its direction.
struct SingleFound {
  std::vector<int> set;
  Dir3 dir;
  bool limit = false;  // lim.reason says which
};

// The single-handed search. `held_by_convention`: no part is fixed by the file or the options,
// so part 0 rests only by convention and a set S along u is the same motion as the other parts
// along -u: its size counts as min(|S|, k - |S|). no_arrangement: only the six axis directions
// and the facet directions (a motion found is valid; none found proves nothing).
SingleFound single_search(const Scene3& sc, const QueryOptions& opt, Limits& lim,
                          bool held_by_convention, bool no_arrangement, QueryStats& stats) {
  SingleFound out;
  // Blocking by the obstacle pieces directly (a ray against each piece's facets) until the
  // cones are built for the arrangement, then by the cones (the same relation, faster).
  std::optional<Cones3> cones;
  auto blocked = [&](int mover, int rest, const Dir3& u, const Dir3& nu) {
    const int p = mover < rest ? sc.pair_index(mover, rest) : sc.pair_index(rest, mover);
    const Dir3& w = mover < rest ? u : nu;
    if (cones) return !separates_3d(cones->of_pair[p], w);
    if (sc.pairs_built) return ray_enters_obstacle_3d(sc.pairs[p], w.q);
    // The lazy pieces (only those whose box the ray meets are built).
    return scene_motion_enters_3d(sc, mover, rest, QPoint3{Q(0), Q(0), Q(0)}, u.q, true, true);
  };
  auto weight = [&](std::size_t n) {
    return held_by_convention ? std::min(n, static_cast<std::size_t>(sc.k) - n) : n;
  };
  // The lightest moving set wins; among equally light ones an axis direction (what a person
  // would try first) beats a slanted one, then the set of smaller parts (the nut before the
  // bolt it holds: the bounding boxes' volumes, in doubles, for the order only), then the
  // smaller integer vector.
  auto axis = [](const Dir3& d) {
    return (sgn(d.q.x) != 0) + (sgn(d.q.y) != 0) + (sgn(d.q.z) != 0) == 1;
  };
  auto size = [](const Dir3& d) { return Q(abs(d.q.x) + abs(d.q.y) + abs(d.q.z)); };
  std::vector<double> volume(sc.k, 0.0);
  for (int p = 0; p < sc.k; ++p) {
    std::array<double, 3> lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (const ConvexPolyhedron3& piece : sc.pieces[p]) {
      for (const QPoint3& v : piece.vertices) {
        const double c[3] = {to_double(v.x), to_double(v.y), to_double(v.z)};
        for (int a = 0; a < 3; ++a) {
          lo[a] = std::min(lo[a], c[a]);
          hi[a] = std::max(hi[a], c[a]);
        }
      }
    }
    if (lo[0] <= hi[0]) volume[p] = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  }
  double all = 0.0;
  for (double v : volume) all += v;
  auto bulk = [&](const std::vector<int>& set) {
    // The lighter side of the motion: the set, or its complement when that is lighter by
    // convention (the same motion seen from the other side).
    double in = 0.0;
    for (int p : set) in += volume[p];
    return held_by_convention && weight(set.size()) != set.size() ? all - in : in;
  };
  double best_bulk = 0.0;
  auto better = [&](const std::vector<int>& set, const Dir3& u) {
    if (out.set.empty()) return true;
    const std::size_t w = weight(set.size()), best = weight(out.set.size());
    if (w != best) return w < best;
    if (axis(u) != axis(out.dir)) return axis(u);
    const double b = bulk(set);
    if (b != best_bulk) return b < best_bulk;
    return size(u) < size(out.dir);
  };
  bool unrepresentable = false;  // a separating vertex without double coordinates
  // The part that rests only by convention (the first fixed one when nothing is fixed by the
  // file or the options), or -1.
  int conv_held = -1;
  if (held_by_convention) {
    for (int p = 0; p < sc.k && conv_held < 0; ++p) {
      if (sc.fixed[p]) conv_held = p;
    }
  }
  std::vector<signed char> memo(static_cast<std::size_t>(sc.k) * sc.k);
  // Candidates: the six axis directions first (when one of them frees a single part nothing
  // can beat it, and the arrangement is not needed), then the facet directions, then every
  // vertex of the arrangement.
  std::vector<Dir3> cand;
  for (int a = 0; a < 3; ++a) {
    for (int sign : {1, -1}) {
      QPoint3 e{Q(0), Q(0), Q(0)};
      (a == 0 ? e.x : a == 1 ? e.y : e.z) = sign;
      cand.push_back(make_dir3(e));
    }
  }
  bool arranged = no_arrangement, faced = false;
  for (std::size_t c = 0;; ++c) {
    if ((c & 63) == 0 && lim.hit(stats)) {
      out.limit = true;
      return out;
    }
    if (c == cand.size() && !faced) {
      // Then the most frequent facet normals of the pieces (a slanted peg's axis is its end
      // faces' normal), on the lazy pieces still: cheap next to the arrangement.
      faced = true;
      if (!out.set.empty() && weight(out.set.size()) == 1) break;  // the best there is
      const std::vector<Dir3> normals = facet_directions(sc, kFacetDirections);
      cand.insert(cand.end(), normals.begin(), normals.end());
    }
    if (c == cand.size()) {
      if (arranged) break;
      arranged = true;
      if (!out.set.empty() && weight(out.set.size()) == 1) break;  // the best there is
      cones = all_cones(sc, lim);
      if (!cones) {
        out.limit = true;
        return out;
      }
      // With a target only its own pairs decide (it leaves alone, or all the others leave it):
      // the arrangement of their cones is enough.
      std::vector<const BlockingCone3*> every;
      for (std::size_t p = 0; p < cones->of_pair.size(); ++p) {
        const PairSpace3& pr = sc.pairs[p];
        if (opt.target >= 0 && pr.i != opt.target && pr.j != opt.target) continue;
        for (const BlockingCone3& cone : cones->of_pair[p]) every.push_back(&cone);
      }
      std::vector<Dir3> vertices = arrangement_vertices_3d(every, [&] { return lim.hit(stats); });
      if (!lim.reason.empty()) {
        out.limit = true;
        return out;
      }
      cand.insert(cand.end(), vertices.begin(), vertices.end());
      if (c == cand.size()) break;
    }
    const Dir3& u = cand[c];
    const Dir3 nu = negate_3d(u);
    const bool exact_only = !representable(u.q);
    std::fill(memo.begin(), memo.end(), -1);
    auto blk = [&](int a, int b) {
      signed char& m = memo[static_cast<std::size_t>(a) * sc.k + b];
      if (m < 0) m = blocked(a, b, u, nu) ? 1 : 0;
      return m == 1;
    };
    auto consider = [&](std::vector<int> set, const Dir3& along) {
      if (set.empty()) return;
      if (exact_only) {
        unrepresentable = true;
      } else if (better(set, along)) {
        best_bulk = bulk(set);
        out.set = std::move(set);
        out.dir = along;
      }
    };
    if (opt.target >= 0) {
      // The target must end up alone: it leaves by itself, or everything else leaves it.
      const int t = opt.target;
      bool alone = !sc.fixed[t];
      bool rest = true;
      for (int b = 0; b < sc.k; ++b) {
        if (b == t) continue;
        alone = alone && !blk(t, b);
        rest = rest && !sc.fixed[b] && !blk(b, t);
      }
      std::vector<int> set;
      if (alone) {
        set = {t};
      } else if (rest) {
        for (int b = 0; b < sc.k; ++b) {
          if (b != t) set.push_back(b);
        }
      }
      consider(std::move(set), u);
      continue;
    }
    for (int s = 0; s < sc.k; ++s) {
      // The part held by convention only may lead a closure as well: when it is in the set
      // that leaves along u, the same motion is the rest leaving it along -u (so a small part
      // that happens to come first in the file can come off like any other).
      const bool conv = held_by_convention && s == conv_held;
      if (sc.fixed[s] && !conv) continue;
      // The closure of s under "is blocked by": everything that must move with s.
      std::vector<char> in(sc.k, 0);
      std::vector<int> stack{s};
      in[s] = 1;
      bool hits_fixed = false;
      while (!stack.empty() && !hits_fixed) {
        const int a = stack.back();
        stack.pop_back();
        for (int b = 0; b < sc.k && !hits_fixed; ++b) {
          if (in[b] || b == a || !blk(a, b)) continue;
          if (sc.fixed[b] && !(held_by_convention && b == conv_held)) hits_fixed = true;
          in[b] = 1;
          stack.push_back(b);
        }
      }
      if (hits_fixed) continue;
      const bool flip = conv_held >= 0 && in[conv_held];
      std::vector<int> set;
      for (int b = 0; b < sc.k; ++b) {
        if (in[b] != flip) set.push_back(b);
      }
      if (static_cast<int>(set.size()) < sc.k) consider(std::move(set), flip ? nu : u);
    }
  }
  if (out.set.empty() && unrepresentable) {
    // Never a wrong "not separable": a separating direction exists, only not in doubles.
    throw InternalError("single: the only separating directions have no double representation");
  }
  return out;
}

// No part fixed by the file or the options: part 0 rests by convention only.
bool held_by_convention(const Assembly& a, const QueryOptions& opt) {
  return opt.extra_fixed.empty() &&
         std::none_of(a.parts.begin(), a.parts.end(), [](const Part& p) { return p.fixed; });
}

void fill_single(const Scene3& sc, const SingleFound& found, QueryResult& res) {
  std::vector<QPoint3> vel(sc.k, QPoint3{Q(0), Q(0), Q(0)});
  for (int i : found.set) vel[i] = found.dir.q;
  res.verdict = Verdict::kSeparable;
  fill_motion(sc, vel, res);
}

}  // namespace

// ---- Single-handed: the non-directional blocking graph over the arrangement's vertices ----

namespace {

// The single query, over every candidate direction or without the arrangement's
// (no_arrangement): its result, or nullopt when no_arrangement found no motion (which proves
// nothing).
std::optional<QueryResult> run_single(const Assembly& assembly, const Scene3& sc,
                                      const QueryOptions& opt, bool no_arrangement) {
  Limits lim{opt};
  QueryResult res;
  res.query = Query::kSingle;
  const SingleFound found =
      single_search(sc, opt, lim, held_by_convention(assembly, opt), no_arrangement, res.stats);
  if (found.limit) return limit_result(Query::kSingle, lim, res.stats);
  if (found.set.empty()) {
    if (no_arrangement) return std::nullopt;
    res.verdict = Verdict::kNotSeparable;
  } else {
    fill_single(sc, found, res);
  }
  res.stats.seconds = since(lim.t0);
  return res;
}

}  // namespace

QueryResult single_3d(const Assembly& assembly, const Scene3& sc, const QueryOptions& opt) {
  // The axis directions are tried on the lazy pieces; the pair spaces are built only when the
  // arrangement is needed (all_cones).
  return *run_single(assembly, sc, opt, false);
}

std::optional<QueryResult> straight_removal_3d(const Assembly& assembly, const Scene3& sc,
                                               const QueryOptions& opt) {
  return run_single(assembly, sc, opt, true);
}

// ---- M-handed one-shot: composite space and n-ary branch-and-bound -------------------------

namespace {

// One disjunction: pair p must not move into the open cone, i.e. some facet normal n of the cone
// has n.(v_i - v_j) <= 0.
struct Disjunction3 {
  int pair;
  const BlockingCone3* cone;
  // The facets still needed: on the base cell, "some facet n with n.w <= 0" means the same with
  // n ranging over these only (2.2.4).
  std::vector<const Dir3*> alts;
};

void add_alternative(ExactCell& cell, const PairSpace3& pr, const Dir3& n) {
  cell.rows.push_back(pair_row_3d(pr.i, pr.j, neg(n.q), Q(0), RowType::kGreaterEqual));
}

struct OneshotRun3 {
  std::optional<std::vector<QPoint3>> velocities;  // doubles, valid
  bool limit = false;
  long disjunctions = 0, disjunctions_left = 0;
};

LpSense sense_of(RowType t) {
  return t == RowType::kEqual ? LpSense::kEqual : LpSense::kGreaterEqual;
}

OneshotRun3 run_oneshot_3d(const Scene3& sc, const Cones3& cones, Limits& lim,
                           const std::vector<ExactCellRow>& extra, QueryStats& stats) {
  OneshotRun3 run;
  ExactCell base;
  base.dimension = 3 * sc.k;
  for (int i = 0; i < sc.k; ++i) {
    if (!sc.fixed[i]) continue;
    for (int c = 0; c < 3; ++c) base.rows.push_back({{{3 * i + c, Q(1)}}, RowType::kEqual, Q(0)});
  }
  base.rows.insert(base.rows.end(), extra.begin(), extra.end());
  std::vector<Disjunction3> disj;
  for (std::size_t p = 0; p < sc.pairs.size(); ++p) {
    for (const BlockingCone3& c : cones.of_pair[p]) {
      if (c.normals.size() == 1) {
        add_alternative(base, sc.pairs[p], c.normals[0]);  // a half-space: a conjunction
      } else {
        Disjunction3 d{static_cast<int>(p), &c, {}};
        for (const Dir3& n : c.normals) d.alts.push_back(&n);
        disj.push_back(std::move(d));
      }
    }
  }
  run.disjunctions = static_cast<long>(disj.size());
  // Reduction by the base cell (2.2.4), repeated while the base grows; every step rests on an
  // exact feasibility decision (witness or Farkas certificate):
  // - a cone that no relative velocity of the base cell enters (base n {n.w >= 1 for every
  //   facet}: the cell is a cone, so >= 1 stands for > 0) never blocks: dropped;
  // - a facet f is not needed when no velocity of the base cell with n_f.w <= 0 has n_g.w > 0
  //   for the other needed facets g (they cover it); with one facet left the disjunction is a
  //   conjunction and joins the base cell.
  if (lim.opt.reduction && !disj.empty()) {
    LinearProgram lp(base.dimension);
    for (const ExactCellRow& r : base.rows) lp.add_row_q(r.entries, sense_of(r.type), r.b);
    auto feasible = [&](const PairSpace3& pr, const std::vector<const Dir3*>& strict,
                        const Dir3* flat) {
      const int mark = lp.checkpoint();
      for (const Dir3* n : strict) {
        const ExactCellRow r = pair_row_3d(pr.i, pr.j, n->q, Q(1), RowType::kGreaterEqual);
        lp.add_row_q(r.entries, LpSense::kGreaterEqual, r.b);
      }
      if (flat != nullptr) {
        const ExactCellRow r = pair_row_3d(pr.i, pr.j, neg(flat->q), Q(0), RowType::kGreaterEqual);
        lp.add_row_q(r.entries, LpSense::kGreaterEqual, r.b);
      }
      const bool ok = decide_feasible(lp, stats.lp_solves);
      lp.rollback(mark);
      return ok;
    };
    for (bool changed = true; changed && !disj.empty();) {
      changed = false;
      std::vector<Disjunction3> kept;
      for (std::size_t q = 0; q < disj.size(); ++q) {
        Disjunction3& d = disj[q];
        if (lim.hit(stats)) {
          run.limit = true;
          return run;
        }
        const PairSpace3& pr = sc.pairs[d.pair];
        if (!feasible(pr, d.alts, nullptr)) {
          changed = true;
          continue;
        }
        for (std::size_t f = 0; f < d.alts.size() && d.alts.size() > 1;) {
          std::vector<const Dir3*> others = d.alts;
          others.erase(others.begin() + static_cast<long>(f));
          if (feasible(pr, others, d.alts[f])) {
            ++f;
          } else {
            d.alts = std::move(others);
          }
        }
        if (d.alts.size() == 1) {
          add_alternative(base, pr, *d.alts[0]);
          const ExactCellRow& r = base.rows.back();
          lp.add_row_q(r.entries, sense_of(r.type), r.b);
          changed = true;
          continue;
        }
        kept.push_back(std::move(d));
      }
      disj = std::move(kept);
    }
  }
  run.disjunctions_left = static_cast<long>(disj.size());
  std::stable_sort(disj.begin(), disj.end(), [](const Disjunction3& a, const Disjunction3& b) {
    return a.cone->distance < b.cone->distance;
  });
  // Doubles for the exact direction found in `cell`: its own nearest doubles when they stay
  // valid, else the most interior direction of the cell narrowed to the alternatives the exact
  // direction satisfies, checked exactly.
  auto to_valid_doubles =
      [&](const ExactCell& cell,
          const std::vector<QPoint3>& vel) -> std::optional<std::vector<QPoint3>> {
    if (auto v = double_velocities(sc, cones, vel)) return v;
    ExactCell c = cell;
    for (const Disjunction3& d : disj) {
      const PairSpace3& pr = sc.pairs[d.pair];
      const QPoint3 w = Ops::sub(vel[pr.i], vel[pr.j]);
      for (const Dir3* n : d.alts) {
        if (sgn(Ops::dot(n->q, w)) <= 0) {
          add_alternative(c, pr, *n);
          break;
        }
      }
    }
    QVector hint(3 * sc.k);
    for (int i = 0; i < sc.k; ++i) {
      hint[3 * i] = vel[i].x;
      hint[3 * i + 1] = vel[i].y;
      hint[3 * i + 2] = vel[i].z;
    }
    if (auto dd = double_direction(c, hint)) {
      std::vector<QPoint3> v(sc.k);
      for (int i = 0; i < sc.k; ++i) v[i] = {(*dd)[3 * i], (*dd)[3 * i + 1], (*dd)[3 * i + 2]};
      if (velocities_valid(sc, cones, v)) return v;
    }
    return std::nullopt;
  };
  // Depth first over the violated disjunctions only (as in 2D): a node's cell is tested; if its
  // direction enters no cone the search is over, else every solution of the cell lies in one of
  // the alternatives of the first violated disjunction (one per facet of the cone), which are
  // branched on: complete, since their union is the cell minus the open cone.
  std::vector<char> used(disj.size(), 0);
  std::function<bool(ExactCell&)> dfs = [&](ExactCell& cell) -> bool {
    if (lim.hit(stats)) {
      run.limit = true;
      return false;
    }
    ++stats.unboundedness_tests;
    UnboundedResult u = test_unboundedness_exact(cell, {});
    stats.lp_solves += u.stats.lp_solves;
    if (u.verdict != CellVerdict::kUnbounded) return false;
    std::vector<QPoint3> vel(sc.k);
    for (int i = 0; i < sc.k; ++i) {
      vel[i] = {Q(u.direction_exact[3 * i]), Q(u.direction_exact[3 * i + 1]),
                Q(u.direction_exact[3 * i + 2])};
    }
    int violated = -1;
    for (std::size_t q = 0; q < disj.size() && violated < 0; ++q) {
      if (used[q]) continue;
      const PairSpace3& pr = sc.pairs[disj[q].pair];
      const QPoint3 w = Ops::sub(vel[pr.i], vel[pr.j]);
      if (!Ops::zero(w) && in_open_cone_3d(*disj[q].cone, make_dir3(w))) {
        violated = static_cast<int>(q);
      }
    }
    if (violated < 0) {
      run.velocities = to_valid_doubles(cell, vel);
      if (!run.velocities) {
        throw InternalError("oneshot: no double velocities for the exact direction");
      }
      return true;
    }
    used[violated] = 1;
    const PairSpace3& pr = sc.pairs[disj[violated].pair];
    bool ok = false;
    for (const Dir3* n : disj[violated].alts) {
      const std::size_t mark = cell.rows.size();
      add_alternative(cell, pr, *n);
      ok = dfs(cell);
      cell.rows.resize(mark);
      if (ok || run.limit) break;
    }
    used[violated] = 0;
    return ok;
  };
  dfs(base);
  return run;
}

}  // namespace

QueryResult oneshot_3d(const Assembly& assembly, const Scene3& sc, const QueryOptions& opt) {
  Limits lim{opt};
  QueryResult res;
  res.query = Query::kOneshot;
  // A single-handed motion along an axis is a one-shot motion (with the fewest hands there
  // are), found without the cones of every pair: tried first.
  if (opt.target < 0) {
    const SingleFound axial =
        single_search(sc, opt, lim, held_by_convention(assembly, opt), true, res.stats);
    if (axial.limit) return limit_result(Query::kOneshot, lim, res.stats);
    if (!axial.set.empty()) {
      fill_single(sc, axial, res);
      if (opt.min_hands) res.hands_minimal = 1;
      res.stats.seconds = since(lim.t0);
      return res;
    }
  }
  auto cones = all_cones(sc, lim);
  if (!cones) return limit_result(Query::kOneshot, lim, res.stats);
  OneshotRun3 run = run_oneshot_3d(sc, *cones, lim, {}, res.stats);
  res.stats.disjunctions = run.disjunctions;
  res.stats.disjunctions_left = run.disjunctions_left;
  if (!run.velocities) {
    res.stats.seconds = since(lim.t0);
    if (run.limit) {
      res.verdict = Verdict::kUndecided;
      res.reason = lim.reason;
    } else {
      res.verdict = Verdict::kNotSeparable;
    }
    return res;
  }
  std::vector<QPoint3> best = *run.velocities;
  if (opt.min_hands) {
    // Fewest hands, as in 2D (oneshot/fewest_hands.hpp).
    const std::function<int(const std::vector<QPoint3>&)> hands = hands_of;
    auto single = [&](bool& limit) {
      QueryOptions o1 = opt;
      o1.query = Query::kSingle;
      return motion_of_single<QPoint3>(single_3d(assembly, sc, o1), limit);
    };
    auto fewer = [&](int m, bool& limit) {
      return fewer_hands<QPoint3>(
          sc.k, 3, sc.fixed, m,
          [&](const std::vector<ExactCellRow>& rows) {
            OneshotRun3 r = run_oneshot_3d(sc, *cones, lim, rows, res.stats);
            return HandsRun<QPoint3>{r.velocities, r.limit};
          },
          hands, limit);
    };
    res.hands_minimal = lower_hands<QPoint3>(best, hands, single, fewer) ? 1 : 0;
  }
  res.verdict = Verdict::kSeparable;
  fill_motion(sc, best, res);
  res.stats.seconds = since(lim.t0);
  return res;
}

}  // namespace tsep::detail
