// General separability of 2D assemblies by sequences of translations (Chapter 3): the pairs'
// floorgraphs embedded in composite space, the D-graph search, and the plan threaded through the
// door cells and out along the last cell's unbounded direction.
#include <chrono>
#include <functional>
#include <string>

#include "cspace/floorgraph_2d.hpp"
#include "limits.hpp"
#include "oneshot/scene_2d.hpp"
#include "plan/group_bound.hpp"
#include "sequence/dgraph_search.hpp"
#include "sequence/subproblems.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

using Clock = std::chrono::steady_clock;

EmbeddedFloorgraph embed_floorgraph(const PairSpace2& pr, const Floorgraph2& fg) {
  EmbeddedFloorgraph e;
  e.i = pr.i;
  e.j = pr.j;
  for (const FloorCell2& cell : fg.cells) {
    std::vector<ExactCellRow> rows;
    for (const auto& r : cell.ge) {
      rows.push_back(pair_row_2d(pr.i, pr.j, r.n, r.c, RowType::kGreaterEqual));
    }
    for (const auto& r : cell.eq)
      rows.push_back(pair_row_2d(pr.i, pr.j, r.n, r.c, RowType::kEqual));
    e.cells.push_back(std::move(rows));
  }
  e.neighbors = fg.neighbors;
  // Piece {x : a_k . x <= c_k}: rows -a_k . x >= -c_k (unrelaxed: the tolerance-0 obstacle).
  for (const ObstaclePiece2& piece : pr.obstacle) {
    std::vector<ExactCellRow> rows;
    for (std::size_t k = 0; k < piece.normals.size(); ++k) {
      const QPoint2 n{-piece.normals[k].x, -piece.normals[k].y};
      rows.push_back(pair_row_2d(pr.i, pr.j, n, -piece.offsets[k], RowType::kGreaterEqual));
    }
    e.obstacle.push_back(std::move(rows));
  }
  const std::vector<int> at_origin = cells_containing(fg, QPoint2{Q(0), Q(0)});
  if (at_origin.empty()) {
    throw InternalError("floorgraph: the initial placement of a valid pair lies in no cell");
  }
  e.initial = at_origin.front();
  return e;
}

bool is_double(const Q& q) { return to_rational(to_double(q)) == q; }

QPoint2 relative(const QVector& x, int i, int j) {
  return {x[2 * i] - x[2 * j], x[2 * i + 1] - x[2 * j + 1]};
}

// apart_scale_2d for composite placements (part p's coordinates at 2p, 2p + 1).
double composite_apart_scale(const Scene2& sc, const QVector& at, const QVector& dir) {
  std::vector<QPoint2> start(sc.k), vel(sc.k);
  for (int p = 0; p < sc.k; ++p) {
    start[p] = {at[2 * p], at[2 * p + 1]};
    vel[p] = {dir[2 * p], dir[2 * p + 1]};
  }
  return apart_scale_2d(sc, start, vel);
}

// The exact motion checks of the decoupling, on the pairs of the parts in `among`.
SubproblemGeometry subproblem_geometry(const Scene2& sc) {
  SubproblemGeometry g;
  g.segment_free = [&sc](const QVector& from, const QVector& to, const std::vector<char>& among) {
    for (const PairSpace2& pr : sc.pairs) {
      if (!among[pr.i] || !among[pr.j]) continue;
      if (!segment_avoids_obstacle(pr.obstacle, relative(from, pr.i, pr.j),
                                   relative(to, pr.i, pr.j), pr.tolerance)) {
        return false;
      }
    }
    return true;
  };
  // Beyond T (apart_scale_2d) every pair with distinct velocities is past its obstacle; pairs
  // with equal ones keep their relative position: the segment to T decides the whole ray.
  g.ray_free = [g, &sc](const QVector& from, const QVector& dir, const std::vector<char>& among) {
    const Q scale = to_rational(composite_apart_scale(sc, from, dir));
    QVector to = from;
    for (std::size_t c = 0; c < to.size(); ++c) to[c] += scale * dir[c];
    return g.segment_free(from, to, among);
  };
  return g;
}

