// What the 3D query tests share: their own plan check for parts made of axis-parallel boxes (the
// three axes separate two boxes: every step swept exactly, the last one continued forever;
// no code shared with the library's verification), and random voxel assemblies.
#pragma once

#include <array>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "exact/rational.hpp"
#include "tsep/assembly.hpp"
#include "tsep/query.hpp"

namespace tsep::test {

using detail::Q;
using detail::to_rational;

inline double coord(const Vec3& v, int c) { return c == 0 ? v.x : (c == 1 ? v.y : v.z); }

// Whether the open boxes a + t wa and b + t wb meet for some t in [t0, t1] (t1 < 0: infinity).
inline bool boxes_meet(const Box3& a, const Q (&pa)[3], const Q (&wa)[3], const Box3& b,
                       const Q (&pb)[3], const Q (&wb)[3], bool ray) {
  // Per axis: the open interval of t where the projections overlap.
  Q lo(0), hi(1);
  bool hi_inf = ray;
  for (int c = 0; c < 3; ++c) {
    const Q amin = to_rational(coord(a.min, c)) + pa[c],
            amax = to_rational(coord(a.max, c)) + pa[c];
    const Q bmin = to_rational(coord(b.min, c)) + pb[c],
            bmax = to_rational(coord(b.max, c)) + pb[c];
    const Q w = wa[c] - wb[c];
    // overlap iff bmin - amax < t w < bmax - amin
    if (sgn(w) == 0) {
      if (!(bmin - amax < 0 && 0 < bmax - amin)) return false;
      continue;
    }
    Q l = (sgn(w) > 0 ? bmin - amax : bmax - amin) / w;
    Q h = (sgn(w) > 0 ? bmax - amin : bmin - amax) / w;
    if (l > lo) lo = l;
    if (hi_inf || h < hi) {
      hi = h;
      hi_inf = false;
    }
  }
  // The open interval (lo', hi') meets [0, 1] (or [0, inf)): here lo, hi include the clamps.
  return hi_inf || lo < hi;
}

// The plan of r on assembly a, checked step by step and along the final ray.
inline std::string check_plan(const Assembly& a, const QueryResult& r) {
  const int k = static_cast<int>(a.parts.size());
  std::vector<std::array<Q, 3>> pos(k, {Q(0), Q(0), Q(0)});
  std::vector<std::array<Q, 3>> last;
  for (std::size_t s = 0; s < r.plan.steps.size(); ++s) {
    std::vector<std::array<Q, 3>> w(k, {Q(0), Q(0), Q(0)});
    for (const Move& m : r.plan.steps[s].moves) {
      if (a.parts[m.part].fixed) return "fixed part moves";
      for (int c = 0; c < 3; ++c) w[m.part][c] = to_rational(m.translation[c]);
    }
    const bool ray = s + 1 == r.plan.steps.size();
    for (int i = 0; i < k; ++i) {
      for (int j = i + 1; j < k; ++j) {
        if (ray) {
          bool same = true;
          for (int c = 0; c < 3; ++c) same = same && w[i][c] == w[j][c];
          if (same) continue;  // same velocity: their relative placement stays as checked
        }
        for (const Box3& bi : a.parts[i].boxes3) {
          for (const Box3& bj : a.parts[j].boxes3) {
            const Q pi[3] = {pos[i][0], pos[i][1], pos[i][2]};
            const Q pj[3] = {pos[j][0], pos[j][1], pos[j][2]};
            const Q wi[3] = {w[i][0], w[i][1], w[i][2]};
            const Q wj[3] = {w[j][0], w[j][1], w[j][2]};
            if (boxes_meet(bi, pi, wi, bj, pj, wj, ray)) {
              return "step " + std::to_string(s) + ": " + a.parts[i].name + " meets " +
                     a.parts[j].name;
            }
          }
        }
      }
    }
    for (int p = 0; p < k; ++p)
      for (int c = 0; c < 3; ++c) pos[p][c] += w[p][c];
  }
  return {};
}

// A random assembly: the voxels of a 3 x 3 x 2 block dealt to `k` parts (part 0 fixed, with a
// floor under the block).
inline Assembly random_voxels(std::mt19937& rng, int k) {
  std::vector<std::ostringstream> boxes(k);
  std::vector<bool> any(k, false);
  std::uniform_int_distribution<int> who(0, k - 1);
  for (int x = 0; x < 3; ++x) {
    for (int y = 0; y < 3; ++y) {
      for (int z = 0; z < 2; ++z) {
        const int p = who(rng);
        boxes[p] << (any[p] ? ", " : "") << '[' << x << ',' << y << ',' << z << ',' << x + 1 << ','
                 << y + 1 << ',' << z + 1 << ']';
        any[p] = true;
      }
    }
  }
  boxes[0] << (any[0] ? ", " : "") << "[-1, -1, -1, 4, 4, 0]";
  any[0] = true;
  std::ostringstream doc;
  doc << R"({"format": "tsep-assembly", "version": 1, "dimension": 3, "parts": [)";
  for (int p = 0; p < k; ++p) {
    if (!any[p]) boxes[p] << "[10, 10, 10, 11, 11, 11]";  // a part far away
    doc << (p ? ", " : "") << R"({"name": "p)" << p << '"' << (p == 0 ? R"(, "fixed": true)" : "")
        << R"(, "boxes": [)" << boxes[p].str() << "]}";
  }
  doc << "]}";
  return parse_assembly_json(doc.str());
}

}  // namespace tsep::test
