// tsep_assembly: a tsep::Assembly read from a tsep-assembly document or built part by part
// (CONTRACT.md section 1).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "capi_internal.hpp"
#include "tsep/cad.hpp"
#include "tsep/error.hpp"

namespace {

using tsep::capi::fail;
using tsep::capi::guard;
using tsep::capi::require;

// Parts are indexed by int32_t (tsep_assembly_part_count, tsep_assembly_find_part).
constexpr size_t kMaxParts = static_cast<size_t>(std::numeric_limits<int32_t>::max());

int32_t adopt(tsep_assembly** out, tsep_context* context, tsep::Assembly assembly,
              int32_t file_format) {
  auto handle = std::make_unique<tsep_assembly>();
  handle->context = context;
  handle->assembly = std::move(assembly);
  handle->file_format = file_format;
  *out = handle.release();
  return TSEP_OK;
}

int32_t file_format_code(tsep::FileFormat format) {
  switch (format) {
    case tsep::FileFormat::kBurrTools:
      return TSEP_FILE_FORMAT_BURRTOOLS;
    case tsep::FileFormat::kDesia:
      return TSEP_FILE_FORMAT_DESIA;
    case tsep::FileFormat::kStep:
      return TSEP_FILE_FORMAT_STEP;
    case tsep::FileFormat::kBrep:
      return TSEP_FILE_FORMAT_BREP;
    case tsep::FileFormat::kStl:
      return TSEP_FILE_FORMAT_STL;
    case tsep::FileFormat::kObj:
      return TSEP_FILE_FORMAT_OBJ;
    case tsep::FileFormat::kTsepAssembly:
      break;
  }
  return TSEP_FILE_FORMAT_TSEP_ASSEMBLY;
}

// Shared by tsep_assembly_load_file and _v2, so that both name the function that was called.
int32_t load_file(tsep_assembly** out, tsep_context* context, const char* path,
                  const tsep::ReadOptions& options) {
  tsep::FileFormat format = tsep::FileFormat::kTsepAssembly;
  tsep::Assembly assembly = tsep::read_assembly_file(path, options, &format);
  return adopt(out, context, std::move(assembly), file_format_code(format));
}

bool fixed_flag(int32_t fixed, const char* function) {
  require(fixed == 0 || fixed == 1, function, "fixed is neither 0 nor 1");
  return fixed == 1;
}

// Checks the new part alone before it joins the assembly, with the rules and messages of the
// file reader (normalize_assembly), so a rejected part leaves the assembly as it was and the
// caller learns at once which part is wrong instead of at check time. Pairwise overlaps need
// the whole assembly and stay with tsep_assembly_check.
void append_part(tsep_assembly* handle, tsep::Part part, const char* function) {
  tsep::Assembly& assembly = handle->assembly;
  require(assembly.parts.size() < kMaxParts, function, "the assembly already has INT32_MAX parts");
  if (part.name.empty())
    throw tsep::BadInputError("part " + std::to_string(assembly.parts.size()) +
                              ": the name is empty");
  const int existing = tsep::find_part(assembly, part.name);
  if (existing >= 0) {
    throw tsep::BadInputError("part \"" + part.name + "\": the name is already used by part " +
                              std::to_string(existing));
  }
  tsep::Assembly alone;
  alone.dimension = assembly.dimension;
  alone.parts.push_back(part);
  tsep::normalize_assembly(alone);
  assembly.parts.push_back(std::move(part));
}

// Removes the rule of pair (a, b), in either order: a new one replaces it.
void drop_pair_rule(std::vector<tsep::PairRule>& rules, int32_t a, int32_t b) {
  rules.erase(std::remove_if(rules.begin(), rules.end(),
                             [&](const tsep::PairRule& r) {
                               return (r.a == a && r.b == b) || (r.a == b && r.b == a);
                             }),
              rules.end());
}

}  // namespace

extern "C" {

int32_t tsep_assembly_load_file(tsep_assembly** out, tsep_context* context, const char* path) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_load_file";
    require(out != nullptr, kFn, "out is NULL");
    *out = nullptr;
    require(context != nullptr, kFn, "context is NULL");
    require(path != nullptr, kFn, "path is NULL");
    return load_file(out, context, path, tsep::ReadOptions{});
  });
}

