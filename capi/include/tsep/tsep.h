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
#define TSEP_ERROR_UNSUPPORTED (-8)      /* not available yet: a query or dimension (CLI exit 64) */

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

/* ---- Assemblies (CONTRACT.md section 1) ----------------------------------------------- */

/* Named rigid parts in an initial placement, in the plane (dimension 2) or in space (3). Parts
 * are indexed 0..part_count-1 in the order they were added or appear in the file. */
typedef struct tsep_assembly tsep_assembly;

/* Assembly read from a tsep-assembly JSON file, or from a voxel puzzle recognised by its content
 * (BurrTools .xmpuzzle: problem 0, stored solution 0, others with tsep_assembly_load_file_v2;
 * DESIA .puz; docs/puzzles.md).
 * TSEP_ERROR_IO when the file cannot be read, TSEP_ERROR_BAD_INPUT when it is malformed (the
 * message names the part and the problem), TSEP_ERROR_UNSUPPORTED for a format or BurrTools grid
 * this version does not read. Only the form of the document is checked here; the geometry
 * (simple rings, overlap-free placement) is checked by tsep_assembly_check. */
TSEP_API int32_t tsep_assembly_load_file(tsep_assembly** out, tsep_context* context,
                                         const char* path);
/* The same from a JSON text (NUL-terminated). */
TSEP_API int32_t tsep_assembly_load_json(tsep_assembly** out, tsep_context* context,
                                         const char* json);

/* Which configuration of a file tsep_assembly_load_file_v2 reads (added in 0.2). A BurrTools
 * puzzle stores problems and, per problem, assembled solutions; the selected solution of the
 * selected problem gives the placement. Other formats have one configuration and ignore both. */
typedef struct tsep_load_options {
  size_t struct_size; /* the caller's sizeof(tsep_load_options), set by tsep_load_options_init */
  int32_t problem;    /* BurrTools problem, from 0 in file order (default 0) */
  int32_t solution;   /* stored solution of that problem, from 0 in file order (default 0) */
  /* STEP and BREP files (added in 0.2; docs/step.md): the linear deflection of the
   * tessellation in mm, finite; <= 0 (the default 0): derived from the model size. */
  double deflection;
  /* 1: every top-level sub-assembly instance of a STEP file is one rigid part; 0 (default):
   * every solid is a part. */
  int32_t rigid_subassemblies;
} tsep_load_options;

/* Fills *options with the defaults, as far as struct_size (the caller's sizeof) reaches; see
 * tsep_cell_options_init. Added in 0.2. */
TSEP_API int32_t tsep_load_options_init(tsep_load_options* options, size_t struct_size);

/* tsep_assembly_load_file with a choice of problem and solution (added in 0.2); options may be
 * NULL (problem 0, solution 0: the same as tsep_assembly_load_file). Errors as there, and:
 * TSEP_ERROR_INVALID_ARGUMENT for a negative problem or solution, TSEP_ERROR_STRUCT_SIZE for
 * options not initialised, TSEP_ERROR_BAD_INPUT for a problem or solution the BurrTools file does
 * not have (the message says how many it has). */
TSEP_API int32_t tsep_assembly_load_file_v2(tsep_assembly** out, tsep_context* context,
                                            const char* path, const tsep_load_options* options);

/* What an assembly was read from (tsep_assembly_file_format; added in 0.2). */
#define TSEP_FILE_FORMAT_NONE 0          /* built with tsep_assembly_create */
#define TSEP_FILE_FORMAT_TSEP_ASSEMBLY 1 /* a tsep-assembly JSON document (file or text) */
#define TSEP_FILE_FORMAT_BURRTOOLS 2     /* a BurrTools puzzle (.xmpuzzle, gzip or plain XML) */
#define TSEP_FILE_FORMAT_DESIA 3         /* a DESIA .puz voxel grid */
#define TSEP_FILE_FORMAT_STEP 4          /* a STEP file (ISO 10303-21), added in 0.2 */
#define TSEP_FILE_FORMAT_BREP 5          /* an OpenCASCADE BREP file, added in 0.2 */
#define TSEP_FILE_FORMAT_STL 6           /* an STL mesh (binary or ASCII), added in 0.2 */
#define TSEP_FILE_FORMAT_OBJ 7           /* a Wavefront OBJ mesh, added in 0.2 */

/* The TSEP_FILE_FORMAT_* the assembly was read from (chosen by content, not by suffix). Added in
 * 0.2. */
