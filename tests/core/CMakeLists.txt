add_executable(tsep_core_tests
  rational_test.cpp
  linear_program_test.cpp
  unbounded_test.cpp
  unbounded_random_test.cpp
  cell_io_test.cpp
)
target_link_libraries(tsep_core_tests PRIVATE tsep_core_internal GTest::gtest_main
                      nlohmann_json::nlohmann_json)
tsep_set_warnings(tsep_core_tests)
include(${CMAKE_CURRENT_SOURCE_DIR}/assembly_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/geometry_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/queries_tests.cmake)
gtest_discover_tests(tsep_core_tests DISCOVERY_TIMEOUT 60)
