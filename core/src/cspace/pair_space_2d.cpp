// Pairwise configuration spaces of 2D parts (2.2.1, 3.2) in exact rational arithmetic.
//
// CO(i,j) = P_j (+) (-P_i) is kept as the union of the convex pieces A (+) (-B) over the convex
// pieces A of P_j and B of P_i. The forbidden placements are those where the open parts
// overlap, int P_j (+) (-int P_i), which is exactly the union of the open pieces (int A (+) B =
// int(A (+) B) for convex bodies, and a point on a piece boundary inside a part can be pushed
// into a piece together with its partner by one small common shift). separate(i,j), the
// directions whose ray from the origin never enters that union, is the complement on the
// circle of one open cone per piece: a union of closed arcs. Every decision is the exact sign
// of a rational expression (cross products, half-plane tests), taken from a double evaluation
// only when a proven error bound allows it; no angle is ever computed. The tolerance relaxes
// each piece on its own (a.x <= c - tol |a|_up), and that relaxed model is decided exactly.
#include "cspace/pair_space_2d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "cspace/segment_clip.hpp"
#include "exact/rounding.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {
namespace {

QPoint2 operator-(const QPoint2& a, const QPoint2& b) { return {a.x - b.x, a.y - b.y}; }
QPoint2 operator+(const QPoint2& a, const QPoint2& b) { return {a.x + b.x, a.y + b.y}; }
QPoint2 operator-(const QPoint2& a) { return {-a.x, -a.y}; }
bool is_zero(const QPoint2& a) { return sgn(a.x) == 0 && sgn(a.y) == 0; }

// A double approximation of an exact point for filtered predicates (CGAL's discipline: a
// floating-point sign is used only when an error bound proves it, else the exact one). Every
// coordinate is within a relative 2^-51 of the exact value, and ok says it is 0 exactly or in
// [1e-140, 1e140], so products stay normal doubles and a zero approximation is an exact zero.
struct FPoint {
  double x = 0.0, y = 0.0;
  bool ok = false;
};

bool in_filter_range(double v) {
  const double a = std::abs(v);
  return a == 0.0 || (a >= 1e-140 && a <= 1e140);
}

FPoint make_fpoint(double x, double y) { return {x, y, in_filter_range(x) && in_filter_range(y)}; }

FPoint approx(const QPoint2& p) {
  // mpq_get_d truncates: relative error below 2^-52; a non-zero value never becomes 0 in range.
  const double x = to_double(p.x), y = to_double(p.y);
  FPoint f = make_fpoint(x, y);
  f.ok = f.ok && (x != 0.0 || sgn(p.x) == 0) && (y != 0.0 || sgn(p.y) == 0);
  return f;
}

constexpr double kEps = std::numeric_limits<double>::epsilon();  // 2^-52

// sign(p - q) for p = products of approximations: with inputs within 2 eps, each product is
// within 4.6 eps and the difference adds eps / 2 of |p| + |q|; 16 eps is a safe bound.
int filtered_sign(double p, double q, bool ok, int (*exact)(const QPoint2&, const QPoint2&),
                  const QPoint2& a, const QPoint2& b) {
  if (ok) {
    const double d = p - q, bound = 16.0 * kEps * (std::abs(p) + std::abs(q));
    if (d > bound) return 1;
    if (d < -bound) return -1;
    if (p == 0.0 && q == 0.0) return 0;
  }
  return exact(a, b);
}

int exact_cross_sign(const QPoint2& a, const QPoint2& b) { return cmp(a.x * b.y, a.y * b.x); }
int exact_dot_sign(const QPoint2& a, const QPoint2& b) { return cmp(a.x * b.x, -(a.y * b.y)); }

// sign(a x b) and sign(a . b), filtered.
int cross_sign(const QPoint2& a, const FPoint& fa, const QPoint2& b, const FPoint& fb) {
  return filtered_sign(fa.x * fb.y, fa.y * fb.x, fa.ok && fb.ok, exact_cross_sign, a, b);
}
int dot_sign(const QPoint2& a, const FPoint& fa, const QPoint2& b, const FPoint& fb) {
  return filtered_sign(fa.x * fb.x, -(fa.y * fb.y), fa.ok && fb.ok, exact_dot_sign, a, b);
}
int cross_sign(const QPoint2& a, const QPoint2& b) { return exact_cross_sign(a, b); }
int dot_sign(const QPoint2& a, const QPoint2& b) { return exact_dot_sign(a, b); }

// 0 for angles in [0, pi) measured from (1,0), 1 for [pi, 2 pi) (exact: signs only).
int half(const QPoint2& d) { return (sgn(d.y) > 0 || (sgn(d.y) == 0 && sgn(d.x) > 0)) ? 0 : 1; }

// Strict order of non-zero directions by angle in [0, 2 pi).
bool angle_less(const QPoint2& a, const FPoint& fa, const QPoint2& b, const FPoint& fb) {
  const int ha = half(a), hb = half(b);
  if (ha != hb) return ha < hb;
  return cross_sign(a, fa, b, fb) > 0;
}

bool same_direction(const QPoint2& a, const FPoint& fa, const QPoint2& b, const FPoint& fb) {
  return cross_sign(a, fa, b, fb) == 0 && dot_sign(a, fa, b, fb) > 0;
}
bool same_direction(const QPoint2& a, const QPoint2& b) {
  return cross_sign(a, b) == 0 && dot_sign(a, b) > 0;
}

// Whether the counterclockwise angle from f to a is at most the one from f to b (all non-zero):
// the half-plane trick relative to f. Within one half the two angles differ by less than pi,
// so the sign of a x b orders them.
bool ccw_not_after(const QPoint2& f, const QPoint2& a, const QPoint2& b) {
  auto half_from_f = [&f](const QPoint2& d) {
    const int c = cross_sign(f, d);
    return (c > 0 || (c == 0 && dot_sign(f, d) > 0)) ? 0 : 1;
  };
  const int ha = half_from_f(a), hb = half_from_f(b);
  if (ha != hb) return ha < hb;
  return cross_sign(a, b) >= 0;
}

QPoint2 primitive(const QPoint2& d) {
  const QVector v = primitive_integer_vector({d.x, d.y});
  return {v[0], v[1]};
}

// A convex piece of a part made ready for Minkowski sums with many others: vertices from the
// lowest (then leftmost) one, edges, their approximations and norms. When every coordinate is
// a double (convex_pieces_2d's output), approximations of sums and differences are single
// correctly rounded double operations (relative error 2^-53).
struct PreparedPiece {
  std::vector<QPoint2> v, e;  // e[k] = v[k+1] - v[k]
  std::vector<FPoint> fe;
  std::vector<double> vx, vy;  // the vertices as doubles (exact when `doubles`)
  std::vector<double> e_norm;  // norm_up(e[k]), the norm of the edge's normal too
  bool doubles = false;
};

PreparedPiece prepare(const ConvexPolygon2& poly, bool negate) {
  PreparedPiece p;
  const std::size_t n = poly.vertices.size();
  std::size_t best = 0;
  for (std::size_t k = 0; k < n; ++k) {
    p.v.push_back(negate ? -poly.vertices[k] : poly.vertices[k]);  // a point reflection keeps CCW
    if (k == 0) continue;
    const int c = cmp(p.v[k].y, p.v[best].y);
    if (c < 0 || (c == 0 && p.v[k].x < p.v[best].x)) best = k;
  }
  std::rotate(p.v.begin(), p.v.begin() + static_cast<std::ptrdiff_t>(best), p.v.end());
  p.doubles = true;
  for (const QPoint2& q : p.v) {
    p.vx.push_back(to_double(q.x));
    p.vy.push_back(to_double(q.y));
    p.doubles = p.doubles && Q(p.vx.back()) == q.x && Q(p.vy.back()) == q.y;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t next = (k + 1) % n;
    p.e.push_back(p.v[next] - p.v[k]);
    p.fe.push_back(p.doubles ? make_fpoint(p.vx[next] - p.vx[k], p.vy[next] - p.vy[k])
                             : approx(p.e.back()));
    p.e_norm.push_back(norm_up(p.e.back()));
  }
  return p;
}

// A piece of CO with the approximations build_pair_space_2d needs.
struct BuiltPiece {
  std::vector<FPoint> fv, fe;  // vertices, edges
};

// Minkowski sum of convex polygons: both edge sequences, started at the lowest (then
// leftmost) vertex, have increasing angles in [0, 2 pi); merging them by angle walks the
// boundary of the sum. Parallel edges are taken together, so no straight vertex appears.
ObstaclePiece2 minkowski(const PreparedPiece& p, const PreparedPiece& q, BuiltPiece* built) {
  const std::size_t n = p.v.size(), m = q.v.size();
  const bool doubles = p.doubles && q.doubles;
  ObstaclePiece2 piece;
  piece.vertices.reserve(n + m);
  piece.normals.reserve(n + m);
  piece.offsets.reserve(n + m);
  piece.norms_up.reserve(n + m);
  std::size_t i = 0, j = 0;
  while (i < n || j < m) {
    const std::size_t ii = i % n, jj = j % m;
    QPoint2 v = p.v[ii] + q.v[jj];
    if (built) {
      built->fv.push_back(doubles ? make_fpoint(p.vx[ii] + q.vx[jj], p.vy[ii] + q.vy[jj])
                                  : approx(v));
    }
    int take;  // 1: edge of p, 2: edge of q, 3: both (parallel)
    if (i == n) {
      take = 2;
    } else if (j == m) {
      take = 1;
    } else if (angle_less(p.e[i], p.fe[i], q.e[j], q.fe[j])) {
      take = 1;
    } else if (angle_less(q.e[j], q.fe[j], p.e[i], p.fe[i])) {
      take = 2;
    } else {
      take = 3;
    }
    QPoint2 e;
    FPoint fe;
    double norm;
    if (take == 1) {
      e = p.e[i], fe = p.fe[i], norm = p.e_norm[i];
      ++i;
    } else if (take == 2) {
      e = q.e[j], fe = q.fe[j], norm = q.e_norm[j];
      ++j;
    } else {
      // Same direction: coordinates of equal sign, so the sum of the approximations keeps
      // the relative error within 2 eps.
      e = p.e[i] + q.e[j];
      fe = make_fpoint(p.fe[i].x + q.fe[j].x, p.fe[i].y + q.fe[j].y);
      fe.ok = fe.ok && p.fe[i].ok && q.fe[j].ok;
      norm = norm_up(e);
      ++i;
      ++j;
    }
    // Outward normal (dy, -dx) of a counterclockwise edge; c = a.v = v x e.
    piece.offsets.push_back(v.x * e.y - v.y * e.x);
    piece.normals.push_back({e.y, -e.x});
    piece.norms_up.push_back(norm);
    piece.vertices.push_back(std::move(v));
    if (built) built->fe.push_back(fe);
  }
  return piece;
}

// An open cone of directions, counterclockwise strictly between r1 and r2 (angle in (0, pi]);
// r2 = -r1 is the open half-plane left of r1.
struct Sector {
  QPoint2 r1, r2;
  FPoint f1, f2;
};

enum class OriginPosition { kOutside, kOnBoundary, kInside };

// Where the origin lies relative to the open convex polygon with vertices v (strictly convex,
// CCW), edges e (e[k] from v[k] to v[k+1]) and s[k] = sign(c_k) = sign(v[k] x e[k]) (the origin
// is strictly inside edge k's half-plane iff s[k] > 0), and for kOutside / kOnBoundary the open
// cone {u : t u in the open polygon for some t > 0}:
// outside: the edges facing the origin (s < 0) form one chain; the cone lies strictly between
// the chain's end vertex (r1) and its start vertex (r2), the two tangent vertices;
// on an edge's relative interior: the open half-plane left of the edge;
// at a vertex: the open angle between its two edges.
template <class VertexAt, class EdgeAt>
OriginPosition blocked_cone(std::size_t n, const std::vector<int>& s, VertexAt vertex_at,
                            EdgeAt edge_at, Sector& sector) {
  bool outside = false;
  int zeros = 0;
  for (int sk : s) {
    outside = outside || sk < 0;
    zeros += sk == 0;
  }
  if (outside) {
    bool have_r1 = false, have_r2 = false;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t next = (k + 1) % n, prev = (k + n - 1) % n;
      if (s[k] < 0 && s[next] >= 0) {
        vertex_at(next, sector.r1, sector.f1);
        have_r1 = true;
      }
      if (s[k] < 0 && s[prev] >= 0) {
        vertex_at(k, sector.r2, sector.f2);
        have_r2 = true;
      }
    }
    if (!have_r1 || !have_r2) throw InternalError("pair_space_2d: no tangent vertices");
    return OriginPosition::kOutside;
  }
  if (zeros == 0) return OriginPosition::kInside;
  for (std::size_t k = 0; k < n; ++k) {
    if (s[k] != 0) continue;
    const std::size_t prev = (k + n - 1) % n;
    if (zeros == 1) {
      edge_at(k, sector.r1, sector.f1);
      sector.r2 = -sector.r1;
      sector.f2 = {-sector.f1.x, -sector.f1.y, sector.f1.ok};
    } else if (s[prev] == 0) {  // origin = vertex k, between edges k-1 and k
      edge_at(k, sector.r1, sector.f1);
      edge_at(prev, sector.r2, sector.f2);
      sector.r2 = -sector.r2;
      sector.f2 = {-sector.f2.x, -sector.f2.y, sector.f2.ok};
    } else {
      continue;  // the second zero edge comes first in the cycle; vertex found at k+1
    }
    return OriginPosition::kOnBoundary;
  }
  throw InternalError("pair_space_2d: origin classification");
}

