// Floorgraphs of 2D pairs (3.3.1): covering and soundness by exact sampling, cells checked
// against the open pieces by exact Motzkin certificates, adjacency and boundedness against the
// exact simplex, connectivity of known assemblies, and cell counts.
//
// Cell counts measured, cells / adjacencies (default options; in brackets the merged slab
// partition, grow, prune and shrink off):
//   one square piece: 4/4 [4/4] (a pinwheel of the edge lines); one hexagon piece: 6/7 [7/8];
//   a diamond: 4/4 [6/8]; L-shaped obstacle (2 pieces): 5/5 [5/5]; block in a closed frame:
//   5/4 [5/4] (1 inside, 4 outside), filling the hole: 5/4 (the isolated start point is a
//   point cell); block in an open U frame: 5/5 [6/6]; zero-clearance slots: vertical 5/5 (a
//   ray on x = 0), horizontal 5/5, slanted 7/10 [7/8] (one segment cell each); peg in slot with
//   tol 1/64: 5/5 [6/6]; frame pieces touching along x = 2: 5/6 (the free line x = 2), with tol
//   1/16: 5/6 [7/8]; 40 random box pairs: 327 cells for 178 obstacle pieces; random star pairs
//   with 10-18 pieces: 20-31 cells.
#include "cspace/floorgraph_2d.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <optional>
#include <random>
#include <set>
#include <string>

#include "exact/exact_simplex.hpp"
#include "geometry_test_shapes.hpp"
#include "tsep/assembly.hpp"
#include "tsep/error.hpp"
#include "tsep/query.hpp"

