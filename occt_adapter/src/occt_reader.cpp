// Reading STEP (through XCAF: names, the assembly tree, placements, units) and OCCT BREP files
// into named parts, then tessellating them (read_cad_file).
//
// A STEP assembly is a tree of products whose instances (components) refer to prototypes; one
// prototype placed several times is one XCAF label used by several components. The tree is
// expanded here: every path from a root to a leaf is one node with its own world placement, so
// each placed instance becomes its own part.
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <Interface_InterfaceModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_Printer.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPConstruct_Tool.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <StepRepr_NextAssemblyUsageOccurrence.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TCollection_AsciiString.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDF_Tool.hxx>
#include <TDataStd_Name.hxx>
#include <TopAbs_ShapeEnum.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <UnitsMethods_LengthUnit.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <XSControl_WorkSession.hxx>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "occt_internal.hpp"
#include "tsep/error.hpp"
#include "tsep/occt_adapter.hpp"

namespace tsep::occt {
namespace detail {

namespace {

// Deeper trees than this are taken for a reference cycle in a malformed file.
constexpr int kMaxTreeDepth = 64;

std::optional<CadFormat> format_of_content(std::string_view bytes) {
  if (bytes.substr(0, 3) == "\xEF\xBB\xBF") bytes.remove_prefix(3);  // UTF-8 byte order mark
  while (!bytes.empty() && std::isspace(static_cast<unsigned char>(bytes.front()))) {
    bytes.remove_prefix(1);
  }
  if (bytes.substr(0, 12) == "ISO-10303-21") return CadFormat::kStep;
  // BRepTools::Write starts with the topology header; DRAW's "save" puts its type line first.
  if (bytes.substr(0, 19) == "DBRep_DrawableShape" || bytes.substr(0, 16) == "CASCADE Topology") {
    return CadFormat::kBrep;
  }
  return std::nullopt;
}

std::string label_name(const TDF_Label& label) {
  Handle(TDataStd_Name) name;
  if (label.IsNull() || !label.FindAttribute(TDataStd_Name::GetID(), name)) return {};
  // The ExtendedString -> AsciiString conversion without a replacement character is UTF-8.
  return TCollection_AsciiString(name->Get()).ToCString();
}

// Component label entry -> the instance name its NEXT_ASSEMBLY_USAGE_OCCURRENCE gives.
using InstanceNames = std::map<std::string, std::string>;

std::string entry_of(const TDF_Label& label) {
  TCollection_AsciiString entry;
  TDF_Tool::Entry(label, entry);
  return entry.ToCString();
}

// A NAUO id that only numbers the occurrence ("5" from OCCT's writer, "NAUO12" from others).
bool is_counter_id(const std::string& id) {
  std::string_view digits = id;
  if (digits.rfind("NAUO", 0) == 0) digits.remove_prefix(4);
  return !digits.empty() && std::all_of(digits.begin(), digits.end(),
                                        [](unsigned char c) { return std::isdigit(c) != 0; });
}

// The NAUO's name; when that is empty, its id, unless the id is a mere counter. Some exporters
// put the instance name in the id only (AS1: id 'NUT::1', name ''), OCCT's writer leaves the
// name empty when it equals the product's and numbers the id.
std::string nauo_instance_name(const Handle(StepRepr_NextAssemblyUsageOccurrence) & nauo) {
  if (!nauo->Name().IsNull() && nauo->Name()->Length() > 0) return nauo->Name()->ToCString();
  if (nauo->Id().IsNull()) return {};
  const std::string id = nauo->Id()->ToCString();
  return is_counter_id(id) ? std::string() : id;
}

// The instance name of the naming rule: from the NAUO (above) or, for instances the STEP
// model does not map back, the label's name, where OCCT's writer puts the label entry
// ("=>[0:1:1:2]") for an unnamed instance. Failing those, the product's name.
std::string instance_name(const TDF_Label& label, const TDF_Label& prototype, bool is_root,
                          const InstanceNames& nauo_names) {
  std::string name;
  if (!is_root) {
    const auto found = nauo_names.find(entry_of(label));
    name = found != nauo_names.end() ? found->second : label_name(label);
  }
  if (name.empty() || name.rfind("=>[", 0) == 0) name = label_name(prototype);
  if (name.empty()) name = "unnamed";
  return name;
}

// STEP unit names as STEPControl_Reader::FileUnits gives them ("millimetre", "INCH", ...) to
// the short forms of CadModel::file_units; unknown names are passed on in lower case.
std::string short_unit_name(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::map<std::string, std::string> kShort = {
      {"millimetre", "mm"}, {"millimeter", "mm"}, {"mm", "mm"},         {"metre", "m"},
      {"meter", "m"},       {"m", "m"},           {"centimetre", "cm"}, {"centimeter", "cm"},
      {"inch", "inch"},     {"in", "inch"},       {"foot", "ft"},       {"feet", "ft"},
      {"micrometre", "um"}, {"micrometer", "um"}, {"micron", "um"},     {"kilometre", "km"},
      {"kilometer", "km"},  {"mile", "mile"}};
  const auto it = kShort.find(name);
  return it == kShort.end() ? name : it->second;
}

int count_sub_shapes(const TopoDS_Shape& shape, TopAbs_ShapeEnum type) {
  int n = 0;
  if (shape.IsNull()) return 0;
  for (TopExp_Explorer it(shape, type); it.More(); it.Next()) ++n;
  return n;
}

TopoDS_Shape placed(const TopoDS_Shape& shape, const TopLoc_Location& world,
                    const std::string& part_path) {
  try {
    return shape.Moved(world);
  } catch (const Standard_Failure&) {
    // TopoDS refuses locations that scale or mirror; a mirrored instance would also be inside out.
    throw BadInputError("part " + part_path + ": its placement scales or mirrors the shape");
  }
}

// Appends the nodes for `labels` (components of `parent`, or the roots when parent < 0) and
// their subtrees. Siblings with equal instance names get "#1", "#2", ... in their path segment.
void add_nodes(const TDF_LabelSequence& labels, int parent, int depth,
               const InstanceNames& nauo_names, CadTree& tree) {
  if (depth > kMaxTreeDepth) throw BadInputError("STEP assembly tree too deep (reference cycle?)");
  std::vector<int> created;
  std::map<std::string, int> name_count;
  for (int i = 1; i <= labels.Length(); ++i) {
    TreeNode node;
    node.label = labels.Value(i);
    node.prototype = node.label;
    if (XCAFDoc_ShapeTool::IsReference(node.label)) {
      XCAFDoc_ShapeTool::GetReferredShape(node.label, node.prototype);
    }
    node.raw_name = instance_name(node.label, node.prototype, parent < 0, nauo_names);
    node.parent = parent;
    node.local = parent < 0 ? TopLoc_Location() : XCAFDoc_ShapeTool::GetLocation(node.label);
    node.world = parent < 0 ? node.local : tree.nodes[parent].world * node.local;
    node.assembly = XCAFDoc_ShapeTool::IsAssembly(node.prototype);
    if (!node.assembly) node.shape = XCAFDoc_ShapeTool::GetShape(node.prototype);
    ++name_count[node.raw_name];
    created.push_back(static_cast<int>(tree.nodes.size()));
    tree.nodes.push_back(std::move(node));
  }
  std::map<std::string, int> seen;
  for (int index : created) {
    TreeNode& node = tree.nodes[index];
    std::string segment = node.raw_name;
    if (name_count[node.raw_name] > 1) segment += "#" + std::to_string(++seen[node.raw_name]);
    node.path = parent < 0 ? segment : tree.nodes[parent].path + "/" + segment;
    if (parent < 0) {
      tree.roots.push_back(index);
    } else {
      tree.nodes[parent].children.push_back(index);
    }
  }
  for (int index : created) {
    if (!tree.nodes[index].assembly) continue;
    TDF_LabelSequence components;
    XCAFDoc_ShapeTool::GetComponents(tree.nodes[index].prototype, components);
    add_nodes(components, index, depth + 1, nauo_names, tree);
  }
}

// The solids below `index`, world-located (for a rigid sub-assembly).
void collect_solids(const CadTree& tree, int index, std::vector<TopoDS_Shape>& out) {
  const TreeNode& node = tree.nodes[index];
  if (node.assembly) {
    for (int child : node.children) collect_solids(tree, child, out);
    return;
  }
  for (const TopoDS_Shape& solid : solids_of(node.shape)) {
    out.push_back(placed(solid, node.world, node.path));
  }
}

struct NamedPart {
  PartSource part;
  std::string base;  // the name the part gets when no other part has it
};

void collect_parts(const CadTree& tree, int index, bool rigid, std::vector<NamedPart>& out) {
  const TreeNode& node = tree.nodes[index];
  if (node.assembly && rigid && node.top_level) {
    NamedPart p;
    p.part.node = index;
    p.part.path = node.path;
    p.base = node.raw_name;
    collect_solids(tree, index, p.part.solids);
    if (!p.part.solids.empty()) out.push_back(std::move(p));
    return;
  }
  if (node.assembly) {
    for (int child : node.children) collect_parts(tree, child, rigid, out);
    return;
  }
  const std::vector<TopoDS_Shape> solids = solids_of(node.shape);
  if (solids.empty()) {
    // An empty product (no geometry) has nothing to move; a surface model has no interior.
    const int faces = count_sub_shapes(node.shape, TopAbs_FACE);
    if (faces == 0) return;
    throw BadInputError("part " + node.path + ": no solid, only " + std::to_string(faces) +
                        " faces (a surface or shell model has no interior)");
  }
  for (size_t k = 0; k < solids.size(); ++k) {
    NamedPart p;
    const std::string suffix = solids.size() > 1 ? "#" + std::to_string(k + 1) : std::string();
    p.part.node = index;
    p.part.solid_index = static_cast<int>(k);
    p.part.path = node.path + suffix;
    p.base = node.raw_name + suffix;
    p.part.solids.push_back(placed(solids[k], node.world, p.part.path));
    out.push_back(std::move(p));
  }
}

// name = base when unique, else the path; a (pathological) clash left after that gets "#n".
std::vector<PartSource> assign_names(std::vector<NamedPart> named) {
  std::map<std::string, int> base_count;
  for (const NamedPart& p : named) ++base_count[p.base];
  std::vector<PartSource> parts;
  std::map<std::string, int> used;
  for (NamedPart& p : named) {
    std::string name = base_count[p.base] == 1 ? p.base : p.part.path;
    if (used.count(name) != 0) {
      int n = used[name];
      while (used.count(name + "#" + std::to_string(++n)) != 0) {
      }
      used[name] = n;
      name += "#" + std::to_string(n);
    }
    used.emplace(name, 1);
    p.part.name = std::move(name);
    parts.push_back(std::move(p.part));
  }
  return parts;
}

// BRepTools::Read reports format errors on std::cout, which belongs to the CLI's --json
// document: they are kept while it runs, for the error message.
class CaptureCout {
 public:
  CaptureCout() : saved_(std::cout.rdbuf(text_.rdbuf())) {}
  ~CaptureCout() { std::cout.rdbuf(saved_); }
  CaptureCout(const CaptureCout&) = delete;
  CaptureCout& operator=(const CaptureCout&) = delete;
  std::string text() const { return text_.str(); }

