# Tests of the tsep command: golden --json outputs of the example cells and assemblies (timings
# zeroed), the schemas of those outputs, bad input, usage errors and exit codes. Driver:
# cli_test.py.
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
  COMMAND ${_driver} error ${_tsep} 64 "frobnicate" frobnicate "${_ok_cell}")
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

# ---- tsep check ------------------------------------------------------------------------------

set(_2d "${PROJECT_SOURCE_DIR}/examples/2d")
set(_golden_check "${_golden}/check")
set(_result_schema "${PROJECT_SOURCE_DIR}/docs/schema/tsep-result.schema.json")

# Example assembly and its exit code for single, oneshot (also for oneshot --min-hands, which
# never changes the verdict) and sequence: 0 separable, 1 not separable (examples/2d/README.md
# says why). "x": not run (fig6_3b_interlocked needs the D-node reduction of issue 4 to finish
# the sequence search in test time).
set(_assemblies
  block_on_table:0:0:0 block_in_frame:1:1:1 open_frame_stack:0:0:0 two_wedges:0:0:0
  contract_example:1:1:1 two_hands:1:0:0 fig2_6a:0:0:0 l_channel:1:1:0 l_pocket_closed:1:1:1
  fig2_2_three_hands:1:0:0 fig6_1_four_hands:1:0:0 fig6_2_k4:1:0:0 fig6_3a_separable:1:0:0
  fig6_3b_interlocked:1:1:x fig2_6b:0:0:0 fig2_6c:0:0:0 trapped_key:1:1:1)
set(_golden_check_files "")
foreach(entry IN LISTS _assemblies)
  string(REPLACE ":" ";" entry "${entry}")
  list(GET entry 0 name)
  list(GET entry 1 code_single)
  list(GET entry 2 code_oneshot)
  list(GET entry 3 code_sequence)
  set(code_min_hands ${code_oneshot})
  foreach(query IN ITEMS single oneshot min_hands sequence)
    if(code_${query} STREQUAL "x")
      continue()
    endif()
    add_test(NAME cli.check.golden.${name}.${query}
      COMMAND ${_driver} check_golden ${_tsep} "${_2d}/${name}.json"
              "${_golden_check}/${name}.${query}.json" ${code_${query}} ${query}
              "${_result_schema}")
    list(APPEND _golden_check_files "${_golden_check}/${name}.${query}.json")
  endforeach()
endforeach()
# disassemble (the default query; exit 0: into single parts, 1: some group is stuck) and expand
# (the whole reachable component; the verdict of sequence) on examples that finish in test time;
# the driver checks every node's plan of a disassembly on its own (cli_test.py).
set(_disassemble
  block_on_table:0 block_in_frame:1 open_frame_stack:0 two_wedges:0 two_hands:0 l_channel:0
  l_pocket_closed:1 fig2_2_three_hands:0 fig2_6a:0 fig2_6b:0 fig2_6c:0 trapped_key:1
  fig6_1_four_hands:0 fig6_4b:1 lock_bolt_removable:1)
set(_expand
  block_on_table:0 block_in_frame:1 open_frame_stack:0 two_wedges:0 l_channel:0
  l_pocket_closed:1 fig2_6b:0 fig6_4b:0 lock_bolt_removable:0)
foreach(query IN ITEMS disassemble expand)
  foreach(entry IN LISTS _${query})
    string(REPLACE ":" ";" entry "${entry}")
    list(GET entry 0 name)
    list(GET entry 1 code)
    add_test(NAME cli.check.golden.${name}.${query}
      COMMAND ${_driver} check_golden ${_tsep} "${_2d}/${name}.json"
              "${_golden_check}/${name}.${query}.json" ${code} ${query} "${_result_schema}")
    list(APPEND _golden_check_files "${_golden_check}/${name}.${query}.json")
  endforeach()
endforeach()
add_test(NAME cli.check.schema.golden
  COMMAND ${_driver} result_schema "${_result_schema}" ${_golden_check_files})

# Options that change the answer: exit code, verdict and the plan's own check.
set(_table "${_2d}/block_on_table.json")
add_test(NAME cli.check.fixed_block_is_stuck
  COMMAND ${_driver} check_run ${_tsep} 1 not_separable "${_table}" --query single
          --fixed block)