TSEP_API int32_t tsep_assembly_file_format(int32_t* out, const tsep_assembly* assembly);

/* New assembly without parts; dimension is 2 or 3 (else TSEP_ERROR_INVALID_ARGUMENT). Units are
 * "mm", the tolerance 0. */
TSEP_API int32_t tsep_assembly_create(tsep_assembly** out, tsep_context* context,
                                      int32_t dimension);
TSEP_API void tsep_assembly_destroy(tsep_assembly* assembly);

/* Appends a 2D part bounded by one polygon with holes: ring 0 is the outer ring, rings 1.. are
 * holes; ring k has ring_sizes[k] vertices, and xy holds x0, y0, x1, y1, ... over all rings in
 * order (2 * the sum of ring_sizes doubles). Rings close implicitly; their orientation is free.
 * fixed is 0 (the part may move) or 1 (it never moves). The name is copied.
 * TSEP_ERROR_INVALID_ARGUMENT: NULL pointers, a 3D assembly, ring_count < 1 or a negative ring
 * size. TSEP_ERROR_BAD_INPUT: an empty or already used name, or invalid geometry (fewer than 3
 * distinct vertices, non-finite coordinates, self-intersection, zero area, a hole not strictly
 * inside the outer ring or touching another hole). A rejected part leaves the assembly as it
 * was. */
TSEP_API int32_t tsep_assembly_add_polygon_part(tsep_assembly* assembly, const char* name,
                                                int32_t fixed, int32_t ring_count,
                                                const int32_t* ring_sizes, const double* xy);
/* Appends a part that is the union of box_count >= 1 axis-parallel boxes (they may touch or
 * overlap). coords holds per box xmin, ymin, xmax, ymax in a 2D assembly, xmin, ymin, zmin, xmax,
 * ymax, zmax in a 3D one. Errors as for tsep_assembly_add_polygon_part; a box needs min < max
 * and finite coordinates (TSEP_ERROR_BAD_INPUT). */
TSEP_API int32_t tsep_assembly_add_boxes_part(tsep_assembly* assembly, const char* name,
                                              int32_t fixed, int32_t box_count,
                                              const double* coords);
/* Appends a 3D part bounded by a closed triangle mesh (added in 0.2): vertex_count vertices,
 * xyz holding x0, y0, z0, x1, ... (3 * vertex_count doubles), and triangle_count triangles, each
 * three vertex indices from 0 in triangles (3 * triangle_count int32_t), oriented with outward
 * normals (counterclockwise seen from outside). The data are copied. TSEP_ERROR_INVALID_ARGUMENT:
 * NULL pointers, a 2D assembly, negative counts. TSEP_ERROR_BAD_INPUT: an empty or already used
 * name, non-finite coordinates, an index out of range, fewer than 4 vertices or triangles.
 * Closedness, orientation and self-intersection are checked by tsep_assembly_check, as for a
 * mesh in a file. */
TSEP_API int32_t tsep_assembly_add_mesh_part(tsep_assembly* assembly, const char* name,
                                             int32_t fixed, int32_t vertex_count, const double* xyz,
                                             int32_t triangle_count, const int32_t* triangles);
/* Appends a 3D part that is the union of piece_count >= 1 convex polyhedra (added in 0.3), each
 * the convex hull of its vertices: piece k has vertex_counts[k] vertices, and xyz holds x, y, z
 * of every vertex of every piece in order (3 * the sum of vertex_counts doubles); the pieces
 * may touch or overlap (the "convex_pieces" geometry of a tsep-assembly file). The data are
 * copied. TSEP_ERROR_INVALID_ARGUMENT: NULL pointers, a 2D assembly, piece_count < 1 or a
 * negative vertex count. TSEP_ERROR_BAD_INPUT: an empty or already used name, non-finite
 * coordinates, a piece with fewer than 4 vertices; a piece without volume (coplanar vertices)
 * is reported by tsep_assembly_check, as for a file. */
TSEP_API int32_t tsep_assembly_add_convex_part(tsep_assembly* assembly, const char* name,
                                               int32_t fixed, int32_t piece_count,
                                               const int32_t* vertex_counts, const double* xyz);
