// normalize_assembly: the exact validity checks of an assembly and its normal form (outer rings
// counterclockwise, holes clockwise, no repeated vertices).
//
// Every decision is an exact predicate on the input doubles: CGAL's Epick predicates
// (orientation, segment intersection, point in polygon) are filtered and fall back to exact
// arithmetic, so a ring that touches itself by one ulp is found. CGAL stays in this file.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "io/io_util.hpp"
#include "tsep/assembly.hpp"
#include "tsep/error.hpp"

namespace tsep {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using Segment = K::Segment_2;
using Point3 = K::Point_3;

// A ring after the removal of repeated vertices. orig[k] is the input index of kept vertex k;
// a vertex is kept when it differs from its successor, so kept edge k (from vertex k to k+1)
// is input edge orig[k] and messages can use the user's numbering.
struct Ring {
  std::string name;  // "outer ring" or "hole 2"
  std::vector<Point> pts;
  std::vector<std::size_t> orig;
  CGAL::Bbox_2 bbox;
};

std::string num(std::size_t i) { return std::to_string(i); }

// Finite and within kMaxMagnitude; `what` names the number for the message.
void check_number(double v, const std::string& what) {
  if (!std::isfinite(v)) throw BadInputError(what + " is not finite");
  if (std::abs(v) > kMaxMagnitude) {
    throw BadInputError(what + " is " + detail::number_text(v) +
                        ", beyond the largest magnitude tsep accepts (1e30)");
  }
}

Ring clean_ring(const std::vector<Vec2>& in, std::string name) {
  for (std::size_t k = 0; k < in.size(); ++k) {
    if (!std::isfinite(in[k].x) || !std::isfinite(in[k].y))
      throw BadInputError(name + " vertex " + num(k) + " is not finite");
    check_number(in[k].x, name + " vertex " + num(k) + ": x");
    check_number(in[k].y, name + " vertex " + num(k) + ": y");
  }
  Ring r;
  r.name = std::move(name);
  const std::size_t n = in.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = in[k];
    const Vec2& b = in[(k + 1) % n];
    // Exact comparison: only bit-equal (or +0/-0) repeats are dropped; near-repeats stay and
    // are judged by the predicates below.
    if (a.x == b.x && a.y == b.y) continue;
    r.pts.emplace_back(a.x, a.y);
    r.orig.push_back(k);
  }
  if (r.pts.size() < 3) throw BadInputError(r.name + " has fewer than 3 distinct vertices");
  r.bbox = CGAL::bbox_2(r.pts.begin(), r.pts.end());
  return r;
}

// Checks that need only the ring itself and no pair of its edges: degenerate shapes.
void check_ring_shape(const Ring& r) {
  const std::size_t n = r.pts.size();
  // Zero area first: a flat ring also fails the tests below, but "zero area" says what is wrong.
  bool flat = true;
  for (std::size_t k = 2; k < n && flat; ++k) flat = CGAL::collinear(r.pts[0], r.pts[1], r.pts[k]);
  // pts[1] != pts[0] (no repeats), so the line through them is defined.
  if (flat) throw BadInputError(r.name + " has zero area (its vertices are collinear)");
  // A spike: the ring goes out and comes back along the same line, so two adjacent edges
  // overlap in a segment. Straight collinear vertices (angle 180 degrees) are fine.
  for (std::size_t k = 0; k < n; ++k) {
    const Point& prev = r.pts[(k + n - 1) % n];
    const Point& cur = r.pts[k];
    const Point& next = r.pts[(k + 1) % n];
    if (CGAL::collinear(prev, cur, next) && CGAL::angle(prev, cur, next) == CGAL::ACUTE) {
      throw BadInputError(r.name + " doubles back at vertex " + num(r.orig[k]) + " (edges " +
                          num(r.orig[(k + n - 1) % n]) + " and " + num(r.orig[k]) + " overlap)");
    }
  }
}

// The box filter only proposes candidate pairs; clamping keeps coordinates away from the
// +-DBL_MAX sentinels of box_intersection_d. Clamping is monotone, so it never hides an overlap.
double clamp_box(double v) {
  constexpr double kLimit = std::numeric_limits<double>::max() / 2;
  return std::clamp(v, -kLimit, kLimit);
}

