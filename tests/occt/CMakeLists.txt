# Tests of the OCCT adapter (built with -DTSEP_BUILD_OCCT=ON). tsep_occt_tests links the
# adapter's objects and OCCT (the fixtures build STEP files with OCCT); tsep_occt_plugin_tests
# links neither and loads libtsep_occt.so the way the core does.
set(_cad_data "${PROJECT_SOURCE_DIR}/tests/data/cad")

add_executable(tsep_occt_tests
  cad_fixtures.cpp
  occt_adapter_test.cpp
  occt_real_files_test.cpp
)
target_link_libraries(tsep_occt_tests PRIVATE tsep_occt_objects GTest::gtest_main)
target_compile_definitions(tsep_occt_tests PRIVATE TSEP_CAD_DATA_DIR="${_cad_data}")
tsep_set_warnings(tsep_occt_tests)
gtest_discover_tests(tsep_occt_tests TEST_PREFIX "occt." DISCOVERY_TIMEOUT 60)

add_executable(tsep_occt_plugin_tests occt_plugin_test.cpp)
target_include_directories(tsep_occt_plugin_tests PRIVATE
  "${PROJECT_SOURCE_DIR}/occt_adapter/include" "${PROJECT_SOURCE_DIR}/core/include")
target_link_libraries(tsep_occt_plugin_tests PRIVATE GTest::gtest_main ${CMAKE_DL_LIBS})
target_compile_definitions(tsep_occt_plugin_tests PRIVATE
  TSEP_CAD_DATA_DIR="${_cad_data}" TSEP_OCCT_LIBRARY="$<TARGET_FILE:tsep_occt>")
add_dependencies(tsep_occt_plugin_tests tsep_occt)
tsep_set_warnings(tsep_occt_plugin_tests)
gtest_discover_tests(tsep_occt_plugin_tests TEST_PREFIX "occt." DISCOVERY_TIMEOUT 60)

add_test(NAME occt.exported_symbols
  COMMAND "${CMAKE_COMMAND}" -DLIBRARY=$<TARGET_FILE:tsep_occt> -DONLY=tsep_occt_plugin_v1
          -P "${PROJECT_SOURCE_DIR}/tests/capi/check_exports.cmake")

# The fixtures as files, for the command-line tests (tests/cli).
add_executable(tsep_make_cad_fixture make_cad_fixture.cpp cad_fixtures.cpp)
target_link_libraries(tsep_make_cad_fixture PRIVATE tsep_occt_objects)
tsep_set_warnings(tsep_make_cad_fixture)