/* Contact tolerance in the assembly's units: finite and >= 0 (else INVALID_ARGUMENT). */
TSEP_API int32_t tsep_assembly_set_tolerance(tsep_assembly* assembly, double tolerance);
/* The tolerance model of the pair of parts a and b (added in 0.3; the "pairs" of the file,
 * docs/overlap.md): tolerance >= 0 gives the pair its own contact tolerance (a press fit),
 * < 0 leaves it the assembly's (or the query's); overlap 0 keeps the pair within its tolerance
 * in the overlap query, 1 lets it overlap more. A later rule for the same pair replaces the
 * earlier one. TSEP_ERROR_INVALID_ARGUMENT: a part out of range, a == b, a NaN or infinite
 * tolerance, overlap neither 0 nor 1. */
TSEP_API int32_t tsep_assembly_set_pair_rule(tsep_assembly* assembly, int32_t a, int32_t b,
                                             double tolerance, int32_t overlap);
/* Clearance required between parts a and b (added in 0.3; a rule's "clearance" in the file,
 * docs/overlap.md): clearance > 0 makes b grown by the cube [-c, c]^d an obstacle a may not
 * overlap, at the start and all along every plan (no contact, never closer than c along any
 * axis); the pair has no contact tolerance and never overlaps in the overlap query. It
 * replaces the pair's rule, as tsep_assembly_set_pair_rule does; clearance 0 removes the
 * pair's rule. A placement closer than the clearance is TSEP_ERROR_BAD_INPUT when checked.
 * TSEP_ERROR_INVALID_ARGUMENT: a part out of range, a == b, a negative, NaN or infinite
 * clearance. */
TSEP_API int32_t tsep_assembly_set_pair_clearance(tsep_assembly* assembly, int32_t a, int32_t b,
                                                  double clearance);
TSEP_API int32_t tsep_assembly_dimension(int32_t* out, const tsep_assembly* assembly);
TSEP_API int32_t tsep_assembly_part_count(int32_t* out, const tsep_assembly* assembly);
/* Name of part i (UTF-8), count-then-fill on bytes as in tsep_cell_result_direction_exact. */
TSEP_API int32_t tsep_assembly_part_name(size_t* length, char* buffer, size_t capacity,
                                         const tsep_assembly* assembly, int32_t i);
/* Index of the part with that name in *out, or -1 when there is none (not an error). */
TSEP_API int32_t tsep_assembly_find_part(int32_t* out, const tsep_assembly* assembly,
                                         const char* name);

/* ---- CAD files: STEP and BREP (added in 0.2; docs/step.md) ----------------------------- */

/* STEP and BREP files are read by libtsep_occt, a separate library that libtsep loads when the
 * first such file is opened (TSEP_OCCT_LIBRARY may name its full path; else it is looked for next
 * to libtsep and in the install directory), so that a client passing meshes or JSON never loads
 * OpenCASCADE. *available is 1 when it can be loaded, else 0; the text is its OpenCASCADE version
 * ("OpenCASCADE 7.6.3") or why it cannot be loaded, count-then-fill on bytes. Without it, loading
 * a STEP or BREP file fails with TSEP_ERROR_UNSUPPORTED and that reason. */
TSEP_API int32_t tsep_cad_support(int32_t* available, size_t* length, char* buffer,
                                  size_t capacity);

/* What a CAD file was read with. Fields are only appended; the library fills what fits in the
 * caller's struct_size. */
typedef struct tsep_cad_info {
  size_t struct_size;        /* set by the caller to sizeof(tsep_cad_info) */
  double deflection;         /* linear deflection of the tessellation used, mm */
  double angular_deflection; /* radians */
  double tolerance;          /* the assembly's contact tolerance, mm (derived, or as set) */
  int32_t rigid_subassemblies;
  double seconds_read;       /* reading and the CAD tree */
  double seconds_tessellate; /* meshing */
  double seconds_overlaps;   /* the overlap check on the exact B-rep */
} tsep_cad_info;

/* Fills *out for an assembly read from a STEP or BREP file; TSEP_ERROR_INVALID_ARGUMENT for
 * other assemblies (tsep_assembly_file_format tells them apart). */
TSEP_API int32_t tsep_assembly_cad_info(tsep_cad_info* out, const tsep_assembly* assembly);
/* The length unit the CAD file declares ("mm", "inch", ...; geometry is always converted to
 * mm), count-then-fill on bytes; "" for other assemblies. */
TSEP_API int32_t tsep_assembly_file_units(size_t* length, char* buffer, size_t capacity,
                                          const tsep_assembly* assembly);
