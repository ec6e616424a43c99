// tsep-assembly JSON (docs/assembly-format.md): parse_assembly_json, then normalize_assembly, on
// any bytes. Seeds: examples/2d, examples/3d.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.hpp"
#include "tsep/assembly.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tsep_fuzz::guarded([&] {
    tsep::Assembly a = tsep::parse_assembly_json(text);
    tsep::normalize_assembly(a);
  });
  return 0;
}