struct EdgeBox : CGAL::Box_intersection_d::Box_d<double, 2, CGAL::Box_intersection_d::ID_NONE> {
  using Base = CGAL::Box_intersection_d::Box_d<double, 2, CGAL::Box_intersection_d::ID_NONE>;
  EdgeBox(const CGAL::Bbox_2& b, std::size_t i, std::size_t ring_, std::size_t k_)
      : Base(CGAL::Bbox_2(clamp_box(b.xmin()), clamp_box(b.ymin()), clamp_box(b.xmax()),
                          clamp_box(b.ymax()))),
        index(i),
        ring(ring_),
        k(k_) {}
  std::size_t id() const { return index; }
  std::size_t index, ring, k;
};

Segment edge(const Ring& r, std::size_t k) {
  return Segment(r.pts[k], r.pts[(k + 1) % r.pts.size()]);
}

bool crosses_properly(const Segment& a, const Segment& b) {
  const auto o1 = CGAL::orientation(a.source(), a.target(), b.source());
  const auto o2 = CGAL::orientation(a.source(), a.target(), b.target());
  const auto o3 = CGAL::orientation(b.source(), b.target(), a.source());
  const auto o4 = CGAL::orientation(b.source(), b.target(), a.target());
  return o1 != CGAL::COLLINEAR && o2 != CGAL::COLLINEAR && o3 != CGAL::COLLINEAR &&
         o4 != CGAL::COLLINEAR && o1 != o2 && o3 != o4;
}

// Ring 0 is the outer ring, rings 1.. the holes. Finds every pair of intersecting edges that
// must not meet: non-adjacent edges of one ring (any contact: the ring must be simple) and
// edges of different rings (holes lie strictly inside the outer ring and apart from each
// other). Reports the first violation in a fixed order (ring-internal ones first, then by ring
// and edge), so the message does not depend on the box filter's internal order.
void check_edge_pairs(const std::vector<Ring>& rings) {
  std::vector<EdgeBox> boxes;
  for (std::size_t ri = 0; ri < rings.size(); ++ri) {
    for (std::size_t k = 0; k < rings[ri].pts.size(); ++k)
      boxes.emplace_back(edge(rings[ri], k).bbox(), boxes.size(), ri, k);
  }
  using Violation = std::tuple<int, std::size_t, std::size_t, std::size_t, std::size_t>;
  std::optional<Violation> worst;
  auto callback = [&](const EdgeBox& a0, const EdgeBox& b0) {
    const EdgeBox* a = &a0;
    const EdgeBox* b = &b0;
    if (std::tie(b->ring, b->k) < std::tie(a->ring, a->k)) std::swap(a, b);
    const bool same = a->ring == b->ring;
    if (same) {
      const std::size_t n = rings[a->ring].pts.size();
      // Adjacent edges share a vertex; their only other possible contact, an overlap, is the
      // spike that check_ring_shape rejects.
      if (b->k == a->k + 1 || (a->k == 0 && b->k == n - 1)) return;
    }
    if (!CGAL::do_intersect(edge(rings[a->ring], a->k), edge(rings[b->ring], b->k))) return;
    const Violation v{same ? 0 : 1, a->ring, b->ring, a->k, b->k};
    if (!worst || v < *worst) worst = v;
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), callback);
  if (!worst) return;
  const auto [kind, ra, rb, ka, kb] = *worst;
  const Ring& a = rings[ra];
  const Ring& b = rings[rb];
  const std::string ea = num(a.orig[ka]);
  const std::string eb = num(b.orig[kb]);
  if (kind == 0) {
    const bool cross = crosses_properly(edge(a, ka), edge(b, kb));
    throw BadInputError(a.name + " self-intersects (edges " + ea + " and " + eb +
                        (cross ? " cross)" : " touch)"));
  }
  if (ra == 0) {
    throw BadInputError(b.name + " touches or crosses the outer ring (edge " + eb + " of " +
                        b.name + ", edge " + ea + " of the outer ring)");
  }
  throw BadInputError("holes " + num(ra - 1) + " and " + num(rb - 1) + " overlap or touch (edge " +
                      ea + " of " + a.name + ", edge " + eb + " of " + b.name + ")");
}

bool strictly_inside(const Point& p, const Ring& r) {
  return CGAL::bounded_side_2(r.pts.begin(), r.pts.end(), p, K()) == CGAL::ON_BOUNDED_SIDE;
}

bool bbox_within(const CGAL::Bbox_2& a, const CGAL::Bbox_2& b) {
  return b.xmin() <= a.xmin() && a.xmax() <= b.xmax() && b.ymin() <= a.ymin() &&
         a.ymax() <= b.ymax();
}