add_test(NAME cli.check.fixed_twice
  COMMAND ${_driver} check_run ${_tsep} 1 not_separable "${_2d}/open_frame_stack.json"
          --query oneshot --fixed low --fixed high)
add_test(NAME cli.check.target
  COMMAND ${_driver} check_run ${_tsep} 0 separable "${_table}" --query single --target block)
# --target with sequences: freed from every other part, or proven stuck while others can leave.
set(_lock "${_2d}/lock_bolt_removable.json")
add_test(NAME cli.check.target_sequence
  COMMAND ${_driver} check_run ${_tsep} 0 separable "${_lock}" --query sequence --target bolt)
add_test(NAME cli.check.target_default_query
  COMMAND ${_driver} check_run ${_tsep} 0 separable "${_lock}" --target bolt)
add_test(NAME cli.check.target_expand
  COMMAND ${_driver} check_run ${_tsep} 0 separable "${_lock}" --query expand --target bolt)
# --max-groups: every step moves at most N groups; stuck within the bound when no bounded motion
# can start (the contacts at the start); oneshot answers by the fewest hands.
set(_hanoi "${_2d}/hanoi_3_free_bolt.json")
add_test(NAME cli.check.max_groups_sequence
  COMMAND ${_driver} check_run ${_tsep} 0 separable "${_hanoi}" --query sequence --max-groups 1)
add_test(NAME cli.check.max_groups_disassemble
  COMMAND ${_driver} check_run ${_tsep} 0 separable "${_2d}/fig6_4c.json" --max-groups 1)
add_test(NAME cli.check.max_groups_stuck
  COMMAND ${_driver} check_run ${_tsep} 1 not_separable "${_2d}/two_hands.json" --query sequence
          --max-groups 1)
add_test(NAME cli.check.max_groups_oneshot
  COMMAND ${_driver} check_run ${_tsep} 1 not_separable "${_2d}/fig2_2_three_hands.json"
          --query oneshot --max-groups 2)
add_test(NAME cli.check.human.max_groups_stuck
  COMMAND ${_driver} check_human ${_tsep} 1
          "not separable: no sequence of translations separates the assembly with at most 1 moving group per step (--max-groups) (query sequence)"
          "${_2d}/two_hands.json" --query sequence --max-groups 1)
add_test(NAME cli.check.max_groups_3d_stuck
  COMMAND ${_driver} check_run ${_tsep} 1 not_separable "${_data}/two_hands_3d.json"
          --query sequence --max-groups 1)
add_test(NAME cli.check.max_groups_3d
  COMMAND ${_driver} check_run ${_tsep} 0 separable "${_data}/two_hands_3d.json"
          --query sequence --max-groups 2)
add_test(NAME cli.check.max_groups_3d_single
  COMMAND ${_driver} check_run ${_tsep} 1 not_separable "${_data}/two_hands_3d.json"
          --query single)
add_test(NAME cli.check.max_groups_zero
  COMMAND ${_driver} error ${_tsep} 64 "--max-groups" check "${_2d}/two_hands.json"
          --max-groups 0)
add_test(NAME cli.check.target_sequence_stuck
  COMMAND ${_driver} check_run ${_tsep} 1 not_separable "${_lock}" --query sequence --target lock)
add_test(NAME cli.check.human.target_sequence_stuck
  COMMAND ${_driver} check_human ${_tsep} 1
          "not separable: no sequence of translations separates \"lock\" from the other parts (query sequence)"
          "${_lock}" --target lock)
# --before A:B: B leaves the fixed parts' group only with A leaving alone.
add_test(NAME cli.check.before_possible
  COMMAND ${_driver} check_run ${_tsep} 0 separable "${_lock}" --query sequence --before bolt:lock)
add_test(NAME cli.check.before_impossible
  COMMAND ${_driver} check_run ${_tsep} 1 not_separable "${_lock}" --query sequence
          --before lock:bolt)
add_test(NAME cli.check.human.before_impossible
  COMMAND ${_driver} check_human ${_tsep} 1
          "not separable: no sequence of translations separates the assembly in the order --before asks (query sequence)"
          "${_lock}" --query sequence --before lock:bolt)
