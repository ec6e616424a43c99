// Pair obstacles of 3D parts built piece by piece as motions need them (Section 5.1).
//
// Culling, three tests before a piece's hull is built, each implied by the motion entering the
// interior of the relaxed piece, so none drops a piece that could answer yes:
// 1. Boxes. The piece A (+) (-B) (A of part j, B of part i) lies in the box
//    [lo_A - hi_B, hi_A - lo_B]; relaxed by tol it lies in the piece eroded by a ball of radius
//    tol (every facet moved in by tol |a|_up >= tol |a|), so in that box shrunk by tol on every
//    side. The test runs in doubles on boxes rounded outwards and widened by a margin of 1e-9
//    times the scene's scale (1 + the largest coordinate of boxes and motion), a thousand
//    times more than the doubles' rounding of the differences and quotients it computes (a
//    few ulps of values bounded by that scale). The part boxes cull the same way first.
// 2. Facets of A and of -B. For every direction n the eroded piece satisfies
//    n.x <= h_A(n) + h_B(-n) - tol |n|, with the support functions h over the pieces' vertices;
//    with |n| rounded down that is an exact rational test, on the facet normals of A and B (the
//    sum's facets that need no hull), that the motion must pass before the hull is built.
//    It is filtered in doubles first: a facet direction whose rounded rhs and slope rule the
//    motion out by more than a bound on their rounding (1e-12 of the magnitudes summed, some
//    ten thousand times the doubles' error) spares the piece with no rational arithmetic; the
//    exact test runs only when no facet does.
// 3. The exact test on the built piece (its facets from the hull, offsets relaxed).
// For a pair with a clearance, A is the piece of part j grown by the clearance's cube (its own
// vertices, facets and box), so the three tests hold as they are.
#include "cspace/lazy_obstacle_3d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "cspace/segment_clip.hpp"
#include "exact/rounding.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Q dot3(const QPoint3& a, const QPoint3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

std::array<double, 3> approx(const QPoint3& p) {
  return {to_double(p.x), to_double(p.y), to_double(p.z)};
}

