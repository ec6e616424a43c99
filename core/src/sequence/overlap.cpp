// The overlap query (3.5.2): a bisection over the pairs' contact tolerance, each step an exact
// sequence search, then the amounts and features of the plan found (docs/overlap.md).
#include "sequence/overlap.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "exact/rounding.hpp"
#include "limits.hpp"
#include "pair_rules.hpp"
#include "sequence/dgraph_search.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

using Clock = std::chrono::steady_clock;

// The placement before each step and after the last: pos[s][p], s = 0 .. steps.
std::vector<std::vector<QVector>> plan_positions(const Plan& plan, int k, int dim) {
  std::vector<std::vector<QVector>> pos(1, std::vector<QVector>(k, QVector(dim, Q(0))));
  for (const PlanStep& step : plan.steps) {
    std::vector<QVector> next = pos.back();
    for (const Move& m : step.moves) {
      for (int c = 0; c < dim; ++c) next[m.part][c] += to_rational(m.translation[c]);
    }
    pos.push_back(std::move(next));
  }
  return pos;
}

// The relative motion of pair (i, j) in step s: x = p_i - p_j from `from` by `dir`.
struct Segment {
  int step = 0;
  QVector from, dir;
};

std::vector<Segment> pair_segments(const std::vector<std::vector<QVector>>& pos, int i, int j,
                                   int dim) {
  std::vector<Segment> out;
  for (std::size_t s = 0; s + 1 < pos.size(); ++s) {
    Segment seg;
    seg.step = static_cast<int>(s);
    seg.from.resize(dim);
    seg.dir.resize(dim);
    bool moves = false;
    for (int c = 0; c < dim; ++c) {
      seg.from[c] = pos[s][i][c] - pos[s][j][c];
      seg.dir[c] = pos[s + 1][i][c] - pos[s + 1][j][c] - seg.from[c];
      moves = moves || sgn(seg.dir[c]) != 0;
    }
    if (moves) out.push_back(std::move(seg));
  }
  return out;
}

// The grid of the overlap bound: the depths tried are multiples of 2^(e - 30) for the bound's
// binary exponent e. Near the smallest depth that separates, door cells are as thin as the
// distance to it; on the grid they are either at least one grid step wide or lower-dimensional
// at grid offsets, where the search finds waypoints representable in doubles.
double overlap_unit(double bound) { return std::ldexp(1.0, std::ilogb(bound) - 30); }

// Where and how deep a pair is in the plan: the step and its parameter.
struct Deepest {
  Q depth = Q(-1);
  int step = -1;
  Q tau = Q(0);
};

// One facet row n . x <= c of an obstacle piece, with the weight w = |n|_up of the relaxation
// (a placement is w * t deep behind it when c - n . x = w t).
struct Row {
  QVector n;
  Q c;
  Q w;
};

std::vector<Row> rows_2d(const ObstaclePiece2& piece) {
  std::vector<Row> rows;
  for (std::size_t k = 0; k < piece.normals.size(); ++k) {
    rows.push_back({{piece.normals[k].x, piece.normals[k].y},
                    piece.offsets[k],
                    to_rational(piece.norms_up[k])});
  }
  return rows;
}

std::vector<Row> rows_3d(const ObstaclePiece3& piece) {
  std::vector<Row> rows;
  for (std::size_t k = 0; k < piece.normals.size(); ++k) {
    const QPoint3& n = piece.normals[k];
    rows.push_back({{n.x, n.y, n.z}, piece.offsets[k], norm_up_3d_q(n)});
  }
  return rows;
}

// A contact the plan penetrates: the facet plane n . x = c of the pair's obstacle (x = p_i -
// p_j; moving part i along n backs out of it), its greatest depth and the step of it.
struct Contact {
  QVector n;
  Q c;
  Q depth;
  int step = -1;
};

// The same plane (n1 = l n2 and c1 = l c2 for some l > 0), exactly.
bool same_plane(const Contact& a, const Row& r) {
  std::size_t lead = 0;
  while (lead < r.n.size() && sgn(r.n[lead]) == 0) ++lead;
  if (lead == r.n.size() || sgn(a.n[lead]) != sgn(r.n[lead])) return false;
  const Q l = a.n[lead] / r.n[lead];
  for (std::size_t d = 0; d < r.n.size(); ++d) {
    if (a.n[d] != l * r.n[d]) return false;
  }
  return a.c == l * r.c;
}

// What the plan needs of one pair, in the model of the overlap query: every convex obstacle
// piece relaxed by t on every facet (c_k - t w_k), so a segment is valid with t iff
// max over its points of min_k (c_k - n_k . x) / w_k <= t for every piece.
struct PairNeed {
  Q need = Q(-1);  // the smallest such t (rational)
  Deepest deepest;
  // At the deepest placement: the facet planes penetrated beyond the pair's own tolerance (the
  // lowest row of each piece that holds the placement deeper than that, equal planes merged).
  std::vector<Contact> contacts;
};