add_test(NAME cli.check.usage.before_same_part
  COMMAND ${_driver} error ${_tsep} 64 "names the same part twice" check "${_lock}"
          --before bolt:bolt)
add_test(NAME cli.check.usage.before_not_a_pair
  COMMAND ${_driver} error ${_tsep} 64 "is not A:B with two part names" check "${_lock}"
          --before bolt)
add_test(NAME cli.check.before_single_unsupported
  COMMAND ${_driver} error ${_tsep} 64 "precedence constraints are not available with the single"
          check "${_lock}" --query single --before bolt:lock)
# Search options change the work, never the verdict.
set(_holes "${_2d}/boxes_in_slots_8_holes.json")
add_test(NAME cli.check.decoupled
  COMMAND ${_driver} check_run ${_tsep} 1 not_separable "${_holes}" --query sequence
          --max-cells 2000)
add_test(NAME cli.check.human.decoupled
  COMMAND ${_driver} check_human ${_tsep} 1
          "independent subproblems searched apart: 8|not separable: no sequence of translations separates the assembly (query sequence)"
          "${_holes}" --query sequence)
add_test(NAME cli.check.no_decouple_hits_the_budget
  COMMAND ${_driver} check_run ${_tsep} 2 undecided "${_holes}" --query sequence
          --max-cells 2000 --no-decouple)
foreach(order IN ITEMS depth_first h h0 counters active)
  add_test(NAME cli.check.order.${order}
    COMMAND ${_driver} check_run ${_tsep} 0 separable "${_lock}" --query sequence --order ${order}
            --dnode-reduction triples)
endforeach()
add_test(NAME cli.check.usage.unknown_order
  COMMAND ${_driver} error ${_tsep} 64 "--order" check "${_lock}" --order widest)
# Not available yet: refused with a usage error, never silently ignored.
add_test(NAME cli.check.target_oneshot_unsupported
  COMMAND ${_driver} error ${_tsep} 64 "target part is not available yet" check "${_table}"
          --query oneshot --target block)
add_test(NAME cli.check.min_hands_human
  COMMAND ${_driver} check_human ${_tsep} 0 "hands: 2 (the fewest possible: proven)"
          "${_2d}/two_hands.json" --query oneshot --min-hands)
# Within a tolerance of 0.5 the sunken block only touches the table.
add_test(NAME cli.check.tolerance_makes_contact
  COMMAND ${_driver} check_run ${_tsep} 0 separable "${_data}/assembly_overlap.json"
          --query single --tolerance 0.5)
# With a contact tolerance the one-shot search of two_wedges needs a second cell test; a
# budget of one leaves it undecided (exit 2, reason cell_limit).
add_test(NAME cli.check.undecided_cell_limit
  COMMAND ${_driver} check_run ${_tsep} 2 undecided "${_2d}/two_wedges.json" --query oneshot
          --tolerance 0.01 --max-cells 1)

# The report for a person.
add_test(NAME cli.check.human.separable
  COMMAND ${_driver} check_human ${_tsep} 0
          "separable (query single)|moving parts:|  block: translation (0, 2), velocity (0, 1)|hands: 1|groups: {table}, {block}|plan verified exactly"
          "${_table}" --query single)
add_test(NAME cli.check.human.not_single
  COMMAND ${_driver} check_human ${_tsep} 1
          "not separable: no single-handed translation separates the assembly (query single)"
          "${_2d}/block_in_frame.json" --query single)
add_test(NAME cli.check.human.not_oneshot
  COMMAND ${_driver} check_human ${_tsep} 1
          "not separable: no one-shot m-handed translation separates the assembly (query oneshot)"
          "${_2d}/contract_example.json" --query oneshot)
add_test(NAME cli.check.human.undecided
  COMMAND ${_driver} check_human ${_tsep} 2
          "undecided: the cell budget (--max-cells) was used up (query oneshot)"
          "${_2d}/two_wedges.json" --query oneshot --tolerance 0.01 --max-cells 1)

