// Assemblies: named rigid parts in an overlap-free initial placement (CONTRACT.md section 1).
// Plain data; the geometry modules turn it into configuration spaces.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tsep {

struct Vec2 {
  double x = 0.0, y = 0.0;
};

// A polygon with holes. Rings are closed implicitly (the last vertex connects to the first);
// after normalize_assembly the outer ring is counterclockwise and the holes clockwise.
struct Polygon2 {
  std::vector<Vec2> outer;
  std::vector<std::vector<Vec2>> holes;
};

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

struct Mesh3 {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;  // indices into vertices, outward orientation
};

struct Box3 {
  Vec3 min, max;
};

struct ConvexPiece3 {
  std::vector<Vec3> vertices;  // the piece is their convex hull
};

enum class GeometryKind { kPolygons, kBoxes, kMesh, kConvexPieces };

// One rigid part. In 2D its set is the union of `regions` (from "polygon", "polygons" or
// "boxes": a box becomes a rectangle region) and the reader sets `kind` to kPolygons. In 3D
// exactly one of mesh / boxes3 / convex_pieces is used, as `kind` says.
struct Part {
  std::string name;
  bool fixed = false;
  GeometryKind kind = GeometryKind::kPolygons;
  std::vector<Polygon2> regions;
  Mesh3 mesh;
  std::vector<Box3> boxes3;
  std::vector<ConvexPiece3> convex_pieces;
};

// Where an assembly read from a CAD file (STEP, OCCT BREP) came from, through libtsep_occt
// (docs/step.md): what the report shows, and what exploded STEP output needs to write the file
// again with the parts moved.
struct CadSource {
  std::string path;                 // the file read
  std::string format;               // "step" or "brep"
  std::string file_units;           // the length unit the file declares; geometry is in mm
  double deflection = 0.0;          // linear deflection of the tessellation used, mm
  double angular_deflection = 0.0;  // radians
  bool rigid_subassemblies = false;
  std::vector<std::string> paths;  // the instance path in the CAD tree of each part
  std::vector<int> faces;          // B-rep faces of each part
  // Per part, the B-rep face of each mesh triangle: 1 + its index in OpenCASCADE's TopExp order
  // over the part's solids (docs/step.md); empty where unknown.
  std::vector<std::vector<int>> triangle_faces;
  double seconds_read = 0.0, seconds_tessellate = 0.0, seconds_overlaps = 0.0;
  std::string occt_version;           // of the adapter library that read it
  std::shared_ptr<const void> model;  // the adapter's model (its B-rep shapes), opaque
};

// The largest magnitude of a coordinate, tolerance, clearance or overlap bound tsep accepts
// (docs/assembly-format.md): beyond any physical model in any unit (the observable universe is
// about 1e30 mm across), and small enough that every product and sum the geometry forms from
// such numbers stays within the doubles.
inline constexpr double kMaxMagnitude = 1e30;

// The tolerance model of one pair of parts (the file's "pairs", docs/overlap.md): its own
// contact tolerance (a press fit: the two may overlap by up to it), whether the overlap
// query may let the pair overlap beyond it, or a clearance the two must keep.
struct PairRule {
  int a = -1, b = -1;       // part indices, a != b
  double tolerance = -1.0;  // >= 0: this pair's contact tolerance; < 0: the assembly's
  bool overlap = true;      // false: --query overlap keeps the pair within its tolerance
  // > 0: clearance required. Part b grown by the cube [-c, c]^d (every point moved by up to c
  // along each axis) may not overlap part a, at the start and all along the plan: the parts
  // never touch, and never come closer than c along any axis. A rule with a clearance sets no
  // tolerance (it stays < 0): the pair has tolerance 0, and the overlap query keeps it apart.
  double clearance = 0.0;
};

struct Assembly {
  int dimension = 2;
  std::string units = "mm";
  double tolerance = 0.0;  // contact tolerance, in units
  std::vector<Part> parts;
  // At most one rule per pair (the last one given counts); pairs without one have the
  // tolerance of the query (QueryOptions::tolerance) or else the assembly's.
  std::vector<PairRule> pair_rules;
  std::optional<CadSource> cad;  // set when read from a CAD file
};

// Parses a tsep-assembly JSON document (format, version 1, dimension 2 or 3, units, tolerance,
// parts with unique non-empty names, optional fixed, exactly one geometry key). Throws
// BadInputError with a one-line message naming the part and the problem.
Assembly parse_assembly_json(const std::string& text);

// The same, with the paths of "mesh_file" parts relative to base_dir (parse_assembly_json: to
// the working directory). IoError when such a file cannot be read.
Assembly parse_assembly_json_in(const std::string& text, const std::string& base_dir);

// Which stored configuration a puzzle file gives (BurrTools .xmpuzzle: the problem and, within
// it, the stored solution whose assembled placement is read; both count from 0). Other formats
// have one configuration and ignore it.
struct ReadOptions {
  int problem = 0;
  int solution = 0;
  // CAD files (STEP, BREP): the linear deflection of the tessellation in mm (<= 0: derived from
  // the model size, docs/step.md), and whether every top-level sub-assembly is one rigid part.
  double deflection = 0.0;
  bool rigid_subassemblies = false;
};

// Reads and parses a file; IoError when it cannot be read. The reader is chosen by content
// (docs/puzzles.md): gzip data or XML are a BurrTools puzzle, a text starting with three integers
// a DESIA .puz voxel grid, "ISO-10303-21" a STEP file and an OCCT BREP header a BREP file (both
// read by libtsep_occt, loaded at run time: docs/step.md; UnsupportedError when it is not
// installed), an STL (binary or ASCII) or Wavefront OBJ file a 3D assembly of meshes (one part
// per named solid/object, or per closed solid of a single mesh: docs/assembly-format.md),
// otherwise a tsep-assembly JSON document. Voxel puzzles become 3D
// assemblies of unit boxes (units "unit"). BadInputError names the file and the problem;
// UnsupportedError for formats or BurrTools grids this version does not read.
Assembly read_assembly_file(const std::string& path);
Assembly read_assembly_file(const std::string& path, const ReadOptions& options);

// The kind of file read_assembly_file found (by content): only a BurrTools puzzle has more than
// one configuration to choose from with ReadOptions.
enum class FileFormat { kTsepAssembly, kBurrTools, kDesia, kStep, kBrep, kStl, kObj };

// The same, and *format (when not null) receives the format the file was read as.
Assembly read_assembly_file(const std::string& path, const ReadOptions& options,
                            FileFormat* format);

// Checks the geometry and brings it to normal form, in place: 2D rings with at least 3
// vertices, finite coordinates, no repeated consecutive vertices (removed), simple (no self
// intersection, exact predicates), non-zero area; holes strictly inside their outer ring and
// disjoint from each other; outer rings made counterclockwise, holes clockwise. Boxes with
// min < max. Throws BadInputError naming the part, and then leaves the assembly unchanged.
// (3D meshes: only sizes and indices here; closedness is checked by the 3D geometry.)
void normalize_assembly(Assembly& assembly);

// Index of the part with that name, or -1.
int find_part(const Assembly& assembly, const std::string& name);

}  // namespace tsep
