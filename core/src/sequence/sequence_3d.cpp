// General separability of 3D assemblies by sequences of translations (Chapter 3 in space): the
// pairs' 3D floorgraphs embedded in composite space, the D-graph search of the 2D query
// unchanged, the plan threaded through the door cells and out along the last cell's unbounded
// direction; and the complete disassembly on top of it.
#include <algorithm>
#include <chrono>
#include <functional>
#include <string>

#include "cspace/floorgraph_3d.hpp"
#include "limits.hpp"
#include "plan/group_bound.hpp"
#include "sequence/dgraph_search.hpp"
#include "sequence/disassembler.hpp"
#include "sequence/grid_search_3d.hpp"
#include "sequence/scene_3d.hpp"
#include "sequence/subproblems.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

using Clock = std::chrono::steady_clock;

// Placements the grid search may reach before the exact search takes over.
constexpr long kGridStates = 100000;

EmbeddedFloorgraph embed_floorgraph(const PairSpace3& pr, const Floorgraph3& fg) {
  EmbeddedFloorgraph e;
  e.i = pr.i;
  e.j = pr.j;
  for (const FloorCell3& cell : fg.cells) {
    std::vector<ExactCellRow> rows;
    for (const auto& r : cell.ge) {
      rows.push_back(pair_row_3d(pr.i, pr.j, r.n, r.c, RowType::kGreaterEqual));
    }
    for (const auto& r : cell.eq)
      rows.push_back(pair_row_3d(pr.i, pr.j, r.n, r.c, RowType::kEqual));
    e.cells.push_back(std::move(rows));
  }
  e.neighbors = fg.neighbors;
  // Piece {x : a_k . x <= c_k}: rows -a_k . x >= -c_k.
  for (const ObstaclePiece3& piece : pr.obstacle) {
    std::vector<ExactCellRow> rows;
    for (std::size_t k = 0; k < piece.normals.size(); ++k) {
      const QPoint3& a = piece.normals[k];
      rows.push_back(
          pair_row_3d(pr.i, pr.j, {-a.x, -a.y, -a.z}, -piece.offsets[k], RowType::kGreaterEqual));
    }
    e.obstacle.push_back(std::move(rows));
  }
  const std::vector<int> at_origin = cells_containing(fg, QPoint3{Q(0), Q(0), Q(0)});
  if (at_origin.empty()) {
    throw InternalError("floorgraph_3d: the initial placement of a valid pair lies in no cell");
  }
  e.initial = at_origin.front();
  return e;
}

bool is_double(const Q& q) { return to_rational(to_double(q)) == q; }

QPoint3 part_point(const QVector& x, int p) { return {x[3 * p], x[3 * p + 1], x[3 * p + 2]}; }

QPoint3 relative(const QVector& x, int i, int j) {
  return {x[3 * i] - x[3 * j], x[3 * i + 1] - x[3 * j + 1], x[3 * i + 2] - x[3 * j + 2]};
}

bool segment_free_among(const Scene3& sc, const QVector& from, const QVector& to,
                        const std::vector<char>* among) {
  for (const PairSpace3& pr : sc.pairs) {
    if (among && (!(*among)[pr.i] || !(*among)[pr.j])) continue;
    if (!segment_avoids_obstacle_3d(pr.obstacle, relative(from, pr.i, pr.j),
                                    relative(to, pr.i, pr.j))) {
      return false;
    }
  }
  return true;
}

// apart_scale_3d for composite placements (part p's coordinates at 3p ... 3p + 2).
double composite_apart_scale(const Scene3& sc, const QVector& at, const QVector& dir) {
  std::vector<QPoint3> start(sc.k), vel(sc.k);
  for (int p = 0; p < sc.k; ++p) {
    start[p] = part_point(at, p);
    vel[p] = part_point(dir, p);
  }
  return apart_scale_3d(sc, start, vel);
}

// The exact motion checks of the decoupling, on the pairs of the parts in `among`.
SubproblemGeometry subproblem_geometry(const Scene3& sc) {
  SubproblemGeometry g;
  g.segment_free = [&sc](const QVector& from, const QVector& to, const std::vector<char>& among) {
    return segment_free_among(sc, from, to, &among);
  };
  // Beyond T (apart_scale_3d) every pair with distinct velocities is past its obstacle; pairs
  // with equal ones keep their relative position: the segment to T decides the whole ray.
  g.ray_free = [&sc](const QVector& from, const QVector& dir, const std::vector<char>& among) {
    const Q scale = to_rational(composite_apart_scale(sc, from, dir));
    QVector to = from;
    for (std::size_t c = 0; c < to.size(); ++c) to[c] += scale * dir[c];
    return segment_free_among(sc, from, to, &among);
  };
  return g;
}