// Drops repeated and straight vertices of a convex cycle (after clipping).
std::vector<QPoint2> clean_convex(const std::vector<QPoint2>& in) {
  std::vector<QPoint2> dedup;
  for (const QPoint2& p : in) {
    if (dedup.empty() || !is_zero(p - dedup.back())) dedup.push_back(p);
  }
  while (dedup.size() > 1 && is_zero(dedup.front() - dedup.back())) dedup.pop_back();
  std::vector<QPoint2> out;
  const std::size_t n = dedup.size();
  if (n < 3) return out;
  for (std::size_t k = 0; k < n; ++k) {
    const QPoint2& p = dedup[(k + n - 1) % n];
    const QPoint2& c = dedup[k];
    const QPoint2& q = dedup[(k + 1) % n];
    if (cross_sign(c - p, q - c) > 0) out.push_back(c);
  }
  return out.size() < 3 ? std::vector<QPoint2>{} : out;
}

// The closed relaxed piece {x : a_k.x <= c'_k} by clipping the unrelaxed polygon, which
// contains it (c' <= c), with the relaxed half-planes (Sutherland-Hodgman, exact). Empty when
// it has no interior (then neither has {a_k.x < c'_k}, an open subset of it).
std::vector<QPoint2> clip_relaxed(const ObstaclePiece2& piece, const std::vector<Q>& offsets) {
  std::vector<QPoint2> poly = piece.vertices;
  for (std::size_t k = 0; k < piece.normals.size() && !poly.empty(); ++k) {
    const QPoint2& a = piece.normals[k];
    const Q& c = offsets[k];
    std::vector<QPoint2> next;
    const std::size_t n = poly.size();
    for (std::size_t m = 0; m < n; ++m) {
      const QPoint2& p = poly[m];
      const QPoint2& q = poly[(m + 1) % n];
      const Q fp = a.x * p.x + a.y * p.y - c, fq = a.x * q.x + a.y * q.y - c;
      if (sgn(fp) <= 0) next.push_back(p);
      if ((sgn(fp) < 0 && sgn(fq) > 0) || (sgn(fp) > 0 && sgn(fq) < 0)) {
        const Q t = fp / (fp - fq);
        next.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
      }
    }
    poly = clean_convex(next);
  }
  return poly;
}