/* The instance path of part i in the CAD tree ("as1/BOLT-ASSEMBLY#2/BOLT"), count-then-fill on
 * bytes; for assemblies not read from a CAD file, the part's name. */
TSEP_API int32_t tsep_assembly_part_path(size_t* length, char* buffer, size_t capacity,
                                         const tsep_assembly* assembly, int32_t i);

/* ---- Queries (CONTRACT.md sections 3 and 4) ------------------------------------------- */

#define TSEP_QUERY_SINGLE 0      /* one subset moves along one direction (Chapter 2) */
#define TSEP_QUERY_ONESHOT 1     /* every part its own constant velocity, m-handed (Chapter 2) */
#define TSEP_QUERY_SEQUENCE 2    /* translations in sequence until two groups are apart (Ch. 3) */
#define TSEP_QUERY_DISASSEMBLE 3 /* sequence, recursively on every group (from 0.2) */
#define TSEP_QUERY_EXPAND 4      /* the whole reachable component, then cell tests (from 0.2) */
#define TSEP_QUERY_OVERLAP 5     /* sequence allowing bounded overlap (3.5.2), from 0.3 */

#define TSEP_VERDICT_SEPARABLE 0
#define TSEP_VERDICT_NOT_SEPARABLE 1
#define TSEP_VERDICT_UNDECIDED 2 /* a limit was hit; tsep_result_reason says which */

/* The statistics of a running query so far (added in 0.2), passed to a tsep_progress_callback.
 * Borrowed for the call. struct_size is the library's sizeof(tsep_progress): fields are only
 * appended, so a client may read every field its own header declares. */
typedef struct tsep_progress {
  size_t struct_size; /* the library's sizeof(tsep_progress) */
  int64_t cells;      /* D-nodes so far (T; disassemble: summed over the groups so far) */
  int64_t door_tests; /* D */
  int64_t visited;    /* V */
  double seconds;     /* since the query started */
} tsep_progress;

/* Progress callback (added in 0.2): called about every 0.2 s while the search of sequence,
 * disassemble or expand runs, on the thread that called tsep_assembly_check (not at all by
 * single and oneshot, nor by a search that finishes sooner). Return 0 to go on, non-zero to
 * cancel: the query then stops soon and its result is undecided with reason "cancelled" (for
 * disassemble: the group being searched; groups already proven stuck still make the verdict
 * not_separable). The callback must not call into libtsep with the objects of this check, nor
 * longjmp out; if a C++ exception leaves it, the query stops and tsep_assembly_check returns
 * TSEP_ERROR_INTERNAL. */
typedef int32_t (*tsep_progress_callback)(const tsep_progress* progress, void* user_data);

typedef struct tsep_query_options {
  size_t struct_size;         /* the caller's sizeof(tsep_query_options), set by _init */
  int32_t query;              /* TSEP_QUERY_*; default TSEP_QUERY_DISASSEMBLE (CONTRACT.md) */
  double tolerance;           /* contact tolerance; < 0 (default -1): the assembly's own */
  double time_limit;          /* seconds, >= 0; 0 (default): none */
  int64_t max_cells;          /* search budget, >= 0; 0 (default): none */
  int32_t target;             /* part that alone must come free; -1 (default): all parts */
  int32_t min_hands;          /* 1: oneshot with the fewest distinct velocities; default 0 */
  const int32_t* fixed_parts; /* borrowed for the call: parts held still besides the fixed ones */
  int32_t fixed_count;        /* entries of fixed_parts (default 0; fixed_parts may be NULL) */
  int32_t reduction;          /* oneshot: 1 (default) base-cell reduction of the disjunctions
                               * (2.2.4), 0 off (for comparison); added in 0.2 */
  tsep_progress_callback progress; /* NULL (default): none; added in 0.2 */
  void* progress_user_data;        /* passed to progress as is (default NULL); added in 0.2 */
  /* The sequence search (sequence, disassemble, expand; all added in 0.2, a client whose
   * struct_size ends before one gets its default). Verdicts never depend on them; the counts,
   * the time and the plan found do. */
  int32_t order;                  /* TSEP_ORDER_*: expansion order (default depth first) */
  int32_t dnode_reduction;        /* TSEP_DNODE_REDUCTION_* (default AUTO) */
  int32_t decouple;               /* 1 (default): independent subproblems searched apart; 0 off */
  int32_t difference_constraints; /* 1 (default): graph algorithms for axis-parallel parts; 0:
                                   * always the simplex (for comparison) */
  /* Precedence constraints (sequence, disassemble, expand; added in 0.2): before_count pairs
   * (A, B) as before_parts[2k], before_parts[2k + 1], borrowed for the call: B may leave the
   * group of the fixed parts only when A leaves it too, in a group of its own. Default none. */
  const int32_t* before_parts;
  int32_t before_count;
  /* sequence on 3D parts made of boxes with integer corners (voxel puzzles): 1 (default) first a
   * search over integer placements with unit axis moves of groups (BurrTools' move model), whose
   * plan is the answer when it finds one; 0: the exact search only (for comparison). Added in
   * 0.2. */
  int32_t grid_search;
  /* At most this many moving groups (distinct non-zero translations) in every plan step of
   * sequence, disassemble and expand, and hands of oneshot; 0 (default): no bound, else >= 1.
   * A plan that cannot be rewritten within the bound gives not_separable when no motion within
   * the bound can start (the contacts at the start), else undecided, reason "group_bound";
   * not_separable stays a proof (docs/sequence.md). Added in 0.2. */
  int32_t max_groups;
  /* Bytes of resident memory of the whole process, >= 0; 0 (default): no limit. Checked where
   * the time limit is (about every 0.2 s while pieces and floorgraphs are built, every search
   * step): past it the answer is undecided, reason "memory_limit". Added in 0.3. */
  int64_t max_memory;
  /* overlap: the largest overlap (a penetration depth, in the assembly's units) a pair may be
   * given; < 0 (default -1): 5 % of the largest extent of the assembly's bounding box; finite.
   * Added in 0.3. */
  double max_overlap;
} tsep_query_options;