int32_t tsep_load_options_init(tsep_load_options* options, size_t struct_size) {
  return guard([&] {
    require(options != nullptr, "tsep_load_options_init", "options is NULL");
    if (struct_size < TSEP_FIELD_END(tsep_load_options, struct_size)) {
      return fail(TSEP_ERROR_STRUCT_SIZE, "tsep_load_options_init: struct_size is " +
                                              std::to_string(struct_size) +
                                              "; pass sizeof(tsep_load_options)");
    }
    // Defaults built in full, then copied only as far as the caller's struct reaches.
    tsep_load_options defaults{};
    defaults.struct_size = struct_size;
    defaults.problem = 0;
    defaults.solution = 0;
    defaults.deflection = 0.0;
    defaults.rigid_subassemblies = 0;
    std::memcpy(options, &defaults, std::min(struct_size, sizeof(tsep_load_options)));
    return TSEP_OK;
  });
}

int32_t tsep_assembly_load_file_v2(tsep_assembly** out, tsep_context* context, const char* path,
                                   const tsep_load_options* options) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_load_file_v2";
    require(out != nullptr, kFn, "out is NULL");
    *out = nullptr;
    require(context != nullptr, kFn, "context is NULL");
    require(path != nullptr, kFn, "path is NULL");
    tsep::ReadOptions read;
    if (options != nullptr) {
      // Every field of the first version is read, so the struct must reach the last of them.
      if (options->struct_size < TSEP_FIELD_END(tsep_load_options, solution)) {
        return fail(TSEP_ERROR_STRUCT_SIZE, std::string(kFn) + ": options->struct_size is " +
                                                std::to_string(options->struct_size) +
                                                "; call tsep_load_options_init first");
      }
      // A negative index is a misuse of the call; an index beyond what the file holds depends
      // on the file and is bad input, from the reader (it says how many there are).
      require(options->problem >= 0, kFn, "options->problem is negative");
      require(options->solution >= 0, kFn, "options->solution is negative");
      read.problem = options->problem;
      read.solution = options->solution;
      // Fields of 0.2, read when the caller's struct has them.
      if (options->struct_size >= TSEP_FIELD_END(tsep_load_options, deflection)) {
        require(std::isfinite(options->deflection), kFn, "options->deflection is not finite");
        read.deflection = options->deflection;
      }
      if (options->struct_size >= TSEP_FIELD_END(tsep_load_options, rigid_subassemblies)) {
        require(options->rigid_subassemblies == 0 || options->rigid_subassemblies == 1, kFn,
                "options->rigid_subassemblies is neither 0 nor 1");
        read.rigid_subassemblies = options->rigid_subassemblies == 1;
      }
    }
    return load_file(out, context, path, read);
  });
}

int32_t tsep_assembly_load_json(tsep_assembly** out, tsep_context* context, const char* json) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_load_json";
    require(out != nullptr, kFn, "out is NULL");
    *out = nullptr;
    require(context != nullptr, kFn, "context is NULL");
    require(json != nullptr, kFn, "json is NULL");
    return adopt(out, context, tsep::parse_assembly_json(json), TSEP_FILE_FORMAT_TSEP_ASSEMBLY);
  });
}

int32_t tsep_assembly_create(tsep_assembly** out, tsep_context* context, int32_t dimension) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_create";
    require(out != nullptr, kFn, "out is NULL");
    *out = nullptr;
    require(context != nullptr, kFn, "context is NULL");
    require(dimension == 2 || dimension == 3, kFn, "dimension must be 2 or 3");
    tsep::Assembly assembly;
    assembly.dimension = dimension;
    return adopt(out, context, std::move(assembly), TSEP_FILE_FORMAT_NONE);
  });
}

void tsep_assembly_destroy(tsep_assembly* assembly) { delete assembly; }

int32_t tsep_assembly_add_polygon_part(tsep_assembly* assembly, const char* name, int32_t fixed,
                                       int32_t ring_count, const int32_t* ring_sizes,
                                       const double* xy) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_add_polygon_part";
    require(assembly != nullptr, kFn, "assembly is NULL");
    require(name != nullptr, kFn, "name is NULL");
    require(assembly->assembly.dimension == 2, kFn, "the assembly is not 2D");
    require(ring_count >= 1, kFn, "ring_count must be at least 1 (the outer ring)");
    require(ring_sizes != nullptr, kFn, "ring_sizes is NULL");
    // Sizes first: xy is only read once its length is known to be sane.
    size_t total = 0;
    for (int32_t r = 0; r < ring_count; ++r) {
      require(ring_sizes[r] >= 0, kFn, "a ring size is negative");
      total += static_cast<size_t>(ring_sizes[r]);
    }
    require(total == 0 || xy != nullptr, kFn, "xy is NULL");
    tsep::Part part;
    part.name = name;
    part.fixed = fixed_flag(fixed, kFn);
    part.kind = tsep::GeometryKind::kPolygons;
    tsep::Polygon2 polygon;
    size_t k = 0;
    for (int32_t r = 0; r < ring_count; ++r) {
      std::vector<tsep::Vec2> ring(static_cast<size_t>(ring_sizes[r]));
      for (tsep::Vec2& v : ring) {
        v = {xy[2 * k], xy[2 * k + 1]};
        ++k;
      }
      if (r == 0) {
        polygon.outer = std::move(ring);
      } else {
        polygon.holes.push_back(std::move(ring));
      }
    }
    part.regions.push_back(std::move(polygon));
    append_part(assembly, std::move(part), kFn);
    return TSEP_OK;
  });
}

