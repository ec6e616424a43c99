// Readers of STL (ASCII, binary) and Wavefront OBJ meshes (docs/assembly-format.md).
#include "io/mesh_io.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <set>
#include <unordered_map>
#include <utility>

#include "geometry/convex_pieces_3d.hpp"
#include "io/io_util.hpp"
#include "tsep/error.hpp"

namespace tsep::detail {

namespace {

constexpr std::size_t kStlHeader = 84;  // 80 bytes of text, then the triangle count
constexpr std::size_t kStlRecord = 50;  // normal, three corners (12 floats), attribute count

bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i]))) {
      return false;
    }
  }
  return true;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// The lines of a text, each without its end-of-line characters, numbered from 1.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    pos_ = stop + 1;
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// The text after the first token (a name that may hold spaces), trimmed.
std::string rest_of(std::string_view line, std::string_view first) {
  std::size_t i = line.find(first);
  i = i == std::string_view::npos ? line.size() : i + first.size();
  while (i < line.size() && is_space(line[i])) ++i;
  std::size_t j = line.size();
  while (j > i && is_space(line[j - 1])) --j;
  return std::string(line.substr(i, j - i));
}

std::string shown(std::string_view token) {
  constexpr std::size_t kMax = 24;
  std::string s(token.substr(0, kMax));
  if (token.size() > kMax) s += "...";
  return quote(s);
}

double number(std::string_view token, const std::string& where) {
  double v = 0.0;
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (first != last && *first == '+') ++first;  // from_chars does not take a leading '+'
  const auto res = std::from_chars(first, last, v);
  if (res.ec != std::errc() || res.ptr != last) {
    throw BadInputError(where + ": " + shown(token) + " is not a number");
  }
  if (!std::isfinite(v)) throw BadInputError(where + ": " + shown(token) + " is not finite");
  return v;
}

// Merges vertices at equal coordinates (+0 and -0 are equal) and drops triangles that repeat
// a corner.
class MeshBuilder {
 public:
  int vertex(const Vec3& p) {
    const Key k{bits(p.x), bits(p.y), bits(p.z)};
    const auto [it, fresh] = index_.emplace(k, static_cast<int>(mesh_.vertices.size()));
    if (fresh) mesh_.vertices.push_back({p.x + 0.0, p.y + 0.0, p.z + 0.0});
    return it->second;
  }
  void triangle(int a, int b, int c) {
    if (a == b || b == c || a == c) return;
    mesh_.triangles.push_back({a, b, c});
  }
  bool empty() const { return mesh_.triangles.empty(); }
  Mesh3 take() {
    index_.clear();
    return std::exchange(mesh_, Mesh3{});
  }

 private:
  using Key = std::array<std::uint64_t, 3>;
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 0x9E3779B97F4A7C15ull;
      for (std::uint64_t v : k) h = (h ^ v) * 0x100000001B3ull + (h >> 29);
      return static_cast<std::size_t>(h);
    }
  };
  static std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v + 0.0); }
  std::unordered_map<Key, int, Hash> index_;
  Mesh3 mesh_;
};

std::uint32_t little_u32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

float little_float(const unsigned char* p) { return std::bit_cast<float>(little_u32(p)); }

bool binary_stl_size(std::string_view bytes, std::size_t file_size) {
  if (bytes.size() < kStlHeader || file_size < kStlHeader) return false;
  const std::uint64_t n =
      little_u32(reinterpret_cast<const unsigned char*>(bytes.data()) + kStlHeader - 4);
  return file_size == kStlHeader + n * kStlRecord;
}

std::vector<MeshObject> parse_binary_stl(std::string_view bytes) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t n = little_u32(data + kStlHeader - 4);
  MeshBuilder builder;
  for (std::size_t t = 0; t < n; ++t) {
    const unsigned char* r = data + kStlHeader + t * kStlRecord + 12;  // after the normal
    std::array<int, 3> idx{};
    for (int c = 0; c < 3; ++c) {
      Vec3 p;
      double* xyz[3] = {&p.x, &p.y, &p.z};
      for (int k = 0; k < 3; ++k) {
        const float f = little_float(r + 12 * c + 4 * k);
        if (!std::isfinite(f)) {
          throw BadInputError("binary STL triangle " + std::to_string(t) + ": corner " +
                              std::to_string(c) + " has a coordinate that is not finite");
        }
        *xyz[k] = static_cast<double>(f);
      }
      idx[c] = builder.vertex(p);
    }
    builder.triangle(idx[0], idx[1], idx[2]);
  }
  std::vector<MeshObject> out;
  if (!builder.empty()) out.push_back({"", builder.take()});
  return out;
}

