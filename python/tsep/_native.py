"""The ctypes binding of libtsep (tsep.h): finds the library, declares every function used,
checks the ABI version. The only module of the package that uses ctypes.

The library is looked for, in order: the file named by the environment variable
TSEP_LIBRARY; a copy next to this package (bundled); the library directory of the prefix the
package is installed in (<prefix>/lib/python3/dist-packages/tsep -> <prefix>/lib and
<prefix>/lib/<multiarch>); the dynamic linker's search path (libtsep.so.1).
"""
import ctypes
import glob
import os

ABI_VERSION = 1  # TSEP_ABI_VERSION of the tsep.h this binding follows

OK = 0
ERROR_INVALID_ARGUMENT = -1
ERROR_STRUCT_SIZE = -2
ERROR_OUT_OF_MEMORY = -3
ERROR_BAD_INPUT = -4
ERROR_IO = -5
ERROR_BUFFER_TOO_SMALL = -6
ERROR_INTERNAL = -7
ERROR_UNSUPPORTED = -8

QUERIES = {"single": 0, "oneshot": 1, "sequence": 2, "disassemble": 3, "expand": 4,
           "overlap": 5}
ORDERS = {"depth_first": 0, "h": 1, "h0": 2, "counters": 3, "active": 4}
DNODE_REDUCTIONS = {"auto": 0, "none": 1, "triples": 2, "construct": 3}
VERDICTS = {0: "separable", 1: "not_separable", 2: "undecided"}
CELL_VERDICTS = {0: "unbounded", 1: "bounded", 2: "empty"}
CELL_METHODS = {"new": 0, "simple": 1}
ROW_GE, ROW_EQ = 0, 1
FILE_FORMATS = {0: None, 1: "tsep-assembly", 2: "burrtools", 3: "desia", 4: "step", 5: "brep",
                6: "stl", 7: "obj"}

i32 = ctypes.c_int32
i64 = ctypes.c_int64
size_t = ctypes.c_size_t
dbl = ctypes.c_double
vp = ctypes.c_void_p
P = ctypes.POINTER


class Progress(ctypes.Structure):
    _fields_ = [("struct_size", size_t), ("cells", i64), ("door_tests", i64),
                ("visited", i64), ("seconds", dbl)]


PROGRESS_CALLBACK = ctypes.CFUNCTYPE(i32, P(Progress), vp)


class QueryOptions(ctypes.Structure):
    _fields_ = [("struct_size", size_t), ("query", i32), ("tolerance", dbl),
                ("time_limit", dbl), ("max_cells", i64), ("target", i32), ("min_hands", i32),
                ("fixed_parts", P(i32)), ("fixed_count", i32), ("reduction", i32),
                ("progress", PROGRESS_CALLBACK), ("progress_user_data", vp), ("order", i32),
                ("dnode_reduction", i32), ("decouple", i32), ("difference_constraints", i32),
                ("before_parts", P(i32)), ("before_count", i32), ("grid_search", i32),
                ("max_groups", i32), ("max_memory", i64), ("max_overlap", dbl)]


class LoadOptions(ctypes.Structure):
    _fields_ = [("struct_size", size_t), ("problem", i32), ("solution", i32),
                ("deflection", dbl), ("rigid_subassemblies", i32)]


class CellOptions(ctypes.Structure):
    _fields_ = [("struct_size", size_t), ("method", i32)]


class ResultStats(ctypes.Structure):
    _fields_ = [("struct_size", size_t), ("cells", i64), ("door_tests", i64), ("visited", i64),
                ("unboundedness_tests", i64), ("lp_solves", i64), ("seconds", dbl),
                ("disjunctions", i64), ("disjunctions_left", i64), ("subproblems", i64)]


class CadInfo(ctypes.Structure):
    _fields_ = [("struct_size", size_t), ("deflection", dbl), ("angular_deflection", dbl),
                ("tolerance", dbl), ("rigid_subassemblies", i32), ("seconds_read", dbl),
                ("seconds_tessellate", dbl), ("seconds_overlaps", dbl)]