namespace tsep::detail {
namespace {

using test::part_of;
using test::rect;
using test::rect_ring;

QPoint2 pt(const Q& x, const Q& y) { return {x, y}; }

ConvexPolygon2 poly(std::vector<std::pair<long, long>> v) {
  ConvexPolygon2 p;
  for (const auto& [x, y] : v) p.vertices.push_back({Q(x), Q(y)});
  return p;
}

ConvexPolygon2 box(long x0, long y0, long x1, long y1) {
  return poly({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

// Part i (pieces pi) moves relative to part j (pieces pj).
PairSpace2 pair_of(const std::vector<ConvexPolygon2>& pi, const std::vector<ConvexPolygon2>& pj,
                   double tol = 0.0) {
  return build_pair_space_2d(0, 1, pi, pj, tol);
}

PairSpace2 pair_of(const Part& i, const Part& j, double tol = 0.0) {
  return build_pair_space_2d(0, 1, convex_pieces_2d(i), convex_pieces_2d(j), tol);
}

// Independent of the floorgraph: x is forbidden iff it is strictly inside a relaxed piece.
bool free_point(const PairSpace2& ps, const QPoint2& x) {
  for (const ObstaclePiece2& p : ps.obstacle) {
    bool inside = true;
    for (std::size_t k = 0; k < p.normals.size() && inside; ++k) {
      const Q ax = p.normals[k].x * x.x + p.normals[k].y * x.y;
      inside = ax < relaxed_offset(p, static_cast<int>(k), ps.tolerance);
    }
    if (inside) return false;
  }
  return true;
}

void add_rows(const FloorCell2& c, std::vector<ExactRow>& rows) {
  for (const auto& r : c.ge)
    rows.push_back({{{0, r.n.x}, {1, r.n.y}}, ExactSense::kGreaterEqual, r.c});
  for (const auto& r : c.eq) rows.push_back({{{0, r.n.x}, {1, r.n.y}}, ExactSense::kEqual, r.c});
}

bool feasible(const std::vector<ExactRow>& rows) {
  return exact_feasible_point(2, rows, {ExactBounds{}, ExactBounds{}}).has_value();
}

// Unbounded iff the recession cone {u : n.u >= 0 (ge), n.u = 0 (eq)} has a u with some
// coordinate at least 1 in absolute value (the cone is scale invariant).
bool unbounded_by_simplex(const FloorCell2& c) {
  std::vector<ExactRow> cone;
  for (const auto& r : c.ge)
    cone.push_back({{{0, r.n.x}, {1, r.n.y}}, ExactSense::kGreaterEqual, 0});
  for (const auto& r : c.eq) cone.push_back({{{0, r.n.x}, {1, r.n.y}}, ExactSense::kEqual, 0});
  for (int var = 0; var < 2; ++var) {
    for (int s : {1, -1}) {
      std::vector<ExactRow> rows = cone;
      rows.push_back({{{var, Q(s)}}, ExactSense::kGreaterEqual, 1});
      if (feasible(rows)) return true;
    }
  }
  return false;
}

// Motzkin's transposition theorem: the closed cell misses the open relaxed piece
// {a_k.x < c'_k} iff there are y >= 0 with sum 1, z >= 0 (ge rows), w (eq rows) with
// sum y_k a_k - sum z_j n_j + sum w_i m_i = 0 and sum y_k c'_k - sum z_j c_j + sum w_i e_i <= 0.
bool misses_open_piece(const FloorCell2& c, const ObstaclePiece2& p, double tol) {
  const int ny = static_cast<int>(p.normals.size());
  const int nz = static_cast<int>(c.ge.size());
  const int nw = static_cast<int>(c.eq.size());
  const int n = ny + nz + nw;
  std::vector<ExactBounds> bounds(n);
  for (int k = 0; k < ny + nz; ++k) bounds[k].lower = Q(0);
  std::vector<ExactRow> rows;
  ExactRow sum{{}, ExactSense::kEqual, 1};
  for (int k = 0; k < ny; ++k) sum.entries.push_back({k, Q(1)});
  rows.push_back(sum);
  for (int d = 0; d < 2; ++d) {
    ExactRow r{{}, ExactSense::kEqual, 0};
    for (int k = 0; k < ny; ++k) r.entries.push_back({k, d == 0 ? p.normals[k].x : p.normals[k].y});
    for (int j = 0; j < nz; ++j)
      r.entries.push_back({ny + j, -(d == 0 ? c.ge[j].n.x : c.ge[j].n.y)});
    for (int i = 0; i < nw; ++i)
      r.entries.push_back({ny + nz + i, d == 0 ? c.eq[i].n.x : c.eq[i].n.y});
    rows.push_back(r);
  }
  ExactRow rhs{{}, ExactSense::kLessEqual, 0};
  for (int k = 0; k < ny; ++k) rhs.entries.push_back({k, relaxed_offset(p, k, tol)});
  for (int j = 0; j < nz; ++j) rhs.entries.push_back({ny + j, -c.ge[j].c});
  for (int i = 0; i < nw; ++i) rhs.entries.push_back({ny + nz + i, c.eq[i].c});
  rows.push_back(rhs);
  return exact_feasible_point(n, rows, bounds).has_value();
}

// The sample points: a grid of the given step over the obstacle's box grown by 1, the pieces'
// vertices, points on their edges, and points just off the edges on both sides.
std::vector<QPoint2> samples(const PairSpace2& ps, const Q& step) {
  std::vector<QPoint2> out;
  Q x0 = -1, x1 = 1, y0 = -1, y1 = 1;
  for (const ObstaclePiece2& p : ps.obstacle) {
    for (const QPoint2& v : p.vertices) {
      x0 = std::min(x0, v.x), x1 = std::max(x1, v.x);
      y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
    }
  }
  for (Q x = x0 - 1; x <= x1 + 1; x += step)
    for (Q y = y0 - 1; y <= y1 + 1; y += step) out.push_back({x, y});
  const Q off(1, 1024);
  for (const ObstaclePiece2& p : ps.obstacle) {
    const std::size_t n = p.vertices.size();
    for (std::size_t k = 0; k < n; ++k) {
      const QPoint2& a = p.vertices[k];
      const QPoint2& b = p.vertices[(k + 1) % n];
      for (const Q& t : {Q(0), Q(1, 3), Q(1, 2), Q(2, 3)}) {
        const QPoint2 e{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
        out.push_back(e);
        out.push_back({e.x + off * p.normals[k].x, e.y + off * p.normals[k].y});
        out.push_back({e.x - off * p.normals[k].x, e.y - off * p.normals[k].y});
      }
    }
  }
  return out;
}

struct Check {
  int cells = 0, segments = 0, points = 0, edges = 0;
};

// All properties of a floorgraph of ps, checked exactly; extra: further sample points.
Check check_floorgraph(const PairSpace2& ps, const Floorgraph2& g, const Q& step,
                       const std::vector<QPoint2>& extra = {}) {
  Check out;
  out.cells = static_cast<int>(g.cells.size());
  EXPECT_FALSE(g.cells.empty());
  EXPECT_EQ(g.neighbors.size(), g.cells.size());
  // (a) covering and soundness at the samples.
  std::vector<QPoint2> pts = samples(ps, step);
  pts.insert(pts.end(), extra.begin(), extra.end());
  for (const QPoint2& x : pts) {
    const bool in_cell = !cells_containing(g, x).empty();
    EXPECT_EQ(free_point(ps, x), in_cell) << "x = (" << x.x << ", " << x.y << ")";
  }
  // (b) cells: non-empty, free (a certificate per piece), drawing vertices inside, bounded flag.
  for (std::size_t a = 0; a < g.cells.size(); ++a) {
    const FloorCell2& c = g.cells[a];
    std::vector<ExactRow> rows;
    add_rows(c, rows);
    EXPECT_TRUE(feasible(rows)) << "cell " << a << " is empty";
    for (const ObstaclePiece2& p : ps.obstacle)
      EXPECT_TRUE(misses_open_piece(c, p, ps.tolerance)) << "cell " << a << " meets a piece";
    EXPECT_FALSE(c.vertices.empty());
    QPoint2 mean{0, 0};
    for (const QPoint2& v : c.vertices) {
      EXPECT_TRUE(cell_contains(c, v));
      EXPECT_TRUE(free_point(ps, v));
      mean.x += v.x / static_cast<long>(c.vertices.size());
      mean.y += v.y / static_cast<long>(c.vertices.size());
    }
    EXPECT_TRUE(cell_contains(c, mean));
    EXPECT_EQ(c.bounded, !unbounded_by_simplex(c)) << "cell " << a;
    if (c.vertices.size() == 2) ++out.segments;
    if (c.vertices.size() == 1) ++out.points;
  }
  // (c) adjacency: symmetric, ascending, exactly the intersecting pairs.
  for (std::size_t a = 0; a < g.cells.size(); ++a) {
    const auto& nb = g.neighbors[a];
    EXPECT_TRUE(std::is_sorted(nb.begin(), nb.end()));
    const std::set<int> listed(nb.begin(), nb.end());
    EXPECT_EQ(listed.size(), nb.size());
    EXPECT_EQ(listed.count(static_cast<int>(a)), 0u);
    out.edges += static_cast<int>(nb.size());
    for (std::size_t b = 0; b < g.cells.size(); ++b) {
      if (a == b) continue;
      std::vector<ExactRow> rows;
      add_rows(g.cells[a], rows);
      add_rows(g.cells[b], rows);
      EXPECT_EQ(listed.count(static_cast<int>(b)) == 1, feasible(rows))
          << "cells " << a << ", " << b;
    }
  }
  return out;
}

// The cells reachable through neighbours from the cells containing x.
std::vector<int> component(const Floorgraph2& g, const QPoint2& x) {
  std::vector<int> seen(g.cells.size(), 0), out;
  std::deque<int> queue;
  for (int c : cells_containing(g, x)) {
    seen[c] = 1;
    queue.push_back(c);
  }
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    out.push_back(c);
    for (int b : g.neighbors[c]) {
      if (seen[b]) continue;
      seen[b] = 1;
      queue.push_back(b);
    }
  }
  return out;
}

bool reaches_unbounded(const Floorgraph2& g, const QPoint2& x) {
  for (int c : component(g, x))
    if (!g.cells[c].bounded) return true;
  return false;
}

void report(const char* name, const Check& c) {
  std::printf("[ cells  ] %s: %d cells (%d segments, %d points), %d adjacencies\n", name, c.cells,
              c.segments, c.points, c.edges / 2);
}

// Checks the default floorgraph and the merged slab partition (no growing, no pruning).
Check check_both(const char* name, const PairSpace2& ps, const Q& step,
                 const std::vector<QPoint2>& extra = {}) {
  const Check partition = check_floorgraph(
      ps, build_floorgraph_2d(ps, Floorgraph2Options{false, false, false}), step, extra);
  const Check grown = check_floorgraph(ps, build_floorgraph_2d(ps), step, extra);
  EXPECT_LE(grown.cells, partition.cells) << name;
  report(name, grown);
  std::printf("[ cells  ] %s, partition: %d cells, %d adjacencies\n", name, partition.cells,
              partition.edges / 2);
  return grown;
}

TEST(Floorgraph2d, NoObstacleIsThePlane) {
  // Two squares far apart with a tolerance that relaxes the whole obstacle away.
  const PairSpace2 ps = pair_of({box(3, 0, 4, 1)}, {box(0, 0, 1, 1)}, 2.0);
  const Floorgraph2 g = build_floorgraph_2d(ps);
  ASSERT_EQ(g.cells.size(), 1u);
  EXPECT_TRUE(g.cells[0].ge.empty());
  EXPECT_TRUE(g.cells[0].eq.empty());
  EXPECT_FALSE(g.cells[0].bounded);
  EXPECT_EQ(g.cells[0].vertices.size(), 4u);
  EXPECT_EQ(cells_containing(g, pt(-7, 100)), std::vector<int>{0});
  check_floorgraph(ps, g, Q(1));
}

// One convex piece: its complement is covered by the half-planes outside its edges.
TEST(Floorgraph2d, SingleConvexPiece) {
  const PairSpace2 square = pair_of({box(3, 0, 4, 1)}, {box(0, 0, 2, 2)});  // [-4,-1] x [-1,2]
  ASSERT_EQ(square.obstacle.size(), 1u);
  const Check c = check_both("square", square, Q(1, 4));
  EXPECT_EQ(c.cells, 4);
  const Floorgraph2 g = build_floorgraph_2d(square);
  // Unbounded cells bounded by the square's own edge lines only, meeting along them (a
  // pinwheel): each cell touches the two cells at its ends and nothing else.
  const ObstaclePiece2& piece = square.obstacle[0];
  for (const FloorCell2& cell : g.cells) {
    EXPECT_FALSE(cell.bounded);
    EXPECT_TRUE(cell.eq.empty());
    for (const auto& r : cell.ge) {
      bool edge_line = false;
      for (std::size_t k = 0; k < piece.normals.size(); ++k) {
        const QPoint2& a = piece.normals[k];
        edge_line =
            edge_line || (r.n.x * a.y == r.n.y * a.x && r.n.x * piece.offsets[k] == a.x * r.c &&
                          r.n.y * piece.offsets[k] == a.y * r.c);
      }
      EXPECT_TRUE(edge_line);
    }
  }
  EXPECT_GE(cells_containing(g, pt(-1, 2)).size(), 2u);  // a corner
  int adjacencies = 0;
  for (const auto& nb : g.neighbors) adjacencies += static_cast<int>(nb.size());
  EXPECT_EQ(adjacencies, 2 * 4);

  // A hexagon: triangle (+) (-triangle).
  const PairSpace2 hexagon =
      pair_of({poly({{0, 0}, {2, 0}, {1, 2}})}, {poly({{0, 0}, {3, 0}, {0, 3}})});
  ASSERT_EQ(hexagon.obstacle.size(), 1u);
  const Check h = check_both("hexagon", hexagon, Q(1, 4));
  EXPECT_LE(h.cells, static_cast<int>(hexagon.obstacle[0].vertices.size()) + 2);

  // A diamond (no vertical edge: the slab half-planes x <= -1, x >= 1 are covered by the
  // grown edge half-planes and pruned).
  const PairSpace2 diamond =
      pair_of({poly({{0, -1}, {1, 0}, {0, 1}, {-1, 0}})}, {poly({{1, 0}, {2, 1}, {1, 2}, {0, 1}})});
  ASSERT_EQ(diamond.obstacle[0].vertices.size(), 4u);
  const Check d = check_both("diamond", diamond, Q(1, 4));
  EXPECT_LE(d.cells, 6);
}

// An L-shaped obstacle (two overlapping pieces): the notch needs its own quadrant.
TEST(Floorgraph2d, LShapedObstacle) {
  const Part frame = part_of({Polygon2{{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}, {}}});
  const Part block = part_of({rect(6, 0, 7, 1)});
  const PairSpace2 ps = pair_of(block, frame);
  EXPECT_EQ(ps.obstacle.size(), 2u);
  const Check c = check_both("L", ps, Q(1, 4));
  EXPECT_LE(c.cells, 6);
  const Floorgraph2 g = build_floorgraph_2d(ps);
  EXPECT_TRUE(reaches_unbounded(g, pt(0, 0)));
  // CO = [-7,-2] x [-1,2] u [-7,-4] x [-1,4]: the notch at the reflex corner (-4, 2) lies in
  // one cell, which stays right of the obstacle's edge x = -4 and above its edge y = 2.
  const std::vector<int> notch = cells_containing(g, pt(-3, 3));
  ASSERT_EQ(notch.size(), 1u);
  EXPECT_TRUE(cell_contains(g.cells[notch[0]], pt(-4, 2)));
  EXPECT_TRUE(cell_contains(g.cells[notch[0]], pt(-2, 4)));
  EXPECT_FALSE(cell_contains(g.cells[notch[0]], pt(-Q(41, 10), 3)));
  EXPECT_FALSE(cell_contains(g.cells[notch[0]], pt(-3, Q(19, 10))));
  EXPECT_TRUE(cells_containing(g, pt(-3, Q(19, 10))).empty());
}

// A block inside a closed frame: its free component is bounded; outside placements are not.
TEST(Floorgraph2d, BoxInBox) {
  const Part frame = part_of({Polygon2{rect_ring(0, 0, 10, 10), {rect_ring(3, 3, 7, 7, true)}}});
  const Part block = part_of({rect(4, 4, 6, 6)});
  const PairSpace2 ps = pair_of(block, frame);
  const Check c = check_both("box in box", ps, Q(1, 2));
  EXPECT_LE(c.cells, 12);
  const Floorgraph2 g = build_floorgraph_2d(ps);
  const std::vector<int> inner = component(g, pt(0, 0));
  ASSERT_FALSE(inner.empty());
  for (int k : inner) EXPECT_TRUE(g.cells[k].bounded);
  // The whole clearance square [-1,1]^2 is one cell.
  EXPECT_EQ(cells_containing(g, pt(1, 1)), cells_containing(g, pt(-1, -1)));
  EXPECT_TRUE(reaches_unbounded(g, pt(20, 0)));
  EXPECT_TRUE(cells_containing(g, pt(3, 0)).empty());  // the block inside the frame's wall

  // Filling the hole exactly: the origin is an isolated free point.
  const PairSpace2 tight = pair_of(part_of({rect(3, 3, 7, 7)}), frame);
  const Check t = check_both("box in box, tight", tight, Q(1, 2));
  const Floorgraph2 gt = build_floorgraph_2d(tight);
  const std::vector<int> at = cells_containing(gt, pt(0, 0));
  ASSERT_FALSE(at.empty());
  for (int k : component(gt, pt(0, 0))) {
    EXPECT_TRUE(gt.cells[k].bounded);
    EXPECT_EQ(gt.cells[k].vertices.size(), 1u);
  }
  EXPECT_GE(t.points, 1);
}

// A block in an open U frame with clearance: an unbounded cell is reachable.
TEST(Floorgraph2d, OpenUFrame) {
  const Part u =
      part_of({Polygon2{{{0, 0}, {6, 0}, {6, 6}, {5, 6}, {5, 1}, {1, 1}, {1, 6}, {0, 6}}, {}}});
  const Part block = part_of({rect(2, 2, 4, 4)});
  const PairSpace2 ps = pair_of(block, u);
  const Check c = check_both("U frame", ps, Q(1, 2));
  EXPECT_LE(c.cells, 10);
  const Floorgraph2 g = build_floorgraph_2d(ps);
  EXPECT_TRUE(reaches_unbounded(g, pt(0, 0)));
  EXPECT_TRUE(cells_containing(g, pt(0, -2)).empty());  // into the U's bottom
}

// Zero-clearance slots: the free set near the start is a segment, covered and connected out.
TEST(Floorgraph2d, ZeroClearanceSlots) {
  // Vertical: a peg exactly as wide as the U slot; only +y is free (a ray on x = 0).
  const Part slot =
      part_of({Polygon2{{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}, {}}});
  const Part peg = part_of({rect(1, 1, 2, 4)});
  const PairSpace2 ps = pair_of(peg, slot);
  const std::vector<QPoint2> on_slot{pt(0, 0), pt(0, Q(1, 3)), pt(0, Q(5, 2)), pt(0, 2)};
  const Check c = check_both("vertical slot", ps, Q(1, 4), on_slot);
  EXPECT_GE(c.segments, 1);
  const Floorgraph2 g = build_floorgraph_2d(ps);
  const std::vector<int> at = cells_containing(g, pt(0, 1));
  ASSERT_FALSE(at.empty());
  EXPECT_TRUE(cells_containing(g, pt(Q(1, 1000), 1)).empty());
  EXPECT_TRUE(reaches_unbounded(g, pt(0, 0)));

  // Horizontal: the same slot turned to open towards +x.
  const Part hslot =
      part_of({Polygon2{{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {0, 3}}, {}}});
  const Part hpeg = part_of({rect(1, 1, 4, 2)});
  const PairSpace2 hs = pair_of(hpeg, hslot);
  const Check hc = check_both("horizontal slot", hs, Q(1, 4), {pt(1, 0), pt(Q(1, 7), 0)});
  EXPECT_GE(hc.segments, 1);
  const Floorgraph2 hg = build_floorgraph_2d(hs);
  EXPECT_FALSE(cells_containing(hg, pt(Q(1, 2), 0)).empty());
  EXPECT_TRUE(cells_containing(hg, pt(Q(1, 2), Q(1, 1000))).empty());
  EXPECT_TRUE(reaches_unbounded(hg, pt(0, 0)));

  // Slanted: a parallelogram sliding between two rails along (1, 1).
  const std::vector<ConvexPolygon2> rails{poly({{0, 0}, {6, 0}, {6, 6}}),
                                          poly({{0, 2}, {6, 8}, {0, 8}})};
  const std::vector<ConvexPolygon2> slider{poly({{2, 2}, {4, 4}, {4, 6}, {2, 4}})};
  const PairSpace2 ss = pair_of(slider, rails);
  EXPECT_FALSE(ss.overlapping);
  const Check sc = check_both("slanted slot", ss, Q(1, 4),
                              {pt(1, 1), pt(-Q(3, 2), -Q(3, 2)), pt(Q(1, 3), Q(1, 3))});
  EXPECT_GE(sc.segments, 1);
  const Floorgraph2 sg = build_floorgraph_2d(ss);
  EXPECT_FALSE(cells_containing(sg, pt(Q(1, 3), Q(1, 3))).empty());
  EXPECT_TRUE(cells_containing(sg, pt(Q(1, 3), Q(1, 3) + Q(1, 1000))).empty());
  EXPECT_TRUE(reaches_unbounded(sg, pt(0, 0)));
  for (int k : cells_containing(sg, pt(0, 0))) EXPECT_LE(sg.cells[k].vertices.size(), 2u);
}

// Tolerances: relaxed pieces shrink, zero-clearance slots open, touching pieces part.
TEST(Floorgraph2d, Tolerance) {
  const Part slot =
      part_of({Polygon2{{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}, {}}});
  const Part peg = part_of({rect(1, 1, 2, 4)});
  const double tol = 1.0 / 64;
  const PairSpace2 ps = pair_of(peg, slot, tol);
  check_both("peg in slot, tol 1/64", ps, Q(1, 4),
             {pt(Q(1, 200), 1), pt(-Q(1, 200), 1), pt(Q(1, 64), 1), pt(Q(1, 63), 1)});
  const Floorgraph2 g = build_floorgraph_2d(ps);
  // The slot is now a 2D channel: the cell at the start contains off-axis placements.
  bool two_d = false;
  for (int k : cells_containing(g, pt(0, 1))) {
    two_d = two_d || (cell_contains(g.cells[k], pt(Q(1, 200), 1)) &&
                      cell_contains(g.cells[k], pt(-Q(1, 200), 1)));
  }
  EXPECT_TRUE(two_d);
  EXPECT_TRUE(reaches_unbounded(g, pt(0, 0)));

  // Two frame blocks touching side by side and a block resting on both: the relative pieces
  // [-3,1] x [-3,0] and [-1,3] x [-3,0] overlap; relaxed, they shrink on their own.
  const std::vector<ConvexPolygon2> blocks{box(0, 0, 2, 2), box(2, 0, 4, 2)};
  const std::vector<ConvexPolygon2> top{box(1, 2, 3, 3)};
  for (double t : {0.0, 1.0 / 16}) {
    const PairSpace2 touching = pair_of(top, blocks, t);
    const std::string name = "block on two blocks, tol " + std::to_string(t);
    check_both(name.c_str(), touching, Q(1, 8), {pt(-1, -2), pt(-1, 0), pt(1, -Q(1, 2))});
    EXPECT_TRUE(reaches_unbounded(build_floorgraph_2d(touching), pt(0, 0)));
  }

  // Two frame squares with a gap exactly as wide as the moving square: the relative pieces
  // [-1,2] x [-1,2] and [2,5] x [-1,2] touch along x = 2, which stays free (a vertical slot,
  // here a whole free line); the tolerance opens it to a thin channel.
  const std::vector<ConvexPolygon2> frame{box(0, 0, 2, 2), box(3, 0, 5, 2)},
      moving{box(0, 0, 1, 1)};
  const PairSpace2 two = pair_of(moving, frame, 0.0);
  const Check c0 = check_both("touching pieces", two, Q(1, 4), {pt(2, 0), pt(2, Q(3, 2))});
  EXPECT_GE(c0.segments, 1);
  const Floorgraph2 g0 = build_floorgraph_2d(two);
  EXPECT_TRUE(cells_containing(g0, pt(2 + Q(1, 1000), 0)).empty());
  EXPECT_TRUE(reaches_unbounded(g0, pt(2, 0)));
  const PairSpace2 two_tol = pair_of(moving, frame, 1.0 / 16);
  check_both("touching pieces, tol 1/16", two_tol, Q(1, 4),
             {pt(2, 0), pt(2, Q(3, 2)), pt(2 + Q(1, 32), 0), pt(2 - Q(1, 17), 0)});
  const Floorgraph2 g1 = build_floorgraph_2d(two_tol);
  EXPECT_FALSE(cells_containing(g1, pt(2 + Q(1, 32), 0)).empty());
  EXPECT_TRUE(reaches_unbounded(g1, pt(2, 0)));
}

// Random pairs: unions of boxes on an integer grid (contacts, slots, overlaps) and small
// random star polygons, with and without a tolerance.
TEST(Floorgraph2d, RandomPairs) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> coord(0, 6), size(1, 3), count(1, 3);
  int total_cells = 0, total_pieces = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<ConvexPolygon2> pi, pj;
    const int ni = count(rng), nj = count(rng);
    for (int k = 0; k < ni; ++k) {
      const int x = coord(rng), y = coord(rng);
      pi.push_back(box(x, y, x + size(rng), y + size(rng)));
    }
    for (int k = 0; k < nj; ++k) {
      const int x = coord(rng), y = coord(rng);
      pj.push_back(box(x, y, x + size(rng), y + size(rng)));
    }
    const double tol = trial % 3 == 2 ? 1.0 / 16 : 0.0;
    const PairSpace2 ps = pair_of(pi, pj, tol);
    const Check c = check_floorgraph(ps, build_floorgraph_2d(ps), Q(1, 2));
    check_floorgraph(ps, build_floorgraph_2d(ps, Floorgraph2Options{false, false, false}), Q(1, 2));
    check_floorgraph(ps, build_floorgraph_2d(ps, Floorgraph2Options{true, true, false}), Q(1, 2));
    total_cells += c.cells;
    total_pieces += static_cast<int>(ps.obstacle.size());
  }
  std::printf("[ cells  ] 40 random box pairs: %d obstacle pieces, %d cells\n", total_pieces,
              total_cells);
  for (int trial = 0; trial < 12; ++trial) {
    const Part a = part_of({Polygon2{test::random_star(rng, 7, 0, 0, 2, 5), {}}});
    const Part b = part_of({Polygon2{test::random_star(rng, 6, 0, 0, 1, 3), {}}});
    const double tol = trial % 2 == 1 ? 1.0 / 32 : 0.0;
    const PairSpace2 ps = pair_of(b, a, tol);
    const Check c = check_floorgraph(ps, build_floorgraph_2d(ps), Q(1, 2));
    std::printf("[ cells  ] star pair %d: %zu pieces, %d cells\n", trial, ps.obstacle.size(),
                c.cells);
  }
}

// Larger non-convex pairs: every property, and the cost of the construction (printed only).
TEST(Floorgraph2d, LargerStarPairs) {
  std::mt19937 rng(777);
  for (int trial = 0; trial < 3; ++trial) {
    const Part a = part_of({Polygon2{test::random_star(rng, 16, 0, 0, 4, 10), {}}});
    const Part b = part_of({Polygon2{test::random_star(rng, 12, 0, 0, 2, 5), {}}});
    const PairSpace2 ps = pair_of(b, a, trial == 2 ? 1.0 / 64 : 0.0);
    const auto t0 = std::chrono::steady_clock::now();
    const Floorgraph2 g = build_floorgraph_2d(ps);
    const auto t1 = std::chrono::steady_clock::now();
    const Floorgraph2 part = build_floorgraph_2d(ps, Floorgraph2Options{false, false, false});
    const auto t2 = std::chrono::steady_clock::now();
    std::printf(
        "[ cells  ] star pair %d: %zu pieces, %zu cells in %.0f ms (partition: %zu cells "
        "in %.0f ms)\n",
        trial, ps.obstacle.size(), g.cells.size(),
        std::chrono::duration<double, std::milli>(t1 - t0).count(), part.cells.size(),
        std::chrono::duration<double, std::milli>(t2 - t1).count());
    check_floorgraph(ps, g, Q(1));
  }
}

// ---------------------------------------------------------------------------------------------
// Dilation by the diamond K = {|k_x| + |k_y| <= tol}: the sound model of a contact tolerance
// (penetration depth at most tol), replacing the relaxation of each piece on its own.

// A point y of the closed cell with |x - y|_1 <= tol (x in cell (+) K), by the exact simplex.
std::optional<QPoint2> point_within_diamond(const FloorCell2& cell, const QPoint2& x,
                                            const Q& tol) {
  std::vector<ExactRow> rows;
  add_rows(cell, rows);
  for (int sx : {1, -1}) {
    for (int sy : {1, -1}) {  // sx (x.x - y.x) + sy (x.y - y.y) <= tol
      rows.push_back(
          {{{0, Q(-sx)}, {1, Q(-sy)}}, ExactSense::kLessEqual, tol - sx * x.x - sy * x.y});
    }
  }
  const auto y = exact_feasible_point(2, rows, {ExactBounds{}, ExactBounds{}});
  if (!y) return std::nullopt;
  return QPoint2{(*y)[0], (*y)[1]};
}

// The exact squared distance from x to a closed cell (x, the projections of x on the rows'
// lines and the crossings of two rows' lines are the candidates; those in the cell count).
std::optional<Q> dist2_to_cell(const FloorCell2& c, const QPoint2& x) {
  std::vector<FloorCell2::Row> lines = c.ge;
  lines.insert(lines.end(), c.eq.begin(), c.eq.end());
  std::vector<QPoint2> cand{x};
  for (const auto& r : lines) {
    const Q t = (r.n.x * x.x + r.n.y * x.y - r.c) / (r.n.x * r.n.x + r.n.y * r.n.y);
    cand.push_back({x.x - t * r.n.x, x.y - t * r.n.y});
  }
  for (std::size_t a = 0; a < lines.size(); ++a) {
    for (std::size_t b = a + 1; b < lines.size(); ++b) {
      const auto& p = lines[a];
      const auto& q = lines[b];
      const Q det = p.n.x * q.n.y - p.n.y * q.n.x;
      if (sgn(det) == 0) continue;
      cand.push_back({(p.c * q.n.y - p.n.y * q.c) / det, (p.n.x * q.c - q.n.x * p.c) / det});
    }
  }
  std::optional<Q> best;
  for (const QPoint2& p : cand) {
    if (!cell_contains(c, p)) continue;
    const Q d2 = (p.x - x.x) * (p.x - x.x) + (p.y - x.y) * (p.y - x.y);
    if (!best || d2 < *best) best = d2;
  }
  return best;
}

// The squared penetration depth dist(x, F)^2, F covered by the cells of the tol-0 floorgraph g.
Q depth2(const Floorgraph2& g, const QPoint2& x) {
  std::optional<Q> best;
  for (const FloorCell2& c : g.cells) {
    const auto d = dist2_to_cell(c, x);
    if (d && (!best || *d < *best)) best = d;
  }
  EXPECT_TRUE(best.has_value());
  return best.value_or(Q(0));
}

// ps0: a pair at tolerance 0; checks the dilation of its floorgraph by tol exactly: at the
// samples, x lies in dilated cell k iff base cell k has a point within the diamond of x (and
// that point is free: strictly inside no unrelaxed piece), and then x is not strictly inside a
// relaxed piece either (the per-piece model is weaker); cells miss the open relaxed pieces
// (certificates); bounded, adjacency and drawing vertices as for every floorgraph.
void check_dilation(const char* name, const PairSpace2& ps0, double tol_d, const Q& step) {
  ASSERT_EQ(ps0.tolerance, 0.0);
  const Q tol = to_rational(tol_d);
  PairSpace2 ps_tol = ps0;
  ps_tol.tolerance = tol_d;
  const Floorgraph2 base = build_floorgraph_2d(ps0);
  const Floorgraph2 g = dilate_floorgraph_2d(base, tol);
  ASSERT_EQ(g.cells.size(), base.cells.size()) << name;
  std::vector<QPoint2> pts = samples(ps0, step);
  const Q eps(1, 1024);
  for (const FloorCell2& c : base.cells) {
    for (const QPoint2& v : c.vertices) {
      for (const QPoint2& k : {pt(tol, 0), pt(-tol, 0), pt(0, tol), pt(0, -tol)}) {
        pts.push_back({v.x + k.x, v.y + k.y});                          // on the boundary
        pts.push_back({v.x + k.x + k.x * eps, v.y + k.y + k.y * eps});  // just beyond
      }
      for (const QPoint2& k : {pt(1, 1), pt(1, -1), pt(-1, 1), pt(-1, -1)}) {
        pts.push_back({v.x + k.x * tol / 2, v.y + k.y * tol / 2});
        pts.push_back({v.x + k.x * (tol / 2 + eps), v.y + k.y * (tol / 2 + eps)});
      }
    }
  }
  int inside = 0;
  for (const QPoint2& x : pts) {
    bool any = false;
    for (std::size_t k = 0; k < g.cells.size(); ++k) {
      const bool in = cell_contains(g.cells[k], x);
      const auto y = point_within_diamond(base.cells[k], x, tol);
      EXPECT_EQ(in, y.has_value())
          << name << ": cell " << k << ", x = (" << x.x << ", " << x.y << ")";
      if (y) {
        EXPECT_TRUE(free_point(ps0, *y)) << name;
      }
      any = any || in;
    }
    if (any) {
      ++inside;
      EXPECT_TRUE(free_point(ps_tol, x)) << name << ": x = (" << x.x << ", " << x.y << ")";
    }
  }
  EXPECT_GT(inside, 0);
  for (std::size_t a = 0; a < g.cells.size(); ++a) {
    const FloorCell2& c = g.cells[a];
    EXPECT_TRUE(c.eq.empty());
    for (const ObstaclePiece2& p : ps0.obstacle)
      EXPECT_TRUE(misses_open_piece(c, p, tol_d)) << name << ": cell " << a << " meets a piece";
    EXPECT_EQ(c.bounded, base.cells[a].bounded);
    EXPECT_EQ(c.bounded, !unbounded_by_simplex(c)) << name << ": cell " << a;
    EXPECT_GE(c.vertices.size(), 3u);
    for (const QPoint2& v : c.vertices) EXPECT_TRUE(cell_contains(c, v));
    const auto& nb = g.neighbors[a];
    EXPECT_TRUE(std::is_sorted(nb.begin(), nb.end()));
    // Dilated cells meet at least where the cells did.
    for (int b : base.neighbors[a]) EXPECT_TRUE(std::binary_search(nb.begin(), nb.end(), b));
    for (std::size_t b = 0; b < g.cells.size(); ++b) {
      if (a == b) continue;
      std::vector<ExactRow> rows;
      add_rows(g.cells[a], rows);
      add_rows(g.cells[b], rows);
      EXPECT_EQ(std::binary_search(nb.begin(), nb.end(), static_cast<int>(b)), feasible(rows))
          << name << ": cells " << a << ", " << b;
    }
  }
  std::printf("[ dilate ] %s, tol %g: %zu cells, %d samples inside\n", name, tol_d, g.cells.size(),
              inside);
}

TEST(Floorgraph2dDilate, CellsAreMinkowskiSumsWithTheDiamond) {
  const Part slot =
      part_of({Polygon2{{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}, {}}});
  const Part peg = part_of({rect(1, 1, 2, 4)});
  check_dilation("peg in slot", pair_of(peg, slot), 1.0 / 64, Q(1, 4));
  check_dilation(
      "one hexagon",
      pair_of({box(0, 0, 1, 1)}, {poly({{0, 0}, {2, 0}, {3, 2}, {2, 4}, {0, 4}, {-1, 2}})}),
      1.0 / 16, Q(1, 4));
  // Zero-clearance slots (segment and ray cells) and touching pieces (a free line).
  check_dilation("touching pieces", pair_of({box(0, 0, 1, 1)}, {box(0, 0, 2, 2), box(3, 0, 5, 2)}),
                 1.0 / 16, Q(1, 4));
  check_dilation(
      "slanted slot",
      pair_of({poly({{0, 0}, {1, 0}, {2, 1}, {1, 1}})},
              {poly({{-3, 0}, {0, 0}, {1, 1}, {-3, 1}}), poly({{1, 0}, {5, 0}, {5, 1}, {2, 1}})}),
      1.0 / 32, Q(1, 4));
  check_dilation(
      "block in a closed frame",
      pair_of(part_of({rect(4, 4, 6, 6)}),
              part_of({Polygon2{rect_ring(0, 0, 10, 10), {rect_ring(3, 3, 7, 7, true)}}})),
      1.0 / 16, Q(1, 2));
  // No obstacle: the plane stays the plane.
  const Floorgraph2 plane =
      dilate_floorgraph_2d(build_floorgraph_2d(pair_of({box(0, 0, 1, 1)}, {})), Q(1, 8));
  ASSERT_EQ(plane.cells.size(), 1u);
  EXPECT_TRUE(plane.cells[0].ge.empty());
  EXPECT_FALSE(plane.cells[0].bounded);
  // tol 0: unchanged.
  const PairSpace2 hex = pair_of(peg, slot);
  EXPECT_EQ(dilate_floorgraph_2d(build_floorgraph_2d(hex), Q(0)).cells.size(),
            build_floorgraph_2d(hex).cells.size());
  // Random box unions.
  std::mt19937 rng(777);
  std::uniform_int_distribution<int> coord(0, 6), size(1, 3);
  for (int round = 0; round < 6; ++round) {
    std::vector<ConvexPolygon2> pj, pi{box(0, 0, size(rng), size(rng))};
    for (int k = 0; k < 3; ++k) {
      const int x = coord(rng), y = coord(rng);
      pj.push_back(box(x, y, x + size(rng), y + size(rng)));
    }
    check_dilation(("random boxes " + std::to_string(round)).c_str(), pair_of(pi, pj),
                   round % 2 ? 1.0 / 16 : 1.0 / 8, Q(1, 2));
  }
}

// Two frame boxes overlapping by 1 in CO(i,j) (pieces [-10,40] x [-10,40], [39,80] x [-10,40]):
// x = (39.5, 15) is 1/2 inside each piece but 25 deep in their union. Relaxing each piece by
// tol = 1 frees it (the old, unsound model); the dilated floorgraph does not.
TEST(Floorgraph2dDilate, OverlapStraddlingTwoPiecesIsNotFree) {
  const std::vector<ConvexPolygon2> frame{box(0, 0, 40, 40), box(49, 0, 80, 40)};
  const std::vector<ConvexPolygon2> moving{box(0, 0, 10, 10)};
  const QPoint2 x = pt(Q(79, 2), 15);
  const PairSpace2 relaxed = pair_of(moving, frame, 1.0);
  EXPECT_FALSE(cells_containing(build_floorgraph_2d(relaxed), x).empty());
  const PairSpace2 ps0 = pair_of(moving, frame);
  const Floorgraph2 base = build_floorgraph_2d(ps0);
  EXPECT_EQ(depth2(base, x), 625);
  const Floorgraph2 g = dilate_floorgraph_2d(base, Q(1));
  EXPECT_TRUE(cells_containing(g, x).empty());
  EXPECT_FALSE(cells_containing(g, pt(40, 41)).empty());  // 1 deep along the axis: allowed
  check_dilation("straddling pieces", ps0, 1.0, Q(1));
}

// A start placement within tol of F, but diagonally beyond the diamond (tol / sqrt 2 <
// depth <= tol), gets a segment cell to its nearest free point; beyond tol, none.
TEST(Floorgraph2dDilate, StartCellForDiagonalOverlaps) {
  const std::vector<ConvexPolygon2> diamond{poly({{0, -40}, {40, 0}, {0, 40}, {-40, 0}})};
  const std::vector<ConvexPolygon2> moving{box(0, 0, 1, 1)};
  const PairSpace2 ps0 = pair_of(moving, diamond);  // the edge x + y = 40 stays an edge
  const Floorgraph2 base = build_floorgraph_2d(ps0);
  const Q tol(1, 16);
  const Floorgraph2 g = dilate_floorgraph_2d(base, tol);
  {
    const Q s(5, 128);  // depth s sqrt 2 = 0.0552: in (tol / sqrt 2, tol]
    const QPoint2 x = pt(20 - s, 20 - s);
    EXPECT_EQ(depth2(base, x), 2 * s * s);
    EXPECT_TRUE(cells_containing(g, x).empty());
    Floorgraph2 h = g;
    ASSERT_TRUE(add_start_cell_2d(h, base, x, tol));
    ASSERT_EQ(h.cells.size(), g.cells.size() + 1);
    const FloorCell2& seg = h.cells.back();
    EXPECT_TRUE(cell_contains(seg, x));
    EXPECT_TRUE(cell_contains(seg, pt(20, 20)));
    EXPECT_TRUE(seg.bounded);
    EXPECT_EQ(cells_containing(h, x), std::vector<int>{static_cast<int>(g.cells.size())});
    EXPECT_FALSE(h.neighbors.back().empty());
    for (std::size_t a = 0; a < h.cells.size(); ++a) {
      for (std::size_t b = 0; b < h.cells.size(); ++b) {
        if (a == b) continue;
        std::vector<ExactRow> rows;
        add_rows(h.cells[a], rows);
        add_rows(h.cells[b], rows);
        const auto& nb = h.neighbors[a];
        EXPECT_EQ(std::binary_search(nb.begin(), nb.end(), static_cast<int>(b)), feasible(rows));
      }
    }
    for (int k = 0; k <= 8; ++k) {  // the segment: every point within tol of F
      const Q t(k, 8);
      EXPECT_LE(depth2(base, pt(20 - s + t * s, 20 - s + t * s)), tol * tol);
    }
  }
  {
    const QPoint2 x = pt(20 - tol, 20 - tol);  // depth tol sqrt 2
    Floorgraph2 h = g;
    EXPECT_FALSE(add_start_cell_2d(h, base, x, tol));
    EXPECT_EQ(h.cells.size(), g.cells.size());
  }
  {
    const QPoint2 x = pt(20 - tol / 4, 20 - tol / 4);  // inside the diamond's reach
    Floorgraph2 h = g;
    EXPECT_TRUE(add_start_cell_2d(h, base, x, tol));
    EXPECT_EQ(h.cells.size(), g.cells.size());
  }
}

// The sequence query with a tolerance: every placement of the plan has penetration depth at
// most tol in every pair (sampled along every step, exact distances to the tol-0 free set).
void expect_plan_within_tolerance(const Assembly& a) {
  QueryOptions o;
  o.query = Query::kSequence;
  o.time_limit = 30;
  const QueryResult r = check_assembly(a, o);
  ASSERT_EQ(r.verdict, Verdict::kSeparable);
  const std::size_t k = a.parts.size();
  std::vector<std::vector<ConvexPolygon2>> pieces;
  for (const Part& p : a.parts) pieces.push_back(convex_pieces_2d(p));
  const Q tol = to_rational(a.tolerance);
  std::vector<QPoint2> pos(k, pt(0, 0));
  std::vector<std::vector<QPoint2>> after_steps{pos};
  for (const PlanStep& s : r.plan.steps) {
    for (const Move& m : s.moves) {
      pos[m.part].x += to_rational(m.translation[0]);
      pos[m.part].y += to_rational(m.translation[1]);
    }
    after_steps.push_back(pos);
  }
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) {
      const Floorgraph2 base = build_floorgraph_2d(
          build_pair_space_2d(static_cast<int>(i), static_cast<int>(j), pieces[i], pieces[j], 0.0));
      Q worst = 0;
      for (std::size_t s = 1; s < after_steps.size(); ++s) {
        const auto& p0 = after_steps[s - 1];
        const auto& p1 = after_steps[s];
        const QPoint2 x0 = {p0[i].x - p0[j].x, p0[i].y - p0[j].y};
        const QPoint2 x1 = {p1[i].x - p1[j].x, p1[i].y - p1[j].y};
        for (int t = 0; t <= 64; ++t) {
          const Q u(t, 64);
          const Q d2 = depth2(base, {x0.x + u * (x1.x - x0.x), x0.y + u * (x1.y - x0.y)});
          worst = std::max(worst, d2);
        }
      }
      EXPECT_LE(worst, tol * tol) << a.parts[i].name << ", " << a.parts[j].name << ": depth^2 "
                                  << worst.get_d();
    }
  }
}

// examples/2d/fig6_1_four_hands.json with tolerance 1/64: relaxing the pieces one by one let
// P3 and P4 overlap by about 0.0377 > 1/64 (found by tests/tools/plan_check_2d.py).
TEST(Floorgraph2dDilate, SequencePlanOfFourHandsWithTolerance) {
  const Assembly a = parse_assembly_json(R"({
  "format": "tsep-assembly", "version": 1, "dimension": 2, "units": "mm", "tolerance": 0.015625,
  "parts": [
    {"name": "F", "fixed": true, "polygon": {"outer": [[-20, -7], [28, -7], [28, 0], [23, 0], [22, -5], [20, -5], [21, 0], [11, 0], [10, -3], [8, -3], [9, 0], [3, 0], [5, -2], [3, -2], [1, 0], [-10, 0], [-10, -2], [-12, -2], [-12, 0], [-20, 0]]}},
    {"name": "P1", "polygon": {"outer": [[0, 0], [1, 0], [3, -2], [5, -2], [3, 0], [4, 0], [8, 4], [4, 4]]}},
    {"name": "P2", "polygon": {"outer": [[-2, 0], [0, 0], [4, 4], [8, 4], [4, 0], [9, 0], [8, -3], [10, -3], [11, 0], [14, 0], [8, 6], [-8, 6]]}},
    {"name": "P3", "polygon": {"outer": [[-16, 0], [-12, 0], [-12, -2], [-10, -2], [-10, 0], [-2, 0], [-8, 6], [8, 6], [14, 0], [16, 0], [24, 8], [-8, 8]]}},
    {"name": "P4", "polygon": {"outer": [[-18, 0], [-16, 0], [-8, 8], [24, 8], [16, 0], [21, 0], [20, -5], [22, -5], [23, 0], [26, 0], [26, 10], [-18, 10]]}}
  ]})");
  expect_plan_within_tolerance(a);
}