PairNeed pair_need(const std::vector<std::vector<Row>>& pieces, const std::vector<Segment>& segs,
                   const Q& own) {
  PairNeed out;
  std::vector<std::pair<Q, Q>> lines;
  for (const std::vector<Row>& rows : pieces) {
    if (rows.empty()) continue;
    for (const Segment& seg : segs) {
      lines.clear();
      for (const Row& r : rows) {
        const Q na = dot(r.n, seg.from), nd = dot(r.n, seg.dir);
        lines.emplace_back((r.c - na) / r.w, -nd / r.w);
      }
      const MaxMin m = max_min_on_unit(lines);
      if (m.value > out.need) out.need = m.value;
      if (m.value > out.deepest.depth) {
        // The middle of the stretch where it is deepest (the walk from the other end finds its
        // last point): there the facets that hold it are the ones it presses against, not the
        // ones it is still entering at the stretch's start.
        for (auto& [alpha, beta] : lines) {
          alpha += beta;
          beta = -beta;
        }
        const MaxMin back = max_min_on_unit(lines);
        out.deepest = {m.value, seg.step, (m.tau + (1 - back.tau)) / 2};
      }
    }
  }
  if (!(out.need > own)) return out;
  const Segment& at = *std::find_if(segs.begin(), segs.end(),
                                    [&](const Segment& s) { return s.step == out.deepest.step; });
  QVector x = at.from;
  for (std::size_t d = 0; d < x.size(); ++d) x[d] += out.deepest.tau * at.dir[d];
  for (const std::vector<Row>& rows : pieces) {
    std::optional<Q> depth;
    std::size_t low = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const Q v = (rows[k].c - dot(rows[k].n, x)) / rows[k].w;
      if (!depth || v < *depth) {
        depth = v;
        low = k;
      }
    }
    if (!depth || !(*depth > own)) continue;
    const Row& r = rows[low];
    auto it = std::find_if(out.contacts.begin(), out.contacts.end(),
                           [&](const Contact& c) { return same_plane(c, r); });
    if (it == out.contacts.end()) {
      out.contacts.push_back({r.n, r.c, *depth, out.deepest.step});
    } else if (*depth > it->depth) {
      it->depth = *depth;
    }
  }
  return out;
}

// The pairs' obstacle pieces (unrelaxed) and whether a motion enters them beyond the pair's
// own tolerance, per dimension.
class Pieces2 {
 public:
  explicit Pieces2(const Scene2& base) : base_(base) {}
  bool enters(int i, int j, const std::vector<Segment>& segs) const {
    const PairSpace2& pr = base_.pair(i, j);
    return std::any_of(segs.begin(), segs.end(), [&](const Segment& s) {
      const QPoint2 a{s.from[0], s.from[1]}, b{s.from[0] + s.dir[0], s.from[1] + s.dir[1]};
      return !segment_avoids_obstacle(pr.obstacle, a, b, pr.tolerance);
    });
  }
  const std::vector<std::vector<Row>>& rows(int i, int j) {
    auto it = rows_.find({i, j});
    if (it == rows_.end()) {
      std::vector<std::vector<Row>> all;
      for (const ObstaclePiece2& piece : base_.pair(i, j).obstacle) all.push_back(rows_2d(piece));
      it = rows_.emplace(std::make_pair(i, j), std::move(all)).first;
    }
    return it->second;
  }

 private:
  const Scene2& base_;
  std::map<std::pair<int, int>, std::vector<std::vector<Row>>> rows_;
};

class Pieces3 {
 public:
  explicit Pieces3(const Scene3& base) : base_(base) {}
  bool enters(int i, int j, const std::vector<Segment>& segs) const {
    return std::any_of(segs.begin(), segs.end(), [&](const Segment& s) {
      const QPoint3 from{s.from[0], s.from[1], s.from[2]}, dir{s.dir[0], s.dir[1], s.dir[2]};
      return scene_motion_enters_3d(base_, i, j, from, dir, false);
    });
  }
  const std::vector<std::vector<Row>>& rows(int i, int j) {
    auto it = rows_.find({i, j});
    if (it == rows_.end()) {
      std::vector<std::vector<Row>> all;
      for (const ObstaclePiece3& piece :
           build_pair_space_3d(i, j, base_.pieces[i], base_.pieces[j], 0.0).obstacle) {
        all.push_back(rows_3d(piece));
      }
      it = rows_.emplace(std::make_pair(i, j), std::move(all)).first;
    }
    return it->second;
  }

 private:
  const Scene3& base_;
  std::map<std::pair<int, int>, std::vector<std::vector<Row>>> rows_;
};

// --- Features: the boundary pieces of one part inside the other at the deepest placement.

constexpr int kMaxFeatures = 20;

