/* tsep.h compiled as strict C99 (-Wall -Wextra -pedantic -Werror): the header must stay plain C.
 * It also runs a tiny client, so a C caller's view of the ABI (types, out parameters) is used. */
#include "tsep/tsep.h"

#include <stdio.h>
#include <string.h>

/* A progress callback in C: counts its calls, never cancels (the search here is too short to be
 * reported at all, so the count is not checked). */
static int32_t count_progress(const tsep_progress* progress, void* user_data) {
  int* calls = (int*)user_data;
  if (progress->struct_size < sizeof(tsep_progress)) return 1;
  ++*calls;
  return 0;
}

/* The disassembly tree of table and block: the root and two single-part leaves, in preorder. */
static int check_disassembly(const tsep_assembly* assembly) {
  tsep_result* result = NULL;
  tsep_query_options options;
  tsep_node_info info;
  int32_t nodes = 0;
  int32_t child = -1;
  int32_t parts[2] = {-1, -1};
  int32_t count = 0;
  int32_t verdict = -1;
  int calls = 0;
  int failed = 0;

  if (tsep_query_options_init(&options, sizeof options) != TSEP_OK) return 1;
  options.progress = count_progress;
  options.progress_user_data = &calls;
  /* The default query is disassemble. */
  info.struct_size = sizeof info;
  if (tsep_assembly_check(&result, assembly, &options) != TSEP_OK ||
      tsep_result_verdict(&verdict, result) != TSEP_OK ||
      tsep_result_node_count(&nodes, result) != TSEP_OK ||
      tsep_result_node_info(&info, result, 0) != TSEP_OK ||
      tsep_result_node_child(&child, result, 0, 1) != TSEP_OK ||
      tsep_result_node_parts(&count, parts, 2, result, child) != TSEP_OK) {
    fprintf(stderr, "disassembly call failed: %s\n", tsep_last_error_message());
    failed = 1;
  } else if (verdict != TSEP_VERDICT_SEPARABLE || nodes != 3 || info.parent != -1 ||
             info.verdict != TSEP_VERDICT_SEPARABLE || info.part_count != 2 ||
             info.child_count != 2 || info.step_count < 1 || child != 2 || count != 1) {
    fprintf(stderr, "wrong tree: verdict %d, %d nodes, root with %d children\n", (int)verdict,
            (int)nodes, (int)info.child_count);
    failed = 1;
  }
  tsep_result_destroy(result);
  return failed;
}

/* A block resting on a fixed table lifts off: one move, of part 1, by a non-zero vector that does
 * not go into the table. */
static int check_block_on_table(tsep_context* context) {
  tsep_assembly* assembly = NULL;
  tsep_result* result = NULL;
  tsep_query_options options;
  tsep_result_stats stats;
  const int32_t sizes[1] = {4};
  const double table[8] = {0.0, 0.0, 10.0, 0.0, 10.0, 1.0, 0.0, 1.0};
  const double block[4] = {2.0, 1.0, 4.0, 3.0};
  int32_t verdict = -1;
  int32_t steps = 0;
  int32_t moves = 0;
  int32_t part = -1;
  int32_t index = -1;
  double t[2] = {0.0, 0.0};
  size_t length = 0;
  int failed = 0;

  stats.struct_size = sizeof stats;
  if (tsep_assembly_create(&assembly, context, 2) != TSEP_OK ||
      tsep_assembly_add_polygon_part(assembly, "table", 1, 1, sizes, table) != TSEP_OK ||
      tsep_assembly_add_boxes_part(assembly, "block", 0, 1, block) != TSEP_OK ||
      tsep_assembly_find_part(&index, assembly, "block") != TSEP_OK ||
      tsep_query_options_init(&options, sizeof options) != TSEP_OK) {
    fprintf(stderr, "assembly call failed: %s\n", tsep_last_error_message());
    failed = 1;
  } else {
    options.query = TSEP_QUERY_SINGLE;
    if (tsep_assembly_check(&result, assembly, &options) != TSEP_OK ||
        tsep_result_verdict(&verdict, result) != TSEP_OK ||
        tsep_result_step_count(&steps, result) != TSEP_OK ||
        tsep_result_step_move_count(&moves, result, 0) != TSEP_OK ||
        tsep_result_step_move(&part, t, 2, result, 0, 0) != TSEP_OK ||
        tsep_result_get_stats(&stats, result) != TSEP_OK ||
        tsep_result_json(&length, NULL, 0, result) != TSEP_OK) {
      fprintf(stderr, "query call failed: %s\n", tsep_last_error_message());
      failed = 1;
    } else if (index != 1 || verdict != TSEP_VERDICT_SEPARABLE || steps != 1 || moves != 1 ||
               part != 1 || t[1] < 0.0 || (t[0] == 0.0 && t[1] == 0.0) || length == 0) {
      fprintf(stderr, "wrong answer: verdict %d, part %d moves by (%g, %g)\n", (int)verdict,
              (int)part, t[0], t[1]);
      failed = 1;
    }
  }
  options.query = TSEP_QUERY_OVERLAP; /* added in 0.3: nothing to overlap here */
  tsep_result_destroy(result);
  result = NULL;
  if (assembly != NULL) {
    tsep_overlap_info info;
    int32_t verdict = -1;
    info.struct_size = sizeof info;
    if (tsep_assembly_check(&result, assembly, &options) != TSEP_OK ||
        tsep_result_verdict(&verdict, result) != TSEP_OK ||
        tsep_result_overlap(&info, result) != TSEP_OK) {
      fprintf(stderr, "overlap call failed: %s\n", tsep_last_error_message());
      failed = 1;
    } else if (verdict != TSEP_VERDICT_SEPARABLE || info.available != 1 || info.found != 1 ||
               info.pair_count != 0 || info.total != 0.0) {
      fprintf(stderr, "wrong overlap answer: verdict %d\n", (int)verdict);
      failed = 1;
    }
  }
  tsep_result_destroy(result);
  result = NULL;
  if (assembly != NULL && check_disassembly(assembly) != 0) failed = 1;
  tsep_assembly_destroy(assembly);
  return failed;
}

