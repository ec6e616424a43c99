# libtsep_occt: the OpenCASCADE adapter (STEP/BREP reading, tessellation, overlaps, exploded
# STEP). Loaded at run time by the core through its one exported symbol, tsep_occt_plugin_v1;
# it does not link tsep_core and uses only the core's header-only structs (tsep/assembly.hpp,
# tsep/error.hpp). OCCT stays inside src/.
include(GNUInstallDirs)

# No version in find_package: OCCT's version file demands an exact match (TOOLCHAIN.md).
find_package(OpenCASCADE REQUIRED CONFIG COMPONENTS FoundationClasses ModelingData
             ModelingAlgorithms Visualization ApplicationFramework DataExchange)
# The toolkits by name: ${OpenCASCADE_LIBRARIES} lists Draw toolkits Debian does not install.
# TKPrim is for the tests' fixtures (boxes, cylinders), which get it through this target.
set(_tsep_occt_toolkits TKXDESTEP TKSTEP TKSTEPBase TKXSBase TKXCAF TKVCAF TKLCAF TKCAF TKCDF
    TKMesh TKBO TKPrim TKTopAlgo TKGeomAlgo TKBRep TKGeomBase TKG3d TKG2d TKMath TKernel)

# The code once, as objects: linked into the shared library (which exports only the plugin) and
# directly into the tests (which call the C++ functions).
add_library(tsep_occt_objects OBJECT
  src/occt_reader.cpp
  src/occt_tessellate.cpp
  src/occt_overlaps.cpp
  src/occt_explode.cpp
  src/occt_plugin.cpp
)
target_include_directories(tsep_occt_objects
  PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include" "${PROJECT_SOURCE_DIR}/core/include")
# The TK targets carry no include directory; SYSTEM keeps OCCT's warnings out of ours.
target_include_directories(tsep_occt_objects SYSTEM PUBLIC "${OpenCASCADE_INCLUDE_DIR}")
target_link_libraries(tsep_occt_objects PUBLIC ${_tsep_occt_toolkits})
set_target_properties(tsep_occt_objects PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
tsep_set_warnings(tsep_occt_objects)

add_library(tsep_occt SHARED)
target_link_libraries(tsep_occt PRIVATE tsep_occt_objects)
# SONAME libtsep_occt.so.1: the plugin ABI (tsep_occt_plugin_v1) is private to one tsep build,
# but the core looks for this file name next to libtsep (core/src/io/cad_io.cpp).
set_target_properties(tsep_occt PROPERTIES
  OUTPUT_NAME tsep_occt
  SOVERSION 1
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/libtsep_occt.map")
# Visibility does not hide libstdc++'s weak template instantiations: the version script keeps
# the export table to the entry point.
target_link_options(tsep_occt PRIVATE
  "LINKER:--exclude-libs,ALL"
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/libtsep_occt.map"
  "LINKER:--no-undefined")

install(TARGETS tsep_occt LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT occt)
