#include "geometry/convex_pieces_2d.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <random>
#include <set>
#include <utility>

#include "geometry_test_shapes.hpp"

namespace tsep::detail {
namespace {

using test::cross;
using test::part_of;
using test::polygon_area2;
using test::rect;
using test::rect_ring;
using test::ring_area2;

// Whether p lies strictly inside the region (even-odd over all rings; p on no ring).
bool strictly_inside(const Polygon2& region, const QPoint2& p) {
  bool inside = false;
  auto ring_test = [&](const std::vector<Vec2>& ring) {
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const QPoint2 a{to_rational(ring[k].x), to_rational(ring[k].y)};
      const QPoint2 b{to_rational(ring[(k + 1) % ring.size()].x),
                      to_rational(ring[(k + 1) % ring.size()].y)};
      if ((a.y > p.y) != (b.y > p.y)) {
        const Q x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
        if (x > p.x) inside = !inside;
      }
    }
  };
  ring_test(region.outer);
  for (const auto& h : region.holes) ring_test(h);
  return inside;
}

// Whether the closed segment [p, q] meets the interior of the convex polygon c.
bool segment_meets_open_convex(const QPoint2& p, const QPoint2& q, const ConvexPolygon2& c) {
  Q lo = 0, hi = 1;
  bool lo_open = false, hi_open = false;
  const std::size_t n = c.vertices.size();
  for (std::size_t k = 0; k < n; ++k) {
    const QPoint2& a = c.vertices[k];
    const QPoint2& b = c.vertices[(k + 1) % n];
    // inside: cross(a, b, x) > 0, linear in t along the segment.
    const Q f0 = cross(a, b, p), f1 = cross(a, b, q), slope = f1 - f0;
    if (sgn(slope) == 0) {
      if (sgn(f0) <= 0) return false;
      continue;
    }
    const Q t = -f0 / slope;  // f = 0 there
    if (sgn(slope) > 0) {
      if (t > lo || (t == lo && !lo_open)) {
        lo = t;
        lo_open = true;
      }
    } else {
      if (t < hi || (t == hi && !hi_open)) {
        hi = t;
        hi_open = true;
      }
    }
  }
  return lo < hi || (lo == hi && !lo_open && !hi_open);
}

// Convex polygons with disjoint interiors: some edge line of one has the other on its outer
// closed side (separating axis theorem for convex polygons).
bool interiors_disjoint(const ConvexPolygon2& a, const ConvexPolygon2& b) {
  auto separates = [](const ConvexPolygon2& p, const ConvexPolygon2& q) {
    const std::size_t n = p.vertices.size();
    for (std::size_t k = 0; k < n; ++k) {
      bool all_out = true;
      for (const QPoint2& v : q.vertices) {
        if (sgn(cross(p.vertices[k], p.vertices[(k + 1) % n], v)) > 0) all_out = false;
      }
      if (all_out) return true;
    }
    return false;
  };
  return separates(a, b) || separates(b, a);
}

// Checks the contract of convex_pieces_2d for a part whose regions do not overlap, returns
// the number of pieces.
int check_pieces(const Part& part) {
  const std::vector<ConvexPolygon2> pieces = convex_pieces_2d(part);
  std::set<std::pair<double, double>> input;
  Q area2 = 0;
  for (const Polygon2& r : part.regions) {
    area2 += ring_area2(r.outer);
    for (const Vec2& v : r.outer) input.insert({v.x, v.y});
    for (const auto& h : r.holes) {
      area2 += ring_area2(h);  // clockwise: negative
      for (const Vec2& v : h) input.insert({v.x, v.y});
    }
  }
  Q sum = 0;
  for (const ConvexPolygon2& c : pieces) {
    const std::size_t n = c.vertices.size();
    EXPECT_GE(n, 3u);
    int wraps = 0;  // edge directions go round once: convex, not just locally convex
    for (std::size_t k = 0; k < n; ++k) {
      const QPoint2& a = c.vertices[k];
      const QPoint2& b = c.vertices[(k + 1) % n];
      const QPoint2& d = c.vertices[(k + 2) % n];
      EXPECT_GT(sgn(cross(a, b, d)), 0) << "not strictly convex";
      EXPECT_TRUE(input.count({to_double(a.x), to_double(a.y)})) << "new vertex";
      EXPECT_EQ(a.x, to_rational(to_double(a.x)));
      const bool up_ab = b.y > a.y || (b.y == a.y && b.x > a.x);
      const bool up_bd = d.y > b.y || (d.y == b.y && d.x > b.x);
      if (!up_ab && up_bd) ++wraps;
    }
    EXPECT_EQ(wraps, 1);
    sum += polygon_area2(c.vertices);
    // Inside the part: the vertex centroid is inside some region and no ring edge crosses the
    // piece's interior.
    QPoint2 g{0, 0};
    for (const QPoint2& v : c.vertices) g = {g.x + v.x, g.y + v.y};
    g = {g.x / Q(static_cast<long>(n)), g.y / Q(static_cast<long>(n))};
    bool in_some = false;
    for (const Polygon2& r : part.regions) {
      in_some = in_some || strictly_inside(r, g);
      auto edges = [&](const std::vector<Vec2>& ring) {
        for (std::size_t k = 0; k < ring.size(); ++k) {
          const QPoint2 p{to_rational(ring[k].x), to_rational(ring[k].y)};
          const QPoint2 q{to_rational(ring[(k + 1) % ring.size()].x),
                          to_rational(ring[(k + 1) % ring.size()].y)};
          EXPECT_FALSE(segment_meets_open_convex(p, q, c)) << "ring edge inside a piece";
        }
      };
      edges(r.outer);
      for (const auto& h : r.holes) edges(h);
    }
    EXPECT_TRUE(in_some);
  }
  EXPECT_EQ(sum, area2) << "pieces do not cover the part exactly";
  for (std::size_t a = 0; a < pieces.size(); ++a) {
    for (std::size_t b = a + 1; b < pieces.size(); ++b) {
      EXPECT_TRUE(interiors_disjoint(pieces[a], pieces[b])) << "pieces overlap";
    }
  }
  return static_cast<int>(pieces.size());
}

TEST(ConvexPieces2d, SquareIsOnePiece) { EXPECT_EQ(check_pieces(part_of({rect(0, 0, 1, 1)})), 1); }

TEST(ConvexPieces2d, StraightVerticesAreDropped) {
  // A square with its edge midpoints as vertices: one piece with the four corners.
  Part p =
      part_of({Polygon2{{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}}, {}}});
  EXPECT_EQ(check_pieces(p), 1);
  EXPECT_EQ(convex_pieces_2d(p)[0].vertices.size(), 4u);
}