// Whether the closed convex polygon (3D points) meets the open set {x : n_k . x < c_k}: it is
// clipped to the closed set, and a non-empty convex subset of a polytope's boundary lies in
// one facet plane.
bool polygon_meets_open(std::vector<QVector> poly, const std::vector<Row>& halfspaces) {
  for (const Row& h : halfspaces) {
    std::vector<QVector> out;
    const std::size_t m = poly.size();
    for (std::size_t e = 0; e < m; ++e) {
      const QVector& p = poly[e];
      const QVector& q = poly[(e + 1) % m];
      const Q dp = h.c - dot(h.n, p), dq = h.c - dot(h.n, q);
      if (sgn(dp) >= 0) out.push_back(p);
      if ((sgn(dp) > 0 && sgn(dq) < 0) || (sgn(dp) < 0 && sgn(dq) > 0)) {
        const Q t = dp / (dp - dq);
        QVector x(p.size());
        for (std::size_t c = 0; c < p.size(); ++c) x[c] = p[c] + t * (q[c] - p[c]);
        out.push_back(std::move(x));
      }
    }
    poly = std::move(out);
    if (poly.empty()) return false;
  }
  for (const Row& h : halfspaces) {
    if (std::all_of(poly.begin(), poly.end(),
                    [&](const QVector& v) { return dot(h.n, v) == h.c; })) {
      return false;
    }
  }
  return true;
}

QVector qvec(std::initializer_list<double> xs) {
  QVector v;
  for (double x : xs) v.push_back(to_rational(x));
  return v;
}

// The halfspaces of the convex pieces of a part translated by `at`.
std::vector<std::vector<Row>> halfspaces_2d(const std::vector<ConvexPolygon2>& pieces,
                                            const QVector& at) {
  std::vector<std::vector<Row>> out;
  for (const ConvexPolygon2& piece : pieces) {
    std::vector<Row> rows;
    const std::size_t m = piece.vertices.size();
    for (std::size_t e = 0; e < m; ++e) {
      // Counterclockwise: inside is left of v_e -> v_e+1, n = (dy, -dx) points outwards.
      const QPoint2& p = piece.vertices[e];
      const QPoint2& q = piece.vertices[(e + 1) % m];
      const QVector n{q.y - p.y, p.x - q.x};
      const QVector v{p.x + at[0], p.y + at[1]};
      rows.push_back({n, dot(n, v), Q(1)});
    }
    out.push_back(std::move(rows));
  }
  return out;
}

std::vector<std::vector<Row>> halfspaces_3d(const std::vector<ConvexPolyhedron3>& pieces,
                                            const QVector& at) {
  std::vector<std::vector<Row>> out;
  for (const ConvexPolyhedron3& piece : pieces) {
    std::vector<Row> rows;
    for (std::size_t f = 0; f < piece.normals.size(); ++f) {
      const QPoint3& n = piece.normals[f];
      const QVector nv{n.x, n.y, n.z};
      rows.push_back({nv, piece.offsets[f] + dot(nv, at), Q(1)});
    }
    out.push_back(std::move(rows));
  }
  return out;
}

bool meets_any(const std::vector<QVector>& poly, const std::vector<std::vector<Row>>& pieces) {
  return std::any_of(pieces.begin(), pieces.end(),
                     [&](const std::vector<Row>& h) { return polygon_meets_open(poly, h); });
}

// The boundary features of `part` (translated by `at`) inside the other part's open pieces.
void features_2d(const Part& part, int index, const QVector& at,
                 const std::vector<std::vector<Row>>& other, std::vector<OverlapFeature>& out) {
  int edge = 0, found = 0;
  for (const Polygon2& region : part.regions) {
    std::vector<const std::vector<Vec2>*> rings{&region.outer};
    for (const auto& h : region.holes) rings.push_back(&h);
    for (const std::vector<Vec2>* ring : rings) {
      for (std::size_t e = 0; e < ring->size(); ++e, ++edge) {
        const Vec2& u = (*ring)[e];
        const Vec2& v = (*ring)[(e + 1) % ring->size()];
        QVector a = qvec({u.x, u.y}), b = qvec({v.x, v.y});
        for (int c = 0; c < 2; ++c) {
          a[c] += at[c];
          b[c] += at[c];
        }
        if (!meets_any({a, b}, other)) continue;
        out.push_back({index, "edge", edge, -1, {{u.x, u.y}, {v.x, v.y}}});
        if (++found == kMaxFeatures) return;
      }
    }
  }
}

