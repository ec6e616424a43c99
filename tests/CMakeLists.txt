include(GoogleTest)
add_subdirectory(core)
add_subdirectory(capi)
if(TSEP_BUILD_CLI)
  add_subdirectory(cli)  # the command's tests (and tests/tools) need the command
endif()
if(TSEP_BUILD_OCCT)
  add_subdirectory(occt)
endif()