TEST(ConvexPieces2d, ConvexPolygonIsOnePiece) {
  std::vector<Vec2> ring;
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * std::acos(-1.0) * k / 64;
    ring.push_back({std::cos(a), std::sin(a)});  // arbitrary doubles, still strictly convex
  }
  EXPECT_EQ(check_pieces(part_of({Polygon2{ring, {}}})), 1);
}

TEST(ConvexPieces2d, LShapeIsTwoPieces) {
  Part p = part_of({Polygon2{{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, {}}});
  EXPECT_EQ(check_pieces(p), 2);
}

TEST(ConvexPieces2d, USlotIsThreePieces) {
  Part p =
      part_of({Polygon2{{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}, {}}});
  const int n = check_pieces(p);
  EXPECT_GE(n, 3);
  EXPECT_LE(n, 4);
  std::printf("[ pieces ] U slot: %d\n", n);
}

TEST(ConvexPieces2d, FrameWithHole) {
  Part p = part_of({Polygon2{rect_ring(0, 0, 10, 10), {rect_ring(3, 3, 7, 7, true)}}});
  const int n = check_pieces(p);
  EXPECT_GE(n, 4);
  EXPECT_LE(n, 5);
  std::printf("[ pieces ] square frame: %d\n", n);
}

TEST(ConvexPieces2d, TwoHoles) {
  Part p = part_of({Polygon2{rect_ring(0, 0, 10, 4),
                             {rect_ring(1, 1, 3, 3, true), rect_ring(6, 1, 8, 3, true)}}});
  const int n = check_pieces(p);
  EXPECT_LE(n, 8);
  std::printf("[ pieces ] plate with two holes: %d\n", n);
}

TEST(ConvexPieces2d, CombAndSeveralRegions) {
  // A comb with four teeth and a separate box: regions are decomposed independently.
  Part p = part_of({Polygon2{{{0, 0},
                              {7, 0},
                              {7, 3},
                              {6, 3},
                              {6, 1},
                              {5, 1},
                              {5, 3},
                              {4, 3},
                              {4, 1},
                              {3, 1},
                              {3, 3},
                              {2, 3},
                              {2, 1},
                              {1, 1},
                              {1, 3},
                              {0, 3}},
                             {}},
                    rect(10, 0, 11, 1)});
  const int n = check_pieces(p);
  EXPECT_LE(n, 6 + 1);
  std::printf("[ pieces ] comb (4 teeth) + box: %d\n", n);
}

TEST(ConvexPieces2d, OverlappingRegionsKeepTheirPieces) {
  Part p = part_of({rect(0, 0, 2, 2), rect(1, 1, 3, 3)});
  EXPECT_EQ(convex_pieces_2d(p).size(), 2u);
}

TEST(ConvexPieces2d, CrossingRingsAreBadInput) {
  Part p = part_of({Polygon2{{{0, 0}, {2, 2}, {2, 0}, {0, 2}}, {}}});  // a bow tie
  EXPECT_ANY_THROW(convex_pieces_2d(p));
}

TEST(ConvexPieces2d, RandomStarPolygons) {
  std::mt19937 rng(12345);
  long total_vertices = 0, total_pieces = 0, lower_bound = 0;
  for (int iter = 0; iter < 200; ++iter) {
    const int n = 3 + iter % 25;
    std::vector<Vec2> outer = test::random_star(rng, n, 0, 0, 4, 20);
    Polygon2 region{outer, {}};
    // With n >= 8 the star's edges stay > 3 from the centre: room for a hole.
    if (iter % 3 == 0 && n >= 8) region.holes.push_back(rect_ring(-1, -1, 1, 1, true));
    const int pieces = check_pieces(part_of({region}));
    // A convex partition needs at least ceil(r / 2) + 1 pieces for r reflex corners (each
    // diagonal resolves at most two); with a hole the bound is loose, count the outer only.
    int r = 0;
    for (int k = 0; k < n; ++k) {
      const Vec2 &a = outer[(k + n - 1) % n], &b = outer[k], &c = outer[(k + 1) % n];
      if ((b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x) < 0) ++r;
    }
    lower_bound += (r + 1) / 2 + 1;
    total_vertices += n;
    total_pieces += pieces;
    if (HasFailure()) {
      ADD_FAILURE() << "iteration " << iter;
      break;
    }
  }
  std::printf("[ pieces ] 200 random stars: %ld vertices, %ld pieces (lower bound %ld)\n",
              total_vertices, total_pieces, lower_bound);
}

TEST(ConvexPieces2d, LargeStarIsFast) {
  std::mt19937 rng(7);
  Part p = part_of({Polygon2{test::random_star(rng, 2000, 0, 0, 5000, 20000), {}}});
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<ConvexPolygon2> pieces = convex_pieces_2d(p);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  Q sum = 0;
  for (const auto& c : pieces) sum += polygon_area2(c.vertices);
  EXPECT_EQ(sum, ring_area2(p.regions[0].outer));
  std::printf("[ pieces ] star with 2000 vertices: %zu pieces in %.1f ms\n", pieces.size(), ms);
  EXPECT_LT(ms, 2000.0);
}

}  // namespace
}  // namespace tsep::detail
