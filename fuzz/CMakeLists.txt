# libFuzzer targets (docs/fuzzing.md): one per reader and one for sequences of C ABI calls.
# Clang only: the whole build is instrumented with -fsanitize=fuzzer-no-link (scripts/run_fuzz.sh
# sets it with the sanitizers), and each target links libFuzzer's main with -fsanitize=fuzzer.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TSEP_BUILD_FUZZ needs Clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()
foreach(name IN ITEMS assembly_json puzzle mesh cell)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE tsep_core_internal)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  tsep_set_warnings(fuzz_${name})
endforeach()
add_executable(fuzz_capi fuzz_capi.cpp)
target_link_libraries(fuzz_capi PRIVATE tsep)
target_link_options(fuzz_capi PRIVATE -fsanitize=fuzzer)
tsep_set_warnings(fuzz_capi)