void features_3d(const Part& part, const std::vector<ConvexPolyhedron3>& own, int index,
                 const QVector& at, const std::vector<ConvexPolyhedron3>& other_pieces,
                 const QVector& other_at, const std::vector<int>* triangle_faces,
                 std::vector<OverlapFeature>& out) {
  int found = 0;
  const std::vector<std::vector<Row>> other = halfspaces_3d(other_pieces, other_at);
  auto moved = [&](const std::vector<Vec3>& pts) {
    std::vector<QVector> poly;
    for (const Vec3& p : pts) {
      poly.push_back(
          {to_rational(p.x) + at[0], to_rational(p.y) + at[1], to_rational(p.z) + at[2]});
    }
    return poly;
  };
  auto points = [](const std::vector<Vec3>& pts) {
    std::vector<std::vector<double>> xyz;
    for (const Vec3& p : pts) xyz.push_back({p.x, p.y, p.z});
    return xyz;
  };
  switch (part.kind) {
    case GeometryKind::kMesh:
      for (std::size_t t = 0; t < part.mesh.triangles.size() && found < kMaxFeatures; ++t) {
        const auto& tri = part.mesh.triangles[t];
        const std::vector<Vec3> pts{part.mesh.vertices[tri[0]], part.mesh.vertices[tri[1]],
                                    part.mesh.vertices[tri[2]]};
        if (!meets_any(moved(pts), other)) continue;
        out.push_back({index, "triangle", static_cast<int>(t),
                       triangle_faces != nullptr ? (*triangle_faces)[t] : -1, points(pts)});
        ++found;
      }
      break;
    case GeometryKind::kBoxes:
      for (std::size_t b = 0; b < part.boxes3.size() && found < kMaxFeatures; ++b) {
        const Box3& box = part.boxes3[b];
        const double lo[3] = {box.min.x, box.min.y, box.min.z};
        const double hi[3] = {box.max.x, box.max.y, box.max.z};
        for (int f = 0; f < 6 && found < kMaxFeatures; ++f) {
          const int axis = f / 2;
          const int u = (axis + 1) % 3, v = (axis + 2) % 3;
          std::vector<Vec3> pts;
          for (int corner = 0; corner < 4; ++corner) {
            double c[3];
            c[axis] = f % 2 == 0 ? lo[axis] : hi[axis];
            c[u] = (corner == 1 || corner == 2) ? hi[u] : lo[u];
            c[v] = corner >= 2 ? hi[v] : lo[v];
            pts.push_back({c[0], c[1], c[2]});
          }
          if (!meets_any(moved(pts), other)) continue;
          out.push_back({index, "box_face", static_cast<int>(6 * b + f), -1, points(pts)});
          ++found;
        }
      }
      break;
    default:
      // Convex pieces: a piece whose interior meets the other part's, exactly: the relative
      // position strictly inside the obstacle piece of the two convex pieces.
      for (std::size_t p = 0; p < own.size() && found < kMaxFeatures; ++p) {
        const QPoint3 x{at[0] - other_at[0], at[1] - other_at[1], at[2] - other_at[2]};
        for (const ConvexPolyhedron3& piece : other_pieces) {
          const ObstaclePiece3 co = obstacle_piece_3d(piece, own[p]);
          bool inside = true;
          for (std::size_t f = 0; f < co.normals.size() && inside; ++f) {
            const QPoint3& n = co.normals[f];
            inside = n.x * x.x + n.y * x.y + n.z * x.z < co.offsets[f];
          }
          if (!inside) continue;
          std::vector<std::vector<double>> pts;
          if (p < part.convex_pieces.size()) {
            for (const Vec3& v : part.convex_pieces[p].vertices) pts.push_back({v.x, v.y, v.z});
          }
          out.push_back({index, "piece", static_cast<int>(p), -1, std::move(pts)});
          ++found;
          break;
        }
      }
      break;
  }
}

// --- The driver, shared by 2D and 3D.

struct Geo2 {
  static constexpr int kDim = 2;
  using Scene = Scene2;
  using Pieces = Pieces2;
  static Scene2 scene_at(const Scene2& base, const std::vector<double>& tol,
                         const QueryOptions& o) {
    Scene2 sc;
    sc.k = base.k;
    sc.pieces = base.pieces;
    sc.fixed = base.fixed;
    sc.tolerance = base.tolerance;
    sc.pair_tolerance = tol;
    sc.pair_clearance = base.pair_clearance;
    sc.per_piece = true;
    add_pair_spaces_2d(sc, build_tick(o));
    return sc;
  }
  static QueryResult sequence(const Assembly& a, const Scene2& sc, const QueryOptions& o) {
    return sequence_2d(a, sc, o);
  }
  static std::string verify(const Scene2& sc, const QueryResult& r) {
    return verify_plan_2d(sc, r);
  }
  static void features(const Assembly& a, const Scene2& base, int i, int j, const QVector& pi,
                       const QVector& pj, std::vector<OverlapFeature>& out) {
    features_2d(a.parts[i], i, pi, halfspaces_2d(base.pieces[j], pj), out);
    features_2d(a.parts[j], j, pj, halfspaces_2d(base.pieces[i], pi), out);
  }
};