# name: (restype, argtypes); status-returning functions return int32.
_FUNCTIONS = {
    "tsep_version": (ctypes.c_char_p, []),
    "tsep_abi_version": (i32, []),
    "tsep_status_string": (ctypes.c_char_p, [i32]),
    "tsep_last_error_message": (ctypes.c_char_p, []),
    "tsep_context_create": (i32, [P(vp)]),
    "tsep_context_destroy": (None, [vp]),
    # cells
    "tsep_cell_create": (i32, [P(vp), vp, i32]),
    "tsep_cell_load_file": (i32, [P(vp), vp, ctypes.c_char_p]),
    "tsep_cell_load_json": (i32, [P(vp), vp, ctypes.c_char_p]),
    "tsep_cell_destroy": (None, [vp]),
    "tsep_cell_add_row": (i32, [vp, P(dbl), i32, dbl]),
    "tsep_cell_dimension": (i32, [P(i32), vp]),
    "tsep_cell_row_count": (i32, [P(i32), vp]),
    "tsep_cell_options_init": (i32, [P(CellOptions), size_t]),
    "tsep_cell_test": (i32, [P(vp), vp, P(CellOptions)]),
    "tsep_cell_result_destroy": (None, [vp]),
    "tsep_cell_result_json": (i32, [P(size_t), ctypes.c_char_p, size_t, vp]),
    # assemblies
    "tsep_assembly_load_file": (i32, [P(vp), vp, ctypes.c_char_p]),
    "tsep_assembly_load_json": (i32, [P(vp), vp, ctypes.c_char_p]),
    "tsep_load_options_init": (i32, [P(LoadOptions), size_t]),
    "tsep_assembly_load_file_v2": (i32, [P(vp), vp, ctypes.c_char_p, P(LoadOptions)]),
    "tsep_assembly_file_format": (i32, [P(i32), vp]),
    "tsep_assembly_create": (i32, [P(vp), vp, i32]),
    "tsep_assembly_destroy": (None, [vp]),
    "tsep_assembly_add_polygon_part": (i32, [vp, ctypes.c_char_p, i32, i32, P(i32), P(dbl)]),
    "tsep_assembly_add_boxes_part": (i32, [vp, ctypes.c_char_p, i32, i32, P(dbl)]),
    "tsep_assembly_add_mesh_part": (i32, [vp, ctypes.c_char_p, i32, i32, P(dbl), i32, P(i32)]),
    "tsep_assembly_add_convex_part": (i32, [vp, ctypes.c_char_p, i32, i32, P(i32), P(dbl)]),
    "tsep_assembly_set_tolerance": (i32, [vp, dbl]),
    "tsep_assembly_set_pair_rule": (i32, [vp, i32, i32, dbl, i32]),
    "tsep_assembly_set_pair_clearance": (i32, [vp, i32, i32, dbl]),
    "tsep_assembly_dimension": (i32, [P(i32), vp]),
    "tsep_assembly_part_count": (i32, [P(i32), vp]),
    "tsep_assembly_part_name": (i32, [P(size_t), ctypes.c_char_p, size_t, vp, i32]),
    "tsep_assembly_find_part": (i32, [P(i32), vp, ctypes.c_char_p]),
    "tsep_cad_support": (i32, [P(i32), P(size_t), ctypes.c_char_p, size_t]),
    "tsep_assembly_cad_info": (i32, [P(CadInfo), vp]),
    "tsep_assembly_file_units": (i32, [P(size_t), ctypes.c_char_p, size_t, vp]),
    "tsep_assembly_part_path": (i32, [P(size_t), ctypes.c_char_p, size_t, vp, i32]),
    # queries and results
    "tsep_query_options_init": (i32, [P(QueryOptions), size_t]),
    "tsep_assembly_check": (i32, [P(vp), vp, P(QueryOptions)]),
    "tsep_result_destroy": (None, [vp]),
    "tsep_result_verdict": (i32, [P(i32), vp]),
    "tsep_result_verified": (i32, [P(i32), vp]),
    "tsep_result_get_stats": (i32, [P(ResultStats), vp]),
    "tsep_result_json": (i32, [P(size_t), ctypes.c_char_p, size_t, vp]),
    "tsep_result_axis_blocking_count": (i32, [P(i32), vp]),
    "tsep_result_axis_blocking_part": (i32, [P(i32), vp, i32]),
    "tsep_result_axis_blockers": (i32, [P(i32), P(i32), i32, vp, i32, i32]),
    "tsep_result_svg": (i32, [P(size_t), ctypes.c_char_p, size_t, vp]),
    "tsep_result_write_exploded_step": (i32, [vp, ctypes.c_char_p]),
}


class LibraryNotFound(OSError):
    """libtsep could not be loaded (the message lists the places tried)."""


def _candidates():
    env = os.environ.get("TSEP_LIBRARY")
    if env:
        return [env]
    here = os.path.dirname(os.path.abspath(__file__))
    out = [os.path.join(here, "libtsep.so.1")]
    # <prefix>/lib/python3/dist-packages/tsep: the prefix's lib is three levels up.
    lib = os.path.normpath(os.path.join(here, "..", "..", ".."))
    out.append(os.path.join(lib, "libtsep.so.1"))
    out.extend(sorted(glob.glob(os.path.join(lib, "*", "libtsep.so.1"))))
    out.append("libtsep.so.1")
    return out


def _load():
    tried = []
    for path in _candidates():
        if os.path.sep in path and not os.path.exists(path):
            tried.append(f"{path} (no such file)")
            continue
        try:
            lib = ctypes.CDLL(path)
        except OSError as e:
            tried.append(f"{path} ({e})")
            continue
        for name, (restype, argtypes) in _FUNCTIONS.items():
            f = getattr(lib, name)
            f.restype = restype
            f.argtypes = argtypes
        abi = lib.tsep_abi_version()
        if abi != ABI_VERSION:
            raise LibraryNotFound(f"{path} has C ABI {abi}; this package needs {ABI_VERSION}")
        return lib, path
    raise LibraryNotFound("libtsep.so.1 not found; tried: " + "; ".join(tried) +
                          " (TSEP_LIBRARY may name its full path)")


_lib = None
_path = None


def lib():
    """The loaded library (loaded on first use)."""
    global _lib, _path
    if _lib is None:
        _lib, _path = _load()
    return _lib


def library_path():
    lib()
    return _path


def text(getter, *args):
    """A count-then-fill text getter's value: the length first, then the bytes."""
    length = size_t(0)
    status = getter(ctypes.byref(length), None, 0, *args)
    if status != OK:
        return status, None
    buf = ctypes.create_string_buffer(length.value + 1)
    status = getter(ctypes.byref(length), buf, length.value + 1, *args)
    return status, buf.value.decode("utf-8") if status == OK else None