bool finite3(const std::array<double, 3>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// Whether x0 + t u for some t in [0, t_max] lies in the box [lo - grow, hi + grow] (closed;
// grow < 0 shrinks it), in doubles.
bool slab_meets(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                const std::array<double, 3>& x0, const std::array<double, 3>& u, double t_max,
                double grow) {
  double t0 = 0.0, t1 = t_max;
  for (int c = 0; c < 3; ++c) {
    const double l = lo[c] - grow, h = hi[c] + grow;
    if (!(l <= h)) return false;  // shrunk away
    if (u[c] == 0.0) {
      if (x0[c] < l || x0[c] > h) return false;
      continue;
    }
    double a = (l - x0[c]) / u[c], b = (h - x0[c]) / u[c];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

// Whether some t (t > 0 for a ray, 0 <= t <= 1 for a segment) satisfies every strict
// constraint rhs_k - t slope_k > 0 that `next` yields (it returns false when there are no more).
template <class Next>
bool clip_enters(bool ray, Next&& next) {
  Q rhs, slope;
  if (!ray) {
    StrictClip clip;
    while (next(rhs, slope)) {
      if (!clip.add(rhs, slope)) return false;
    }
    return !clip.empty();
  }
  Q lo = 0, hi = 0;
  bool bounded = false;
  while (next(rhs, slope)) {
    const int sg = sgn(slope);
    if (sg == 0) {
      if (sgn(rhs) <= 0) return false;
      continue;
    }
    Q t = rhs / slope;
    if (sg > 0) {
      if (!bounded || t < hi) hi = std::move(t);
      bounded = true;
    } else if (t > lo) {
      lo = std::move(t);
    }
    if (bounded && hi <= lo) return false;
  }
  return true;
}

// Test 3: the motion s + t d against the built piece, exactly.
bool piece_entered(const ObstaclePiece3& piece, const QPoint3& s, const QPoint3& d, bool ray) {
  std::size_t k = 0;
  return clip_enters(ray, [&](Q& rhs, Q& slope) {
    if (k == piece.normals.size()) return false;
    rhs = piece.offsets[k] - dot3(piece.normals[k], s);
    slope = dot3(piece.normals[k], d);
    ++k;
    return true;
  });
}

Q max_dot(const std::vector<QPoint3>& vertices, const QPoint3& n) {
  Q best = dot3(n, vertices.front());
  for (std::size_t v = 1; v < vertices.size(); ++v) {
    Q d = dot3(n, vertices[v]);
    if (d > best) best = std::move(d);
  }
  return best;
}

// Test 2: the motion against the half-spaces n.x < h_A(n) + h_B(-n) - tol |n|_down for the facet
// normals n of A and -m for the facet normals m of B (whose offsets are A's and B's own).
bool facets_allow(const ConvexPolyhedron3& a, const ConvexPolyhedron3& b, const QPoint3& s,
                  const QPoint3& d, bool ray, const Q& tol) {
  std::size_t k = 0;
  const std::size_t na = a.normals.size(), n = na + b.normals.size();
  return clip_enters(ray, [&](Q& rhs, Q& slope) {
    if (k == n) return false;
    QPoint3 normal;
    Q offset;
    if (k < na) {
      normal = a.normals[k];
      offset = a.offsets[k] + max_dot(b.vertices, {-normal.x, -normal.y, -normal.z});
    } else {
      const QPoint3& m = b.normals[k - na];
      normal = {-m.x, -m.y, -m.z};
      offset = max_dot(a.vertices, normal) + b.offsets[k - na];
    }
    if (sgn(tol) > 0) offset -= tol * norm_down_3d_q(normal);
    rhs = offset - dot3(normal, s);
    slope = dot3(normal, d);
    ++k;
    return true;
  });
}

// Test 2 in doubles: true when one facet direction alone rules out every point of the motion
// (t in [0, 1], or t > 0 for a ray) with a margin above the rounding; false when undecided.
bool facets_rule_out(const ApproxPiece3& a, const ApproxPiece3& b, const std::array<double, 3>& s,
                     const std::array<double, 3>& d, bool ray, double tol) {
  if (!a.ok || !b.ok) return false;
  // The direction n with offset own + max over the other piece's vertices w of sign * (n . w).
  auto rules_out = [&](const std::array<double, 3>& n, double own, const ApproxPiece3& other,
                       double sign) {
    double best = -kInf, best_mag = 0.0;
    for (const auto& w : other.vertices) {
      const double v = sign * (n[0] * w[0] + n[1] * w[1] + n[2] * w[2]);
      if (v > best) best = v;
      best_mag = std::max(best_mag,
                          std::fabs(n[0] * w[0]) + std::fabs(n[1] * w[1]) + std::fabs(n[2] * w[2]));
    }
    const double norm = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double rhs = own + best - tol * norm - (n[0] * s[0] + n[1] * s[1] + n[2] * s[2]);
    const double slope = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
    const double rhs_err =
        1e-12 * (std::fabs(own) + best_mag + 2 * tol * norm + std::fabs(n[0] * s[0]) +
                 std::fabs(n[1] * s[1]) + std::fabs(n[2] * s[2]));
    const double slope_err =
        1e-12 * (std::fabs(n[0] * d[0]) + std::fabs(n[1] * d[1]) + std::fabs(n[2] * d[2]));
    const double rhs_hi = rhs + rhs_err, slope_lo = slope - slope_err;
    if (!std::isfinite(rhs_hi) || !std::isfinite(slope_lo)) return false;
    return ray ? rhs_hi <= 0 && slope_lo >= 0 : rhs_hi <= std::min(0.0, slope_lo);
  };
  for (std::size_t k = 0; k < a.normals.size(); ++k) {
    // A's facet n: offset c_n + h_B(-n).
    if (rules_out(a.normals[k], a.offsets[k], b, -1.0)) return true;
  }
  for (std::size_t k = 0; k < b.normals.size(); ++k) {
    // B's facet m: the direction -m with offset h_A(-m) + c_m.
    const std::array<double, 3>& m = b.normals[k];
    if (rules_out({-m[0], -m[1], -m[2]}, b.offsets[k], a, 1.0)) return true;
  }
  return false;
}

}  // namespace

ApproxPiece3 approx_piece_3d(const ConvexPolyhedron3& piece) {
  ApproxPiece3 out;
  out.ok = true;
  for (const QPoint3& v : piece.vertices) {
    out.vertices.push_back(approx(v));
    out.ok = out.ok && finite3(out.vertices.back());
  }
  for (std::size_t k = 0; k < piece.normals.size(); ++k) {
    // Scaled to a largest component of 1 (exactly a power of two apart from rounding of the
    // division): large primitive normals would overflow their squares.
    const std::array<double, 3> n = approx(piece.normals[k]);
    const double big = std::max({std::fabs(n[0]), std::fabs(n[1]), std::fabs(n[2])});
    out.ok = out.ok && std::isfinite(big) && big > 0;
    if (!out.ok) break;
    out.normals.push_back({n[0] / big, n[1] / big, n[2] / big});
    out.offsets.push_back(to_double(piece.offsets[k]) / big);
    out.ok = out.ok && std::isfinite(out.offsets.back());
  }
  return out;
}

LazyObstacles3::LazyObstacles3(std::vector<std::vector<ConvexPolyhedron3>> pieces, double tolerance)
    : LazyObstacles3(std::move(pieces), std::vector<double>{}, tolerance) {}

LazyObstacles3::Side LazyObstacles3::side_of(std::vector<ConvexPolyhedron3> pieces) {
  Side out;
  out.part = Box{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}};
  for (const ConvexPolyhedron3& piece : pieces) {
    Box b{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}};
    for (const QPoint3& v : piece.vertices) {
      const Q* c[3] = {&v.x, &v.y, &v.z};
      for (int a = 0; a < 3; ++a) {
        b.lo[a] = std::min(b.lo[a], to_double_down(*c[a]));
        b.hi[a] = std::max(b.hi[a], to_double_up(*c[a]));
      }
    }
    for (int a = 0; a < 3; ++a) {
      out.part.lo[a] = std::min(out.part.lo[a], b.lo[a]);
      out.part.hi[a] = std::max(out.part.hi[a], b.hi[a]);
    }
    out.boxes.push_back(b);
    out.approx.push_back(approx_piece_3d(piece));
  }
  out.pieces = std::move(pieces);
  return out;
}

