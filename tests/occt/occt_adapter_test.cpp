// The OCCT adapter on STEP files built by OCCT in the test (cad_fixtures.hpp): names and paths
// through nested, repeated instances, placements and units, closed meshes, overlaps, exploded
// output, errors.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "cad_fixtures.hpp"
#include "occt_test_util.hpp"
#include "tsep/error.hpp"
#include "tsep/occt_adapter.hpp"

namespace tsep::occt {
namespace {

using testing::bounding_box;
using testing::find_solid;
using testing::is_closed_and_oriented;
using testing::mesh_volume;

constexpr double kInch = 25.4;

class OcctAdapterTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                     ("tsep_occt_test_" + std::to_string(::getpid())));
    std::filesystem::create_directories(*dir_);
    testing::write_peg_in_blind_hole(file("blind.step"));
    testing::write_peg_through_plate(file("through.stp"));
    testing::write_nested_rack_in_inches(file("rack_inch.step"));
    testing::write_overlapping_pair(file("overlap.step"));
    testing::write_shell_only(file("shell.step"));
    testing::write_box_in_metres(file("metre.step"));
    testing::write_brep_pair(file("pair.brep"));
    testing::write_edge_fused_cubes(file("diagonal.brep"));
  }
  static void TearDownTestSuite() {
    // TSEP_KEEP_TEST_FILES=1 keeps the generated STEP files for inspection.
    if (std::getenv("TSEP_KEEP_TEST_FILES") == nullptr) std::filesystem::remove_all(*dir_);
    delete dir_;
    dir_ = nullptr;
  }
  static std::string file(const std::string& name) { return (*dir_ / name).string(); }

  static std::filesystem::path* dir_;
};

std::filesystem::path* OcctAdapterTest::dir_ = nullptr;

// Each coordinate of the mesh's box within tol of the expected one (mm).
void expect_box(const CadSolid* solid, Box3 expected, double tol) {
  ASSERT_NE(solid, nullptr);
  const Box3 b = bounding_box(solid->mesh);
  EXPECT_NEAR(b.min.x, expected.min.x, tol) << solid->name;
  EXPECT_NEAR(b.min.y, expected.min.y, tol) << solid->name;
  EXPECT_NEAR(b.min.z, expected.min.z, tol) << solid->name;
  EXPECT_NEAR(b.max.x, expected.max.x, tol) << solid->name;
  EXPECT_NEAR(b.max.y, expected.max.y, tol) << solid->name;
  EXPECT_NEAR(b.max.z, expected.max.z, tol) << solid->name;
}

Box3 inches(double x0, double y0, double z0, double x1, double y1, double z1) {
  return {{x0 * kInch, y0 * kInch, z0 * kInch}, {x1 * kInch, y1 * kInch, z1 * kInch}};
}

std::vector<std::string> names_of(const CadModel& model) {
  std::vector<std::string> names;
  for (const CadSolid& s : model.solids) names.push_back(s.name);
  return names;
}

TEST_F(OcctAdapterTest, PegInBlindHoleIsReadClosedAndOverlapFree) {
  const CadModel model = read_cad_file(file("blind.step"), {});
  EXPECT_EQ(model.format, "step");
  EXPECT_EQ(model.file_units, "mm");
  ASSERT_EQ(model.solids.size(), 2u);
  EXPECT_EQ(model.solids[0].name, "block");
  EXPECT_EQ(model.solids[0].path, "PegInBlindHole/block");
  EXPECT_EQ(model.solids[1].name, "peg");
  EXPECT_EQ(model.solids[1].path, "PegInBlindHole/peg");
  // Box 6 faces + hole wall and bottom; cylinder: wall, top, bottom.
  EXPECT_EQ(model.solids[0].faces, 8);
  EXPECT_EQ(model.solids[1].faces, 3);
  // Automatic deflection: 0.001 * diagonal of 40 x 40 x 30.
  EXPECT_NEAR(model.deflection, 0.001 * std::sqrt(40.0 * 40 + 40 * 40 + 30 * 30), 1e-6);
  for (const CadSolid& s : model.solids) {
    EXPECT_TRUE(is_closed_and_oriented(s.mesh)) << s.name;
  }
  const double hole = std::numbers::pi * 25 * 10;
  // Inscribed polygons: the block's mesh is slightly larger, the peg's slightly smaller.
  EXPECT_NEAR(mesh_volume(model.solids[0].mesh), 40.0 * 40 * 20 - hole, 0.01 * hole);
  EXPECT_NEAR(mesh_volume(model.solids[1].mesh), std::numbers::pi * 25 * 20, 0.02 * hole);
  expect_box(&model.solids[0], {{0, 0, 0}, {40, 40, 20}}, 1e-6);
  expect_box(&model.solids[1], {{15, 15, 10}, {25, 25, 30}}, model.deflection + 0.1);
  EXPECT_TRUE(find_overlaps(file("blind.step"), model, 1e-6).empty());
}

