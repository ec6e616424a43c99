// Readers of voxel puzzle files (docs/puzzles.md): BurrTools .xmpuzzle (gzip-compressed XML,
// also read uncompressed) and DESIA .puz (a label grid). Both give a 3D assembly whose parts are
// unions of unit boxes at their assembled positions. Internal: read_assembly_file dispatches here
// by content, and the tests call the pieces directly.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tsep/assembly.hpp"

namespace tsep::detail {

// Limits on what a puzzle file may ask for; beyond them it is bad input, not an allocation.
inline constexpr std::int64_t kMaxPuzzleVoxels = 1'000'000;  // grid cells of one shape/grid
inline constexpr std::size_t kMaxGunzipBytes = 256u << 20;   // decompressed .xmpuzzle
inline constexpr std::int64_t kMaxPuzzlePieces = 100'000;    // pieces of one problem

enum class PuzzleFormat {
  kNone,           // none of these: JSON or another reader
  kBurrToolsGzip,  // gzip magic 1f 8b
  kBurrToolsXml,   // uncompressed XML (first non-blank byte '<')
  kDesia,          // text starting with three integers
};

// The format by content (CONTRACT.md section 3), never by suffix.
PuzzleFormat sniff_puzzle_format(std::string_view bytes);

// The decompressed bytes of gzip data (one or more members; bytes after the last member that are
// not another member are ignored, as gzip does). BadInputError when the data are truncated or
// corrupt or decompress to more than max_bytes.
std::string gunzip(std::string_view data, std::size_t max_bytes = kMaxGunzipBytes);

// A BurrTools puzzle, gzip-compressed or plain XML: problem options.problem, its stored solution
// options.solution. BadInputError (malformed data, an index out of range, no stored solution,
// limits), UnsupportedError (a grid other than cubes).
Assembly parse_burrtools(std::string_view bytes, const ReadOptions& options);

// The same from the XML text.
Assembly parse_burrtools_xml(std::string_view xml, const ReadOptions& options);

// A DESIA .puz file: "nx ny nz", then nx*ny*nz labels, x fastest, then y, then z; 0 is empty.
// One part per label, in increasing label order, named "piece <label>".
Assembly parse_desia_puz(std::string_view text);

// Exact decomposition of a set of unit voxels (cell [x,x+1]x[y,y+1]x[z,z+1] for each entry) into
// disjoint boxes: runs along x, merged along y when the runs agree, then along z when the
// rectangles agree. Duplicates are ignored. Deterministic (sorted by z, y, x of the min corner).
std::vector<Box3> voxels_to_boxes(std::vector<std::array<std::int64_t, 3>> voxels);

// BurrTools' cube orientations (its transformation numbers): entry t maps a voxel v to R_t v,
// where row r of R_t is sign * unit vector of axis |a| - 1 for a = kBurrToolsRotations[t][r].
// 0..23 are the rotations, 24..47 the mirror images R_{t-24} diag(-1, 1, 1).
extern const std::array<std::array<int, 3>, 48> kBurrToolsRotations;

}  // namespace tsep::detail