 private:
  std::ostringstream text_;
  std::streambuf* saved_;
};

// What OpenCASCADE said, as the tail of an error message: " (its words)" on one line, or "".
std::string occt_words(std::string text) {
  // The STEP parser's frame: colours, "**** ERR StepFile : ", trailing stars.
  std::string clean;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\x1b') {
      while (i < text.size() && text[i] != 'm') ++i;
      continue;
    }
    clean += text[i] == '\n' || text[i] == '\r' ? ' ' : text[i];
  }
  for (const char* frame : {"**** ERR StepFile : ", "****"}) {
    for (std::size_t at; (at = clean.find(frame)) != std::string::npos;) {
      clean.erase(at, std::string(frame).size());
    }
  }
  const std::size_t a = clean.find_first_not_of(' ');
  if (a == std::string::npos) return "";
  clean = clean.substr(a, clean.find_last_not_of(' ') - a + 1);
  for (std::size_t at; (at = clean.find("  ")) != std::string::npos;) clean.erase(at, 1);
  if (clean.size() > 200) clean = clean.substr(0, 200) + "...";
  return " (OpenCASCADE: " + clean + ")";
}

// Collects OpenCASCADE's failure messages of the current read (quiet_occt_messages installs it)
// instead of printing them: they become part of tsep's one-line error.
class CollectingPrinter final : public Message_Printer {
 public:
  CollectingPrinter() { SetTraceLevel(Message_Fail); }
  static std::string& text() {
    static thread_local std::string t;
    return t;
  }

