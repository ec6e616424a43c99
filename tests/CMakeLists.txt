include(GoogleTest)
add_subdirectory(core)
add_subdirectory(capi)
if(TSEP_BUILD_CLI)
  add_subdirectory(cli)  # the command's tests (and tests/tools) need the command
  add_subdirectory(install)  # the installed package, its command included
  add_subdirectory(python)   # the Python package, compared with the command
  add_subdirectory(freecad)  # the FreeCAD workbench, headless (and under Xvfb)
endif()
if(TSEP_BUILD_OCCT)
  add_subdirectory(occt)
endif()
