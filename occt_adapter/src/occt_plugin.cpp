// The entry point of libtsep_occt.so for dynamic loading: the one exported symbol.
#include <Standard_Version.hxx>

#include "tsep/occt_adapter.hpp"

extern "C" const tsep::occt::Plugin* tsep_occt_plugin_v1() {
  static const tsep::occt::Plugin plugin = [] {
    tsep::occt::Plugin p;
    p.abi_version = tsep::occt::kPluginAbiVersion;
    p.occt_version = OCC_VERSION_COMPLETE;
    p.read_cad_file = &tsep::occt::read_cad_file;
    p.is_cad_file_content = &tsep::occt::is_cad_file_content;
    p.find_overlaps = &tsep::occt::find_overlaps;
    p.write_exploded_step = &tsep::occt::write_exploded_step;
    return p;
  }();
  return &plugin;
}
