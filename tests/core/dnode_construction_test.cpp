// D-node reduction by construction (3.4.4.2, 6.3.4): the constructed cell contains the
// placement, keeps every pair of parts safe and needed every row it has when it was added,
// each checked by the test's own exact methods (per-axis Floyd-Warshall on box assemblies,
// whose cells are difference systems; the dense exact simplex on the homogenised strict
// system otherwise), never by the module's own LPs. Known cases: three boxes in a row need two
// rows of three pairs, an L-shaped part needs one row per convex piece, fixed pairs need none.
#include "sequence/dnode_construction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "exact/exact_simplex.hpp"
#include "query_test_assemblies.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {
namespace {

using test::box;
using test::make;

Scene2 scene_of(Assembly a) {
  normalize_assembly(a);
  return build_scene_2d(a, QueryOptions{});
}

QVector zero(const Scene2& sc) { return QVector(2 * sc.k, Q(0)); }

bool row_holds(const ExactCellRow& r, const QVector& x) {
  Q a = 0;
  for (const auto& [v, c] : r.entries) a += c * x[v];
  return r.type == RowType::kEqual ? a == r.b : a >= r.b;
}

// The test's own exact check: does some point of the cell (rows) put the relative position of
// pair q in the interior of its piece p? The homogenised system (x, s, t):
// rows a.x - b s >= 0, piece rows -a_k.(x_i - x_j) + c_k s - t >= 0, s >= 0, t >= 1, by the
// dense exact simplex (not GLPK).
bool meets_piece(const Scene2& sc, const std::vector<ExactCellRow>& rows, int q, int p) {
  const int n = 2 * sc.k, s = n, t = n + 1;
  std::vector<ExactRow> sys;
  for (const ExactCellRow& r : rows) {
    ExactRow e;
    e.entries = r.entries;
    e.entries.emplace_back(s, -r.b);
    e.sense = r.type == RowType::kEqual ? ExactSense::kEqual : ExactSense::kGreaterEqual;
    e.rhs = 0;
    sys.push_back(std::move(e));
  }
  const PairSpace2& pr = sc.pairs[q];
  const ObstaclePiece2& piece = pr.obstacle[p];
  for (std::size_t k = 0; k < piece.normals.size(); ++k) {
    const QPoint2& a = piece.normals[k];
    ExactRow e;
    e.entries = {{2 * pr.i, -a.x},    {2 * pr.j, a.x},       {2 * pr.i + 1, -a.y},
                 {2 * pr.j + 1, a.y}, {s, piece.offsets[k]}, {t, Q(-1)}};
    e.rhs = 0;
    sys.push_back(std::move(e));
  }
  std::vector<ExactBounds> bounds(n + 2);
  bounds[s].lower = Q(0);
  bounds[t].lower = Q(1);
  return exact_feasible_point(n + 2, sys, bounds).has_value();
}

bool pair_safe_exact(const Scene2& sc, const std::vector<ExactCellRow>& rows, int q) {
  for (int p = 0; p < static_cast<int>(sc.pairs[q].obstacle.size()); ++p) {
    if (meets_piece(sc, rows, q, p)) return false;
  }
  return true;
}

// Boxes only: the cell's rows are difference rows u_a - u_b >= c on one axis each (and fixed
// rows u_p = 0), so the cell is a product of two difference polyhedra and the range of
// u_i - u_j on each axis is given by longest paths (Floyd-Warshall, exact). A pair of boxes of
// half-widths w, h is safe iff on some axis the range misses the open interval of overlap.
// Returns per axis the interval [lo, hi] of x_i - x_j (nullopt: unbounded).
struct Range {
  std::optional<Q> lo, hi;
};
std::array<std::vector<std::vector<std::optional<Q>>>, 2> longest_paths(
    int k, const std::vector<ExactCellRow>& rows) {
  std::array<std::vector<std::vector<std::optional<Q>>>, 2> d;
  for (auto& m : d) {
    m.assign(k + 1, std::vector<std::optional<Q>>(k + 1));
    for (int a = 0; a <= k; ++a) m[a][a] = Q(0);
  }
  // d[axis][b][a] = best c with u_a >= u_b + c.
  auto edge = [&](int axis, int from, int to, const Q& c) {
    auto& e = d[axis][from][to];
    if (!e || c > *e) e = c;
  };
  for (const ExactCellRow& r : rows) {
    if (r.type == RowType::kEqual) {  // fixed: u_p = b, against the ground node k
      const int v = r.entries.at(0).first;
      edge(v % 2, k, v / 2, r.b);
      edge(v % 2, v / 2, k, -r.b);
      continue;
    }
    EXPECT_EQ(r.entries.size(), 2u);
    int plus = -1, minus = -1;
    Q c;
    for (const auto& [v, a] : r.entries) {
      if (sgn(a) > 0) plus = v, c = r.b / a;
      if (sgn(a) < 0) minus = v;
    }
    EXPECT_EQ(plus % 2, minus % 2);
    edge(plus % 2, minus / 2, plus / 2, c);
  }
  for (auto& m : d) {
    for (int v = 0; v <= k; ++v) {
      for (int a = 0; a <= k; ++a) {
        for (int b = 0; b <= k; ++b) {
          if (m[a][v] && m[v][b] && (!m[a][b] || *m[a][v] + *m[v][b] > *m[a][b])) {
            m[a][b] = *m[a][v] + *m[v][b];
          }
        }
      }
    }
  }
  return d;
}

// Every pair of boxes safe in the cell, by the longest paths: [lo, hi] of x_i - x_j per axis
// (lo = path j -> i, hi = -path i -> j) misses the open overlap interval (a, b) of the pair's
// obstacle box on at least one axis.
void expect_boxes_safe(const Scene2& sc, const std::vector<ExactCellRow>& rows) {
  const auto d = longest_paths(sc.k, rows);
  for (const PairSpace2& pr : sc.pairs) {
    ASSERT_EQ(pr.obstacle.size(), 1u);
    const auto& verts = pr.obstacle[0].vertices;
    bool safe = false;
    for (int axis = 0; axis < 2; ++axis) {
      Q a = axis == 0 ? verts[0].x : verts[0].y, b = a;
      for (const QPoint2& v : verts) {
        const Q& c = axis == 0 ? v.x : v.y;
        if (c < a) a = c;
        if (c > b) b = c;
      }
      const auto& lo = d[axis][pr.j][pr.i];  // x_i >= x_j + lo
      const auto& up = d[axis][pr.i][pr.j];  // x_j >= x_i + up: x_i - x_j <= -up
      safe = safe || (lo && *lo >= b) || (up && -*up <= a);
    }
    EXPECT_TRUE(safe) << "pair " << pr.i << "," << pr.j;
  }
}

// The shared checks of a constructed cell: the placement x lies in it, every row is a facet of
// its pair's piece with the placement on the outer side, every pair is safe, and every row was
// needed when it was added (the rows before it left its piece unsafe).
void expect_valid(const Scene2& sc, const QVector& x, const ConstructedCell& c, bool boxes) {
  ASSERT_EQ(c.rows.size(), c.pair_of_row.size());
  ASSERT_EQ(c.rows.size(), c.piece_of_row.size());
  for (const ExactCellRow& r : c.fixed_rows) EXPECT_TRUE(row_holds(r, x));
  for (const ExactCellRow& r : c.rows) EXPECT_TRUE(row_holds(r, x));
  const std::vector<ExactCellRow> all = c.cell().rows;
  EXPECT_EQ(static_cast<int>(all.size()), static_cast<int>(c.fixed_rows.size() + c.rows.size()));
  for (int q = 0; q < static_cast<int>(sc.pairs.size()); ++q) {
    EXPECT_TRUE(pair_safe_exact(sc, all, q)) << "pair " << q;
  }
  if (boxes) expect_boxes_safe(sc, all);
  std::vector<ExactCellRow> before = c.fixed_rows;
  for (std::size_t m = 0; m < c.rows.size(); ++m) {
    if (c.piece_of_row[m] >= 0) {
      EXPECT_TRUE(meets_piece(sc, before, c.pair_of_row[m], c.piece_of_row[m])) << "row " << m;
    } else if (m == 0 || c.pair_of_row[m - 1] != c.pair_of_row[m]) {
      EXPECT_FALSE(pair_safe_exact(sc, before, c.pair_of_row[m])) << "cell of row " << m;
    }
    before.push_back(c.rows[m]);
  }
}

// k boxes 2 x 2 at random positions, multiples of 1/8 in [0, 3 sqrt(k)]^2, overlap-free.
Assembly random_boxes(int k, unsigned seed) {
  std::mt19937 rng(seed);
  const int range = static_cast<int>(8 * 3 * std::sqrt(static_cast<double>(k)));
  std::vector<std::array<int, 2>> at;
  while (static_cast<int>(at.size()) < k) {
    const std::array<int, 2> p{static_cast<int>(rng() % range), static_cast<int>(rng() % range)};
    bool free = true;
    for (const auto& q : at)
      free = free && (std::abs(p[0] - q[0]) >= 16 || std::abs(p[1] - q[1]) >= 16);
    if (free) at.push_back(p);
  }
  std::vector<Part> parts;
  for (int i = 0; i < k; ++i) {
    const double x = at[i][0] / 8.0, y = at[i][1] / 8.0;
    parts.push_back(box("b" + std::to_string(i), x, y, x + 2, y + 2));
  }
  return make(parts);
}

// Whether the interiors of two convex polygons (counterclockwise, exact) meet: separating axes.
bool interiors_meet(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
  for (const auto* poly : {&p, &q}) {
    for (std::size_t e = 0; e < poly->size(); ++e) {
      const Vec2& a = (*poly)[e];
      const Vec2& b = (*poly)[(e + 1) % poly->size()];
      const Q nx = Q(b.y) - Q(a.y), ny = Q(a.x) - Q(b.x);
      std::optional<Q> pmin, pmax, qmin, qmax;
      auto span = [&](const std::vector<Vec2>& v, std::optional<Q>& lo, std::optional<Q>& hi) {
        for (const Vec2& w : v) {
          const Q d = nx * Q(w.x) + ny * Q(w.y);
          if (!lo || d < *lo) lo = d;
          if (!hi || d > *hi) hi = d;
        }
      };
      span(p, pmin, pmax);
      span(q, qmin, qmax);
      if (*pmax <= *qmin || *qmax <= *pmin) return false;
    }
  }
  return true;
}

// k copies of a convex polygon (integer vertices, width w) at random overlap-free positions,
// multiples of 1/4 in [0, 2 w sqrt(k)]^2.
Assembly random_polygons(int k, unsigned seed, const std::vector<Vec2>& shape, double w) {
  std::mt19937 rng(seed);
  const int range = static_cast<int>(4 * 2 * w * std::sqrt(static_cast<double>(k)));
  std::vector<std::vector<Vec2>> placed;
  while (static_cast<int>(placed.size()) < k) {
    const double dx = (rng() % range) / 4.0, dy = (rng() % range) / 4.0;
    std::vector<Vec2> g;
    for (const Vec2& v : shape) g.push_back({v.x + dx, v.y + dy});
    if (std::none_of(placed.begin(), placed.end(),
                     [&](const std::vector<Vec2>& q) { return interiors_meet(g, q); })) {
      placed.push_back(std::move(g));
    }
  }
  std::vector<Part> parts;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    Part p;
    p.name = "p" + std::to_string(i);
    p.regions.push_back(Polygon2{placed[i], {}});
    parts.push_back(std::move(p));
  }
  return make(parts);
}

