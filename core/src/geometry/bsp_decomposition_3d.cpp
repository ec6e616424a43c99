// Exact convex decomposition of a closed triangle mesh by binary space partition
// (docs/cspace-3d.md, "Convex pieces"): the mesh's box is split recursively by planes of its
// triangles (an autopartition, after Thibault and Naylor) until no piece of the surface is left
// inside a cell; a cell is then wholly inside or outside the solid, told by the side of the last
// plane that consumed surface (the surface's outward normal points away from the solid). The cells
// inside are the convex pieces; they tile the solid with disjoint interiors.
//
// Arithmetic: every decision is an exact sign of n . p - c on rationals (mesh vertices are
// doubles, split planes are triangle planes, new vertices are intersections of three such
// planes), filtered by a double evaluation with an error bound. No CGAL: the cost is a few
// rational operations per clipped polygon, next to Nef polyhedra's.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "geometry/convex_pieces_3d.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {
namespace {

// A point with its exact coordinates and their nearest doubles (for the filter).
struct P {
  Q x, y, z;
  double dx = 0, dy = 0, dz = 0;
};

P make_point(Q x, Q y, Q z) {
  P p{std::move(x), std::move(y), std::move(z)};
  p.dx = to_double(p.x);
  p.dy = to_double(p.y);
  p.dz = to_double(p.z);
  return p;
}

bool same(const P& a, const P& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// The plane n . x = c, n the outward normal of the triangle it comes from.
struct Plane {
  Q a, b, c, d;
  double da = 0, db = 0, dc = 0, dd = 0;
};

Plane plane_of(const P& p, const P& q, const P& r) {
  const Q ux = q.x - p.x, uy = q.y - p.y, uz = q.z - p.z;
  const Q vx = r.x - p.x, vy = r.y - p.y, vz = r.z - p.z;
  Plane h;
  h.a = uy * vz - uz * vy;
  h.b = uz * vx - ux * vz;
  h.c = ux * vy - uy * vx;
  h.d = h.a * p.x + h.b * p.y + h.c * p.z;
  h.da = to_double(h.a);
  h.db = to_double(h.b);
  h.dc = to_double(h.c);
  h.dd = to_double(h.d);
  return h;
}

bool same_plane(const Plane& g, const Plane& h) {
  // Equal up to a positive factor: parallel normals in the same direction, same offset ratio.
  auto cross_zero = [](const Q& a1, const Q& b1, const Q& a2, const Q& b2) {
    return a1 * b2 == a2 * b1;
  };
  if (!cross_zero(g.a, g.b, h.a, h.b) || !cross_zero(g.a, g.c, h.a, h.c) ||
      !cross_zero(g.b, g.c, h.b, h.c)) {
    return false;
  }
  const Q dot = g.a * h.a + g.b * h.b + g.c * h.c;
  if (sgn(dot) <= 0) return false;
  const Q gg = g.a * g.a + g.b * g.b + g.c * g.c;
  return g.d * dot == h.d * gg;
}

// The sign of n . p - c: a double evaluation, exact only when it is too close to call. The
// doubles are within a relative 2^-53 of the exact values; the bound covers them and the
// evaluation's own rounding with room to spare.
int side(const Plane& h, const P& p) {
  const double s = h.da * p.dx + h.db * p.dy + h.dc * p.dz - h.dd;
  const double mag =
      std::abs(h.da * p.dx) + std::abs(h.db * p.dy) + std::abs(h.dc * p.dz) + std::abs(h.dd);
  if (std::abs(s) > mag * 1e-14 && std::isfinite(mag)) return s > 0 ? 1 : -1;
  return sgn(h.a * p.x + h.b * p.y + h.c * p.z - h.d);
}

P crossing(const P& p, const P& q, const Plane& h) {
  const Q sp = h.a * p.x + h.b * p.y + h.c * p.z - h.d;
  const Q sq = h.a * q.x + h.b * q.y + h.c * q.z - h.d;
  const Q t = sp / (sp - sq);
  return make_point(p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), p.z + t * (q.z - p.z));
}

using Polygon = std::vector<P>;

// A convex polygon split by h into its parts on the negative and positive sides (either may
// come out empty; vertices on h go to both). Returns false, with nothing written, when the
// polygon lies in h.
bool split_polygon(const Polygon& poly, const Plane& h, Polygon& back, Polygon& front,
                   int* only = nullptr, std::vector<P>* on = nullptr) {
  const std::size_t n = poly.size();
  std::vector<int> s(n);
  bool neg = false, pos = false;
  for (std::size_t i = 0; i < n; ++i) {
    s[i] = side(h, poly[i]);
    neg = neg || s[i] < 0;
    pos = pos || s[i] > 0;
  }
  back.clear();
  front.clear();
  if (!neg && !pos) return false;
  if (on != nullptr) {  // the points in h: vertices there, and where edges cross it (below)
    for (std::size_t i = 0; i < n; ++i) {
      if (s[i] == 0) on->push_back(poly[i]);
    }
  }
  if (!pos) {
    back = poly;
    if (only != nullptr) *only = -1;
    return true;
  }
  if (!neg) {
    front = poly;
    if (only != nullptr) *only = 1;
    return true;
  }
  if (only != nullptr) *only = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (s[i] <= 0) back.push_back(poly[i]);
    if (s[i] >= 0) front.push_back(poly[i]);
    if (s[i] * s[j] < 0) {
      P x = crossing(poly[i], poly[j], h);
      if (on != nullptr) on->push_back(x);
      back.push_back(x);
      front.push_back(std::move(x));
    }
  }
  return true;
}

