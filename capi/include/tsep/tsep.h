/*
 * tsep.h — the stable C ABI of libtsep.
 *
 * tsep decides exactly whether the parts of an assembly can be separated by translations.
 * This header is the only installed header of libtsep; it is C99 and C++ compatible.
 *
 * Rules (docs/capi.md): opaque handles; every function returns an int32_t status (TSEP_OK or a
 * negative TSEP_ERROR_*), never a verdict; output parameters come first; objects the caller gets
 * through `T** out` are owned by the caller and freed with the matching _destroy (destroy(NULL)
 * is a no-op); variable-length data is count-then-fill; options structs start with struct_size
 * and are filled by their _init function (which takes the caller's sizeof); the last error
 * message is thread-local.
 *
 * SPDX-License-Identifier: GPL-3.0-or-later
 */
#ifndef TSEP_TSEP_H
#define TSEP_TSEP_H

#include <stddef.h>
#include <stdint.h>

#include "tsep/tsep_export.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Versions ------------------------------------------------------------------------- */

#define TSEP_VERSION_MAJOR 0
#define TSEP_VERSION_MINOR 1
#define TSEP_VERSION_PATCH 0
/* ABI major: the SONAME of libtsep (libtsep.so.1). */
#define TSEP_ABI_VERSION 1

/* Run-time version string, e.g. "0.1.0" (static storage). */
TSEP_API const char* tsep_version(void);
/* Run-time ABI major; a client compares it with TSEP_ABI_VERSION. */
TSEP_API int32_t tsep_abi_version(void);

/* ---- Status codes --------------------------------------------------------------------- */

#define TSEP_OK 0
#define TSEP_ERROR_INVALID_ARGUMENT (-1) /* NULL where an object is needed, bad value */
#define TSEP_ERROR_STRUCT_SIZE (-2)      /* options struct_size too small or not initialised */
#define TSEP_ERROR_OUT_OF_MEMORY (-3)
#define TSEP_ERROR_BAD_INPUT (-4)        /* malformed file or geometry (CLI exit 65) */
#define TSEP_ERROR_IO (-5)               /* file missing or unreadable (CLI exit 66) */
#define TSEP_ERROR_BUFFER_TOO_SMALL (-6) /* count-then-fill: capacity below the count */
#define TSEP_ERROR_INTERNAL (-7)         /* a bug (CLI exit 70) */

/* Static English description of a status code; never NULL. */
TSEP_API const char* tsep_status_string(int32_t status);
/* Message of the last failed call on this thread ("" if none); valid until the next call. */
TSEP_API const char* tsep_last_error_message(void);

/* ---- Context -------------------------------------------------------------------------- */

/* A context holds shared settings and caches. Objects created in a context must be destroyed
 * before it. A context and its objects are used by one thread at a time; separate contexts may
 * be used concurrently. */
typedef struct tsep_context tsep_context;

TSEP_API int32_t tsep_context_create(tsep_context** out);
TSEP_API void tsep_context_destroy(tsep_context* context);

/* ---- Cells and linear unboundedness testing (Chapter 4) -------------------------------- */

/* A convex cell {x in R^d : a_i.x >= b_i, a_j.x = b_j}. */
typedef struct tsep_cell tsep_cell;

#define TSEP_ROW_GE 0 /* a.x >= b */
#define TSEP_ROW_EQ 1 /* a.x  = b */

#define TSEP_METHOD_NEW 0    /* Table 4.1: rank, then one feasibility test */
#define TSEP_METHOD_SIMPLE 1 /* Section 4.1.2: up to 2d feasibility tests */

#define TSEP_CELL_UNBOUNDED 0
#define TSEP_CELL_BOUNDED 1
#define TSEP_CELL_EMPTY 2

/* New empty cell of the given dimension (>= 1). */
TSEP_API int32_t tsep_cell_create(tsep_cell** out, tsep_context* context, int32_t dimension);
/* Cell read from a tsep-cell JSON file (CONTRACT.md section 2). TSEP_ERROR_IO when the file
 * cannot be read, TSEP_ERROR_BAD_INPUT when it is malformed (see tsep_last_error_message). */
TSEP_API int32_t tsep_cell_load_file(tsep_cell** out, tsep_context* context, const char* path);
/* The same from a JSON text (NUL-terminated). */
TSEP_API int32_t tsep_cell_load_json(tsep_cell** out, tsep_context* context, const char* json);
TSEP_API void tsep_cell_destroy(tsep_cell* cell);

