/* A minimal C client of libtsep (docs/capi.md): reads an assembly file (tsep-assembly JSON, STEP,
 * BREP, STL, OBJ or a voxel puzzle), runs one query and prints the verdict and the plan.
 *
 *   check FILE [single|oneshot|sequence|disassemble|expand]
 *
 * Exit status: 0 separable, 1 not separable, 2 undecided, 3 an error (the library's message on
 * stderr). Built against the installed package by CMakeLists.txt next to it (find_package) or by
 *   cc check.c $(pkg-config --cflags --libs tsep)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <tsep/tsep.h>

static int fail(const char* what) {
  fprintf(stderr, "check: %s: %s\n", what, tsep_last_error_message());
  return 3;
}

static int32_t query_of(const char* name) {
  static const char* const names[] = {"single", "oneshot", "sequence", "disassemble", "expand"};
  static const int32_t queries[] = {TSEP_QUERY_SINGLE, TSEP_QUERY_ONESHOT, TSEP_QUERY_SEQUENCE,
                                    TSEP_QUERY_DISASSEMBLE, TSEP_QUERY_EXPAND};
  size_t i;
  for (i = 0; i < sizeof names / sizeof names[0]; ++i) {
    if (strcmp(name, names[i]) == 0) return queries[i];
  }
  return -1;
}

/* Part i's name in a new buffer (free it), count-then-fill: the length first, then the bytes. */
static char* part_name(const tsep_assembly* assembly, int32_t i) {
  size_t length = 0;
  char* name;
  if (tsep_assembly_part_name(&length, NULL, 0, assembly, i) != TSEP_OK) return NULL;
  name = malloc(length + 1);
  if (name != NULL && tsep_assembly_part_name(&length, name, length + 1, assembly, i) != TSEP_OK) {
    free(name);
    return NULL;
  }
  return name;
}

/* The steps of the result's plan (for disassemble: the first group's), one move per line. */
static int print_plan(const tsep_result* result, const tsep_assembly* assembly, int32_t dim) {
  int32_t steps = 0, s, m;
  if (tsep_result_step_count(&steps, result) != TSEP_OK) return fail("steps");
  for (s = 0; s < steps; ++s) {
    int32_t moves = 0;
    if (tsep_result_step_move_count(&moves, result, s) != TSEP_OK) return fail("moves");
    for (m = 0; m < moves; ++m) {
      int32_t part = -1;
      double t[3] = {0.0, 0.0, 0.0};
      char* name;
      if (tsep_result_step_move(&part, t, 3, result, s, m) != TSEP_OK) return fail("move");
      if ((name = part_name(assembly, part)) == NULL) return fail("part name");
      printf("step %d: %s by (%g, %g", (int)(s + 1), name, t[0], t[1]);
      if (dim == 3) printf(", %g", t[2]);
      printf(")\n");
      free(name);
    }
  }
  return 0;
}

int main(int argc, char** argv) {
  tsep_context* context = NULL;
  tsep_assembly* assembly = NULL;
  tsep_result* result = NULL;
  tsep_query_options options;
  int32_t verdict = -1, dim = 0, parts = 0;
  int status = 3;

  if (argc < 2 || argc > 3) {
    fprintf(stderr, "usage: check FILE [single|oneshot|sequence|disassemble|expand]\n");
    return 3;
  }
  if (tsep_abi_version() != TSEP_ABI_VERSION) {
    fprintf(stderr, "check: built for ABI %d, libtsep has %d\n", TSEP_ABI_VERSION,
            (int)tsep_abi_version());
    return 3;
  }
  if (tsep_query_options_init(&options, sizeof options) != TSEP_OK) return fail("options");
  if (argc == 3 && (options.query = query_of(argv[2])) < 0) {
    fprintf(stderr, "check: unknown query %s\n", argv[2]);
    return 3;
  }
  if (tsep_context_create(&context) != TSEP_OK) return fail("context");
  if (tsep_assembly_load_file(&assembly, context, argv[1]) != TSEP_OK) {
    status = fail(argv[1]);
  } else if (tsep_assembly_dimension(&dim, assembly) != TSEP_OK ||
             tsep_assembly_part_count(&parts, assembly) != TSEP_OK) {
    status = fail("assembly");
  } else if (tsep_assembly_check(&result, assembly, &options) != TSEP_OK ||
             tsep_result_verdict(&verdict, result) != TSEP_OK) {
    status = fail("check");
  } else {
    printf("tsep %s: %dD assembly of %d parts\n", tsep_version(), (int)dim, (int)parts);
    if (verdict == TSEP_VERDICT_UNDECIDED) {
      char reason[64] = "";
      size_t length = 0;
      /* The reasons are short words; a longer one would be an error here, not an overrun. */
      tsep_result_reason(&length, reason, sizeof reason, result);
      printf("undecided (%s)\n", reason);
      status = 2;
    } else {
      printf("%s\n", verdict == TSEP_VERDICT_SEPARABLE ? "separable" : "not separable");
      status = verdict == TSEP_VERDICT_SEPARABLE ? 0 : 1;
      if (print_plan(result, assembly, dim) != 0) status = 3;
    }
  }
  /* Results and assemblies before their context. */
  tsep_result_destroy(result);
  tsep_assembly_destroy(assembly);
  tsep_context_destroy(context);
  return status;
}
