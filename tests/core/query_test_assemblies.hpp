// Small 2D assemblies for the query tests (one-shot and sequence).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "tsep/assembly.hpp"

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

}  // namespace tsep::test