/* Expansion orders of the sequence search (3.5.1; docs/sequence.md). */
#define TSEP_ORDER_DEPTH_FIRST 0 /* the new successors first, in the order found (Table 3.1) */
#define TSEP_ORDER_H 1           /* successors by the length of the step to their door */
#define TSEP_ORDER_H0 2          /* successors by their door's distance from the start */
#define TSEP_ORDER_COUNTERS 3    /* floorgraph-node counters: the least visited D-node next */
#define TSEP_ORDER_ACTIVE 4      /* fewest active parts: switches between active parts first */

/* D-node reduction of the sequence search (3.4.4). */
#define TSEP_DNODE_REDUCTION_AUTO 0    /* triples, unless the difference engine applies */
#define TSEP_DNODE_REDUCTION_NONE 1    /* the basic algorithm (Table 3.1) */
#define TSEP_DNODE_REDUCTION_TRIPLES 2 /* guards by triples (3.4.4.1, Table 3.3) */
#define TSEP_DNODE_REDUCTION_CONSTRUCTION                \
  3 /* the first D-node constructed (3.4.4.2), LP checks \
     */

/* Fills *options with the defaults, as far as struct_size (the caller's sizeof) reaches; see
 * tsep_cell_options_init. */
TSEP_API int32_t tsep_query_options_init(tsep_query_options* options, size_t struct_size);

/* The answer of a query: verdict, groups, plan, velocities, statistics. It keeps what it needs
 * of the assembly (dimension, part names), so the assembly may be destroyed or changed after
 * the check; destroy the result before its assembly's context. */
typedef struct tsep_result tsep_result;

/* Checks the geometry of the assembly, its initial placement, and runs the query of options
 * (NULL: the defaults). The verdict is in the result, never in the status.
 * TSEP_ERROR_BAD_INPUT: invalid geometry or an overlapping initial placement (the message
 * names every overlapping pair and by how much). TSEP_ERROR_UNSUPPORTED: a query or dimension
 * this version cannot answer (the message says which are available).
 * TSEP_ERROR_INVALID_ARGUMENT: an unknown query, a NaN or infinite tolerance or time limit, a
 * negative limit (time, cells, memory), a part index out of range, min_hands, reduction, decouple,
 * difference_constraints or grid_search neither 0 nor 1, a negative max_groups, an unknown order or
 * dnode_reduction, a precedence pair with a part out of range or twice the same part.
 * TSEP_ERROR_STRUCT_SIZE: options not initialised. TSEP_ERROR_INTERNAL: a plan failed its
 * independent exact verification (a bug), or a C++ exception left the progress callback. */
TSEP_API int32_t tsep_assembly_check(tsep_result** out, const tsep_assembly* assembly,
                                     const tsep_query_options* options);