std::vector<MeshObject> parse_ascii_stl(std::string_view text) {
  std::vector<MeshObject> out;
  Lines lines(text);
  std::string_view line;
  enum class State { kOutside, kSolid, kFacet, kLoop, kEndLoop } state = State::kOutside;
  MeshBuilder builder;
  std::string name;
  std::array<int, 3> corner{};
  int corners = 0;
  auto where = [&] { return "STL line " + std::to_string(lines.number()); };
  auto expect = [&](const char* what, std::string_view got) {
    throw BadInputError(where() + ": expected " + what + " (got " + shown(got) + ")");
  };
  while (lines.next(line)) {
    const std::vector<std::string_view> t = tokens(line);
    if (t.empty()) continue;
    const std::string_view key = t[0];
    switch (state) {
      case State::kOutside:
        if (!iequal(key, "solid")) expect("\"solid\"", key);
        name = rest_of(line, key);
        state = State::kSolid;
        break;
      case State::kSolid:
        if (iequal(key, "endsolid")) {
          out.push_back({name, builder.take()});
          state = State::kOutside;
        } else if (iequal(key, "facet")) {
          state = State::kFacet;  // the normal is not used: the corners' order gives the side
        } else {
          expect("\"facet\" or \"endsolid\"", key);
        }
        break;
      case State::kFacet:
        if (!iequal(key, "outer") || t.size() < 2 || !iequal(t[1], "loop")) {
          expect("\"outer loop\"", key);
        }
        corners = 0;
        state = State::kLoop;
        break;
      case State::kLoop:
        if (iequal(key, "vertex")) {
          if (t.size() != 4) {
            throw BadInputError(where() + ": a vertex has three coordinates (got " +
                                std::to_string(t.size() - 1) + ")");
          }
          if (corners == 3) {
            throw BadInputError(where() + ": a facet has three vertices (got a fourth)");
          }
          const Vec3 p{number(t[1], where()), number(t[2], where()), number(t[3], where())};
          corner[corners++] = builder.vertex(p);
        } else if (iequal(key, "endloop")) {
          if (corners != 3) {
            throw BadInputError(where() + ": a facet has three vertices (got " +
                                std::to_string(corners) + ")");
          }
          builder.triangle(corner[0], corner[1], corner[2]);
          state = State::kEndLoop;
        } else {
          expect("\"vertex\" or \"endloop\"", key);
        }
        break;
      case State::kEndLoop:
        if (!iequal(key, "endfacet")) expect("\"endfacet\"", key);
        state = State::kSolid;
        break;
    }
  }
  if (state != State::kOutside) {
    throw BadInputError("STL: the file ends inside solid " + quote(name) +
                        " (truncated? no \"endsolid\")");
  }
  return out;
}

// The first statement of an OBJ file, or empty.
std::string_view first_statement(std::string_view text) {
  Lines lines(text);
  std::string_view line;
  while (lines.next(line)) {
    const std::vector<std::string_view> t = tokens(line);
    if (t.empty() || t[0].starts_with('#')) continue;
    return t[0];
  }
  return {};
}

// OBJ statements of free-form geometry, which a triangle mesh cannot hold.
bool free_form(std::string_view key) {
  static const char* const kKeys[] = {"cstype", "deg",  "bmat", "step", "curv", "curv2", "surf",
                                      "parm",   "trim", "hole", "scrv", "sp",   "end",   "con"};
  return std::any_of(std::begin(kKeys), std::end(kKeys), [&](const char* k) { return key == k; });
}

