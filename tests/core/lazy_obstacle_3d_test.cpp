// The lazy pair obstacles (cspace/lazy_obstacle_3d.hpp) against the complete pair spaces: for
// random segments and rays of relative motion, from contact placements and from afar, with and
// without a contact tolerance, LazyObstacles3::enters answers exactly what the pieces of
// build_pair_space_3d answer (segment_avoids_obstacle_3d, and for rays ray_enters_obstacle_3d on
// the pieces moved to the ray's start), and initial_overlap flags what build_pair_space_3d
// flags. The culling may only save work: it must never change an answer.
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <string>
#include <vector>

#include "cspace/lazy_obstacle_3d.hpp"
#include "cspace/pair_space_3d.hpp"
#include "cspace/separate_3d.hpp"
#include "geometry/convex_pieces_3d.hpp"
#include "geometry_test_shapes_3d.hpp"

namespace tsep::detail {
namespace {

using test::dot3;
using test::pieces_part;

ConvexPiece3 block(double x0, double y0, double z0, double x1, double y1, double z1) {
  ConvexPiece3 p;
  for (double x : {x0, x1})
    for (double y : {y0, y1})
      for (double z : {z0, z1}) p.vertices.push_back({x, y, z});
  return p;
}

// An octagonal prism of circumradius r around the z axis, z in [z0, z1] (a tessellated peg).
ConvexPiece3 octagon(double r, double z0, double z1) {
  const double s = r * 0.70703125;  // about r / sqrt(2), exact in binary
  const std::array<std::array<double, 2>, 8> ring{
      {{r, 0}, {s, s}, {0, r}, {-s, s}, {-r, 0}, {-s, -s}, {0, -r}, {s, -s}}};
  ConvexPiece3 p;
  for (double z : {z0, z1})
    for (const auto& [x, y] : ring) p.vertices.push_back({x, y, z});
  return p;
}

// Parts with contacts: a frame (four blocks around a square hole), a peg through the hole
// touching its walls, a lid on the frame, an L of two blocks beside it, a wedge.
std::vector<std::vector<ConvexPolyhedron3>> parts() {
  std::vector<Part> p;
  p.push_back(pieces_part({block(-3, -3, 0, 3, -1, 1), block(-3, 1, 0, 3, 3, 1),
                           block(-3, -1, 0, -1, 1, 1), block(1, -1, 0, 3, 1, 1)},
                          "frame"));
  p.push_back(pieces_part({octagon(1, -2, 3)}, "peg"));
  p.push_back(pieces_part({block(-3, -3, 1, 3, 0, 1.5)}, "lid"));
  p.push_back(pieces_part({block(3, -3, 0, 4, 3, 1), block(3, -3, 1, 6, -2, 2)}, "ell"));
  ConvexPiece3 wedge;
  wedge.vertices = {{-4, -4, 0}, {-3, -4, 0}, {-4, 3, 0}, {-4, -4, 2.5}, {-3.5, 0.25, 1.125}};
  p.push_back(pieces_part({wedge}, "wedge"));
  std::vector<std::vector<ConvexPolyhedron3>> out;
  for (const Part& part : p) out.push_back(convex_pieces_3d(part));
  return out;
}

// Pieces of a part translated by t.
std::vector<ConvexPolyhedron3> moved(std::vector<ConvexPolyhedron3> pieces, const QPoint3& t) {
  for (ConvexPolyhedron3& piece : pieces) {
    for (QPoint3& v : piece.vertices) v = {v.x + t.x, v.y + t.y, v.z + t.z};
    for (std::size_t k = 0; k < piece.normals.size(); ++k) {
      piece.offsets[k] += dot3(piece.normals[k], t);
    }
  }
  return pieces;
}

bool reference_enters(const PairSpace3& pr, const QPoint3& from, const QPoint3& dir, bool ray) {
  if (!ray) {
    return !segment_avoids_obstacle_3d(pr.obstacle, from,
                                       {from.x + dir.x, from.y + dir.y, from.z + dir.z});
  }
  PairSpace3 shifted = pr;
  for (ObstaclePiece3& piece : shifted.obstacle) {
    for (std::size_t k = 0; k < piece.normals.size(); ++k) {
      piece.offsets[k] -= dot3(piece.normals[k], from);
    }
  }
  return ray_enters_obstacle_3d(shifted, dir);
}

QPoint3 qp(double x, double y, double z) {
  return {to_rational(x), to_rational(y), to_rational(z)};
}

TEST(LazyObstacles3, MotionsAnswerAsThePairSpaces) {
  const auto pieces = parts();
  const int k = static_cast<int>(pieces.size());
  std::mt19937 rng(20261222);
  std::uniform_int_distribution<int> coord(-48, 48), step(-3, 3), axis(0, 5), kind(0, 3);
  long yes = 0, no = 0;
  for (double tol : {0.0, 0.0625, 0.3}) {
    const LazyObstacles3 lazy(pieces, tol);
    for (int i = 0; i < k; ++i) {
      for (int j = 0; j < k; ++j) {
        if (i == j) continue;
        const PairSpace3 full = i < j ? build_pair_space_3d(i, j, pieces[i], pieces[j], tol)
                                      : build_pair_space_3d(j, i, pieces[j], pieces[i], tol);
        for (int trial = 0; trial < 60; ++trial) {
          // From the initial placement (contacts), along axes or slanted, or from afar.
          QPoint3 from{Q(0), Q(0), Q(0)};
          if (kind(rng) >= 2) from = qp(coord(rng) / 8.0, coord(rng) / 8.0, coord(rng) / 8.0);
          QPoint3 dir{Q(step(rng)), Q(step(rng)), Q(step(rng))};
          if (kind(rng) == 0) {
            const int a = axis(rng);
            const Q sign(a < 3 ? 1 : -1);
            dir = {a % 3 == 0 ? sign : Q(0), a % 3 == 1 ? sign : Q(0), a % 3 == 2 ? sign : Q(0)};
          }
          if (sgn(dir.x) == 0 && sgn(dir.y) == 0 && sgn(dir.z) == 0) dir.z = 1;
          for (bool ray : {false, true}) {
            // Relative to the pair space of (min, max): x = p_i - p_j, flipped when i > j.
            const QPoint3 f = i < j ? from : QPoint3{-from.x, -from.y, -from.z};
            const QPoint3 d = i < j ? dir : QPoint3{-dir.x, -dir.y, -dir.z};
            const bool expected = reference_enters(full, f, d, ray);
            const bool got = lazy.enters(i, j, from, dir, ray);
            ASSERT_EQ(got, expected) << "tol " << tol << " pair " << i << "," << j << " trial "
                                     << trial << (ray ? " ray" : " segment");
            (expected ? yes : no) += 1;
          }
        }
      }
    }
    EXPECT_GT(lazy.culled() + lazy.spared(), 0) << "the culling never spared a piece";
  }
  // Both answers occur often: the comparison is not one-sided.
  EXPECT_GT(yes, 500);
  EXPECT_GT(no, 500);
}

TEST(LazyObstacles3, InitialOverlapFlagsAsThePairSpaces) {
  const auto pieces = parts();
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-24, 24);
  int overlapping = 0, clear = 0;
  for (double tol : {0.0, 0.0625, 0.3}) {
    for (int trial = 0; trial < 80; ++trial) {
      const int i = trial % 5, j = (trial / 5 + 1 + i) % 5;
      if (i == j) continue;
      const int lo = std::min(i, j), hi = std::max(i, j);
      // Small shifts around the contacts: some within the tolerance, some beyond.
      const QPoint3 t = trial % 4 == 0
                            ? QPoint3{Q(0), Q(0), Q(0)}
                            : qp(coord(rng) / 64.0, coord(rng) / 64.0, coord(rng) / 64.0);
      const std::vector<ConvexPolyhedron3> a = moved(pieces[lo], t);
      const PairSpace3 full = build_pair_space_3d(0, 1, a, pieces[hi], tol);
      const LazyObstacles3 lazy({a, pieces[hi]}, tol);
      const PairSpace3 got = lazy.initial_overlap(0, 1);
      ASSERT_EQ(got.overlapping, full.overlapping) << "tol " << tol << " trial " << trial;
      if (full.overlapping) {
        EXPECT_EQ(got.overlap_depth, full.overlap_depth) << "tol " << tol << " trial " << trial;
      }
      (full.overlapping ? overlapping : clear) += 1;
    }
  }
  EXPECT_GT(overlapping, 20);
  EXPECT_GT(clear, 20);
}

}  // namespace
}  // namespace tsep::detail