add_test(NAME cli.check.human.disassemble
  COMMAND ${_driver} check_human ${_tsep} 0
          "  {frame, low, high}: separable into {frame}, {low, high}|    step 1: low by (0, 16), high by (0, 16)|    {frame}: single part|      {low}: single part|plans verified exactly|separable: the assembly comes apart into single parts (query disassemble)"
          "${_2d}/open_frame_stack.json")
# What blocks what (3D): along each axis, every part in the way of a straight motion out, far
# ones too (the cap above "high" blocks "low" upwards), read off the geometry of the file.
add_test(NAME cli.check.human.blocking_single
  COMMAND ${_driver} check_human ${_tsep} 1
          "  low: +x tube; -x tube; +y tube; -y tube; +z tube, high, cap; -z tube|  high: +x tube; -x tube; +y tube; -y tube; +z tube, cap; -z tube, low|  cap: +x free; -x free; +y free; -y free; +z free; -z tube, low, high"
          "${_data}/stack_in_closed_tube.json" --query single --target low)
# For disassemble: the stuck group, in its placement once the cap is off.
add_test(NAME cli.check.human.blocking_disassemble
  COMMAND ${_driver} check_human ${_tsep} 1
          "  tube: +x low, high; -x low, high; +y low, high; -y low, high; +z low, high; -z low, high|  low: +x tube; -x tube; +y tube; -y tube; +z tube, high; -z tube|not separable: the assembly cannot be taken apart into single parts; stuck: {tube, low, high} (query disassemble)"
          "${_data}/stack_in_closed_tube.json")
add_test(NAME cli.check.human.disassemble_stuck
  COMMAND ${_driver} check_human ${_tsep} 1
          "    {container, grey}: not separable (stuck)|    {black}: single part|not separable: the assembly cannot be taken apart into single parts; stuck: {container, grey} (query disassemble)"
          "${_2d}/fig6_4b.json" --query disassemble)
add_test(NAME cli.check.human.expand
  COMMAND ${_driver} check_human ${_tsep} 0
          "separable (query expand)|expanded the whole reachable component: cells 6, door tests 5|plan verified exactly"
          "${_2d}/l_channel.json" --query expand)
add_test(NAME cli.check.human.disassemble_undecided
  COMMAND ${_driver} check_human ${_tsep} 2
          "undecided: the cell budget (--max-cells) was used up (query disassemble)"
          "${_2d}/partition_22266.json" --max-cells 20)

# Progress on stderr when it is a terminal, and Ctrl-C: partition_22266 searches for several
# seconds (thousands of D-nodes: every arrangement of the blocks).
set(_long "${_2d}/partition_22266.json")
add_test(NAME cli.check.progress_on_terminal
  COMMAND ${_driver} progress_pty ${_tsep} "${_long}" --query sequence --time-limit 0.7)
foreach(query IN ITEMS sequence disassemble expand)
  add_test(NAME cli.check.interrupt.${query}
    COMMAND ${_driver} interrupt ${_tsep} 2 cancelled "${_long}" --query ${query} --json)
endforeach()
add_test(NAME cli.check.interrupt.human
  COMMAND ${_driver} interrupt ${_tsep} 2
          "undecided: the run was cancelled (Ctrl-C) (query disassemble)" "${_long}")

# Bad input: exit 65, nothing on stdout, one error line naming the file, part and problem.
set(_bad_assemblies
  "assembly_malformed:malformed JSON" "assembly_no_geometry:part \"ghost\": no geometry"
  "assembly_duplicate_names:the name is already used"
  "assembly_self_intersecting:part \"bowtie\": outer ring self-intersects"
  "assembly_overlap:\"table\" and \"sunken_block\" by 0.5")
foreach(entry IN LISTS _bad_assemblies)
  string(FIND "${entry}" ":" colon)
  string(SUBSTRING "${entry}" 0 ${colon} name)
  math(EXPR colon "${colon} + 1")
  string(SUBSTRING "${entry}" ${colon} -1 needle)
  foreach(query IN ITEMS single oneshot)
    add_test(NAME cli.check.bad_input.${name}.${query}
      COMMAND ${_driver} error ${_tsep} 65 "${needle}" check "${_data}/${name}.json"
              --query ${query} --json)
  endforeach()
