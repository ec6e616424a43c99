// The OCCT adapter on real CAD files (tests/data/cad/README.md): AS1 (STEP, nested repeated
// sub-assemblies, zero-clearance cylinders) and Motor-c (BREP, two overlapping pairs).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "occt_test_util.hpp"
#include "tsep/occt_adapter.hpp"

namespace tsep::occt {
namespace {

using testing::bounding_box;
using testing::is_closed_and_oriented;
using testing::mesh_volume;

const std::string kData = TSEP_CAD_DATA_DIR;

TEST(OcctRealFiles, As1HasEighteenClosedOverlapFreeSolids) {
  const std::string path = kData + "/as1-tu-203.stp";
  const CadModel model = read_cad_file(path, {});
  std::cerr << "AS1: " << model.solids.size() << " solids, deflection " << model.deflection
            << " mm, read " << model.seconds_read << " s, tessellate " << model.seconds_tessellate
            << " s\n";
  EXPECT_EQ(model.format, "step");
  EXPECT_EQ(model.file_units, "mm");
  ASSERT_EQ(model.solids.size(), 18u);
  std::set<std::string> names;
  int bolts = 0, nuts = 0;
  for (const CadSolid& s : model.solids) {
    names.insert(s.name);
    EXPECT_TRUE(is_closed_and_oriented(s.mesh)) << s.name;
    EXPECT_GT(mesh_volume(s.mesh), 0.0) << s.name;
    EXPECT_GT(s.faces, 0) << s.name;
    if (s.path.ends_with("/BOLT")) ++bolts;
    if (s.path.find("/NUT::") != std::string::npos) ++nuts;
  }
  EXPECT_EQ(names.size(), 18u);
  EXPECT_EQ(bolts, 6);
  EXPECT_EQ(nuts, 8);  // 6 on the bolts, 2 on the rod
  // Unique instance names stay short; repeated ones become paths.
  EXPECT_TRUE(names.count("PLATE"));
  EXPECT_TRUE(names.count("ROD"));
  EXPECT_TRUE(names.count("NUT::1"));
  EXPECT_TRUE(names.count("as1/L-BRACKET-ASSEMBLY::2/NUT-BOLT-ASSEMBLY::3/BOLT"));
  EXPECT_TRUE(names.count("as1/L-BRACKET-ASSEMBLY::1/L-BRACKET"));
  // The whole assembly as OCCT bounds it (plate 180 x 150, brackets and rod above it).
  Box3 all = bounding_box(model.solids[0].mesh);
  for (const CadSolid& s : model.solids) {
    const Box3 b = bounding_box(s.mesh);
    all.min = {std::min(all.min.x, b.min.x), std::min(all.min.y, b.min.y),
               std::min(all.min.z, b.min.z)};
    all.max = {std::max(all.max.x, b.max.x), std::max(all.max.y, b.max.y),
               std::max(all.max.z, b.max.z)};
  }
  EXPECT_NEAR(all.min.x, -10, 0.5);
  EXPECT_NEAR(all.max.x, 190, 0.5);
  EXPECT_NEAR(all.min.y, 0, 0.5);
  EXPECT_NEAR(all.max.y, 150, 0.5);
  EXPECT_NEAR(all.min.z, -4, 0.5);
  EXPECT_NEAR(all.max.z, 80, 0.5);
  // Zero-clearance bolts in their holes touch but do not overlap.
  const std::vector<CadOverlap> overlaps = find_overlaps(path, model, 1e-3);
  for (const CadOverlap& o : overlaps) {
    ADD_FAILURE() << o.a << " / " << o.b << ": " << o.volume_mm3 << " mm^3";
  }
}

TEST(OcctRealFiles, As1ExplodedReadsBackWithTheSameNames) {
  const std::string out = (std::filesystem::temp_directory_path() /
                           ("tsep_occt_as1_exploded_" + std::to_string(::getpid()) + ".step"))
                              .string();
  const std::string bolt = "as1/L-BRACKET-ASSEMBLY::2/NUT-BOLT-ASSEMBLY::1/BOLT";
  write_exploded_step(kData + "/as1-tu-203.stp", {},
                      {{"ROD", Vec3{0, 0, 100}}, {bolt, Vec3{0, 0, 60}}}, out);
  // A fixed deflection: the automatic one follows the (now larger) bounding box.
  CadReadOptions options;
  options.deflection = 0.2;
  const CadModel before = read_cad_file(kData + "/as1-tu-203.stp", options);
  const CadModel after = read_cad_file(out, options);
  std::filesystem::remove(out);
  ASSERT_EQ(after.solids.size(), before.solids.size());
  for (size_t i = 0; i < before.solids.size(); ++i) {
    const CadSolid& b = before.solids[i];
    const CadSolid& a = after.solids[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.path, b.path);
    const double dz = b.name == "ROD" ? 100 : (b.name == bolt ? 60 : 0);
    EXPECT_NEAR(bounding_box(a.mesh).min.z, bounding_box(b.mesh).min.z + dz, 1e-6) << b.name;
    EXPECT_NEAR(bounding_box(a.mesh).max.x, bounding_box(b.mesh).max.x, 1e-6) << b.name;
  }
}

TEST(OcctRealFiles, As1RigidSubassemblies) {
  CadReadOptions options;
  options.rigid_subassemblies = true;
  const CadModel model = read_cad_file(kData + "/as1-tu-203.stp", options);
  std::vector<std::string> names;
  for (const CadSolid& s : model.solids) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"ROD-ASSEMBLY", "L-BRACKET-ASSEMBLY::1", "PLATE",
                                             "L-BRACKET-ASSEMBLY::2"}));
}

