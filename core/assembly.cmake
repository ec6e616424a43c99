# Sources of the assembly model, its JSON formats and the voxel puzzle readers (BurrTools,
# DESIA; zlib for the gzip of .xmpuzzle).
target_sources(tsep_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/io_util.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/assembly_io.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/puzzle_io.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/mesh_io.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/result_io.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/geometry/polygon_validate.cpp
)
target_link_libraries(tsep_core PRIVATE ZLIB::ZLIB)

# CAD files through libtsep_occt, loaded at run time (io/cad_io.cpp): only the adapter's
# plain-data header is needed here, never OpenCASCADE.
include(GNUInstallDirs)
target_sources(tsep_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/io/cad_io.cpp)
target_include_directories(tsep_core PRIVATE "${PROJECT_SOURCE_DIR}/occt_adapter/include")
target_link_libraries(tsep_core PRIVATE ${CMAKE_DL_LIBS})
set(_tsep_cad_defs "TSEP_OCCT_INSTALL_PATH=\"${CMAKE_INSTALL_FULL_LIBDIR}/libtsep_occt.so.1\"")
if(TSEP_BUILD_OCCT)
  # Only for the library as built (in the build tree): an installed or packaged copy looks
  # next to itself, never in the tree it was built in.
  list(APPEND _tsep_cad_defs "TSEP_OCCT_BUILD_PATH=\"$<TARGET_FILE:tsep_occt>\""
                             "TSEP_BUILD_TREE=\"${PROJECT_BINARY_DIR}/\"")
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/io/cad_io.cpp PROPERTIES
                            COMPILE_DEFINITIONS "${_tsep_cad_defs}")
