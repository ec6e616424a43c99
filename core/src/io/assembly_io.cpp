// The tsep-assembly reader (CONTRACT.md section 1; the format as implemented is in
// docs/assembly-format.md). Only the form of the document is checked here; the geometry is
// checked exactly by normalize_assembly (geometry/polygon_validate.cpp).
#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "io/io_util.hpp"
#include "io/json_util.hpp"
#include "io/mesh_io.hpp"
#include "io/puzzle_io.hpp"
#include "tsep/assembly.hpp"
#include "tsep/cad.hpp"
#include "tsep/error.hpp"

namespace tsep {

namespace {

using detail::brief_json;
using detail::finite_number;
using detail::parse_document;
using detail::quote;
using nlohmann::json;

const json* member(const json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

// Geometry objects are read strictly: an unknown key there is most likely a misspelling
// ("hole" for "holes") that would silently change the part's shape.
void check_keys(const json& object, std::initializer_list<const char*> allowed,
                const std::string& what) {
  for (const auto& item : object.items()) {
    bool known = false;
    std::string list;
    for (const char* a : allowed) {
      known = known || item.key() == a;
      if (!list.empty()) list += ", ";
      list += quote(a);
    }
    if (!known) {
      throw BadInputError(what + " has an unknown key " + quote(item.key()) + " (expected " + list +
                          ")");
    }
  }
}

const json& array_member(const json& object, const char* key, const std::string& what) {
  const json* v = member(object, key);
  if (v == nullptr) throw BadInputError(what + " has no " + quote(key));
  if (!v->is_array()) {
    throw BadInputError(what + ": " + quote(key) + " must be an array (got " + brief_json(*v) +
                        ")");
  }
  return *v;
}

const char* const kAxes[3] = {"x", "y", "z"};

Vec2 parse_vertex2(const json& v, const std::string& what) {
  if (!v.is_array() || v.size() != 2) {
    throw BadInputError(what + " must be [x, y] (got " + brief_json(v) + ")");
  }
  return {finite_number(v[0], "x of " + what), finite_number(v[1], "y of " + what)};
}

Vec3 parse_vertex3(const json& v, const std::string& what) {
  if (!v.is_array() || v.size() != 3) {
    throw BadInputError(what + " must be [x, y, z] (got " + brief_json(v) + ")");
  }
  return {finite_number(v[0], "x of " + what), finite_number(v[1], "y of " + what),
          finite_number(v[2], "z of " + what)};
}

std::vector<Vec2> parse_ring(const json& v, const std::string& what) {
  if (!v.is_array()) {
    throw BadInputError(what + " must be an array of [x, y] vertices (got " + brief_json(v) + ")");
  }
  std::vector<Vec2> ring;
  ring.reserve(v.size());
  for (std::size_t k = 0; k < v.size(); ++k)
    ring.push_back(parse_vertex2(v[k], what + " vertex " + std::to_string(k)));
  return ring;
}

// {"outer": ring, "holes": [ring, ...]}; `what` names the object in messages.
Polygon2 parse_polygon(const json& v, const std::string& what) {
  if (!v.is_object()) {
    throw BadInputError(what + " must be an object {\"outer\": [...], \"holes\": [...]} (got " +
                        brief_json(v) + ")");
  }
  check_keys(v, {"outer", "holes"}, what);
  const json* outer = member(v, "outer");
  if (outer == nullptr) throw BadInputError(what + " has no \"outer\" ring");
  Polygon2 polygon;
  polygon.outer = parse_ring(*outer, "outer ring");
  if (const json* holes = member(v, "holes")) {
    if (!holes->is_array()) {
      throw BadInputError("\"holes\" must be an array of rings (got " + brief_json(*holes) + ")");
    }
    for (std::size_t h = 0; h < holes->size(); ++h)
      polygon.holes.push_back(parse_ring((*holes)[h], "hole " + std::to_string(h)));
  }
  return polygon;
}

const json& nonempty_list(const json& v, const char* key) {
  if (!v.is_array()) {
    throw BadInputError(quote(key) + " must be an array (got " + brief_json(v) + ")");
  }
  if (v.empty()) throw BadInputError(quote(key) + " is empty");
  return v;
}

// [min..., max...] with `d` entries each; min < max is checked here for 2D boxes because they
// become rectangles (normalize_assembly checks it again for 3D boxes, which stay boxes).
std::vector<double> parse_box(const json& v, int d, const std::string& what) {
  static const char* const kNames2[4] = {"xmin", "ymin", "xmax", "ymax"};
  static const char* const kNames3[6] = {"xmin", "ymin", "zmin", "xmax", "ymax", "zmax"};
  const char* const* names = d == 2 ? kNames2 : kNames3;
  if (!v.is_array() || static_cast<int>(v.size()) != 2 * d) {
    std::string form;
    for (int k = 0; k < 2 * d; ++k) {
      if (k) form += ", ";
      form += names[k];
    }
    throw BadInputError(what + " must be [" + form + "] (got " + brief_json(v) + ")");
  }
  std::vector<double> c(2 * d);
  for (int k = 0; k < 2 * d; ++k) {
    const std::string name = std::string(names[k]) + " of " + what;
    c[k] = finite_number(v[k], name);
    // Here too, so that a 2D box is named as such and not as the ring it becomes.
    if (std::abs(c[k]) > kMaxMagnitude) {
      throw BadInputError(name + " is " + detail::number_text(c[k]) +
                          ", beyond the largest magnitude tsep accepts (1e30)");
    }
  }
  return c;
}

void parse_geometry_2d(const json& p, const std::string& key, Part& part) {
  part.kind = GeometryKind::kPolygons;  // 2D: the part is the union of its regions
  const json& g = p.at(key);
  if (key == "polygon") {
    part.regions.push_back(parse_polygon(g, "\"polygon\""));
  } else if (key == "polygons") {
    nonempty_list(g, "polygons");
    for (std::size_t r = 0; r < g.size(); ++r) {
      try {
        part.regions.push_back(parse_polygon(g[r], "the region"));
      } catch (const BadInputError& e) {
        throw BadInputError("region " + std::to_string(r) + ": " + e.what());
      }
    }
  } else {  // boxes
    nonempty_list(g, "boxes");
    for (std::size_t b = 0; b < g.size(); ++b) {
      const std::string what = "box " + std::to_string(b);
      const std::vector<double> c = parse_box(g[b], 2, what);
      for (int a = 0; a < 2; ++a) {
        if (!(c[a] < c[a + 2])) {
          throw BadInputError(what + ": " + kAxes[a] + "min must be less than " + kAxes[a] +
                              "max (got " + brief_json(g[b][a]) + " and " +
                              brief_json(g[b][a + 2]) + ")");
        }
      }
      // Counterclockwise, as normalize_assembly leaves every outer ring.
      part.regions.push_back({{{c[0], c[1]}, {c[2], c[1]}, {c[2], c[3]}, {c[0], c[3]}}, {}});
    }
  }
}

// "mesh_file": a path (relative to the assembly file's folder) or {"path", "object", "scale",
// "rotation", "translation"}: the file's mesh (one object of it, or the union of all), each
// point x placed at rotation * (scale * x) + translation.
void parse_mesh_file(const json& g, const std::string& base_dir, Part& part) {
  part.kind = GeometryKind::kMesh;
  const json* path_value = &g;
  if (g.is_object()) {
    check_keys(g, {"path", "object", "scale", "rotation", "translation"}, "\"mesh_file\"");
    path_value = member(g, "path");
    if (path_value == nullptr) throw BadInputError("\"mesh_file\" has no \"path\"");
  }
  if (!path_value->is_string() || path_value->get_ref<const std::string&>().empty()) {
    throw BadInputError(
        "\"mesh_file\" must be a file name or an object {\"path\": ..., ...} (got " +
        brief_json(g) + ")");
  }
  std::filesystem::path file(path_value->get<std::string>());
  if (file.is_relative() && !base_dir.empty()) file = std::filesystem::path(base_dir) / file;
  std::vector<detail::MeshObject> objects = detail::read_mesh_objects(file.string());
  double scale = 1.0;
  double r[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Vec3 shift;
  if (g.is_object()) {
    if (const json* o = member(g, "object")) {
      if (!o->is_string()) {
        throw BadInputError("\"object\" must be a string (got " + brief_json(*o) + ")");
      }
      const std::string want = o->get<std::string>();
      std::string names;
      auto it = std::find_if(objects.begin(), objects.end(),
                             [&](const detail::MeshObject& m) { return m.name == want; });
      if (it == objects.end()) {
        for (const auto& m : objects) names += (names.empty() ? "" : ", ") + quote(m.name);
        throw BadInputError(
            file.string() + " has no object " + quote(want) +
            (names.empty() ? std::string(" (it has no named object)") : " (it has " + names + ")"));
      }
      objects = {std::move(*it)};
    }
    if (const json* sc = member(g, "scale")) {
      scale = finite_number(*sc, "\"scale\"");
      if (!(scale > 0)) throw BadInputError("\"scale\" must be > 0 (got " + brief_json(*sc) + ")");
    }
    if (const json* rot = member(g, "rotation")) {
      if (!rot->is_array() || rot->size() != 3) {
        throw BadInputError("\"rotation\" must be a 3x3 matrix [[...], [...], [...]] (got " +
                            brief_json(*rot) + ")");
      }
      for (int i = 0; i < 3; ++i) {
        const json& row = (*rot)[static_cast<std::size_t>(i)];
        if (!row.is_array() || row.size() != 3) {
          throw BadInputError("\"rotation\" row " + std::to_string(i) +
                              " must hold 3 numbers (got " + brief_json(row) + ")");
        }
        for (int j = 0; j < 3; ++j) {
          r[i][j] = finite_number(row[static_cast<std::size_t>(j)], "\"rotation\" entry");
        }
      }
      // A rotation: orthonormal rows (to 1e-9) and determinant +1 (a mirror would turn the
      // mesh inside out).
      double worst = 0;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          const double dot = r[i][0] * r[j][0] + r[i][1] * r[j][1] + r[i][2] * r[j][2];
          worst = std::max(worst, std::abs(dot - (i == j ? 1.0 : 0.0)));
        }
      }
      const double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                         r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                         r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
      if (worst > 1e-9 || det < 0) {
        throw BadInputError(
            "\"rotation\" is not a rotation matrix (" +
            std::string(det < 0 ? "determinant -1: a mirror" : "rows not orthonormal to 1e-9") +
            ")");
      }
    }
    if (const json* t = member(g, "translation")) shift = parse_vertex3(*t, "\"translation\"");
  }
  for (const detail::MeshObject& m : objects) {
    const int offset = static_cast<int>(part.mesh.vertices.size());
    for (const Vec3& v : m.mesh.vertices) {
      const double x = scale * v.x, y = scale * v.y, z = scale * v.z;
      part.mesh.vertices.push_back({r[0][0] * x + r[0][1] * y + r[0][2] * z + shift.x,
                                    r[1][0] * x + r[1][1] * y + r[1][2] * z + shift.y,
                                    r[2][0] * x + r[2][1] * y + r[2][2] * z + shift.z});
    }
    for (const auto& t : m.mesh.triangles)
      part.mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
}

void parse_geometry_3d(const json& p, const std::string& key, const std::string& base_dir,
                       Part& part) {
  const json& g = p.at(key);
  if (key == "mesh_file") {
    parse_mesh_file(g, base_dir, part);
  } else if (key == "mesh") {
    part.kind = GeometryKind::kMesh;
    if (!g.is_object()) {
      throw BadInputError(
          "\"mesh\" must be an object {\"vertices\": [...], \"triangles\": [...]} (got " +
          brief_json(g) + ")");
    }
    check_keys(g, {"vertices", "triangles"}, "\"mesh\"");
    const json& vs = array_member(g, "vertices", "\"mesh\"");
    const json& ts = array_member(g, "triangles", "\"mesh\"");
    part.mesh.vertices.reserve(vs.size());
    for (std::size_t k = 0; k < vs.size(); ++k)
      part.mesh.vertices.push_back(parse_vertex3(vs[k], "mesh vertex " + std::to_string(k)));
    part.mesh.triangles.reserve(ts.size());
    for (std::size_t t = 0; t < ts.size(); ++t) {
      const std::string what = "triangle " + std::to_string(t);
      const json& tri = ts[t];
      if (!tri.is_array() || tri.size() != 3) {
        throw BadInputError(what + " must be [a, b, c] vertex indices (got " + brief_json(tri) +
                            ")");
      }
      std::array<int, 3> idx{};
      for (int c = 0; c < 3; ++c) {
        if (!tri[c].is_number_integer()) {
          throw BadInputError(what + ": vertex index " + brief_json(tri[c]) + " is not an integer");
        }
        // Compare as signed 64 bit: uint64 values above INT64_MAX read as negative, also bad.
        const long long i = tri[c].get<long long>();
        if (i < 0 || i >= static_cast<long long>(vs.size())) {
          throw BadInputError(what + " refers to vertex " + brief_json(tri[c]) +
                              ", but the mesh has " + std::to_string(vs.size()) + " vertices");
        }
        idx[c] = static_cast<int>(i);
      }
      part.mesh.triangles.push_back(idx);
    }
  } else if (key == "boxes") {
    part.kind = GeometryKind::kBoxes;
    nonempty_list(g, "boxes");
    for (std::size_t b = 0; b < g.size(); ++b) {
      const std::vector<double> c = parse_box(g[b], 3, "box " + std::to_string(b));
      part.boxes3.push_back({{c[0], c[1], c[2]}, {c[3], c[4], c[5]}});
    }
  } else {  // convex_pieces
    part.kind = GeometryKind::kConvexPieces;
    nonempty_list(g, "convex_pieces");
    for (std::size_t k = 0; k < g.size(); ++k) {
      const std::string what = "convex piece " + std::to_string(k);
      if (!g[k].is_object()) {
        throw BadInputError(what + " must be an object {\"vertices\": [...]} (got " +
                            brief_json(g[k]) + ")");
      }
      check_keys(g[k], {"vertices"}, what);
      const json& vs = array_member(g[k], "vertices", what);
      ConvexPiece3 piece;
      piece.vertices.reserve(vs.size());
      for (std::size_t v = 0; v < vs.size(); ++v)
        piece.vertices.push_back(parse_vertex3(vs[v], what + " vertex " + std::to_string(v)));
      part.convex_pieces.push_back(std::move(piece));
    }
  }
}

// The part's geometry key: exactly one of those valid for the dimension.
std::string geometry_key(const json& p, int dimension) {
  static const std::vector<const char*> kKeys2 = {"polygon", "polygons", "boxes"};
  static const std::vector<const char*> kKeys3 = {"mesh", "mesh_file", "boxes", "convex_pieces"};
  static const std::vector<const char*> kOnly2 = {"polygon", "polygons"};
  static const std::vector<const char*> kOnly3 = {"mesh", "mesh_file", "convex_pieces"};
  for (const char* k : dimension == 2 ? kOnly3 : kOnly2) {
    if (p.contains(k)) {
      throw BadInputError(quote(k) + " is a " + (dimension == 2 ? "3D" : "2D") +
                          " geometry key, but the dimension is " + std::to_string(dimension));
    }
  }
  std::vector<std::string> found;
  std::string list;
  for (const char* k : dimension == 2 ? kKeys2 : kKeys3) {
    if (p.contains(k)) found.emplace_back(k);
    if (!list.empty()) list += ", ";
    list += quote(k);
  }
  if (found.empty()) throw BadInputError("no geometry (expected one of " + list + ")");
  if (found.size() > 1) {
    throw BadInputError("more than one geometry key (" + quote(found[0]) + " and " +
                        quote(found[1]) + "); a part has exactly one");
  }
  return found[0];
}

}  // namespace

Assembly parse_assembly_json(const std::string& text) { return parse_assembly_json_in(text, ""); }

namespace {

// "pairs": [{"parts": [a, b], "tolerance": t, "overlap": false}, {"parts": [c, d],
// "clearance": g}, ...] (docs/overlap.md).
void parse_pair_rules(const json& pairs,
                      const std::unordered_map<std::string, std::size_t>& index_of,
                      Assembly& assembly) {
  if (!pairs.is_array()) {
    throw BadInputError("\"pairs\" must be an array of pair rules (got " + brief_json(pairs) + ")");
  }
  for (std::size_t r = 0; r < pairs.size(); ++r) {
    const json& rule = pairs[r];
    const std::string label = "pair rule " + std::to_string(r);
    if (!rule.is_object()) {
      throw BadInputError(label + " must be an object (got " + brief_json(rule) + ")");
    }
    check_keys(rule, {"parts", "tolerance", "overlap", "clearance"}, label);
    const json* names = member(rule, "parts");
    if (names == nullptr || !names->is_array() || names->size() != 2 || !(*names)[0].is_string() ||
        !(*names)[1].is_string()) {
      throw BadInputError(label + ": \"parts\" must be two part names (got " +
                          (names ? brief_json(*names) : std::string("nothing")) + ")");
    }
    PairRule pr;
    int ends[2];
    for (int e = 0; e < 2; ++e) {
      const std::string n = (*names)[e].get<std::string>();
      const auto it = index_of.find(n);
      if (it == index_of.end()) throw BadInputError(label + ": no part is named " + quote(n));
      ends[e] = static_cast<int>(it->second);
    }
    if (ends[0] == ends[1]) throw BadInputError(label + ": a pair needs two different parts");
    pr.a = ends[0];
    pr.b = ends[1];
    if (const json* tol = member(rule, "tolerance")) {
      const double t = finite_number(*tol, label + ": \"tolerance\"");
      if (t < 0) {
        throw BadInputError(label + ": \"tolerance\" must be >= 0 (got " + brief_json(*tol) + ")");
      }
      pr.tolerance = t + 0.0;
    }
    if (const json* ov = member(rule, "overlap")) {
      if (!ov->is_boolean()) {
        throw BadInputError(label + ": \"overlap\" must be true or false (got " + brief_json(*ov) +
                            ")");
      }
      pr.overlap = ov->get<bool>();
    }
    if (const json* cl = member(rule, "clearance")) {
      const double c = finite_number(*cl, label + ": \"clearance\"");
      if (!(c > 0)) {
        throw BadInputError(label + ": \"clearance\" must be > 0 (got " + brief_json(*cl) + ")");
      }
      if (member(rule, "tolerance") != nullptr || member(rule, "overlap") != nullptr) {
        throw BadInputError(label + ": a pair with a \"clearance\" takes no \"tolerance\" and " +
                            "no \"overlap\" (it may neither touch nor overlap)");
      }
      pr.clearance = c;
    }
    assembly.pair_rules.push_back(pr);
  }
}

}  // namespace

Assembly parse_assembly_json_in(const std::string& text, const std::string& base_dir) {
  const json doc = parse_document(text);
  if (!doc.is_object()) throw BadInputError("a tsep-assembly document must be a JSON object");
  const json* format = member(doc, "format");
  if (format == nullptr || *format != "tsep-assembly") {
    throw BadInputError("not a tsep-assembly document (\"format\" must be \"tsep-assembly\")");
  }
  const json* version = member(doc, "version");
  if (version == nullptr || !version->is_number_integer() || *version != 1) {
    throw BadInputError("unsupported tsep-assembly version " +
                        (version ? brief_json(*version) : std::string("(missing)")) +
                        " (expected 1)");
  }
  Assembly assembly;
  const json* dimension = member(doc, "dimension");
  if (dimension == nullptr || !dimension->is_number_integer() ||
      (*dimension != 2 && *dimension != 3)) {
    throw BadInputError("\"dimension\" must be 2 or 3 (got " +
                        (dimension ? brief_json(*dimension) : std::string("nothing")) + ")");
  }
  assembly.dimension = dimension->get<int>();
  if (const json* units = member(doc, "units")) {
    if (!units->is_string()) {
      throw BadInputError("\"units\" must be a string (got " + brief_json(*units) + ")");
    }
    assembly.units = units->get<std::string>();
  }
  if (const json* tol = member(doc, "tolerance")) {
    const double t = finite_number(*tol, "\"tolerance\"");
    if (t < 0) throw BadInputError("\"tolerance\" must be >= 0 (got " + brief_json(*tol) + ")");
    assembly.tolerance = t + 0.0;  // -0 becomes +0
  }
  const json* parts = member(doc, "parts");
  if (parts == nullptr || !parts->is_array()) {
    throw BadInputError("\"parts\" must be an array of parts (got " +
                        (parts ? brief_json(*parts) : std::string("nothing")) + ")");
  }
  if (parts->empty()) throw BadInputError("\"parts\" is empty (an assembly needs a part)");

  std::unordered_map<std::string, std::size_t> index_of;
  assembly.parts.reserve(parts->size());
  for (std::size_t i = 0; i < parts->size(); ++i) {
    const json& p = (*parts)[i];
    const json* name = p.is_object() ? member(p, "name") : nullptr;
    const bool named =
        name != nullptr && name->is_string() && !name->get_ref<const std::string&>().empty();
    const std::string label =
        detail::part_label(named ? name->get<std::string>() : std::string(), i);
    if (!p.is_object()) {
      throw BadInputError(label + " must be an object (got " + brief_json(p) + ")");
    }
    if (name == nullptr) throw BadInputError(label + " has no \"name\"");
    if (!name->is_string()) {
      throw BadInputError(label + ": \"name\" must be a string (got " + brief_json(*name) + ")");
    }
    if (!named) throw BadInputError(label + ": \"name\" is empty");
    Part part;
    part.name = name->get<std::string>();
    const auto [it, fresh] = index_of.emplace(part.name, i);
    if (!fresh) {
      throw BadInputError(label + " (index " + std::to_string(i) +
                          "): the name is already used by part " + std::to_string(it->second));
    }
    try {
      if (const json* fixed = member(p, "fixed")) {
        if (!fixed->is_boolean()) {
          throw BadInputError("\"fixed\" must be true or false (got " + brief_json(*fixed) + ")");
        }
        part.fixed = fixed->get<bool>();
      }
      const std::string key = geometry_key(p, assembly.dimension);
      if (assembly.dimension == 2) {
        parse_geometry_2d(p, key, part);
      } else {
        parse_geometry_3d(p, key, base_dir, part);
      }
    } catch (const BadInputError& e) {
      throw BadInputError(label + ": " + e.what());
    } catch (const IoError& e) {
      // A "mesh_file" that cannot be read: which part wanted it.
      throw IoError(label + ": \"mesh_file\": " + e.what());
    }
    assembly.parts.push_back(std::move(part));
  }
  if (const json* pairs = member(doc, "pairs")) parse_pair_rules(*pairs, index_of, assembly);
  return assembly;
}

namespace {

// The reader is chosen by content (CONTRACT.md section 3): the formats that later releases
// read are recognised now, so that they get a clear "not yet" instead of a JSON syntax error.
const char* recognised_other_format(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  const std::string_view head = std::string_view(text).substr(i, 64);
  if (head.starts_with("ISO-10303-21")) return "STEP";
  if (head.starts_with("DBRep_DrawableShape") || head.starts_with("CASCADE Topology")) {
    return "BREP";
  }
  return nullptr;
}

}  // namespace

namespace {

// What a file that no reader takes looks like, for its error message: what it resembles (a
// truncated binary STL, an ASCII STL without facets), else the formats tried.
std::string unrecognised_file(const std::string& text) {
  std::string out =
      "not a file tsep reads (neither a tsep-assembly JSON document, an STL or OBJ mesh, a voxel "
      "puzzle, nor a STEP or BREP file)";
  // The size a binary STL of this header would have.
  auto as_binary_stl = [&] {
    std::uint32_t n = 0;
    for (int b = 3; b >= 0; --b) n = n * 256 + static_cast<unsigned char>(text[80 + b]);
    return "as a binary STL its header gives " + std::to_string(n) + " triangles, which need " +
           std::to_string(84 + 50 * static_cast<std::uint64_t>(n)) + " bytes, and the file has " +
           std::to_string(text.size());
  };
  const bool solid = text.compare(0, 5, "solid") == 0;
  if (solid)
    out += "; it starts as an ASCII STL (\"solid\") but no \"facet\" or \"endsolid\" follows";
  if (text.size() >= 84) out += std::string(solid ? ", and " : "; ") + as_binary_stl();
  return out;
}

}  // namespace

Assembly read_assembly_file(const std::string& path) {
  return read_assembly_file(path, ReadOptions{});
}

Assembly read_assembly_file(const std::string& path, const ReadOptions& options) {
  return read_assembly_file(path, options, nullptr);
}

Assembly read_assembly_file(const std::string& path, const ReadOptions& options,
                            FileFormat* format) {
  // CAD files are recognised by their first bytes and read by the adapter, which opens the file
  // itself: a STEP file of hundreds of megabytes is not read twice.
  auto is_cad = [](const char* kind) {
    return kind != nullptr &&
           (std::string_view(kind) == "STEP" || std::string_view(kind) == "BREP");
  };
  auto read_cad = [&](const char* kind) {
    if (format != nullptr) *format = kind[0] == 'S' ? FileFormat::kStep : FileFormat::kBrep;
    return read_cad_assembly(path, kind, options);
  };
  if (const char* kind = recognised_other_format(detail::read_text_file(path, 4096));
      is_cad(kind)) {
    return read_cad(kind);
  }
  const std::string text = detail::read_text_file(path);
  // Triangle meshes (io/mesh_io.cpp): a binary STL is recognised by its size, exactly.
  if (const detail::MeshFormat mesh = detail::sniff_mesh_format(text, text.size());
      mesh != detail::MeshFormat::kNone) {
    if (format != nullptr) {
      *format = mesh == detail::MeshFormat::kStl ? FileFormat::kStl : FileFormat::kObj;
    }
    return detail::mesh_file_assembly(path, text, mesh);
  }
  // Voxel puzzles (io/puzzle_io.cpp), recognised by content.
  const detail::PuzzleFormat puzzle = detail::sniff_puzzle_format(text);
  if (format != nullptr) {
    *format = puzzle == detail::PuzzleFormat::kNone    ? FileFormat::kTsepAssembly
              : puzzle == detail::PuzzleFormat::kDesia ? FileFormat::kDesia
                                                       : FileFormat::kBurrTools;
  }
  if (puzzle != detail::PuzzleFormat::kNone) {
    try {
      if (puzzle == detail::PuzzleFormat::kDesia) return detail::parse_desia_puz(text);
      return detail::parse_burrtools(text, options);
    } catch (const BadInputError& e) {
      throw BadInputError(path + ": " + e.what());
    } catch (const UnsupportedError& e) {
      throw UnsupportedError(path + ": " + e.what());
    }
  }
  // More leading white space than the head held.
  if (const char* other = recognised_other_format(text)) return read_cad(other);
  try {
    return parse_assembly_json_in(text, std::filesystem::path(path).parent_path().string());
  } catch (const IoError& e) {
    throw IoError(path + ": " + e.what());
  } catch (const BadInputError& e) {
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && text[first] != '{' && text[first] != '[') {
      throw BadInputError(path + ": " + unrecognised_file(text));
    }
    throw BadInputError(path + ": " + e.what());
  }
}

int find_part(const Assembly& assembly, const std::string& name) {
  for (std::size_t i = 0; i < assembly.parts.size(); ++i) {
    if (assembly.parts[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace tsep
