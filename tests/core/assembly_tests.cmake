# Tests of the assembly model and its JSON formats.
target_sources(tsep_core_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/assembly_io_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/polygon_validate_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/result_io_test.cpp
)