std::vector<Vec2> oriented(const Ring& r, const std::vector<Vec2>& in, bool ccw) {
  std::vector<Vec2> out;
  out.reserve(r.orig.size());
  for (std::size_t k : r.orig) out.push_back(in[k]);
  // Valid on a simple ring: the lexicographically smallest vertex is strictly convex.
  const auto o = CGAL::orientation_2(r.pts.begin(), r.pts.end(), K());
  if (o == CGAL::COLLINEAR) throw BadInputError(r.name + " has zero area");
  if ((o == CGAL::COUNTERCLOCKWISE) != ccw) std::reverse(out.begin(), out.end());
  return out;
}

void normalize_region(Polygon2& region) {
  std::vector<Ring> rings;
  rings.reserve(1 + region.holes.size());
  rings.push_back(clean_ring(region.outer, "outer ring"));
  for (std::size_t h = 0; h < region.holes.size(); ++h)
    rings.push_back(clean_ring(region.holes[h], "hole " + num(h)));
  for (const Ring& r : rings) check_ring_shape(r);
  check_edge_pairs(rings);
  // No edges meet, so each hole lies entirely inside or entirely outside the (simple) outer
  // ring, and two holes are apart or nested: one vertex decides each case.
  for (std::size_t h = 1; h < rings.size(); ++h) {
    if (!strictly_inside(rings[h].pts[0], rings[0]))
      throw BadInputError(rings[h].name + " is not inside the outer ring");
  }
  for (std::size_t a = 1; a < rings.size(); ++a) {
    for (std::size_t b = 1; b < rings.size(); ++b) {
      if (a != b && bbox_within(rings[a].bbox, rings[b].bbox) &&
          strictly_inside(rings[a].pts[0], rings[b])) {
        throw BadInputError(rings[a].name + " lies inside " + rings[b].name +
                            " (holes may not nest)");
      }
    }
  }
  region.outer = oriented(rings[0], region.outer, true);
  for (std::size_t h = 0; h < region.holes.size(); ++h)
    region.holes[h] = oriented(rings[h + 1], region.holes[h], false);
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void check_vertex(const Vec3& v, const std::string& what) {
  if (!finite(v)) throw BadInputError(what + " is not finite");
  check_number(v.x, what + ": x");
  check_number(v.y, what + ": y");
  check_number(v.z, what + ": z");
}

void check_mesh(const Mesh3& mesh) {
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
    check_vertex(mesh.vertices[k], "mesh vertex " + num(k));
  }
  // Closedness and orientation are checked by the 3D geometry; these are the cheap necessities.
  if (mesh.vertices.size() < 4) {
    throw BadInputError("mesh has " + num(mesh.vertices.size()) +
                        " vertices (a closed mesh needs at least 4)");
  }
  if (mesh.triangles.size() < 4) {
    throw BadInputError("mesh has " + num(mesh.triangles.size()) +
                        " triangles (a closed mesh needs at least 4)");
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int i : mesh.triangles[t]) {
      if (i < 0 || static_cast<std::size_t>(i) >= mesh.vertices.size()) {
        throw BadInputError("triangle " + num(t) + " refers to vertex " + std::to_string(i) +
                            ", but the mesh has " + num(mesh.vertices.size()) + " vertices");
      }
    }
  }
}

void check_box3(const Box3& b, std::size_t index) {
  const std::string what = "box " + num(index);
  const double lo[3] = {b.min.x, b.min.y, b.min.z};
  const double hi[3] = {b.max.x, b.max.y, b.max.z};
  static const char* const kAxes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(lo[a]) || !std::isfinite(hi[a]))
      throw BadInputError(what + " has a coordinate that is not finite");
    check_number(lo[a], what + ": " + kAxes[a] + "min");
    check_number(hi[a], what + ": " + kAxes[a] + "max");
    if (!(lo[a] < hi[a])) {
      throw BadInputError(what + ": " + kAxes[a] + "min must be less than " + kAxes[a] +
                          "max (got " + detail::number_text(lo[a]) + " and " +
                          detail::number_text(hi[a]) + ")");
    }
  }
}

void check_convex_piece(const ConvexPiece3& piece, std::size_t index) {
  const std::string what = "convex piece " + num(index);
  for (std::size_t k = 0; k < piece.vertices.size(); ++k) {
    check_vertex(piece.vertices[k], what + " vertex " + num(k));
  }
  if (piece.vertices.size() < 4) {
    throw BadInputError(what + " has " + num(piece.vertices.size()) +
                        " vertices (a solid needs at least 4)");
  }
  std::vector<Point3> p;
  p.reserve(piece.vertices.size());
  for (const Vec3& v : piece.vertices) p.emplace_back(v.x, v.y, v.z);
  // Non-zero volume: some 4 vertices span space. Find a second point, a third off their line,
  // then a fourth off their plane (exact predicates).
  std::size_t i1 = 1, i2 = 0, i3 = 0;
  while (i1 < p.size() && p[i1] == p[0]) ++i1;
  bool solid = false;
  if (i1 < p.size()) {
    for (i2 = 1; i2 < p.size() && CGAL::collinear(p[0], p[i1], p[i2]); ++i2) {
    }
    if (i2 < p.size()) {
      for (i3 = 1; i3 < p.size() && !solid; ++i3)
        solid = CGAL::orientation(p[0], p[i1], p[i2], p[i3]) != CGAL::COPLANAR;
    }
  }
  if (!solid) throw BadInputError(what + " is flat (its vertices are coplanar)");
}