// The relaxed piece's vertices when no edge vanishes: vertex k is the intersection of the
// relaxed lines k-1 and k. Valid iff every relaxed edge keeps the direction of the original
// one (positive length): then the polygon has the same edge sequence and is the intersection
// of the relaxed half-planes. Otherwise (thin pieces, large tolerances) nullopt.
std::optional<std::vector<QPoint2>> offset_polygon(const ObstaclePiece2& piece,
                                                   const std::vector<Q>& c) {
  const std::size_t n = piece.normals.size();
  std::vector<QPoint2> v(n);
  for (std::size_t k = 0; k < n; ++k) {
    const QPoint2& a0 = piece.normals[(k + n - 1) % n];
    const QPoint2& a1 = piece.normals[k];
    const Q& c0 = c[(k + n - 1) % n];
    const Q& c1 = c[k];
    const Q det = a0.x * a1.y - a0.y * a1.x;  // > 0: consecutive normals turn left by < pi
    v[k] = {(c0 * a1.y - c1 * a0.y) / det, (a0.x * c1 - a1.x * c0) / det};
  }
  for (std::size_t k = 0; k < n; ++k) {
    const QPoint2 d = v[(k + 1) % n] - v[k];
    const QPoint2& a = piece.normals[k];  // edge direction (-a.y, a.x)
    if (sgn(Q(a.x * d.y - a.y * d.x)) <= 0) return std::nullopt;
  }
  return v;
}

