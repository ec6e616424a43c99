#include "cspace/pair_space_2d.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include "geometry_test_shapes.hpp"

namespace tsep::detail {
namespace {

using test::part_of;
using test::rect;
using test::rect_ring;

// Part i moves relative to the fixed part j.
PairSpace2 pair_of(const Part& i, const Part& j, double tol = 0.0) {
  return build_pair_space_2d(0, 1, convex_pieces_2d(i), convex_pieces_2d(j), tol);
}

QPoint2 dir(long x, long y) { return {Q(x), Q(y)}; }

bool same_dir(const QPoint2& a, const QPoint2& b) {
  return a.x * b.y == a.y * b.x && sgn(Q(a.x * b.x + a.y * b.y)) > 0;
}

Q abs_max(const QPoint2& p) { return std::max(abs(p.x), abs(p.y)); }

// Independent ray test: the segment from the origin to T u, with T u beyond every obstacle
// vertex (the pieces lie in the box of half-width R, so t u inside one needs t <= R / |u|).
bool ray_free(const std::vector<ObstaclePiece2>& obstacle, const QPoint2& u, double tol) {
  Q r = 0;
  for (const auto& piece : obstacle)
    for (const auto& v : piece.vertices) r = std::max(r, abs_max(v));
  const Q t = r / abs_max(u) + 1;
  return segment_avoids_obstacle(obstacle, {0, 0}, {t * u.x, t * u.y}, tol);
}

bool cone_contains(const PairSpace2& ps, const QPoint2& u) {
  for (const QPoint2& n : ps.cone_normals)
    if (sgn(Q(n.x * u.x + n.y * u.y)) < 0) return false;
  return true;
}

// Checks separating against the independent ray test and the cone normals on a set of
// directions: the arc ends, slight rotations of them, the axes and the diagonals.
void check_consistent(const PairSpace2& ps) {
  std::vector<QPoint2> dirs;
  for (long x = -2; x <= 2; ++x)
    for (long y = -2; y <= 2; ++y)
      if (x != 0 || y != 0) dirs.push_back(dir(x, y));
  for (const DirectionArc& a : ps.separating) {
    if (a.full) continue;
    for (const QPoint2& d : {a.from, a.to}) {
      dirs.push_back(d);
      for (const Q& eps : {Q(1, 1000), Q(-1, 1000)}) {
        dirs.push_back({d.x - eps * d.y, d.y + eps * d.x});
      }
    }
  }
  for (const QPoint2& u : dirs) {
    const bool in = direction_in(ps.separating, u);
    EXPECT_EQ(in, !ps.overlapping && ray_free(ps.obstacle, u, ps.tolerance))
        << "u = (" << u.x << ", " << u.y << ")";
    if (ps.convex) {
      EXPECT_EQ(in, cone_contains(ps, u)) << "u = (" << u.x << ", " << u.y << ")";
    }
  }
}

// A block resting on a table: touching along an edge; free: the closed upper half-plane.
TEST(PairSpace2d, BlockOnTable) {
  const Part table = part_of({rect(0, -1, 4, 0)}), block = part_of({rect(1, 0, 2, 1)});
  const PairSpace2 ps = pair_of(block, table);
  ASSERT_EQ(ps.separating.size(), 1u);
  EXPECT_FALSE(ps.separating[0].full);
  EXPECT_TRUE(same_dir(ps.separating[0].from, dir(1, 0)));
  EXPECT_TRUE(same_dir(ps.separating[0].to, dir(-1, 0)));
  EXPECT_TRUE(ps.convex);
  ASSERT_EQ(ps.cone_normals.size(), 2u);
  EXPECT_TRUE(same_dir(ps.cone_normals[0], dir(0, 1)));
  EXPECT_TRUE(same_dir(ps.cone_normals[1], dir(0, 1)));
  EXPECT_FALSE(ps.overlapping);
  EXPECT_EQ(ps.overlap_depth, 0.0);
  EXPECT_TRUE(direction_in(ps.separating, dir(1, 0)));
  EXPECT_TRUE(direction_in(ps.separating, dir(-3, 0)));
  EXPECT_TRUE(direction_in(ps.separating, dir(5, 1)));
  EXPECT_FALSE(direction_in(ps.separating, dir(5, -1)));
  EXPECT_FALSE(direction_in(ps.separating, dir(0, 0)));
  // Sliding along the table top passes (touching); pushing into it fails.
  EXPECT_TRUE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), dir(10, 0), 0.0));
  EXPECT_TRUE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), dir(0, 10), 0.0));
  EXPECT_FALSE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), {Q(1), Q(-1, 100)}, 0.0));
  EXPECT_FALSE(segment_avoids_obstacle(ps.obstacle, dir(-1, 1), dir(1, -1), 0.0));
  check_consistent(ps);
}