struct Geo3 {
  static constexpr int kDim = 3;
  using Scene = Scene3;
  using Pieces = Pieces3;
  static Scene3 scene_at(const Scene3& base, const std::vector<double>& tol,
                         const QueryOptions& o) {
    Scene3 sc;
    sc.k = base.k;
    sc.pieces = base.pieces;
    sc.fixed = base.fixed;
    sc.root = base.root;
    sc.offset = base.offset;
    sc.cache = std::make_shared<FloorgraphCache>();
    sc.cache->k = sc.k;
    sc.cache->pairs.resize(static_cast<std::size_t>(sc.k) * (sc.k - 1) / 2);
    sc.tolerance = base.tolerance;
    sc.root_tolerance = std::make_shared<const std::vector<double>>(tol);
    sc.root_clearance = base.root_clearance;
    sc.lazy = std::make_shared<LazyObstacles3>(
        sc.pieces, tol, base.tolerance,
        base.root_clearance ? *base.root_clearance : std::vector<double>{});
    sc.pairs_built = false;
    sc.build_tick = build_tick_3d(o);
    return sc;
  }
  static QueryResult sequence(const Assembly& a, const Scene3& sc, const QueryOptions& o) {
    return sequence_3d(a, sc, o);
  }
  static std::string verify(const Scene3& sc, const QueryResult& r) {
    return verify_plan_3d(sc, r);
  }
  static void features(const Assembly& a, const Scene3& base, int i, int j, const QVector& pi,
                       const QVector& pj, std::vector<OverlapFeature>& out) {
    // The B-rep faces of a CAD file's triangles, where the adapter gave them.
    auto faces = [&](int p) -> const std::vector<int>* {
      if (!a.cad || static_cast<std::size_t>(p) >= a.cad->triangle_faces.size()) return nullptr;
      const std::vector<int>& f = a.cad->triangle_faces[p];
      return f.size() == a.parts[p].mesh.triangles.size() && !f.empty() ? &f : nullptr;
    };
    features_3d(a.parts[i], base.pieces[i], i, pi, base.pieces[j], pj, faces(i), out);
    features_3d(a.parts[j], base.pieces[j], j, pj, base.pieces[i], pi, faces(j), out);
  }
};

std::vector<double> unit_direction(const QVector& n) {
  double len = 0.0;
  std::vector<double> out;
  for (const Q& x : n) {
    out.push_back(to_double(x));
    len += out.back() * out.back();
  }
  len = std::sqrt(len);
  for (double& x : out) x = len > 0.0 ? x / len : 0.0;
  return out;
}

