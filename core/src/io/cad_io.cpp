// CAD files (STEP, OCCT BREP) through libtsep_occt, loaded at run time (docs/step.md): a client
// that passes meshes or JSON never loads OpenCASCADE, and the core builds without it. The
// adapter's interface (tsep/occt_adapter.hpp) is plain data; no OCCT header is seen here.
#include "tsep/cad.hpp"

#include <dlfcn.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "geometry/convex_pieces_3d.hpp"
#include "io/io_util.hpp"
#include "tsep/error.hpp"
#include "tsep/occt_adapter.hpp"

namespace tsep {

using detail::quote;

namespace {

struct Loaded {
  const occt::Plugin* plugin = nullptr;
  std::string error;  // why it could not be loaded
};

// The places libtsep_occt is looked for, in order: TSEP_OCCT_LIBRARY (a full path; nothing else
// is tried when it is set), next to the library or program that holds this code (an installed
// libtsep and its plugin share a directory), the build tree (only for code running from it),
// the install directory, and the dynamic linker's search path.
std::vector<std::string> candidates() {
  if (const char* env = std::getenv("TSEP_OCCT_LIBRARY"); env != nullptr && *env != '\0') {
    return {env};
  }
  std::vector<std::string> out;
  Dl_info info{};
  std::string here;
  if (dladdr(reinterpret_cast<void*>(&candidates), &info) != 0 && info.dli_fname != nullptr) {
    here = std::filesystem::absolute(std::filesystem::path(info.dli_fname).parent_path());
    out.push_back((std::filesystem::path(here) / "libtsep_occt.so.1").string());
  }
#if defined(TSEP_OCCT_BUILD_PATH) && defined(TSEP_BUILD_TREE)
  if ((here + "/").rfind(TSEP_BUILD_TREE, 0) == 0) out.emplace_back(TSEP_OCCT_BUILD_PATH);
#endif
#ifdef TSEP_OCCT_INSTALL_PATH
  out.emplace_back(TSEP_OCCT_INSTALL_PATH);
#endif
  out.emplace_back("libtsep_occt.so.1");
  return out;
}

Loaded load() {
  Loaded l;
  std::string tried;
  for (const std::string& path : candidates()) {
    // A bare name goes through the linker's search path; a path that does not exist is skipped
    // quietly (only the last reason is reported).
    const bool bare = path.find('/') == std::string::npos;
    tried += (tried.empty() ? "" : ", ") + path;
    if (!bare && !std::filesystem::exists(path)) continue;
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      l.error = why != nullptr ? why : path + ": dlopen failed";
      continue;
    }
    using Entry = const occt::Plugin* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(handle, "tsep_occt_plugin_v1"));
    const occt::Plugin* plugin = entry != nullptr ? entry() : nullptr;
    if (plugin == nullptr || plugin->abi_version != occt::kPluginAbiVersion ||
        plugin->read_cad_file == nullptr) {
      l.error = path + " is not a compatible libtsep_occt";
      dlclose(handle);
      continue;
    }
    l.plugin = plugin;  // never unloaded: CadModels may hold its shapes
    return l;
  }
  if (l.error.empty()) l.error = "not found (looked for " + tried + ")";
  return l;
}

const Loaded& loaded() {
  static const Loaded l = load();
  return l;
}

const occt::Plugin& plugin_or_throw(const std::string& what) {
  const Loaded& l = loaded();
  if (l.plugin == nullptr) {
    throw UnsupportedError(what +
                           " needs the OpenCASCADE adapter libtsep_occt (tsep built with "
                           "-DTSEP_BUILD_OCCT=ON; TSEP_OCCT_LIBRARY may name the file): " +
                           l.error);
  }
  return *l.plugin;
}

// Tessellation vertices snap to a dyadic grid of 2^-g mm (docs/step.md): g = kCadGridBits, about
// a micrometre, or finer for a fine deflection, so that the grid stays 2^kGridBelowDeflection
// below it. A coarser grid folds the thin triangles of small parts: a 3 mm capacitor
// (C_Elec_3x5.4.step) snapped to 2^-10 mm had zero-area and self-intersecting triangles, a
// 4 micrometre model (brl-cad_test.brep) a solid snapped flat.
constexpr int kCadGridBits = 10;
constexpr int kGridBelowDeflection = 6;
constexpr int kFinestGridBits = 60;

