// Voxel puzzle readers (docs/puzzles.md): BurrTools .xmpuzzle (gzip or XML) and DESIA .puz, by
// content as read_assembly_file dispatches them. Seeds: tests/data/puzzles.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_common.hpp"
#include "io/puzzle_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  tsep_fuzz::guarded([&] {
    tsep::ReadOptions options;
    switch (tsep::detail::sniff_puzzle_format(bytes)) {
      case tsep::detail::PuzzleFormat::kBurrToolsGzip:
      case tsep::detail::PuzzleFormat::kBurrToolsXml:
        tsep::detail::parse_burrtools(bytes, options);
        break;
      case tsep::detail::PuzzleFormat::kDesia:
        tsep::detail::parse_desia_puz(bytes);
        break;
      case tsep::detail::PuzzleFormat::kNone:
        // The XML reader on its own too, and the gzip reader on any bytes.
        tsep::detail::parse_burrtools_xml(bytes, options);
        break;
    }
  });
  tsep_fuzz::guarded([&] { tsep::detail::gunzip(bytes, 1u << 20); });
  return 0;
}