// The scene of a group of parts of `root`, each translated by pos[p].
Scene3 group_scene_3d(const Scene3& root, const std::vector<char>& user_fixed,
                      const std::vector<int>& parts, const std::vector<QVector>& pos) {
  Scene3 sc;
  sc.k = static_cast<int>(parts.size());
  sc.cache = root.cache;
  sc.lazy = root.lazy;
  sc.tolerance = root.tolerance;
  sc.root_tolerance = root.root_tolerance;
  sc.root_clearance = root.root_clearance;
  for (int p : parts) {
    sc.fixed.push_back(user_fixed[p]);
    sc.root.push_back(root.root[p]);
    sc.offset.push_back(
        {root.offset[p].x + pos[p][0], root.offset[p].y + pos[p][1], root.offset[p].z + pos[p][2]});
    std::vector<ConvexPolyhedron3> moved = root.pieces[p];
    for (ConvexPolyhedron3& piece : moved) {
      for (QPoint3& v : piece.vertices) v = {v.x + pos[p][0], v.y + pos[p][1], v.z + pos[p][2]};
      for (std::size_t f = 0; f < piece.normals.size(); ++f) {
        const QPoint3& n = piece.normals[f];
        piece.offsets[f] += n.x * pos[p][0] + n.y * pos[p][1] + n.z * pos[p][2];
      }
    }
    sc.pieces.push_back(std::move(moved));
  }
  // The pair spaces only when a query needs them: the grid search and the verification of its
  // plans do without (a deep tree would otherwise build k^3 / 6 of them). The placement came
  // from a verified plan: no pair overlaps beyond the tolerance.
  hold_first_if_none_fixed_3d(sc);
  sc.pairs_built = false;
  return sc;
}

// QueryOptions::max_groups on a separable result (apply_group_bound); the pair spaces are built
// only when a step must be rewritten (grid plans move one group per step).
void bound_groups_3d(const Scene3& sc, QueryResult& res, const QueryOptions& opt,
                     Clock::time_point t0) {
  if (opt.max_groups <= 0 || res.verdict != Verdict::kSeparable) return;
  GroupBoundGeometry g;
  g.parts = sc.k;
  g.dim = 3;
  g.segment_free = [&sc](const QVector& from, const QVector& to) {
    ensure_pair_spaces_3d(sc);
    return segment_free_among(sc, from, to, nullptr);
  };
  g.apart_scale = [&sc](const QVector& at, const QVector& dir) {
    ensure_pair_spaces_3d(sc);
    return composite_apart_scale(sc, at, dir);
  };
  g.verify = [&sc](const QueryResult& r) { return verify_plan_3d(sc, r); };
  g.locked = [&](int m) {
    ensure_pair_spaces_3d(sc);
    Scene3 local = sc;
    // Only the pieces whose closure holds the origin (every offset >= 0) block a motion that
    // starts; a ray from a point of a convex piece meets its interior at once or never.
    for (PairSpace3& pr : local.pairs) {
      std::vector<ObstaclePiece3> touching;
      for (ObstaclePiece3& piece : pr.obstacle) {
        if (std::none_of(piece.offsets.begin(), piece.offsets.end(),
                         [](const Q& c) { return sgn(c) < 0; })) {
          touching.push_back(std::move(piece));
        }
      }
      pr.obstacle = std::move(touching);
    }
    const QueryOptions o = contact_query_options(opt, m);
    const Assembly none;
    const QueryResult r = m == 1 ? single_3d(none, local, o) : oneshot_3d(none, local, o);
    return locked_by_contacts(r, m);
  };
  apply_group_bound(res, opt, std::move(g), t0);
}

struct Geo3 {
  static constexpr int kDim = 3;
  using Scene = Scene3;
  static Scene3 group_scene(const Scene3& root, const std::vector<char>& user_fixed,
                            const std::vector<int>& parts, const std::vector<QVector>& pos,
                            const QueryOptions& /*opt: pair spaces wait for the query*/) {
    return group_scene_3d(root, user_fixed, parts, pos);
  }
  static QueryResult sequence(const Assembly& a, const Scene3& sc, const QueryOptions& o) {
    return sequence_3d(a, sc, o);
  }
  static std::string verify(const Scene3& sc, const QueryResult& r) {
    return verify_plan_3d(sc, r);
  }
};

}  // namespace