endforeach()
# A STEP file is recognised by its content: a malformed one is bad input from the adapter, and
# without the adapter it is refused as not available (exit 64).
if(TSEP_BUILD_OCCT)
  add_test(NAME cli.check.step_malformed
    COMMAND ${_driver} error ${_tsep} 65 "step_header.stp" check
            "${_data}/step_header.stp" --query single)
  # STEP and BREP files made at test time with OpenCASCADE (tests/occt/make_cad_fixture.cpp).
  set(_step_driver "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_SOURCE_DIR}/step_test.py")
  foreach(mode IN ITEMS peg_through_plate slanted rivet overlap inches explode brep no_adapter
                       boss)
    add_test(NAME cli.step.${mode}
      COMMAND ${_step_driver} ${mode} ${_tsep} $<TARGET_FILE:tsep_make_cad_fixture>)
  endforeach()
  foreach(mode IN ITEMS motor as1_limit bearing_limit as1_disassemble as1_oc_disassemble joystick)
    add_test(NAME cli.step.${mode}
      COMMAND ${_step_driver} ${mode} ${_tsep} $<TARGET_FILE:tsep_make_cad_fixture>
              "${PROJECT_SOURCE_DIR}/tests/data/cad")
  endforeach()
else()
  add_test(NAME cli.check.step_without_adapter
    COMMAND ${_driver} error ${_tsep} 64 "needs the OpenCASCADE adapter" check
            "${_data}/step_header.stp" --query single)
endif()
# STL and OBJ meshes (docs/assembly-format.md, "Mesh files"), written by the test; the ASAP beam
# of examples/asap_beam (five OBJ files placed by beam.json) under a time limit.
set(_mesh_driver "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_SOURCE_DIR}/mesh_test.py")
foreach(mode IN ITEMS stl obj binary bad)
  add_test(NAME cli.mesh.${mode} COMMAND ${_mesh_driver} ${mode} ${_tsep})
endforeach()
add_test(NAME cli.mesh.asap_limit
  COMMAND ${_mesh_driver} asap_limit ${_tsep} "${PROJECT_SOURCE_DIR}/examples/asap_beam/beam.json")
# Voxel puzzles are recognised by content too (docs/puzzles.md); reading errors come before any
# query: a BurrTools file without a stored solution is bad input, a non-cube grid not available.
set(_puzzles "${PROJECT_SOURCE_DIR}/tests/data/puzzles")
add_test(NAME cli.check.bad_input.puzzle_without_solution
  COMMAND ${_driver} error ${_tsep} 65 "has no stored assembled solution for problem 0" check
          "${_puzzles}/DemoMirrorParadox.xmpuzzle" --json)
add_test(NAME cli.check.puzzle_grid_unsupported
  COMMAND ${_driver} error ${_tsep} 64 "BurrTools grid \"spheres\" (gridType 2) is not supported"
          check "${_puzzles}/BallRoom.xmpuzzle" --json)
# --problem/--solution choose a BurrTools configuration: solution 7 of SolidSixPieceBurrs uses
# other shapes than solution 0 (tests/core/puzzle_io_test.cpp); its plan is checked by the
# independent 3D checker against the converter's voxels of the same solution.
set(_burrs "${_puzzles}/SolidSixPieceBurrs.xmpuzzle")
add_test(NAME cli.check.puzzle_solution_sequence
  COMMAND ${_driver} check_puzzle ${_tsep} 0 "${_puzzles}/SolidSixPieceBurrs__p0_s7.json"
          "S4|S6|S17|S19|S21|S22" "${_burrs}" --problem 0 --solution 7 --query sequence)
add_test(NAME cli.check.puzzle_default_solution
  COMMAND ${_driver} check_puzzle ${_tsep} 0 "${_puzzles}/SolidSixPieceBurrs__p0_s0.json"
          "S13|S14|S14#2|S18|S22|S22#2" "${_burrs}" --query sequence)
# BurrTools puzzles with known answers: PelikanBurr (98 moves before the first piece comes out)
# and DraculasDentalDesaster separable, their plans checked by the independent 3D checker against
# the converter's voxels; CubeInCage's three cage pieces are interlocked by design.
add_test(NAME cli.check.puzzle_pelikan_sequence
  COMMAND ${_driver} check_puzzle ${_tsep} 0 "${_puzzles}/PelikanBurr__p0_s0.json"
          "Cage|S3|S4|S5|S6|S7|S8" "${_puzzles}/PelikanBurr.xmpuzzle" --query sequence)