// Fan triangulation of a polygon face, after checking that it is convex in its plane (Newell
// normal; a fan of a non-convex polygon would cover area outside it).
void add_polygon(MeshBuilder& builder, const std::vector<int>& face,
                 const std::vector<Vec3>& corners, const std::string& where) {
  if (face.size() == 3) {
    builder.triangle(face[0], face[1], face[2]);
    return;
  }
  const std::size_t n = face.size();
  double nx = 0, ny = 0, nz = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = corners[i];
    const Vec3& b = corners[(i + 1) % n];
    nx += (a.y - b.y) * (a.z + b.z);
    ny += (a.z - b.z) * (a.x + b.x);
    nz += (a.x - b.x) * (a.y + b.y);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = corners[i];
    const Vec3& b = corners[(i + 1) % n];
    const Vec3& c = corners[(i + 2) % n];
    const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
    const double vx = c.x - b.x, vy = c.y - b.y, vz = c.z - b.z;
    const double turn =
        (uy * vz - uz * vy) * nx + (uz * vx - ux * vz) * ny + (ux * vy - uy * vx) * nz;
    if (turn < 0) {
      throw BadInputError(where + ": a face of " + std::to_string(n) +
                          " vertices is not convex (triangulate the mesh when exporting it)");
    }
  }
  for (std::size_t i = 1; i + 1 < n; ++i) builder.triangle(face[0], face[i], face[i + 1]);
}

}  // namespace

MeshFormat sniff_mesh_format(std::string_view bytes, std::size_t file_size) {
  if (binary_stl_size(bytes, file_size)) return MeshFormat::kStl;
  std::size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  const std::string_view head = bytes.substr(i);
  if (head.size() >= 5 && iequal(head.substr(0, 5), "solid") &&
      (head.size() == 5 || std::isspace(static_cast<unsigned char>(head[5])))) {
    const std::string_view probe = head.substr(0, 4096);
    if (probe.find("facet") != std::string_view::npos ||
        probe.find("endsolid") != std::string_view::npos) {
      return MeshFormat::kStl;
    }
  }
  static const char* const kObj[] = {"v", "vt", "vn", "f", "o", "g", "s", "mtllib", "usemtl"};
  const std::string_view first = first_statement(bytes.substr(0, 65536));
  for (const char* k : kObj) {
    if (first == k) return MeshFormat::kObj;
  }
  // A file of comments only, starting with '#', is not taken for OBJ: JSON never starts so, but
  // nothing says it is a mesh either.
  return MeshFormat::kNone;
}

std::vector<MeshObject> parse_stl(std::string_view bytes) {
  if (binary_stl_size(bytes, bytes.size())) return parse_binary_stl(bytes);
  return parse_ascii_stl(bytes);
}