template <class Geo>
QueryResult overlap_query(const Assembly& a, const typename Geo::Scene& base,
                          const QueryOptions& opt) {
  const auto t0 = Clock::now();
  const int k = base.k;
  const double bound = opt.max_overlap >= 0.0 ? opt.max_overlap : default_max_overlap(a);
  if (!std::isfinite(bound)) throw std::invalid_argument("max_overlap must be finite");
  std::vector<double> own;
  for (int i = 0; i < k; ++i) {
    for (int j = i + 1; j < k; ++j) own.push_back(base.tolerance_of(i, j));
  }
  const std::vector<char> allowed = pair_overlap_allowed(a);

  QueryStats stats;
  OverlapSummary summary;
  summary.bound = bound;

  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  // One exact decision: the sequence query, every contact of an allowed pair relaxed by
  // max(own, eps).
  auto decide_among = [&](const std::vector<char>& relax, double eps, std::vector<double>& tol) {
    tol = own;
    for (std::size_t p = 0; p < tol.size(); ++p) {
      if (relax[p]) tol[p] = std::max(tol[p], eps);
    }
    QueryOptions o = opt;
    o.query = Query::kSequence;
    if (opt.progress) {
      // The statistics of all the searches so far, as a disassembly reports them.
      o.progress = [&](const QueryStats& now) {
        QueryStats sum = add_stats(stats, now);
        sum.seconds = elapsed();
        return opt.progress(sum);
      };
    }
    QueryResult r;
    if (opt.time_limit > 0.0) {
      o.time_limit = opt.time_limit - elapsed();
      if (o.time_limit <= 0.0) {
        r.verdict = Verdict::kUndecided;
        r.reason = "time_limit";
        return r;
      }
    }
    try {
      const typename Geo::Scene sc = Geo::scene_at(base, tol, o);
      r = Geo::sequence(a, sc, o);
      if (!r.plan.steps.empty()) {
        const std::string problem = Geo::verify(sc, r);
        if (!problem.empty()) {
          throw InternalError("the plan failed its independent verification: " + problem);
        }
        r.verified = true;
      }
    } catch (const BuildStopped& stopped) {
      r = QueryResult{};
      r.verdict = Verdict::kUndecided;
      r.reason = stopped.reason;
    }
    stats = add_stats(stats, r.stats);
    ++summary.searches;
    return r;
  };
  auto decide = [&](double eps, std::vector<double>& tol) {
    return decide_among(allowed, eps, tol);
  };
  auto finish = [&](QueryResult& out) {
    out.query = Query::kOverlap;
    out.stats = stats;
    out.stats.seconds = elapsed();
    out.stats.subproblems = 0;  // summed over the searches it means nothing; `searches` counts
    out.overlap = summary;
    out.axis_blocking.clear();
    return out;
  };

  typename Geo::Pieces pieces(base);
  // What a plan needs of every allowed pair that it moves into its obstacle.
  auto needs = [&](const QueryResult& r) {
    const auto pos = plan_positions(r.plan, k, Geo::kDim);
    std::vector<std::optional<PairNeed>> out(own.size());
    for (int i = 0, p = 0; i < k; ++i) {
      for (int j = i + 1; j < k; ++j, ++p) {
        if (!allowed[p]) continue;
        const std::vector<Segment> segs = pair_segments(pos, i, j, Geo::kDim);
        if (segs.empty() || !pieces.enters(i, j, segs)) continue;
        out[p] = pair_need(pieces.rows(i, j), segs, to_rational(own[p]));
      }
    }
    return out;
  };
  // The smallest double t with which the plan is valid for every pair.
  auto largest = [&](const std::vector<std::optional<PairNeed>>& nd) {
    double m = 0.0;
    for (std::size_t p = 0; p < nd.size(); ++p) {
      if (nd[p] && nd[p]->need > to_rational(own[p])) m = std::max(m, to_double_up(nd[p]->need));
    }
    return m;
  };

  std::vector<double> tol;
  QueryResult first = decide(0.0, tol);
  if (first.verdict == Verdict::kSeparable) {
    summary.found = true;
    summary.minimal = true;
    return finish(first);
  }
  if (first.verdict == Verdict::kUndecided) return finish(first);
  if (std::none_of(allowed.begin(), allowed.end(), [](char c) { return c != 0; })) {
    // No pair may overlap ("overlap": false, clearances): relaxing changes nothing, and the
    // first search is the proof for every depth.
    summary.lower = bound;
    QueryResult out;
    out.verdict = Verdict::kNotSeparable;
    return finish(out);
  }

  // Depths are multiples i * unit of the grid (overlap_unit), up to the bound rounded down
  // to it. Upwards from 2^18 units (about 2^-12 of the bound), doubling (searches with little
  // overlap are small), then the bound itself; then halving the bracket (lo, hi] of grid
  // indices down to adjacent ones.
  const double unit = bound > 0.0 ? overlap_unit(bound) : 0.0;
  const std::int64_t top = bound > 0.0 ? static_cast<std::int64_t>(std::floor(bound / unit)) : 0;
  summary.resolution = unit;
  // The grid index of the smallest grid depth with which a plan of these needs stays valid.
  auto index_of = [&](const std::vector<std::optional<PairNeed>>& nd) {
    const Q u = to_rational(unit);
    std::int64_t m = 0;
    for (std::size_t p = 0; p < nd.size(); ++p) {
      if (!nd[p] || !(nd[p]->need > to_rational(own[p]))) continue;
      const Q steps = nd[p]->need / u;
      mpz_class c;
      mpz_cdiv_q(c.get_mpz_t(), steps.get_num_mpz_t(), steps.get_den_mpz_t());
      m = std::max<std::int64_t>(m, c.get_si());
    }
    return m;
  };
  // The least grid index in (lo, top] at which the pairs of `relax` separate: doubling from
  // `from` until a search finds a plan (or the bound is reached), then halving the bracket
  // (lo, hi] down to adjacent indices; a plan found lowers hi to what it needs (index_of).
  // stopped: the reason when a limit ended it (a plan found before stays the answer).
  struct Bracket {
    std::int64_t lo = 0, hi = 0;
    std::optional<QueryResult> plan;
    std::vector<std::optional<PairNeed>> needs;
    std::string stopped;
  };
  auto bracket = [&](const std::vector<char>& relax, std::int64_t lo, std::int64_t from) {
    Bracket br;
    br.lo = lo;
    auto found = [&](QueryResult r, std::int64_t at) {
      br.needs = needs(r);
      br.hi = std::min(at, index_of(br.needs));
      br.plan = std::move(r);
    };
    for (std::int64_t i = from;; i = std::min(2 * i, top)) {
      QueryResult r = decide_among(relax, static_cast<double>(i) * unit, tol);
      if (r.verdict == Verdict::kSeparable) {
        found(std::move(r), i);
        break;
      }
      if (r.verdict == Verdict::kUndecided) {
        br.stopped = r.reason;
        return br;
      }
      br.lo = i;
      if (i >= top) return br;
    }
    while (br.hi - br.lo > 1) {
      const std::int64_t mid = br.lo + (br.hi - br.lo) / 2;
      QueryResult r = decide_among(relax, static_cast<double>(mid) * unit, tol);
      if (r.verdict == Verdict::kUndecided) {
        br.stopped = r.reason;
        break;
      }
      if (r.verdict == Verdict::kNotSeparable) {
        br.lo = mid;
      } else {
        found(std::move(r), mid);
      }
    }
    return br;
  };

  // Depths are multiples i * unit of the grid (overlap_unit), up to the bound rounded down to
  // it, upwards from 2^18 units (about 2^-12 of the bound): searches with little overlap are
  // small.
  Bracket first_bracket;
  if (top > 0)
    first_bracket = bracket(allowed, 0, std::min<std::int64_t>(top, std::int64_t{1} << 18));
  if (!first_bracket.plan) {
    // None within the bound (proven when the last search reached it) or a limit.
    summary.lower = static_cast<double>(first_bracket.lo) * unit;
    QueryResult out;
    out.verdict = first_bracket.stopped.empty() ? Verdict::kNotSeparable : Verdict::kUndecided;
    out.reason = first_bracket.stopped;
    return finish(out);
  }
  const std::int64_t lo = first_bracket.lo, hi = first_bracket.hi;
  std::optional<QueryResult> best = std::move(first_bracket.plan);
  std::vector<std::optional<PairNeed>> best_needs = std::move(first_bracket.needs);
  const double hi_depth = static_cast<double>(hi) * unit;

  // Fewer pairs: the search may use the overlap on every allowed pair, and a plan found by
  // depth-first search uses it where it need not. Each pair the plan overlaps is tried without
  // its overlap (the others kept at hi), the smallest first; a plan found so is taken, and only
  // the pairs it overlaps stay candidates. A locally minimal set of overlapping pairs.
  {
    std::vector<char> relax(own.size(), 0);
    auto overlapping = [&](const std::vector<std::optional<PairNeed>>& nd) {
      std::vector<std::pair<Q, std::size_t>> order;
      std::fill(relax.begin(), relax.end(), 0);
      for (std::size_t p = 0; p < nd.size(); ++p) {
        if (nd[p] && nd[p]->need > to_rational(own[p])) {
          relax[p] = 1;
          order.emplace_back(nd[p]->need, p);
        }
      }
      std::sort(order.begin(), order.end());
      return order;
    };
    std::vector<std::pair<Q, std::size_t>> order = overlapping(best_needs);
    std::vector<char> kept(own.size(), 0);
    while (!order.empty()) {
      const std::size_t p = order.front().second;
      order.erase(order.begin());
      if (kept[p] || !relax[p]) continue;
      std::vector<char> without = relax;
      without[p] = 0;
      QueryResult r = decide_among(without, hi_depth, tol);
      if (r.verdict == Verdict::kUndecided) break;
      if (r.verdict == Verdict::kNotSeparable) {
        kept[p] = 1;
        continue;
      }
      best_needs = needs(r);
      best = std::move(r);
      order = overlapping(best_needs);
      // Pairs found necessary stay so: dropping others only removes options.
      order.erase(std::remove_if(order.begin(), order.end(),
                                 [&](const auto& e) { return kept[e.second] != 0; }),
                  order.end());
    }
  }

  const double least = largest(best_needs);  // the proven least deepest contact (to the grid)

  // The smallest total: the plan above keeps the deepest contact least, spreading the overlap
  // over as many contacts as that takes (a bolt between two walls of a notch too narrow by d
  // enters both by d / 2, and something else may have to give way for it). One pair alone,
  // with as much depth as it needs, can need less in all (the bolt against one wall, by d).
  // Each overlapping pair (at most 4, the deepest first) is searched alone, bisected as above;
  // the plan with the smallest sum of contact depths is the answer.
  auto total_of = [&](const std::vector<std::optional<PairNeed>>& nd) {
    Q sum = 0;
    for (const auto& x : nd) {
      if (!x) continue;
      for (const Contact& c : x->contacts) sum += c.depth;
    }
    return sum;
  };
  {
    std::vector<std::pair<Q, std::size_t>> alone;
    for (std::size_t p = 0; p < best_needs.size(); ++p) {
      if (best_needs[p] && !best_needs[p]->contacts.empty()) {
        alone.emplace_back(-best_needs[p]->need, p);
      }
    }
    std::sort(alone.begin(), alone.end());
    if (alone.size() > 4) alone.resize(4);
    Q best_total = total_of(best_needs);
    bool limited = false;
    for (const auto& [neg, p] : alone) {
      if (limited || alone.size() < 2) break;
      std::vector<char> only(own.size(), 0);
      only[p] = 1;
      // hi - 1 fails with every pair relaxed: alone it fails too.
      Bracket br = bracket(only, hi - 1, std::min(top, 2 * hi));
      limited = !br.stopped.empty();
      std::optional<QueryResult>& plan = br.plan;
      if (!plan) continue;
      std::vector<std::optional<PairNeed>>& nd = br.needs;
      const Q t = total_of(nd);
      if (t < best_total) {
        best_total = t;
        best_needs = std::move(nd);
        best = std::move(*plan);
      }
    }
  }

  // The answer: the best plan, verified again with every pair at what it needs (or its own
  // tolerance), then its contacts and features.
  QueryResult out = std::move(*best);
  std::vector<double> final_tol = own;
  for (std::size_t p = 0; p < own.size(); ++p) {
    if (best_needs[p] && best_needs[p]->need > to_rational(own[p])) {
      final_tol[p] = to_double_up(best_needs[p]->need);
    }
  }
  {
    QueryOptions o = opt;
    o.time_limit = 0.0;
    o.progress = nullptr;
    o.max_memory = 0;
    const typename Geo::Scene sc = Geo::scene_at(base, final_tol, o);
    const std::string problem = Geo::verify(sc, out);
    if (!problem.empty()) {
      throw InternalError("the overlap plan failed its verification at its depths: " + problem);
    }
  }
  summary.found = true;
  summary.lower = static_cast<double>(lo) * unit;
  summary.contact_max = largest(best_needs);
  summary.least_contact_max = least;
  summary.minimal = hi - lo <= 1;
  const auto pos = plan_positions(out.plan, k, Geo::kDim);
  for (int i = 0, p = 0; i < k; ++i) {
    for (int j = i + 1; j < k; ++j, ++p) {
      if (!best_needs[p] || best_needs[p]->contacts.empty()) continue;
      const PairNeed& nd = *best_needs[p];
      PairOverlap po;
      po.a = i;
      po.b = j;
      Q amount = 0;
      for (const Contact& c : nd.contacts) {
        amount += c.depth;
        po.contacts.push_back({to_double_up(c.depth), c.step, unit_direction(c.n)});
      }
      std::sort(po.contacts.begin(), po.contacts.end(),
                [](const OverlapContact& x, const OverlapContact& y) { return x.depth > y.depth; });
      po.amount = to_double_up(amount);
      po.step = nd.deepest.step;
      QVector pi = pos[po.step][i], pj = pos[po.step][j];
      for (int c = 0; c < Geo::kDim; ++c) {
        pi[c] += nd.deepest.tau * (pos[po.step + 1][i][c] - pos[po.step][i][c]);
        pj[c] += nd.deepest.tau * (pos[po.step + 1][j][c] - pos[po.step][j][c]);
      }
      Geo::features(a, base, i, j, pi, pj, po.features);
      summary.total += po.amount;
      summary.max = std::max(summary.max, po.amount);
      summary.pairs.push_back(std::move(po));
    }
  }
  out.verdict = Verdict::kNotSeparable;
  out.reason.clear();
  out.verified = true;
  return finish(out);
}

}  // namespace