int grid_bits(double deflection) {
  if (!(deflection > 0.0) || !std::isfinite(deflection)) return kCadGridBits;
  const int e = std::ilogb(deflection);  // 2^e <= deflection < 2^(e+1)
  return std::clamp(kGridBelowDeflection - e, kCadGridBits, kFinestGridBits);
}

double snap(double v, int bits) { return std::ldexp(std::nearbyint(std::ldexp(v, bits)), -bits); }

// The adapter's model, kept with the assembly (type-erased in CadSource) so that overlap
// volumes need not read the file again.
struct Held {
  occt::CadModel model;
};

}  // namespace

std::string cad_adapter_status(bool* available) {
  const Loaded& l = loaded();
  if (available != nullptr) *available = l.plugin != nullptr;
  if (l.plugin == nullptr) return l.error;
  return std::string("OpenCASCADE ") +
         (l.plugin->occt_version != nullptr ? l.plugin->occt_version : "?");
}

Assembly read_cad_assembly(const std::string& path, const std::string& format,
                           const ReadOptions& options) {
  const occt::Plugin& plugin = plugin_or_throw(format + " input");
  occt::CadReadOptions o;
  o.deflection = options.deflection;
  o.rigid_subassemblies = options.rigid_subassemblies;
  auto held = std::make_shared<Held>();
  held->model = plugin.read_cad_file(path, o);
  const occt::CadModel& m = held->model;
  if (m.solids.empty()) throw BadInputError(path + ": the file holds no solid");

  Assembly a;
  a.dimension = 3;
  a.units = "mm";
  // Exactly touching faces and coaxial zero-clearance cylinders meet as tessellated chords
  // that cut up to the deflection into each other: that much counts as contact
  // (docs/step.md). Overridden by --tolerance.
  a.tolerance = cad_contact_tolerance(m.deflection);
  CadSource src;
  src.path = path;
  src.format = m.format;
  src.file_units = m.file_units;
  src.deflection = m.deflection;
  src.angular_deflection = o.angular_deflection;
  src.rigid_subassemblies = o.rigid_subassemblies;
  src.seconds_read = m.seconds_read;
  src.seconds_tessellate = m.seconds_tessellate;
  src.occt_version = plugin.occt_version != nullptr ? plugin.occt_version : "";
  for (const occt::CadSolid& s : m.solids) {
    Part p;
    p.name = s.name;
    p.kind = GeometryKind::kMesh;
    p.mesh = s.mesh;
    // Tessellation vertices are arbitrary doubles: as exact rationals their products carry up to
    // 53-bit numerators per coordinate, which the exact geometry pays for in every gcd and in
    // the simplex fallbacks of the floorgraphs. Snapped to a dyadic grid of 2^-grid_bits mm
    // (welded vertices snap alike, so the mesh stays closed) a metre-sized model needs 20 bits;
    // the contact tolerance covers the shift (cad_contact_tolerance).
    const int bits = grid_bits(m.deflection);
    for (Vec3& v : p.mesh.vertices) v = {snap(v.x, bits), snap(v.y, bits), snap(v.z, bits)};
    a.parts.push_back(std::move(p));
    src.paths.push_back(s.path);
    src.faces.push_back(s.faces);
    src.triangle_faces.push_back(
        s.triangle_faces.size() == s.mesh.triangles.size() ? s.triangle_faces : std::vector<int>{});
  }
  src.model = std::shared_ptr<const void>(held, held.get());
  // The meshes are checked first (cheap; the overlap check below and the convex pieces are
  // not): a tessellation that is not a closed, oriented, non-self-intersecting surface is
  // reported with the solid's name and the deflection it was made with.
  for (const Part& p : a.parts) {
    auto hint = [&](const std::exception& e) {
      std::ostringstream msg;
      msg << path << ": " << e.what() << " (the tessellation of the solid, deflection "
          << m.deflection << " mm: the B-rep may be faulty there, or another --deflection "
          << "may mesh it cleanly)";
      return msg.str();
    };
    try {
      detail::validate_part_3d(p);
    } catch (const BadInputError& e) {
      throw BadInputError(hint(e));
    } catch (const UnsupportedError& e) {
      throw UnsupportedError(hint(e));
    }
  }
  // Parts that overlap in the file are an input error, decided on the exact B-rep before any
  // configuration space is built: a common volume above that of a cube whose side is the
  // contact tolerance is more than tessellation noise (docs/step.md).
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<occt::CadOverlap> overlaps =
      plugin.find_overlaps(path, m, std::pow(a.tolerance, 3));
  src.seconds_overlaps =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!overlaps.empty()) {
    std::ostringstream msg;
    msg << path << ": parts overlap in the file (B-rep common volume above "
        << std::pow(a.tolerance, 3) << " mm^3): ";
    for (std::size_t k = 0; k < overlaps.size() && k < 10; ++k) {
      msg << (k > 0 ? ", " : "") << quote(overlaps[k].a) << " and " << quote(overlaps[k].b)
          << " by " << overlaps[k].volume_mm3 << " mm^3";
    }
    if (overlaps.size() > 10) msg << " and " << overlaps.size() - 10 << " more pairs";
    throw BadInputError(msg.str());
  }
  a.cad = std::move(src);
  return a;
}