// A peg in a zero-clearance slot: only +y is free.
TEST(PairSpace2d, PegInSlot) {
  const Part slot =
      part_of({Polygon2{{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}, {}}});
  const Part peg = part_of({rect(1, 1, 2, 4)});
  const PairSpace2 ps = pair_of(peg, slot);
  ASSERT_EQ(ps.separating.size(), 1u);
  EXPECT_TRUE(same_dir(ps.separating[0].from, dir(0, 1)));
  EXPECT_TRUE(same_dir(ps.separating[0].to, dir(0, 1)));
  EXPECT_TRUE(ps.convex);
  ASSERT_EQ(ps.cone_normals.size(), 3u);
  EXPECT_TRUE(cone_contains(ps, dir(0, 5)));
  EXPECT_FALSE(cone_contains(ps, dir(0, -5)));
  EXPECT_FALSE(cone_contains(ps, {Q(1, 1000), Q(1)}));
  EXPECT_TRUE(direction_in(ps.separating, dir(0, 7)));
  EXPECT_FALSE(direction_in(ps.separating, {Q(1, 1000000), Q(1)}));
  EXPECT_FALSE(direction_in(ps.separating, {Q(-1, 1000000), Q(1)}));
  EXPECT_TRUE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), dir(0, 10), 0.0));
  EXPECT_FALSE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), {Q(1, 100), Q(10)}, 0.0));
  EXPECT_FALSE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), dir(1, 0), 0.0));
  EXPECT_EQ(ps.pieces_i, 1);
  std::printf("[ pieces ] slot %d, peg %d, obstacle pieces %zu\n", ps.pieces_j, ps.pieces_i,
              ps.obstacle.size());
  check_consistent(ps);

  // A contact tolerance opens the single direction to an arc around +y.
  const double tol = 1.0 / 64;
  const PairSpace2 relaxed = pair_of(peg, slot, tol);
  ASSERT_EQ(relaxed.separating.size(), 1u);
  EXPECT_FALSE(same_dir(relaxed.separating[0].from, relaxed.separating[0].to));
  EXPECT_TRUE(relaxed.convex);
  EXPECT_EQ(relaxed.cone_normals.size(), 2u);
  EXPECT_TRUE(direction_in(relaxed.separating, {Q(1, 1000), Q(1)}));
  EXPECT_TRUE(direction_in(relaxed.separating, {Q(-1, 1000), Q(1)}));
  EXPECT_FALSE(direction_in(relaxed.separating, dir(1, 0)));
  EXPECT_TRUE(segment_avoids_obstacle(relaxed.obstacle, dir(0, 0), {Q(1, 100), Q(10)}, tol));
  EXPECT_FALSE(segment_avoids_obstacle(relaxed.obstacle, dir(0, 0), dir(1, 0), tol));
  check_consistent(relaxed);
}

