// Cell files of `tsep unbounded` (CONTRACT.md section 2, docs/unboundedness.md):
// parse_cell_json on any bytes. Seeds: examples/cells.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.hpp"
#include "tsep/cell_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tsep_fuzz::guarded([&] { tsep::parse_cell_json(text); });
  return 0;
}
