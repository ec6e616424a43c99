// The contact tolerance of 3D pair spaces: every obstacle piece relaxed on its own to
// a_k.x <= c_k - tol |a_k|_up, its vertices and remaining facets checked against a brute-force
// enumeration (every triple of relaxed planes solved exactly), pieces relaxed away dropped, and
// the overlap flags and depths of the initial placement.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "cspace/pair_space_3d.hpp"
#include "cspace/separate_3d.hpp"
#include "geometry/convex_pieces_3d.hpp"
#include "geometry_test_shapes_3d.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {
namespace {

using test::box;
using test::box_part;
using test::dot3;
using test::pieces_part;

using Key = std::array<Q, 3>;
Key key(const QPoint3& p) { return {p.x, p.y, p.z}; }
QPoint3 qp(double x, double y, double z) {
  return {to_rational(x), to_rational(y), to_rational(z)};
}
QPoint3 sub(const QPoint3& a, const QPoint3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
QPoint3 cross(const QPoint3& a, const QPoint3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
bool is_zero(const QPoint3& a) { return sgn(a.x) == 0 && sgn(a.y) == 0 && sgn(a.z) == 0; }

// A prism over a polygon (any order: the hull sorts it out), z in [z0, z1].
ConvexPiece3 prism(const std::vector<std::array<double, 2>>& poly, double z0, double z1) {
  ConvexPiece3 piece;
  for (double z : {z0, z1})
    for (const auto& [x, y] : poly) piece.vertices.push_back({x, y, z});
  return piece;
}

// |a|_up, computed here on its own: the smallest double whose square is >= a.a, found by
// bisection over the doubles between 0 and 2 * sqrt of the rounded square.
double independent_norm_up(const QPoint3& a) {
  const Q n2 = dot3(a, a);
  double lo = 0.0, hi = 2.0 * std::sqrt(to_double(n2)) + 1.0;  // hi^2 >= n2, lo^2 < n2
  while (std::nextafter(lo, hi) < hi) {
    const double mid = lo + (hi - lo) / 2;
    if (mid <= lo || mid >= hi) break;
    (Q(mid) * Q(mid) >= n2 ? hi : lo) = mid;
  }
  return hi;
}

// The relaxed polytope by brute force: every triple of relaxed planes with independent normals
// meets in one point (Cramer's rule in Q); the vertices are those points inside every relaxed
// half-space, the facets the constraints whose plane holds three non-collinear vertices.
struct Brute {
  bool solid = false;  // the vertices span a volume
  std::set<Key> vertices;
  std::set<Key> facets;                 // normals
  std::vector<std::pair<Key, Q>> rows;  // (normal, relaxed offset) of the facets
};

Brute brute_relax(const ObstaclePiece3& piece, double tol) {
  const std::size_t n = piece.normals.size();
  std::vector<Q> c(n);
  for (std::size_t k = 0; k < n; ++k) {
    c[k] = piece.offsets[k] - to_rational(tol) * to_rational(independent_norm_up(piece.normals[k]));
  }
  Brute out;
  std::vector<QPoint3> verts;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const QPoint3 &a = piece.normals[i], &b = piece.normals[j], &d = piece.normals[k];
        const QPoint3 bxd = cross(b, d), dxa = cross(d, a), axb = cross(a, b);
        const Q det = dot3(a, bxd);
        if (sgn(det) == 0) continue;
        // x = (c_i (b x d) + c_j (d x a) + c_k (a x b)) / det.
        const QPoint3 x{(c[i] * bxd.x + c[j] * dxa.x + c[k] * axb.x) / det,
                        (c[i] * bxd.y + c[j] * dxa.y + c[k] * axb.y) / det,
                        (c[i] * bxd.z + c[j] * dxa.z + c[k] * axb.z) / det};
        bool inside = true;
        for (std::size_t m = 0; m < n && inside; ++m) inside = dot3(piece.normals[m], x) <= c[m];
        if (inside && out.vertices.insert(key(x)).second) verts.push_back(x);
      }
  // Solid: four affinely independent vertices.
  for (std::size_t a = 1; a < verts.size() && !out.solid; ++a)
    for (std::size_t b = a + 1; b < verts.size() && !out.solid; ++b)
      for (std::size_t d = b + 1; d < verts.size() && !out.solid; ++d) {
        const QPoint3 u = sub(verts[a], verts[0]), v = sub(verts[b], verts[0]),
                      w = sub(verts[d], verts[0]);
        out.solid = sgn(dot3(cross(u, v), w)) != 0;
      }
  if (!out.solid) return out;
  for (std::size_t m = 0; m < n; ++m) {
    std::vector<QPoint3> on;
    for (const QPoint3& v : verts)
      if (dot3(piece.normals[m], v) == c[m]) on.push_back(v);
    bool plane = false;
    for (std::size_t a = 1; a < on.size() && !plane; ++a)
      for (std::size_t b = a + 1; b < on.size() && !plane; ++b)
        plane = !is_zero(cross(sub(on[a], on[0]), sub(on[b], on[0])));
    if (plane) {
      out.facets.insert(key(piece.normals[m]));
      out.rows.push_back({key(piece.normals[m]), c[m]});
    }
  }
  return out;
}

// relax_obstacle_piece_3d agrees with the brute force: the same vertices (sorted, each once),
// the same facets with their relaxed offsets (in the piece's order), or nullopt exactly when
// the brute force finds no volume. Returns whether the relaxed piece is solid.
bool expect_relaxation_matches(const ObstaclePiece3& piece, double tol, const std::string& what) {
  const std::optional<ObstaclePiece3> r = relax_obstacle_piece_3d(piece, tol);
  const Brute b = brute_relax(piece, tol);
  EXPECT_EQ(r.has_value(), b.solid) << what;
  if (!r || !b.solid) return false;
  std::set<Key> got;
  for (const QPoint3& v : r->vertices) got.insert(key(v));
  EXPECT_EQ(got.size(), r->vertices.size()) << what << ": a vertex twice";
  EXPECT_TRUE(got == b.vertices) << what << ": " << got.size() << " vertices, brute force "
                                 << b.vertices.size();
  for (std::size_t k = 1; k < r->vertices.size(); ++k) {
    const Key p = key(r->vertices[k - 1]), q = key(r->vertices[k]);
    EXPECT_TRUE(p < q) << what << ": vertices not sorted";
  }
  std::set<Key> normals;
  for (const QPoint3& n : r->normals) normals.insert(key(n));
  EXPECT_TRUE(normals == b.facets)
      << what << ": " << normals.size() << " facets, brute force " << b.facets.size();
  for (std::size_t k = 0; k < r->normals.size(); ++k) {
    const auto it = std::find_if(b.rows.begin(), b.rows.end(),
                                 [&](const auto& row) { return row.first == key(r->normals[k]); });
    if (it != b.rows.end()) {
      EXPECT_EQ(r->offsets[k], it->second) << what;
    }
  }
  // The normals keep the piece's order (a subsequence).
  std::size_t at = 0;
  for (const QPoint3& n : r->normals) {
    while (at < piece.normals.size() && key(piece.normals[at]) != key(n)) ++at;
    EXPECT_LT(at, piece.normals.size()) << what << ": normals out of order";
  }
  return true;
}

ObstaclePiece3 hull_piece(const std::vector<QPoint3>& points) {
  const std::optional<ConvexPolyhedron3> h = convex_hull_3d(points);
  if (!h) throw InternalError("test: flat hull");
  return {h->vertices, h->normals, h->offsets};
}

TEST(PairSpace3Tolerance, NormUpIsTheSmallestDoubleAboveTheNorm) {
  for (const QPoint3& a : {qp(1, 0, 0), qp(1, 1, 0), qp(1, 1, 1), qp(3, 4, 12), qp(-7, 2, 5),
                           qp(123456789, -987654321, 5)}) {
    const double up = norm_up_3d(a);
    EXPECT_EQ(up, independent_norm_up(a));
    EXPECT_GE(Q(up) * Q(up), dot3(a, a));
    const double below = std::nextafter(up, 0.0);
    EXPECT_LT(Q(below) * Q(below), dot3(a, a));
  }
  EXPECT_EQ(norm_up_3d(qp(3, 4, 12)), 13.0);  // exact norms are exact
}

// The rational bounds agree with the doubles where those exist, and hold beyond them: the integer
// normals of pieces whose vertices mix 1 and 1e-301 have entries near 2^2000 (found by fuzz_capi:
// "norm_down: norm exceeds the double range" from a 3D tolerance query).
TEST(PairSpace3Tolerance, RationalNormBoundsHoldAtEveryMagnitude) {
  const std::vector<QPoint3> small = {qp(1, 0, 0),  qp(1, 1, 0),  qp(1, 1, 1),
                                      qp(3, 4, 12), qp(-7, 2, 5), qp(123456789, -987654321, 5)};
  for (const QPoint3& a : small) {
    EXPECT_EQ(norm_up_3d_q(a), Q(norm_up_3d(a)));
    EXPECT_EQ(norm_down_3d_q(a), Q(norm_down_3d(a)));
  }
  EXPECT_EQ(norm_up_3d_q(qp(0, 0, 0)), Q(0));
  for (const long e : {-3000L, -1100L, -60L, 0L, 60L, 1100L, 3000L}) {
    for (const QPoint3& base : small) {
      Q scale(1);
      if (e >= 0) {
        mpq_mul_2exp(scale.get_mpq_t(), scale.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
      } else {
        mpq_div_2exp(scale.get_mpq_t(), scale.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
      }
      // Plus 2^-1100 of the scale on z: zero in the double guess, but not in the exact square.
      Q tiny = scale;
      mpq_div_2exp(tiny.get_mpq_t(), tiny.get_mpq_t(), 1100);
      const QPoint3 a{base.x * scale, base.y * scale, base.z * scale + tiny};
      const Q up = norm_up_3d_q(a), down = norm_down_3d_q(a);
      EXPECT_GE(up * up, dot3(a, a)) << e;
      EXPECT_LE(down * down, dot3(a, a)) << e;
      EXPECT_GT(down, 0) << e;
      // As tight as the doubles at that scale: within 2^-50 relative.
      EXPECT_LE((up - down) * Q(std::ldexp(1.0, 50)), up) << e;
    }
  }
  // Exact norms stay exact at any scale.
  Q big(1);
  mpq_mul_2exp(big.get_mpq_t(), big.get_mpq_t(), 2000);
  EXPECT_EQ(norm_up_3d_q({Q(3) * big, Q(4) * big, Q(12) * big}), Q(13) * big);
  EXPECT_EQ(norm_down_3d_q({Q(3) * big, Q(-4) * big, Q(12) * big}), Q(13) * big);
}

TEST(PairSpace3Tolerance, RelaxedPiecesMatchTheBruteForceOnRandomPairs) {
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> coord(0, 16);
  auto random_piece = [&](bool as_box) {
    if (as_box) {
      const double x = coord(rng) / 8.0, y = coord(rng) / 8.0, z = coord(rng) / 8.0;
      return convex_pieces_3d(
                 box_part({box(x, y, z, x + 0.25 + coord(rng) / 8.0, y + 0.25 + coord(rng) / 8.0,
                               z + 0.25 + coord(rng) / 8.0)}))
          .front();
    }
    for (;;) {
      ConvexPiece3 p;
      for (int v = 0; v < 6; ++v) {
        p.vertices.push_back({coord(rng) / 8.0, coord(rng) / 8.0, coord(rng) / 8.0});
      }
      try {
        return convex_pieces_3d(pieces_part({p})).front();
      } catch (const BadInputError&) {
        // flat: draw again
      }
    }
  };
  int solid = 0, vanished = 0, fewer_facets = 0;
  for (int trial = 0; trial < 14; ++trial) {
    const bool boxes = trial % 4 == 0;
    const ConvexPolyhedron3 a = random_piece(boxes), b = random_piece(boxes || trial % 4 == 1);
    const ObstaclePiece3 piece = obstacle_piece_3d(a, b);
    for (double tol : {1.0 / 64, 0.2, 0.45, 1.5}) {
      const std::string what = "trial " + std::to_string(trial) + ", tol " + std::to_string(tol);
      if (expect_relaxation_matches(piece, tol, what)) {
        ++solid;
        if (relax_obstacle_piece_3d(piece, tol)->normals.size() < piece.normals.size()) {
          ++fewer_facets;
        }
      } else {
        ++vanished;
      }
    }
  }
  // Every path is exercised: solid relaxed pieces, facets that vanish, pieces that vanish.
  EXPECT_GT(solid, 10);
  EXPECT_GT(fewer_facets, 0);
  EXPECT_GT(vanished, 0);
  std::printf("[ relaxed ] %d solid (%d with fewer facets), %d vanished\n", solid, fewer_facets,
              vanished);
}

TEST(PairSpace3Tolerance, AThinPieceWhoseVertexCentroidIsRelaxedAway) {
  // A long spike: a wide triangle at x = 0 and a tiny one at x = 10. The centroid of its six
  // vertices (x = 5) lies where the spike is too thin for tol = 0.3; near x = 0 it is not, so
  // the interior point comes from the exact simplex.
  const std::vector<QPoint3> pts{qp(0, -1, -0.5), qp(0, 1, -0.5),     qp(0, 0, 1.2),
                                 qp(10, 0, 0),    qp(10, 0.01, 0.01), qp(10, -0.01, 0.01)};
  const ObstaclePiece3 spike = hull_piece(pts);
  const double tol = 0.3;
  QPoint3 mid{Q(0), Q(0), Q(0)};
  for (const QPoint3& v : spike.vertices) mid = {mid.x + v.x, mid.y + v.y, mid.z + v.z};
  const Q count(static_cast<long>(spike.vertices.size()));
  mid = {mid.x / count, mid.y / count, mid.z / count};
  bool centroid_inside = true;
  for (std::size_t k = 0; k < spike.normals.size(); ++k) {
    const Q c = spike.offsets[k] - to_rational(tol) * to_rational(norm_up_3d(spike.normals[k]));
    centroid_inside = centroid_inside && dot3(spike.normals[k], mid) < c;
  }
  ASSERT_FALSE(centroid_inside);
  EXPECT_TRUE(expect_relaxation_matches(spike, tol, "spike"));
  // Thicker tolerances relax it away, thinner ones keep it.
  EXPECT_FALSE(expect_relaxation_matches(spike, 0.8, "spike 0.8"));
  EXPECT_TRUE(expect_relaxation_matches(spike, 0.01, "spike 0.01"));
}

TEST(PairSpace3Tolerance, ToleranceZeroAndBoxesAreUnchangedInForm) {
  const ConvexPolyhedron3 a = convex_pieces_3d(box_part({box(0, 1, 2, 3, 5, 4.5)})).front();
  const ConvexPolyhedron3 b = convex_pieces_3d(box_part({box(-1, 0.25, 7, 2, 1, 9)})).front();
  const ObstaclePiece3 piece = obstacle_piece_3d(a, b);
  const auto same = relax_obstacle_piece_3d(piece, 0.0);
  ASSERT_TRUE(same.has_value());
  EXPECT_EQ(same->offsets, piece.offsets);
  // A box stays a box: every face moves in by tol (|e_a|_up = 1), the vertices in box order.
  const auto r = relax_obstacle_piece_3d(piece, 0.25);
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(r->normals.size(), 6u);
  ASSERT_EQ(r->vertices.size(), 8u);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(r->offsets[k], piece.offsets[k] - Q(1, 4));
  EXPECT_TRUE(expect_relaxation_matches(piece, 0.25, "box"));
  EXPECT_THROW(relax_obstacle_piece_3d(piece, -1.0), BadInputError);
  EXPECT_THROW(relax_obstacle_piece_3d(piece, std::numeric_limits<double>::infinity()),
               BadInputError);
}

// The mitred frame around the hole [1, 2]^2 (outer [0, 3]^2, z in [0, 2]): four trapezoid prisms
// with slanted ends, so no obstacle piece against it is a box.
Part mitred_frame(std::string name = "frame") {
  return pieces_part(
      {prism({{0, 0}, {3, 0}, {2, 1}, {1, 1}}, 0, 2), prism({{3, 0}, {3, 3}, {2, 2}, {2, 1}}, 0, 2),
       prism({{3, 3}, {0, 3}, {1, 2}, {2, 2}}, 0, 2),
       prism({{0, 3}, {0, 0}, {1, 1}, {1, 2}}, 0, 2)},
      std::move(name));
}

// A peg 2^-10 wider on each side than its hole: overlapping by that depth; a tolerance of at
// least the depth makes the placement valid, exactly touching at tol = depth, with room at 2x.
TEST(PairSpace3Tolerance, APegTooWideForItsHole) {
  const double e = std::ldexp(1.0, -10);
  const Part frame = mitred_frame();
  const Part peg = pieces_part(
      {prism({{1 - e, 1 - e}, {2 + e, 1 - e}, {2 + e, 2 + e}, {1 - e, 2 + e}}, -1, 3)}, "peg");
  const auto pi = convex_pieces_3d(peg), pj = convex_pieces_3d(frame);
  const PairSpace3 none = build_pair_space_3d(0, 1, pi, pj);
  EXPECT_TRUE(none.overlapping);
  EXPECT_EQ(none.overlap_depth, e);  // axis facets: exact
  EXPECT_TRUE(build_pair_space_3d(0, 1, pi, pj, e / 2).overlapping);
  const QPoint3 o = qp(0, 0, 0);
  for (double tol : {e, 2 * e}) {
    const PairSpace3 ps = build_pair_space_3d(0, 1, pi, pj, tol);
    EXPECT_FALSE(ps.overlapping) << tol;
    EXPECT_EQ(ps.overlap_depth, e) << tol;  // the depth itself is not relaxed
    EXPECT_EQ(ps.tolerance, tol);
    ASSERT_EQ(ps.obstacle.size(), 4u);
    for (const ObstaclePiece3& piece : ps.obstacle) {
      EXPECT_GT(piece.normals.size(), 6u);  // slanted facets: the general path
      EXPECT_TRUE(expect_relaxation_matches(
          obstacle_piece_3d(pj[&piece - ps.obstacle.data()], pi.front()), tol, "peg"));
    }
    // Along the axis out of the hole (the peg reaches z = 3, the frame z = 2): free.
    EXPECT_TRUE(segment_avoids_obstacle_3d(ps.obstacle, o, qp(0, 0, 5)));
    EXPECT_TRUE(segment_avoids_obstacle_3d(ps.obstacle, o, qp(0, 0, -5)));
    EXPECT_FALSE(ray_enters_obstacle_3d(ps, qp(0, 0, 1)));
    // Sideways by 2^-11 and up: free only with room to spare.
    EXPECT_EQ(segment_avoids_obstacle_3d(ps.obstacle, o, qp(e / 2, 0, 5)), tol == 2 * e) << tol;
    EXPECT_EQ(segment_avoids_obstacle_3d(ps.obstacle, o, qp(0, -e / 2, -5)), tol == 2 * e) << tol;
    EXPECT_FALSE(segment_avoids_obstacle_3d(ps.obstacle, o, qp(1.5 * e, 0, 0))) << tol;
    EXPECT_TRUE(ray_enters_obstacle_3d(ps, qp(1, 0, 0)));
  }
  // tol == depth: the relaxed walls touch the peg, every lateral direction is blocked at once.
  const PairSpace3 exact = build_pair_space_3d(0, 1, pi, pj, e);
  int touching = 0;
  for (const ObstaclePiece3& piece : exact.obstacle) {
    touching += std::any_of(piece.offsets.begin(), piece.offsets.end(),
                            [](const Q& c) { return sgn(c) == 0; });
  }
  EXPECT_EQ(touching, 4);
  for (const QPoint3& u : {qp(1e-9, 0, 1), qp(0, -1e-9, 1), qp(1e-9, 1e-9, -1)}) {
    EXPECT_TRUE(ray_enters_obstacle_3d(exact, u));
  }
}

// Two thin hexagonal plates (0.1 thick, not boxes) side by side: their obstacle piece is 0.2
// thick along z, so tol = 0.1 relaxes it to a flat hexagon (no interior: dropped) and larger
// tolerances to nothing; below 0.1 it stays, thinner.
TEST(PairSpace3Tolerance, AThinPlateVanishes) {
  auto hexagon = [](double cx) {
    const double h = std::sqrt(0.75);
    return prism(
        {{cx + 1, 0}, {cx + 0.5, h}, {cx - 0.5, h}, {cx - 1, 0}, {cx - 0.5, -h}, {cx + 0.5, -h}}, 0,
        0.1);
  };
  const auto a = convex_pieces_3d(pieces_part({hexagon(0)}));
  const auto b = convex_pieces_3d(pieces_part({hexagon(3)}));
  const ObstaclePiece3 piece = obstacle_piece_3d(a.front(), b.front());
  EXPECT_TRUE(expect_relaxation_matches(piece, 0.09, "plate 0.09"));
  EXPECT_EQ(relax_obstacle_piece_3d(piece, 0.1), std::nullopt);
  EXPECT_EQ(relax_obstacle_piece_3d(piece, 0.25), std::nullopt);
  EXPECT_FALSE(expect_relaxation_matches(piece, 0.1, "plate 0.1"));
  EXPECT_EQ(build_pair_space_3d(0, 1, b, a, 0.1).obstacle.size(), 0u);
  EXPECT_EQ(build_pair_space_3d(0, 1, b, a, 0.05).obstacle.size(), 1u);
  // The same plates on top of each other overlap by 0.1 (along z): within tol = 0.1 they do not.
  const PairSpace3 on = build_pair_space_3d(0, 1, a, a, 0.1);
  EXPECT_FALSE(on.overlapping);
  EXPECT_EQ(on.overlap_depth, 0.1);
  EXPECT_TRUE(on.obstacle.empty());
  EXPECT_TRUE(build_pair_space_3d(0, 1, a, a, 0.09).overlapping);
}

// The depth is rounded up, exactly: depth <= tol implies not overlapping, whatever the norms.
TEST(PairSpace3Tolerance, DepthAtMostTheToleranceIsNeverOverlapping) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(0, 12);
  int overlapping = 0, within = 0;
  for (int trial = 0; trial < 40; ++trial) {
    ConvexPiece3 p, q;
    for (int v = 0; v < 5; ++v) {
      p.vertices.push_back({coord(rng) / 4.0, coord(rng) / 4.0, coord(rng) / 4.0});
      q.vertices.push_back({coord(rng) / 4.0, coord(rng) / 4.0, coord(rng) / 4.0});
    }
    std::vector<ConvexPolyhedron3> a, b;
    try {
      a = convex_pieces_3d(pieces_part({p}));
      b = convex_pieces_3d(pieces_part({q}));
    } catch (const BadInputError&) {
      continue;
    }
    const PairSpace3 ps = build_pair_space_3d(0, 1, a, b);
    if (!ps.overlapping) continue;
    ++overlapping;
    // At the depth itself and just below it.
    const PairSpace3 at = build_pair_space_3d(0, 1, a, b, ps.overlap_depth);
    EXPECT_FALSE(at.overlapping) << trial;
    within += !at.overlapping;
    const double below = ps.overlap_depth * (1 - 1e-9);
    EXPECT_TRUE(build_pair_space_3d(0, 1, a, b, below).overlapping) << trial;
  }
  EXPECT_GT(overlapping, 5);
  EXPECT_EQ(within, overlapping);
}

}  // namespace
}  // namespace tsep::detail