// Chords of two tessellated surfaces that touch in the model cut up to the deflection into each
// other (a vertex on the true surface against the other's chord); twice it leaves room for
// BRepMesh's deflection being a target rather than a bound, plus the grid snap, which moves a
// vertex by at most sqrt(3)/2 * 2^-g (grid_bits) in each of the two parts.
double cad_contact_tolerance(double deflection) {
  return 2.0 * deflection + std::ldexp(2.0, -grid_bits(deflection));
}

std::vector<CadPairOverlap> cad_overlap_volumes(const Assembly& assembly,
                                                double volume_threshold_mm3) {
  if (!assembly.cad) return {};
  const occt::Plugin& plugin = plugin_or_throw("the overlap volumes of a CAD file");
  const CadSource& src = *assembly.cad;
  std::vector<occt::CadOverlap> found;
  if (src.model) {
    const auto* held = static_cast<const Held*>(src.model.get());
    found = plugin.find_overlaps(src.path, held->model, volume_threshold_mm3);
  } else {
    occt::CadReadOptions o;
    o.deflection = src.deflection;
    o.rigid_subassemblies = src.rigid_subassemblies;
    found = plugin.find_overlaps(src.path, plugin.read_cad_file(src.path, o), volume_threshold_mm3);
  }
  std::vector<CadPairOverlap> out;
  for (const occt::CadOverlap& f : found) {
    const int a = find_part(assembly, f.a), b = find_part(assembly, f.b);
    if (a >= 0 && b >= 0) out.push_back({a, b, f.volume_mm3});
  }
  return out;
}

std::vector<Vec3> plan_offsets(const QueryResult& result, int part_count) {
  std::vector<Vec3> out(static_cast<std::size_t>(part_count));
  auto add = [&](const Plan& plan) {
    for (const PlanStep& step : plan.steps) {
      for (const Move& m : step.moves) {
        if (m.part < 0 || m.part >= part_count || m.translation.size() != 3) {
          throw InternalError("plan_offsets: a move outside the 3D assembly");
        }
        Vec3& v = out[static_cast<std::size_t>(m.part)];
        v.x += m.translation[0];
        v.y += m.translation[1];
        v.z += m.translation[2];
      }
    }
  };
  if (result.disassembly) {
    std::vector<const DisassemblyNode*> stack{&*result.disassembly};
    while (!stack.empty()) {
      const DisassemblyNode* n = stack.back();
      stack.pop_back();
      add(n->plan);
      for (const DisassemblyNode& c : n->children) stack.push_back(&c);
    }
  } else {
    add(result.plan);
  }
  return out;
}

void write_exploded_cad(const Assembly& assembly, const std::vector<Vec3>& offsets,
                        const std::string& out_path) {
  if (!assembly.cad) {
    throw UnsupportedError("an exploded STEP file needs an assembly read from a STEP or BREP file");
  }
  if (offsets.size() != assembly.parts.size()) {
    throw InternalError("write_exploded_cad: one offset per part expected");
  }
  const occt::Plugin& plugin = plugin_or_throw("exploded STEP output");
  const CadSource& src = *assembly.cad;
  occt::CadReadOptions o;
  o.deflection = src.deflection;
  o.rigid_subassemblies = src.rigid_subassemblies;
  std::vector<std::pair<std::string, Vec3>> by_name;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    by_name.emplace_back(assembly.parts[i].name, offsets[i]);
  }
  plugin.write_exploded_step(src.path, o, by_name, out_path);
}

}  // namespace tsep