add_test(NAME cli.check.puzzle_dracula_sequence
  COMMAND ${_driver} check_puzzle ${_tsep} 0 "${_puzzles}/DraculasDentalDesaster__p0_s0.json"
          "S1|S2|S3|S4|S5|S6|S7|S8|S9" "${_puzzles}/DraculasDentalDesaster.xmpuzzle"
          --query sequence)
add_test(NAME cli.check.puzzle_cube_in_cage_stuck
  COMMAND ${_driver} check_human ${_tsep} 1
          "not separable: the assembly cannot be taken apart into single parts; stuck: {Frame1, Frame2, Frame2#2} (query disassemble)"
          "${_puzzles}/CubeInCage.xmpuzzle")
# DESIA puzzles: only the key moves, by one axis translation; every other part is locked.
foreach(_desia Cube_4x4x4_K9 Cube_4x4x4_K9_01 Cube_Hollow_4x4x4_K7 cube_5x5x5_K16)
  add_test(NAME cli.check.desia_key.${_desia}
    COMMAND ${_driver} check_key ${_tsep} "${_puzzles}/result_puz__${_desia}.json"
            "${_puzzles}/result_puz__${_desia}.puz")
endforeach()
add_test(NAME cli.check.bad_input.puzzle_solution_out_of_range
  COMMAND ${_driver} error ${_tsep} 65
          "solution 314 does not exist: problem 0 has 314 stored solutions (0..313)" check
          "${_burrs}" --solution 314 --json)
add_test(NAME cli.check.bad_input.puzzle_problem_out_of_range
  COMMAND ${_driver} error ${_tsep} 65 "problem 1 does not exist: the puzzle has 1 problem" check
          "${_burrs}" --problem 1)
add_test(NAME cli.check.usage.negative_solution
  COMMAND ${_driver} error ${_tsep} 64 "--solution" check "${_burrs}" --solution -1)
add_test(NAME cli.check.usage.fractional_problem
  COMMAND ${_driver} error ${_tsep} 64 "--problem" check "${_burrs}" --problem 1.5)
add_test(NAME cli.check.usage.solution_of_a_json_file
  COMMAND ${_driver} error ${_tsep} 64
          "--problem/--solution apply to BurrTools puzzle files only" check "${_2d}/block_on_table.json"
          --solution 0 --json)
add_test(NAME cli.check.usage.problem_of_a_desia_file
  COMMAND ${_driver} error ${_tsep} 64 "is a DESIA .puz grid" check
          "${_puzzles}/result_puz__Cube_4x4x4_K9.puz" --problem 0)
add_test(NAME cli.check.bad_input.cell_file
  COMMAND ${_driver} error ${_tsep} 65 "tsep-assembly" check "${_ok_cell}" --query single)
add_test(NAME cli.check.missing_file
  COMMAND ${_driver} error ${_tsep} 66 "no_such_assembly.json" check
          "${_data}/no_such_assembly.json" --query single --json)
add_test(NAME cli.check.plan_out_unwritable
  COMMAND ${_driver} error ${_tsep} 66 "--plan-out" check "${_table}" --query single --json
          --plan-out "${_data}/no_such_dir/plan.json")

# Without --query: disassemble (CONTRACT.md section 3); expand runs too.
add_test(NAME cli.check.usage.default_query
  COMMAND ${_driver} check_run ${_tsep} 0 separable "${_table}")
add_test(NAME cli.check.usage.query_expand
  COMMAND ${_driver} check_run ${_tsep} 0 separable "${_table}" --query expand)
# Usage errors and what this version cannot answer yet: exit 64, one line on stderr.
# The overlap query on assemblies that come apart without: separable, exit 0, 2D and 3D.
add_test(NAME cli.check.overlap.separable
  COMMAND ${_driver} check_run ${_tsep} 0 separable "${_table}" --query overlap)