// The start overlaps a slanted edge by 5/128 sqrt 2 = 0.055 <= tol = 1/16, beyond the diamond's
// diagonal reach tol / sqrt 2: the start cell makes the placement valid, and the block leaves.
// Straddling two frame pieces by 1/2 each with tol 1 is an overlap of about 20 (rejected).
TEST(Floorgraph2dDilate, SequenceStartPlacementsWithTolerance) {
  Part frame;
  frame.name = "frame";
  frame.fixed = true;
  frame.regions.push_back(Polygon2{{{0, 0}, {40, 0}, {0, 40}}, {}});
  const double s = 5.0 / 128;
  Part block;
  block.name = "block";
  block.regions.push_back(Polygon2{{{20 - s, 20 - s}, {30, 20 - s}, {30, 30}, {20 - s, 30}}, {}});
  Assembly a;
  a.dimension = 2;
  a.tolerance = 1.0 / 16;
  a.parts = {frame, block};
  expect_plan_within_tolerance(a);

  Part two;
  two.name = "two";
  two.fixed = true;
  two.regions.push_back(Polygon2{{{0, 0}, {40, 0}, {40, 40}, {0, 40}}, {}});
  two.regions.push_back(Polygon2{{{49, 0}, {80, 0}, {80, 40}, {49, 40}}, {}});
  Part wide;
  wide.name = "wide";
  wide.regions.push_back(Polygon2{{{39.5, 15}, {49.5, 15}, {49.5, 25}, {39.5, 25}}, {}});
  Assembly b;
  b.dimension = 2;
  b.tolerance = 1.0;
  b.parts = {two, wide};
  QueryOptions o;
  o.query = Query::kSequence;
  EXPECT_THROW(check_assembly(b, o), BadInputError);
}

}  // namespace
}  // namespace tsep::detail
