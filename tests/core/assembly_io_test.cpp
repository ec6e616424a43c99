#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "tsep/assembly.hpp"
#include "tsep/error.hpp"

namespace tsep {
namespace {

const char* const kContractExample = R"({
  "format": "tsep-assembly",
  "version": 1,
  "dimension": 2,
  "units": "mm",
  "tolerance": 0.0,
  "parts": [
    { "name": "frame", "fixed": true,
      "polygon": { "outer": [[0,0],[10,0],[10,6],[0,6]],
                   "holes": [[[1,1],[1,5],[9,5],[9,1]]] } },
    { "name": "block", "boxes": [[1,1,4,2]] }
  ]
})";

// A document of the given dimension with these parts (JSON text of the array's elements).
std::string doc(const std::string& parts, int dimension = 2, const std::string& extra = "") {
  return R"({"format":"tsep-assembly","version":1,"dimension":)" + std::to_string(dimension) +
         extra + R"(,"parts":[)" + parts + "]}";
}

const char* const kSquare = R"("polygon":{"outer":[[0,0],[1,0],[1,1],[0,1]]})";

// Parsing must fail with BadInputError whose one-line message contains every fragment.
void expect_bad(const std::string& text, std::initializer_list<std::string> fragments) {
  try {
    parse_assembly_json(text);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const BadInputError& e) {
    const std::string m = e.what();
    for (const std::string& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(AssemblyIo, ContractExampleParses) {
  const Assembly a = parse_assembly_json(kContractExample);
  EXPECT_EQ(a.dimension, 2);
  EXPECT_EQ(a.units, "mm");
  EXPECT_EQ(a.tolerance, 0.0);
  ASSERT_EQ(a.parts.size(), 2u);
  const Part& frame = a.parts[0];
  EXPECT_EQ(frame.name, "frame");
  EXPECT_TRUE(frame.fixed);
  EXPECT_EQ(frame.kind, GeometryKind::kPolygons);
  ASSERT_EQ(frame.regions.size(), 1u);
  ASSERT_EQ(frame.regions[0].outer.size(), 4u);
  EXPECT_EQ(frame.regions[0].outer[2].x, 10.0);
  EXPECT_EQ(frame.regions[0].outer[2].y, 6.0);
  ASSERT_EQ(frame.regions[0].holes.size(), 1u);
  EXPECT_EQ(frame.regions[0].holes[0].size(), 4u);
  const Part& block = a.parts[1];
  EXPECT_EQ(block.name, "block");
  EXPECT_FALSE(block.fixed);
  // A 2D box is a counterclockwise rectangle region.
  ASSERT_EQ(block.regions.size(), 1u);
  const auto& r = block.regions[0].outer;
  ASSERT_EQ(r.size(), 4u);
  EXPECT_TRUE(r[0].x == 1 && r[0].y == 1 && r[1].x == 4 && r[1].y == 1 && r[2].x == 4 &&
              r[2].y == 2 && r[3].x == 1 && r[3].y == 2);
  EXPECT_TRUE(block.regions[0].holes.empty());
  EXPECT_EQ(find_part(a, "block"), 1);
  EXPECT_EQ(find_part(a, "frame"), 0);
  EXPECT_EQ(find_part(a, "nothing"), -1);
}

TEST(AssemblyIo, DefaultsAndKeptValues) {
  Assembly a = parse_assembly_json(doc(std::string(R"({"name":"only",)") + kSquare + "}"));
  EXPECT_EQ(a.units, "mm");
  EXPECT_EQ(a.tolerance, 0.0);
  ASSERT_EQ(a.parts.size(), 1u);  // one part is valid input
  EXPECT_FALSE(a.parts[0].fixed);
  a = parse_assembly_json(doc(std::string(R"({"name":"only",)") + kSquare + "}", 2,
                              R"(,"units":"inch","tolerance":0.01)"));
  EXPECT_EQ(a.units, "inch");
  EXPECT_EQ(a.tolerance, 0.01);
  a = parse_assembly_json(
      doc(std::string(R"({"name":"only",)") + kSquare + "}", 2, R"(,"tolerance":-0.0)"));
  EXPECT_FALSE(std::signbit(a.tolerance));
}

TEST(AssemblyIo, UnknownMetadataKeysAreIgnored) {
  // Top-level and part-level keys may be added (CONTRACT: fields may be added).
  const Assembly a = parse_assembly_json(
      doc(std::string(R"({"name":"p","color":"red",)") + kSquare + "}", 2, R"(,"comment":"x")"));
  EXPECT_EQ(a.parts[0].name, "p");
}

TEST(AssemblyIo, PolygonsAndHoles) {
  const Assembly a = parse_assembly_json(doc(R"({"name":"p","polygons":[
      {"outer":[[0,0],[1,0],[1,1]]},
      {"outer":[[0,0],[5,0],[5,5],[0,5]],"holes":[[[1,1],[2,1],[2,2]],[[3,3],[4,3],[4,4]]]}]})"));
  ASSERT_EQ(a.parts[0].regions.size(), 2u);
  EXPECT_EQ(a.parts[0].regions[0].outer.size(), 3u);
  EXPECT_EQ(a.parts[0].regions[1].holes.size(), 2u);
  EXPECT_EQ(a.parts[0].regions[1].holes[1][2].x, 4.0);
}

TEST(AssemblyIo, ThreeDimensionalKeys) {
  const Assembly a = parse_assembly_json(doc(R"(
      {"name":"tet","mesh":{"vertices":[[0,0,0],[1,0,0],[0,1,0],[0,0,1]],
                            "triangles":[[0,2,1],[0,1,3],[1,2,3],[0,3,2]]}},
      {"name":"bricks","fixed":true,"boxes":[[0,0,0,1,2,3],[1,0,0,2,1,1]]},
      {"name":"hull","convex_pieces":[{"vertices":[[5,5,5],[6,5,5],[5,6,5],[5,5,6]]},
                                      {"vertices":[[7,7,7],[8,7,7],[7,8,7],[7,7,8.5]]}]})",
                                             3));
  EXPECT_EQ(a.dimension, 3);
  ASSERT_EQ(a.parts.size(), 3u);
  const Part& tet = a.parts[0];
  EXPECT_EQ(tet.kind, GeometryKind::kMesh);
  ASSERT_EQ(tet.mesh.vertices.size(), 4u);
  EXPECT_EQ(tet.mesh.vertices[3].z, 1.0);
  ASSERT_EQ(tet.mesh.triangles.size(), 4u);
  EXPECT_EQ(tet.mesh.triangles[0], (std::array<int, 3>{0, 2, 1}));
  EXPECT_TRUE(tet.regions.empty());
  const Part& bricks = a.parts[1];
  EXPECT_EQ(bricks.kind, GeometryKind::kBoxes);
  EXPECT_TRUE(bricks.fixed);
  ASSERT_EQ(bricks.boxes3.size(), 2u);
  EXPECT_EQ(bricks.boxes3[0].min.x, 0.0);
  EXPECT_EQ(bricks.boxes3[0].max.y, 2.0);
  EXPECT_EQ(bricks.boxes3[0].max.z, 3.0);
  EXPECT_EQ(bricks.boxes3[1].min.x, 1.0);
  const Part& hull = a.parts[2];
  EXPECT_EQ(hull.kind, GeometryKind::kConvexPieces);
  ASSERT_EQ(hull.convex_pieces.size(), 2u);
  EXPECT_EQ(hull.convex_pieces[1].vertices[3].z, 8.5);
}

TEST(AssemblyIo, DocumentLevelErrors) {
  expect_bad("{not json", {"malformed JSON"});
  expect_bad("", {"malformed JSON"});
  expect_bad("[]", {"object"});
  expect_bad(R"({"format":"tsep-cell","version":1})", {"tsep-assembly"});
  expect_bad(R"({"version":1})", {"tsep-assembly"});
  expect_bad(R"({"format":"tsep-assembly","version":2,"dimension":2,"parts":[]})", {"version 2"});
  expect_bad(R"({"format":"tsep-assembly","dimension":2,"parts":[]})", {"version"});
  expect_bad(R"({"format":"tsep-assembly","version":1,"dimension":4,"parts":[]})",
             {"\"dimension\" must be 2 or 3", "got 4"});
  expect_bad(R"({"format":"tsep-assembly","version":1,"dimension":2.5,"parts":[]})",
             {"\"dimension\""});
  expect_bad(R"({"format":"tsep-assembly","version":1,"parts":[]})", {"\"dimension\""});
  expect_bad(doc(R"({"name":"a","boxes":[[0,0,1,1]]})", 2, R"(,"units":3)"), {"\"units\""});
  expect_bad(doc(R"({"name":"a","boxes":[[0,0,1,1]]})", 2, R"(,"tolerance":-1)"),
             {"\"tolerance\" must be >= 0"});
  expect_bad(doc(R"({"name":"a","boxes":[[0,0,1,1]]})", 2, R"(,"tolerance":"0")"),
             {"\"tolerance\" is not a number"});
  expect_bad(doc(R"({"name":"a","boxes":[[0,0,1,1]]})", 2, R"(,"tolerance":1e999)"),
             {"does not fit a double"});
  expect_bad(R"({"format":"tsep-assembly","version":1,"dimension":2})", {"\"parts\""});
  expect_bad(R"({"format":"tsep-assembly","version":1,"dimension":2,"parts":{}})",
             {"\"parts\" must be an array"});
  expect_bad(doc(""), {"\"parts\" is empty"});
  expect_bad(R"({"format":"tsep-assembly","format":"tsep-assembly"})", {"appears twice"});
}

TEST(AssemblyIo, PartErrorsNameThePart) {
  const std::string ok = R"({"name":"a","boxes":[[0,0,1,1]]})";
  expect_bad(doc(ok + ",3"), {"part 1 must be an object"});
  expect_bad(doc(ok + R"(,{"boxes":[[0,0,1,1]]})"), {"part 1 has no \"name\""});
  expect_bad(doc(ok + R"(,{"name":7,"boxes":[[0,0,1,1]]})"), {"part 1: \"name\" must be a string"});
  expect_bad(doc(ok + R"(,{"name":"","boxes":[[0,0,1,1]]})"), {"part 1: \"name\" is empty"});
  expect_bad(doc(ok + "," + ok), {"part \"a\" (index 1)", "already used by part 0"});
  expect_bad(doc(R"({"name":"a","fixed":1,"boxes":[[0,0,1,1]]})"),
             {"part \"a\": \"fixed\" must be true or false"});
  expect_bad(doc(R"({"name":"a"})"), {"part \"a\": no geometry", "\"polygon\""});
  expect_bad(doc(R"({"name":"a","polgon":{}})"), {"part \"a\": no geometry"});
  expect_bad(doc(R"({"name":"a","boxes":[[0,0,1,1]],"polygons":[]})"),
             {"part \"a\": more than one geometry key"});
  expect_bad(doc(R"({"name":"a","mesh":{}})"),
             {"part \"a\": \"mesh\" is a 3D geometry key", "dimension is 2"});
  expect_bad(doc(R"({"name":"a","polygon":{}})", 3),
             {"part \"a\": \"polygon\" is a 2D geometry key"});
  expect_bad(doc(R"({"name":"a","boxes":[[0,0,1,1]],"boxes":[[2,2,3,3]]})"),
             {"part \"a\": key \"boxes\" appears twice", "parts[0]"});
}

TEST(AssemblyIo, GeometryErrorsNameThePart) {
  auto part = [](const std::string& geometry) { return doc(R"({"name":"g",)" + geometry + "}"); };
  expect_bad(part(R"("polygon":[])"), {"part \"g\": \"polygon\" must be an object"});
  expect_bad(part(R"("polygon":{"holes":[]})"), {"part \"g\": \"polygon\" has no \"outer\""});
  expect_bad(part(R"("polygon":{"outer":[[0,0],[1,0],[0,1]],"hole":[]})"),
             {"part \"g\"", "unknown key \"hole\""});
  expect_bad(part(R"("polygon":{"outer":[[0,0],[1,0],[0,1]],"holes":{}})"),
             {"part \"g\": \"holes\" must be an array"});
  expect_bad(part(R"("polygon":{"outer":{}})"), {"part \"g\": outer ring must be an array"});
  expect_bad(part(R"("polygon":{"outer":[[0,0],[1,0,2],[0,1]]})"),
             {"part \"g\": outer ring vertex 1 must be [x, y]"});
  expect_bad(part(R"("polygon":{"outer":[[0,0],[1,0],[0,"1"]]})"),
             {"part \"g\": y of outer ring vertex 2 is not a number"});
  expect_bad(part(R"("polygon":{"outer":[[0,0],[1,0],[0,1]],"holes":[[[0,0],[1,null]]]})"),
             {"part \"g\": y of hole 0 vertex 1 is not a number"});
  expect_bad(part(R"("polygons":[])"), {"part \"g\": \"polygons\" is empty"});
  expect_bad(part(R"("polygons":[{"outer":[[0,0],[1,0],[0,1]]},{"outer":[[0,0],[1]]}])"),
             {"part \"g\": region 1: outer ring vertex 1 must be [x, y]"});
  expect_bad(part(R"("boxes":[])"), {"part \"g\": \"boxes\" is empty"});
  expect_bad(part(R"("boxes":[[0,0,1]])"), {"part \"g\": box 0 must be [xmin, ymin, xmax, ymax]"});
  expect_bad(part(R"("boxes":[[0,0,1,1],[2,0,2,1]])"),
             {"part \"g\": box 1: xmin must be less than xmax"});
  expect_bad(part(R"("boxes":[[0,3,1,1]])"), {"part \"g\": box 0: ymin must be less than ymax"});
}

TEST(AssemblyIo, HugeNumbersAreCleanErrorsNamingThePart) {
  // 1e400 does not fit a double: the JSON reader stops, and the message still says where.
  expect_bad(doc(R"({"name":"a","boxes":[[0,0,1,1]]},{"name":"big","boxes":[[0,0,1e400,1]]})"),
             {"part \"big\"", "parts[1].boxes[0][2]", "does not fit a double"});
  // The name comes after the geometry: the part is named by its index.
  expect_bad(doc(R"({"polygon":{"outer":[[0,0],[-1e400,0],[0,1]]},"name":"late"})"),
             {"part 0:", "parts[0].polygon.outer[1][0]"});
  // A syntax error inside a part names it too.
  expect_bad(doc(R"({"name":"s","boxes":[[0,0,1,]]})"), {"part \"s\"", "malformed JSON"});
}

TEST(AssemblyIo, ThreeDimensionalErrorsNameThePart) {
  auto part = [](const std::string& geometry) {
    return doc(R"({"name":"m",)" + geometry + "}", 3);
  };
  expect_bad(part(R"("mesh":[])"), {"part \"m\": \"mesh\" must be an object"});
  expect_bad(part(R"("mesh":{"vertices":[[0,0,0]]})"), {"part \"m\"", "no \"triangles\""});
  expect_bad(part(R"("mesh":{"vertices":[[0,0,0]],"triangles":[],"normals":[]})"),
             {"part \"m\"", "unknown key \"normals\""});
  expect_bad(part(R"("mesh":{"vertices":[[0,0]],"triangles":[]})"),
             {"part \"m\": mesh vertex 0 must be [x, y, z]"});
  expect_bad(part(R"("mesh":{"vertices":[[0,0,0],[1,0,0],[0,1,0]],"triangles":[[0,1]]})"),
             {"part \"m\": triangle 0 must be [a, b, c]"});
  expect_bad(part(R"("mesh":{"vertices":[[0,0,0],[1,0,0],[0,1,0]],"triangles":[[0,1,1.5]]})"),
             {"part \"m\": triangle 0: vertex index 1.5 is not an integer"});
  expect_bad(part(R"("mesh":{"vertices":[[0,0,0],[1,0,0],[0,1,0]],"triangles":[[0,1,3]]})"),
             {"part \"m\": triangle 0 refers to vertex 3", "3 vertices"});
  expect_bad(part(R"("mesh":{"vertices":[[0,0,0],[1,0,0],[0,1,0]],"triangles":[[0,-1,2]]})"),
             {"part \"m\": triangle 0 refers to vertex -1"});
  expect_bad(part(R"("boxes":[[0,0,0,1,1]])"),
             {"part \"m\": box 0 must be [xmin, ymin, zmin, xmax, ymax, zmax]"});
  expect_bad(part(R"("convex_pieces":[])"), {"part \"m\": \"convex_pieces\" is empty"});
  expect_bad(part(R"("convex_pieces":[{"points":[]}])"),
             {"part \"m\": convex piece 0 has an unknown key \"points\""});
  expect_bad(part(R"("convex_pieces":[{"vertices":[[0,0,"z"]]}])"),
             {"part \"m\": z of convex piece 0 vertex 0 is not a number"});
}

TEST(AssemblyIo, NamesInMessagesAreQuotedOnOneLine) {
  expect_bad(doc(R"({"name":"two\nlines","boxes":[[0,0,1]]})"), {R"(part "two\nlines": box 0)"});
}

TEST(AssemblyIo, Files) {
  try {
    read_assembly_file("/nonexistent/assembly.json");
    ADD_FAILURE() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_assembly_file("/tmp"), IoError);  // a directory is not a readable file
  const auto dir = std::filesystem::temp_directory_path();
  const std::string good = (dir / "tsep_assembly_io_test_good.json").string();
  const std::string bad = (dir / "tsep_assembly_io_test_bad.json").string();
  std::ofstream(good) << kContractExample;
  std::ofstream(bad) << doc(R"({"name":"x"})");
  EXPECT_EQ(read_assembly_file(good).parts.size(), 2u);
  try {
    read_assembly_file(bad);
    ADD_FAILURE() << "accepted";
  } catch (const BadInputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(bad + ": part \"x\": no geometry", 0), 0u) << m;
  }
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace tsep

namespace tsep {
namespace {

TEST(AssemblyIo, OtherFormatsAreRecognisedByContent) {
  // By content, whatever the suffix: a STEP text goes to the CAD reader (docs/step.md), which
  // rejects a header without data as malformed STEP, or, without libtsep_occt, says that STEP
  // needs it; never a JSON syntax error. An STL text goes to the mesh reader
  // (tests/core/mesh_io_test.cpp), which finds no triangle in an empty solid.
  auto write = [](const std::string& name, const char* text) {
    const std::string path = ::testing::TempDir() + name;
    std::FILE* f = std::fopen(path.c_str(), "w");
    EXPECT_NE(f, nullptr);
    if (f != nullptr) {
      std::fputs(text, f);
      std::fclose(f);
    }
    return path;
  };
  const std::string step = write("tsep_step_header.json", "ISO-10303-21;\nHEADER;\nENDSEC;\n");
  try {
    read_assembly_file(step);
    ADD_FAILURE() << "a STEP header was read as an assembly";
  } catch (const BadInputError& e) {
    EXPECT_NE(std::string(e.what()).find("malformed STEP"), std::string::npos) << e.what();
  } catch (const UnsupportedError& e) {
    EXPECT_NE(std::string(e.what()).find("STEP input needs"), std::string::npos) << e.what();
  }
  const std::string stl = write("tsep_solid.json", "solid cube\nendsolid cube\n");
  try {
    read_assembly_file(stl);
    ADD_FAILURE() << "an empty STL file was read as an assembly";
  } catch (const BadInputError& e) {
    EXPECT_NE(std::string(e.what()).find("tsep_solid.json: the file holds no triangle"),
              std::string::npos)
        << e.what();
  }
  std::remove(step.c_str());
  std::remove(stl.c_str());
}

// Every error is one line (fuzz_assembly_json found both): a part name with a newline, and the
// excerpt of malformed JSON that quotes a string with one, come out escaped.
TEST(AssemblyIo, ErrorMessagesAreOneLine) {
  EXPECT_STREQ(BadInputError("a\nb\r\tc\x01").what(), "a\\nb\\r\\tc\\x01");
  EXPECT_STREQ(IoError(std::string("x\ny")).what(), "x\\ny");
  EXPECT_STREQ(UnsupportedError("\x7f").what(), "\\x7f");
  for (const std::string doc :
       {std::string(R"({"format": "tsep-assembly", "version": 1, "dimension": 2, "parts": [)"
                    R"({"name": "a\nb", "boxes": [[0, 0, 1, 1]]},)"
                    R"({"name": "a\nb", "boxes": [[2, 0, 3, 1]]}]})"),
        std::string("{\"format\": \"tsep-assembly\", \"comment\": \"line\none\" x}")}) {
    try {
      parse_assembly_json(doc);
      ADD_FAILURE() << "accepted";
    } catch (const BadInputError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace tsep