// QueryOptions::max_groups on a separable result (apply_group_bound).
void bound_groups_2d(const Assembly& assembly, const Scene2& sc,
                     const std::function<bool(const QVector&, const QVector&)>& segment_free,
                     QueryResult& res, const QueryOptions& opt, Clock::time_point t0) {
  if (opt.max_groups <= 0 || res.verdict != Verdict::kSeparable) return;
  GroupBoundGeometry g;
  g.parts = sc.k;
  g.dim = 2;
  g.segment_free = segment_free;
  g.apart_scale = [&sc](const QVector& at, const QVector& dir) {
    return composite_apart_scale(sc, at, dir);
  };
  g.verify = [&sc](const QueryResult& r) { return verify_plan_2d(sc, r); };
  g.locked = [&](int m) {
    // The contacts of a dilated model, or of parts that keep a clearance, are not modelled.
    for (const PairSpace2& pr : sc.pairs) {
      if (pr.tolerance != 0.0 || pr.clearance != 0.0) return false;
    }
    Scene2 local = sc;
    for (PairSpace2& pr : local.pairs) {
      pr = build_pair_space_2d(pr.i, pr.j, sc.pieces[pr.i], sc.pieces[pr.j], 0.0, true);
    }
    const QueryOptions o = contact_query_options(opt, m);
    const QueryResult r = m == 1 ? single_2d(assembly, local, o) : oneshot_2d(assembly, local, o);
    return locked_by_contacts(r, m);
  };
  apply_group_bound(res, opt, std::move(g), t0);
}

}  // namespace