TEST(OcctRealFiles, As1InInchesFromAnotherExporterHasTheSamePlacements) {
  const CadModel mm = read_cad_file(kData + "/as1-tu-203.stp", {});
  const CadModel inch = read_cad_file(kData + "/as1-oc-214.stp", {});
  EXPECT_EQ(inch.file_units, "inch");
  ASSERT_EQ(inch.solids.size(), mm.solids.size());
  // Both exporters list the tree in the same order; names differ ("NUT::1" / "nut_1").
  EXPECT_EQ(inch.solids[0].name, "nut_1");
  EXPECT_EQ(inch.solids[3].path, "as1/l-bracket-assembly_1/nut-bolt-assembly_1/bolt_1");
  for (size_t i = 0; i < mm.solids.size(); ++i) {
    const Box3 a = bounding_box(mm.solids[i].mesh);
    const Box3 b = bounding_box(inch.solids[i].mesh);
    const double tol = 2 * std::max(mm.deflection, inch.deflection);
    EXPECT_NEAR(a.min.x, b.min.x, tol) << mm.solids[i].name;
    EXPECT_NEAR(a.min.y, b.min.y, tol) << mm.solids[i].name;
    EXPECT_NEAR(a.min.z, b.min.z, tol) << mm.solids[i].name;
    EXPECT_NEAR(a.max.x, b.max.x, tol) << mm.solids[i].name;
    EXPECT_NEAR(a.max.y, b.max.y, tol) << mm.solids[i].name;
    EXPECT_NEAR(a.max.z, b.max.z, tol) << mm.solids[i].name;
    EXPECT_EQ(mm.solids[i].faces, inch.solids[i].faces) << mm.solids[i].name;
    EXPECT_TRUE(is_closed_and_oriented(inch.solids[i].mesh)) << inch.solids[i].name;
  }
}

TEST(OcctRealFiles, SelfTouchingSolidGivesAClosedManifoldMesh) {
  // The holder's body: two cylinder faces share one seam edge, so welding by coordinates
  // would put four triangles on its segment (occt_tessellate.cpp).
  const CadModel model = read_cad_file(kData + "/BatteryHolder_Keystone_2462_2xAA.step", {});
  ASSERT_EQ(model.solids.size(), 10u);
  EXPECT_EQ(model.solids[0].name, "Keystone_2462_2xAA#1");
  EXPECT_EQ(model.solids[0].faces, 56);
  for (const CadSolid& s : model.solids) {
    EXPECT_TRUE(is_closed_and_oriented(s.mesh)) << s.name;
    EXPECT_GT(mesh_volume(s.mesh), 0.0) << s.name;
  }
}

TEST(OcctRealFiles, MotorHasTwoOverlappingPairs) {
  const std::string path = kData + "/Motor-c.brep";
  const CadModel model = read_cad_file(path, {});
  std::cerr << "Motor-c: " << model.solids.size() << " solids, deflection " << model.deflection
            << " mm, read " << model.seconds_read << " s, tessellate " << model.seconds_tessellate
            << " s\n";
  EXPECT_EQ(model.format, "brep");
  EXPECT_EQ(model.file_units, "mm");
  ASSERT_EQ(model.solids.size(), 17u);
  for (size_t i = 0; i < model.solids.size(); ++i) {
    EXPECT_EQ(model.solids[i].name, "solid" + std::to_string(i + 1));
    EXPECT_EQ(model.solids[i].path, model.solids[i].name);
    EXPECT_TRUE(is_closed_and_oriented(model.solids[i].mesh)) << model.solids[i].name;
  }
  const std::vector<CadOverlap> overlaps = find_overlaps(path, model, 1e-3);
  for (const CadOverlap& o : overlaps) {
    std::cerr << "Motor-c overlap " << o.a << " / " << o.b << ": " << o.volume_mm3 << " mm^3\n";
    EXPECT_GT(o.volume_mm3, 1e-3);
  }
  EXPECT_EQ(overlaps.size(), 2u);
}

}  // namespace
}  // namespace tsep::occt
