// Readers of triangle-mesh files (docs/assembly-format.md, "Mesh files"): STL (ASCII and binary)
// and Wavefront OBJ. No OpenCASCADE: a mesh file is read by the core itself.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "tsep/assembly.hpp"

namespace tsep::detail {

enum class MeshFormat { kNone, kStl, kObj };

// By content: a binary STL (an 80-byte header and a triangle count whose 50-byte records fill the
// rest of the file exactly, whatever the header says), an ASCII STL ("solid" and then "facet" or
// "endsolid"), or an OBJ file (its first statement after comments is one of OBJ's: v, vt, vn,
// f, o, g, s, mtllib, usemtl). `bytes` is the whole file or its head; `file_size` the size of the
// whole file.
MeshFormat sniff_mesh_format(std::string_view bytes, std::size_t file_size);

// One named block of a mesh file: an STL "solid" or an OBJ object ("o", or "g" in a file without
// "o"). Vertices at equal coordinates are merged (STL repeats them per triangle); triangles that
// become degenerate by the merge (two equal corners) are dropped.
struct MeshObject {
  std::string name;  // as written; may be empty
  Mesh3 mesh;
};

// Parse errors are BadInputError naming the line (ASCII) or the triangle (binary STL).
std::vector<MeshObject> parse_stl(std::string_view bytes);
std::vector<MeshObject> parse_obj(std::string_view text);

// The closed solids of one mesh: its connected components (triangles sharing a vertex), each
// outward one with the inward ones (cavities, negative volume) whose bounding box lies in its
// box, the smallest such, in the order of their first triangles. A mesh of one component is
// returned as it is. Components that are neither (zero volume) stay alone: the part checks
// name them.
std::vector<Mesh3> split_solids(const Mesh3& mesh);

// The assembly of a mesh file (docs/assembly-format.md): a file of several non-empty objects
// gives one part per object (its name; repeated names get "#2", "#3", ...); a file of one object
// gives one part per closed solid of it, named "<name>#1", "<name>#2", ... (the object's name or
// else the file's stem), or one part named so when it is one solid. Units "mm", tolerance 0.
Assembly mesh_file_assembly(const std::string& path, std::string_view bytes, MeshFormat format);

// The objects with triangles of a mesh file; IoError when it cannot be read, BadInputError (with
// the path) when it is not an STL or OBJ file, is malformed or holds no triangle.
std::vector<MeshObject> read_mesh_objects(const std::string& path);

}  // namespace tsep::detail