const std::vector<ConstructionOrder> kOrders = {ConstructionOrder::kClosestHyperplane,
                                                ConstructionOrder::kClosestFace,
                                                ConstructionOrder::kRandom};

TEST(DnodeConstruction, ThreeBoxesInARowNeedTwoRowsOfThreePairs) {
  // [0,2], [3,5], [6,8] along x: the outer pair is kept apart by its two neighbours; so too
  // when they touch ([0,2], [2,4], [4,6]).
  for (double gap : {1.0, 0.0}) {
    const Scene2 sc = scene_of(make({box("a", 0, 0, 2, 2), box("b", 2 + gap, 0, 4 + gap, 2),
                                     box("c", 4 + 2 * gap, 0, 6 + 2 * gap, 2)}));
    for (ConstructionOrder o :
         {ConstructionOrder::kClosestHyperplane, ConstructionOrder::kClosestFace}) {
      const ConstructedCell c = construct_cell_2d(sc, zero(sc), o);
      ASSERT_EQ(c.rows.size(), 2u);
      EXPECT_EQ(std::set<int>(c.pair_of_row.begin(), c.pair_of_row.end()),
                (std::set<int>{sc.pair_index(0, 1), sc.pair_index(1, 2)}));
      for (const ExactCellRow& r : c.rows) EXPECT_EQ(r.entries.size(), 2u);  // x-rows only
      EXPECT_EQ(c.stats.safety_tests, 3);
      expect_valid(sc, zero(sc), c, true);
    }
  }
  const Scene2 sc =
      scene_of(make({box("a", 0, 0, 2, 2), box("b", 3, 0, 5, 2), box("c", 6, 0, 8, 2)}));
  const QVector x = zero(sc);
  // The floorgraph nodes: the same two pairs, the outer one eliminated.
  const ConstructedCell f = construct_floorgraph_node_2d(sc, {}, x, {});
  EXPECT_EQ(f.needed_pairs.size(), 2u);
  ASSERT_EQ(f.tuple.size(), 3u);
  EXPECT_EQ(f.tuple[sc.pair_index(0, 2)], -1);
  expect_valid(sc, x, f, false);
  // RH: 2 rows when the outer pair comes last, 3 when it comes first (then both neighbours are
  // still needed); every seed gives one of the two.
  std::set<std::size_t> sizes;
  for (unsigned seed = 0; seed < 20; ++seed) {
    const ConstructedCell r = construct_cell_2d(sc, x, ConstructionOrder::kRandom, seed);
    sizes.insert(r.rows.size());
    expect_valid(sc, x, r, true);
  }
  EXPECT_EQ(sizes, (std::set<std::size_t>{2, 3}));
}

