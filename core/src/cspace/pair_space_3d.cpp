// Pairwise configuration obstacles of 3D parts (2.2.7, 5.1) in exact rational arithmetic.
//
// CO(i,j) = P_j (+) (-P_i) is kept as the union of the convex pieces A (+) (-B) over the convex
// pieces A of P_j and B of P_i; for convex polytopes A (+) (-B) = conv{a - b : a, b vertices},
// whose exact hull comes from geometry/convex_pieces_3d.cpp (the CGAL unit), so this file
// includes no CGAL. As in 2D, the forbidden placements are the union of the open pieces.
//
// A contact tolerance relaxes each piece on its own, a.x <= c - tol |a|_up (docs/cspace-3d.md,
// "Tolerance"). Its vertices are recomputed exactly through the polar dual: with p strictly
// inside the relaxed piece, the constraints are a_k.(x - p) <= d_k with d_k > 0, the hull of the
// points a_k / d_k has one facet m.y <= e per vertex p + m / e of the relaxed piece and one
// vertex per constraint that is still a facet; convex_hull_3d (the CGAL unit) computes it, so
// this file still includes no CGAL.
#include "cspace/pair_space_3d.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "cspace/segment_clip.hpp"
#include "exact/exact_simplex.hpp"
#include "exact/rounding.hpp"
#include "io/io_util.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {
namespace {

Q dot3(const QPoint3& a, const QPoint3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

}  // namespace

namespace {

// The one coordinate axis a normal lies along (its only non-zero entry), or -1.
int single_axis(const QPoint3& n) {
  const Q* c[3] = {&n.x, &n.y, &n.z};
  int axis = -1;
  for (int a = 0; a < 3; ++a) {
    if (sgn(*c[a]) == 0) continue;
    if (axis >= 0) return -1;
    axis = a;
  }
  return axis;
}

// The corners of an axis-parallel box piece (6 facets with normals +-e_a), or nullopt.
std::optional<std::pair<QPoint3, QPoint3>> box_of(const ConvexPolyhedron3& p) {
  if (p.normals.size() != 6 || p.vertices.size() != 8) return std::nullopt;
  Q lo[3], hi[3];
  bool seen_lo[3] = {false, false, false}, seen_hi[3] = {false, false, false};
  for (std::size_t k = 0; k < 6; ++k) {
    const QPoint3& n = p.normals[k];
    const Q* c[3] = {&n.x, &n.y, &n.z};
    const int axis = single_axis(n);
    if (axis < 0) return std::nullopt;
    if (*c[axis] == 1) {
      hi[axis] = p.offsets[k];
      seen_hi[axis] = true;
    } else if (*c[axis] == -1) {
      lo[axis] = -p.offsets[k];
      seen_lo[axis] = true;
    } else {
      return std::nullopt;
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (!seen_lo[a] || !seen_hi[a]) return std::nullopt;
  }
  return std::make_pair(QPoint3{lo[0], lo[1], lo[2]}, QPoint3{hi[0], hi[1], hi[2]});
}

}  // namespace

ObstaclePiece3 obstacle_piece_3d(const ConvexPolyhedron3& a, const ConvexPolyhedron3& b) {
  // Two boxes: their Minkowski difference is the box [a.lo - b.hi, a.hi - b.lo], in the order
  // and form the hull would give (vertices sorted, facets sorted by normal).
  const auto ba = box_of(a), bb = box_of(b);
  if (ba && bb) {
    const QPoint3 lo{ba->first.x - bb->second.x, ba->first.y - bb->second.y,
                     ba->first.z - bb->second.z};
    const QPoint3 hi{ba->second.x - bb->first.x, ba->second.y - bb->first.y,
                     ba->second.z - bb->first.z};
    ObstaclePiece3 out;
    for (const Q& x : {lo.x, hi.x})
      for (const Q& y : {lo.y, hi.y})
        for (const Q& z : {lo.z, hi.z}) out.vertices.push_back({x, y, z});
    // Normals sorted as the hull sorts them (lexicographically): -x, -y, -z, +z, +y, +x.
    out.normals = {{Q(-1), Q(0), Q(0)}, {Q(0), Q(-1), Q(0)}, {Q(0), Q(0), Q(-1)},
                   {Q(0), Q(0), Q(1)},  {Q(0), Q(1), Q(0)},  {Q(1), Q(0), Q(0)}};
    out.offsets = {-lo.x, -lo.y, -lo.z, hi.z, hi.y, hi.x};
    return out;
  }
  std::vector<QPoint3> diffs;
  diffs.reserve(a.vertices.size() * b.vertices.size());
  for (const QPoint3& p : a.vertices)
    for (const QPoint3& q : b.vertices) diffs.push_back({p.x - q.x, p.y - q.y, p.z - q.z});
  std::optional<ConvexPolyhedron3> hull = convex_hull_3d(diffs);
  // A and B have volume, so does their Minkowski sum.
  if (!hull) throw InternalError("obstacle_piece_3d: Minkowski sum without volume");
  return {std::move(hull->vertices), std::move(hull->normals), std::move(hull->offsets)};
}

namespace {

// floor(log2 |q|) within one, for q != 0: the bit lengths of numerator and denominator.
long log2_estimate(const Q& q) {
  return static_cast<long>(mpz_sizeinbase(q.get_num_mpz_t(), 2)) -
         static_cast<long>(mpz_sizeinbase(q.get_den_mpz_t(), 2));
}

// q * 2^e, exactly.
Q times_power_of_two(const Q& q, long e) {
  Q r;
  if (e >= 0) {
    mpq_mul_2exp(r.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
  } else {
    mpq_div_2exp(r.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
  }
  return r;
}

Q norm_bound_3d(const QPoint3& a, bool up) {
  long e = 0;
  bool any = false;
  for (const Q* c : {&a.x, &a.y, &a.z}) {
    if (sgn(*c) == 0) continue;
    e = any ? std::max(e, log2_estimate(*c)) : log2_estimate(*c);
    any = true;
  }
  if (!any) return Q(0);
  // The largest entry lands within a factor 2 of 1: its square and the root are far inside the
  // doubles, and entries 2^-1074 below it become subnormal or 0 in the guess only, not in the
  // exact square.
  const QPoint3 s{times_power_of_two(a.x, -e), times_power_of_two(a.y, -e),
                  times_power_of_two(a.z, -e)};
  const double guess = std::hypot(to_double(s.x), to_double(s.y), to_double(s.z));
  const double root = up ? sqrt_up(dot3(s, s), guess) : sqrt_down(dot3(s, s), guess);
  return times_power_of_two(to_rational(root), e);
}

}  // namespace

Q norm_up_3d_q(const QPoint3& a) { return norm_bound_3d(a, true); }
Q norm_down_3d_q(const QPoint3& a) { return norm_bound_3d(a, false); }

double norm_up_3d(const QPoint3& a) {
  const double s = std::hypot(to_double(a.x), to_double(a.y), to_double(a.z));
  if (!std::isfinite(s)) throw std::overflow_error("norm_up: norm exceeds the double range");
  return sqrt_up(dot3(a, a), s);
}

double norm_down_3d(const QPoint3& a) {
  const double s = std::hypot(to_double(a.x), to_double(a.y), to_double(a.z));
  if (!std::isfinite(s)) throw std::overflow_error("norm_down: norm exceeds the double range");
  return sqrt_down(dot3(a, a), s);
}

namespace {

// The depth of the origin in a piece that contains it strictly (every c_k > 0): the distance to
// the nearest facet plane, min_k c_k / |a_k|, rounded up (so that depth <= tol proves that the
// origin is not strictly inside the relaxed piece: c_k <= tol |a_k| <= tol |a_k|_up for some k).
double depth_up(const ObstaclePiece3& piece) {
  double depth = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < piece.normals.size(); ++k) {
    const Q down = norm_down_3d_q(piece.normals[k]);  // >= 1: a non-zero integer normal
    depth = std::min(depth, to_double_up(piece.offsets[k] / down));
  }
  return depth;
}

// A piece whose normals are the six +-e_a (boxes and their differences): per axis the facet
// indices of -e_a (lo_k) and +e_a (hi_k).
struct AxisBox {
  std::array<int, 3> lo_k{}, hi_k{};
};
std::optional<AxisBox> axis_box(const ObstaclePiece3& p) {
  if (p.normals.size() != 6) return std::nullopt;
  AxisBox b;
  std::array<bool, 6> seen{};
  for (std::size_t k = 0; k < 6; ++k) {
    const QPoint3& n = p.normals[k];
    const Q* c[3] = {&n.x, &n.y, &n.z};
    const int axis = single_axis(n);
    if (axis < 0 || abs(*c[axis]) != 1) return std::nullopt;
    const bool up = sgn(*c[axis]) > 0;
    const int slot = axis + (up ? 3 : 0);
    if (seen[slot]) return std::nullopt;
    seen[slot] = true;
    (up ? b.hi_k : b.lo_k)[axis] = static_cast<int>(k);
  }
  return b;
}

// A point strictly inside {x : a_k.x < c_k}, or nullopt when that open set is empty. First the
// centroid of the unrelaxed vertices (inside unless the piece is thin for the tolerance); else
// the exact simplex on the homogenised system a_k.y - c_k t <= -1, t >= 1 (strictly feasible
// (x, 1) scaled up has a margin of 1; conversely x = y / t has a_k.x < c_k).
std::optional<QPoint3> interior_point(const ObstaclePiece3& piece, const std::vector<Q>& c) {
  const std::size_t n = piece.normals.size();
  QPoint3 mid{Q(0), Q(0), Q(0)};
  for (const QPoint3& v : piece.vertices) {
    mid.x += v.x;
    mid.y += v.y;
    mid.z += v.z;
  }
  const Q count(static_cast<long>(piece.vertices.size()));
  mid = {mid.x / count, mid.y / count, mid.z / count};
  bool inside = true;
  for (std::size_t k = 0; k < n && inside; ++k) inside = dot3(piece.normals[k], mid) < c[k];
  if (inside) return mid;
  std::vector<ExactRow> rows(n);
  for (std::size_t k = 0; k < n; ++k) {
    const QPoint3& a = piece.normals[k];
    rows[k].entries = {{0, a.x}, {1, a.y}, {2, a.z}, {3, -c[k]}};
    rows[k].sense = ExactSense::kLessEqual;
    rows[k].rhs = -1;
  }
  std::vector<ExactBounds> bounds(4);
  bounds[3].lower = Q(1);
  const std::optional<QVector> y = exact_feasible_point(4, rows, bounds);
  if (!y) return std::nullopt;
  const Q& t = (*y)[3];
  return QPoint3{(*y)[0] / t, (*y)[1] / t, (*y)[2] / t};
}

bool lex_less(const QPoint3& a, const QPoint3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

}  // namespace

std::optional<ObstaclePiece3> relax_obstacle_piece_3d(const ObstaclePiece3& piece, double tol) {
  if (!(tol >= 0.0) || !std::isfinite(tol)) throw BadInputError("tolerance must be >= 0");
  if (tol == 0.0) return piece;
  const Q q_tol = to_rational(tol);
  const std::size_t n = piece.normals.size();
  std::vector<Q> c(n);
  for (std::size_t k = 0; k < n; ++k) {
    c[k] = piece.offsets[k] - q_tol * norm_up_3d_q(piece.normals[k]);
  }
  if (const auto box = axis_box(piece)) {
    // Boxes (voxels, furniture) stay boxes: |e_a|_up = 1, every facet moves in by tol; empty or
    // flat when some axis has hi <= lo.
    std::array<Q, 3> lo, hi;
    for (int a = 0; a < 3; ++a) {
      lo[a] = -c[box->lo_k[a]];
      hi[a] = c[box->hi_k[a]];
      if (hi[a] <= lo[a]) return std::nullopt;
    }
    ObstaclePiece3 out;
    for (const Q& x : {lo[0], hi[0]})
      for (const Q& y : {lo[1], hi[1]})
        for (const Q& z : {lo[2], hi[2]}) out.vertices.push_back({x, y, z});
    out.normals = piece.normals;
    out.offsets = std::move(c);
    return out;
  }
  const std::optional<QPoint3> p = interior_point(piece, c);
  if (!p) return std::nullopt;  // relaxed away: no interior, blocks nothing
  // The polar dual about p: q_k = a_k / d_k, d_k = c'_k - a_k.p > 0.
  std::vector<QPoint3> dual(n);
  std::map<std::array<Q, 3>, std::size_t> constraint_of;
  for (std::size_t k = 0; k < n; ++k) {
    const QPoint3& a = piece.normals[k];
    const Q d = c[k] - dot3(a, *p);
    dual[k] = {a.x / d, a.y / d, a.z / d};
    // Distinct primitive normals are never positive multiples of each other: distinct points.
    constraint_of.emplace(std::array<Q, 3>{dual[k].x, dual[k].y, dual[k].z}, k);
  }
  // The relaxed piece is bounded (inside the piece) with p inside: the dual has the origin
  // strictly inside, so it has volume.
  const std::optional<ConvexPolyhedron3> hull = convex_hull_3d(dual);
  if (!hull) throw InternalError("relax_obstacle_piece_3d: the polar dual has no volume");
  std::vector<char> facet(n, 0);
  for (const QPoint3& v : hull->vertices) {
    const auto it = constraint_of.find({v.x, v.y, v.z});
    if (it == constraint_of.end()) throw InternalError("relax_obstacle_piece_3d: a foreign vertex");
    facet[it->second] = 1;
  }
  ObstaclePiece3 out;
  for (std::size_t f = 0; f < hull->normals.size(); ++f) {
    const QPoint3& m = hull->normals[f];
    const Q& e = hull->offsets[f];
    if (sgn(e) <= 0) throw InternalError("relax_obstacle_piece_3d: the dual misses its centre");
    out.vertices.push_back({p->x + m.x / e, p->y + m.y / e, p->z + m.z / e});
  }
  std::sort(out.vertices.begin(), out.vertices.end(), lex_less);
  for (std::size_t k = 0; k < n; ++k) {
    if (!facet[k]) continue;
    out.normals.push_back(piece.normals[k]);
    out.offsets.push_back(std::move(c[k]));
  }
  return out;
}

void relax_offsets_3d(ObstaclePiece3& piece, double tol) {
  if (!(tol >= 0.0) || !std::isfinite(tol)) throw BadInputError("tolerance must be >= 0");
  piece.vertices.clear();
  piece.vertices.shrink_to_fit();
  if (tol == 0.0) return;
  const Q q_tol = to_rational(tol);
  for (std::size_t k = 0; k < piece.normals.size(); ++k) {
    piece.offsets[k] -= q_tol * norm_up_3d_q(piece.normals[k]);
  }
}

double origin_depth_3d(const ObstaclePiece3& piece) {
  const bool inside = std::all_of(piece.offsets.begin(), piece.offsets.end(),
                                  [](const Q& c) { return sgn(c) > 0; });
  return inside ? depth_up(piece) : 0.0;
}

std::vector<ConvexPolyhedron3> grow_pieces_3d(const std::vector<ConvexPolyhedron3>& pieces,
                                              double c) {
  if (!(c > 0.0) || !std::isfinite(c)) throw BadInputError("a clearance must be finite and > 0");
  const Q q = to_rational(c);
  ConvexPolyhedron3 cube;  // symmetric: -cube = cube; a box piece grows to a box at once
  for (int corner = 0; corner < 8; ++corner) {
    cube.vertices.push_back({corner & 1 ? q : -q, corner & 2 ? q : -q, corner & 4 ? q : -q});
  }
  cube.normals = {{Q(-1), Q(0), Q(0)}, {Q(0), Q(-1), Q(0)}, {Q(0), Q(0), Q(-1)},
                  {Q(0), Q(0), Q(1)},  {Q(0), Q(1), Q(0)},  {Q(1), Q(0), Q(0)}};
  cube.offsets.assign(6, q);
  std::vector<ConvexPolyhedron3> out;
  out.reserve(pieces.size());
  for (const ConvexPolyhedron3& piece : pieces) {
    ObstaclePiece3 grown = obstacle_piece_3d(piece, cube);
    out.push_back({std::move(grown.vertices), std::move(grown.normals), std::move(grown.offsets)});
  }
  return out;
}

PairSpace3 build_pair_space_3d(int i, int j, const std::vector<ConvexPolyhedron3>& pieces_i,
                               const std::vector<ConvexPolyhedron3>& pieces_j, double tol,
                               const std::function<void()>& tick, double clearance) {
  if (!(tol >= 0.0) || !std::isfinite(tol)) throw BadInputError("tolerance must be >= 0");
  if (clearance != 0.0) {
    if (tol != 0.0) throw InternalError("build_pair_space_3d: a clearance with a tolerance");
    PairSpace3 out =
        build_pair_space_3d(i, j, pieces_i, grow_pieces_3d(pieces_j, clearance), 0.0, tick);
    out.clearance = clearance;
    return out;
  }
  PairSpace3 out;
  out.i = i;
  out.j = j;
  out.pieces_i = static_cast<int>(pieces_i.size());
  out.pieces_j = static_cast<int>(pieces_j.size());
  out.tolerance = tol;
  out.obstacle.reserve(pieces_i.size() * pieces_j.size());
  auto inside = [](const ObstaclePiece3& piece) {
    // The origin (x = 0: the initial placement) strictly inside: a_k . 0 = 0 < c_k for all k.
    return std::all_of(piece.offsets.begin(), piece.offsets.end(),
                       [](const Q& c) { return sgn(c) > 0; });
  };
  for (const ConvexPolyhedron3& a : pieces_j) {
    for (const ConvexPolyhedron3& b : pieces_i) {
      if (tick) tick();  // before each piece: relaxing may drop many in a row
      ObstaclePiece3 piece = obstacle_piece_3d(a, b);
      // The depth is that of the unrelaxed piece, reported in units.
      if (inside(piece)) out.overlap_depth = std::max(out.overlap_depth, depth_up(piece));
      if (tol > 0.0) {
        std::optional<ObstaclePiece3> relaxed = relax_obstacle_piece_3d(piece, tol);
        if (!relaxed) continue;  // no interior left: blocks nothing
        piece = std::move(*relaxed);
      }
      out.overlapping = out.overlapping || inside(piece);
      out.obstacle.push_back(std::move(piece));
    }
  }
  return out;
}

bool segment_avoids_obstacle_3d(const std::vector<ObstaclePiece3>& obstacle, const QPoint3& start,
                                const QPoint3& end) {
  const QPoint3 d{end.x - start.x, end.y - start.y, end.z - start.z};
  for (const ObstaclePiece3& piece : obstacle) {
    // {t in [0,1] : a_k.(s + t d) < c_k for all k} is empty iff the open interval (lo, hi) cut
    // out by the strict constraints misses [0, 1]; stop at the first constraint that empties it.
    StrictClip clip;
    for (std::size_t k = 0; k < piece.normals.size(); ++k) {
      const QPoint3& a = piece.normals[k];
      if (!clip.add(piece.offsets[k] - dot3(a, start), dot3(a, d))) break;
    }
    if (clip.empty()) continue;
    return false;  // a t in [0,1] strictly inside every constraint
  }
  return true;
}

void throw_if_overlapping_3d(const Assembly& a, const std::vector<PairSpace3>& pairs,
                             double tolerance) {
  std::ostringstream overlaps, close;
  int n_overlap = 0, n_close = 0;
  for (const PairSpace3& pr : pairs) {
    // Exact: the origin strictly inside a relaxed piece (overlap_depth > tolerance then).
    if (!pr.overlapping) continue;
    if (pr.clearance > 0) {
      // Inside the obstacle grown by the clearance.
      if (n_close++ < 10) {
        close << (n_close > 1 ? "; " : "") << '"' << a.parts[pr.i].name << "\" and \""
              << a.parts[pr.j].name << "\" (clearance " << number_text(pr.clearance) << ' '
              << a.units << ')';
      }
      continue;
    }
    if (n_overlap++ < 10) {
      overlaps << (n_overlap > 1 ? "; " : "") << '"' << a.parts[pr.i].name << "\" and \""
               << a.parts[pr.j].name << "\" by " << pr.overlap_depth << ' ' << a.units;
      // A pair with a tolerance of its own (Assembly::pair_rules) says which.
      if (pr.tolerance != tolerance) overlaps << " (tolerance " << pr.tolerance << ')';
    }
  }
  if (n_overlap > 0) {
    std::ostringstream msg;
    msg << "initial placement overlaps beyond the tolerance " << tolerance << ": "
        << overlaps.str();
    if (n_overlap > 10) msg << " (and " << n_overlap - 10 << " more pairs)";
    throw BadInputError(msg.str());
  }
  if (n_close > 0) {
    std::ostringstream msg;
    msg << "initial placement: parts closer than their clearance: " << close.str();
    if (n_close > 10) msg << " (and " << n_close - 10 << " more pairs)";
    throw BadInputError(msg.str());
  }
}

}  // namespace tsep::detail
