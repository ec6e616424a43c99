# 6.3.4: D-node reduction by construction (3.4.4.2), Tables 6.5 and 6.6, on random placements
# of boxes, triangles and octagons.
add_executable(tsep_bench_construction bench_construction.cpp)
target_link_libraries(tsep_bench_construction PRIVATE tsep_core_internal
                      nlohmann_json::nlohmann_json)
tsep_set_warnings(tsep_bench_construction)
