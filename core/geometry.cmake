# Sources of the 2D/3D geometry and the pairwise configuration spaces (CGAL lives here).
# convex_pieces_2d.cpp is the only CGAL translation unit of the 2D pipeline; pair_space_2d.cpp
# works in exact rationals (GMP) and includes no CGAL.
target_sources(tsep_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/src/geometry/convex_pieces_2d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/cspace/pair_space_2d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/cspace/floorgraph_2d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/geometry/convex_pieces_3d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/geometry/mesh_self_intersection_3d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/geometry/bsp_decomposition_3d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/cspace/pair_space_3d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/cspace/floorgraph_3d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/cspace/separate_3d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/cspace/lazy_obstacle_3d.cpp)