int32_t tsep_assembly_add_boxes_part(tsep_assembly* assembly, const char* name, int32_t fixed,
                                     int32_t box_count, const double* coords) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_add_boxes_part";
    require(assembly != nullptr, kFn, "assembly is NULL");
    require(name != nullptr, kFn, "name is NULL");
    require(box_count >= 0, kFn, "box_count is negative");
    require(box_count == 0 || coords != nullptr, kFn, "coords is NULL");
    tsep::Part part;
    part.name = name;
    part.fixed = fixed_flag(fixed, kFn);
    // No boxes is a part without geometry: bad input with the reader's message, not a misuse.
    const int d = assembly->assembly.dimension;
    part.kind = d == 2 ? tsep::GeometryKind::kPolygons : tsep::GeometryKind::kBoxes;
    for (int32_t b = 0; b < box_count; ++b) {
      const double* c = coords + static_cast<size_t>(b) * 2 * static_cast<size_t>(d);
      const std::string what = "box " + std::to_string(b);
      for (int i = 0; i < 2 * d; ++i) {
        if (!std::isfinite(c[i])) {
          throw tsep::BadInputError("part \"" + part.name + "\": " + what +
                                    " has a coordinate that is not finite");
        }
      }
      if (d == 2) {
        // 2D boxes become rectangles, as in the file reader; normalize_assembly then checks
        // min < max through the ring's area.
        for (int a = 0; a < 2; ++a) {
          if (!(c[a] < c[a + 2])) {
            throw tsep::BadInputError("part \"" + part.name + "\": " + what + ": " +
                                      (a == 0 ? "xmin" : "ymin") + " must be less than " +
                                      (a == 0 ? "xmax" : "ymax"));
          }
        }
        part.regions.push_back({{{c[0], c[1]}, {c[2], c[1]}, {c[2], c[3]}, {c[0], c[3]}}, {}});
      } else {
        part.boxes3.push_back({{c[0], c[1], c[2]}, {c[3], c[4], c[5]}});
      }
    }
    append_part(assembly, std::move(part), kFn);
    return TSEP_OK;
  });
}

int32_t tsep_assembly_add_mesh_part(tsep_assembly* assembly, const char* name, int32_t fixed,
                                    int32_t vertex_count, const double* xyz, int32_t triangle_count,
                                    const int32_t* triangles) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_add_mesh_part";
    require(assembly != nullptr, kFn, "assembly is NULL");
    require(name != nullptr, kFn, "name is NULL");
    require(assembly->assembly.dimension == 3, kFn, "the assembly is not 3D");
    require(vertex_count >= 0, kFn, "vertex_count is negative");
    require(triangle_count >= 0, kFn, "triangle_count is negative");
    require(vertex_count == 0 || xyz != nullptr, kFn, "xyz is NULL");
    require(triangle_count == 0 || triangles != nullptr, kFn, "triangles is NULL");
    tsep::Part part;
    part.name = name;
    part.fixed = fixed_flag(fixed, kFn);
    part.kind = tsep::GeometryKind::kMesh;
    part.mesh.vertices.resize(static_cast<size_t>(vertex_count));
    for (size_t v = 0; v < part.mesh.vertices.size(); ++v) {
      part.mesh.vertices[v] = {xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]};
    }
    part.mesh.triangles.resize(static_cast<size_t>(triangle_count));
    for (size_t t = 0; t < part.mesh.triangles.size(); ++t) {
      part.mesh.triangles[t] = {triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]};
    }
    // Sizes, indices and finite coordinates as the file reader checks them; closedness and
    // orientation with the 3D geometry (tsep_assembly_check), as for a file.
    append_part(assembly, std::move(part), kFn);
    return TSEP_OK;
  });
}

