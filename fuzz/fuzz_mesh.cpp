// Mesh readers (docs/assembly-format.md, "Mesh files"): STL (ASCII, binary) and OBJ, by content,
// then the assembly they give (one part per object or closed solid). Seeds: fuzz/seeds/mesh.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_common.hpp"
#include "io/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  tsep_fuzz::guarded([&] {
    const tsep::detail::MeshFormat f = tsep::detail::sniff_mesh_format(bytes, bytes.size());
    if (f == tsep::detail::MeshFormat::kNone) return;
    tsep::detail::mesh_file_assembly("fuzz.mesh", bytes, f);
  });
  // Each parser on any bytes, whatever the sniffer says.
  tsep_fuzz::guarded([&] { tsep::detail::parse_stl(bytes); });
  tsep_fuzz::guarded([&] { tsep::detail::parse_obj(bytes); });
  return 0;
}
