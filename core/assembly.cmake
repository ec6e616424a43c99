# Sources of the assembly model, its JSON formats and the voxel puzzle readers (BurrTools,
# DESIA; zlib for the gzip of .xmpuzzle).
target_sources(tsep_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/io_util.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/assembly_io.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/puzzle_io.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/result_io.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/geometry/polygon_validate.cpp
)
target_link_libraries(tsep_core PRIVATE ZLIB::ZLIB)