int32_t tsep_assembly_add_convex_part(tsep_assembly* assembly, const char* name, int32_t fixed,
                                      int32_t piece_count, const int32_t* vertex_counts,
                                      const double* xyz) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_add_convex_part";
    require(assembly != nullptr, kFn, "assembly is NULL");
    require(name != nullptr, kFn, "name is NULL");
    require(assembly->assembly.dimension == 3, kFn, "the assembly is not 3D");
    require(piece_count >= 1, kFn, "piece_count must be >= 1");
    require(vertex_counts != nullptr, kFn, "vertex_counts is NULL");
    size_t total = 0;
    for (int32_t k = 0; k < piece_count; ++k) {
      require(vertex_counts[k] >= 0, kFn, "a vertex count is negative");
      total += static_cast<size_t>(vertex_counts[k]);
    }
    require(total == 0 || xyz != nullptr, kFn, "xyz is NULL");
    tsep::Part part;
    part.name = name;
    part.fixed = fixed_flag(fixed, kFn);
    part.kind = tsep::GeometryKind::kConvexPieces;
    size_t at = 0;
    for (int32_t k = 0; k < piece_count; ++k) {
      tsep::ConvexPiece3 piece;
      for (int32_t v = 0; v < vertex_counts[k]; ++v, at += 3) {
        piece.vertices.push_back({xyz[at], xyz[at + 1], xyz[at + 2]});
      }
      part.convex_pieces.push_back(std::move(piece));
    }
    // Counts and finite coordinates as the file reader checks them (normalize_assembly); the
    // hulls' volumes with the 3D geometry (tsep_assembly_check).
    append_part(assembly, std::move(part), kFn);
    return TSEP_OK;
  });
}

int32_t tsep_assembly_set_tolerance(tsep_assembly* assembly, double tolerance) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_set_tolerance";
    require(assembly != nullptr, kFn, "assembly is NULL");
    require(std::isfinite(tolerance) && tolerance >= 0.0 && tolerance <= tsep::kMaxMagnitude, kFn,
            "tolerance must be finite, >= 0 and at most 1e30");
    assembly->assembly.tolerance = tolerance + 0.0;  // -0 becomes +0, as in the file reader
    return TSEP_OK;
  });
}

int32_t tsep_assembly_set_pair_rule(tsep_assembly* assembly, int32_t a, int32_t b, double tolerance,
                                    int32_t overlap) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_set_pair_rule";
    require(assembly != nullptr, kFn, "assembly is NULL");
    const auto k = static_cast<int32_t>(assembly->assembly.parts.size());
    require(a >= 0 && a < k && b >= 0 && b < k, kFn, "a part index is out of range");
    require(a != b, kFn, "a pair needs two different parts");
    require(std::isfinite(tolerance) && tolerance <= tsep::kMaxMagnitude, kFn,
            "tolerance is not finite or beyond 1e30");
    require(overlap == 0 || overlap == 1, kFn, "overlap is neither 0 nor 1");
    auto& rules = assembly->assembly.pair_rules;
    drop_pair_rule(rules, a, b);
    tsep::PairRule rule;
    rule.a = a;
    rule.b = b;
    rule.tolerance = tolerance < 0.0 ? -1.0 : tolerance + 0.0;
    rule.overlap = overlap == 1;
    rules.push_back(rule);
    return TSEP_OK;
  });
}

int32_t tsep_assembly_set_pair_clearance(tsep_assembly* assembly, int32_t a, int32_t b,
                                         double clearance) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_set_pair_clearance";
    require(assembly != nullptr, kFn, "assembly is NULL");
    const auto k = static_cast<int32_t>(assembly->assembly.parts.size());
    require(a >= 0 && a < k && b >= 0 && b < k, kFn, "a part index is out of range");
    require(a != b, kFn, "a pair needs two different parts");
    require(std::isfinite(clearance) && clearance >= 0.0 && clearance <= tsep::kMaxMagnitude, kFn,
            "clearance must be finite, >= 0 and at most 1e30");
    auto& rules = assembly->assembly.pair_rules;
    drop_pair_rule(rules, a, b);
    if (clearance > 0.0) {
      tsep::PairRule rule;
      rule.a = a;
      rule.b = b;
      rule.clearance = clearance;
      rules.push_back(rule);
    }
    return TSEP_OK;
  });
}

int32_t tsep_assembly_dimension(int32_t* out, const tsep_assembly* assembly) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_dimension";
    require(out != nullptr, kFn, "out is NULL");
    require(assembly != nullptr, kFn, "assembly is NULL");
    *out = assembly->assembly.dimension;
    return TSEP_OK;
  });
}

int32_t tsep_assembly_file_format(int32_t* out, const tsep_assembly* assembly) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_file_format";
    require(out != nullptr, kFn, "out is NULL");
    require(assembly != nullptr, kFn, "assembly is NULL");
    *out = assembly->file_format;
    return TSEP_OK;
  });
}