// A peg 2^-10 wider on each side than its slot: overlapping by that depth; a tolerance of at
// least the depth makes the placement valid and frees +y.
TEST(PairSpace2d, OverlappingPegAndTolerance) {
  const double e = 1.0 / 1024;
  const Part slot =
      part_of({Polygon2{{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}, {}}});
  const Part peg = part_of({rect(1 - e, 1, 2 + e, 4)});
  const PairSpace2 ps = pair_of(peg, slot);
  EXPECT_TRUE(ps.overlapping);
  EXPECT_DOUBLE_EQ(ps.overlap_depth, e);
  EXPECT_TRUE(ps.separating.empty());
  EXPECT_FALSE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), dir(0, 10), 0.0));
  check_consistent(ps);

  EXPECT_TRUE(pair_of(peg, slot, e / 2).overlapping);
  for (double tol : {e, 2 * e}) {
    const PairSpace2 relaxed = pair_of(peg, slot, tol);
    EXPECT_FALSE(relaxed.overlapping) << tol;
    EXPECT_DOUBLE_EQ(relaxed.overlap_depth, e);  // the depth itself is not relaxed
    EXPECT_TRUE(direction_in(relaxed.separating, dir(0, 1))) << tol;
    EXPECT_FALSE(direction_in(relaxed.separating, dir(1, 0))) << tol;
    EXPECT_TRUE(segment_avoids_obstacle(relaxed.obstacle, dir(0, 0), dir(0, 10), tol));
    check_consistent(relaxed);
  }
  // tol == depth: the relaxed slot walls touch the peg exactly: a single direction again.
  const PairSpace2 exact = pair_of(peg, slot, e);
  ASSERT_EQ(exact.separating.size(), 1u);
  EXPECT_TRUE(same_dir(exact.separating[0].from, exact.separating[0].to));
}

// Two squares far apart: separated, the free arc exceeds pi.
TEST(PairSpace2d, FarApartSquares) {
  const Part a = part_of({rect(0, 0, 1, 1)}), b = part_of({rect(3, 0, 4, 1)});
  const PairSpace2 ps = pair_of(b, a);  // CO = [-4,-2] x [-1,1]
  ASSERT_EQ(ps.separating.size(), 1u);
  EXPECT_TRUE(same_dir(ps.separating[0].from, dir(-2, -1)));
  EXPECT_TRUE(same_dir(ps.separating[0].to, dir(-2, 1)));
  EXPECT_FALSE(ps.convex);
  EXPECT_TRUE(ps.cone_normals.empty());
  EXPECT_FALSE(direction_in(ps.separating, dir(-1, 0)));
  EXPECT_TRUE(direction_in(ps.separating, dir(-2, 1)));
  EXPECT_TRUE(direction_in(ps.separating, dir(1, 0)));
  EXPECT_TRUE(direction_in(ps.separating, dir(0, -1)));
  EXPECT_FALSE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), dir(-3, 0), 0.0));
  EXPECT_TRUE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), dir(-2, 0), 0.0));  // touching
  // Along the tangent: touches the corner (-2, 1) only.
  EXPECT_TRUE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), dir(-8, 4), 0.0));
  check_consistent(ps);

  // With a huge tolerance the relaxed obstacle vanishes: every direction is free.
  const PairSpace2 gone = pair_of(b, a, 2.0);
  ASSERT_EQ(gone.separating.size(), 1u);
  EXPECT_TRUE(gone.separating[0].full);
  EXPECT_FALSE(gone.convex);
  check_consistent(gone);
}

// A part inside a closed frame (with clearance, and filling the hole): no direction.
TEST(PairSpace2d, PartInsideClosedFrame) {
  const Part frame = part_of({Polygon2{rect_ring(0, 0, 10, 10), {rect_ring(3, 3, 7, 7, true)}}});
  for (const Part& inner : {part_of({rect(4, 4, 6, 6)}), part_of({rect(3, 3, 7, 7)})}) {
    const PairSpace2 ps = pair_of(inner, frame);
    EXPECT_TRUE(ps.separating.empty());
    EXPECT_FALSE(ps.overlapping);
    EXPECT_TRUE(ps.convex);  // the cone {0}: the two must keep their relative position
    EXPECT_TRUE(cone_contains(ps, dir(0, 0)));
    for (const QPoint2& u : {dir(1, 0), dir(0, 1), dir(-1, 0), dir(0, -1), dir(1, 1)})
      EXPECT_FALSE(cone_contains(ps, u));
    EXPECT_TRUE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), dir(0, 0), 0.0));
    EXPECT_FALSE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), dir(0, 30), 0.0));
    check_consistent(ps);
  }
  // Inside with clearance 1: short moves are free.
  const PairSpace2 ps = pair_of(part_of({rect(4, 4, 6, 6)}), frame);
  EXPECT_TRUE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), dir(1, 1), 0.0));
  EXPECT_FALSE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), {Q(11, 10), Q(0)}, 0.0));
}

