# libtsep: the stable C ABI (tsep.h) over tsep_core. Only tsep_* symbols are exported: the core
# is linked in statically and hidden, so C++ types never cross the library boundary.
include(GenerateExportHeader)
include(GNUInstallDirs)

add_library(tsep SHARED
  src/status.cpp
  src/context.cpp
  src/cell.cpp
  src/cell_result.cpp
  src/assembly.cpp
  src/result.cpp
)
add_library(tsep::tsep ALIAS tsep)

set(_tsep_generated "${PROJECT_BINARY_DIR}/generated/capi")
generate_export_header(tsep
  BASE_NAME TSEP
  EXPORT_MACRO_NAME TSEP_API
  EXPORT_FILE_NAME "${_tsep_generated}/tsep/tsep_export.h")

set_target_properties(tsep PROPERTIES
  OUTPUT_NAME tsep
  VERSION ${PROJECT_VERSION}
  SOVERSION ${TSEP_ABI_VERSION}
  C_VISIBILITY_PRESET hidden
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/libtsep.map")

target_include_directories(tsep
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
         "$<BUILD_INTERFACE:${_tsep_generated}>"
         "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(tsep PRIVATE tsep_core)
# Visibility alone does not hide what comes from static archives (tsep_core) or the weak
# instantiations of libstdc++ templates (namespace std has default visibility): the version script
# keeps the export table to tsep_*, and --exclude-libs hides the archives' symbols as well.
target_link_options(tsep PRIVATE
  "LINKER:--exclude-libs,ALL"
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/libtsep.map")
# Every symbol resolved at link time, but in the fuzz build: Clang's sanitizer runtimes come with
# the executable there (fuzz/CMakeLists.txt), not with the library.
if(NOT TSEP_BUILD_FUZZ)
  target_link_options(tsep PRIVATE "LINKER:--no-undefined")
endif()
tsep_set_warnings(tsep)

install(TARGETS tsep EXPORT tsepTargets
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(FILES include/tsep/tsep.h "${_tsep_generated}/tsep/tsep_export.h"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/tsep")
