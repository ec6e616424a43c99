// Convex decomposition of 2D parts: constrained Delaunay triangulation of each region, then
// Hertel-Mehlhorn merging. The only CGAL translation unit of the 2D pipeline (TOOLCHAIN.md:
// a CGAL TU costs 15-90 s to compile), so nothing else includes these headers.
//
// Exactness: no point is constructed. The triangulation only inserts the input vertices
// (doubles, stored exactly by the Epick kernel) and decides with exact predicates; a simple
// polygon has no constraint crossings, so the "no constructions" intersection tag never needs
// a new point (it throws if the input is not normalized). Merging decides convexity with the
// same exact orientation predicate. The output coordinates are the input doubles, converted to
// Q without loss.
#include "geometry/convex_pieces_2d.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <deque>
#include <string>
#include <utility>

#include "tsep/error.hpp"

namespace tsep::detail {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;

struct FaceInfo {
  int nesting_level = -1;  // 0 outside the outer ring, 1 inside it, 2 inside a hole, ...
  int id = -1;             // index among the in-domain faces
  bool in_domain() const { return nesting_level % 2 == 1; }
};

using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;  // index into the points
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Constraints may meet only where no new point is needed (shared vertices, a vertex on a
// constraint); a proper crossing throws instead of constructing an inexact point.
using Itag = CGAL::No_constraint_intersection_requiring_constructions_tag;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, Itag>;
using FaceHandle = Cdt::Face_handle;

// Nesting levels by flood fill across constraints (CGAL's polygon triangulation example):
// faces reached from the infinite face without crossing a ring are outside; each crossing of
// a ring toggles inside/outside, which handles holes.
void mark_domains(Cdt& cdt) {
  for (FaceHandle f : cdt.all_face_handles()) f->info().nesting_level = -1;
  std::deque<std::pair<FaceHandle, int>> border;  // seed face and its level
  border.emplace_back(cdt.infinite_face(), 0);
  while (!border.empty()) {
    auto [seed, level] = border.front();
    border.pop_front();
    if (seed->info().nesting_level != -1) continue;
    std::deque<FaceHandle> queue{seed};
    seed->info().nesting_level = level;
    while (!queue.empty()) {
      FaceHandle f = queue.front();
      queue.pop_front();
      for (int k = 0; k < 3; ++k) {
        FaceHandle n = f->neighbor(k);
        if (n->info().nesting_level != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, k))) {
          border.emplace_back(n, level + 1);
        } else {
          n->info().nesting_level = level;
          queue.push_back(n);
        }
      }
    }
  }
}

// Hertel-Mehlhorn on the in-domain triangles. Piece boundaries are kept as circular lists of
// directed half-edges (id 3 f + k: edge of face f opposite its vertex k, from vertex k+1 to
// k+2, so the successor within the triangle is 3 f + (k+1) % 3). Removing a diagonal splices
// the two cycles in O(1); it is removed when both of its endpoints stay convex (left turn or
// straight) in the union, which for a union of two convex polygons sharing a full edge is
// exactly convexity of the union. One pass suffices: merging only enlarges angles, so a
// diagonal rejected once stays essential. This keeps at most 4x the optimum number of pieces.
class Merger {
 public:
  Merger(const std::vector<Point>& points, std::vector<int> start_vertex)
      : points_(points), start_(std::move(start_vertex)) {
    const int n = static_cast<int>(start_.size());
    next_.resize(n);
    prev_.resize(n);
    alive_.assign(n, true);
    for (int h = 0; h < n; ++h) {
      const int base = h - h % 3;
      next_[h] = base + (h % 3 + 1) % 3;
      prev_[h] = base + (h % 3 + 2) % 3;
    }
  }

  // Removes the diagonal given by half-edge e (u -> v) and its twin (v -> u) if the union of
  // the two pieces is convex.
  void try_remove(int e, int twin) {
    if (!alive_[e] || !alive_[twin]) return;
    const int u = start_[e], v = start_[twin];
    // Union cycle: prev(e) -> [u] -> next(twin) ... prev(twin) -> [v] -> next(e).
    const int at_u_in = start_[prev_[e]], at_u_out = end(next_[twin]);
    const int at_v_in = start_[prev_[twin]], at_v_out = end(next_[e]);
    if (CGAL::orientation(points_[at_u_in], points_[u], points_[at_u_out]) == CGAL::RIGHT_TURN)
      return;
    if (CGAL::orientation(points_[at_v_in], points_[v], points_[at_v_out]) == CGAL::RIGHT_TURN)
      return;
    const int pe = prev_[e], ne = next_[e], pt = prev_[twin], nt = next_[twin];
    next_[pe] = nt;
    prev_[nt] = pe;
    next_[pt] = ne;
    prev_[ne] = pt;
    alive_[e] = alive_[twin] = false;
  }

  // The vertex cycles of the pieces (indices into points).
  std::vector<std::vector<int>> cycles() const {
    std::vector<std::vector<int>> out;
    std::vector<bool> seen(start_.size(), false);
    for (std::size_t h = 0; h < start_.size(); ++h) {
      if (!alive_[h] || seen[h]) continue;
      std::vector<int> cycle;
      for (int g = static_cast<int>(h); !seen[g]; g = next_[g]) {
        seen[g] = true;
        cycle.push_back(start_[g]);
      }
      out.push_back(std::move(cycle));
    }
    return out;
  }