// Two squares touching at one vertex: the open quadrant towards the other is blocked.
TEST(PairSpace2d, TouchingAtAVertex) {
  const Part a = part_of({rect(0, 0, 1, 1)}), b = part_of({rect(1, 1, 2, 2)});
  const PairSpace2 ps = pair_of(b, a);  // CO = [-2,0]^2, origin at its corner
  ASSERT_EQ(ps.separating.size(), 1u);
  EXPECT_TRUE(same_dir(ps.separating[0].from, dir(0, -1)));
  EXPECT_TRUE(same_dir(ps.separating[0].to, dir(-1, 0)));
  EXPECT_FALSE(ps.convex);  // 3 pi / 2
  EXPECT_FALSE(direction_in(ps.separating, dir(-1, -1)));
  EXPECT_TRUE(direction_in(ps.separating, dir(-1, 0)));
  EXPECT_TRUE(direction_in(ps.separating, dir(0, -1)));
  EXPECT_TRUE(direction_in(ps.separating, dir(1, -1)));
  EXPECT_TRUE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), dir(-5, 0), 0.0));
  EXPECT_FALSE(segment_avoids_obstacle(ps.obstacle, dir(0, 0), dir(-1, -1), 0.0));
  check_consistent(ps);
}

// A vertex of a triangle resting on an edge, and a vertex in a vertex (a V-notch).
TEST(PairSpace2d, VertexContacts) {
  const Part table = part_of({rect(-5, -1, 5, 0)});
  const Part tip = part_of({Polygon2{{{1, 0}, {2, 1}, {0, 1}}, {}}});
  const PairSpace2 on_edge = pair_of(tip, table);
  ASSERT_EQ(on_edge.separating.size(), 1u);
  EXPECT_TRUE(same_dir(on_edge.separating[0].from, dir(1, 0)));
  EXPECT_TRUE(same_dir(on_edge.separating[0].to, dir(-1, 0)));
  check_consistent(on_edge);

  // A V-notch holding a matching wedge: free directions between the two flanks, |x| <= y.
  const Part notch = part_of({Polygon2{{{-3, -1}, {3, -1}, {3, 3}, {0, 0}, {-3, 3}}, {}}});
  const Part wedge = part_of({Polygon2{{{0, 0}, {2, 2}, {-2, 2}}, {}}});
  const PairSpace2 v = pair_of(wedge, notch);
  ASSERT_EQ(v.separating.size(), 1u);
  EXPECT_TRUE(same_dir(v.separating[0].from, dir(1, 1)));
  EXPECT_TRUE(same_dir(v.separating[0].to, dir(-1, 1)));
  EXPECT_TRUE(v.convex);
  EXPECT_TRUE(direction_in(v.separating, dir(0, 1)));
  EXPECT_FALSE(direction_in(v.separating, dir(2, 1)));
  check_consistent(v);
}

TEST(PairSpace2d, ObstaclePieceIsTheMinkowskiDifference) {
  ConvexPolygon2 a{{{Q(0), Q(0)}, {Q(2), Q(0)}, {Q(1), Q(1)}}};
  ConvexPolygon2 b{{{Q(0), Q(0)}, {Q(1), Q(0)}, {Q(1), Q(1)}, {Q(0), Q(1)}}};
  const ObstaclePiece2 p = obstacle_piece_2d(a, b);
  // Triangle (+) [-1,0]^2: edge angles 0 (both bottoms, merged), 90, 135, 180, 225, 270.
  EXPECT_EQ(p.vertices.size(), 6u);
  EXPECT_EQ(p.normals.size(), 6u);
  EXPECT_EQ(p.vertices[0].x, -1);
  EXPECT_EQ(p.vertices[0].y, -1);
  EXPECT_EQ(p.vertices[1].x, 2);
  EXPECT_EQ(p.vertices[1].y, -1);
  for (std::size_t k = 0; k < p.vertices.size(); ++k) {
    for (const QPoint2& v : p.vertices) {  // every vertex on the inner side of every edge
      EXPECT_LE(p.normals[k].x * v.x + p.normals[k].y * v.y, p.offsets[k]);
    }
  }
}