int32_t tsep_assembly_part_count(int32_t* out, const tsep_assembly* assembly) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_part_count";
    require(out != nullptr, kFn, "out is NULL");
    require(assembly != nullptr, kFn, "assembly is NULL");
    require(assembly->assembly.parts.size() <= kMaxParts, kFn, "more than INT32_MAX parts");
    *out = static_cast<int32_t>(assembly->assembly.parts.size());
    return TSEP_OK;
  });
}

int32_t tsep_assembly_part_name(size_t* length, char* buffer, size_t capacity,
                                const tsep_assembly* assembly, int32_t i) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_part_name";
    require(length != nullptr, kFn, "length is NULL");
    require(assembly != nullptr, kFn, "assembly is NULL");
    const auto& parts = assembly->assembly.parts;
    require(i >= 0 && static_cast<size_t>(i) < parts.size(), kFn, "i is outside [0, part count)");
    return tsep::capi::copy_text(length, buffer, capacity, parts[static_cast<size_t>(i)].name, kFn);
  });
}

int32_t tsep_cad_support(int32_t* available, size_t* length, char* buffer, size_t capacity) {
  return guard([&] {
    constexpr const char* kFn = "tsep_cad_support";
    require(available != nullptr, kFn, "available is NULL");
    require(length != nullptr, kFn, "length is NULL");
    bool ok = false;
    const std::string text = tsep::cad_adapter_status(&ok);
    *available = ok ? 1 : 0;
    return tsep::capi::copy_text(length, buffer, capacity, text, kFn);
  });
}

int32_t tsep_assembly_cad_info(tsep_cad_info* out, const tsep_assembly* assembly) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_cad_info";
    require(out != nullptr, kFn, "out is NULL");
    require(assembly != nullptr, kFn, "assembly is NULL");
    if (out->struct_size < TSEP_FIELD_END(tsep_cad_info, struct_size)) {
      return fail(TSEP_ERROR_STRUCT_SIZE, std::string(kFn) + ": out->struct_size is " +
                                              std::to_string(out->struct_size) +
                                              "; set it to sizeof(tsep_cad_info)");
    }
    const auto& cad = assembly->assembly.cad;
    require(cad.has_value(), kFn, "the assembly was not read from a STEP or BREP file");
    tsep_cad_info info{};
    info.struct_size = out->struct_size;
    info.deflection = cad->deflection;
    info.angular_deflection = cad->angular_deflection;
    info.tolerance = assembly->assembly.tolerance;
    info.rigid_subassemblies = cad->rigid_subassemblies ? 1 : 0;
    info.seconds_read = cad->seconds_read;
    info.seconds_tessellate = cad->seconds_tessellate;
    info.seconds_overlaps = cad->seconds_overlaps;
    std::memcpy(out, &info, std::min(out->struct_size, sizeof info));
    return TSEP_OK;
  });
}

int32_t tsep_assembly_file_units(size_t* length, char* buffer, size_t capacity,
                                 const tsep_assembly* assembly) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_file_units";
    require(length != nullptr, kFn, "length is NULL");
    require(assembly != nullptr, kFn, "assembly is NULL");
    const auto& cad = assembly->assembly.cad;
    return tsep::capi::copy_text(length, buffer, capacity, cad ? cad->file_units : "", kFn);
  });
}

int32_t tsep_assembly_part_path(size_t* length, char* buffer, size_t capacity,
                                const tsep_assembly* assembly, int32_t i) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_part_path";
    require(length != nullptr, kFn, "length is NULL");
    require(assembly != nullptr, kFn, "assembly is NULL");
    const auto& a = assembly->assembly;
    require(i >= 0 && static_cast<size_t>(i) < a.parts.size(), kFn, "i is outside [0, part count)");
    const auto k = static_cast<size_t>(i);
    const std::string& text = a.cad && k < a.cad->paths.size() ? a.cad->paths[k] : a.parts[k].name;
    return tsep::capi::copy_text(length, buffer, capacity, text, kFn);
  });
}

int32_t tsep_assembly_find_part(int32_t* out, const tsep_assembly* assembly, const char* name) {
  return guard([&] {
    constexpr const char* kFn = "tsep_assembly_find_part";
    require(out != nullptr, kFn, "out is NULL");
    *out = -1;
    require(assembly != nullptr, kFn, "assembly is NULL");
    require(name != nullptr, kFn, "name is NULL");
    *out = tsep::find_part(assembly->assembly, name);
    return TSEP_OK;
  });
}

}  // extern "C"
