// Test CAD files made with OCCT itself: XCAF documents with named assemblies, components and
// placements, written through STEPCAFControl_Writer (the adapter's tests read them back).
#pragma once

#include <TDF_Label.hxx>
#include <TDocStd_Document.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Trsf.hxx>

#include <string>

namespace tsep::occt::testing {

gp_Trsf translation(double x, double y, double z);
// Rotation about the z axis through the origin, then the translation.
gp_Trsf rotation_z_then_translation(double degrees, double x, double y, double z);

// An XCAF document built product by product; write() saves it as STEP AP214.
class StepBuilder {
 public:
  StepBuilder();
  ~StepBuilder();
  StepBuilder(const StepBuilder&) = delete;
  StepBuilder& operator=(const StepBuilder&) = delete;

  TDF_Label part(const std::string& product_name, const TopoDS_Shape& shape);
  TDF_Label assembly(const std::string& product_name);
  // Places `prototype` in `parent`; the instance name is written as the NAUO name.
  TDF_Label place(const TDF_Label& parent, const TDF_Label& prototype, const gp_Trsf& placement,
                  const std::string& instance_name);
  // unit: write.step.unit ("MM", "INCH", "M"). OCCT 7.6 writes the coordinates unscaled and
  // only declares the unit, so the shapes must be modelled in that unit.
  void write(const std::string& path, const std::string& unit = "MM");

 private:
  Handle(TDocStd_Document) doc_;
};

// Solids of the scenarios, in mm unless the unit says otherwise.
TopoDS_Shape box(double x0, double y0, double z0, double x1, double y1, double z1);
// Cylinder along +z, axis through (cx, cy), from z0 to z1.
TopoDS_Shape cylinder(double cx, double cy, double radius, double z0, double z1);
TopoDS_Shape cut(const TopoDS_Shape& from, const TopoDS_Shape& tool);

// (a) block 40x40x20 with a blind hole r=5 (z 10..20) at (20,20); peg r=5, z 10..30.
void write_peg_in_blind_hole(const std::string& path);
// (b) plate 40x40x5 with a through hole r=4 at (20,20); peg r=4, z -10..15.
void write_peg_through_plate(const std::string& path);
// (b) with both parts turned by 35 degrees about (1, 1, 0) through (20, 20, 0): the peg leaves
// along its turned axis only.
void write_slanted_peg_through_plate(const std::string& path);
// A rivet in a plate: plate as in (b); rivet = shaft r=4, z -2..7, with heads r=7 at z -2..0 and
// 5..7 touching the plate on both sides (not separable: neither head passes the hole).
void write_rivet_in_plate(const std::string& path);
// The overlap query's STEP example: a plate [0,40]^2 x [0,5] with a blind pocket [16,24]^2 x
// [2,5], a lid [10,30]^2 x [5,7] whose boss [17,23]^2 x [2,5] sits in the pocket, and a cover
// [0,40]^2 x [9.75, 12] over them (plate and cover to be held still): the lid can rise by 2.75,
// the boss needs 3, so it is 1/4 too long. Nothing else holds the lid: after rising it slides
// out sideways. (Boxes: tessellated cylinders make the pair obstacles too large yet.)
void write_boss_under_cover(const std::string& path);
// (c) in inches: assembly "Rack" = "base" (box 0..10 x 0..4 x 0..0.5), two instances "Shelf"
// of sub-assembly "shelf" (placed at z=1 and, rotated 90 degrees about z, at (20,0,2)), each
// holding a "board" (box 0..6 x 0..3 x 0..0.25) and three instances "Bolt" of one cylinder
// r=0.1, z 0.25..1.25, at x = 1, 3, 5 (y = 1.5); and "spacers": one product holding two
// separate boxes (0..1 x 0..1 x -1..0 and 2..3 x 0..1 x -1..0).
void write_nested_rack_in_inches(const std::string& path);
// Two boxes overlapping in 2 x 10 x 10 = 200 mm^3: "left" 0..10^3, "right" x 8..18.
void write_overlapping_pair(const std::string& path);
// A part that is only a shell (the faces of a box, no solid).
void write_shell_only(const std::string& path);
// A BREP file of one solid: two cubes (0..10^3 and 10..20 x 10..20 x 0..10) sewn into one
// shell that meets itself along the edge x = y = 10, as fused voxel pieces do.
void write_edge_fused_cubes(const std::string& path);
// An OCCT BREP file: a compound of two boxes, 0..10^3 and x 10..20 (touching).
void write_brep_pair(const std::string& path);
// One box 0..1 x 0..2 x 0..3 in metres.
void write_box_in_metres(const std::string& path);

}  // namespace tsep::occt::testing
