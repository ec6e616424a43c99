#include "cspace/floorgraph_3d.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "geometry/convex_pieces_3d.hpp"
#include "geometry_test_shapes_3d.hpp"
#include "sequence/scene_3d.hpp"

namespace tsep::detail {
namespace {

using test::box;
using test::box_part;
using test::dot3;
using test::pair_of;

// Free: in no open obstacle piece (directly from the pieces' rows).
bool is_free(const PairSpace3& pr, const QPoint3& x) {
  for (const ObstaclePiece3& p : pr.obstacle) {
    bool inside = true;
    for (std::size_t k = 0; k < p.normals.size() && inside; ++k) {
      inside = dot3(p.normals[k], x) < p.offsets[k];
    }
    if (inside) return false;
  }
  return true;
}

// The floorgraph covers exactly the free set, on a grid of points (half and quarter steps hit
// the lower-dimensional cells of contacts), and its adjacency is symmetric and exact.
void expect_exact_cover(const PairSpace3& pr, const Floorgraph3& g, int lo, int hi, int den) {
  for (int a = lo * den; a <= hi * den; ++a) {
    for (int b = lo * den; b <= hi * den; ++b) {
      for (int c = lo * den; c <= hi * den; ++c) {
        // Canonical rationals (mpq_class(a, den) is not reduced, and equality compares the
        // representation).
        QPoint3 x{Q(a, den), Q(b, den), Q(c, den)};
        x.x.canonicalize();
        x.y.canonicalize();
        x.z.canonicalize();
        ASSERT_EQ(is_free(pr, x), !cells_containing(g, x).empty())
            << "at (" << a << ", " << b << ", " << c << ")/" << den;
      }
    }
  }
  for (std::size_t k = 0; k < g.neighbors.size(); ++k) {
    for (int m : g.neighbors[k]) {
      ASSERT_NE(m, static_cast<int>(k));
      const auto& back = g.neighbors[m];
      EXPECT_TRUE(std::find(back.begin(), back.end(), static_cast<int>(k)) != back.end());
    }
  }
}

TEST(Floorgraph3, NoObstacleIsOneCell) {
  PairSpace3 pr;
  const Floorgraph3 g = build_floorgraph_3d(pr);
  ASSERT_EQ(g.cells.size(), 1u);
  EXPECT_TRUE(g.cells[0].ge.empty());
  EXPECT_FALSE(g.cells[0].bounded);
}

TEST(Floorgraph3, OneBoxGivesItsSixHalfSpaces) {
  // Unit cubes: CO is the cube (-1, 1)^3; grown cells are the six outer half-spaces.
  const PairSpace3 pr =
      pair_of(box_part({box(0, 0, 0, 1, 1, 1)}), box_part({box(0, 0, 0, 1, 1, 1)}));
  const Floorgraph3 g = build_floorgraph_3d(pr);
  EXPECT_EQ(g.cells.size(), 6u);
  for (const FloorCell3& c : g.cells) {
    EXPECT_EQ(c.ge.size(), 1u);
    EXPECT_TRUE(c.eq.empty());
    EXPECT_FALSE(c.bounded);
  }
  expect_exact_cover(pr, g, -2, 2, 2);
  // Opposite half-spaces do not meet; the others do.
  for (const auto& nb : g.neighbors) EXPECT_EQ(nb.size(), 4u);
}

TEST(Floorgraph3, GapBetweenTwoVoxelsIsALowerDimensionalCell) {
  // Part j: voxels at z = 0 and z = 2 with the gap z in [1, 2] between them (a U seen from the
  // side, closed by a bridge at x in [1, 2]); a unit voxel i fits exactly into the gap: the free
  // relative placements there form a square (z = 1, |x|, |y| <= 1 minus what the bridge blocks).
  const Part j = box_part({box(0, 0, 0, 1, 1, 1), box(0, 0, 2, 1, 1, 3), box(1, 0, 0, 2, 1, 3)});
  const Part i = box_part({box(0, 0, 0, 1, 1, 1)});
  const PairSpace3 pr = pair_of(i, j);
  const Floorgraph3 g = build_floorgraph_3d(pr);
  const QPoint3 in_gap{Q(0), Q(0), Q(1)};
  ASSERT_TRUE(is_free(pr, in_gap));
  const std::vector<int> at = cells_containing(g, in_gap);
  ASSERT_FALSE(at.empty());
  // Lower-dimensional (explicit or implicit equation z = 1): no point just above or below.
  for (int k : at) {
    EXPECT_FALSE(cell_contains(g.cells[k], QPoint3{Q(0), Q(0), Q(3, 4)}));
    EXPECT_FALSE(cell_contains(g.cells[k], QPoint3{Q(0), Q(0), Q(5, 4)}));
  }
  expect_exact_cover(pr, g, -3, 4, 2);
}

TEST(Floorgraph3, RandomVoxelPairsAreCoveredExactly) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<Box3> bi, bj;
    std::uniform_int_distribution<int> coord(0, 2);
    for (int v = 0; v < 3; ++v) {
      const double x = coord(rng), y = coord(rng), z = coord(rng);
      bj.push_back(box(x, y, z, x + 1, y + 1, z + 1));
    }
    bi.push_back(box(0, 0, 0, 1, 1, 1));
    bi.push_back(box(1, 0, 0, 2, 1, 1));
    const PairSpace3 pr = pair_of(box_part(bi), box_part(bj));
    const Floorgraph3 g = build_floorgraph_3d(pr);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", " + std::to_string(g.cells.size()) +
                 " cells");
    expect_exact_cover(pr, g, -3, 4, 2);
  }
}