add_test(NAME cli.check.overlap.separable_3d
  COMMAND ${_driver} check_run_3d ${_tsep} 0 separable "${_data}/assembly_3d.json"
          --query overlap)
add_test(NAME cli.check.three_d.single
  COMMAND ${_driver} check_run ${_tsep} 0 separable "${_data}/assembly_3d.json" --query single)
add_test(NAME cli.check.three_d.oneshot
  COMMAND ${_driver} check_run ${_tsep} 0 separable "${_data}/assembly_3d.json" --query oneshot)
# A bad 3D file is bad input (exit 65) before the answer that 3D queries are still to come.
add_test(NAME cli.bad_input.assembly_3d_overlap
  COMMAND ${_driver} error ${_tsep} 65 "\"table\" and \"sunken_block\" by 0.5" check
          "${_data}/assembly_3d_overlap.json")
# A contact tolerance in 3D (docs/cspace-3d.md, "Tolerance"): within it the sunken block only
# touches the table (the box fast path); a peg 2^-10 too wide for a hole of convex pieces is
# bad input without one and leaves along its axis with tol = 2^-10 (touching exactly); the
# octagonal peg in a hole rotated by 22.5 degrees leaves with the file's tolerance just above
# the sagitta. Plans checked by the independent 3D checker with the same tolerance.
add_test(NAME cli.check.tolerance_3d.box_contact
  COMMAND ${_driver} check_run_3d ${_tsep} 0 separable "${_data}/assembly_3d_overlap.json"
          --query sequence --tolerance 0.5)
add_test(NAME cli.check.tolerance_3d.peg_overlaps
  COMMAND ${_driver} error ${_tsep} 65 "\"frame\" and \"peg\" by 0.000976562" check
          "${_data}/peg_too_wide_3d.json")
foreach(_q single oneshot sequence)
  add_test(NAME cli.check.tolerance_3d.peg_${_q}
    COMMAND ${_driver} check_run_3d ${_tsep} 0 separable "${_data}/peg_too_wide_3d.json"
            --query ${_q} --tolerance 0.0009765625)
endforeach()
foreach(_q single oneshot)
  add_test(NAME cli.check.tolerance_3d.octagon_${_q}
    COMMAND ${_driver} check_run_3d ${_tsep} 0 separable "${_data}/octagon_peg_3d.json"
            --query ${_q})
endforeach()
add_test(NAME cli.bad_input.assembly_3d_open_mesh
  COMMAND ${_driver} error ${_tsep} 65 "part \"lid\": the mesh is not closed: edge (" check
          "${_data}/assembly_3d_open_mesh.json")
add_test(NAME cli.check.usage.unknown_query
  COMMAND ${_driver} error ${_tsep} 64 "--query" check "${_table}" --query fastest)
add_test(NAME cli.check.usage.unknown_fixed
  COMMAND ${_driver} error ${_tsep} 64 "--fixed: no part named \"chair\"" check "${_table}"
          --query single --fixed chair)
add_test(NAME cli.check.usage.unknown_target
  COMMAND ${_driver} error ${_tsep} 64 "--target: no part named \"chair\"" check "${_table}"
          --query single --target chair)
add_test(NAME cli.check.usage.before_unknown_part
  COMMAND ${_driver} error ${_tsep} 64 "is not A:B with two part names" check "${_table}"
          --before block:chair)
