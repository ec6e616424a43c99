# Table 6.1: new (Table 4.1) against simple (4.1.2) unboundedness test on random cells.
# random_cells.hpp is header only and also used by tests/core/unbounded_random_test.cpp.
add_executable(tsep_bench_unboundedness bench_unboundedness.cpp)
target_include_directories(tsep_bench_unboundedness PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tsep_bench_unboundedness PRIVATE tsep::core nlohmann_json::nlohmann_json)
tsep_set_warnings(tsep_bench_unboundedness)