// The convex polygon through points that lie in h, in order (exact 2D hull on the two
// coordinates that h's normal does not dominate; collinear and repeated points dropped).
Polygon cap_polygon(std::vector<P> pts, const Plane& h) {
  const double ax = std::abs(h.da), ay = std::abs(h.db), az = std::abs(h.dc);
  const int drop = ax >= ay && ax >= az ? 0 : (ay >= az ? 1 : 2);
  auto u = [&](const P& p) -> const Q& { return drop == 0 ? p.y : p.x; };
  auto v = [&](const P& p) -> const Q& { return drop == 2 ? p.y : p.z; };
  std::sort(pts.begin(), pts.end(), [&](const P& a, const P& b) {
    const int c = cmp(u(a), u(b));
    return c != 0 ? c < 0 : cmp(v(a), v(b)) < 0;
  });
  pts.erase(std::unique(pts.begin(), pts.end(), same), pts.end());
  if (pts.size() < 3) return {};
  auto turn = [&](const P& o, const P& a, const P& b) {
    return sgn((u(a) - u(o)) * (v(b) - v(o)) - (v(a) - v(o)) * (u(b) - u(o)));
  };
  std::vector<std::size_t> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const std::size_t i = pass == 0 ? k : pts.size() - 1 - k;
      while (hull.size() >= start + 2 &&
             turn(pts[hull[hull.size() - 2]], pts[hull.back()], pts[i]) <= 0) {
        hull.pop_back();
      }
      hull.push_back(i);
    }
    hull.pop_back();
  }
  Polygon out;
  for (std::size_t i : hull) out.push_back(pts[i]);
  return out;
}

// A face of a convex cell: its polygon and its plane {x : normal . x = offset}, the normal an
// outward primitive integer vector (as ConvexPolyhedron3 has them).
struct Face {
  Polygon poly;
  QPoint3 normal;
  Q offset;
};
using Cell = std::vector<Face>;

// The outward face plane of a cell on the negative side of h (the cell on the positive side has
// its opposite).
std::pair<QPoint3, Q> face_plane(const Plane& h) {
  const QVector n = primitive_integer_vector({h.a, h.b, h.c});
  // n = lambda (a, b, c) with lambda > 0; the offset scales alike.
  const Q lambda = sgn(h.a) != 0 ? n[0] / h.a : (sgn(h.b) != 0 ? n[1] / h.b : n[2] / h.c);
  return {QPoint3{n[0], n[1], n[2]}, lambda * h.d};
}

// The cell's parts on the two sides of h; a side is empty when the cell has no volume there.
void split_cell(const Cell& cell, const Plane& h, Cell& back, Cell& front) {
  back.clear();
  front.clear();
  bool neg = false, pos = false;
  for (const Face& f : cell) {
    for (const P& p : f.poly) {
      const int s = side(h, p);
      neg = neg || s < 0;
      pos = pos || s > 0;
    }
  }
  if (!pos) {
    back = cell;
    return;
  }
  if (!neg) {
    front = cell;
    return;
  }
  std::vector<P> on;
  Polygon b, f;
  for (const Face& face : cell) {
    if (!split_polygon(face.poly, h, b, f, nullptr, &on)) continue;  // not with both sides
    if (b.size() >= 3) back.push_back({b, face.normal, face.offset});
    if (f.size() >= 3) front.push_back({f, face.normal, face.offset});
  }
  Polygon cap = cap_polygon(std::move(on), h);
  if (cap.size() < 3) throw InternalError("bsp_decomposition_3d: a cut without a cap");
  auto [normal, offset] = face_plane(h);
  back.push_back({cap, normal, offset});
  front.push_back({std::move(cap), {-normal.x, -normal.y, -normal.z}, -offset});
}

