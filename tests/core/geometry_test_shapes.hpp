// Shapes and exact helpers shared by the 2D geometry and pair-space tests.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "exact/rational.hpp"
#include "geometry/convex_pieces_2d.hpp"
#include "tsep/assembly.hpp"

namespace tsep::detail::test {

// Axis-aligned rectangle, counterclockwise (outer ring) or clockwise (hole).
inline std::vector<Vec2> rect_ring(double x0, double y0, double x1, double y1, bool cw = false) {
  std::vector<Vec2> r{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  if (cw) r = {{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}};
  return r;
}

inline Polygon2 rect(double x0, double y0, double x1, double y1) {
  return Polygon2{rect_ring(x0, y0, x1, y1), {}};
}

inline Part part_of(std::vector<Polygon2> regions) {
  Part p;  // unnamed: the geometry code never reads the name
  p.regions = std::move(regions);
  return p;
}

// Twice the signed area of a ring (positive for counterclockwise), exact.
inline Q ring_area2(const std::vector<Vec2>& ring) {
  Q s = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Vec2& a = ring[k];
    const Vec2& b = ring[(k + 1) % ring.size()];
    s += to_rational(a.x) * to_rational(b.y) - to_rational(a.y) * to_rational(b.x);
  }
  return s;
}

inline Q polygon_area2(const std::vector<QPoint2>& v) {
  Q s = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const QPoint2& a = v[k];
    const QPoint2& b = v[(k + 1) % v.size()];
    s += a.x * b.y - a.y * b.x;
  }
  return s;
}

inline Q cross(const QPoint2& o, const QPoint2& a, const QPoint2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// A random star-shaped polygon around (cx, cy) with integer vertices (counterclockwise,
// simple: every vertex strictly counterclockwise of the previous one as seen from the
// centre, winding once).
inline std::vector<Vec2> random_star(std::mt19937& rng, int n, double cx, double cy, double r_min,
                                     double r_max) {
  std::uniform_real_distribution<double> jitter(0.15, 0.85), radius(r_min, r_max);
  const double two_pi = 2.0 * std::acos(-1.0);
  for (;;) {
    std::vector<Vec2> v;
    for (int k = 0; k < n; ++k) {
      const double a = two_pi * (k + jitter(rng)) / n, r = radius(rng);
      v.push_back({std::round(r * std::cos(a)), std::round(r * std::sin(a))});
    }
    bool ok = true;
    double winding = 0.0;
    for (int k = 0; k < n && ok; ++k) {
      const Vec2& a = v[k];
      const Vec2& b = v[(k + 1) % n];
      const double c = a.x * b.y - a.y * b.x;  // small integers: exact
      ok = c > 0;
      winding += std::atan2(c, a.x * b.x + a.y * b.y);
    }
    if (!ok || std::abs(winding - two_pi) > 1e-6) continue;
    for (Vec2& p : v) p = {p.x + cx, p.y + cy};
    return v;
  }
}

}  // namespace tsep::detail::test