 protected:
  void send(const TCollection_AsciiString& message, const Message_Gravity gravity) const override {
    if (gravity < Message_Fail) return;
    std::string& t = text();
    if (!t.empty()) t += "; ";
    t += message.ToCString();
  }
};

void load_step(const std::string& path, bool rigid, CadTree& tree) {
  Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
  app->NewDocument("MDTV-XCAF", tree.doc);
  // Both the document's unit and the session unit: the XCAF reader scales the file's
  // coordinates to them, so everything below is in mm whatever the file declares.
  XCAFDoc_DocumentTool::SetLengthUnit(tree.doc, 1.0, UnitsMethods_LengthUnit_Millimeter);
  STEPCAFControl_Reader reader;
  Interface_Static::SetCVal("xstep.cascade.unit", "MM");
  reader.SetNameMode(true);
  reader.SetColorMode(false);
  reader.SetLayerMode(false);
  reader.SetPropsMode(false);
  reader.SetSHUOMode(false);
  reader.SetGDTMode(false);
  reader.SetMatMode(false);
  reader.SetViewMode(false);
  CollectingPrinter::text().clear();
  if (reader.ReadFile(path.c_str()) != IFSelect_RetDone) {
    throw BadInputError(path + ": malformed STEP file (the STEP parser rejected it)" +
                        occt_words(CollectingPrinter::text()));
  }
  TColStd_SequenceOfAsciiString lengths, angles, solid_angles;
  reader.ChangeReader().FileUnits(lengths, angles, solid_angles);
  tree.file_units = lengths.IsEmpty() ? "mm" : short_unit_name(lengths.First().ToCString());
  if (!reader.Transfer(tree.doc)) {
    throw BadInputError(path + ": the STEP file holds no shape that can be transferred");
  }
  Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(tree.doc->Main());
  InstanceNames nauo_names;
  const Handle(XSControl_WorkSession) session = reader.ChangeReader().WS();
  const Handle(Interface_InterfaceModel) step_model = session->Model();
  const STEPConstruct_Tool tool(session);
  for (int i = 1; i <= step_model->NbEntities(); ++i) {
    const auto nauo = Handle(StepRepr_NextAssemblyUsageOccurrence)::DownCast(step_model->Value(i));
    if (nauo.IsNull()) continue;
    const TDF_Label component =
        STEPCAFControl_Reader::FindInstance(nauo, shapes, tool, reader.GetShapeLabelMap());
    if (component.IsNull()) continue;
    nauo_names[entry_of(component)] = nauo_instance_name(nauo);
  }
  TDF_LabelSequence free_shapes;
  shapes->GetFreeShapes(free_shapes);
  add_nodes(free_shapes, -1, 0, nauo_names, tree);
  // Top level: one root assembly stands for the whole file, so its components are the
  // sub-assemblies a user sees; otherwise each root is one.
  if (tree.roots.size() == 1 && tree.nodes[tree.roots[0]].assembly) {
    for (int child : tree.nodes[tree.roots[0]].children) tree.nodes[child].top_level = true;
  } else {
    for (int root : tree.roots) tree.nodes[root].top_level = true;
  }
  std::vector<NamedPart> named;
  for (int root : tree.roots) collect_parts(tree, root, rigid, named);
  tree.parts = assign_names(std::move(named));
}

void load_brep(const std::string& path, CadTree& tree) {
  TopoDS_Shape shape;
  BRep_Builder builder;
  bool ok = false;
  std::string said;
  {
    const CaptureCout capture;
    ok = BRepTools::Read(shape, path.c_str(), builder);
    said = capture.text();
  }
  if (!ok || shape.IsNull()) {
    throw BadInputError(path + ": malformed BREP file" + occt_words(said));
  }
  tree.file_units = "mm";
  int k = 0;
  for (const TopoDS_Shape& solid : solids_of(shape)) {
    PartSource part;
    part.name = part.path = "solid" + std::to_string(++k);
    part.solids.push_back(solid);
    tree.parts.push_back(std::move(part));
  }
  if (tree.parts.empty()) {
    const int faces = count_sub_shapes(shape, TopAbs_FACE);
    throw BadInputError(path + ": no solid" +
                        (faces > 0 ? ", only " + std::to_string(faces) + " faces" : std::string()));
  }
}

}  // namespace