TEST(PairSpace2d, NormUpIsTheSmallestUpperDouble) {
  for (const QPoint2& a : {dir(3, 4), dir(1, 1), dir(1, 2), dir(7, -3), dir(0, 5)}) {
    const double s = norm_up(a);
    const Q n2 = a.x * a.x + a.y * a.y;
    EXPECT_GE(Q(s) * Q(s), n2);
    const Q below(std::nextafter(s, 0.0));
    EXPECT_LT(below * below, n2);
  }
  EXPECT_EQ(norm_up(dir(3, 4)), 5.0);
}

// Part j fixed, i moving; random star polygons and rectangles on an integer grid, so that
// edge and vertex contacts are common.
Part random_part(std::mt19937& rng) {
  std::uniform_int_distribution<int> kind(0, 2), n(3, 9), c(-3, 3), size(1, 3);
  switch (kind(rng)) {
    case 0:
      return part_of({Polygon2{test::random_star(rng, n(rng), c(rng), c(rng), 1.5, 4), {}}});
    case 1: {  // one to three boxes (regions may overlap)
      std::vector<Polygon2> regions;
      const int k = 1 + size(rng) % 3;
      for (int r = 0; r < k; ++r) {
        const int x = c(rng), y = c(rng);
        regions.push_back(rect(x, y, x + size(rng), y + size(rng)));
      }
      return part_of(regions);
    }
    default: {  // a frame with a hole
      const int x = c(rng), y = c(rng), w = 3 + size(rng);
      return part_of({Polygon2{rect_ring(x, y, x + w + 2, y + w + 2),
                               {rect_ring(x + 1, y + 1, x + w + 1, y + w + 1, true)}}});
    }
  }
}

// Independent obstacle: conv{a - b} by Andrew's monotone chain over all vertex differences.
std::vector<ObstaclePiece2> brute_obstacle(const std::vector<ConvexPolygon2>& pi,
                                           const std::vector<ConvexPolygon2>& pj) {
  std::vector<ObstaclePiece2> out;
  for (const auto& a : pj) {
    for (const auto& b : pi) {
      std::vector<QPoint2> pts;
      for (const auto& p : a.vertices)
        for (const auto& q : b.vertices) pts.push_back({p.x - q.x, p.y - q.y});
      std::sort(pts.begin(), pts.end(), [](const QPoint2& u, const QPoint2& v) {
        return u.x < v.x || (u.x == v.x && u.y < v.y);
      });
      std::vector<QPoint2> hull(2 * pts.size());
      std::size_t k = 0;
      for (std::size_t s = 0; s < pts.size(); ++s) {
        while (k >= 2 && sgn(test::cross(hull[k - 2], hull[k - 1], pts[s])) <= 0) --k;
        hull[k++] = pts[s];
      }
      for (std::size_t s = pts.size() - 1, lower = k + 1; s-- > 0;) {
        while (k >= lower && sgn(test::cross(hull[k - 2], hull[k - 1], pts[s])) <= 0) --k;
        hull[k++] = pts[s];
      }
      hull.resize(k - 1);
      ObstaclePiece2 piece;
      piece.vertices = hull;
      for (std::size_t e = 0; e < hull.size(); ++e) {
        const QPoint2& v = hull[e];
        const QPoint2& w = hull[(e + 1) % hull.size()];
        QPoint2 n{w.y - v.y, v.x - w.x};
        piece.offsets.push_back(n.x * v.x + n.y * v.y);
        piece.normals.push_back(n);  // norms_up left empty: computed on use
      }
      out.push_back(std::move(piece));
    }
  }
  return out;
}

