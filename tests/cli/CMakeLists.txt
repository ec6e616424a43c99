# Tests of the tsep command: golden --json outputs of the example cells (timings zeroed), the
# schema of those outputs, bad input, usage errors and exit codes. Driver: cli_test.py.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(_tsep "$<TARGET_FILE:tsep_cli>")
# -B: no __pycache__ in the source tree.
set(_driver "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py")
set(_cells "${PROJECT_SOURCE_DIR}/examples/cells")
set(_data "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(_golden "${CMAKE_CURRENT_SOURCE_DIR}/golden")
set(_schema "${PROJECT_SOURCE_DIR}/docs/schema/tsep-cell-result.schema.json")

# Example cell and its exit code: 0 unbounded, 1 bounded or empty (examples/cells/README.md).
set(_examples
  lemma10_step1:0 triangle_bounded:1 square_step2:1 empty_strip:1 equality_line:0
  equality_point:1 d1_half_line:0 d1_segment:1 duplicate_zero_rows:1 zero_row_empty:1
  sparse_rows:0 cone3d_step3:0 tetrahedron_step3:1 inexact_direction:0)

set(_golden_files "")
foreach(entry IN LISTS _examples)
  string(REPLACE ":" ";" entry "${entry}")
  list(GET entry 0 name)
  list(GET entry 1 code)
  foreach(method IN ITEMS new simple)
    add_test(NAME cli.golden.${name}.${method}
      COMMAND ${_driver} golden ${_tsep} "${_cells}/${name}.json"
              "${_golden}/${name}.${method}.json" ${code} ${method} "${_schema}")
    list(APPEND _golden_files "${_golden}/${name}.${method}.json")
  endforeach()
endforeach()
add_test(NAME cli.schema.golden COMMAND ${_driver} schema "${_schema}" ${_golden_files})

# Bad input: exit 65, nothing on stdout even with --json, one error line naming the problem.
set(_bad_input
  "malformed_json:malformed JSON" "empty_file:malformed JSON" "wrong_dimension:dimension"
  "dimension_not_integer:dimension" "row_wrong_length:row 1" "huge_coefficient:1e400"
  "huge_rhs:1e400" "string_coefficient:row 0" "sparse_index_out_of_range:row 0"
  "unknown_row_type:row 0" "wrong_format:tsep-cell" "wrong_version:version")
foreach(entry IN LISTS _bad_input)
  string(FIND "${entry}" ":" colon)
  string(SUBSTRING "${entry}" 0 ${colon} name)
  math(EXPR colon "${colon} + 1")
  string(SUBSTRING "${entry}" ${colon} -1 needle)
  add_test(NAME cli.bad_input.${name}
    COMMAND ${_driver} error ${_tsep} 65 "${needle}" cell "${_data}/${name}.json" --json)
endforeach()

add_test(NAME cli.missing_file
  COMMAND ${_driver} error ${_tsep} 66 "no_such_cell.json" cell "${_data}/no_such_cell.json" --json)
add_test(NAME cli.missing_file_human
  COMMAND ${_driver} error ${_tsep} 66 "no_such_cell.json" cell "${_data}/no_such_cell.json")

# Usage errors: exit 64 with one line on stderr.
set(_ok_cell "${_cells}/lemma10_step1.json")
add_test(NAME cli.usage.unknown_option
  COMMAND ${_driver} error ${_tsep} 64 "--bogus" cell "${_ok_cell}" --bogus)
add_test(NAME cli.usage.unknown_top_option
  COMMAND ${_driver} error ${_tsep} 64 "--bogus" --bogus)
add_test(NAME cli.usage.missing_file_argument
  COMMAND ${_driver} error ${_tsep} 64 "FILE" cell --json)
add_test(NAME cli.usage.bad_method
  COMMAND ${_driver} error ${_tsep} 64 "--method" cell "${_ok_cell}" --method fastest --json)
add_test(NAME cli.usage.method_without_value
  COMMAND ${_driver} error ${_tsep} 64 "--method" cell "${_ok_cell}" --method)
add_test(NAME cli.usage.no_subcommand COMMAND ${_driver} error ${_tsep} 64 "subcommand")
add_test(NAME cli.usage.unknown_subcommand
  COMMAND ${_driver} error ${_tsep} 64 "check" check "${_ok_cell}")
add_test(NAME cli.usage.two_files
  COMMAND ${_driver} error ${_tsep} 64 "" cell "${_ok_cell}" "${_ok_cell}")

# The report for a person.
add_test(NAME cli.human.unbounded
  COMMAND ${_driver} human ${_tsep} "${_ok_cell}" 0 "unbounded: direction (0, 1)"
          "certificate re-checked exactly")
add_test(NAME cli.human.bounded
  COMMAND ${_driver} human ${_tsep} "${_cells}/triangle_bounded.json" 1 "bounded"
          "certificate re-checked exactly")
add_test(NAME cli.human.empty
  COMMAND ${_driver} human ${_tsep} "${_cells}/empty_strip.json" 1 "empty")

add_test(NAME cli.version COMMAND ${_driver} version ${_tsep})
add_test(NAME cli.help COMMAND ${_tsep} --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "Usage: tsep.*cell")
add_test(NAME cli.write_error COMMAND ${_driver} full_stdout ${_tsep} "${_ok_cell}")
