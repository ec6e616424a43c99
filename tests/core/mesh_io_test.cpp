// The mesh file readers (core/src/io/mesh_io.cpp, docs/assembly-format.md "Mesh files"): STL
// (ASCII, binary) and OBJ become 3D assemblies with the documented parts and names; tsep-assembly
// parts may take their mesh from such a file, placed by a rotation and a translation; bad files
// get a one-line error naming the line.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/convex_pieces_3d.hpp"
#include "io/mesh_io.hpp"
#include "tsep/assembly.hpp"
#include "tsep/error.hpp"

namespace tsep {
namespace {

// A folder in the temporary directory, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("tsep_mesh_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string p = (path_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }

 private:
  std::filesystem::path path_;
};

// The 12 outward triangles of the box [x0, x0 + s]^3 (corners as doubles).
std::vector<std::array<Vec3, 3>> cube_triangles(double x0, double s = 1.0) {
  auto c = [&](int i) { return Vec3{x0 + (i & 1 ? s : 0), i & 2 ? s : 0, i & 4 ? s : 0}; };
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  std::vector<std::array<Vec3, 3>> out;
  for (const auto& q : quads) {
    out.push_back({c(q[0]), c(q[1]), c(q[2])});
    out.push_back({c(q[0]), c(q[2]), c(q[3])});
  }
  return out;
}

std::string ascii_solid(const std::string& name, double x0) {
  std::ostringstream s;
  s << "solid " << name << "\n";
  for (const auto& t : cube_triangles(x0)) {
    s << "  facet normal 0 0 0\n    outer loop\n";
    for (const Vec3& v : t) s << "      vertex " << v.x << " " << v.y << " " << v.z << "\n";
    s << "    endloop\n  endfacet\n";
  }
  s << "endsolid " << name << "\n";
  return s.str();
}

std::string binary_stl(const std::vector<std::array<Vec3, 3>>& tris, const std::string& header) {
  std::string out(80, ' ');
  std::memcpy(out.data(), header.data(), std::min<std::size_t>(header.size(), 80));
  auto u32 = [&](std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xFF));
  };
  auto f32 = [&](float f) {
    std::uint32_t v;
    std::memcpy(&v, &f, 4);
    u32(v);
  };
  u32(static_cast<std::uint32_t>(tris.size()));
  for (const auto& t : tris) {
    for (int k = 0; k < 3; ++k) f32(0);
    for (const Vec3& v : t) {
      f32(static_cast<float>(v.x));
      f32(static_cast<float>(v.y));
      f32(static_cast<float>(v.z));
    }
    out.push_back(0);
    out.push_back(0);
  }
  return out;
}

// Every part's mesh passes the 3D mesh checks, and the volumes are as given.
void expect_solids(const Assembly& a, const std::vector<double>& volumes) {
  ASSERT_EQ(a.parts.size(), volumes.size());
  for (std::size_t i = 0; i < volumes.size(); ++i) {
    detail::validate_part_3d(a.parts[i]);
    detail::Q total = 0;
    for (const auto& p : detail::convex_pieces_3d(a.parts[i])) total += detail::volume_3d(p);
    EXPECT_EQ(detail::to_double(total), volumes[i]) << a.parts[i].name;
  }
}