// Checks the part; in 2D returns its normalized regions (committed by the caller only when the
// whole assembly is valid, so a rejected assembly is left as it was).
std::vector<Polygon2> normalize_part(const Part& part, int dimension) {
  const bool has3 = !part.mesh.vertices.empty() || !part.mesh.triangles.empty() ||
                    !part.boxes3.empty() || !part.convex_pieces.empty();
  if (dimension == 2) {
    if (has3) throw BadInputError("has 3D geometry in a 2D assembly");
    if (part.regions.empty()) throw BadInputError("has no geometry");
    std::vector<Polygon2> regions = part.regions;
    const bool several = regions.size() > 1;
    for (std::size_t r = 0; r < regions.size(); ++r) {
      // Regions of one part may touch or overlap (a rigid union): each is checked alone.
      try {
        normalize_region(regions[r]);
      } catch (const BadInputError& e) {
        if (!several) throw;
        throw BadInputError("region " + num(r) + ": " + e.what());
      }
    }
    return regions;
  }
  if (!part.regions.empty()) throw BadInputError("has 2D geometry in a 3D assembly");
  const int kinds = (!part.mesh.vertices.empty() || !part.mesh.triangles.empty()) +
                    !part.boxes3.empty() + !part.convex_pieces.empty();
  if (kinds > 1) throw BadInputError("has more than one kind of 3D geometry");
  switch (part.kind) {
    case GeometryKind::kMesh:
      check_mesh(part.mesh);
      break;
    case GeometryKind::kBoxes:
      if (part.boxes3.empty()) throw BadInputError("has no boxes");
      for (std::size_t b = 0; b < part.boxes3.size(); ++b) check_box3(part.boxes3[b], b);
      break;
    case GeometryKind::kConvexPieces:
      if (part.convex_pieces.empty()) throw BadInputError("has no convex pieces");
      for (std::size_t c = 0; c < part.convex_pieces.size(); ++c)
        check_convex_piece(part.convex_pieces[c], c);
      break;
    case GeometryKind::kPolygons:
      throw BadInputError("has 2D geometry (kind polygons) in a 3D assembly");
  }
  return {};
}

}  // namespace

void normalize_assembly(Assembly& assembly) {
  // The assembly-level rules again: assemblies also come from the C ABI and the STEP reader,
  // not only from parse_assembly_json.
  if (assembly.dimension != 2 && assembly.dimension != 3) {
    throw BadInputError("the dimension must be 2 or 3 (got " + std::to_string(assembly.dimension) +
                        ")");
  }
  if (!std::isfinite(assembly.tolerance) || assembly.tolerance < 0) {
    throw BadInputError("the tolerance must be a finite number >= 0 (got " +
                        detail::number_text(assembly.tolerance) + ")");
  }
  check_number(assembly.tolerance, "the tolerance");
  if (assembly.parts.empty()) throw BadInputError("the assembly has no parts");
  std::unordered_map<std::string, std::size_t> index_of;
  std::vector<std::vector<Polygon2>> regions(assembly.parts.size());
  for (std::size_t i = 0; i < assembly.parts.size(); ++i) {
    const Part& part = assembly.parts[i];
    const std::string label = detail::part_label(part.name, i);
    if (part.name.empty()) throw BadInputError(label + " has no name");
    const auto [it, fresh] = index_of.emplace(part.name, i);
    if (!fresh) {
      throw BadInputError(label + " (index " + num(i) + "): the name is already used by part " +
                          num(it->second));
    }
    try {
      regions[i] = normalize_part(part, assembly.dimension);
    } catch (const BadInputError& e) {
      throw BadInputError(label + ": " + e.what());
    }
  }
  if (assembly.dimension == 2) {
    for (std::size_t i = 0; i < assembly.parts.size(); ++i)
      assembly.parts[i].regions = std::move(regions[i]);
  }
}

}  // namespace tsep
