// What 2D and 3D plans share: the groups of parts with equal velocities and the scale of the
// final step that takes every pair with distinct velocities beyond its obstacle.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "cspace/pair_space_2d.hpp"
#include "geometry/convex_pieces_3d.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {

// Exact vector operations on QPoint2 and QPoint3.
template <class P>
struct PointOps;

template <>
struct PointOps<QPoint2> {
  static Q dot(const QPoint2& a, const QPoint2& b) { return a.x * b.x + a.y * b.y; }
  static QPoint2 sub(const QPoint2& a, const QPoint2& b) { return {a.x - b.x, a.y - b.y}; }
  static bool zero(const QPoint2& a) { return sgn(a.x) == 0 && sgn(a.y) == 0; }
  static bool equal(const QPoint2& a, const QPoint2& b) { return a.x == b.x && a.y == b.y; }
  static QPoint2 from_doubles(const std::vector<double>& v) {
    return {to_rational(v[0]), to_rational(v[1])};
  }
};

template <>
struct PointOps<QPoint3> {
  static Q dot(const QPoint3& a, const QPoint3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
  static QPoint3 sub(const QPoint3& a, const QPoint3& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
  }
  static bool zero(const QPoint3& a) { return sgn(a.x) == 0 && sgn(a.y) == 0 && sgn(a.z) == 0; }
  static bool equal(const QPoint3& a, const QPoint3& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
  }
  static QPoint3 from_doubles(const std::vector<double>& v) {
    return {to_rational(v[0]), to_rational(v[1]), to_rational(v[2])};
  }
};

// Parts with equal velocities (exact), in part order; the resting group first.
template <class P>
std::vector<std::vector<int>> groups_of_equal_velocity(const std::vector<P>& vel) {
  using Ops = PointOps<P>;
  const int k = static_cast<int>(vel.size());
  std::vector<std::vector<int>> groups;
  std::vector<char> done(k, 0);
  for (int i = 0; i < k; ++i) {
    if (done[i]) continue;
    std::vector<int> g;
    for (int j = i; j < k; ++j) {
      if (!done[j] && Ops::equal(vel[i], vel[j])) {
        g.push_back(j);
        done[j] = 1;
      }
    }
    groups.push_back(std::move(g));
  }
  std::stable_partition(groups.begin(), groups.end(),
                        [&](const std::vector<int>& g) { return Ops::zero(vel[g[0]]); });
  return groups;
}

// The smallest power of two T >= 1 with T > need, as a double. Beyond the doubles
// (coordinates near their limit; found by fuzz_capi): no plan step can carry the parts apart,
// which is bad input rather than a crash in GMP.
inline double power_of_two_above(const Q& need) {
  double scale = 1.0;
  while (Q(scale) <= need) {
    scale *= 2.0;
    if (!std::isfinite(scale)) {
      throw BadInputError(
          "the parts are too large to move apart in doubles (coordinates near "
          "1e308)");
    }
  }
  return scale;
}

// The smallest power of two T >= 1 such that, from `start`, moving every part on by T times its
// velocity puts every pair (i, j) with distinct velocities beyond its obstacle along their
// relative velocity w: T |w|^2 > max_v w.v - w.(start_i - start_j) over the obstacle's vertices.
// Pairs: PairSpace2 or PairSpace3 (i, j, obstacle pieces with vertices).
template <class Pair, class P>
double apart_scale(const std::vector<Pair>& pairs, const std::vector<P>& start,
                   const std::vector<P>& vel) {
  using Ops = PointOps<P>;
  Q need = 1;
  for (const Pair& pr : pairs) {
    const P w = Ops::sub(vel[pr.i], vel[pr.j]);
    if (Ops::zero(w) || pr.obstacle.empty()) continue;
    Q extent = Ops::dot(w, pr.obstacle.front().vertices.front());
    for (const auto& piece : pr.obstacle) {
      for (const P& v : piece.vertices) extent = std::max(extent, Q(Ops::dot(w, v)));
    }
    const Q t = (extent - Ops::dot(w, Ops::sub(start[pr.i], start[pr.j]))) / Ops::dot(w, w);
    if (t >= need) need = t;
  }
  return power_of_two_above(need);
}

}  // namespace tsep::detail
