// Overlapping parts: the volume of the B-rep common of each pair whose bounding boxes meet.
//
// The exact B-rep, not the meshes: a tessellation lies inside curved surfaces by up to the
// deflection, so a peg in a hole of its own radius would look overlap-free or overlapping at
// random. The Boolean of two parts that only touch (shared faces, coaxial cylinders) is empty
// or flat, its volume ~0, well below any sensible threshold.
#include <BRepAlgoAPI_Common.hxx>
#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <Standard_Failure.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS_Shape.hxx>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "occt_internal.hpp"
#include "tsep/error.hpp"
#include "tsep/occt_adapter.hpp"

namespace tsep::occt {

namespace {

double box_intersection_volume(const Bnd_Box& a, const Bnd_Box& b) {
  double ax0 = 0, ay0 = 0, az0 = 0, ax1 = 0, ay1 = 0, az1 = 0;
  double bx0 = 0, by0 = 0, bz0 = 0, bx1 = 0, by1 = 0, bz1 = 0;
  a.Get(ax0, ay0, az0, ax1, ay1, az1);
  b.Get(bx0, by0, bz0, bx1, by1, bz1);
  const double dx = std::min(ax1, bx1) - std::max(ax0, bx0);
  const double dy = std::min(ay1, by1) - std::max(ay0, by0);
  const double dz = std::min(az1, bz1) - std::max(az0, bz0);
  return dx > 0 && dy > 0 && dz > 0 ? dx * dy * dz : 0.0;
}

std::vector<CadOverlap> overlaps_of(const CadModel& model, const CadShapes& shapes,
                                    double threshold) {
  if (shapes.shapes.size() != model.solids.size()) {
    throw InternalError("find_overlaps: the model's shapes do not match its solids");
  }
  const size_t n = shapes.shapes.size();
  std::vector<Bnd_Box> boxes(n);
  Bnd_Box all;
  for (size_t i = 0; i < n; ++i) {
    BRepBndLib::Add(shapes.shapes[i], boxes[i], Standard_False);
    all.Add(boxes[i]);
  }
  // Enlarged so that touching parts are tested too: cheap, and the Boolean decides.
  const double gap = all.IsVoid() ? 0.0 : 1e-6 * std::sqrt(all.SquareExtent());
  for (Bnd_Box& box : boxes) box.Enlarge(gap);

  std::vector<CadOverlap> overlaps;
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      if (boxes[i].IsOut(boxes[j])) continue;
      // The common lies in the intersection of the boxes: when that holds no more than the
      // threshold (parts side by side, touching along a plane), no Boolean is needed.
      if (box_intersection_volume(boxes[i], boxes[j]) <= threshold) continue;
      const std::string& a = model.solids[i].name;
      const std::string& b = model.solids[j].name;
      double volume = 0.0;
      try {
        BRepAlgoAPI_Common common;
        TopTools_ListOfShape argument, tool;
        argument.Append(shapes.shapes[i]);
        tool.Append(shapes.shapes[j]);
        common.SetArguments(argument);
        common.SetTools(tool);
        // The parts' sub-shapes are shared with the model (and between instances): the
        // Boolean must not enlarge their tolerances in place.
        common.SetNonDestructive(Standard_True);
        common.Build();
        if (!common.IsDone() || common.HasErrors()) {
          throw BadInputError("overlap test of parts " + a + " and " + b +
                              ": the B-rep Boolean failed");
        }
        GProp_GProps props;
        BRepGProp::VolumeProperties(common.Shape(), props);
        volume = props.Mass();
      } catch (const Standard_Failure& e) {
        throw BadInputError("overlap test of parts " + a + " and " + b +
                            ": the B-rep Boolean failed: " + e.GetMessageString());
      }
      if (volume > threshold) overlaps.push_back({a, b, volume});
    }
  }
  return overlaps;
}

}  // namespace

std::vector<CadOverlap> find_overlaps(const std::string& path, const CadModel& model,
                                      double volume_threshold_mm3) {
  if (model.shapes) return overlaps_of(model, *model.shapes, volume_threshold_mm3);
  // No shapes kept (a model built by hand or copied without them): read the B-rep again, same
  // naming, no tessellation.
  std::lock_guard<std::mutex> lock(detail::occt_mutex());
  detail::CadTree tree;
  detail::load_cad_tree(path, model.options.rigid_subassemblies, tree);
  if (tree.parts.size() != model.solids.size()) {
    throw BadInputError(path + ": the file no longer matches the model (" +
                        std::to_string(tree.parts.size()) + " parts, model has " +
                        std::to_string(model.solids.size()) + ")");
  }
  CadShapes shapes;
  for (size_t i = 0; i < tree.parts.size(); ++i) {
    if (tree.parts[i].name != model.solids[i].name) {
      throw BadInputError(path + ": the file no longer matches the model (part " +
                          tree.parts[i].name + " vs " + model.solids[i].name + ")");
    }
    shapes.shapes.push_back(detail::part_shape(tree.parts[i]));
  }
  return overlaps_of(model, shapes, volume_threshold_mm3);
}

}  // namespace tsep::occt