// The complement on the circle of a union of open sectors, as closed arcs sorted by angle.
// The sector boundaries, sorted and deduplicated, split the circle into points and open gaps
// (slot 2m: direction m, slot 2m+1: the gap after it); a sector from direction a to b covers
// slots 2a+1 .. 2b-1 cyclically. Free slots come in runs that start and end at a point (a gap
// is covered whenever an endpoint is), and each run is one closed arc.
std::vector<DirectionArc> free_arcs(const std::vector<Sector>& sectors) {
  if (sectors.empty()) return {DirectionArc{{0, 0}, {0, 0}, true}};
  struct End {
    const QPoint2* d;
    const FPoint* f;
    std::size_t sector;
    bool start;
  };
  std::vector<End> ends;
  ends.reserve(2 * sectors.size());
  for (std::size_t k = 0; k < sectors.size(); ++k) {
    ends.push_back({&sectors[k].r1, &sectors[k].f1, k, true});
    ends.push_back({&sectors[k].r2, &sectors[k].f2, k, false});
  }
  std::sort(ends.begin(), ends.end(),
            [](const End& a, const End& b) { return angle_less(*a.d, *a.f, *b.d, *b.f); });
  std::vector<const End*> dirs;
  std::vector<int> first(sectors.size()), last(sectors.size());
  for (const End& e : ends) {
    if (dirs.empty() || !same_direction(*dirs.back()->d, *dirs.back()->f, *e.d, *e.f))
      dirs.push_back(&e);
    (e.start ? first : last)[e.sector] = static_cast<int>(dirs.size()) - 1;
  }
  const int m = static_cast<int>(dirs.size()), slots = 2 * m;
  std::vector<int> diff(slots + 1, 0);
  auto cover = [&diff](int from, int to) {  // inclusive, from <= to
    if (from > to) return;
    ++diff[from];
    --diff[to + 1];
  };
  for (std::size_t k = 0; k < sectors.size(); ++k) {
    const int a = first[k], b = last[k];
    if (a < b) {
      cover(2 * a + 1, 2 * b - 1);
    } else {  // wraps through the direction (1,0)
      cover(2 * a + 1, slots - 1);
      cover(0, 2 * b - 1);
    }
  }
  std::vector<bool> covered(slots);
  int running = 0, some_covered = -1;
  for (int k = 0; k < slots; ++k) {
    running += diff[k];
    covered[k] = running > 0;
    if (covered[k]) some_covered = k;
  }
  if (some_covered < 0) throw InternalError("pair_space_2d: sector covers nothing");
  std::vector<std::pair<int, DirectionArc>> arcs;  // by start slot
  int run_start = -1;
  for (int step = 1; step <= slots; ++step) {
    const int k = (some_covered + step) % slots;
    if (!covered[k] && run_start < 0) run_start = k;
    if (covered[k] && run_start >= 0) {
      const int run_end = (k + slots - 1) % slots;
      if (run_start % 2 != 0 || run_end % 2 != 0)
        throw InternalError("pair_space_2d: free run not bounded by points");
      arcs.push_back({run_start, DirectionArc{primitive(*dirs[run_start / 2]->d),
                                              primitive(*dirs[run_end / 2]->d), false}});
      run_start = -1;
    }
  }
  std::sort(arcs.begin(), arcs.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<DirectionArc> out;
  for (auto& a : arcs) out.push_back(std::move(a.second));
  return out;
}

}  // namespace