TEST(DnodeConstruction, RandomBoxesAreSafeAndEveryRowWasNeeded) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const int k = 3 + static_cast<int>(seed % 4);
    const Scene2 sc = scene_of(random_boxes(k, seed));
    const QVector x = zero(sc);
    for (ConstructionOrder o : kOrders) {
      const ConstructedCell c = construct_cell_2d(sc, x, o, seed);
      EXPECT_LE(static_cast<int>(c.rows.size()), k * (k - 1) / 2);
      EXPECT_EQ(c.stats.safety_tests, k * (k - 1) / 2);  // convex: one test per pair
      EXPECT_EQ(c.needed_pairs.size(), c.rows.size());   // at most one row per pair
      expect_valid(sc, x, c, true);
    }
  }
}

TEST(DnodeConstruction, RandomTrianglesAndOctagonsAreSafe) {
  const std::vector<Vec2> triangle{{0, 0}, {3, 0}, {0, 3}};
  const std::vector<Vec2> octagon{{1, 0}, {3, 0}, {4, 1}, {4, 3}, {3, 4}, {1, 4}, {0, 3}, {0, 1}};
  long lp_tests = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    for (const auto* shape : {&triangle, &octagon}) {
      const Scene2 sc = scene_of(random_polygons(5, seed, *shape, shape == &triangle ? 3.0 : 4.0));
      const QVector x = zero(sc);
      for (ConstructionOrder o : kOrders) {
        const ConstructedCell c = construct_cell_2d(sc, x, o, seed);
        EXPECT_LE(c.rows.size(), 10u);
        expect_valid(sc, x, c, false);
        lp_tests += c.stats.lp_tests;
        // Float verdicts give the same cell here (no near-degenerate tests).
        ConstructionOptions fo;
        fo.order = o;
        fo.seed = seed;
        fo.exact = false;
        EXPECT_EQ(construct_cell_2d(sc, x, fo).pair_of_row, c.pair_of_row);
      }
      const ConstructedCell f = construct_floorgraph_node_2d(sc, {}, x, {});
      expect_valid(sc, x, f, false);
    }
  }
  // Slanted rows: some tests go past the row-graph and chain proofs to the LPs.
  EXPECT_GT(lp_tests, 0);
}

