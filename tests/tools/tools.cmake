# Python tests of the tsep command with an independent exact plan checker (plan_check_2d.py):
# the checker's own unit tests (and those of single_oracle_2d.py, an independent decision of
# --query single), and invariance_test.py (the 2D examples rotated, mirrored, translated,
# reordered and given a tolerance, plus seeded random assemblies; verdicts compared, every plan
# checked exactly). Included at the end of tests/cli/CMakeLists.txt.
# Part of tsep; GPL-3.0-or-later.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# -B: no __pycache__ in the source tree.
add_test(NAME tools.plan_check_unit
  COMMAND "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_LIST_DIR}/plan_check_2d_test.py")
# The 3D checker (plan_check_3d.py): its unit tests, which also check the hand-written plans
# of examples/3d/plans/ against their assemblies.
add_test(NAME tools.plan_check_3d_unit
  COMMAND "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_LIST_DIR}/plan_check_3d_test.py")
# The files of failing cases are copied to invariance-repro/ in the build folder, and each
# failure prints the command that reproduces it.
add_test(NAME tools.invariance
  COMMAND "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_LIST_DIR}/invariance_test.py"
          "$<TARGET_FILE:tsep_cli>" "${PROJECT_SOURCE_DIR}/examples/2d"
          --repro-dir "${CMAKE_CURRENT_BINARY_DIR}/invariance-repro")
# About 30 s on two cores; generous for a loaded machine.
set_tests_properties(tools.invariance PROPERTIES TIMEOUT 600)
# The 3D examples (examples/3d/) with the answers their README gives by construction: single,
# oneshot, sequence and disassemble (both also with --no-grid-search; every node plan checked
# exactly on its own) and expand on the small ones, each with --time-limit 120; slow pairs are
# skipped by name (examples_3d_test.py, SLOW).
add_test(NAME tools.examples_3d
  COMMAND "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_LIST_DIR}/examples_3d_test.py"
          "$<TARGET_FILE:tsep_cli>" "${PROJECT_SOURCE_DIR}/examples/3d")
# About 30 s on two cores (bookcase_17's single and oneshot 10 s each, its exact disassemble
# 14 s).
set_tests_properties(tools.examples_3d PROPERTIES TIMEOUT 900)
# Small 3D examples permuted, mirrored, translated and reordered, and seeded random voxel
# assemblies (polycubes, closed and open hollow boxes, linked rings, cups): verdicts compared,
# every plan checked exactly, a straight-move oracle on the random ones.
add_test(NAME tools.invariance_3d
  COMMAND "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_LIST_DIR}/invariance_3d_test.py"
          "$<TARGET_FILE:tsep_cli>" "${PROJECT_SOURCE_DIR}/examples/3d"
          --repro-dir "${CMAKE_CURRENT_BINARY_DIR}/invariance-3d-repro")
# About 10 s on two cores: the grid search answers the box assemblies (single and oneshot
# included).
set_tests_properties(tools.invariance_3d PROPERTIES TIMEOUT 300)
# The same with the exact search alone (about 10 s as well).
add_test(NAME tools.invariance_3d_exact
  COMMAND "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_LIST_DIR}/invariance_3d_test.py"
          "$<TARGET_FILE:tsep_cli>" "${PROJECT_SOURCE_DIR}/examples/3d" --no-grid-search
          --repro-dir "${CMAKE_CURRENT_BINARY_DIR}/invariance-3d-exact-repro")
set_tests_properties(tools.invariance_3d_exact PROPERTIES TIMEOUT 300)
# Every converted voxel puzzle of the shared test data (tests/data/puzzles/*.json) against the
# converter's ground truth (separable, stuck designer groups, removable by one translation),
# every plan checked exactly. About 30 s on two cores.
add_test(NAME tools.voxel_data
  COMMAND "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_LIST_DIR}/voxel_data_test.py"
          "$<TARGET_FILE:tsep_cli>" "${PROJECT_SOURCE_DIR}/tests/data/puzzles")
set_tests_properties(tools.voxel_data PROPERTIES TIMEOUT 600)