struct Fragment {
  Polygon poly;
  int plane = 0;  // index into the planes of the triangles
};

struct Task {
  Cell cell;
  std::vector<Fragment> fragments;
};

// The cell as a ConvexPolyhedron3 (facets sorted by normal, vertices sorted and extreme), and
// its exact volume added to *volume.
ConvexPolyhedron3 cell_piece(const Cell& cell, Q& volume) {
  using Key = std::array<Q, 3>;
  std::vector<Key> pts;
  for (const Face& f : cell) {
    for (const P& p : f.poly) pts.push_back({p.x, p.y, p.z});
  }
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  std::vector<std::size_t> order(cell.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  auto normal_key = [&](std::size_t k) {
    const QPoint3& n = cell[k].normal;
    return Key{n.x, n.y, n.z};
  };
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return normal_key(a) < normal_key(b); });
  ConvexPolyhedron3 out;
  for (std::size_t k : order) {
    out.normals.push_back(cell[k].normal);
    out.offsets.push_back(cell[k].offset);
  }
  for (const Key& p : pts) {
    int on = 0;
    for (std::size_t k = 0; k < out.normals.size(); ++k) {
      const QPoint3& n = out.normals[k];
      on += n.x * p[0] + n.y * p[1] + n.z * p[2] == out.offsets[k] ? 1 : 0;
    }
    if (on >= 3) out.vertices.push_back({p[0], p[1], p[2]});
  }
  // Volume: the pyramids from a vertex (in the closed cell: every pyramid is on the inner side
  // of its face) to the faces. A vertex keeps the numbers small; a centroid would not.
  const Q cx = out.vertices[0].x, cy = out.vertices[0].y, cz = out.vertices[0].z;
  Q six = 0;
  for (const Face& f : cell) {
    const P& a = f.poly[0];
    for (std::size_t i = 1; i + 1 < f.poly.size(); ++i) {
      const P& b = f.poly[i];
      const P& c = f.poly[i + 1];
      const Q ax = a.x - cx, ay = a.y - cy, az = a.z - cz;
      const Q bx = b.x - cx, by = b.y - cy, bz = b.z - cz;
      const Q qx = c.x - cx, qy = c.y - cy, qz = c.z - cz;
      six += abs(ax * (by * qz - bz * qy) + ay * (bz * qx - bx * qz) + az * (bx * qy - by * qx));
    }
  }
  volume += six / 6;
  return out;
}

}  // namespace