TEST(PairSpace2d, RandomPairsAgreeWithIndependentRayTests) {
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> coord(-40, 40);
  // Large tolerances shrink pieces until edges vanish (the clipping path) or pieces disappear.
  const double tols[] = {0.0, 0.0, 1.0 / 16, 0.3, 0.7, 1.6};
  int pairs = 0, overlapping = 0, touching = 0, convex = 0, full = 0, empty = 0, arcs = 0;
  long directions = 0;
  for (int iter = 0; iter < 300 && !HasFailure(); ++iter) {
    // Mostly valid placements: redraw overlapping ones a few times.
    const double tol = tols[iter % 6];
    std::vector<ConvexPolygon2> ci, cj;
    PairSpace2 ps;
    for (int attempt = 0; attempt < 4; ++attempt) {
      cj = convex_pieces_2d(random_part(rng));
      ci = convex_pieces_2d(random_part(rng));
      ps = build_pair_space_2d(0, 1, ci, cj, tol);
      if (!ps.overlapping) break;
    }
    const std::vector<ObstaclePiece2> brute = brute_obstacle(ci, cj);
    ASSERT_EQ(brute.size(), ps.obstacle.size());
    for (std::size_t k = 0; k < brute.size(); ++k) {
      // Same polygon: same vertex cycle up to rotation.
      const auto& u = brute[k].vertices;
      const auto& v = ps.obstacle[k].vertices;
      ASSERT_EQ(u.size(), v.size());
      std::size_t shift = 0;
      while (shift < v.size() && !(v[shift].x == u[0].x && v[shift].y == u[0].y)) ++shift;
      ASSERT_LT(shift, v.size());
      for (std::size_t s = 0; s < u.size(); ++s) {
        EXPECT_EQ(u[s].x, v[(s + shift) % v.size()].x);
        EXPECT_EQ(u[s].y, v[(s + shift) % v.size()].y);
      }
    }
    // Directions: random, arc ends and their slight rotations, the directions of all obstacle
    // vertices (tangents and contacts) and their slight rotations.
    std::vector<QPoint2> dirs;
    for (int k = 0; k < 60; ++k) {
      QPoint2 d{Q(coord(rng)), Q(coord(rng))};
      if (sgn(d.x) != 0 || sgn(d.y) != 0) dirs.push_back(d);
    }
    auto add_with_neighbours = [&dirs](const QPoint2& d) {
      if (sgn(d.x) == 0 && sgn(d.y) == 0) return;
      dirs.push_back(d);
      for (const Q& eps : {Q(1, 4096), Q(-1, 4096)})
        dirs.push_back({d.x - eps * d.y, d.y + eps * d.x});
    };
    for (const auto& a : ps.separating)
      if (!a.full) {
        add_with_neighbours(a.from);
        add_with_neighbours(a.to);
      }
    for (const auto& piece : ps.obstacle)
      for (const auto& v : piece.vertices) add_with_neighbours(v);
    for (const QPoint2& u : dirs) {
      const bool in = direction_in(ps.separating, u);
      const bool expected = !ps.overlapping && ray_free(brute, u, tol);
      ASSERT_EQ(in, expected) << "iteration " << iter << " tol " << tol << " u = (" << u.x << ", "
                              << u.y << ")";
      if (ps.convex) {
        ASSERT_EQ(in, cone_contains(ps, u)) << "iteration " << iter;
      }
      ++directions;
    }
    ++pairs;
    overlapping += ps.overlapping;
    convex += ps.convex;
    full += !ps.separating.empty() && ps.separating[0].full;
    empty += ps.separating.empty() && !ps.overlapping;
    arcs += static_cast<int>(ps.separating.size());
    bool touch = false;  // the origin on some piece boundary
    for (const auto& piece : brute) {
      bool on = true, zero = false;
      for (const Q& c : piece.offsets) {
        on = on && sgn(c) >= 0;
        zero = zero || sgn(c) == 0;
      }
      touch = touch || (on && zero);
    }
    touching += touch;
  }
  std::printf(
      "[ random ] %d pairs, %ld directions: %d overlapping, %d touching, %d convex, %d full, "
      "%d empty, %d arcs\n",
      pairs, directions, overlapping, touching, convex, full, empty, arcs);
}

}  // namespace
}  // namespace tsep::detail