TSEP_API void tsep_result_destroy(tsep_result* result);

/* TSEP_QUERY_* that produced the result. */
TSEP_API int32_t tsep_result_query(int32_t* out, const tsep_result* result);
/* TSEP_VERDICT_*. */
TSEP_API int32_t tsep_result_verdict(int32_t* out, const tsep_result* result);
/* Why the result is undecided: "time_limit", "cell_limit", "memory_limit", "cancelled" or
 * "group_bound"
 * (max_groups); "" otherwise.
 * Count-then-fill on bytes as in tsep_cell_result_direction_exact. */
TSEP_API int32_t tsep_result_reason(size_t* length, char* buffer, size_t capacity,
                                    const tsep_result* result);
/* 1 when the plan passed the independent exact check (always, for a result with a plan); 0 when
 * there is no plan. */
TSEP_API int32_t tsep_result_verified(int32_t* out, const tsep_result* result);
/* Dimension and number of parts of the checked assembly. */
TSEP_API int32_t tsep_result_dimension(int32_t* out, const tsep_result* result);
TSEP_API int32_t tsep_result_part_count(int32_t* out, const tsep_result* result);
/* Number of distinct non-zero velocities (oneshot, single); -1 for other queries and without a
 * plan. */
TSEP_API int32_t tsep_result_hands(int32_t* out, const tsep_result* result);
/* With min_hands: 1 when tsep_result_hands is the proven minimum, 0 when a limit stopped the
 * proof (the motion is valid, fewer hands may exist); -1 without min_hands or without a plan. */
TSEP_API int32_t tsep_result_hands_minimal(int32_t* out, const tsep_result* result);

/* Groups of parts that are apart at the end of the plan (none unless separable). */
TSEP_API int32_t tsep_result_group_count(int32_t* out, const tsep_result* result);
/* Part indices of group g, count-then-fill: *count receives the group's size; parts may be NULL
 * to ask for it, otherwise capacity must be at least the count. g out of range: INVALID_ARGUMENT.
 */
TSEP_API int32_t tsep_result_group(int32_t* count, int32_t* parts, int32_t capacity,
                                   const tsep_result* result, int32_t g);

/* Steps of the plan, executed in order (0 when there is no plan; single and oneshot: 1). Each
 * step is one straight simultaneous motion of its moves; parts without a move rest. */
TSEP_API int32_t tsep_result_step_count(int32_t* out, const tsep_result* result);
TSEP_API int32_t tsep_result_step_move_count(int32_t* out, const tsep_result* result, int32_t step);
/* Move `move` of step `step`: *part receives the part index, translation its vector (dimension
 * entries; capacity must be at least the dimension, else TSEP_ERROR_BUFFER_TOO_SMALL). translation
 * may be NULL to read the part only. Indices out of range: INVALID_ARGUMENT. */
TSEP_API int32_t tsep_result_step_move(int32_t* part, double* translation, int32_t capacity,
                                       const tsep_result* result, int32_t step, int32_t move);
/* Velocity of part i (oneshot, single), count-then-fill doubles as in tsep_cell_result_direction:
 * *count receives the dimension, or 0 when the result has no velocities. */
TSEP_API int32_t tsep_result_velocity(int32_t* count, double* values, int32_t capacity,
                                      const tsep_result* result, int32_t i);

/* ---- The disassembly tree (query disassemble; added in 0.2) ------------------------------ */

/* A disassemble result holds a tree: every node is a group of parts with the sequence query's
 * answer for that group alone, from the placement its parent's plan left it in; its children
 * are the groups it falls into (in the order of its groups), each disassembled in turn. A single
 * part is a separable leaf without a plan; a stuck group a not_separable leaf; a group whose
 * search hit a limit (or was cancelled) an undecided leaf. The nodes are numbered in preorder:
 * node 0 is the root (all parts; its groups and plan are those of tsep_result_group and
 * tsep_result_step_*), and every node comes before its children, a child's subtree before its
 * next sibling. The result's verdict is separable when every leaf is a single part,
 * not_separable when some group is stuck, undecided otherwise. Node indices outside
 * [0, node count) are INVALID_ARGUMENT. */

/* Number of nodes of the tree; 0 when the result has none (queries other than disassemble). */
TSEP_API int32_t tsep_result_node_count(int32_t* out, const tsep_result* result);