LazyObstacles3::LazyObstacles3(std::vector<std::vector<ConvexPolyhedron3>> pieces,
                               std::vector<double> pair_tolerances, double tolerance,
                               std::vector<double> pair_clearances) {
  const std::size_t k = pieces.size();
  const std::size_t n_pairs = k * (k > 0 ? k - 1 : 0) / 2;
  if (pair_tolerances.empty()) pair_tolerances.assign(n_pairs, tolerance);
  if (pair_tolerances.size() != n_pairs) {
    throw InternalError("LazyObstacles3: one tolerance per pair expected");
  }
  if (pair_clearances.empty()) pair_clearances.assign(n_pairs, 0.0);
  if (pair_clearances.size() != n_pairs) {
    throw InternalError("LazyObstacles3: one clearance per pair expected");
  }
  for (const double t : pair_tolerances) {
    if (!(t >= 0.0) || !std::isfinite(t)) throw BadInputError("tolerance must be >= 0");
    tol_q_.push_back(to_rational(t));
  }
  tolerance_ = std::move(pair_tolerances);
  clearance_ = pair_clearances;
  for (std::size_t p = 0; p < k; ++p) parts_.push_back(side_of(std::move(pieces[p])));
  // A part grown by the same clearance for several pairs is grown once.
  grown_.resize(n_pairs);
  std::vector<std::pair<std::pair<std::size_t, double>, std::shared_ptr<const Side>>> made;
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) {
      const std::size_t slot = pair_slot(static_cast<int>(i), static_cast<int>(j));
      const double c = pair_clearances[slot];
      if (c == 0.0) continue;
      if (tolerance_[slot] != 0.0) {
        throw InternalError("LazyObstacles3: a pair with a clearance and a tolerance");
      }
      for (const auto& [key, side] : made) {
        if (key.first == j && key.second == c) grown_[slot] = side;
      }
      if (!grown_[slot]) {
        grown_[slot] = std::make_shared<const Side>(side_of(grow_pieces_3d(parts_[j].pieces, c)));
        made.push_back({{j, c}, grown_[slot]});
      }
    }
  }
  auto widen_scale = [&](const Side& side) {
    for (const Box& b : side.boxes) {
      for (int a = 0; a < 3; ++a) {
        scale_ = std::max({scale_, 1.0 + std::fabs(b.lo[a]), 1.0 + std::fabs(b.hi[a])});
      }
    }
  };
  for (const Side& side : parts_) widen_scale(side);
  for (const auto& made_side : made) widen_scale(*made_side.second);
  cache_.resize(k * k);
}