QueryResult sequence_2d(const Assembly& assembly, const Scene2& sc, const QueryOptions& opt) {
  const auto t0 = Clock::now();
  QueryResult res;
  res.query = opt.query == Query::kExpand ? Query::kExpand : Query::kSequence;
  DgraphProblem problem;
  problem.parts = sc.k;
  problem.dim = 2;
  problem.fixed = sc.fixed;
  // With a tolerance, a placement is allowed iff its penetration depth is at most tol: the
  // floorgraph at tolerance 0 (F exactly) dilated by the diamond of radius tol (sound, see
  // dilate_floorgraph_2d), not the floorgraph of the pieces relaxed one by one (unsound where an
  // overlap straddles two pieces).
  bool any_tolerance = false;
  // The floorgraphs under the query's limits (counted from its start): many parts have many.
  const std::function<void()> tick = build_tick(opt, t0);
  for (const PairSpace2& pr : sc.pairs) {
    if (tick) {
      try {
        tick();
      } catch (const BuildStopped& stopped) {
        res.verdict = Verdict::kUndecided;
        res.reason = stopped.reason;
        res.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        return res;
      }
    }
    const Q tol = to_rational(pr.tolerance);
    if (sgn(tol) == 0 || sc.per_piece) {
      problem.pairs.push_back(embed_floorgraph(pr, build_floorgraph_2d(pr)));
      continue;
    }
    any_tolerance = true;
    PairSpace2 exact = pr;  // the pieces are stored unrelaxed; the floorgraph reads the tolerance
    exact.tolerance = 0.0;
    const Floorgraph2 base = build_floorgraph_2d(exact);
    Floorgraph2 fg = dilate_floorgraph_2d(base, tol);
    if (!add_start_cell_2d(fg, base, QPoint2{Q(0), Q(0)}, tol)) {
      throw BadInputError("initial placement overlaps beyond the tolerance " +
                          std::to_string(pr.tolerance) + ": \"" + assembly.parts[pr.i].name +
                          "\" and \"" + assembly.parts[pr.j].name +
                          "\" (an overlap straddling convex pieces)");
    }
    problem.pairs.push_back(embed_floorgraph(pr, fg));
  }
  // The dilated cells avoid the eroded obstacle, which the pieces do not describe.
  problem.reducible = !any_tolerance;
  problem.segment_free = [&sc](const QVector& from, const QVector& to) {
    for (const PairSpace2& pr : sc.pairs) {
      const QPoint2 a{from[2 * pr.i] - from[2 * pr.j], from[2 * pr.i + 1] - from[2 * pr.j + 1]};
      const QPoint2 b{to[2 * pr.i] - to[2 * pr.j], to[2 * pr.i + 1] - to[2 * pr.j + 1]};
      if (!segment_avoids_obstacle(pr.obstacle, a, b, pr.tolerance)) return false;
    }
    return true;
  };
  problem.target = opt.target;
  problem.before = opt.before;
  problem.central_waypoints = opt.max_groups > 0;
  DgraphResult found;
  if (opt.decouple && opt.query == Query::kSequence && opt.target < 0 && opt.before.empty() &&
      problem.reducible && sc.k >= 3) {
    found = search_decoupled(problem, subproblem_geometry(sc), opt, t0);
  } else {
    found = search_dgraph(problem, opt, t0);
  }
  res.stats = found.stats;
  if (found.status != DgraphResult::Status::kSeparable) {
    res.verdict =
        found.status == DgraphResult::Status::kLimit ? Verdict::kUndecided : Verdict::kNotSeparable;
    res.reason = found.reason;
    res.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return res;
  }
  const int n = 2 * sc.k;
  auto part_point = [](const QVector& x, int p) { return QPoint2{x[2 * p], x[2 * p + 1]}; };
  // Steps through the door cells: straight segments between consecutive waypoints, each inside
  // one convex D-node cell. Translations must be doubles; the verification below is the judge.
  for (std::size_t a = 1; a < found.waypoints.size(); ++a) {
    PlanStep step;
    for (int p = 0; p < sc.k; ++p) {
      const Q dx = found.waypoints[a][2 * p] - found.waypoints[a - 1][2 * p];
      const Q dy = found.waypoints[a][2 * p + 1] - found.waypoints[a - 1][2 * p + 1];
      if (sgn(dx) == 0 && sgn(dy) == 0) continue;
      if (!is_double(dx) || !is_double(dy)) {
        throw InternalError("sequence: a waypoint step is not representable in doubles");
      }
      step.moves.push_back({p, {to_double(dx), to_double(dy)}});
    }
    if (!step.moves.empty()) res.plan.steps.push_back(std::move(step));
  }
  // The last step: along the unbounded direction u from the last waypoint, far enough that
  // every pair with distinct velocities lies beyond its obstacle (then moving on never brings
  // them back): T, a power of two, with T |w|^2 > max_v w.v - w.x0 for each such pair.
  const QVector& last = found.waypoints.back();
  const QVector& u = found.direction;
  for (int c = 0; c < n; ++c) {
    if (!is_double(u[c])) throw InternalError("sequence: the direction is not a double vector");
  }
  std::vector<QPoint2> start(sc.k), vel(sc.k);
  for (int p = 0; p < sc.k; ++p) {
    start[p] = part_point(last, p);
    vel[p] = part_point(u, p);
  }
  const double scale = apart_scale_2d(sc, start, vel);
  PlanStep out;
  for (int p = 0; p < sc.k; ++p) {
    if (sgn(vel[p].x) == 0 && sgn(vel[p].y) == 0) continue;
    out.moves.push_back({p, {to_double(vel[p].x) * scale, to_double(vel[p].y) * scale}});
  }
  res.plan.steps.push_back(std::move(out));
  // Groups: parts with equal components of u leave together; the resting parts first.
  res.groups = groups_by_velocity(vel);
  res.verdict = Verdict::kSeparable;
  bound_groups_2d(assembly, sc, problem.segment_free, res, opt, t0);
  res.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return res;
}

}  // namespace tsep::detail