TEST_F(OcctAdapterTest, PegThroughPlateIsOverlapFree) {
  const CadModel model = read_cad_file(file("through.stp"), {});
  ASSERT_EQ(model.solids.size(), 2u);
  EXPECT_EQ(names_of(model), (std::vector<std::string>{"plate", "peg"}));
  for (const CadSolid& s : model.solids) EXPECT_TRUE(is_closed_and_oriented(s.mesh)) << s.name;
  expect_box(&model.solids[1], {{16, 16, -10}, {24, 24, 15}}, model.deflection + 0.1);
  EXPECT_TRUE(find_overlaps(file("through.stp"), model, 1e-6).empty());
}

TEST_F(OcctAdapterTest, NestedRepeatedInstancesInInches) {
  const CadModel model = read_cad_file(file("rack_inch.step"), {});
  EXPECT_EQ(model.file_units, "inch");
  // base, 2 x (board + 3 bolts), and the two solids of one "spacers" product.
  ASSERT_EQ(model.solids.size(), 11u);
  const std::vector<std::string> expected = {"base",
                                             "Rack/Shelf#1/board",
                                             "Rack/Shelf#1/Bolt#1",
                                             "Rack/Shelf#1/Bolt#2",
                                             "Rack/Shelf#1/Bolt#3",
                                             "Rack/Shelf#2/board",
                                             "Rack/Shelf#2/Bolt#1",
                                             "Rack/Shelf#2/Bolt#2",
                                             "Rack/Shelf#2/Bolt#3",
                                             "spacers#1",
                                             "spacers#2"};
  EXPECT_EQ(names_of(model), expected);
  EXPECT_EQ(model.solids[0].path, "Rack/base");
  EXPECT_EQ(model.solids[9].path, "Rack/spacers#1");
  EXPECT_EQ(model.solids[3].path, model.solids[3].name);
  for (const CadSolid& s : model.solids) {
    EXPECT_TRUE(is_closed_and_oriented(s.mesh)) << s.name;
    EXPECT_GT(mesh_volume(s.mesh), 0.0) << s.name;
  }
  const double tol = 1e-6;
  const double round = model.deflection + 1e-3;  // polygons inscribed in the bolts' circles
  expect_box(find_solid(model, "base"), inches(0, 0, 0, 10, 4, 0.5), tol);
  expect_box(find_solid(model, "Rack/Shelf#1/board"), inches(0, 0, 1, 6, 3, 1.25), tol);
  expect_box(find_solid(model, "Rack/Shelf#1/Bolt#2"), inches(2.9, 1.4, 1.25, 3.1, 1.6, 2.25),
             round);
  // The second shelf: rotated 90 degrees about z, (x, y) -> (20 - y, x), raised by 2.
  expect_box(find_solid(model, "Rack/Shelf#2/board"), inches(17, 0, 2, 20, 6, 2.25), tol);
  expect_box(find_solid(model, "Rack/Shelf#2/Bolt#1"), inches(18.4, 0.9, 2.25, 18.6, 1.1, 3.25),
             round);
  expect_box(find_solid(model, "Rack/Shelf#2/Bolt#3"), inches(18.4, 4.9, 2.25, 18.6, 5.1, 3.25),
             round);
  expect_box(find_solid(model, "spacers#2"), inches(2, 0, -1, 3, 1, 0), tol);
  // Parts touch (bolts stand on boards, spacers under the base) but never overlap.
  EXPECT_TRUE(find_overlaps(file("rack_inch.step"), model, 1e-6).empty());
}

