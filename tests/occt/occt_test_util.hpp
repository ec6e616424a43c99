// Checks on the adapter's meshes that do not trust the adapter: bounding box, closedness,
// volume.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "tsep/assembly.hpp"
#include "tsep/occt_adapter.hpp"

namespace tsep::occt::testing {

inline Box3 bounding_box(const Mesh3& mesh) {
  Box3 b{mesh.vertices.at(0), mesh.vertices.at(0)};
  for (const Vec3& p : mesh.vertices) {
    b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y), std::min(b.min.z, p.z)};
    b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y), std::max(b.max.z, p.z)};
  }
  return b;
}

// Every directed edge once, and its reverse once: a closed, consistently oriented surface.
inline bool is_closed_and_oriented(const Mesh3& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto back = directed.find({edge.second, edge.first});
    if (back == directed.end() || back->second != 1) return false;
  }
  return !mesh.triangles.empty();
}

inline double mesh_volume(const Mesh3& mesh) {
  double six_v = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    six_v += a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) +
             a.z * (b.x * c.y - b.y * c.x);
  }
  return six_v / 6.0;
}

inline const CadSolid* find_solid(const CadModel& model, const std::string& name) {
  for (const CadSolid& s : model.solids) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

}  // namespace tsep::occt::testing