QueryResult sequence_3d(const Assembly& assembly, const Scene3& sc, const QueryOptions& opt) {
  const auto t0 = Clock::now();
  QueryResult res;
  res.query = opt.query == Query::kExpand ? Query::kExpand : Query::kSequence;
  DgraphProblem problem;
  problem.parts = sc.k;
  problem.dim = 3;
  problem.fixed = sc.fixed;
  if (opt.grid_search && opt.query == Query::kSequence && !sc.root_clearance) {
    // Voxel puzzles: unit axis moves of groups first (grid_search_3d.hpp); a plan found there
    // proves separability, running out of placements proves nothing. It moves the boxes as they
    // are, so not where parts must keep a clearance.
    GridSearchStats grid;
    auto stop = [&] {
      const double used = std::chrono::duration<double>(Clock::now() - t0).count();
      if (opt.time_limit > 0.0 && used >= opt.time_limit) return true;
      if (memory_exceeded(opt)) return true;
      if (!opt.progress) return false;
      QueryStats s;
      s.seconds = used;
      return !opt.progress(s);
    };
    if (auto found = grid_sequence_3d(sc, opt, kGridStates, stop, grid)) {
      bound_groups_3d(sc, *found, opt, t0);
      found->stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      return *found;
    }
  }
  if (opt.query == Query::kSequence && opt.before.empty() && !sc.pairs_built) {
    // A subset straight out along an axis, on the lazy pieces (only those its motion meets
    // are built): the plan of one step a person tries first, and all that the floorgraphs of
    // every pair (far beyond the limits on large CAD models) would be needed for otherwise.
    // None found proves nothing: the exact search follows.
    const bool own_tick = !sc.build_tick;
    if (own_tick) sc.build_tick = build_tick_3d(opt, t0);
    std::optional<QueryResult> straight;
    try {
      straight = straight_removal_3d(assembly, sc, opt);
    } catch (const BuildStopped& stopped) {
      straight = QueryResult();
      straight->verdict = Verdict::kUndecided;
      straight->reason = stopped.reason;
    }
    if (own_tick) sc.build_tick = nullptr;
    if (straight) {
      straight->query = Query::kSequence;
      straight->velocities.clear();  // a plan, not one-shot velocities
      straight->hands = -1;
      if (straight->verdict == Verdict::kSeparable) bound_groups_3d(sc, *straight, opt, t0);
      straight->stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      return *straight;
    }
  }
  // The floorgraphs, within the limits: a time limit or a cancel during their construction
  // ends the query undecided (for a disassembly: this group; it goes on with the others). The
  // scene of a disassembly's group has no limit of its own: this query's bounds the building.
  if (!sc.pairs_built) {
    const bool own_tick = !sc.build_tick;
    if (own_tick) sc.build_tick = build_tick_3d(opt, t0);
    try {
      ensure_pair_spaces_3d(sc);
    } catch (const BuildStopped& stopped) {
      if (own_tick) sc.build_tick = nullptr;
      res.verdict = Verdict::kUndecided;
      res.reason = stopped.reason;
      res.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      return res;
    }
    if (own_tick) sc.build_tick = nullptr;
  }
  // Within a pair's floorgraph the limits hold too (counted from the query's start).
  {
    const std::function<void()> tick = build_tick_3d(opt, t0);
    try {
      for (const PairSpace3& pr : sc.pairs) {
        if (tick) tick();
        problem.pairs.push_back(embed_floorgraph(pr, scene_floorgraph_3d(sc, pr.i, pr.j, tick)));
      }
    } catch (const BuildStopped& stopped) {
      res.verdict = Verdict::kUndecided;
      res.reason = stopped.reason;
      res.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      return res;
    }
  }
  problem.reducible = true;
  problem.segment_free = [&sc](const QVector& from, const QVector& to) {
    return segment_free_among(sc, from, to, nullptr);
  };
  problem.target = opt.target;
  problem.before = opt.before;
  problem.central_waypoints = opt.max_groups > 0;
  DgraphResult found;
  if (opt.decouple && opt.query == Query::kSequence && opt.target < 0 && opt.before.empty() &&
      sc.k >= 3) {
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
  for (std::size_t a = 1; a < found.waypoints.size(); ++a) {
    PlanStep step;
    for (int p = 0; p < sc.k; ++p) {
      const QPoint3 from = part_point(found.waypoints[a - 1], p);
      const QPoint3 to = part_point(found.waypoints[a], p);
      const Q d[3] = {to.x - from.x, to.y - from.y, to.z - from.z};
      if (sgn(d[0]) == 0 && sgn(d[1]) == 0 && sgn(d[2]) == 0) continue;
      for (const Q& c : d) {
        if (!is_double(c)) {
          throw InternalError("sequence: a waypoint step is not representable in doubles");
        }
      }
      step.moves.push_back({p, {to_double(d[0]), to_double(d[1]), to_double(d[2])}});
    }
    if (!step.moves.empty()) res.plan.steps.push_back(std::move(step));
  }
  // The last step: along the unbounded direction u from the last waypoint, far enough that every
  // pair with distinct velocities lies beyond its obstacle.
  const QVector& last = found.waypoints.back();
  const QVector& u = found.direction;
  for (const Q& c : u) {
    if (!is_double(c)) throw InternalError("sequence: the direction is not a double vector");
  }
  std::vector<QPoint3> start(sc.k), vel(sc.k);
  for (int p = 0; p < sc.k; ++p) {
    start[p] = part_point(last, p);
    vel[p] = part_point(u, p);
  }
  const double scale = apart_scale_3d(sc, start, vel);
  PlanStep out;
  for (int p = 0; p < sc.k; ++p) {
    if (sgn(vel[p].x) == 0 && sgn(vel[p].y) == 0 && sgn(vel[p].z) == 0) continue;
    out.moves.push_back(
        {p,
         {to_double(vel[p].x) * scale, to_double(vel[p].y) * scale, to_double(vel[p].z) * scale}});
  }
  res.plan.steps.push_back(std::move(out));
  res.groups = groups_by_velocity_3d(vel);
  res.verdict = Verdict::kSeparable;
  bound_groups_3d(sc, res, opt, t0);
  res.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return res;
}

QueryResult disassemble_3d(const Assembly& assembly, const Scene3& scene,
                           const QueryOptions& options) {
  return disassemble<Geo3>(assembly, scene, options);
}

}  // namespace tsep::detail

