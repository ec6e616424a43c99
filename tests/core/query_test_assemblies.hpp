// Small 2D assemblies for the query tests (one-shot and sequence).
#pragma once

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tsep/assembly.hpp"
#include "tsep/query.hpp"

namespace tsep::test {

// An axis-parallel rectangle part [x0, x1] x [y0, y1].
inline Part box(const std::string& name, double x0, double y0, double x1, double y1,
                bool fixed = false) {
  Part p;
  p.name = name;
  p.fixed = fixed;
  p.regions.push_back(Polygon2{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}});
  return p;
}

// A 2D assembly of the parts, in this order.
inline Assembly make(std::vector<Part> parts) {
  Assembly a;
  a.dimension = 2;
  a.parts = std::move(parts);
  return a;
}

// An axis-parallel rectangle region as [x0, x1] x [y0, y1], or nullopt for other polygons.
inline std::optional<std::array<mpq_class, 4>> as_box(const Polygon2& g) {
  if (g.outer.size() != 4 || !g.holes.empty()) return std::nullopt;
  double x0 = g.outer[0].x, x1 = x0, y0 = g.outer[0].y, y1 = y0;
  for (const Vec2& v : g.outer) {
    x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
  }
  for (const Vec2& v : g.outer) {
    if ((v.x != x0 && v.x != x1) || (v.y != y0 && v.y != y1)) return std::nullopt;
  }
  return std::array<mpq_class, 4>{mpq_class(x0), mpq_class(x1), mpq_class(y0), mpq_class(y1)};
}

// Whether two open boxes moving with constant velocities da, db ever share a point for t >= 0
// (t < t_max when given; exact): on each axis the open intervals overlap where a.lo + t da < b.hi +
// t db and b.lo + t db < a.hi + t da; collision iff the four strict inequalities hold at one t >=
// 0.
inline bool boxes_collide(const std::array<mpq_class, 4>& a, const std::array<mpq_class, 4>& b,
                          const std::array<mpq_class, 2>& da, const std::array<mpq_class, 2>& db,
                          const std::optional<mpq_class>& t_max = std::nullopt) {
  std::optional<mpq_class> lower, upper = t_max;  // t > lower (strict), t < upper (strict)
  for (int axis = 0; axis < 2; ++axis) {
    const mpq_class w = da[axis] - db[axis];
    // alpha + beta t > 0 for the two inequalities of this axis
    const std::array<std::pair<mpq_class, mpq_class>, 2> ineq{
        std::pair{mpq_class(b[2 * axis + 1] - a[2 * axis]), mpq_class(-w)},
        std::pair{mpq_class(a[2 * axis + 1] - b[2 * axis]), w}};
    for (const auto& [alpha, beta] : ineq) {
      if (sgn(beta) == 0) {
        if (sgn(alpha) <= 0) return false;
        continue;
      }
      const mpq_class t = -alpha / beta;
      if (sgn(beta) > 0) {
        if (!lower || t > *lower) lower = t;
      } else {
        if (!upper || t < *upper) upper = t;
      }
    }
  }
  // The smallest admissible t is max(lower, 0), strict when lower >= 0.
  if (!upper) return true;
  if (lower && *lower >= 0) return *lower < *upper;
  return sgn(*upper) > 0;
}

// The box regions of the parts, each moved by pos[part].
inline std::vector<std::pair<int, std::array<mpq_class, 4>>> moved_boxes(
    const Assembly& a, const std::vector<std::array<mpq_class, 2>>& pos) {
  std::vector<std::pair<int, std::array<mpq_class, 4>>> out;
  for (std::size_t p = 0; p < a.parts.size(); ++p) {
    for (const Polygon2& g : a.parts[p].regions) {
      auto b = as_box(g);
      if (!b) continue;
      (*b)[0] += pos[p][0], (*b)[1] += pos[p][0], (*b)[2] += pos[p][1], (*b)[3] += pos[p][1];
      out.emplace_back(static_cast<int>(p), *b);
    }
  }
  return out;
}

// The test's own check of a plan of several steps on parts made of boxes (others are skipped),
// from the placement pos (updated to the end of the plan): no two parts' boxes overlap during a
// step, and during the last step continued forever. Returns what collides, "" when nothing.
inline std::string box_plan_problem(const Assembly& a, const Plan& plan,
                                    std::vector<std::array<mpq_class, 2>>& pos) {
  for (std::size_t s = 0; s < plan.steps.size(); ++s) {
    std::vector<std::array<mpq_class, 2>> vel(a.parts.size(), {mpq_class(0), mpq_class(0)});
    for (const Move& m : plan.steps[s].moves) {
      vel[m.part] = {mpq_class(m.translation[0]), mpq_class(m.translation[1])};
    }
    const auto boxes = moved_boxes(a, pos);
    const bool last = s + 1 == plan.steps.size();
    for (std::size_t u = 0; u < boxes.size(); ++u) {
      for (std::size_t v = u + 1; v < boxes.size(); ++v) {
        const int i = boxes[u].first, j = boxes[v].first;
        if (i == j) continue;
        if (boxes_collide(boxes[u].second, boxes[v].second, vel[i], vel[j],
                          last ? std::nullopt : std::optional<mpq_class>(1))) {
          return "step " + std::to_string(s) + ": " + a.parts[i].name + " and " + a.parts[j].name;
        }
      }
    }
    for (std::size_t p = 0; p < a.parts.size(); ++p) {
      pos[p][0] += vel[p][0];
      pos[p][1] += vel[p][1];
    }
  }
  return "";
}

// k boxes [3i+1, 3i+3] x [1, 3] in k slots of a fixed container, each slot exactly a box wide;
// the slots open into a chamber of height `chamber` above them (0: no chamber, each box in its
// own closed pocket), closed at the top, or open when `open`. The container is made of boxes
// (floor, side walls, dividers, roof), so that the test's own box check sees all of it.
inline Assembly slots(int k, double chamber, bool open) {
  const double w = 3.0 * k + 1.0, top = 3.0 + chamber;
  const double height = open ? top : top + 1.0;
  Part frame;
  frame.name = "frame";
  frame.fixed = true;
  auto wall = [&frame](double x0, double y0, double x1, double y1) {
    frame.regions.push_back(box("", x0, y0, x1, y1).regions.front());
  };
  wall(0, 0, w, 1);
  wall(0, 1, 1, height);
  wall(w - 1, 1, w, height);
  for (int i = 0; i + 1 < k; ++i) wall(3.0 * i + 3.0, 1, 3.0 * i + 4.0, 3);
  if (!open) wall(1, top, w - 1, top + 1);
  std::vector<Part> parts{frame};
  for (int i = 0; i < k; ++i) {
    parts.push_back(box("b" + std::to_string(i), 3.0 * i + 1.0, 1, 3.0 * i + 3.0, 3));
  }
  return make(parts);
}

}  // namespace tsep::test
