# tsep_core: the algorithms (no OCCT, no FreeCAD). Static and position independent; linked into
# libtsep (capi/), the tests and the benchmarks. GLPK, GMP stay inside its .cpp files.
add_library(tsep_core STATIC
  src/exact/rational.cpp
  src/exact/exact_simplex.cpp
  src/lp/linear_program.cpp
  src/unbounded/unbounded.cpp
  src/unbounded/cell.cpp
  src/unbounded/double_direction.cpp
  src/io/cell_io.cpp
)
add_library(tsep::core ALIAS tsep_core)
target_include_directories(tsep_core
  PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include" "${PROJECT_BINARY_DIR}/generated"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(tsep_core PUBLIC Eigen3::Eigen PRIVATE GLPK::GLPK GMP::GMPXX
                      nlohmann_json::nlohmann_json CGAL::CGAL)
tsep_set_warnings(tsep_core)

# Module source lists, one file per concern (they add to tsep_core with target_sources).
include(${CMAKE_CURRENT_SOURCE_DIR}/assembly.cmake)   # assembly model, tsep-assembly / tsep-result JSON (io/)
include(${CMAKE_CURRENT_SOURCE_DIR}/geometry.cmake)   # polygons, convex decomposition, pairwise C-space (geometry/, cspace/)
include(${CMAKE_CURRENT_SOURCE_DIR}/queries.cmake)    # one-shot queries (oneshot/), plans and verification (plan/)

# Internal headers (src/) for white-box tests of the LP facade and the exact module.
add_library(tsep_core_internal INTERFACE)
target_include_directories(tsep_core_internal INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(tsep_core_internal INTERFACE tsep_core GMP::GMPXX)