typedef struct tsep_node_info {
  size_t struct_size;  /* set by the caller to sizeof(tsep_node_info) */
  int32_t parent;      /* node index of the parent; -1 for the root */
  int32_t verdict;     /* TSEP_VERDICT_* of this group alone */
  int32_t part_count;  /* parts of the group (1 for a single-part leaf) */
  int32_t group_count; /* groups it falls into (separable; a single part: 1, itself); else 0 */
  int32_t child_count; /* children: one per group of a separable node of two or more parts */
  int32_t step_count;  /* steps of its plan (0: a leaf, or the groups were apart already) */
} tsep_node_info;

/* Fills the fields of *out that fit in out->struct_size (which the caller sets) for node. */
TSEP_API int32_t tsep_result_node_info(tsep_node_info* out, const tsep_result* result,
                                       int32_t node);
/* Node index of child c (in [0, child count)) of node. */
TSEP_API int32_t tsep_result_node_child(int32_t* out, const tsep_result* result, int32_t node,
                                        int32_t c);
/* Part indices of the node's group, count-then-fill as tsep_result_group. */
TSEP_API int32_t tsep_result_node_parts(int32_t* count, int32_t* parts, int32_t capacity,
                                        const tsep_result* result, int32_t node);
/* Part indices of group g of the node, count-then-fill as tsep_result_group. */
TSEP_API int32_t tsep_result_node_group(int32_t* count, int32_t* parts, int32_t capacity,
                                        const tsep_result* result, int32_t node, int32_t g);
/* Why the node is undecided ("time_limit", "cell_limit", "cancelled"; "" otherwise),
 * count-then-fill on bytes as tsep_result_reason. */
TSEP_API int32_t tsep_result_node_reason(size_t* length, char* buffer, size_t capacity,
                                         const tsep_result* result, int32_t node);
/* The node's plan, as tsep_result_step_move_count and tsep_result_step_move: it moves only the
 * node's parts (part indices of the whole assembly), starting from where the parent's plan left
 * them; every plan of the tree passed the independent exact check. */
TSEP_API int32_t tsep_result_node_step_move_count(int32_t* out, const tsep_result* result,
                                                  int32_t node, int32_t step);
TSEP_API int32_t tsep_result_node_step_move(int32_t* part, double* translation, int32_t capacity,
                                            const tsep_result* result, int32_t node, int32_t step,
                                            int32_t move);

/* What blocks what along the axes (3D answers of single, sequence and disassemble that are not
 * separable; added in 0.2): for every part of the group that stayed together (the whole
 * assembly; for disassemble the first stuck or undecided group of the tree), the parts that
 * block its straight motion out for ever along each axis direction, the others resting.
 * *out: how many parts are described (0 when there is no such answer). */
TSEP_API int32_t tsep_result_axis_blocking_count(int32_t* out, const tsep_result* result);
/* Entry `index` (in [0, count)): *part, its part index. */
TSEP_API int32_t tsep_result_axis_blocking_part(int32_t* part, const tsep_result* result,
                                                int32_t index);
/* Entry `index`: the parts blocking it along `direction` (0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z;
 * none: free that way), count-then-fill as tsep_result_group. */
TSEP_API int32_t tsep_result_axis_blockers(int32_t* count, int32_t* parts, int32_t capacity,
                                           const tsep_result* result, int32_t index,
                                           int32_t direction);

/* The overlap query's answer (added in 0.3; CONTRACT.md section 4 "overlap", docs/overlap.md).
 * available 0: the result is of another query (the other fields are zero). */
typedef struct tsep_overlap_info {
  size_t struct_size; /* set by the caller to sizeof(tsep_overlap_info) */
  int32_t available;
  int32_t found;            /* 1: a plan within the bound was found (total and max are its) */
  double total;             /* sum of the pairs' amounts */
  double max;               /* the largest pair amount */
  double contact_max;       /* the deepest contact of the plan */
  double least_contact_max; /* the least depth every contact can be kept within (another plan
                             * may need less in all by going deeper at one contact) */
  double bound;             /* the largest contact depth allowed */
  double lower;             /* proven: no plan keeps every contact within it */
  double resolution;  /* the depths searched are multiples of it (2^-30 of the bound's order) */
  int32_t minimal;    /* 1: the least possible depth is in (lower, least_contact_max], lower
                       * being least_contact_max rounded up to the resolution less one step */
  int32_t pair_count; /* pairs that overlap beyond their tolerance */
  int64_t searches;   /* sequence searches run */
} tsep_overlap_info;

