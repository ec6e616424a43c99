// Separating directions of 3D pairs as complements of open cones, and the vertices of their
// arrangement on the sphere. Exact: every sign is an integer computation (64/128-bit when the
// coordinates fit, else GMP); doubles only cull candidates that are far apart.
#include "cspace/separate_3d.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <tuple>

#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

QPoint3 cross(const QPoint3& a, const QPoint3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
QPoint3 neg(const QPoint3& a) { return {-a.x, -a.y, -a.z}; }
Q dotq(const QPoint3& a, const QPoint3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
bool is_zero(const QPoint3& a) { return sgn(a.x) == 0 && sgn(a.y) == 0 && sgn(a.z) == 0; }
bool same(const QPoint3& a, const QPoint3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

__extension__ typedef __int128 Int128;  // GCC and Clang: exact products of 62-bit integers

int sign_dot(const Dir3& a, const Dir3& b) {
  if (a.small && b.small) {
    const Int128 s = static_cast<Int128>(a.i[0]) * b.i[0] + static_cast<Int128>(a.i[1]) * b.i[1] +
                     static_cast<Int128>(a.i[2]) * b.i[2];
    return s > 0 ? 1 : (s < 0 ? -1 : 0);
  }
  return sgn(dotq(a.q, b.q));
}
int sign_dot(const Dir3& a, const QPoint3& b) { return sgn(dotq(a.q, b)); }

Dir3 negate(const Dir3& d) {
  Dir3 r = d;
  r.q = neg(d.q);
  for (int c = 0; c < 3; ++c) {
    r.i[c] = -d.i[c];
    r.unit[c] = -d.unit[c];
  }
  return r;
}

// Sign of the triple product (a x b).c.
int triple(const QPoint3& a, const QPoint3& b, const QPoint3& c) {
  return sgn(dotq(cross(a, b), c));
}

// Whether r (in the plane of the arc) lies on the closed arc.
bool on_arc(const SphereArc3& a, const QPoint3& r) {
  return sign_dot(a.normal, r) == 0 && triple(a.from.q, r, a.normal.q) >= 0 &&
         triple(r, a.to.q, a.normal.q) >= 0;
}

SphereArc3 make_arc(const QPoint3& from, const QPoint3& to) {
  return {make_dir3(from), make_dir3(to), make_dir3(cross(from, to))};
}

double dotd(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
std::array<double, 3> normalized(std::array<double, 3> v) {
  const double n = std::sqrt(dotd(v, v));
  if (n > 0) {
    for (double& c : v) c /= n;
  }
  return v;
}

// The cone {n.w > 0 for every n} of at least one inward normal, with its arcs and cap.
BlockingCone3 cone_from_normals(const std::vector<QPoint3>& ns) {
  BlockingCone3 cone;
  for (const QPoint3& n : ns) cone.normals.push_back(make_dir3(n));
  if (ns.size() == 1) {
    // A half-space: its circle through four points.
    const QPoint3& b = ns[0];
    const Q ax = abs(b.x), ay = abs(b.y), az = abs(b.z);
    const QPoint3 e = (ax <= ay && ax <= az)   ? QPoint3{Q(1), Q(0), Q(0)}
                      : (ay <= ax && ay <= az) ? QPoint3{Q(0), Q(1), Q(0)}
                                               : QPoint3{Q(0), Q(0), Q(1)};
    const QPoint3 e1 = cross(b, e);
    const QPoint3 e2 = cross(b, e1);
    cone.arcs = {make_arc(e1, e2), make_arc(e2, neg(e1)), make_arc(neg(e1), neg(e2)),
                 make_arc(neg(e2), e1)};
    cone.center = cone.normals[0].unit;
    cone.cos_radius = 0.0;
    return cone;
  }
  if (ns.size() == 2) {
    // A wedge: two half-circles from the edge line L to -L, each through its middle point.
    const QPoint3 line = cross(ns[0], ns[1]);
    if (is_zero(line)) throw InternalError("blocking cone: two parallel facets");
    for (int f = 0; f < 2; ++f) {
      QPoint3 m = cross(ns[f], line);
      if (sgn(dotq(ns[1 - f], m)) < 0) m = neg(m);
      cone.arcs.push_back(make_arc(line, m));
      cone.arcs.push_back(make_arc(m, neg(line)));
    }
    const auto& u0 = cone.normals[0].unit;
    const auto& u1 = cone.normals[1].unit;
    cone.center = normalized({u0[0] + u1[0], u0[1] + u1[1], u0[2] + u1[2]});
    cone.cos_radius = 0.0;
    return cone;
  }
  // A pointed cone: on every facet plane, its two extreme rays (where other facets meet it).
  auto in_closed = [&](const QPoint3& r) {
    return std::all_of(ns.begin(), ns.end(),
                       [&](const QPoint3& n) { return sgn(dotq(n, r)) >= 0; });
  };
  std::vector<QPoint3> all_rays;
  for (std::size_t f = 0; f < ns.size(); ++f) {
    std::vector<QPoint3> rays;
    for (std::size_t g = 0; g < ns.size(); ++g) {
      if (g == f) continue;
      QPoint3 r = cross(ns[f], ns[g]);
      if (is_zero(r)) continue;
      if (!in_closed(r)) r = neg(r);
      if (!in_closed(r)) continue;
      r = make_dir3(r).q;
      if (std::none_of(rays.begin(), rays.end(), [&](const QPoint3& s) { return same(s, r); })) {
        rays.push_back(r);
      }
    }
    const QPoint3& b = ns[f];
    const QPoint3* first = nullptr;
    const QPoint3* last = nullptr;
    for (const QPoint3& r : rays) {
      if (std::all_of(rays.begin(), rays.end(),
                      [&](const QPoint3& s) { return triple(r, s, b) >= 0; })) {
        first = &r;
      }
      if (std::all_of(rays.begin(), rays.end(),
                      [&](const QPoint3& s) { return triple(s, r, b) >= 0; })) {
        last = &r;
      }
    }
    if (first == nullptr || last == nullptr || same(*first, *last)) {
      throw InternalError("blocking cone: a facet without two extreme rays");
    }
    cone.arcs.push_back(make_arc(*first, *last));
    all_rays.push_back(*first);
    all_rays.push_back(*last);
  }
  std::array<double, 3> c{0, 0, 0};
  for (const QPoint3& r : all_rays) {
    const auto u = make_dir3(r).unit;
    for (int k = 0; k < 3; ++k) c[k] += u[k];
  }
  cone.center = normalized(c);
  double cos_r = 1.0;
  for (const QPoint3& r : all_rays) cos_r = std::min(cos_r, dotd(cone.center, make_dir3(r).unit));
  // Only a cap of at most a hemisphere is convex (and so contains the cone); margins for the
  // rounding of the doubles.
  cone.cos_radius = cos_r > 1e-6 ? cos_r - 1e-9 : -2.0;
  return cone;
}

// The inward facet normals of the cone over a convex piece seen from outside it: the planes
// through the origin and two vertex rays with every vertex on one side.
std::vector<QPoint3> hull_cone_normals(const std::vector<QPoint3>& vs) {
  std::vector<QPoint3> out;
  for (std::size_t a = 0; a < vs.size(); ++a) {
    for (std::size_t b = a + 1; b < vs.size(); ++b) {
      QPoint3 n = cross(vs[a], vs[b]);
      if (is_zero(n)) continue;
      int lo = 0, hi = 0;
      for (const QPoint3& v : vs) {
        const int s = sgn(dotq(n, v));
        lo = std::min(lo, s);
        hi = std::max(hi, s);
        if (lo < 0 && hi > 0) break;
      }
      if (lo < 0 && hi > 0) continue;
      if (lo < 0) n = neg(n);
      n = make_dir3(n).q;
      if (std::none_of(out.begin(), out.end(), [&](const QPoint3& m) { return same(m, n); })) {
        out.push_back(n);
      }
    }
  }
  return out;
}

using Key = std::tuple<Q, Q, Q>;
Key key_of(const QPoint3& p) { return {p.x, p.y, p.z}; }

// A total order of primitive integer directions (lexicographic), and equality.
bool dir_less(const Dir3& a, const Dir3& b) {
  if (a.small && b.small) return a.i < b.i;
  if (a.q.x != b.q.x) return a.q.x < b.q.x;
  if (a.q.y != b.q.y) return a.q.y < b.q.y;
  return a.q.z < b.q.z;
}
bool dir_equal(const Dir3& a, const Dir3& b) {
  if (a.small && b.small) return a.i == b.i;
  return same(a.q, b.q);
}

// |coordinates| < 2^30: products of three such numbers and their sums fit 128 bits.
bool tiny(const Dir3& d) {
  constexpr std::int64_t kTiny = std::int64_t{1} << 30;
  return d.small && std::all_of(d.i.begin(), d.i.end(),
                                [](std::int64_t c) { return c < kTiny && c > -kTiny; });
}

using I3 = std::array<std::int64_t, 3>;
using W3 = std::array<Int128, 3>;
W3 cross_w(const I3& a, const I3& b) {
  return {static_cast<Int128>(a[1]) * b[2] - static_cast<Int128>(a[2]) * b[1],
          static_cast<Int128>(a[2]) * b[0] - static_cast<Int128>(a[0]) * b[2],
          static_cast<Int128>(a[0]) * b[1] - static_cast<Int128>(a[1]) * b[0]};
}
int sign_w(Int128 v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

// Candidate points: 64-bit ones compactly (not yet primitive), the others exactly.
struct PointSet {
  std::vector<I3> small;
  std::vector<Dir3> big;
  void add(const Dir3& d) {
    if (d.small) {
      small.push_back(d.i);
    } else {
      big.push_back(d);
    }
  }
};

// The points where arcs a and b cross (on both, off their common circle), appended.
// all_tiny: every coordinate of both arcs' ends and normals is tiny().
void crossings(const SphereArc3& a, const SphereArc3& b, bool all_tiny, PointSet& out) {
  if (all_tiny) {
    // d = na x nb has |coordinates| < 2^61; (f x d).n < 3 * 2 * 2^30 * 2^61 * 2^30 < 2^124.
    const W3 dw = cross_w(a.normal.i, b.normal.i);
    if (dw[0] == 0 && dw[1] == 0 && dw[2] == 0) return;
    const I3 d{static_cast<std::int64_t>(dw[0]), static_cast<std::int64_t>(dw[1]),
               static_cast<std::int64_t>(dw[2])};
    auto on = [](const SphereArc3& arc, const I3& r) {
      // (from x r).n >= 0 and (r x to).n >= 0; r is in the arc's plane by construction.
      auto tri = [](const I3& u, const I3& v, const I3& n) {
        const I3 uu = u, vv = v;
        const Int128 c0 = static_cast<Int128>(uu[1]) * vv[2] - static_cast<Int128>(uu[2]) * vv[1];
        const Int128 c1 = static_cast<Int128>(uu[2]) * vv[0] - static_cast<Int128>(uu[0]) * vv[2];
        const Int128 c2 = static_cast<Int128>(uu[0]) * vv[1] - static_cast<Int128>(uu[1]) * vv[0];
        return sign_w(c0 * n[0] + c1 * n[1] + c2 * n[2]);
      };
      return tri(arc.from.i, r, arc.normal.i) >= 0 && tri(r, arc.to.i, arc.normal.i) >= 0;
    };
    for (int s = 0; s < 2; ++s) {
      const I3 r = s == 0 ? d : I3{-d[0], -d[1], -d[2]};
      if (on(a, r) && on(b, r)) {
        // Primitive: divided by the gcd of the coordinates.
        std::int64_t g = std::gcd(std::gcd(r[0], r[1]), r[2]);
        out.small.push_back({r[0] / g, r[1] / g, r[2] / g});
      }
    }
    return;
  }
  const QPoint3 d = cross(a.normal.q, b.normal.q);
  if (is_zero(d)) return;  // one circle: its crossings are arc ends, listed already
  for (const QPoint3& s : {d, neg(d)}) {
    if (on_arc(a, s) && on_arc(b, s)) out.add(make_dir3(s));
  }
}
}  // namespace

Dir3 negate_3d(const Dir3& d) { return negate(d); }

Dir3 make_dir3(const QPoint3& v) {
  if (is_zero(v)) throw InternalError("direction: the zero vector");
  const QVector p = primitive_integer_vector(QVector{v.x, v.y, v.z});
  Dir3 d;
  d.q = {p[0], p[1], p[2]};
  static const Q limit = Q(Z(1) << 62);
  d.small = true;
  for (int c = 0; c < 3; ++c) {
    if (abs(p[c]) >= limit) d.small = false;
  }
  if (d.small) {
    for (int c = 0; c < 3; ++c) d.i[c] = p[c].get_num().get_si();
  } else {
    d.i = {0, 0, 0};
  }
  d.unit = normalized({to_double(p[0]), to_double(p[1]), to_double(p[2])});
  return d;
}

std::vector<BlockingCone3> blocking_cones_3d(const PairSpace3& pair) {
  std::vector<BlockingCone3> out;
  std::map<std::vector<Key>, int> seen;
  for (const ObstaclePiece3& piece : pair.obstacle) {
    std::vector<QPoint3> normals;
    const bool origin_in = std::all_of(piece.offsets.begin(), piece.offsets.end(),
                                       [](const Q& c) { return sgn(c) >= 0; });
    if (origin_in) {
      // The origin on the piece's boundary: the interior of the tangent cone there, bounded by
      // the facets through the origin.
      for (std::size_t k = 0; k < piece.normals.size(); ++k) {
        if (sgn(piece.offsets[k]) == 0) normals.push_back(neg(piece.normals[k]));
      }
      if (normals.empty()) throw InternalError("blocking cone: the origin inside an obstacle");
    } else {
      normals = hull_cone_normals(piece.vertices);
    }
    std::vector<Key> key;
    for (const QPoint3& n : normals) key.push_back(key_of(n));
    std::sort(key.begin(), key.end());
    if (!seen.emplace(key, 0).second) continue;
    out.push_back(cone_from_normals(normals));
    if (!origin_in) {
      double d = std::numeric_limits<double>::infinity();
      for (const QPoint3& v : piece.vertices) {
        const std::array<double, 3> p{to_double(v.x), to_double(v.y), to_double(v.z)};
        d = std::min(d, std::sqrt(dotd(p, p)));
      }
      out.back().distance = d;
    }
  }
  return out;
}

bool ray_enters_obstacle_3d(const PairSpace3& pair, const QPoint3& u) {
  for (const ObstaclePiece3& piece : pair.obstacle) {
    // t (a_k.u) < c_k for every facet k, for some t > 0.
    Q lo = 0, hi = 0;
    bool bounded = false, empty = false;
    for (std::size_t k = 0; k < piece.normals.size() && !empty; ++k) {
      const Q d = dotq(piece.normals[k], u);
      const int s = sgn(d);
      if (s == 0) {
        empty = sgn(piece.offsets[k]) <= 0;
        continue;
      }
      const Q t = piece.offsets[k] / d;
      if (s > 0) {
        if (!bounded || t < hi) hi = t;
        bounded = true;
      } else if (t > lo) {
        lo = t;
      }
      empty = bounded && hi <= lo;
    }
    if (!empty) return true;
  }
  return false;
}

bool in_open_cone_3d(const BlockingCone3& cone, const Dir3& u) {
  if (cone.cos_radius > -2.0 && dotd(cone.center, u.unit) < cone.cos_radius - 1e-9) return false;
  return std::all_of(cone.normals.begin(), cone.normals.end(),
                     [&](const Dir3& n) { return sign_dot(n, u) > 0; });
}

bool separates_3d(const std::vector<BlockingCone3>& cones, const Dir3& u) {
  return std::none_of(cones.begin(), cones.end(),
                      [&](const BlockingCone3& c) { return in_open_cone_3d(c, u); });
}

std::vector<Dir3> arrangement_vertices_3d(const std::vector<const BlockingCone3*>& cones,
                                          const std::function<bool()>& stop) {
  // Every arc, and its negation, once each (cones of contacts share many arcs), oriented so
  // that the smaller end comes first.
  std::vector<SphereArc3> arcs;
  {
    std::vector<std::pair<Dir3, Dir3>> ends;
    for (const BlockingCone3* c : cones) {
      for (const SphereArc3& a : c->arcs) {
        for (const auto& [f, t] :
             {std::pair{a.from, a.to}, std::pair{negate(a.from), negate(a.to)}}) {
          if (dir_less(t, f)) {
            ends.emplace_back(t, f);
          } else {
            ends.emplace_back(f, t);
          }
        }
      }
    }
    std::sort(ends.begin(), ends.end(), [](const auto& a, const auto& b) {
      return dir_less(a.first, b.first) ||
             (!dir_less(b.first, a.first) && dir_less(a.second, b.second));
    });
    for (std::size_t e = 0; e < ends.size(); ++e) {
      if (e > 0 && dir_equal(ends[e].first, ends[e - 1].first) &&
          dir_equal(ends[e].second, ends[e - 1].second)) {
        continue;
      }
      arcs.push_back(
          {ends[e].first, ends[e].second, make_dir3(cross(ends[e].first.q, ends[e].second.q))});
    }
  }
  PointSet points;
  for (const SphereArc3& a : arcs) {
    points.add(a.from);
    points.add(a.to);
  }
  // Crossings. Two arcs can only cross in a grid cell (over [-1, 1]^3) that both pass near: each
  // arc is sampled along its length at half a cell's width, and every cell within half a cell
  // of a sample is its (a crossing point lies within a quarter cell of a sample of each arc, so
  // its own cell is one of both arcs'). Only arcs sharing a cell are compared, each pair once;
  // a cap test (each arc lies in the cap around its middle of half its angle) culls further.
  struct Cap {
    std::array<double, 3> center;
    double cos_radius, sin_radius;
    bool tiny;
  };
  constexpr int kGrid = 32;
  constexpr double kCell = 2.0 / kGrid;
  auto cell_of = [](double x) {
    return std::clamp(static_cast<int>(std::floor((x + 1.0) / kCell)), 0, kGrid - 1);
  };
  std::vector<Cap> caps(arcs.size());
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(kGrid) * kGrid * kGrid);
  std::vector<std::vector<int>> cells_of(arcs.size());
  for (std::size_t a = 0; a < arcs.size(); ++a) {
    const auto& f = arcs[a].from.unit;
    const auto& t = arcs[a].to.unit;
    Cap& cap = caps[a];
    cap.center = normalized({f[0] + t[0], f[1] + t[1], f[2] + t[2]});
    cap.cos_radius = std::min(dotd(cap.center, f), dotd(cap.center, t)) - 1e-9;
    cap.cos_radius = std::clamp(cap.cos_radius, -1.0, 1.0);
    cap.sin_radius = std::sqrt(std::max(0.0, 1.0 - cap.cos_radius * cap.cos_radius));
    cap.tiny = tiny(arcs[a].from) && tiny(arcs[a].to) && tiny(arcs[a].normal);
    // Samples by spherical interpolation from f to t (the arc is less than pi).
    const double angle = std::acos(std::clamp(dotd(f, t), -1.0, 1.0));
    const int n = std::max(1, static_cast<int>(std::ceil(angle / (0.5 * kCell))));
    std::vector<int>& mine = cells_of[a];
    for (int k = 0; k <= n; ++k) {
      const double w = static_cast<double>(k) / n;
      const double sa = std::sin((1.0 - w) * angle), sb = std::sin(w * angle);
      const double so = std::sin(angle);
      std::array<double, 3> p{};
      for (int c = 0; c < 3; ++c) {
        p[c] = so > 1e-12 ? (sa * f[c] + sb * t[c]) / so : f[c];
      }
      std::array<int, 3> lo{}, hi{};
      for (int c = 0; c < 3; ++c) {
        lo[c] = cell_of(p[c] - 0.5 * kCell - 1e-9);
        hi[c] = cell_of(p[c] + 0.5 * kCell + 1e-9);
      }
      for (int x = lo[0]; x <= hi[0]; ++x) {
        for (int y = lo[1]; y <= hi[1]; ++y) {
          for (int z = lo[2]; z <= hi[2]; ++z) mine.push_back((x * kGrid + y) * kGrid + z);
        }
      }
    }
    std::sort(mine.begin(), mine.end());
    mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
    for (int cell : mine) grid[cell].push_back(static_cast<int>(a));
  }
  std::vector<int> seen_by(arcs.size(), -1);
  long tested = 0;
  for (std::size_t a = 0; a < arcs.size(); ++a) {
    const Cap& ca = caps[a];
    for (int cell : cells_of[a]) {
      for (int b : grid[cell]) {
        if (b <= static_cast<int>(a) || seen_by[b] == static_cast<int>(a)) continue;
        seen_by[b] = static_cast<int>(a);
        const Cap& cb = caps[b];
        // cos(ra + rb), when ra + rb < pi (radii below pi / 2 each: sin(ra + rb) > 0 or the
        // sum is at least pi).
        const double cos_sum = ca.cos_radius * cb.cos_radius - ca.sin_radius * cb.sin_radius;
        const double sin_sum = ca.sin_radius * cb.cos_radius + ca.cos_radius * cb.sin_radius;
        if (sin_sum > 1e-9 && dotd(ca.center, cb.center) < cos_sum - 1e-9) continue;
        if ((++tested & 4095) == 0 && stop && stop()) return {};
        crossings(arcs[a], arcs[b], ca.tiny && cb.tiny, points);
      }
    }
  }
  std::sort(points.small.begin(), points.small.end());
  points.small.erase(std::unique(points.small.begin(), points.small.end()), points.small.end());
  std::vector<Dir3> out;
  out.reserve(points.small.size() + points.big.size());
  for (const I3& p : points.small) {
    Dir3 d;  // primitive already
    d.q = {Q(static_cast<long>(p[0])), Q(static_cast<long>(p[1])), Q(static_cast<long>(p[2]))};
    d.i = p;
    d.small = true;
    d.unit = normalized(
        {static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2])});
    out.push_back(std::move(d));
  }
  out.insert(out.end(), points.big.begin(), points.big.end());
  std::sort(out.begin(), out.end(), dir_less);
  out.erase(std::unique(out.begin(), out.end(), dir_equal), out.end());
  return out;
}

}  // namespace tsep::detail
