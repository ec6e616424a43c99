// Exploded STEP output: the assembly with named parts translated, written as AP214 in mm.
//
// The XCAF tree of the input is copied into a new document node by node. A prototype placed
// several times is one label shared by all its instances, so moving one instance cannot touch
// that label: every subtree that contains a moved part gets its own copies, while untouched
// prototypes stay shared. A translation given in the world frame becomes, in the frame of the
// node it is applied in, the conjugate P^-1 T P (P: the frame's world placement), which is again
// a translation.
#include <BRep_Builder.hxx>
#include <Interface_Static.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <STEPControl_StepModelType.hxx>
#include <Standard_Failure.hxx>
#include <TCollection_AsciiString.hxx>
#include <TCollection_ExtendedString.hxx>
#include <TDF_Tool.hxx>
#include <TDataStd_Name.hxx>
#include <TopoDS_Compound.hxx>
#include <UnitsMethods_LengthUnit.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "occt_internal.hpp"
#include "tsep/error.hpp"
#include "tsep/occt_adapter.hpp"

namespace tsep::occt {

namespace {

using detail::CadTree;
using detail::TreeNode;

// Closes the output document however the function leaves.
struct DocumentGuard {
  Handle(TDocStd_Document) doc;
  ~DocumentGuard() {
    if (!doc.IsNull()) XCAFApp_Application::GetApplication()->Close(doc);
  }
};

std::string raw_label_name(const TDF_Label& label) {
  Handle(TDataStd_Name) name;
  if (label.IsNull() || !label.FindAttribute(TDataStd_Name::GetID(), name)) return {};
  return TCollection_AsciiString(name->Get()).ToCString();
}

void set_name(const TDF_Label& label, const std::string& name) {
  // Names are UTF-8 (see the reader); the ExtendedString constructor with isMultiByte decodes it.
  if (!name.empty()) TDataStd_Name::Set(label, TCollection_ExtendedString(name.c_str(), true));
}

std::string entry_of(const TDF_Label& label) {
  TCollection_AsciiString entry;
  TDF_Tool::Entry(label, entry);
  return entry.ToCString();
}

gp_Trsf translation(const gp_Vec& v) {
  gp_Trsf t;
  t.SetTranslation(v);
  return t;
}

// The world translation v seen in a frame placed at `frame` in the world: frame^-1 T(v) frame.
gp_Trsf in_frame(const TopLoc_Location& frame, const gp_Vec& v) {
  const gp_Trsf p = frame.Transformation();
  return p.Inverted() * translation(v) * p;
}

class TreeCopier {
 public:
  TreeCopier(const CadTree& tree, const Handle(XCAFDoc_ShapeTool) & out)
      : tree_(tree),
        out_(out),
        node_offset_(tree.nodes.size()),
        solid_offsets_(tree.nodes.size()),
        moves_(tree.nodes.size(), false) {}

  // A rigid sub-assembly moves as a whole node; other parts are single solids of a leaf.
  void set_offset(const detail::PartSource& part, const gp_Vec& v) {
    const auto node = static_cast<size_t>(part.node);
    if (part.solid_index < 0) {
      node_offset_[node] = v;
    } else {
      auto& offsets = solid_offsets_[node];
      if (offsets.size() <= static_cast<size_t>(part.solid_index)) {
        offsets.resize(static_cast<size_t>(part.solid_index) + 1);
      }
      offsets[static_cast<size_t>(part.solid_index)] = v;
    }
  }

  void copy_roots() {
    for (int root : tree_.roots) mark_moves(root);
    for (int root : tree_.roots) {
      const auto& offset = node_offset_[static_cast<size_t>(root)];
      // A root's frame is the world: its own offset applies to its content directly.
      (void)copy(root, offset ? translation(*offset) : gp_Trsf());
    }
    out_->UpdateAssemblies();
  }

 private:
  bool mark_moves(int index) {
    const TreeNode& node = tree_.nodes[static_cast<size_t>(index)];
    bool moves = node_offset_[static_cast<size_t>(index)].has_value();
    for (const auto& v : solid_offsets_[static_cast<size_t>(index)]) moves = moves || v.has_value();
    for (int child : node.children) moves = mark_moves(child) || moves;
    moves_[static_cast<size_t>(index)] = moves;
    return moves;
  }

  // The copy of the node's prototype, with `extra` applied to its content (in its own frame).
  TDF_Label copy(int index, const gp_Trsf& extra) {
    const TreeNode& node = tree_.nodes[static_cast<size_t>(index)];
    const bool plain = !moves_[static_cast<size_t>(index)] && extra.Form() == gp_Identity;
    const std::string key = entry_of(node.prototype);
    if (plain) {
      const auto found = plain_copies_.find(key);
      if (found != plain_copies_.end()) return found->second;
    }
    TDF_Label label;
    if (node.assembly) {
      label = out_->NewShape();
      for (int child : node.children) {
        const TreeNode& c = tree_.nodes[static_cast<size_t>(child)];
        gp_Trsf placement = c.local.Transformation();
        if (const auto& offset = node_offset_[static_cast<size_t>(child)]) {
          placement = in_frame(node.world, *offset) * placement;
        }
        placement = extra * placement;
        const TDF_Label prototype = copy(child, gp_Trsf());
        const TDF_Label component =
            out_->AddComponent(label, prototype, TopLoc_Location(placement));
        // The instance name as the reader decided it: the writer leaves a NAUO name that equals
        // the product name empty, which reads back as the same name.
        set_name(component, c.raw_name);
      }
    } else {
      label = out_->AddShape(moved_leaf(index, extra), Standard_False, Standard_False);
    }
    set_name(label, raw_label_name(node.prototype));
    if (plain) plain_copies_.emplace(key, label);
    return label;
  }