double norm_up(const QPoint2& a) {
  const double s = std::hypot(to_double(a.x), to_double(a.y));
  if (!std::isfinite(s)) throw std::overflow_error("norm_up: norm exceeds the double range");
  // hypot is within an ulp or so; sqrt_up steps to the smallest double whose square is >= |a|^2.
  return sqrt_up(a.x * a.x + a.y * a.y, s);
}

Q relaxed_offset(const QPoint2& a, const Q& c, double tol) {
  if (tol == 0.0) return c;
  return c - to_rational(tol) * to_rational(norm_up(a));
}

Q relaxed_offset(const ObstaclePiece2& piece, int k, double tol) {
  if (tol == 0.0) return piece.offsets[k];
  const double norm =
      k < static_cast<int>(piece.norms_up.size()) ? piece.norms_up[k] : norm_up(piece.normals[k]);
  return piece.offsets[k] - to_rational(tol) * to_rational(norm);
}

ObstaclePiece2 obstacle_piece_2d(const ConvexPolygon2& a, const ConvexPolygon2& b) {
  return minkowski(prepare(a, false), prepare(b, true), nullptr);
}

std::vector<ConvexPolygon2> grow_pieces_2d(const std::vector<ConvexPolygon2>& pieces, double c) {
  if (!(c > 0.0) || !std::isfinite(c)) throw BadInputError("a clearance must be finite and > 0");
  const Q q = to_rational(c);
  const ConvexPolygon2 square{{{-q, -q}, {q, -q}, {q, q}, {-q, q}}};  // symmetric: -square
  std::vector<ConvexPolygon2> out;
  out.reserve(pieces.size());
  for (const ConvexPolygon2& piece : pieces) {
    out.push_back({obstacle_piece_2d(piece, square).vertices});
  }
  return out;
}