TEST_F(OcctAdapterTest, RigidSubassembliesMergeTopLevelInstances) {
  CadReadOptions options;
  options.rigid_subassemblies = true;
  const CadModel model = read_cad_file(file("rack_inch.step"), options);
  EXPECT_EQ(names_of(model), (std::vector<std::string>{"base", "Rack/Shelf#1", "Rack/Shelf#2",
                                                       "spacers#1", "spacers#2"}));
  const CadSolid* shelf = find_solid(model, "Rack/Shelf#2");
  ASSERT_NE(shelf, nullptr);
  EXPECT_EQ(shelf->faces, 6 + 3 * 3);
  EXPECT_TRUE(is_closed_and_oriented(shelf->mesh));
  expect_box(shelf, inches(17, 0, 2, 20, 6, 3.25), model.deflection + 1e-3);
  EXPECT_TRUE(find_overlaps(file("rack_inch.step"), model, 1e-6).empty());
}

TEST_F(OcctAdapterTest, MetresAreConvertedToMillimetres) {
  const CadModel model = read_cad_file(file("metre.step"), {});
  EXPECT_EQ(model.file_units, "m");
  ASSERT_EQ(model.solids.size(), 1u);
  EXPECT_EQ(model.solids[0].name, "metre_box");
  EXPECT_EQ(model.solids[0].path, "metre_box");
  expect_box(&model.solids[0], {{0, 0, 0}, {1000, 2000, 3000}}, 1e-6);
  EXPECT_DOUBLE_EQ(model.deflection, kMaxAutoDeflection);  // 0.001 * 3742 mm, clamped
}

TEST_F(OcctAdapterTest, ExplicitDeflectionIsUsed) {
  CadReadOptions coarse;
  coarse.deflection = 0.5;
  CadReadOptions fine;
  fine.deflection = 0.005;
  const CadModel a = read_cad_file(file("blind.step"), coarse);
  const CadModel b = read_cad_file(file("blind.step"), fine);
  EXPECT_DOUBLE_EQ(a.deflection, 0.5);
  EXPECT_DOUBLE_EQ(b.deflection, 0.005);
  EXPECT_LT(a.solids[1].mesh.triangles.size(), b.solids[1].mesh.triangles.size());
  EXPECT_TRUE(is_closed_and_oriented(b.solids[0].mesh));
}

TEST_F(OcctAdapterTest, OverlappingPairIsReportedWithItsVolume) {
  const CadModel model = read_cad_file(file("overlap.step"), {});
  const std::vector<CadOverlap> overlaps = find_overlaps(file("overlap.step"), model, 1e-6);
  ASSERT_EQ(overlaps.size(), 1u);
  EXPECT_EQ(overlaps[0].a, "left");
  EXPECT_EQ(overlaps[0].b, "right");
  EXPECT_NEAR(overlaps[0].volume_mm3, 200.0, 1e-6);
  // Above the overlap the pair is accepted.
  EXPECT_TRUE(find_overlaps(file("overlap.step"), model, 250.0).empty());
  // Without the stored shapes the file is read again, with the same result.
  CadModel bare = model;
  bare.shapes.reset();
  const std::vector<CadOverlap> again = find_overlaps(file("overlap.step"), bare, 1e-6);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_NEAR(again[0].volume_mm3, 200.0, 1e-6);
}

TEST_F(OcctAdapterTest, ExplodedStepReadsBackWithTheSameNamesAndMovedParts) {
  const std::string out = file("rack_exploded.step");
  const Vec3 up{0, 0, 50};
  const Vec3 aside{0, -100, 0};
  write_exploded_step(file("rack_inch.step"), {},
                      {{"Rack/Shelf#1/Bolt#2", up}, {"base", aside}, {"spacers#2", up}}, out);
  const CadModel before = read_cad_file(file("rack_inch.step"), {});
  const CadModel after = read_cad_file(out, {});
  EXPECT_EQ(after.file_units, "mm");
  ASSERT_EQ(names_of(after), names_of(before));
  for (size_t i = 0; i < before.solids.size(); ++i) {
    EXPECT_EQ(after.solids[i].path, before.solids[i].path);
    Vec3 shift{0, 0, 0};
    const std::string& name = before.solids[i].name;
    if (name == "Rack/Shelf#1/Bolt#2" || name == "spacers#2") shift = up;
    if (name == "base") shift = aside;
    const Box3 b = bounding_box(before.solids[i].mesh);
    expect_box(&after.solids[i],
               {{b.min.x + shift.x, b.min.y + shift.y, b.min.z + shift.z},
                {b.max.x + shift.x, b.max.y + shift.y, b.max.z + shift.z}},
               1e-6);
    EXPECT_TRUE(is_closed_and_oriented(after.solids[i].mesh)) << name;
  }
}

