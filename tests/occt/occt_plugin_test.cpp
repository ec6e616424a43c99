// libtsep_occt.so as the core loads it: dlopen, the one entry point, calls and exceptions
// across the boundary. This executable links no OCCT.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <string>

#include "tsep/error.hpp"
#include "tsep/occt_adapter.hpp"

namespace tsep::occt {
namespace {

const Plugin* load_plugin() {
  static void* handle = dlopen(TSEP_OCCT_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) return nullptr;
  using Entry = const Plugin* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, "tsep_occt_plugin_v1"));
  return entry == nullptr ? nullptr : entry();
}

TEST(OcctPlugin, LoadsAndReadsAStepFile) {
  const Plugin* plugin = load_plugin();
  ASSERT_NE(plugin, nullptr) << dlerror();
  EXPECT_EQ(plugin->abi_version, kPluginAbiVersion);
  ASSERT_NE(plugin->occt_version, nullptr);
  EXPECT_EQ(std::string(plugin->occt_version).rfind("7.", 0), 0u);
  ASSERT_NE(plugin->read_cad_file, nullptr);
  ASSERT_NE(plugin->find_overlaps, nullptr);
  ASSERT_NE(plugin->write_exploded_step, nullptr);
  EXPECT_TRUE(plugin->is_cad_file_content("ISO-10303-21;"));
  EXPECT_FALSE(plugin->is_cad_file_content("{}"));
  const CadModel model =
      plugin->read_cad_file(std::string(TSEP_CAD_DATA_DIR) + "/as1-tu-203.stp", {});
  EXPECT_EQ(model.solids.size(), 18u);
  EXPECT_NE(model.shapes, nullptr);
}

TEST(OcctPlugin, ExceptionsCrossTheBoundary) {
  const Plugin* plugin = load_plugin();
  ASSERT_NE(plugin, nullptr);
  EXPECT_THROW(plugin->read_cad_file("/nonexistent/file.step", {}), IoError);
  EXPECT_THROW(plugin->read_cad_file(std::string(TSEP_CAD_DATA_DIR) + "/README.md", {}),
               BadInputError);
}

}  // namespace
}  // namespace tsep::occt
