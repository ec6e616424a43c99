// Pairwise configuration obstacles of 3D parts (2.2.7, 5.1) in exact rational arithmetic.
//
// CO(i,j) = P_j (+) (-P_i) is kept as the union of the convex pieces A (+) (-B) over the convex
// pieces A of P_j and B of P_i; for convex polytopes A (+) (-B) = conv{a - b : a, b vertices},
// whose exact hull comes from geometry/convex_pieces_3d.cpp (the CGAL unit), so this file
// includes no CGAL. As in 2D, the forbidden placements are the union of the open pieces.
#include "cspace/pair_space_3d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include "cspace/segment_clip.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {
namespace {

Q dot3(const QPoint3& a, const QPoint3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

}  // namespace

namespace {

// The corners of an axis-parallel box piece (6 facets with normals +-e_a), or nullopt.
std::optional<std::pair<QPoint3, QPoint3>> box_of(const ConvexPolyhedron3& p) {
  if (p.normals.size() != 6 || p.vertices.size() != 8) return std::nullopt;
  Q lo[3], hi[3];
  bool seen_lo[3] = {false, false, false}, seen_hi[3] = {false, false, false};
  for (std::size_t k = 0; k < 6; ++k) {
    const QPoint3& n = p.normals[k];
    const Q* c[3] = {&n.x, &n.y, &n.z};
    int axis = -1;
    for (int a = 0; a < 3; ++a) {
      if (sgn(*c[a]) == 0) continue;
      if (axis >= 0) return std::nullopt;
      axis = a;
    }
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

PairSpace3 build_pair_space_3d(int i, int j, const std::vector<ConvexPolyhedron3>& pieces_i,
                               const std::vector<ConvexPolyhedron3>& pieces_j) {
  PairSpace3 out;
  out.i = i;
  out.j = j;
  out.pieces_i = static_cast<int>(pieces_i.size());
  out.pieces_j = static_cast<int>(pieces_j.size());
  out.obstacle.reserve(pieces_i.size() * pieces_j.size());
  for (const ConvexPolyhedron3& a : pieces_j) {
    for (const ConvexPolyhedron3& b : pieces_i) {
      out.obstacle.push_back(obstacle_piece_3d(a, b));
      const ObstaclePiece3& piece = out.obstacle.back();
      // The origin (x = 0: the initial placement) strictly inside: a_k . 0 = 0 < c_k for all k.
      const bool inside = std::all_of(piece.offsets.begin(), piece.offsets.end(),
                                      [](const Q& c) { return sgn(c) > 0; });
      if (!inside) continue;
      out.overlapping = true;
      // Depth: the distance from the origin to the nearest facet plane, min c_k / |a_k|.
      double depth = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < piece.normals.size(); ++k) {
        const QPoint3& n = piece.normals[k];
        const double norm = std::hypot(to_double(n.x), to_double(n.y), to_double(n.z));
        depth = std::min(depth, to_double(piece.offsets[k]) / norm);
      }
      out.overlap_depth = std::max(out.overlap_depth, depth);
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
  std::ostringstream overlaps;
  int n_overlap = 0;
  for (const PairSpace3& pr : pairs) {
    if (!pr.overlapping || pr.overlap_depth <= tolerance) continue;
    if (n_overlap++ < 10) {
      overlaps << (n_overlap > 1 ? "; " : "") << '"' << a.parts[pr.i].name << "\" and \""
               << a.parts[pr.j].name << "\" by " << pr.overlap_depth << ' ' << a.units;
    }
  }
  if (n_overlap > 0) {
    std::ostringstream msg;
    msg << "initial placement overlaps beyond the tolerance " << tolerance << ": "
        << overlaps.str();
    if (n_overlap > 10) msg << " (and " << n_overlap - 10 << " more pairs)";
    throw BadInputError(msg.str());
  }
}

void check_assembly_3d(const Assembly& a) {
  std::vector<std::vector<ConvexPolyhedron3>> pieces;
  for (const Part& p : a.parts) pieces.push_back(convex_pieces_3d(p));
  std::vector<PairSpace3> pairs;
  const int k = static_cast<int>(a.parts.size());
  for (int i = 0; i < k; ++i) {
    for (int j = i + 1; j < k; ++j)
      pairs.push_back(build_pair_space_3d(i, j, pieces[i], pieces[j]));
  }
  throw_if_overlapping_3d(a, pairs, a.tolerance);
}

}  // namespace tsep::detail
