# Tests of the assembly model and its JSON formats.
target_sources(tsep_core_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/assembly_io_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/polygon_validate_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/result_io_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/puzzle_io_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_io_test.cpp
)
# The puzzle reader tests read tests/data/puzzles/ and gzip their own bad inputs.
target_compile_definitions(tsep_core_tests PRIVATE TSEP_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
target_link_libraries(tsep_core_tests PRIVATE ZLIB::ZLIB)