/* Appends the row a.x >= b (TSEP_ROW_GE) or a.x = b (TSEP_ROW_EQ); a has dimension entries.
 * Coefficients must be finite. */
TSEP_API int32_t tsep_cell_add_row(tsep_cell* cell, const double* a, int32_t type, double b);
/* The same with a sparse a: count pairs (index[k], value[k]), indices in [0, dimension). */
TSEP_API int32_t tsep_cell_add_row_sparse(tsep_cell* cell, int32_t count, const int32_t* index,
                                          const double* value, int32_t type, double b);
TSEP_API int32_t tsep_cell_dimension(int32_t* out, const tsep_cell* cell);
TSEP_API int32_t tsep_cell_row_count(int32_t* out, const tsep_cell* cell);

typedef struct tsep_cell_options {
  size_t struct_size; /* the caller's sizeof(tsep_cell_options), set by tsep_cell_options_init */
  int32_t method;     /* TSEP_METHOD_NEW (default) or TSEP_METHOD_SIMPLE */
} tsep_cell_options;

/* Fills *options with the defaults. struct_size is the caller's sizeof(tsep_cell_options): the
 * library writes only the fields that fit in it, so a client compiled against an older, shorter
 * struct stays safe when fields are appended. */
TSEP_API int32_t tsep_cell_options_init(tsep_cell_options* options, size_t struct_size);

/* The answer of a cell test, with its exactly re-checked certificate. */
typedef struct tsep_cell_result tsep_cell_result;

/* Tests the cell for emptiness and unboundedness. options may be NULL (defaults). The verdict
 * is in the result, never in the status. */
TSEP_API int32_t tsep_cell_test(tsep_cell_result** out, const tsep_cell* cell,
                                const tsep_cell_options* options);
TSEP_API void tsep_cell_result_destroy(tsep_cell_result* result);

/* TSEP_CELL_UNBOUNDED, TSEP_CELL_BOUNDED or TSEP_CELL_EMPTY. */
TSEP_API int32_t tsep_cell_result_verdict(int32_t* out, const tsep_cell_result* result);
/* Unbounded direction u (a.u >= 0 for >= rows, a.u = 0 for = rows, u != 0), count-then-fill:
 * *count receives the number of entries (the dimension, or 0 unless unbounded); values may be
 * NULL to ask for the count only, otherwise capacity must be at least the count. */
TSEP_API int32_t tsep_cell_result_direction(int32_t* count, double* values, int32_t capacity,
                                            const tsep_cell_result* result);
/* 1 when the doubles of tsep_cell_result_direction are the exact direction, 0 when they are the
 * nearest doubles of it (the exact integers are in tsep_cell_result_direction_exact). */
TSEP_API int32_t tsep_cell_result_direction_is_exact(int32_t* out, const tsep_cell_result* result);
/* Entry i of the exact direction (a primitive integer vector) as decimal text, count-then-fill
 * on bytes: *length receives the length without the NUL; buffer may be NULL to ask for it,
 * otherwise capacity must be at least length + 1. */
TSEP_API int32_t tsep_cell_result_direction_exact(size_t* length, char* buffer, size_t capacity,
                                                  const tsep_cell_result* result, int32_t i);

typedef struct tsep_cell_stats {
  size_t struct_size;        /* set by the caller to sizeof(tsep_cell_stats) */
  int32_t lp_solves;         /* LPs solved */
  int32_t feasibility_tests; /* homogeneous feasibility tests (simple method: up to 2d) */
  int32_t decided_by_step;   /* new method: 1, 2 or 3 (Table 4.1); 0 otherwise */
  int32_t rank;              /* rank of the homogeneous system, -1 when not computed */
  double seconds;            /* whole test, exact certificate included */
  double seconds_exact;      /* exact certificate alone */
} tsep_cell_stats;

/* Fills the fields of *out that fit in out->struct_size (which the caller sets). */
TSEP_API int32_t tsep_cell_result_stats(tsep_cell_stats* out, const tsep_cell_result* result);
/* 1 when the certificate was re-checked in exact arithmetic (always, for a returned result). */
TSEP_API int32_t tsep_cell_result_verified(int32_t* out, const tsep_cell_result* result);
/* The tsep-cell-result JSON document (CONTRACT.md section 4), count-then-fill on bytes as in
 * tsep_cell_result_direction_exact. */
TSEP_API int32_t tsep_cell_result_json(size_t* length, char* buffer, size_t capacity,
                                       const tsep_cell_result* result);

#ifdef __cplusplus
}
#endif

#endif /* TSEP_TSEP_H */