# --svg writes a drawing with one outline per part and frame and the verdict.
add_test(NAME cli.check.svg
  COMMAND sh -c "rm -f two_hands.svg && \"$1\" check \"$2\" --query oneshot --svg two_hands.svg >/dev/null && grep -q '2 hands' two_hands.svg && test $(grep -c '<path d=' two_hands.svg) -eq 7"
          sh ${_tsep} "${_2d}/two_hands.json"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
# 3D: no SVG (refused before the query runs), translations with three components and the
# BurrTools move count in the report (sequence: the plan; disassemble: the whole tree).
set(_3d "${PROJECT_SOURCE_DIR}/examples/3d")
add_test(NAME cli.check.usage.svg_of_3d
  COMMAND ${_driver} error ${_tsep} 64 "--svg: drawings are 2D only" check
          "${_3d}/lock_bolt_3d.json" --query sequence --svg "${CMAKE_CURRENT_BINARY_DIR}/3d.svg")
add_test(NAME cli.check.moves_3d.sequence
  COMMAND ${_driver} check_moves ${_tsep} 0 "${_3d}/lock_bolt_3d.json" --query sequence)
add_test(NAME cli.check.moves_3d.disassemble
  COMMAND ${_driver} check_moves ${_tsep} 1 "${_3d}/lock_bolt_3d.json")
add_test(NAME cli.check.human.moves_3d
  COMMAND ${_driver} check_human ${_tsep} 0
          "  lock: translation (4, 0, 0)|moves: 3 steps; 3 axis moves (BurrTools counting: a group sliding along one axis)|plan verified exactly"
          "${_3d}/lock_bolt_3d.json" --query sequence)
add_test(NAME cli.check.moves_3d.puzzle_disassemble
  COMMAND ${_driver} check_moves ${_tsep} 0 "${_burrs}" --solution 7)
add_test(NAME cli.check.usage.fixed_takes_one_name
  COMMAND ${_driver} error ${_tsep} 64 "block" check "${_table}" --fixed table block)
add_test(NAME cli.check.usage.negative_tolerance
  COMMAND ${_driver} error ${_tsep} 64 "--tolerance" check "${_table}" --tolerance -1)
add_test(NAME cli.check.usage.bad_time_limit
  COMMAND ${_driver} error ${_tsep} 64 "--time-limit" check "${_table}" --time-limit nan)
add_test(NAME cli.check.usage.bad_max_cells
  COMMAND ${_driver} error ${_tsep} 64 "--max-cells" check "${_table}" --max-cells 1.5)
add_test(NAME cli.check.usage.missing_file_argument
  COMMAND ${_driver} error ${_tsep} 64 "FILE" check --query single)
add_test(NAME cli.check.help COMMAND ${_tsep} check --help)
set_tests_properties(cli.check.help PROPERTIES PASS_REGULAR_EXPRESSION
  "--query.*--json.*--tolerance.*--time-limit.*--max-cells.*--target.*--fixed.*--before.*--plan-out.*--svg.*--min-hands")
add_test(NAME cli.check.help_puzzle_options COMMAND ${_tsep} check --help)
set_tests_properties(cli.check.help_puzzle_options PROPERTIES PASS_REGULAR_EXPRESSION
  "--problem N.*BurrTools.*--solution N.*BurrTools")
include(${PROJECT_SOURCE_DIR}/tests/tools/tools.cmake)
# Determinism: two runs of the same check give the same JSON (all but the seconds).
add_test(NAME cli.determinism
  COMMAND "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.py" ${_tsep}
          "${PROJECT_SOURCE_DIR}" 2)
# The overlap query on families with known answers, plans checked independently
# (tests/cli/overlap_test.py).
add_test(NAME cli.overlap
  COMMAND "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_SOURCE_DIR}/overlap_test.py" ${_tsep}
          "${PROJECT_SOURCE_DIR}")
# Clearance required per pair on families with known answers, plans checked independently with
# the clearance (tests/cli/clearance_test.py).
add_test(NAME cli.clearance
  COMMAND "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_SOURCE_DIR}/clearance_test.py" ${_tsep}
          "${PROJECT_SOURCE_DIR}")
# Bad inputs made on the fly: the documented exit code and one error line (catalogue_test.py).
add_test(NAME cli.catalogue
  COMMAND "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_SOURCE_DIR}/catalogue_test.py" ${_tsep}
          "${PROJECT_SOURCE_DIR}")
# --max-memory on every kind of query, --time-limit on 1,000 parts (tests/cli/limits_test.py).
add_test(NAME cli.limits
  COMMAND "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_SOURCE_DIR}/limits_test.py" ${_tsep}
          "${PROJECT_SOURCE_DIR}")

# tsep batch: folders, lists and globs, results as JSON lines equal to check alone, resuming,
# timeouts and crashes in their own processes (tests/cli/batch_test.py).
add_test(NAME cli.batch
  COMMAND "${Python3_EXECUTABLE}" -B "${CMAKE_CURRENT_SOURCE_DIR}/batch_test.py" ${_tsep}
          "${PROJECT_SOURCE_DIR}")