namespace tsep::detail {
namespace {

// Non-dyadic coordinates (0.1 steps) and a small tolerance; and the cost of large pairs.
TEST(PairSpace2d, ScaledRandomPairsAndTiming) {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> coord(-40, 40);
  auto scaled = [](Part p, double s) {
    for (Polygon2& r : p.regions) {
      for (Vec2& v : r.outer) v = {v.x * s, v.y * s};
      for (auto& h : r.holes)
        for (Vec2& v : h) v = {v.x * s, v.y * s};
    }
    return p;
  };
  for (int iter = 0; iter < 60 && !HasFailure(); ++iter) {
    const auto cj = convex_pieces_2d(scaled(random_part(rng), 0.1));
    const auto ci = convex_pieces_2d(scaled(random_part(rng), 0.1));
    const double tol = iter % 2 ? 1e-3 : 0.0;
    const PairSpace2 ps = build_pair_space_2d(0, 1, ci, cj, tol);
    const std::vector<ObstaclePiece2> brute = brute_obstacle(ci, cj);
    for (int k = 0; k < 100; ++k) {
      const QPoint2 u{Q(coord(rng)), Q(coord(rng))};
      if (sgn(u.x) == 0 && sgn(u.y) == 0) continue;
      ASSERT_EQ(direction_in(ps.separating, u), !ps.overlapping && ray_free(brute, u, tol))
          << "iteration " << iter;
    }
  }

  const auto t0 = std::chrono::steady_clock::now();
  const Part big_j = part_of({Polygon2{test::random_star(rng, 200, 0, 0, 100, 400), {}}});
  const Part big_i = part_of({Polygon2{test::random_star(rng, 200, 900, 0, 100, 400), {}}});
  const auto cj = convex_pieces_2d(big_j), ci = convex_pieces_2d(big_i);
  const auto t1 = std::chrono::steady_clock::now();
  const PairSpace2 ps = build_pair_space_2d(0, 1, ci, cj, 0.01);
  const auto t2 = std::chrono::steady_clock::now();
  EXPECT_FALSE(ps.overlapping);
  std::printf(
      "[ timing ] two 200-gon stars: %zu x %zu pieces in %.1f ms, %zu obstacle pieces "
      "and %zu arcs in %.1f ms\n",
      ci.size(), cj.size(), std::chrono::duration<double, std::milli>(t1 - t0).count(),
      ps.obstacle.size(), ps.separating.size(),
      std::chrono::duration<double, std::milli>(t2 - t1).count());
}

}  // namespace
}  // namespace tsep::detail

namespace tsep::detail {
namespace {

// Scaling by a power of two changes no decision (norm_up scales exactly too), but moves the
// coordinates in and out of the range where the double filters apply: tiny and huge parts
// take the exact fallbacks and must give the same arcs.
TEST(PairSpace2d, PowerOfTwoScalingChangesNothing) {
  std::mt19937 rng(5);
  auto scaled = [](const std::vector<ConvexPolygon2>& pieces, int e) {
    std::vector<ConvexPolygon2> out = pieces;
    const Q f = to_rational(std::ldexp(1.0, e));
    for (auto& c : out)
      for (auto& v : c.vertices) v = {v.x * f, v.y * f};
    return out;
  };
  for (int iter = 0; iter < 40 && !HasFailure(); ++iter) {
    const auto cj = convex_pieces_2d(random_part(rng)), ci = convex_pieces_2d(random_part(rng));
    const double tol = iter % 2 ? 0.25 : 0.0;
    const PairSpace2 ref = build_pair_space_2d(0, 1, ci, cj, tol);
    for (int e : {-520, -60, 300, 480}) {
      const PairSpace2 ps =
          build_pair_space_2d(0, 1, scaled(ci, e), scaled(cj, e), std::ldexp(tol, e));
      EXPECT_EQ(ps.overlapping, ref.overlapping) << iter << " " << e;
      EXPECT_EQ(ps.convex, ref.convex) << iter << " " << e;
      ASSERT_EQ(ps.separating.size(), ref.separating.size()) << iter << " " << e;
      for (std::size_t k = 0; k < ps.separating.size(); ++k) {
        EXPECT_EQ(ps.separating[k].full, ref.separating[k].full);
        EXPECT_EQ(ps.separating[k].from.x, ref.separating[k].from.x) << iter << " " << e;
        EXPECT_EQ(ps.separating[k].from.y, ref.separating[k].from.y) << iter << " " << e;
        EXPECT_EQ(ps.separating[k].to.x, ref.separating[k].to.x) << iter << " " << e;
        EXPECT_EQ(ps.separating[k].to.y, ref.separating[k].to.y) << iter << " " << e;
      }
    }
  }
}

}  // namespace
}  // namespace tsep::detail
