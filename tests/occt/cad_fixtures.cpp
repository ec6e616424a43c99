// Test CAD files made with OCCT itself (cad_fixtures.hpp).
#include "cad_fixtures.hpp"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <TCollection_ExtendedString.hxx>
#include <TDataStd_Name.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <UnitsMethods_LengthUnit.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pnt.hxx>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tsep::occt::testing {

gp_Trsf translation(double x, double y, double z) {
  gp_Trsf t;
  t.SetTranslation(gp_Vec(x, y, z));
  return t;
}

gp_Trsf rotation_z_then_translation(double degrees, double x, double y, double z) {
  gp_Trsf r;
  r.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), degrees * std::numbers::pi / 180.0);
  return translation(x, y, z) * r;
}

StepBuilder::StepBuilder() {
  XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc_);
  XCAFDoc_DocumentTool::SetLengthUnit(doc_, 1.0, UnitsMethods_LengthUnit_Millimeter);
}

StepBuilder::~StepBuilder() { XCAFApp_Application::GetApplication()->Close(doc_); }

TDF_Label StepBuilder::part(const std::string& product_name, const TopoDS_Shape& shape) {
  const TDF_Label label =
      XCAFDoc_DocumentTool::ShapeTool(doc_->Main())->AddShape(shape, Standard_False);
  TDataStd_Name::Set(label, TCollection_ExtendedString(product_name.c_str()));
  return label;
}

TDF_Label StepBuilder::assembly(const std::string& product_name) {
  const TDF_Label label = XCAFDoc_DocumentTool::ShapeTool(doc_->Main())->NewShape();
  TDataStd_Name::Set(label, TCollection_ExtendedString(product_name.c_str()));
  return label;
}

TDF_Label StepBuilder::place(const TDF_Label& parent, const TDF_Label& prototype,
                             const gp_Trsf& placement, const std::string& instance_name) {
  const TDF_Label component = XCAFDoc_DocumentTool::ShapeTool(doc_->Main())
                                  ->AddComponent(parent, prototype, TopLoc_Location(placement));
  TDataStd_Name::Set(component, TCollection_ExtendedString(instance_name.c_str()));
  return component;
}

void StepBuilder::write(const std::string& path, const std::string& unit) {
  XCAFDoc_DocumentTool::ShapeTool(doc_->Main())->UpdateAssemblies();
  STEPCAFControl_Writer writer;
  Interface_Static::SetCVal("write.step.schema", "AP214IS");
  Interface_Static::SetCVal("write.step.unit", unit.c_str());
  writer.SetNameMode(true);
  if (!writer.Transfer(doc_, STEPControl_AsIs) || writer.Write(path.c_str()) != IFSelect_RetDone) {
    throw std::runtime_error("cannot write " + path);
  }
  Interface_Static::SetCVal("write.step.unit", "MM");
}

TopoDS_Shape box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Shape();
}

TopoDS_Shape cylinder(double cx, double cy, double radius, double z0, double z1) {
  return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(cx, cy, z0), gp_Dir(0, 0, 1)), radius, z1 - z0)
      .Shape();
}

TopoDS_Shape cut(const TopoDS_Shape& from, const TopoDS_Shape& tool) {
  BRepAlgoAPI_Cut op(from, tool);
  if (!op.IsDone()) throw std::runtime_error("BRepAlgoAPI_Cut failed");
  return op.Shape();
}

void write_peg_in_blind_hole(const std::string& path) {
  StepBuilder b;
  const TDF_Label top = b.assembly("PegInBlindHole");
  const TDF_Label block =
      b.part("block", cut(box(0, 0, 0, 40, 40, 20), cylinder(20, 20, 5, 10, 21)));
  const TDF_Label peg = b.part("peg", cylinder(20, 20, 5, 10, 30));
  b.place(top, block, gp_Trsf(), "block");
  b.place(top, peg, gp_Trsf(), "peg");
  b.write(path);
}

void write_peg_through_plate(const std::string& path) {
  StepBuilder b;
  const TDF_Label top = b.assembly("PegThroughPlate");
  const TDF_Label plate = b.part("plate", cut(box(0, 0, 0, 40, 40, 5), cylinder(20, 20, 4, -1, 6)));
  const TDF_Label peg = b.part("peg", cylinder(20, 20, 4, -10, 15));
  b.place(top, plate, gp_Trsf(), "plate");
  b.place(top, peg, gp_Trsf(), "peg");
  b.write(path);
}

void write_slanted_peg_through_plate(const std::string& path) {
  StepBuilder b;
  const TDF_Label top = b.assembly("SlantedPegThroughPlate");
  const TDF_Label plate = b.part("plate", cut(box(0, 0, 0, 40, 40, 5), cylinder(20, 20, 4, -1, 6)));
  const TDF_Label peg = b.part("peg", cylinder(20, 20, 4, -10, 15));
  // Both turned by 35 degrees about (1, 1, 0) through the hole's centre: the peg's axis, its
  // only way out, is no axis of the file.
  gp_Trsf turn;
  turn.SetRotation(gp_Ax1(gp_Pnt(20, 20, 0), gp_Dir(1, 1, 0)), 35.0 * std::numbers::pi / 180.0);
  b.place(top, plate, turn, "plate");
  b.place(top, peg, turn, "peg");
  b.write(path);
}

