# 3D floorgraphs (issue 5, item 2): per pair of a 3D assembly its pieces, facets, cells and the
# time to build them, with the partition alone (no growing, no pruning) as the baseline.
add_executable(tsep_bench_floorgraph_3d bench_floorgraph_3d.cpp)
target_link_libraries(tsep_bench_floorgraph_3d PRIVATE tsep_core_internal)
tsep_set_warnings(tsep_bench_floorgraph_3d)
