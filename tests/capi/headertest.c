/* tsep.h compiled as strict C99 (-Wall -Wextra -pedantic -Werror): the header must stay plain C.
 * It also runs a tiny client, so a C caller's view of the ABI (types, out parameters) is used. */
#include "tsep/tsep.h"

#include <stdio.h>
#include <string.h>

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
  tsep_cell_result_destroy(result);
  tsep_cell_destroy(cell);
  tsep_context_destroy(context);
  return failed;
}