LazyObstacles3::PairCache& LazyObstacles3::pair_cache(int i, int j) const {
  std::unique_ptr<PairCache>& pc = cache_[static_cast<std::size_t>(i) * parts_.size() + j];
  if (!pc) {
    pc = std::make_unique<PairCache>();
    pc->slot.assign(parts_[i].pieces.size() * parts_[j].pieces.size(), 0);
  }
  return *pc;
}

bool LazyObstacles3::built_piece(int i, int j, std::size_t a, std::size_t b) const {
  const std::unique_ptr<PairCache>& pc = cache_[static_cast<std::size_t>(i) * parts_.size() + j];
  return pc && pc->slot[a * parts_[i].pieces.size() + b] != 0;
}

const ObstaclePiece3& LazyObstacles3::piece(int i, int j, std::size_t a, std::size_t b,
                                            const std::function<void()>& tick) const {
  PairCache& pc = pair_cache(i, j);
  const int slot = pc.slot[a * parts_[i].pieces.size() + b];
  if (slot > 0) return pc.pieces[slot - 1];
  ObstaclePiece3 built = obstacle_piece_3d(frame(i, j).pieces[a], parts_[i].pieces[b]);
  relax_offsets_3d(built, tol(i, j));
  const ObstaclePiece3& kept = store(i, j, a, b, std::move(built));
  if (tick) tick();
  return kept;
}

const ObstaclePiece3& LazyObstacles3::store(int i, int j, std::size_t a, std::size_t b,
                                            ObstaclePiece3 relaxed) const {
  PairCache& pc = pair_cache(i, j);
  int& slot = pc.slot[a * parts_[i].pieces.size() + b];
  if (slot == 0) {
    pc.pieces.push_back(std::move(relaxed));
    slot = static_cast<int>(pc.pieces.size());
    ++built_;
  }
  return pc.pieces[slot - 1];
}

bool LazyObstacles3::enters(int i, int j, const QPoint3& from, const QPoint3& dir, bool ray,
                            const std::function<void()>& tick) const {
  if (i == j || i < 0 || j < 0 || i >= parts() || j >= parts()) {
    throw InternalError("LazyObstacles3::enters: bad pair");
  }
  if (i < j) return enters_ordered(i, j, from, dir, ray, tick);
  // x' = p_j - p_i = -x.
  return enters_ordered(j, i, {-from.x, -from.y, -from.z}, {-dir.x, -dir.y, -dir.z}, ray, tick);
}

