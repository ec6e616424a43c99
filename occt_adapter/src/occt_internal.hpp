// Internals of libtsep_occt shared by the reader, the tessellation, the overlap test and the
// exploded writer: the instance tree of a CAD file and the parts (future CadSolids) cut from it.
#pragma once

#include <TDF_Label.hxx>
#include <TDocStd_Document.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS_Shape.hxx>

#include <mutex>
#include <string>
#include <vector>

#include "tsep/assembly.hpp"
#include "tsep/occt_adapter.hpp"

namespace tsep::occt {

struct CadShapes {
  std::vector<TopoDS_Shape> shapes;  // per CadSolid: a solid, or a compound of the solids of a
                                     // rigid sub-assembly; located in the world, mm
};

namespace detail {

// Interface_Static (unit and schema parameters) is process-global: every read and write holds
// this lock.
std::mutex& occt_mutex();

// Sends OCCT's messages to stderr, failures only: stdout belongs to the CLI's --json document.
void quiet_occt_messages();

enum class CadFormat { kStep, kBrep };

// IoError when the file cannot be opened, BadInputError when it is neither STEP nor BREP.
CadFormat detect_cad_format(const std::string& path);

// One node of the instance tree, expanded: a prototype placed n times gives n nodes.
struct TreeNode {
  TDF_Label label;        // the component (reference) label, or the free shape's label for a root
  TDF_Label prototype;    // the shape it refers to
  std::string raw_name;   // instance name (naming rule in occt_adapter.hpp)
  std::string path;       // "/"-joined unique segments from the root
  TopLoc_Location local;  // placement in the parent (identity for a root)
  TopLoc_Location world;  // placement of the prototype's frame in the world
  int parent = -1;
  std::vector<int> children;
  bool assembly = false;
  bool top_level = false;  // a node rigid_subassemblies may merge (if it is an assembly)
  TopoDS_Shape shape;      // leaves: the prototype shape, in the prototype's frame
};

// One future CadSolid.
struct PartSource {
  std::string name, path;
  std::vector<TopoDS_Shape> solids;  // located in the world, mm
  int node = -1;         // STEP: the leaf node, or the top-level node of a rigid sub-assembly
  int solid_index = -1;  // index among the leaf's solids; -1 for a rigid sub-assembly
};

// A CAD file read into an instance tree (STEP) or a flat list of solids (BREP), with the parts
// named by the rule of occt_adapter.hpp. No tessellation yet.
struct CadTree {
  CadFormat format = CadFormat::kStep;
  std::string file_units = "mm";
  Handle(TDocStd_Document) doc;  // STEP: the XCAF document (closed by the destructor)
  std::vector<TreeNode> nodes;
  std::vector<int> roots;
  std::vector<PartSource> parts;

  CadTree() = default;
  CadTree(const CadTree&) = delete;
  CadTree& operator=(const CadTree&) = delete;
  ~CadTree();
};

// Reads `path` (the caller holds occt_mutex()). STEP geometry is converted to mm by the reader.
void load_cad_tree(const std::string& path, bool rigid_subassemblies, CadTree& tree);

// The solids of a shape in topology order. Solids without a face (they occur in real files,
// e.g. Axis_of_bearing.brep) have nothing to tessellate or move and are left out.
std::vector<TopoDS_Shape> solids_of(const TopoDS_Shape& shape);

// The part as one shape: its solid, or a compound of a rigid sub-assembly's solids.
TopoDS_Shape part_shape(const PartSource& part);

// Tessellation (occt_tessellate.cpp). The rule for deflection <= 0 is in occt_adapter.hpp.
double choose_deflection(const std::vector<PartSource>& parts, double requested);
void mesh_parts(const std::vector<PartSource>& parts, double deflection, double angular_deflection);
// The triangles of an already meshed solid, in world mm: welded, closed, outward; BadInputError
// "part NAME: ..." otherwise.
// faces (when not null) receives the B-rep face of every triangle: 1 + its index in the
// solid's TopExp_Explorer order over TopAbs_FACE.
Mesh3 solid_to_mesh(const TopoDS_Shape& solid, const std::string& part_name,
                    std::vector<int>* faces = nullptr);
int count_faces(const TopoDS_Shape& shape);

}  // namespace detail
}  // namespace tsep::occt