 private:
  int end(int h) const { return start_[next_[h]]; }

  const std::vector<Point>& points_;
  std::vector<int> start_;  // start vertex of each half-edge
  std::vector<int> next_, prev_;
  std::vector<bool> alive_;
};

void decompose_region(const Polygon2& region, std::vector<ConvexPolygon2>& out) {
  Cdt cdt;
  std::vector<Point> points;  // by vertex info
  std::vector<bool> reflex;   // by vertex info: the region's angle there exceeds pi
  auto insert_ring = [&](const std::vector<Vec2>& ring, bool hole) {
    std::vector<Cdt::Vertex_handle> handles;
    handles.reserve(ring.size());
    for (const Vec2& p : ring) {
      const std::size_t before = cdt.number_of_vertices();
      Cdt::Vertex_handle vh = cdt.insert(Point(p.x, p.y));
      if (cdt.number_of_vertices() > before) {  // new vertex (a repeated point is merged)
        vh->info() = static_cast<int>(points.size());
        points.push_back(vh->point());
        reflex.push_back(false);
      }
      handles.push_back(vh);
    }
    // The ring's orientation is the turn at its lexicographically smallest vertex (a strictly
    // convex corner of any simple ring); the region lies inside the outer ring and outside
    // the holes, so a turn against the outer ring's orientation, or with a hole's, is reflex.
    const std::size_t n = handles.size();
    auto pt = [&](std::size_t k) -> const Point& { return handles[k % n]->point(); };
    std::size_t low = 0;
    for (std::size_t k = 1; k < n; ++k)
      if (pt(k) < pt(low)) low = k;
    const CGAL::Orientation ring_turn = CGAL::orientation(pt(low + n - 1), pt(low), pt(low + 1));
    for (std::size_t k = 0; k < n; ++k) {
      const CGAL::Orientation turn = CGAL::orientation(pt(k + n - 1), pt(k), pt(k + 1));
      if (turn != CGAL::COLLINEAR && (turn == ring_turn) == hole) reflex[handles[k]->info()] = true;
    }
    for (std::size_t k = 0; k < handles.size(); ++k) {
      Cdt::Vertex_handle a = handles[k], b = handles[(k + 1) % handles.size()];
      if (a != b) cdt.insert_constraint(a, b);
    }
  };
  try {
    insert_ring(region.outer, false);
    for (const auto& hole : region.holes) insert_ring(hole, true);
  } catch (const Cdt::Intersection_of_constraints_exception&) {
    throw BadInputError("polygon region is not simple (crossing rings)");
  }
  mark_domains(cdt);

  std::vector<FaceHandle> faces;
  for (FaceHandle f : cdt.finite_face_handles()) {
    if (!f->info().in_domain()) continue;
    f->info().id = static_cast<int>(faces.size());
    faces.push_back(f);
  }
  if (faces.empty()) return;
  std::vector<int> start(3 * faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) start[3 * f + k] = faces[f]->vertex((k + 1) % 3)->info();
  }
  Merger merger(points, std::move(start));

  // Diagonals: unconstrained edges between two in-domain faces, each once. A diagonal at two
  // reflex vertices can be the one that resolves both, so those are removed last, after the
  // ones at one reflex vertex; diagonals between convex corners always go (the union's angle
  // there stays below pi).
  struct Diagonal {
    int e, twin, reflex_ends;
  };
  std::vector<Diagonal> diagonals;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      FaceHandle n = faces[f]->neighbor(k);
      if (cdt.is_constrained(Cdt::Edge(faces[f], k)) || cdt.is_infinite(n) ||
          !n->info().in_domain() || n->info().id < static_cast<int>(f))
        continue;
      const int e = 3 * static_cast<int>(f) + k;
      const int twin = 3 * n->info().id + n->index(faces[f]);
      const int u = faces[f]->vertex((k + 1) % 3)->info(),
                v = faces[f]->vertex((k + 2) % 3)->info();
      diagonals.push_back({e, twin, int{reflex[u]} + int{reflex[v]}});
    }
  }
  std::stable_sort(diagonals.begin(), diagonals.end(), [](const Diagonal& a, const Diagonal& b) {
    return a.reflex_ends < b.reflex_ends;
  });
  for (const Diagonal& d : diagonals) merger.try_remove(d.e, d.twin);

  for (const std::vector<int>& cycle : merger.cycles()) {
    // Drop straight vertices (merges across a diagonal may leave some). In a convex cycle
    // the test against the original neighbours is the test against the kept ones.
    ConvexPolygon2 piece;
    const std::size_t m = cycle.size();
    for (std::size_t k = 0; k < m; ++k) {
      const Point& p = points[cycle[(k + m - 1) % m]];
      const Point& c = points[cycle[k]];
      const Point& n = points[cycle[(k + 1) % m]];
      if (CGAL::orientation(p, c, n) != CGAL::LEFT_TURN) continue;
      piece.vertices.push_back({to_rational(c.x()), to_rational(c.y())});
    }
    if (piece.vertices.size() < 3) throw InternalError("convex_pieces_2d: degenerate piece");
    out.push_back(std::move(piece));
  }
}

}  // namespace

std::vector<ConvexPolygon2> convex_pieces_2d(const Part& part) {
  std::vector<ConvexPolygon2> out;
  for (const Polygon2& region : part.regions) decompose_region(region, out);
  return out;
}

}  // namespace tsep::detail