TEST(DnodeConstruction, SameSeedSameCell) {
  const Scene2 sc = scene_of(random_boxes(6, 11));
  const QVector x = zero(sc);
  std::set<std::vector<int>> orders;
  for (unsigned seed : {5u, 6u, 7u, 8u}) {
    const ConstructedCell a = construct_cell_2d(sc, x, ConstructionOrder::kRandom, seed);
    const ConstructedCell b = construct_cell_2d(sc, x, ConstructionOrder::kRandom, seed);
    EXPECT_EQ(a.pair_of_row, b.pair_of_row);
    ASSERT_EQ(a.rows.size(), b.rows.size());
    for (std::size_t m = 0; m < a.rows.size(); ++m) {
      EXPECT_EQ(a.rows[m].b, b.rows[m].b);
      EXPECT_EQ(a.rows[m].entries, b.rows[m].entries);
    }
    orders.insert(a.pair_of_row);
  }
  EXPECT_GT(orders.size(), 1u);  // the seed matters
}

TEST(DnodeConstruction, LShapedPartNeedsARowPerConvexPiece) {
  // A box in the inner corner of an L (two convex pieces): above the horizontal arm and right of
  // the vertical one, so each of the pair's two obstacle pieces needs its own row.
  Part l;
  l.name = "L";
  l.regions.push_back(Polygon2{{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}}, {}});
  const Scene2 sc = scene_of(make({l, box("b", 2, 2, 3, 3)}));
  ASSERT_EQ(sc.pairs[0].obstacle.size(), 2u);
  const QVector x = zero(sc);
  for (ConstructionOrder o : kOrders) {
    const ConstructedCell c = construct_cell_2d(sc, x, o, 3);
    ASSERT_EQ(c.rows.size(), 2u);
    EXPECT_NE(c.piece_of_row[0], c.piece_of_row[1]);
    EXPECT_EQ(c.needed_pairs, std::vector<int>{0});
    expect_valid(sc, x, c, false);
  }
  // Floorgraph mode: one cell of the pair's floorgraph, containing the placement.
  const std::vector<Floorgraph2> fgs{build_floorgraph_2d(sc.pairs[0])};
  const ConstructedCell f = construct_floorgraph_node_2d(sc, fgs, x, {});
  ASSERT_EQ(f.tuple.size(), 1u);
  ASSERT_GE(f.tuple[0], 0);
  EXPECT_TRUE(cell_contains(fgs[0].cells[f.tuple[0]], QPoint2{Q(0), Q(0)}));
  expect_valid(sc, x, f, false);
}

