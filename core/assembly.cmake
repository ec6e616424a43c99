# Sources of the assembly model and its JSON formats.
target_sources(tsep_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/io_util.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/assembly_io.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/result_io.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/geometry/polygon_validate.cpp
)