bool LazyObstacles3::enters_ordered(int i, int j, const QPoint3& from, const QPoint3& dir, bool ray,
                                    const std::function<void()>& tick) const {
  const std::array<double, 3> x0 = approx(from), u = approx(dir);
  const bool cull = finite3(x0) && finite3(u);
  double m = 0.0;
  if (cull) {
    double s = scale_;
    for (int c = 0; c < 3; ++c) {
      s = std::max(s, 1.0 + std::fabs(x0[c]));
      if (!ray) s = std::max(s, 1.0 + std::fabs(x0[c] + u[c]));
    }
    m = 1e-9 * s;
  }
  const double t_max = ray ? kInf : 1.0;
  const Side& fj = frame(i, j);
  const double tolerance = tol(i, j);
  const Q& tol_q = tol_q_[pair_slot(i, j)];
  const double grow = m - tolerance;  // the margin, less the erosion by the tolerance
  auto meets = [&](const Box& bj, const Box& bi) {
    if (!cull) return true;
    const std::array<double, 3> lo{bj.lo[0] - bi.hi[0], bj.lo[1] - bi.hi[1], bj.lo[2] - bi.hi[2]};
    const std::array<double, 3> hi{bj.hi[0] - bi.lo[0], bj.hi[1] - bi.lo[1], bj.hi[2] - bi.lo[2]};
    return slab_meets(lo, hi, x0, u, t_max, grow);
  };
  if (!meets(fj.part, parts_[i].part)) return false;
  const std::vector<Box>& boxes_j = fj.boxes;
  const std::vector<Box>& boxes_i = parts_[i].boxes;
  std::size_t tested = 0;
  for (std::size_t a = 0; a < boxes_j.size(); ++a) {
    if (!meets(boxes_j[a], parts_[i].part)) {
      culled_ += static_cast<long>(boxes_i.size());
      continue;
    }
    for (std::size_t b = 0; b < boxes_i.size(); ++b) {
      if (!meets(boxes_j[a], boxes_i[b])) {
        ++culled_;
        continue;
      }
      // The facet tests of many pieces add up too (curved parts meet thousands of them).
      if (tick && (++tested & 63) == 0) tick();
      if (!built_piece(i, j, a, b) &&
          ((cull && facets_rule_out(fj.approx[a], parts_[i].approx[b], x0, u, ray, tolerance)) ||
           !facets_allow(fj.pieces[a], parts_[i].pieces[b], from, dir, ray, tol_q))) {
        ++spared_;
        continue;
      }
      if (piece_entered(piece(i, j, a, b, tick), from, dir, ray)) return true;
    }
  }
  return false;
}

PairSpace3 LazyObstacles3::initial_overlap(int i, int j, const std::function<void()>& tick) const {
  if (!(i < j) || i < 0 || j >= parts()) throw InternalError("LazyObstacles3: bad pair");
  PairSpace3 out;
  out.i = i;
  out.j = j;
  out.pieces_i = static_cast<int>(parts_[i].pieces.size());
  out.pieces_j = static_cast<int>(parts_[j].pieces.size());
  const double tolerance = tol(i, j);
  const Q& tol_q = tol_q_[pair_slot(i, j)];
  out.tolerance = tolerance;
  const Side& fj = frame(i, j);
  out.clearance = clearance_[pair_slot(i, j)];
  // The origin strictly inside the relaxed A (+) (-B) needs it inside the piece's box shrunk by
  // the tolerance (test 1) and strictly inside the facets of A and -B (test 2).
  const std::array<double, 3> zero{0.0, 0.0, 0.0};
  const double grow = 1e-9 * scale_ - tolerance;
  auto overlap = [&](const Box& bj, const Box& bi) {
    const std::array<double, 3> lo{bj.lo[0] - bi.hi[0], bj.lo[1] - bi.hi[1], bj.lo[2] - bi.hi[2]};
    const std::array<double, 3> hi{bj.hi[0] - bi.lo[0], bj.hi[1] - bi.lo[1], bj.hi[2] - bi.lo[2]};
    return slab_meets(lo, hi, zero, zero, 0.0, grow);
  };
  if (!overlap(fj.part, parts_[i].part)) return out;
  const QPoint3 origin{Q(0), Q(0), Q(0)};
  std::size_t tested = 0;
  for (std::size_t a = 0; a < parts_[j].pieces.size(); ++a) {
    if (!overlap(fj.boxes[a], parts_[i].part)) continue;
    for (std::size_t b = 0; b < parts_[i].pieces.size(); ++b) {
      if (!overlap(fj.boxes[a], parts_[i].boxes[b])) continue;
      if (tick && (++tested & 63) == 0) tick();
      if (facets_rule_out(fj.approx[a], parts_[i].approx[b], zero, zero, false, tolerance) ||
          !facets_allow(fj.pieces[a], parts_[i].pieces[b], origin, origin, false, tol_q)) {
        ++spared_;
        continue;
      }
      ObstaclePiece3 built = obstacle_piece_3d(frame(i, j).pieces[a], parts_[i].pieces[b]);
      out.overlap_depth = std::max(out.overlap_depth, origin_depth_3d(built));
      relax_offsets_3d(built, tolerance);
      out.overlapping = out.overlapping || std::all_of(built.offsets.begin(), built.offsets.end(),
                                                       [](const Q& c) { return sgn(c) > 0; });
      store(i, j, a, b, std::move(built));
      if (tick) tick();
    }
  }
  return out;
}

}  // namespace tsep::detail
