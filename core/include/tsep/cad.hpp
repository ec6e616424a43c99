// CAD files (STEP, OCCT BREP) read through libtsep_occt, loaded at run time (docs/step.md).
#pragma once

#include <string>
#include <vector>

#include "tsep/assembly.hpp"
#include "tsep/query.hpp"

namespace tsep {

// Reads a STEP or BREP file (`format`: "STEP" or "BREP", for messages) into a 3D assembly of
// mesh parts in mm with assembly.cad set; the contact tolerance is cad_contact_tolerance of the
// deflection used. UnsupportedError when libtsep_occt cannot be loaded (the message says why);
// the adapter's IoError / BadInputError otherwise.
Assembly read_cad_assembly(const std::string& path, const std::string& format,
                           const ReadOptions& options);

// The contact tolerance of a tessellation with this linear deflection (mm).
double cad_contact_tolerance(double deflection);

// Whether libtsep_occt can be loaded (*available), and its OpenCASCADE version or why not.
std::string cad_adapter_status(bool* available);

// Pairs of parts (indices, a < b) whose B-rep solids overlap by more than the volume, with
// the volume of their common part in mm^3. Empty for an assembly not read from a CAD file.
struct CadPairOverlap {
  int a = -1, b = -1;
  double volume_mm3 = 0.0;
};
std::vector<CadPairOverlap> cad_overlap_volumes(const Assembly& assembly,
                                                double volume_threshold_mm3);

// Where the result's plan leaves each part: the sum of its translations over the plan (and, for
// disassemble, over every plan of the tree, since each group starts where its parent's plan
// left it). Zero for parts that never move; 3D entries (mm).
std::vector<Vec3> plan_offsets(const QueryResult& result, int part_count);

// Writes the CAD file of `assembly` again as STEP with part i translated by offsets[i] (mm).
void write_exploded_cad(const Assembly& assembly, const std::vector<Vec3>& offsets,
                        const std::string& out_path);

}  // namespace tsep