std::vector<TopoDS_Shape> solids_of(const TopoDS_Shape& shape) {
  std::vector<TopoDS_Shape> solids;
  if (shape.IsNull()) return solids;
  for (TopExp_Explorer it(shape, TopAbs_SOLID); it.More(); it.Next()) {
    if (TopExp_Explorer(it.Current(), TopAbs_FACE).More()) solids.push_back(it.Current());
  }
  return solids;
}

std::mutex& occt_mutex() {
  static std::mutex mutex;
  return mutex;
}

void quiet_occt_messages() {
  static std::once_flag once;
  std::call_once(once, [] {
    const Handle(Message_Messenger)& messenger = Message::DefaultMessenger();
    messenger->ChangePrinters().Clear();
    messenger->AddPrinter(new CollectingPrinter());
  });
}

CadFormat detect_cad_format(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw IoError(path + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw IoError(path + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open the file");
  std::string head(512, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  if (in.bad()) throw IoError(path + ": cannot read the file");
  head.resize(static_cast<size_t>(in.gcount()));
  const std::optional<CadFormat> format = format_of_content(head);
  if (!format) throw BadInputError(path + ": neither a STEP (ISO-10303-21) nor a BREP file");
  return *format;
}

TopoDS_Shape part_shape(const PartSource& part) {
  if (part.solids.size() == 1) return part.solids.front();
  TopoDS_Compound compound;
  BRep_Builder builder;
  builder.MakeCompound(compound);
  for (const TopoDS_Shape& s : part.solids) builder.Add(compound, s);
  return compound;
}

CadTree::~CadTree() {
  if (!doc.IsNull()) XCAFApp_Application::GetApplication()->Close(doc);
}

void load_cad_tree(const std::string& path, bool rigid_subassemblies, CadTree& tree) {
  tree.format = detect_cad_format(path);
  quiet_occt_messages();
  try {
    if (tree.format == CadFormat::kStep) {
      load_step(path, rigid_subassemblies, tree);
    } else {
      load_brep(path, tree);
    }
  } catch (const Standard_Failure& e) {
    throw BadInputError(path + ": OpenCASCADE failed to read it: " + e.GetMessageString());
  }
}

}  // namespace detail

bool is_cad_file_content(const std::string& first_bytes) {
  return detail::format_of_content(first_bytes).has_value();
}

CadModel read_cad_file(const std::string& path, const CadReadOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::lock_guard<std::mutex> lock(detail::occt_mutex());
  detail::CadTree tree;
  detail::load_cad_tree(path, options.rigid_subassemblies, tree);
  const auto read_done = Clock::now();

  CadModel model;
  model.format = tree.format == detail::CadFormat::kStep ? "step" : "brep";
  model.file_units = tree.file_units;
  model.options = options;
  try {
    model.deflection = detail::choose_deflection(tree.parts, options.deflection);
    detail::mesh_parts(tree.parts, model.deflection, options.angular_deflection);
    auto shapes = std::make_shared<CadShapes>();
    for (const detail::PartSource& part : tree.parts) {
      CadSolid solid;
      solid.name = part.name;
      solid.path = part.path;
      // A rigid sub-assembly keeps one closed component per solid: welding across solids
      // would glue touching parts into a non-manifold surface.
      for (const TopoDS_Shape& s : part.solids) {
        std::vector<int> faces;
        const Mesh3 mesh = detail::solid_to_mesh(s, part.name, &faces);
        const int offset = static_cast<int>(solid.mesh.vertices.size());
        solid.mesh.vertices.insert(solid.mesh.vertices.end(), mesh.vertices.begin(),
                                   mesh.vertices.end());
        for (const auto& t : mesh.triangles) {
          solid.mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
        }
        // Faces counted over the part: a later solid's after the earlier ones'.
        for (const int f : faces) solid.triangle_faces.push_back(f + solid.faces);
        solid.faces += detail::count_faces(s);
      }
      model.solids.push_back(std::move(solid));
      shapes->shapes.push_back(detail::part_shape(part));
    }
    model.shapes = std::move(shapes);
  } catch (const Standard_Failure& e) {
    throw BadInputError(path + ": OpenCASCADE failed to tessellate it: " + e.GetMessageString());
  }
  const auto end = Clock::now();
  model.seconds_read = std::chrono::duration<double>(read_done - start).count();
  model.seconds_tessellate = std::chrono::duration<double>(end - read_done).count();
  return model;
}

}  // namespace tsep::occt