std::vector<ConvexPolyhedron3> bsp_decomposition_3d(const Mesh3& mesh,
                                                    const std::function<void()>& tick, Q* volume) {
  std::vector<P> vertex;
  vertex.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices)
    vertex.push_back(make_point(to_rational(v.x), to_rational(v.y), to_rational(v.z)));
  std::vector<Plane> planes;
  std::vector<Fragment> fragments;
  planes.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    Fragment f;
    f.poly = {vertex[static_cast<std::size_t>(t[0])], vertex[static_cast<std::size_t>(t[1])],
              vertex[static_cast<std::size_t>(t[2])]};
    f.plane = static_cast<int>(planes.size());
    planes.push_back(plane_of(f.poly[0], f.poly[1], f.poly[2]));
    fragments.push_back(std::move(f));
  }
  // Triangles of one plane share a Plane, so that they are consumed together.
  {
    std::vector<int> order(planes.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    // Normalised doubles group candidates; equality is decided exactly.
    auto key = [&](int i) {
      const Plane& h = planes[static_cast<std::size_t>(i)];
      const double m = std::sqrt(h.da * h.da + h.db * h.db + h.dc * h.dc);
      return std::array<double, 4>{h.da / m, h.db / m, h.dc / m, h.dd / m};
    };
    std::vector<std::array<double, 4>> keys(planes.size());
    for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = key(static_cast<int>(i));
    std::sort(order.begin(), order.end(), [&](int a, int b) { return keys[a] < keys[b]; });
    std::vector<int> canonical(planes.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      const int i = order[k];
      canonical[i] = i;
      // Look back over the neighbours whose doubles are close (the sort puts them together).
      for (std::size_t j = k; j-- > 0;) {
        const int o = order[j];
        if (std::abs(keys[o][0] - keys[i][0]) > 1e-9) break;
        if (same_plane(planes[static_cast<std::size_t>(o)], planes[static_cast<std::size_t>(i)])) {
          canonical[i] = canonical[o];
          break;
        }
      }
    }
    for (Fragment& f : fragments) f.plane = canonical[static_cast<std::size_t>(f.plane)];
  }

  // The root cell: the mesh's box.
  Q lo[3] = {vertex[0].x, vertex[0].y, vertex[0].z}, hi[3] = {lo[0], lo[1], lo[2]};
  for (const P& p : vertex) {
    const Q* c[3] = {&p.x, &p.y, &p.z};
    for (int k = 0; k < 3; ++k) {
      if (*c[k] < lo[k]) lo[k] = *c[k];
      if (*c[k] > hi[k]) hi[k] = *c[k];
    }
  }
  auto corner = [&](int i) {
    return make_point(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]);
  };
  // The box's faces -x, +x, -y, +y, -z, +z.
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  Cell root;
  for (int k = 0; k < 6; ++k) {
    const int axis = k / 2;
    const bool upper = k % 2 == 1;
    Q n[3] = {0, 0, 0};
    n[axis] = upper ? 1 : -1;
    const Q offset = upper ? hi[axis] : -lo[axis];
    const auto& f = faces[k];
    root.push_back(
        {{corner(f[0]), corner(f[1]), corner(f[2]), corner(f[3])}, {n[0], n[1], n[2]}, offset});
  }

  std::vector<ConvexPolyhedron3> out;
  Q total = 0;
  std::vector<Task> stack;
  stack.push_back({std::move(root), std::move(fragments)});
  Polygon b, f;
  while (!stack.empty()) {
    if (tick) tick();
    Task task = std::move(stack.back());
    stack.pop_back();
    // The split plane: of the sampled fragments', the one that cuts the fewest others, then the
    // one that consumes the most surface, then the most even split.
    const std::size_t n = task.fragments.size();
    const std::size_t samples = std::min<std::size_t>(n, 16);
    int best = -1;
    long long best_score = std::numeric_limits<long long>::max();
    std::vector<int> tried;
    for (std::size_t k = 0; k < samples; ++k) {
      const int plane = task.fragments[k * n / samples].plane;
      if (std::find(tried.begin(), tried.end(), plane) != tried.end()) continue;
      tried.push_back(plane);
      const Plane& h = planes[static_cast<std::size_t>(plane)];
      long long cuts = 0, on = 0, front = 0, back = 0;
      for (const Fragment& g : task.fragments) {
        if (g.plane == plane) {
          ++on;
          continue;
        }
        bool neg = false, pos = false;
        for (const P& p : g.poly) {
          const int s = side(h, p);
          neg = neg || s < 0;
          pos = pos || s > 0;
          if (neg && pos) break;
        }
        if (neg && pos) {
          ++cuts;
        } else if (pos) {
          ++front;
        } else {
          ++back;
        }
      }
      const long long score = cuts * 8 - on * 2 + std::abs(front - back) / 4;
      if (score < best_score) {
        best_score = score;
        best = plane;
      }
    }
    const Plane& h = planes[static_cast<std::size_t>(best)];
    Task sides[2];  // back, front
    split_cell(task.cell, h, sides[0].cell, sides[1].cell);
    for (Fragment& g : task.fragments) {
      if (g.plane == best) continue;  // consumed: it lies in the boundary of both sides
      int where = 0;
      // Surface in h facing the other way lies in the boundary of both sides too: consumed. (A
      // side left without surface cannot touch both kinds, which would put it inside and
      // outside the solid at once.)
      if (!split_polygon(g.poly, h, b, f, &where)) continue;
      if (where <= 0 && b.size() >= 3) sides[0].fragments.push_back({b, g.plane});
      if (where >= 0 && f.size() >= 3) sides[1].fragments.push_back({f, g.plane});
    }
    task = Task{};
    for (int s = 0; s < 2; ++s) {
      if (sides[s].cell.empty()) continue;
      if (!sides[s].fragments.empty()) {
        stack.push_back(std::move(sides[s]));
      } else if (s == 0) {
        // No surface left: the cell is on one side of it. The consumed surface faces outwards,
        // so the cell behind it (the back side) is inside the solid.
        out.push_back(cell_piece(sides[s].cell, total));
      }
    }
  }
  if (volume != nullptr) *volume = total;
  return out;
}

}  // namespace tsep::detail