/* Load options in C (added in 0.2): defaults, a negative index, a missing file. */
static int check_load_options(tsep_context* context) {
  tsep_load_options options;
  tsep_assembly* assembly = NULL;
  int failed = 0;

  if (tsep_load_options_init(&options, sizeof options) != TSEP_OK ||
      options.struct_size != sizeof options || options.problem != 0 || options.solution != 0) {
    return 1;
  }
  options.solution = -1;
  if (tsep_assembly_load_file_v2(&assembly, context, "no_such.xmpuzzle", &options) !=
      TSEP_ERROR_INVALID_ARGUMENT) {
    failed = 1;
  }
  options.solution = 7;
  if (tsep_assembly_load_file_v2(&assembly, context, "/nonexistent/tsep/no_such.xmpuzzle",
                                 &options) != TSEP_ERROR_IO ||
      assembly != NULL) {
    failed = 1;
  }
  return failed;
}

int main(void) {
  tsep_context* context = NULL;
  tsep_cell* cell = NULL;
  tsep_cell_result* result = NULL;
  tsep_cell_options options;
  const double a1[2] = {-1.0, 0.0};
  const double a2[2] = {2.0, 0.0};
  int32_t verdict = -1;
  int32_t count = 0;
  double u[2] = {0.0, 0.0};
  int failed = 0;

  if (tsep_abi_version() != TSEP_ABI_VERSION || strcmp(tsep_version(), "0.1.0") != 0) {
    fprintf(stderr, "version mismatch: %s, ABI %d\n", tsep_version(), (int)tsep_abi_version());
    return 1;
  }
  if (tsep_context_create(&context) != TSEP_OK || tsep_cell_create(&cell, context, 2) != TSEP_OK ||
      tsep_cell_add_row(cell, a1, TSEP_ROW_GE, -2.0) != TSEP_OK ||
      tsep_cell_add_row(cell, a2, TSEP_ROW_GE, 2.0) != TSEP_OK ||
      tsep_cell_options_init(&options, sizeof options) != TSEP_OK ||
      tsep_cell_test(&result, cell, &options) != TSEP_OK ||
      tsep_cell_result_verdict(&verdict, result) != TSEP_OK ||
      tsep_cell_result_direction(&count, u, 2, result) != TSEP_OK) {
    fprintf(stderr, "call failed: %s\n", tsep_last_error_message());
    failed = 1;
  } else if (verdict != TSEP_CELL_UNBOUNDED || count != 2 || u[0] != 0.0 ||
             (u[1] != 1.0 && u[1] != -1.0)) {
    fprintf(stderr, "wrong answer: verdict %d, direction (%g, %g)\n", (int)verdict, u[0], u[1]);
    failed = 1;
  }
  if (tsep_cell_create(NULL, context, 2) != TSEP_ERROR_INVALID_ARGUMENT) failed = 1;
  if (check_block_on_table(context) != 0) failed = 1;
  if (check_load_options(context) != 0) failed = 1;
  tsep_cell_result_destroy(result);
  tsep_cell_destroy(cell);
  tsep_context_destroy(context);
  return failed;
}