TEST(DnodeConstruction, FixedPartsGetRowsAndTheirPairNone) {
  // Two fixed boxes with a gap, a free box between them: the fixed pair is safe by the fixed
  // rows alone; the free box needs one row against each.
  const Scene2 sc = scene_of(
      make({box("f0", 0, 0, 2, 2, true), box("f1", 6, 0, 8, 2, true), box("m", 3, 0, 5, 2)}));
  const QVector x = zero(sc);
  for (ConstructionOrder o : kOrders) {
    const ConstructedCell c = construct_cell_2d(sc, x, o, 1);
    EXPECT_EQ(c.fixed_rows.size(), 4u);
    ASSERT_EQ(c.rows.size(), 2u);
    EXPECT_EQ(std::count(c.pair_of_row.begin(), c.pair_of_row.end(), sc.pair_index(0, 1)), 0);
    expect_valid(sc, x, c, true);
  }
}

TEST(DnodeConstruction, AnotherPlacementAndBadInput) {
  const Scene2 sc =
      scene_of(make({box("a", 0, 0, 2, 2), box("b", 3, 0, 5, 2), box("c", 6, 0, 8, 2)}));
  // Part c moved on top of b's column, above it: (3, 3) relative to its place.
  QVector x = zero(sc);
  x[4] = Q(-3);
  x[5] = Q(3);
  for (ConstructionOrder o : kOrders) expect_valid(sc, x, construct_cell_2d(sc, x, o, 2), true);
  x[5] = Q(1);  // c overlaps b
  EXPECT_THROW(construct_cell_2d(sc, x, ConstructionOrder::kClosestFace), BadInputError);
  EXPECT_THROW(construct_cell_2d(sc, QVector(3, Q(0)), ConstructionOrder::kClosestFace),
               std::invalid_argument);
}

}  // namespace
}  // namespace tsep::detail