PairSpace2 build_pair_space_2d(int i, int j, const std::vector<ConvexPolygon2>& pieces_i,
                               const std::vector<ConvexPolygon2>& pieces_j, double tol,
                               bool touching_only, double clearance) {
  if (!(tol >= 0.0) || !std::isfinite(tol)) throw BadInputError("tolerance must be >= 0");
  if (clearance != 0.0) {
    if (tol != 0.0) throw InternalError("build_pair_space_2d: a clearance with a tolerance");
    PairSpace2 out = build_pair_space_2d(i, j, pieces_i, grow_pieces_2d(pieces_j, clearance), 0.0,
                                         touching_only);
    out.clearance = clearance;
    return out;
  }
  PairSpace2 out;
  out.i = i;
  out.j = j;
  out.pieces_i = static_cast<int>(pieces_i.size());
  out.pieces_j = static_cast<int>(pieces_j.size());
  out.tolerance = tol;
  // CO(i,j) = P_j (+) (-P_i): pieces A of P_j plus reflected pieces B of P_i.
  std::vector<PreparedPiece> pj, pi;
  for (const ConvexPolygon2& a : pieces_j) pj.push_back(prepare(a, false));
  for (const ConvexPolygon2& b : pieces_i) pi.push_back(prepare(b, true));
  out.obstacle.reserve(pi.size() * pj.size());

  const Q q_tol = to_rational(tol);
  std::vector<Sector> sectors;
  sectors.reserve(pi.size() * pj.size());
  std::vector<int> s;
  std::vector<Q> relaxed;
  for (const PreparedPiece& a : pj) {
    for (const PreparedPiece& b : pi) {
      BuiltPiece built;
      out.obstacle.push_back(minkowski(a, b, &built));
      const ObstaclePiece2& piece = out.obstacle.back();
      const std::size_t n = piece.vertices.size();
      if (touching_only && std::any_of(piece.offsets.begin(), piece.offsets.end(),
                                       [](const Q& c) { return sgn(c) < 0; })) {
        out.obstacle.pop_back();  // the origin lies outside: no small motion meets it
        continue;
      }
      s.resize(n);
      bool inside = true;
      for (std::size_t k = 0; k < n; ++k) {
        s[k] = sgn(piece.offsets[k]);
        inside = inside && s[k] > 0;
      }
      if (inside) {
        // Depth of the unrelaxed overlap: the inscribed distance of the origin, min c_k / |a_k|.
        double depth = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < n; ++k) {
          const double norm =
              std::hypot(to_double(piece.normals[k].x), to_double(piece.normals[k].y));
          depth = std::min(depth, to_double(piece.offsets[k]) / norm);
        }
        out.overlap_depth = std::max(out.overlap_depth, depth);
      }
      Sector sector;
      OriginPosition where;
      if (tol == 0.0) {
        where = blocked_cone(
            n, s,
            [&](std::size_t k, QPoint2& r, FPoint& f) { r = piece.vertices[k], f = built.fv[k]; },
            [&](std::size_t k, QPoint2& r, FPoint& f) {
              r = {-piece.normals[k].y, piece.normals[k].x}, f = built.fe[k];
            },
            sector);
      } else {
        relaxed.resize(n);
        for (std::size_t k = 0; k < n; ++k) {
          relaxed[k] = piece.offsets[k] - q_tol * to_rational(piece.norms_up[k]);
          s[k] = sgn(relaxed[k]);
        }
        if (auto v = offset_polygon(piece, relaxed)) {
          // Same edge directions as the piece: its edge approximations still serve.
          where = blocked_cone(
              n, s, [&](std::size_t k, QPoint2& r, FPoint& f) { r = (*v)[k], f = approx(r); },
              [&](std::size_t k, QPoint2& r, FPoint& f) {
                r = {-piece.normals[k].y, piece.normals[k].x}, f = built.fe[k];
              },
              sector);
        } else {
          const std::vector<QPoint2> poly = clip_relaxed(piece, relaxed);
          if (poly.empty()) continue;  // relaxed away: blocks nothing
          const std::size_t m = poly.size();
          std::vector<QPoint2> e(m);
          s.resize(m);
          for (std::size_t k = 0; k < m; ++k) {
            e[k] = poly[(k + 1) % m] - poly[k];
            s[k] = cross_sign(poly[k], e[k]);
          }
          where = blocked_cone(
              m, s, [&](std::size_t k, QPoint2& r, FPoint& f) { r = poly[k], f = approx(r); },
              [&](std::size_t k, QPoint2& r, FPoint& f) { r = e[k], f = approx(r); }, sector);
        }
      }
      if (where == OriginPosition::kInside) {
        out.overlapping = true;
      } else {
        sectors.push_back(std::move(sector));
      }
    }
  }

  if (!out.overlapping) out.separating = free_arcs(sectors);
  if (out.separating.empty()) {
    // Every direction blocked: only u = 0 (keeping the relative position) remains.
    out.convex = true;
    out.cone_normals = {{1, 0}, {-1, 1}, {-1, -1}};
  } else if (out.separating.size() == 1 && !out.separating[0].full) {
    const QPoint2& f = out.separating[0].from;
    const QPoint2& t = out.separating[0].to;
    const int c = cross_sign(f, t);
    const bool single = same_direction(f, t);
    if (single || c > 0 || (c == 0 && dot_sign(f, t) < 0)) {  // angle 0, < pi or = pi
      out.convex = true;
      out.cone_normals = {{-f.y, f.x}, {t.y, -t.x}};
      if (single) out.cone_normals.push_back(f);
    }
  }
  return out;
}

