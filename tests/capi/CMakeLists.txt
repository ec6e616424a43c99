# C ABI tests: they link only libtsep (and GoogleTest) and include only tsep.h.
find_package(Threads REQUIRED)

add_executable(tsep_capi_tests capi_test.cpp)
target_link_libraries(tsep_capi_tests PRIVATE tsep::tsep GTest::gtest_main Threads::Threads)
target_compile_definitions(tsep_capi_tests PRIVATE
  TSEP_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  TSEP_PUZZLES_DIR="${PROJECT_SOURCE_DIR}/tests/data/puzzles")
if(TSEP_BUILD_OCCT)
  # STEP and BREP through libtsep_occt, loaded by libtsep at run time (docs/step.md).
  target_compile_definitions(tsep_capi_tests PRIVATE
    TSEP_CAD_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/cad")
  add_dependencies(tsep_capi_tests tsep_occt)
endif()
tsep_set_warnings(tsep_capi_tests)
gtest_discover_tests(tsep_capi_tests TEST_PREFIX "capi." DISCOVERY_TIMEOUT 60)

# tsep.h as strict C99, warnings as errors; running it exercises a C client.
add_executable(tsep_capi_headertest headertest.c)
set_target_properties(tsep_capi_headertest PROPERTIES
  C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(tsep_capi_headertest PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(tsep_capi_headertest PRIVATE tsep::tsep)
add_test(NAME capi.headertest COMMAND tsep_capi_headertest)

# Only tsep_* may be exported from libtsep (visibility, version script, --exclude-libs).
add_test(NAME capi.exported_symbols
  COMMAND "${CMAKE_COMMAND}" -DLIBRARY=$<TARGET_FILE:tsep>
          -P "${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake")
