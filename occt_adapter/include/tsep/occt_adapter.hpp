// The OpenCASCADE adapter (libtsep_occt): STEP and OCCT BREP files to named, closed triangle
// meshes in mm, overlap detection on the exact B-rep, and exploded STEP output.
//
// Plain data only: no OCCT type appears here, so the core can include this header and load the
// library at run time (dlopen + tsep_occt_plugin_v1) without OCCT on its include path. Errors are
// the core's exceptions (tsep/error.hpp): IoError (missing or unreadable file, or an output
// that cannot be written), BadInputError (not STEP/BREP, malformed, a part without a solid, a
// mesh that does not close, a failed Boolean). Reading and writing hold one process-wide lock,
// because OCCT's translator parameters (Interface_Static) are global. OCCT's messages go to
// stderr (failures only), never to stdout.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tsep/assembly.hpp"
#include "tsep/error.hpp"

namespace tsep::occt {

struct CadReadOptions {
  // Linear deflection of the tessellation in mm. <= 0: 0.001 * the diagonal of the model's
  // bounding box, clamped to [kMinAutoDeflection, kMaxAutoDeflection].
  double deflection = 0.0;
  double angular_deflection = 0.5;  // radians
  // Every top-level sub-assembly instance becomes one rigid part: its solids' meshes are
  // merged into one CadSolid (several closed components) named after the instance. Top level:
  // the components of the root when the file has one root assembly, else the roots themselves.
  bool rigid_subassemblies = false;
};

// The automatic deflection is 0.001 of the model's diagonal within these. The lower bound is
// ten times OpenCASCADE's Precision::Confusion (1e-7): a model a few micrometres across
// (brl-cad_test.brep) is meshed at its own scale, not at 0.001 mm, a fifth of its size.
inline constexpr double kMinAutoDeflection = 1e-6;  // mm
inline constexpr double kMaxAutoDeflection = 1.0;   // mm

// The located B-rep solids of a CadModel (OCCT shapes, opaque here): lets find_overlaps work
// without reading the file again. Owned by libtsep_occt code: do not unload the library while a
// CadModel that holds one is alive.
struct CadShapes;

// One rigid part of the file.
//
// Which solids. Every solid of a leaf shape (a product without components) is a part; solids
// without faces are skipped, other geometry beside solids (stray faces, wires) is ignored, a
// leaf with faces but no solid is BadInputError "part PATH: no solid, ...". BREP files: every
// solid of the file.
//
// Naming rule. Each node of the CAD tree has an instance name: the name of its STEP
// NEXT_ASSEMBLY_USAGE_OCCURRENCE; when that is empty, the NAUO's id unless the id only counts
// ("5", "NAUO12"); else its product's name; else "unnamed". A root (free shape) is named after
// its product. Siblings with equal instance names become "name#1", "name#2", ... in file order.
// `path` joins these from the root with "/", e.g.
// "as1/L-BRACKET-ASSEMBLY::2/NUT-BOLT-ASSEMBLY::1/BOLT". A leaf shape holding k > 1 solids
// gives k parts whose name and path end in "#1" ... "#k". `name` is the leaf's instance name
// (with that "#i" solid suffix) when no other part has the same one, else the path; a clash
// left after that (a name that looks like another part's path) gets "#2", "#3", ... BREP files
// have no tree: their solids are "solid1", "solid2", ... in the order of the file's topology
// (path = name).
struct CadSolid {
  std::string name;  // unique within the model
  std::string path;  // the full instance path, always
  // In mm, world placement applied, outward-oriented, welded: every edge lies in exactly two
  // triangles of opposite directions, volume > 0. Where a solid touches itself (voxels sharing
  // an edge, coinciding seams) the mesh does too: distinct vertices may coincide there, and a
  // vertex may join two sheets. A rigid sub-assembly has one such component per solid.
  Mesh3 mesh;
  int faces = 0;  // B-rep face count of the solid(s)
  // The B-rep face of every triangle: 1 + its index in TopExp order over the part's solids (a
  // later solid's faces after the earlier ones').
  std::vector<int> triangle_faces;
};

// Two parts whose interiors overlap by more than the threshold: volume of their B-rep common.
struct CadOverlap {
  std::string a, b;
  double volume_mm3 = 0.0;
};

struct CadModel {
  std::string format;       // "step" or "brep"
  std::string file_units;   // the STEP file's length unit ("mm", "inch", "m", ...); BREP: "mm"
  double deflection = 0.0;  // the linear deflection used, mm
  CadReadOptions options;   // the options it was read with (deflection as given)
  std::vector<CadSolid> solids;
  double seconds_read = 0.0, seconds_tessellate = 0.0;
  std::shared_ptr<const CadShapes> shapes;  // one located B-rep shape per solid; may be null
};

// Reads a STEP file (content "ISO-10303-21", any suffix) through XCAF, or an OCCT BREP file
// (content "DBRep_DrawableShape" / "CASCADE Topology"), and tessellates every solid.
CadModel read_cad_file(const std::string& path, const CadReadOptions& options);

// True when the first bytes of a file look like STEP or BREP (ASCII). Cheap, no OCCT.
bool is_cad_file_content(const std::string& first_bytes);

// Pairs (a before b in model order) whose B-rep interiors overlap by more than
// volume_threshold_mm3: the volume of BRepAlgoAPI_Common for every pair whose (slightly
// enlarged) bounding boxes meet in more than that volume. Parts that only touch give ~0.
// Uses model.shapes, or reads `path` again when it is null. About 0.1 s per pair in contact.
std::vector<CadOverlap> find_overlaps(const std::string& path, const CadModel& model,
                                      double volume_threshold_mm3);

// Writes the assembly of `in_path` (read with `options`, whose rigid_subassemblies decides what
// a name denotes) as STEP AP214 in mm, with each named part translated by its offset (mm, world
// frame). The tree, instance and product names are kept, so the output reads back with the
// same part names; instances that move get their own copy of a shared prototype. A BREP input
// becomes one assembly named after the file's stem with components "solid1", ... Unknown or
// repeated names: BadInputError. Colours and other attributes are not copied.
void write_exploded_step(const std::string& in_path, const CadReadOptions& options,
                         const std::vector<std::pair<std::string, Vec3>>& offsets_by_solid_name,
                         const std::string& out_path);

// The entry point for dynamic loading. Same toolchain on both sides: C++ types and exceptions
// cross. Fields are only appended; check abi_version.
inline constexpr int kPluginAbiVersion = 1;

struct Plugin {
  int abi_version = kPluginAbiVersion;
  const char* occt_version = nullptr;  // OCCT version the library was built with, e.g. "7.6.3"
  CadModel (*read_cad_file)(const std::string&, const CadReadOptions&) = nullptr;
  bool (*is_cad_file_content)(const std::string&) = nullptr;
  std::vector<CadOverlap> (*find_overlaps)(const std::string&, const CadModel&, double) = nullptr;
  void (*write_exploded_step)(const std::string&, const CadReadOptions&,
                              const std::vector<std::pair<std::string, Vec3>>&,
                              const std::string&) = nullptr;
};

}  // namespace tsep::occt

// The one symbol libtsep_occt.so exports: a static Plugin, valid while the library is loaded.
// Look it up with dlsym(handle, "tsep_occt_plugin_v1").
extern "C" __attribute__((visibility("default"))) const tsep::occt::Plugin* tsep_occt_plugin_v1();