namespace tsep::detail {

void add_axis_blocking_3d(const Assembly& a, const Scene3& root, const QueryOptions& opt,
                          QueryResult& r) {
  if (r.verdict == Verdict::kSeparable || root.k < 2) return;
  if (opt.query != Query::kSingle && opt.query != Query::kSequence &&
      opt.query != Query::kDisassemble) {
    return;
  }
  std::vector<char> user_fixed(root.k, 0);
  for (int p = 0; p < root.k; ++p) user_fixed[p] = a.parts[p].fixed;
  for (int p : opt.extra_fixed) user_fixed[p] = 1;
  // The group: the first leaf of the tree (preorder) that is not a single part, with every
  // part's placement there (each group goes on from where its parent's plan left it).
  std::vector<int> parts;
  std::vector<QVector> pos(root.k, QVector(3, Q(0)));
  if (r.disassembly) {
    std::function<bool(const DisassemblyNode&, std::vector<QVector>)> find =
        [&](const DisassemblyNode& n, std::vector<QVector> at) {
          if (n.children.empty()) {
            if (n.parts.size() < 2 || n.verdict == Verdict::kSeparable) return false;
            parts = n.parts;
            pos = std::move(at);
            return true;
          }
          for (const PlanStep& step : n.plan.steps) {
            for (const Move& m : step.moves) {
              for (int c = 0; c < 3; ++c) at[m.part][c] += to_rational(m.translation[c]);
            }
          }
          for (const DisassemblyNode& child : n.children) {
            if (find(child, at)) return true;
          }
          return false;
        };
    if (!find(*r.disassembly, pos)) return;
  } else {
    for (int p = 0; p < root.k; ++p) parts.push_back(p);
  }
  Scene3 local;
  const bool whole = static_cast<int>(parts.size()) == root.k && !r.disassembly;
  if (!whole) local = group_scene_3d(root, user_fixed, parts, pos);
  const Scene3& sc = whole ? root : local;
  const QPoint3 origin{Q(0), Q(0), Q(0)};
  // After a time limit the report gets a tenth of it more (at least a second), checked between
  // ray tests; past that it is dropped, never half written.
  const auto t0 = Clock::now();
  const double budget = opt.time_limit > 0.0 ? std::max(1.0, 0.1 * opt.time_limit) : 0.0;
  for (int i = 0; i < sc.k; ++i) {
    AxisBlocking row;
    row.part = parts[i];
    for (int d = 0; d < 6; ++d) {
      if (budget > 0.0 && std::chrono::duration<double>(Clock::now() - t0).count() > budget) {
        r.axis_blocking.clear();
        return;
      }
      QPoint3 u = origin;
      const Q sign(d % 2 == 0 ? 1 : -1);
      (d / 2 == 0 ? u.x : d / 2 == 1 ? u.y : u.z) = sign;
      for (int j = 0; j < sc.k; ++j) {
        if (j != i && scene_motion_enters_3d(sc, i, j, origin, u, true)) {
          row.blockers[d].push_back(parts[j]);
        }
      }
    }
    r.axis_blocking.push_back(std::move(row));
  }
  r.axis_blocking_group = parts;
}

}  // namespace tsep::detail