TEST(Floorgraph3, SlantedPiecesAreCoveredExactly) {
  Part i;
  i.name = "tetra";
  i.kind = GeometryKind::kConvexPieces;
  i.convex_pieces = {ConvexPiece3{{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}}}};
  const Part j = box_part({box(0, 0, 0, 1, 1, 1), box(2, 0, 0, 3, 2, 1)});
  const PairSpace3 pr = pair_of(i, j);
  for (bool grow : {false, true}) {
    Floorgraph3Options o;
    o.grow = grow;
    const Floorgraph3 g = build_floorgraph_3d(pr, o);
    SCOPED_TRACE(grow ? "grown" : "partition");
    expect_exact_cover(pr, g, -4, 4, 2);
  }
}

TEST(Floorgraph3, TranslatedGroupsReuseTheRootFloorgraphExactly) {
  // A disassembly group sees the root's floorgraph translated by the parts' offsets: it must
  // cover exactly the free set of the translated pair (first use at the root, then moved; and
  // first use in the moved group, then at the root).
  Assembly a;
  a.dimension = 3;
  a.parts = {box_part({box(0, 0, 0, 1, 1, 1), box(0, 0, 2, 1, 1, 3), box(1, 0, 0, 2, 1, 3)}, "u"),
             box_part({box(0, 0, 1, 1, 1, 2)}, "v")};
  for (bool root_first : {true, false}) {
    const Scene3 root = build_scene_3d(a, QueryOptions{});
    ensure_pair_spaces_3d(root);  // boxes: built when first needed
    Scene3 moved = root;
    moved.offset = {QPoint3{Q(1, 2), Q(0), Q(-3)}, QPoint3{Q(-2), Q(1, 4), Q(5)}};
    for (int p = 0; p < 2; ++p) {
      for (ConvexPolyhedron3& piece : moved.pieces[p]) {
        for (QPoint3& v : piece.vertices) {
          v = {v.x + moved.offset[p].x, v.y + moved.offset[p].y, v.z + moved.offset[p].z};
        }
        for (std::size_t f = 0; f < piece.normals.size(); ++f) {
          piece.offsets[f] += dot3(piece.normals[f], moved.offset[p]);
        }
      }
    }
    add_pair_spaces_3d(moved);
    if (root_first) (void)scene_floorgraph_3d(root, 0, 1);
    const Floorgraph3 g = scene_floorgraph_3d(moved, 0, 1);
    const Floorgraph3 at_root = scene_floorgraph_3d(root, 0, 1);
    SCOPED_TRACE(root_first ? "root first" : "group first");
    // The moved pair's relative placement x = X - d (d the offsets' difference).
    expect_exact_cover(moved.pairs[0], g, -4, 4, 2);
    expect_exact_cover(root.pairs[0], at_root, -4, 4, 2);
  }
}

}  // namespace
}  // namespace tsep::detail
