cmake_minimum_required(VERSION 3.20)
project(tsep VERSION 0.1.0 DESCRIPTION "Exact separability of assemblies by translations"
        LANGUAGES C CXX)

option(TSEP_BUILD_OCCT "Build the OpenCASCADE adapter libtsep_occt (STEP/BREP input)" ON)
option(TSEP_BUILD_CLI "Build the tsep command" ON)
option(TSEP_BUILD_TESTS "Build the tests" ON)
option(TSEP_BUILD_BENCH "Build the benchmarks" ON)
option(TSEP_BUILD_PLUGIN "Install the FreeCAD workbench" OFF)
option(TSEP_BUILD_FUZZ "Build the libFuzzer targets (Clang; scripts/run_fuzz.sh, docs/fuzzing.md)" OFF)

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

# Install components (and Debian packages): main (libtsep, the command, headers, CMake and
# pkg-config files, docs) and occt (libtsep_occt, which needs OpenCASCADE; loaded only for STEP
# and BREP files, so a client passing meshes never needs it).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME main)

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
# The installed package: the CMake config (find_package(tsep), target tsep::tsep), a pkg-config
# file, the docs, and Debian packages of it (cpack -G DEB).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(TSEP_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/tsep")
install(EXPORT tsepTargets NAMESPACE tsep:: DESTINATION "${TSEP_CMAKE_DIR}")
configure_package_config_file(cmake/tsepConfig.cmake.in
  "${PROJECT_BINARY_DIR}/generated/tsepConfig.cmake" INSTALL_DESTINATION "${TSEP_CMAKE_DIR}")
# Minor versions add to the ABI; a new major (SONAME) breaks it.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/generated/tsepConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/generated/tsepConfig.cmake"
              "${PROJECT_BINARY_DIR}/generated/tsepConfigVersion.cmake"
        DESTINATION "${TSEP_CMAKE_DIR}")
# ${pcfiledir} up to the prefix: one level per component of <libdir>/pkgconfig.
string(REGEX REPLACE "[^/]+" ".." TSEP_PC_UP "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
configure_file(cmake/tsep.pc.in "${PROJECT_BINARY_DIR}/generated/tsep.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/generated/tsep.pc"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
# The Python package (ctypes over libtsep): in Debian's path for packages of every Python 3
# (/usr/lib/python3/dist-packages), from where it finds libtsep in <prefix>/lib.
set(TSEP_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where the Python package tsep is installed, relative to the prefix")
install(DIRECTORY python/tsep DESTINATION "${TSEP_PYTHON_INSTALL_DIR}"
        PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY docs/ DESTINATION "${CMAKE_INSTALL_DOCDIR}")
install(FILES README.md LICENSE DESTINATION "${CMAKE_INSTALL_DOCDIR}")

set(CPACK_PACKAGE_NAME tsep)
set(CPACK_PACKAGE_VENDOR "tsep")
set(CPACK_PACKAGE_CONTACT "tsep developers <tsep@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Two packages: tsep, and tsep-occt with the OpenCASCADE adapter (STEP/BREP).
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL main)
set(CPACK_DEBIAN_MAIN_PACKAGE_NAME tsep)
if(TSEP_BUILD_OCCT)
  list(APPEND CPACK_COMPONENTS_ALL occt)
  set(CPACK_DEBIAN_OCCT_PACKAGE_NAME tsep-occt)
  set(CPACK_DEBIAN_OCCT_PACKAGE_DEPENDS "tsep (= ${PROJECT_VERSION})")
  set(CPACK_DEBIAN_MAIN_PACKAGE_SUGGESTS tsep-occt)
  set(CPACK_COMPONENT_OCCT_DESCRIPTION
      "STEP and BREP files for tsep: the OpenCASCADE adapter libtsep_occt")
endif()
set(CPACK_COMPONENT_MAIN_DESCRIPTION
    "${PROJECT_DESCRIPTION}: the library libtsep (C ABI), the tsep command, headers, docs")
# The run-time dependencies from the binaries' own needs (dpkg-shlibdeps).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)

if(TSEP_BUILD_TESTS)
  enable_testing()
  find_package(GTest 1.12 REQUIRED CONFIG)
  add_subdirectory(tests)
endif()
if(TSEP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TSEP_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
