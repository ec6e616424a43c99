# The Python package (python/tsep) against the built libtsep and command, and the Python example
# client (examples/python/check.py) against the command's answers.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(_py_env "TSEP_LIBRARY=$<TARGET_FILE:tsep>" "TSEP_CLI=$<TARGET_FILE:tsep_cli>"
            "PYTHONPATH=${PROJECT_SOURCE_DIR}/python" "PYTHONDONTWRITEBYTECODE=1")
add_test(NAME python.package
  COMMAND "${Python3_EXECUTABLE}" -m unittest discover -s "${CMAKE_CURRENT_SOURCE_DIR}" -v)
set_tests_properties(python.package PROPERTIES ENVIRONMENT "${_py_env}")
add_test(NAME python.example_check
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/example_test.py"
          "${PROJECT_SOURCE_DIR}")
set_tests_properties(python.example_check PROPERTIES ENVIRONMENT "${_py_env}")
