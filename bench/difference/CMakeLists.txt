# 5.3: the difference-constraint engine against the LP facade on random difference systems
# (door tests and unboundedness tests of D-nodes of axis-parallel assemblies).
add_executable(tsep_bench_difference bench_difference.cpp)
target_link_libraries(tsep_bench_difference PRIVATE tsep_core_internal nlohmann_json::nlohmann_json)
tsep_set_warnings(tsep_bench_difference)
