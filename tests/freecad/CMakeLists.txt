# The FreeCAD workbench (plugin_freecad) in FreeCADCmd, headless: documents built from Part
# primitives and a STEP import analysed through freecad.tsep.analyze (tests/freecad/run.sh).
# Skipped (not registered) when FreeCAD is not installed.
find_program(TSEP_FREECADCMD NAMES freecadcmd FreeCADCmd)
if(TSEP_FREECADCMD)
  add_test(NAME freecad.headless
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run.sh" "${PROJECT_SOURCE_DIR}"
            "$<TARGET_FILE:tsep>" "$<TARGET_FILE:tsep_cli>")
else()
  message(STATUS "freecadcmd not found: the FreeCAD workbench tests are not registered")
endif()
# The GUI under a virtual X server: the workbench activated, Plan disassembly and Animate run
# in their task panels, screenshots in build/screenshots (tests/freecad/run_gui.sh).
find_program(TSEP_FREECAD_GUI NAMES freecad FreeCAD)
find_program(TSEP_XVFB_RUN NAMES xvfb-run)
if(TSEP_FREECAD_GUI AND TSEP_XVFB_RUN)
  add_test(NAME freecad.gui
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run_gui.sh" "${PROJECT_SOURCE_DIR}"
            "$<TARGET_FILE:tsep>" "${PROJECT_BINARY_DIR}/screenshots")
  # One X server and FreeCAD GUI at a time is plenty on two cores.
  set_tests_properties(freecad.gui PROPERTIES RUN_SERIAL TRUE)
endif()
