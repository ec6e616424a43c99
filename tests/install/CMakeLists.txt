# The installed package as clients use it: cmake --install into a temporary prefix, then
# find_package(tsep), pkg-config and the installed command (tests/install/install_test.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_install_driver "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_SOURCE_DIR}/install_test.py")
set(_install_modes files find_package pkg_config deb python)
if(TSEP_BUILD_OCCT)
  list(APPEND _install_modes cad)
endif()
foreach(mode IN LISTS _install_modes)
  add_test(NAME install.${mode}
    COMMAND ${_install_driver} ${mode} "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}")
endforeach()
