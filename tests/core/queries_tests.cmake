# Tests of the queries.
target_sources(tsep_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/oneshot_2d_test.cpp)
target_sources(tsep_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sequence_2d_test.cpp)
target_sources(tsep_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/difference_constraints_test.cpp)
target_sources(tsep_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/dnode_reduction_test.cpp)
target_sources(tsep_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/subproblems_test.cpp)
target_compile_definitions(tsep_core_tests PRIVATE TSEP_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
target_sources(tsep_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/search_order_test.cpp)
target_sources(tsep_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/dnode_construction_test.cpp)
