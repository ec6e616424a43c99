# The tsep command. Target tsep_cli (the name tsep is the library), file build/cli/tsep. It links
# only libtsep and sees only tsep.h: the CLI is a client of the C ABI like any other.
add_executable(tsep_cli
  main.cpp
  library.cpp
  cmd_cell.cpp
  cmd_check.cpp
  cmd_batch.cpp
)
set_target_properties(tsep_cli PROPERTIES OUTPUT_NAME tsep)
target_link_libraries(tsep_cli PRIVATE tsep::tsep CLI11::CLI11 nlohmann_json::nlohmann_json)
tsep_set_warnings(tsep_cli)

include(GNUInstallDirs)
set_target_properties(tsep_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS tsep_cli RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
