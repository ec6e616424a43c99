// The 3D scene: pieces, pair spaces, composite rows, and the helpers of 3D plans.
#include "sequence/scene_3d.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "exact/rounding.hpp"
#include "limits.hpp"
#include "pair_rules.hpp"
#include "plan/motion.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

Q dot3(const QPoint3& a, const QPoint3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
QPoint3 sub3(const QPoint3& a, const QPoint3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
bool is_zero3(const QPoint3& a) { return sgn(a.x) == 0 && sgn(a.y) == 0 && sgn(a.z) == 0; }

}  // namespace

ExactCellRow pair_row_3d(int i, int j, const QPoint3& n, const Q& b, RowType t) {
  ExactCellRow r;
  r.type = t;
  r.b = b;
  const Q* c[3] = {&n.x, &n.y, &n.z};
  for (int a = 0; a < 3; ++a) {
    if (sgn(*c[a]) == 0) continue;
    r.entries.emplace_back(3 * i + a, *c[a]);
    r.entries.emplace_back(3 * j + a, -*c[a]);
  }
  return r;
}

bool scene_motion_enters_3d(const Scene3& sc, int i, int j, const QPoint3& from, const QPoint3& dir,
                            bool ray, bool limited) {
  if (!sc.lazy) throw InternalError("scene_motion_enters_3d: a scene without lazy pieces");
  // Root relative position X = x + (offset_i - offset_j).
  const QPoint3 shift = sub3(sc.offset[i], sc.offset[j]);
  const QPoint3 s{from.x + shift.x, from.y + shift.y, from.z + shift.z};
  return sc.lazy->enters(sc.root[i], sc.root[j], s, dir, ray,
                         limited ? sc.build_tick : std::function<void()>());
}

double apart_scale_3d(const Scene3& sc, const std::vector<QPoint3>& start,
                      const std::vector<QPoint3>& vel) {
  if (sc.pairs_built) return apart_scale(sc.pairs, start, vel);
  // T |w|^2 > max_{a in P_j} w.a - min_{b in P_i} w.b - w.(start_i - start_j), over the pieces'
  // vertices (in the scene's placement); the supports are computed once per relative velocity.
  std::vector<std::pair<QPoint3, std::vector<std::pair<Q, Q>>>> supports;
  auto support = [&](const QPoint3& w) -> const std::vector<std::pair<Q, Q>>& {
    for (const auto& [v, s] : supports) {
      if (v.x == w.x && v.y == w.y && v.z == w.z) return s;
    }
    std::vector<std::pair<Q, Q>> s(sc.k);
    for (int p = 0; p < sc.k; ++p) {
      bool first = true;
      for (const ConvexPolyhedron3& piece : sc.pieces[p]) {
        for (const QPoint3& v : piece.vertices) {
          Q d = dot3(w, v);
          if (first || d < s[p].first) s[p].first = d;
          if (first || d > s[p].second) s[p].second = d;
          first = false;
        }
      }
    }
    supports.emplace_back(w, std::move(s));
    return supports.back().second;
  };
  Q need = 1;
  for (int i = 0; i < sc.k; ++i) {
    for (int j = i + 1; j < sc.k; ++j) {
      const QPoint3 w = sub3(vel[i], vel[j]);
      if (is_zero3(w)) continue;
      const std::vector<std::pair<Q, Q>>& s = support(w);
      Q extent = s[j].second - s[i].first;
      // Part j grown by a clearance's cube: its support grows by c |w|_1.
      if (const double c = sc.clearance_of(i, j); c > 0) {
        extent += to_rational(c) * Q(abs(w.x) + abs(w.y) + abs(w.z));
      }
      const Q t = (extent - dot3(w, sub3(start[i], start[j]))) / dot3(w, w);
      if (t >= need) need = t;
    }
  }
  return power_of_two_above(need);
}

std::vector<std::vector<int>> groups_by_velocity_3d(const std::vector<QPoint3>& vel) {
  return groups_of_equal_velocity(vel);
}

void hold_first_if_none_fixed_3d(Scene3& sc) {
  if (std::none_of(sc.fixed.begin(), sc.fixed.end(), [](char f) { return f != 0; }) && sc.k > 0) {
    sc.fixed[0] = 1;
  }
}

void ensure_pair_spaces_3d(const Scene3& sc) {
  if (sc.pairs_built) return;
  sc.pairs.clear();
  for (int i = 0; i < sc.k; ++i) {
    for (int j = i + 1; j < sc.k; ++j) {
      sc.pairs.push_back(build_pair_space_3d(i, j, sc.pieces[i], sc.pieces[j],
                                             sc.tolerance_of(i, j), sc.build_tick,
                                             sc.clearance_of(i, j)));
    }
  }
  sc.pairs_built = true;
}

void add_pair_spaces_3d(Scene3& sc) {
  hold_first_if_none_fixed_3d(sc);
  sc.pairs_built = false;
  ensure_pair_spaces_3d(sc);
}

namespace {

// The pieces of every part as axis-parallel boxes [lo, hi] in doubles (the input's exact
// coordinates), or nullopt when some piece is not such a box.
using DBox = std::array<std::array<double, 3>, 2>;
std::optional<std::vector<std::vector<DBox>>> boxes_of(const Scene3& sc) {
  std::vector<std::vector<DBox>> out(sc.k);
  for (int p = 0; p < sc.k; ++p) {
    for (const ConvexPolyhedron3& piece : sc.pieces[p]) {
      if (piece.vertices.size() != 8 || piece.normals.size() != 6) return std::nullopt;
      for (const QPoint3& n : piece.normals) {
        if ((sgn(n.x) != 0) + (sgn(n.y) != 0) + (sgn(n.z) != 0) != 1) return std::nullopt;
      }
      DBox b{{{HUGE_VAL, HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}}};
      for (const QPoint3& v : piece.vertices) {
        const Q* c[3] = {&v.x, &v.y, &v.z};
        for (int a = 0; a < 3; ++a) {
          const double d = to_double(*c[a]);
          if (to_rational(d) != *c[a]) return std::nullopt;
          b[0][a] = std::min(b[0][a], d);
          b[1][a] = std::max(b[1][a], d);
        }
      }
      out[p].push_back(b);
    }
  }
  return out;
}

bool open_boxes_meet(const DBox& a, const DBox& b) {
  for (int c = 0; c < 3; ++c) {
    if (!(a[0][c] < b[1][c] && b[0][c] < a[1][c])) return false;
  }
  return true;
}

// The overlapping pairs of parts made of boxes, as throw_if_overlapping_3d reports them from the
// pair spaces (the same depth: the origin's distance to the nearest face of the obstacle box,
// exact and rounded up; overlapping iff it exceeds the tolerance, exactly, as the origin is then
// strictly inside the obstacle box relaxed by tol on every face), without building the pair
// spaces: only parts whose bounding boxes meet are compared.
void throw_if_boxes_overlap_3d(const Assembly& a, const std::vector<std::vector<DBox>>& boxes,
                               const Scene3& sc) {
  const int k = static_cast<int>(boxes.size());
  std::vector<DBox> bound(k);
  for (int p = 0; p < k; ++p) {
    bound[p] = {{{HUGE_VAL, HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}}};
    for (const DBox& b : boxes[p]) {
      for (int c = 0; c < 3; ++c) {
        bound[p][0][c] = std::min(bound[p][0][c], b[0][c]);
        bound[p][1][c] = std::max(bound[p][1][c], b[1][c]);
      }
    }
  }
  std::vector<PairSpace3> report;  // only i, j, overlapping and overlap_depth are used
  for (int i = 0; i < k; ++i) {
    for (int j = i + 1; j < k; ++j) {
      if (!open_boxes_meet(bound[i], bound[j])) continue;
      const double tolerance = sc.tolerance_of(i, j);
      const Q tol = to_rational(tolerance);
      double depth = 0.0;
      bool overlapping = false;
      for (const DBox& bi : boxes[i]) {
        for (const DBox& bj : boxes[j]) {
          if (!open_boxes_meet(bi, bj)) continue;
          // Differences of doubles are not doubles: the depth in Q.
          Q d = to_rational(bj[1][0]) - to_rational(bi[0][0]);
          for (int c = 0; c < 3; ++c) {
            const Q up = to_rational(bj[1][c]) - to_rational(bi[0][c]);
            const Q down = to_rational(bi[1][c]) - to_rational(bj[0][c]);
            d = std::min({d, up, down});
          }
          overlapping = overlapping || d > tol;
          depth = std::max(depth, to_double_up(d));
        }
      }
      if (overlapping) {
        PairSpace3 pr;
        pr.i = i;
        pr.j = j;
        pr.overlapping = true;
        pr.overlap_depth = depth;
        pr.tolerance = tolerance;
        report.push_back(std::move(pr));
      }
    }
  }
  throw_if_overlapping_3d(a, report, sc.tolerance);
}

}  // namespace

std::function<void()> build_tick_3d(const QueryOptions& opt,
                                    std::chrono::steady_clock::time_point start) {
  return build_tick(opt, start);
}

Scene3 build_scene_3d(const Assembly& a, const QueryOptions& opt) {
  const double tol = opt.tolerance >= 0.0 ? opt.tolerance : a.tolerance;
  if (!(tol >= 0.0) || !std::isfinite(tol)) throw BadInputError("tolerance must be >= 0");
  Scene3 sc;
  sc.tolerance = tol;
  sc.build_tick = build_tick_3d(opt);
  sc.k = static_cast<int>(a.parts.size());
  sc.fixed.assign(sc.k, 0);
  for (int i = 0; i < sc.k; ++i) sc.fixed[i] = a.parts[i].fixed;
  for (int i : opt.extra_fixed) {
    if (i < 0 || i >= sc.k) throw std::invalid_argument("fixed part out of range");
    sc.fixed[i] = 1;
  }
  for (const Part& p : a.parts) validate_part_3d(p);  // every mesh first: errors come early
  for (const Part& p : a.parts) sc.pieces.push_back(convex_pieces_3d(p, sc.build_tick));
  for (int p = 0; p < sc.k; ++p) {
    sc.root.push_back(p);
    sc.offset.push_back({Q(0), Q(0), Q(0)});
  }
  sc.cache = std::make_shared<FloorgraphCache>();
  sc.cache->k = sc.k;
  sc.cache->pairs.resize(static_cast<std::size_t>(sc.k) * (sc.k - 1) / 2);
  // Overlaps beyond the tolerance are bad input whatever is asked; within it, the pieces
  // relaxed by the tolerance touch or miss each other, and every query runs on them. Parts
  // made of boxes are checked box by box (with the same exact test), and their pair spaces wait
  // until a query needs them (the grid search of voxel puzzles does not; it moves the unrelaxed
  // boxes, whose plans are valid for the relaxed ones too: grid_search_3d.hpp).
  // Other parts are checked on the lazy pieces: only the pieces of pairs whose open boxes
  // overlap are built, and the pair spaces wait as well. So are parts with clearances (the grid
  // search is off then: sequence_3d.cpp).
  hold_first_if_none_fixed_3d(sc);
  if (!a.pair_rules.empty()) {
    sc.root_tolerance = std::make_shared<const std::vector<double>>(pair_tolerances(a, tol));
    std::vector<double> clearances = pair_clearances(a);
    if (!clearances.empty()) {
      sc.root_clearance = std::make_shared<const std::vector<double>>(std::move(clearances));
    }
    sc.lazy = std::make_shared<LazyObstacles3>(
        sc.pieces, *sc.root_tolerance, tol,
        sc.root_clearance ? *sc.root_clearance : std::vector<double>{});
  } else {
    sc.lazy = std::make_shared<LazyObstacles3>(sc.pieces, tol);
  }
  sc.pairs_built = false;
  // Parts that keep a clearance are checked on the (grown) lazy pieces.
  const auto boxes = sc.root_clearance ? std::nullopt : boxes_of(sc);
  if (boxes) {
    throw_if_boxes_overlap_3d(a, *boxes, sc);
  } else {
    std::vector<PairSpace3> report;
    for (int i = 0; i < sc.k; ++i) {
      for (int j = i + 1; j < sc.k; ++j) {
        PairSpace3 pr = sc.lazy->initial_overlap(i, j, sc.build_tick);
        if (pr.overlapping) report.push_back(std::move(pr));
      }
    }
    throw_if_overlapping_3d(a, report, tol);
  }
  return sc;
}

Floorgraph3 scene_floorgraph_3d(const Scene3& sc, int i, int j, const std::function<void()>& tick) {
  const int ri = sc.root[i], rj = sc.root[j];
  if (ri >= rj) throw InternalError("scene_floorgraph_3d: group parts out of root order");
  const int rk = sc.cache->k;
  const int index = ri * rk - ri * (ri + 1) / 2 + (rj - ri - 1);
  std::optional<Floorgraph3>& cached = sc.cache->pairs[index];
  const QPoint3 d = sub3(sc.offset[i], sc.offset[j]);
  if (!cached) {
    // Built from this scene's pair, moved back to the root's placement.
    ensure_pair_spaces_3d(sc);
    PairSpace3 at_root = sc.pair(i, j);
    for (ObstaclePiece3& piece : at_root.obstacle) {
      for (QPoint3& v : piece.vertices) v = {v.x + d.x, v.y + d.y, v.z + d.z};
      for (std::size_t f = 0; f < piece.normals.size(); ++f) {
        piece.offsets[f] += dot3(piece.normals[f], d);
      }
    }
    Floorgraph3Options options;
    options.tick = tick;
    cached = build_floorgraph_3d(at_root, options);
  }
  if (is_zero3(d)) return *cached;
  // Root relative position X = x + d: a row n . X >= c is n . x >= c - n . d.
  Floorgraph3 g = *cached;
  for (FloorCell3& cell : g.cells) {
    for (auto& r : cell.ge) r.c -= dot3(r.n, d);
    for (auto& r : cell.eq) r.c -= dot3(r.n, d);
  }
  return g;
}

}  // namespace tsep::detail
