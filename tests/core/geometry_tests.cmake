# Tests of the geometry and the pairwise configuration spaces.
target_sources(tsep_core_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/convex_pieces_2d_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pair_space_2d_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/floorgraph_2d_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pair_space_3d_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pair_space_3d_tolerance_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/floorgraph_3d_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lazy_obstacle_3d_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bsp_decomposition_3d_test.cpp)