TEST_F(OcctAdapterTest, ExplodedRigidSubassemblyMovesAsAWhole) {
  CadReadOptions rigid;
  rigid.rigid_subassemblies = true;
  const std::string out = file("rack_exploded_rigid.step");
  // The rotated shelf moves along world x: in its own frame that is along -y.
  write_exploded_step(file("rack_inch.step"), rigid, {{"Rack/Shelf#2", Vec3{30, 0, 0}}}, out);
  const CadModel after = read_cad_file(out, {});
  const CadSolid* board = find_solid(after, "Rack/Shelf#2/board");
  ASSERT_NE(board, nullptr);
  const Box3 b = bounding_box(board->mesh);
  EXPECT_NEAR(b.min.x, 17 * kInch + 30, 1e-6);
  EXPECT_NEAR(b.min.y, 0.0, 1e-6);
  const CadSolid* bolt = find_solid(after, "Rack/Shelf#2/Bolt#3");
  ASSERT_NE(bolt, nullptr);
  EXPECT_NEAR(bounding_box(bolt->mesh).min.y, 4.9 * kInch, after.deflection + 1e-3);
  EXPECT_NEAR(bounding_box(bolt->mesh).min.x, 18.4 * kInch + 30, after.deflection + 1e-3);
  // The other shelf, same prototype, stays.
  expect_box(find_solid(after, "Rack/Shelf#1/board"), inches(0, 0, 1, 6, 3, 1.25), 1e-6);
}

TEST_F(OcctAdapterTest, SolidMeetingItselfAlongAnEdgeGivesAClosedManifoldMesh) {
  const CadModel model = read_cad_file(file("diagonal.brep"), {});
  ASSERT_EQ(model.solids.size(), 1u);
  const CadSolid& s = model.solids[0];
  EXPECT_EQ(s.name, "solid1");
  EXPECT_EQ(s.faces, 12);
  // Welding by coordinates puts four triangles on the shared edge; the adapter pairs them
  // per cube and gives one pair its own midpoint.
  EXPECT_TRUE(is_closed_and_oriented(s.mesh));
  EXPECT_NEAR(mesh_volume(s.mesh), 2000.0, 1e-9);
  expect_box(&s, {{0, 0, 0}, {20, 20, 10}}, 1e-12);
  // The pairs bound material: the triangles at a midpoint of the edge all belong to one cube.
  int midpoints = 0;
  for (size_t v = 0; v < s.mesh.vertices.size(); ++v) {
    const Vec3& p = s.mesh.vertices[v];
    if (p.x != 10 || p.y != 10 || p.z <= 0 || p.z >= 10) continue;
    ++midpoints;
    int low = 0, high = 0;
    for (const auto& t : s.mesh.triangles) {
      if (t[0] != static_cast<int>(v) && t[1] != static_cast<int>(v) &&
          t[2] != static_cast<int>(v)) {
        continue;
      }
      for (int c : t) {
        const Vec3& q = s.mesh.vertices[static_cast<size_t>(c)];
        if (q.x < 10 || q.y < 10) ++low;
        if (q.x > 10 || q.y > 10) ++high;
      }
    }
    EXPECT_TRUE(low == 0 || high == 0) << "midpoint shared by both cubes";
  }
  EXPECT_EQ(midpoints, 1);
}