std::vector<MeshObject> parse_obj(std::string_view text) {
  std::vector<Vec3> vertices;  // as written; MeshBuilder merges equal ones per object
  std::vector<MeshObject> out;
  MeshBuilder builder;
  std::vector<int> merged;  // OBJ vertex -> builder's vertex, for the current object; -1 unset
  std::string name;
  bool has_o = false;
  {  // "g" names the objects only when there is no "o" at all
    Lines probe(text);
    std::string_view line;
    while (probe.next(line)) {
      const std::vector<std::string_view> t = tokens(line);
      if (!t.empty() && t[0] == "o") {
        has_o = true;
        break;
      }
    }
  }
  auto close_object = [&] {
    Mesh3 mesh = builder.take();  // also clears the merge index for the next object
    if (!mesh.triangles.empty()) out.push_back({name, std::move(mesh)});
    std::fill(merged.begin(), merged.end(), -1);
  };
  Lines lines(text);
  std::string_view raw;
  std::string joined;
  while (lines.next(raw)) {
    std::string_view line = raw;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!line.empty() && line.back() == '\\') {  // continued on the next line
      joined.append(line.substr(0, line.size() - 1));
      joined += ' ';
      continue;
    }
    if (!joined.empty()) {
      joined.append(line);
      line = joined;
    }
    const std::string where = "OBJ line " + std::to_string(lines.number());
    const std::vector<std::string_view> t = tokens(line.substr(0, line.find('#')));
    if (!t.empty()) {
      const std::string_view key = t[0];
      if (key == "v") {
        if (t.size() < 4 || t.size() > 7) {
          throw BadInputError(where + ": a vertex \"v x y z\" has three coordinates");
        }
        Vec3 p{number(t[1], where), number(t[2], where), number(t[3], where)};
        if (t.size() == 5) {  // homogeneous weight
          const double w = number(t[4], where);
          if (w == 0) throw BadInputError(where + ": the vertex's weight w is 0");
          p = {p.x / w, p.y / w, p.z / w};
        }  // 7 values: x y z r g b (vertex colours), ignored
        vertices.push_back(p);
        merged.push_back(-1);
      } else if (key == "f") {
        if (t.size() < 4) throw BadInputError(where + ": a face has at least three vertices");
        std::vector<int> face;
        std::vector<Vec3> corners;
        for (std::size_t k = 1; k < t.size(); ++k) {
          const std::string_view ref = t[k].substr(0, t[k].find('/'));
          long long i = 0;
          const auto res = std::from_chars(ref.data(), ref.data() + ref.size(), i);
          if (res.ec != std::errc() || res.ptr != ref.data() + ref.size() || i == 0) {
            throw BadInputError(where + ": " + shown(t[k]) + " is not a vertex reference");
          }
          const long long count = static_cast<long long>(vertices.size());
          const long long v = i > 0 ? i - 1 : count + i;  // negative: relative to the last
          if (v < 0 || v >= count) {
            throw BadInputError(where + ": vertex " + std::to_string(i) + " is not defined (" +
                                std::to_string(count) + " vertices so far)");
          }
          int& m = merged[static_cast<std::size_t>(v)];
          if (m < 0) m = builder.vertex(vertices[static_cast<std::size_t>(v)]);
          face.push_back(m);
          corners.push_back(vertices[static_cast<std::size_t>(v)]);
        }
        add_polygon(builder, face, corners, where);
      } else if (key == "o" || (key == "g" && !has_o)) {
        close_object();
        name = rest_of(line, key);
      } else if (free_form(key)) {
        throw BadInputError(where + ": free-form geometry (" + shown(key) +
                            ") is not read; export the model as a triangle mesh");
      }
      // Everything else (vt, vn, vp, s, usemtl, mtllib, l, p, "g" within objects, ...) does
      // not change the solid.
    }
    joined.clear();
  }
  close_object();
  return out;
}

std::vector<Mesh3> split_solids(const Mesh3& mesh) {
  std::vector<Mesh3> parts = mesh_components_3d(mesh);
  const std::size_t nc = parts.size();
  if (nc <= 1) return parts;

  struct Info {
    double volume = 0;
    Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  };
  std::vector<Info> info(nc);
  for (std::size_t k = 0; k < nc; ++k) {
    Info& c = info[k];
    const Mesh3& m = parts[k];
    const Vec3& o = m.vertices.front();  // differences from a vertex keep the sum accurate
    for (const auto& t : m.triangles) {
      const Vec3& a = m.vertices[static_cast<std::size_t>(t[0])];
      const Vec3& b = m.vertices[static_cast<std::size_t>(t[1])];
      const Vec3& d = m.vertices[static_cast<std::size_t>(t[2])];
      const double ax = a.x - o.x, ay = a.y - o.y, az = a.z - o.z;
      const double bx = b.x - o.x, by = b.y - o.y, bz = b.z - o.z;
      const double dx = d.x - o.x, dy = d.y - o.y, dz = d.z - o.z;
      c.volume +=
          (ax * (by * dz - bz * dy) + ay * (bz * dx - bx * dz) + az * (bx * dy - by * dx)) / 6;
    }
    for (const Vec3& p : m.vertices) {
      c.lo = {std::min(c.lo.x, p.x), std::min(c.lo.y, p.y), std::min(c.lo.z, p.z)};
      c.hi = {std::max(c.hi.x, p.x), std::max(c.hi.y, p.y), std::max(c.hi.z, p.z)};
    }
  }
  auto box_volume = [](const Info& c) {
    return (c.hi.x - c.lo.x) * (c.hi.y - c.lo.y) * (c.hi.z - c.lo.z);
  };
  auto inside = [](const Info& in, const Info& out) {
    return out.lo.x <= in.lo.x && out.lo.y <= in.lo.y && out.lo.z <= in.lo.z &&
           in.hi.x <= out.hi.x && in.hi.y <= out.hi.y && in.hi.z <= out.hi.z;
  };
  // Each component's solid: itself when outward or flat, the smallest outward container for a
  // cavity (itself when there is none: the part checks say it is inside out).
  std::vector<std::size_t> solid(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    solid[c] = c;
    if (info[c].volume >= 0) continue;
    double best = HUGE_VAL;
    for (std::size_t o = 0; o < nc; ++o) {
      if (o != c && info[o].volume > 0 && inside(info[c], info[o]) && box_volume(info[o]) < best) {
        best = box_volume(info[o]);
        solid[c] = o;
      }
    }
  }
  // Cavities join their solid (appended with their vertices renumbered).
  std::vector<Mesh3> out;
  std::vector<std::size_t> slot(nc, SIZE_MAX);
  for (std::size_t k = 0; k < nc; ++k) {
    const std::size_t s = solid[k];
    if (slot[s] == SIZE_MAX) {
      slot[s] = out.size();
      out.emplace_back();
    }
    Mesh3& m = out[slot[s]];
    const int offset = static_cast<int>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), parts[k].vertices.begin(), parts[k].vertices.end());
    for (const auto& t : parts[k].triangles)
      m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return out;
}