  TopoDS_Shape moved_leaf(int index, const gp_Trsf& extra) const {
    const TreeNode& node = tree_.nodes[static_cast<size_t>(index)];
    const auto& offsets = solid_offsets_[static_cast<size_t>(index)];
    bool any = extra.Form() != gp_Identity;
    for (const auto& v : offsets) any = any || v.has_value();
    // XCAF would turn a located shape into a reference to an unlocated prototype, which cannot
    // be a component's prototype: such a shape is rebuilt as an unlocated compound too.
    if (!any && node.shape.Location().IsIdentity()) return node.shape;
    // Only the solids are kept: they are the parts (occt_reader.cpp ignores the rest too).
    TopoDS_Compound compound;
    BRep_Builder builder;
    builder.MakeCompound(compound);
    const std::vector<TopoDS_Shape> solids = detail::solids_of(node.shape);
    for (size_t k = 0; k < solids.size(); ++k) {
      gp_Trsf t = extra;
      if (k < offsets.size() && offsets[k]) t = extra * in_frame(node.world, *offsets[k]);
      builder.Add(compound, solids[k].Moved(TopLoc_Location(t)));
    }
    return compound;
  }

  const CadTree& tree_;
  Handle(XCAFDoc_ShapeTool) out_;
  std::vector<std::optional<gp_Vec>> node_offset_;
  std::vector<std::vector<std::optional<gp_Vec>>> solid_offsets_;
  std::vector<bool> moves_;
  std::map<std::string, TDF_Label> plain_copies_;  // by entry of the input prototype
};

// BREP input has no tree: one root assembly named after the file, one component per solid.
void copy_brep_parts(const CadTree& tree, const std::string& in_path,
                     const std::map<std::string, gp_Vec>& offsets,
                     const Handle(XCAFDoc_ShapeTool) & out) {
  const TDF_Label root = out->NewShape();
  set_name(root, std::filesystem::path(in_path).stem().string());
  for (const detail::PartSource& part : tree.parts) {
    const TopoDS_Shape& solid = part.solids.front();
    gp_Trsf placement = solid.Location().Transformation();
    const auto found = offsets.find(part.name);
    if (found != offsets.end()) placement = translation(found->second) * placement;
    const TDF_Label prototype =
        out->AddShape(solid.Located(TopLoc_Location()), Standard_False, Standard_False);
    set_name(prototype, part.name);
    set_name(out->AddComponent(root, prototype, TopLoc_Location(placement)), part.name);
  }
  out->UpdateAssemblies();
}

}  // namespace

void write_exploded_step(const std::string& in_path, const CadReadOptions& options,
                         const std::vector<std::pair<std::string, Vec3>>& offsets_by_solid_name,
                         const std::string& out_path) {
  std::lock_guard<std::mutex> lock(detail::occt_mutex());
  CadTree tree;
  detail::load_cad_tree(in_path, options.rigid_subassemblies, tree);

  std::map<std::string, size_t> part_by_name;
  for (size_t i = 0; i < tree.parts.size(); ++i) part_by_name.emplace(tree.parts[i].name, i);
  std::map<std::string, gp_Vec> offsets;
  for (const auto& [name, v] : offsets_by_solid_name) {
    if (part_by_name.count(name) == 0) {
      throw BadInputError(in_path + ": no part named '" + name + "' to move");
    }
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
      throw BadInputError("offset of part '" + name + "' is not finite");
    }
    if (!offsets.emplace(name, gp_Vec(v.x, v.y, v.z)).second) {
      throw BadInputError("part '" + name + "' is given two offsets");
    }
  }

  try {
    DocumentGuard output;
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", output.doc);
    XCAFDoc_DocumentTool::SetLengthUnit(output.doc, 1.0, UnitsMethods_LengthUnit_Millimeter);
    const Handle(XCAFDoc_ShapeTool) out = XCAFDoc_DocumentTool::ShapeTool(output.doc->Main());
    if (tree.format == detail::CadFormat::kStep) {
      TreeCopier copier(tree, out);
      for (const auto& [name, v] : offsets) copier.set_offset(tree.parts[part_by_name[name]], v);
      copier.copy_roots();
    } else {
      copy_brep_parts(tree, in_path, offsets, out);
    }

    STEPCAFControl_Writer writer;
    // The writer does not scale coordinates in this OCCT (7.6): it labels them with
    // write.step.unit. The document is in mm, so the label must say mm.
    Interface_Static::SetCVal("write.step.unit", "MM");
    Interface_Static::SetCVal("write.step.schema", "AP214IS");
    writer.SetNameMode(true);
    writer.SetColorMode(false);
    writer.SetLayerMode(false);
    writer.SetPropsMode(false);
    if (!writer.Transfer(output.doc, STEPControl_AsIs)) {
      throw BadInputError(in_path + ": the exploded assembly could not be translated to STEP");
    }
    if (writer.Write(out_path.c_str()) != IFSelect_RetDone) {
      throw IoError(out_path + ": cannot write the STEP file");
    }
  } catch (const Standard_Failure& e) {
    throw BadInputError(
        in_path + ": OpenCASCADE failed to write the exploded assembly: " + e.GetMessageString());
  }
}

}  // namespace tsep::occt