TEST_F(OcctAdapterTest, BrepSolidsAreNumberedAndExplodeToStep) {
  const CadModel model = read_cad_file(file("pair.brep"), {});
  EXPECT_EQ(model.format, "brep");
  EXPECT_EQ(model.file_units, "mm");
  ASSERT_EQ(names_of(model), (std::vector<std::string>{"solid1", "solid2"}));
  EXPECT_EQ(model.solids[1].path, "solid2");
  EXPECT_EQ(model.solids[1].faces, 6);
  expect_box(&model.solids[1], {{10, 0, 0}, {20, 10, 10}}, 1e-9);
  EXPECT_TRUE(find_overlaps(file("pair.brep"), model, 1e-6).empty());  // they only touch

  const std::string out = file("pair_exploded.step");
  write_exploded_step(file("pair.brep"), {}, {{"solid2", Vec3{5, 0, 0}}}, out);
  const CadModel after = read_cad_file(out, {});
  EXPECT_EQ(after.format, "step");
  ASSERT_EQ(names_of(after), (std::vector<std::string>{"solid1", "solid2"}));
  EXPECT_EQ(after.solids[1].path, "pair/solid2");
  expect_box(&after.solids[0], {{0, 0, 0}, {10, 10, 10}}, 1e-9);
  expect_box(&after.solids[1], {{15, 0, 0}, {25, 10, 10}}, 1e-9);
}

TEST_F(OcctAdapterTest, ExplodeRejectsUnknownNames) {
  EXPECT_THROW(
      write_exploded_step(file("blind.step"), {}, {{"nothing", Vec3{1, 0, 0}}}, file("never.step")),
      BadInputError);
  EXPECT_FALSE(std::filesystem::exists(file("never.step")));
}

TEST_F(OcctAdapterTest, ShellWithoutSolidIsBadInputNamingThePart) {
  try {
    read_cad_file(file("shell.step"), {});
    FAIL() << "no error";
  } catch (const BadInputError& e) {
    EXPECT_NE(std::string(e.what()).find("part shells/skin"), std::string::npos) << e.what();
  }
}

TEST_F(OcctAdapterTest, MissingAndForeignFiles) {
  EXPECT_THROW(read_cad_file(file("missing.step"), {}), IoError);
  EXPECT_THROW(read_cad_file(dir_->string(), {}), IoError);
  const std::string json = file("not_cad.json");
  std::ofstream(json) << "{\"format\": \"tsep-assembly\"}";
  EXPECT_THROW(read_cad_file(json, {}), BadInputError);
  const std::string broken = file("broken.step");
  std::ofstream(broken) << "ISO-10303-21;\nHEADER;\nthis is not STEP\n";
  EXPECT_THROW(read_cad_file(broken, {}), BadInputError);
  const std::string broken_brep = file("broken.brep");
  std::ofstream(broken_brep) << "CASCADE Topology V1, (c) Matra-Datavision\nLocations x\n";
  EXPECT_THROW(read_cad_file(broken_brep, {}), BadInputError);
}

TEST(OcctContent, RecognisesStepAndBrep) {
  EXPECT_TRUE(is_cad_file_content("ISO-10303-21;\nHEADER;"));
  EXPECT_TRUE(is_cad_file_content("\xEF\xBB\xBF  ISO-10303-21;"));
  EXPECT_TRUE(is_cad_file_content("DBRep_DrawableShape\n\nCASCADE Topology V1"));
  EXPECT_TRUE(is_cad_file_content("\nCASCADE Topology V1, (c) Matra-Datavision\n"));
  EXPECT_FALSE(is_cad_file_content("{\"format\": \"tsep-assembly\"}"));
  EXPECT_FALSE(is_cad_file_content("solid cube\nfacet normal"));
  EXPECT_FALSE(is_cad_file_content(""));
  EXPECT_FALSE(is_cad_file_content("ISO-10303"));
}

TEST_F(OcctAdapterTest, NothingIsPrintedOnStdout) {
  ::testing::internal::CaptureStdout();
  const CadModel model = read_cad_file(file("rack_inch.step"), {});
  write_exploded_step(file("rack_inch.step"), {}, {{"base", Vec3{0, 0, -10}}}, file("quiet.step"));
  (void)find_overlaps(file("rack_inch.step"), model, 1e-6);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
}

}  // namespace
}  // namespace tsep::occt