MaxMin max_min_on_unit(const std::vector<std::pair<Q, Q>>& lines) {
  if (lines.empty()) throw InternalError("max_min_on_unit: no lines");
  Q t = 0;
  for (;;) {
    // The lowest line at t, the smallest slope among equals (the lowest just right of t).
    std::size_t low = 0;
    Q v = lines[0].first + lines[0].second * t;
    for (std::size_t k = 1; k < lines.size(); ++k) {
      const Q f = lines[k].first + lines[k].second * t;
      if (f < v || (f == v && lines[k].second < lines[low].second)) {
        v = f;
        low = k;
      }
    }
    const Q& slope = lines[low].second;
    if (sgn(slope) <= 0) return {v, t, low};
    // Rising: the first line of a smaller slope to cross it on the right.
    std::optional<Q> next;
    for (const auto& [alpha, beta] : lines) {
      if (!(beta < slope)) continue;
      const Q f = alpha + beta * t;
      const Q cross = t + (f - v) / (slope - beta);
      if (!next || cross < *next) next = cross;
    }
    if (!next || *next >= 1) {
      std::size_t at = 0;
      Q at1 = lines[0].first + lines[0].second;
      for (std::size_t k = 1; k < lines.size(); ++k) {
        const Q f = lines[k].first + lines[k].second;
        if (f < at1) {
          at1 = f;
          at = k;
        }
      }
      return {at1, Q(1), at};
    }
    t = *next;
  }
}