void write_rivet_in_plate(const std::string& path) {
  StepBuilder b;
  const TDF_Label top = b.assembly("RivetInPlate");
  const TDF_Label plate = b.part("plate", cut(box(0, 0, 0, 40, 40, 5), cylinder(20, 20, 4, -1, 6)));
  // Shaft r=4 through the hole (z -2..7), heads r=7 below and above the plate, touching it.
  TopoDS_Shape rivet = BRepAlgoAPI_Fuse(cylinder(20, 20, 4, -2, 7), cylinder(20, 20, 7, -2, 0));
  rivet = BRepAlgoAPI_Fuse(rivet, cylinder(20, 20, 7, 5, 7));
  const TDF_Label r = b.part("rivet", rivet);
  b.place(top, plate, gp_Trsf(), "plate");
  b.place(top, r, gp_Trsf(), "rivet");
  b.write(path);
}

void write_boss_under_cover(const std::string& path) {
  StepBuilder b;
  const TDF_Label top = b.assembly("BossUnderCover");
  const TDF_Label plate = b.part("plate", cut(box(0, 0, 0, 40, 40, 5), box(16, 16, 2, 24, 24, 6)));
  const TopoDS_Shape lid = BRepAlgoAPI_Fuse(box(10, 10, 5, 30, 30, 7), box(17, 17, 2, 23, 23, 5));
  const TDF_Label l = b.part("lid", lid);
  const TDF_Label cover = b.part("cover", box(0, 0, 9.75, 40, 40, 12));
  b.place(top, plate, gp_Trsf(), "plate");
  b.place(top, l, gp_Trsf(), "lid");
  b.place(top, cover, gp_Trsf(), "cover");
  b.write(path);
}

void write_nested_rack_in_inches(const std::string& path) {
  StepBuilder b;
  const TDF_Label rack = b.assembly("Rack");
  const TDF_Label base = b.part("base", box(0, 0, 0, 10, 4, 0.5));
  const TDF_Label shelf = b.assembly("shelf");
  const TDF_Label board = b.part("board", box(0, 0, 0, 6, 3, 0.25));
  const TDF_Label bolt = b.part("bolt", cylinder(0, 0, 0.1, 0.25, 1.25));
  TopoDS_Compound two;
  BRep_Builder builder;
  builder.MakeCompound(two);
  builder.Add(two, box(0, 0, -1, 1, 1, 0));
  builder.Add(two, box(2, 0, -1, 3, 1, 0));
  const TDF_Label spacers = b.part("spacers", two);
  b.place(shelf, board, gp_Trsf(), "board");
  for (double x : {1.0, 3.0, 5.0}) b.place(shelf, bolt, translation(x, 1.5, 0), "Bolt");
  b.place(rack, base, gp_Trsf(), "base");
  b.place(rack, shelf, translation(0, 0, 1), "Shelf");
  b.place(rack, shelf, rotation_z_then_translation(90, 20, 0, 2), "Shelf");
  b.place(rack, spacers, gp_Trsf(), "spacers");
  b.write(path, "INCH");
}

void write_overlapping_pair(const std::string& path) {
  StepBuilder b;
  const TDF_Label top = b.assembly("pair");
  b.place(top, b.part("left", box(0, 0, 0, 10, 10, 10)), gp_Trsf(), "left");
  b.place(top, b.part("right", box(8, 0, 0, 18, 10, 10)), gp_Trsf(), "right");
  b.write(path);
}

void write_shell_only(const std::string& path) {
  StepBuilder b;
  const TDF_Label top = b.assembly("shells");
  b.place(top, b.part("solid_box", box(0, 0, 0, 1, 1, 1)), gp_Trsf(), "solid_box");
  b.place(top, b.part("skin", BRepPrimAPI_MakeBox(gp_Pnt(5, 0, 0), 1, 1, 1).Shell()), gp_Trsf(),
          "skin");
  b.write(path);
}

void write_edge_fused_cubes(const std::string& path) {
  // A Boolean fuse keeps two solids that share an edge; sewing the twelve faces in
  // non-manifold mode makes the one shell of a voxel piece, with an edge of four faces.
  BRepBuilderAPI_Sewing sewing(1e-6, Standard_True, Standard_True, Standard_True, Standard_True);
  sewing.Add(box(0, 0, 0, 10, 10, 10));
  sewing.Add(box(10, 10, 0, 20, 20, 10));
  sewing.Perform();
  TopoDS_Shell shell;
  for (TopExp_Explorer it(sewing.SewedShape(), TopAbs_SHELL); it.More(); it.Next()) {
    if (!shell.IsNull()) throw std::runtime_error("sewing gave more than one shell");
    shell = TopoDS::Shell(it.Current());
  }
  if (shell.IsNull()) throw std::runtime_error("sewing gave no shell");
  // BREP keeps that topology; the STEP reader's shape healing would split the shell in two.
  if (!BRepTools::Write(BRepBuilderAPI_MakeSolid(shell).Solid(), path.c_str())) {
    throw std::runtime_error("cannot write " + path);
  }
}

void write_brep_pair(const std::string& path) {
  TopoDS_Compound pair;
  BRep_Builder builder;
  builder.MakeCompound(pair);
  builder.Add(pair, box(0, 0, 0, 10, 10, 10));
  builder.Add(pair, box(10, 0, 0, 20, 10, 10));
  if (!BRepTools::Write(pair, path.c_str())) throw std::runtime_error("cannot write " + path);
}

void write_box_in_metres(const std::string& path) {
  StepBuilder b;
  b.part("metre_box", box(0, 0, 0, 1, 2, 3));
  b.write(path, "M");
}

}  // namespace tsep::occt::testing