bool direction_in(const std::vector<DirectionArc>& arcs, const QPoint2& u) {
  if (is_zero(u)) return false;
  for (const DirectionArc& arc : arcs) {
    if (arc.full) return true;
    if (ccw_not_after(arc.from, u, arc.to)) return true;
  }
  return false;
}

bool segment_avoids_obstacle(const std::vector<ObstaclePiece2>& obstacle, const QPoint2& start,
                             const QPoint2& end, double tol) {
  const QPoint2 d = end - start;
  for (const ObstaclePiece2& piece : obstacle) {
    // {t in [0,1] : a_k.(s + t d) < c'_k for all k} is empty iff the open interval (lo, hi)
    // cut out by the strict constraints misses [0, 1]; stop at the first constraint that
    // empties it (usually the first edge facing away from a distant piece).
    StrictClip clip;
    for (std::size_t k = 0; k < piece.normals.size(); ++k) {
      const QPoint2& a = piece.normals[k];
      const Q rhs =
          relaxed_offset(piece, static_cast<int>(k), tol) - (a.x * start.x + a.y * start.y);
      if (!clip.add(rhs, a.x * d.x + a.y * d.y)) break;
    }
    if (clip.empty()) continue;
    return false;  // a t in [0,1] strictly inside every constraint
  }
  return true;
}

}  // namespace tsep::detail