double default_max_overlap(const Assembly& a) {
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  auto add = [&](double x, double y, double z) {
    const double c[3] = {x, y, z};
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], c[d]);
      hi[d] = std::max(hi[d], c[d]);
    }
  };
  for (const Part& p : a.parts) {
    for (const Polygon2& r : p.regions) {
      for (const Vec2& v : r.outer) add(v.x, v.y, 0.0);
    }
    for (const Vec3& v : p.mesh.vertices) add(v.x, v.y, v.z);
    for (const Box3& b : p.boxes3) {
      add(b.min.x, b.min.y, b.min.z);
      add(b.max.x, b.max.y, b.max.z);
    }
    for (const ConvexPiece3& c : p.convex_pieces) {
      for (const Vec3& v : c.vertices) add(v.x, v.y, v.z);
    }
  }
  double extent = 0.0;
  for (int d = 0; d < 3; ++d) {
    if (hi[d] >= lo[d]) extent = std::max(extent, hi[d] - lo[d]);
  }
  return extent > 0.0 && std::isfinite(extent) ? extent / 20 : 1.0;
}

QueryResult overlap_2d(const Assembly& a, const Scene2& scene, const QueryOptions& options) {
  return overlap_query<Geo2>(a, scene, options);
}

QueryResult overlap_3d(const Assembly& a, const Scene3& scene, const QueryOptions& options) {
  return overlap_query<Geo3>(a, scene, options);
}

}  // namespace tsep::detail
