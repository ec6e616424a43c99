cmake_minimum_required(VERSION 3.20)
project(tsep VERSION 0.1.0 DESCRIPTION "Exact separability of assemblies by translations"
        LANGUAGES C CXX)

option(TSEP_BUILD_OCCT "Build the OpenCASCADE adapter libtsep_occt (STEP/BREP input)" ON)
option(TSEP_BUILD_CLI "Build the tsep command" ON)
option(TSEP_BUILD_TESTS "Build the tests" ON)
option(TSEP_BUILD_BENCH "Build the benchmarks" ON)
option(TSEP_BUILD_PLUGIN "Install the FreeCAD workbench" OFF)

# ABI major: the SONAME of libtsep. Bump only on an incompatible change of tsep.h.
set(TSEP_ABI_VERSION 1)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TsepWarnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GLPK 5.0 REQUIRED)
find_package(GMP REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(ZLIB REQUIRED)  # BurrTools .xmpuzzle files are gzip-compressed (core/src/io/puzzle_io.cpp)
# CGAL 5.5 is header-only here (Boost headers suffice); it adds GMP/MPFR and -frounding-math.
# Only the geometry .cpp files include it.
find_package(CGAL 5.5 REQUIRED)

configure_file(cmake/version.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/tsep/version.hpp" @ONLY)

add_subdirectory(core)
if(TSEP_BUILD_OCCT)
  add_subdirectory(occt_adapter)
endif()
add_subdirectory(capi)
if(TSEP_BUILD_CLI)
  find_package(CLI11 2.1 REQUIRED CONFIG)
  add_subdirectory(cli)
endif()
if(TSEP_BUILD_TESTS)
  enable_testing()
  find_package(GTest 1.12 REQUIRED CONFIG)
  add_subdirectory(tests)
endif()
if(TSEP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