std::string error_of(const std::string& path) {
  try {
    read_assembly_file(path);
  } catch (const BadInputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(MeshFiles, AsciiStlSolidsArePartsWithRepeatedNamesNumbered) {
  TempDir dir;
  const std::string path =
      dir.write("pair.stl", ascii_solid("cube", 0) + ascii_solid("cube", 1) + ascii_solid("", 3));
  FileFormat format = FileFormat::kTsepAssembly;
  const Assembly a = read_assembly_file(path, ReadOptions{}, &format);
  EXPECT_EQ(format, FileFormat::kStl);
  EXPECT_EQ(a.dimension, 3);
  EXPECT_EQ(a.units, "mm");
  ASSERT_EQ(a.parts.size(), 3u);
  EXPECT_EQ(a.parts[0].name, "cube");
  EXPECT_EQ(a.parts[1].name, "cube#2");
  EXPECT_EQ(a.parts[2].name, "pair#3");            // unnamed solid: the file's stem and its place
  EXPECT_EQ(a.parts[0].mesh.vertices.size(), 8u);  // corners merged
  EXPECT_EQ(a.parts[0].mesh.triangles.size(), 12u);
  expect_solids(a, {1, 1, 1});
}

TEST(MeshFiles, BinaryStlOfOneMeshIsSplitIntoItsSolids) {
  TempDir dir;
  std::vector<std::array<Vec3, 3>> tris = cube_triangles(0);
  for (const auto& t : cube_triangles(2, 2)) tris.push_back(t);
  // The header starts like an ASCII file; the size decides.
  const std::string path = dir.write("two.stl", binary_stl(tris, "solid two cubes"));
  FileFormat format = FileFormat::kTsepAssembly;
  const Assembly a = read_assembly_file(path, ReadOptions{}, &format);
  EXPECT_EQ(format, FileFormat::kStl);
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_EQ(a.parts[0].name, "two#1");
  EXPECT_EQ(a.parts[1].name, "two#2");
  expect_solids(a, {1, 8});
}

TEST(MeshFiles, ACavityStaysWithTheSolidAroundIt) {
  TempDir dir;
  std::vector<std::array<Vec3, 3>> tris = cube_triangles(0, 4);
  for (auto t : cube_triangles(1, 1)) {  // inward: a cavity
    for (Vec3& v : t) {
      v.y += 1;
      v.z += 1;
    }
    std::swap(t[1], t[2]);
    tris.push_back(t);
  }
  for (const auto& t : cube_triangles(6)) tris.push_back(t);
  const Assembly a = read_assembly_file(dir.write("hollow.stl", binary_stl(tris, "")));
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_EQ(a.parts[0].mesh.triangles.size(), 24u);
  expect_solids(a, {63, 1});
}

TEST(MeshFiles, ObjObjectsQuadsAndRelativeIndices) {
  TempDir dir;
  // A unit cube written with quads, texture/normal references and negative indices, then a
  // tetrahedron, each its own object; a comment, a material and a line element are ignored.
  const std::string obj =
      "# two objects\nmtllib parts.mtl\no box\n"
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\nvn 0 0 1\n"
      "usemtl steel\n"
      "f 1//1 5//1 7//1 3//1\nf 2/1/1 4/1/1 8/1/1 6/1/1\nf 1 2 6 5\nf 3 7 8 4\nf 1 3 4 2\n"
      "f -4 -3 -1 -2\nl 1 8\n"
      "o tip\nv 3 0 0\nv 4 0 0\nv 3 1 0\nv 3 0 1\nf 9 11 10\nf 9 10 12\nf 9 12 11\nf 10 11 12\n";
  FileFormat format = FileFormat::kTsepAssembly;
  const Assembly a = read_assembly_file(dir.write("pair.obj", obj), ReadOptions{}, &format);
  EXPECT_EQ(format, FileFormat::kObj);
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_EQ(a.parts[0].name, "box");
  EXPECT_EQ(a.parts[1].name, "tip");
  EXPECT_EQ(a.parts[0].mesh.triangles.size(), 12u);
  EXPECT_EQ(a.parts[1].mesh.vertices.size(), 4u);  // the object's own vertices only
  expect_solids(a, {1, 1.0 / 6});
}

TEST(MeshFiles, ObjGroupsNameThePartsWhenThereIsNoObject) {
  TempDir dir;
  std::string obj = "g left\n";
  int base = 0;
  for (int k = 0; k < 2; ++k) {
    if (k == 1) obj += "g right\n";
    for (const auto& t : cube_triangles(2.0 * k)) {
      for (const Vec3& v : t)
        obj += "v " + std::to_string(v.x) + " " + std::to_string(v.y) + " " + std::to_string(v.z) +
               "\n";
      obj += "f " + std::to_string(base + 1) + " " + std::to_string(base + 2) + " " +
             std::to_string(base + 3) + "\n";
      base += 3;
    }
  }
  const Assembly a = read_assembly_file(dir.write("g.obj", obj));
  ASSERT_EQ(a.parts.size(), 2u);
  EXPECT_EQ(a.parts[0].name, "left");
  EXPECT_EQ(a.parts[1].name, "right");
  expect_solids(a, {1, 1});
}

TEST(MeshFiles, BadFilesNameTheLine) {
  TempDir dir;
  std::string cut = ascii_solid("c", 0);
  cut.resize(cut.size() / 2);
  cut.resize(cut.rfind('\n') + 1);
  EXPECT_NE(error_of(dir.write("cut.stl", cut)).find("the file ends inside solid \"c\""),
            std::string::npos);
  EXPECT_NE(error_of(dir.write("nan.stl",
                               "solid x\nfacet normal 0 0 1\nouter loop\n"
                               "vertex 0 0 nan\n"))
                .find("STL line 4: \"nan\" is not finite"),
            std::string::npos);
  EXPECT_NE(error_of(dir.write("word.stl",
                               "solid x\nfacet normal 0 0 1\nouter loop\n"
                               "vertex 0 zero 0\n"))
                .find("STL line 4: \"zero\" is not a number"),
            std::string::npos);
  EXPECT_NE(error_of(dir.write("four.stl",
                               "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                               "vertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\n"))
                .find("STL line 7: a facet has three vertices"),
            std::string::npos);
  EXPECT_NE(error_of(dir.write("ref.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"))
                .find("OBJ line 4: vertex 9 is not defined (3 vertices so far)"),
            std::string::npos);
  EXPECT_NE(error_of(dir.write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n"))
                .find("OBJ line 4: \"0\" is not a vertex reference"),
            std::string::npos);
  EXPECT_NE(error_of(dir.write("curve.obj", "v 0 0 0\ncstype bspline\n")).find("free-form"),
            std::string::npos);
  // An L-shaped hexagon as one face: a fan would cover the notch.
  EXPECT_NE(error_of(dir.write("l.obj",
                               "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\n"
                               "f 1 2 3 4 5 6\n"))
                .find("OBJ line 7: a face of 6 vertices is not convex"),
            std::string::npos);
  EXPECT_NE(error_of(dir.write("empty.obj", "v 0 0 0\nv 1 0 0\n")).find("holds no triangle"),
            std::string::npos);
}

TEST(MeshFiles, AssemblyPartsFromMeshFilesArePlaced) {
  TempDir dir;
  dir.write("cube.stl", ascii_solid("unit", 0));
  dir.write("two.obj",
            "o a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
            "o b\nv 5 0 0\nv 6 0 0\nv 5 1 0\nv 5 0 1\nf 5 7 6\nf 5 6 8\nf 5 8 7\nf 6 7 8\n");
  const std::string doc = R"({"format": "tsep-assembly", "version": 1, "dimension": 3, "parts": [
    {"name": "base", "fixed": true, "mesh_file": "cube.stl"},
    {"name": "turned", "mesh_file": {"path": "cube.stl", "scale": 2,
      "rotation": [[0, -1, 0], [1, 0, 0], [0, 0, 1]], "translation": [10, 0, 0]}},
    {"name": "only b", "mesh_file": {"path": "two.obj", "object": "b"}}]})";
  const Assembly a = read_assembly_file(dir.write("asm.json", doc));
  ASSERT_EQ(a.parts.size(), 3u);
  EXPECT_EQ(a.parts[0].mesh.vertices.size(), 8u);
  // (x, y, z) -> (-2y + 10, 2x, 2z): the box [8, 10] x [0, 2] x [0, 2].
  double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
  for (const Vec3& v : a.parts[1].mesh.vertices) {
    const double c[3] = {v.x, v.y, v.z};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], c[k]);
      hi[k] = std::max(hi[k], c[k]);
    }
  }
  EXPECT_EQ(lo[0], 8);
  EXPECT_EQ(hi[0], 10);
  EXPECT_EQ(lo[1], 0);
  EXPECT_EQ(hi[1], 2);
  EXPECT_EQ(hi[2], 2);
  expect_solids(a, {1, 8, 1.0 / 6});
  EXPECT_EQ(a.parts[2].mesh.vertices[0].x, 5);

  auto error_with = [&](const std::string& part) {
    const std::string text = R"({"format": "tsep-assembly", "version": 1, "dimension": 3,
      "parts": [)" + part + "]}";
    return error_of(dir.write("bad.json", text));
  };
  EXPECT_NE(
      error_with(R"({"name": "m", "mesh_file": {"path": "cube.stl",
                "rotation": [[-1, 0, 0], [0, 1, 0], [0, 0, 1]]}})")
          .find("part \"m\": \"rotation\" is not a rotation matrix (determinant -1: a mirror)"),
      std::string::npos);
  EXPECT_NE(error_with(R"({"name": "m", "mesh_file": {"path": "cube.stl",
                "rotation": [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]]}})")
                .find("rows not orthonormal"),
            std::string::npos);
  EXPECT_NE(error_with(R"({"name": "m", "mesh_file": {"path": "two.obj", "object": "c"}})")
                .find("has no object \"c\" (it has \"a\", \"b\")"),
            std::string::npos);
  EXPECT_NE(error_with(R"({"name": "m", "mesh_file": {"path": "asm.json"}})")
                .find("not an STL or OBJ mesh file"),
            std::string::npos);
  EXPECT_NE(
      error_with(R"({"name": "m", "mesh_file": 3})").find("part \"m\": \"mesh_file\" must be"),
      std::string::npos);
  EXPECT_THROW(error_with(R"({"name": "m", "mesh_file": "missing.stl"})"), IoError);
}

}  // namespace
}  // namespace tsep