namespace {

// The objects with triangles of a mesh file's bytes; errors prefixed with the path.
std::vector<MeshObject> parse_mesh(const std::string& path, std::string_view bytes,
                                   MeshFormat format) {
  std::vector<MeshObject> objects;
  try {
    if (format == MeshFormat::kStl) {
      objects = parse_stl(bytes);
    } else if (format == MeshFormat::kObj) {
      objects = parse_obj(bytes);
    } else {
      throw BadInputError("not an STL or OBJ mesh file");
    }
  } catch (const BadInputError& e) {
    throw BadInputError(path + ": " + e.what());
  }
  std::erase_if(objects, [](const MeshObject& o) { return o.mesh.triangles.empty(); });
  if (objects.empty()) throw BadInputError(path + ": the file holds no triangle");
  return objects;
}

}  // namespace

std::vector<MeshObject> read_mesh_objects(const std::string& path) {
  const std::string bytes = read_text_file(path);
  return parse_mesh(path, bytes, sniff_mesh_format(bytes, bytes.size()));
}

Assembly mesh_file_assembly(const std::string& path, std::string_view bytes, MeshFormat format) {
  std::vector<MeshObject> objects = parse_mesh(path, bytes, format);
  Assembly a;
  a.dimension = 3;
  a.units = "mm";
  const std::string stem = std::filesystem::path(path).stem().string();
  // Repeated names get "#2", "#3", ...: the first free one (a file may itself use "a#2").
  std::set<std::string> used;
  auto unique = [&](const std::string& name) {
    std::string n = name;
    for (int k = 2; used.count(n) != 0; ++k) n = name + "#" + std::to_string(k);
    used.insert(n);
    return n;
  };
  auto add = [&](std::string name, Mesh3 mesh) {
    Part p;
    p.name = unique(std::move(name));
    p.kind = GeometryKind::kMesh;
    p.mesh = std::move(mesh);
    a.parts.push_back(std::move(p));
  };
  if (objects.size() == 1) {
    const std::string base = objects[0].name.empty() ? stem : objects[0].name;
    std::vector<Mesh3> solids = split_solids(objects[0].mesh);
    if (solids.size() == 1) {
      add(base, std::move(solids[0]));
    } else {
      for (std::size_t k = 0; k < solids.size(); ++k)
        add(base + "#" + std::to_string(k + 1), std::move(solids[k]));
    }
  } else {
    for (std::size_t k = 0; k < objects.size(); ++k) {
      add(objects[k].name.empty() ? stem + "#" + std::to_string(k + 1) : objects[k].name,
          std::move(objects[k].mesh));
    }
  }
  return a;
}

}  // namespace tsep::detail