TSEP_API int32_t tsep_result_overlap(tsep_overlap_info* out, const tsep_result* result);
/* Pair `index` (in [0, pair_count)): its parts (*a < *b), amount (the sum of its contacts'
 * depths, in the assembly's units), the plan step where it is deepest, how many contacts and
 * features it has. */
TSEP_API int32_t tsep_result_overlap_pair(int32_t* a, int32_t* b, double* amount, int32_t* step,
                                          int32_t* contact_count, int32_t* feature_count,
                                          const tsep_result* result, int32_t index);
/* Contact `contact` of pair `index`, deepest first: its depth, the step where it is deepest and
 * its outward unit normal in the relative position p_a - p_b (dimension entries; capacity >=
 * the dimension), along which part a backs out of it. */
TSEP_API int32_t tsep_result_overlap_contact(double* depth, int32_t* step, double* direction,
                                             int32_t capacity, const tsep_result* result,
                                             int32_t index, int32_t contact);

#define TSEP_FEATURE_EDGE 0     /* 2D: an edge of the part's rings */
#define TSEP_FEATURE_TRIANGLE 1 /* 3D: a triangle of its mesh */
#define TSEP_FEATURE_BOX_FACE 2 /* 3D: face 6 * box + f of its boxes (-x, +x, -y, +y, -z, +z) */
#define TSEP_FEATURE_PIECE 3    /* 3D: one of its convex pieces */

/* Feature `feature` of pair `index`: the part it belongs to, its kind (TSEP_FEATURE_*), its
 * index in the part and, for a triangle of a STEP or BREP part, its B-rep face (from 1; else -1)
 * (docs/overlap.md; the points are in tsep_result_json). */
TSEP_API int32_t tsep_result_overlap_feature(int32_t* part, int32_t* kind, int32_t* feature_index,
                                             int32_t* face, const tsep_result* result,
                                             int32_t index, int32_t feature);

typedef struct tsep_result_stats {
  size_t struct_size;          /* set by the caller to sizeof(tsep_result_stats) */
  int64_t cells;               /* D-nodes in the search tree (T of Tables 6.2/6.3) */
  int64_t door_tests;          /* D */
  int64_t visited;             /* candidates already seen (V) */
  int64_t unboundedness_tests; /* cell tests (Chapter 4) */
  int64_t lp_solves;           /* LPs solved */
  double seconds;              /* wall time of the query */
  int64_t disjunctions;        /* oneshot: pairs needing a disjunction (initially separated) */
  int64_t disjunctions_left;   /* oneshot: of those, left after the base-cell reduction */
  int64_t subproblems; /* sequence: searches on parts of the assembly (independent subproblems,
                        * 3.5.3); 0 when searched as one; added in 0.2 */
} tsep_result_stats;

/* Fills the fields of *out that fit in out->struct_size (which the caller sets); zeros where
 * the query has none. (Not tsep_result_stats: in C that name is taken by the typedef.) */
TSEP_API int32_t tsep_result_get_stats(tsep_result_stats* out, const tsep_result* result);
/* The tsep-result JSON document (CONTRACT.md section 4, one line), count-then-fill on bytes as
 * in tsep_cell_result_direction_exact. */
TSEP_API int32_t tsep_result_json(size_t* length, char* buffer, size_t capacity,
                                  const tsep_result* result);
/* An SVG drawing of a 2D result (the initial placement with a velocity arrow per moving part,
 * then the parts along the plan), count-then-fill on bytes as tsep_result_json.
 * TSEP_ERROR_UNSUPPORTED for 3D results. */
TSEP_API int32_t tsep_result_svg(size_t* length, char* buffer, size_t capacity,
                                 const tsep_result* result);
/* Writes the CAD file of the checked assembly again as STEP (AP214, mm) with every part moved
 * by its total translation in the result's plan (disassemble: the sum over the tree, so every
 * part stands where the complete disassembly leaves it): an exploded view any CAD system opens.
 * Names and the tree are kept. TSEP_ERROR_UNSUPPORTED when the assembly was not read from a STEP
 * or BREP file or libtsep_occt is missing; TSEP_ERROR_IO when the file cannot be written. Added
 * in 0.3. */
TSEP_API int32_t tsep_result_write_exploded_step(const tsep_result* result, const char* path);

#ifdef __cplusplus
}
#endif

#endif /* TSEP_TSEP_H */
