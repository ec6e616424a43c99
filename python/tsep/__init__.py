"""tsep: exact separability of assemblies by translations, from Python.

A thin, Pythonic layer over the C ABI of libtsep (docs/capi.md, docs/python.md); no build step,
only ctypes. Results are the tsep-result documents of CONTRACT.md section 4, as dicts.

    import tsep
    with tsep.Context() as ctx:
        assembly = ctx.load("examples/2d/two_hands.json")
        result = assembly.check(query="oneshot")
        print(result.verdict, result.plan)

Objects made in a context (assemblies, cells, results) must not outlive it: closing the context
closes them first. A context and its objects are used by one thread at a time; separate contexts
may be used from different threads at once.
"""
import ctypes
import json
import weakref
from dataclasses import dataclass
from typing import Callable, Iterable, Optional, Sequence, Union

from . import _native
from ._native import LibraryNotFound

__all__ = [
    "Assembly", "BadInputError", "Cell", "CellResult", "Context", "FileError", "InternalError",
    "InvalidArgumentError", "LibraryNotFound", "Progress", "Result", "TsepError",
    "UnsupportedError", "abi_version", "cad_support", "library_path", "version",
]


# ---- Errors ----------------------------------------------------------------------------------

class TsepError(Exception):
    """A call into libtsep failed; `status` is the TSEP_ERROR_* code, the message the library's."""

    def __init__(self, status: int, message: str):
        super().__init__(message)
        self.status = status


class InvalidArgumentError(TsepError, ValueError):
    """A bad value for an argument (TSEP_ERROR_INVALID_ARGUMENT)."""


class BadInputError(TsepError, ValueError):
    """A malformed file or invalid geometry, an overlapping placement (CLI exit 65)."""


class FileError(TsepError, OSError):
    """A file missing or unreadable (CLI exit 66)."""


class UnsupportedError(TsepError):
    """Not available in this version, or the STEP/BREP adapter is missing (CLI exit 64)."""


class InternalError(TsepError):
    """A bug in tsep (CLI exit 70), or an exception that left a progress callback."""


_ERRORS = {
    _native.ERROR_INVALID_ARGUMENT: InvalidArgumentError,
    _native.ERROR_STRUCT_SIZE: InternalError,
    _native.ERROR_OUT_OF_MEMORY: TsepError,
    _native.ERROR_BAD_INPUT: BadInputError,
    _native.ERROR_IO: FileError,
    _native.ERROR_BUFFER_TOO_SMALL: InternalError,
    _native.ERROR_INTERNAL: InternalError,
    _native.ERROR_UNSUPPORTED: UnsupportedError,
}


def _check(status: int) -> None:
    if status != _native.OK:
        lib = _native.lib()
        message = lib.tsep_last_error_message().decode("utf-8", "replace")
        if not message:
            message = lib.tsep_status_string(status).decode()
        raise _ERRORS.get(status, TsepError)(status, message)


def _text(getter, *args) -> str:
    status, value = _native.text(getter, *args)
    _check(status)
    return value


# ---- Versions --------------------------------------------------------------------------------

def version() -> str:
    """The library's version, e.g. "0.1.0"."""
    return _native.lib().tsep_version().decode()


def abi_version() -> int:
    return _native.lib().tsep_abi_version()


def library_path() -> str:
    """Where libtsep was loaded from."""
    return _native.library_path()


def cad_support() -> "tuple[bool, str]":
    """(available, text): whether STEP and BREP files can be read (libtsep_occt loads), with its
    OpenCASCADE version, or why not."""
    lib = _native.lib()
    available = _native.i32(0)
    length = _native.size_t(0)
    _check(lib.tsep_cad_support(ctypes.byref(available), ctypes.byref(length), None, 0))
    buf = ctypes.create_string_buffer(length.value + 1)
    _check(lib.tsep_cad_support(ctypes.byref(available), ctypes.byref(length), buf,
                                length.value + 1))
    return bool(available.value), buf.value.decode("utf-8", "replace")


# ---- Handles ---------------------------------------------------------------------------------

class _Handle:
    """An owned C object, destroyed by close(), by leaving a `with` block, or when collected."""
    _destroy_name = ""

    def __init__(self, handle: int, context: Optional["Context"]):
        self._handle = handle
        self._context = context  # keeps the context alive while this object is
        if context is not None:
            context._children.add(self)
        self._finalizer = weakref.finalize(self, _destroy, self._destroy_name, handle)

    @property
    def closed(self) -> bool:
        return self._handle is None

    def _h(self) -> int:
        if self._handle is None:
            raise InvalidArgumentError(_native.ERROR_INVALID_ARGUMENT,
                                       f"{type(self).__name__} is closed")
        return self._handle

    def close(self) -> None:
        if self._handle is not None:
            self._finalizer()
            self._handle = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


def _destroy(name: str, handle: int) -> None:
    getattr(_native.lib(), name)(handle)


class Context(_Handle):
    """Shared settings and caches of the objects made in it (tsep_context)."""
    _destroy_name = "tsep_context_destroy"

    def __init__(self):
        self._children = weakref.WeakSet()
        out = _native.vp()
        _check(_native.lib().tsep_context_create(ctypes.byref(out)))
        super().__init__(out.value, None)

    def close(self) -> None:
        # Its objects first: the C ABI requires them destroyed before their context.
        for child in list(self._children):
            child.close()
        super().close()

    # Assemblies

    def load(self, path: str, problem: int = 0, solution: int = 0,
             deflection: Optional[float] = None, rigid_subassemblies: bool = False) -> "Assembly":
        """An assembly read from a file, its format chosen by content: tsep-assembly JSON, STEP,
        BREP, STL, OBJ, BurrTools .xmpuzzle (problem, solution), DESIA .puz. STEP/BREP:
        deflection in mm (None: from the model's size), rigid_subassemblies."""
        lib = _native.lib()
        opts = _native.LoadOptions()
        _check(lib.tsep_load_options_init(ctypes.byref(opts), ctypes.sizeof(opts)))
        opts.problem = problem
        opts.solution = solution
        if deflection is not None:
            opts.deflection = float(deflection)
        opts.rigid_subassemblies = 1 if rigid_subassemblies else 0
        out = _native.vp()
        _check(lib.tsep_assembly_load_file_v2(ctypes.byref(out), self._h(),
                                              str(path).encode("utf-8"), ctypes.byref(opts)))
        return Assembly(out.value, self)

    def loads(self, document: Union[str, dict]) -> "Assembly":
        """An assembly from a tsep-assembly JSON text (or the same as a dict)."""
        if not isinstance(document, str):
            document = json.dumps(document)
        out = _native.vp()
        _check(_native.lib().tsep_assembly_load_json(ctypes.byref(out), self._h(),
                                                     document.encode("utf-8")))
        return Assembly(out.value, self)

    def assembly(self, dimension: int, tolerance: float = 0.0) -> "Assembly":
        """A new assembly without parts, in the plane (2) or in space (3); units mm."""
        out = _native.vp()
        _check(_native.lib().tsep_assembly_create(ctypes.byref(out), self._h(), int(dimension)))
        a = Assembly(out.value, self)
        if tolerance:
            a.tolerance = tolerance
        return a

    # Cells

    def cell(self, dimension: int) -> "Cell":
        """A new convex cell {x : a.x >= b, ...} of the given dimension (Chapter 4)."""
        out = _native.vp()
        _check(_native.lib().tsep_cell_create(ctypes.byref(out), self._h(), int(dimension)))
        return Cell(out.value, self)

    def load_cell(self, path: str) -> "Cell":
        """A cell read from a tsep-cell JSON file."""
        out = _native.vp()
        _check(_native.lib().tsep_cell_load_file(ctypes.byref(out), self._h(),
                                                 str(path).encode("utf-8")))
        return Cell(out.value, self)


@dataclass(frozen=True)
class Progress:
    """What a running search has done so far (passed to a progress callback)."""
    cells: int
    door_tests: int
    visited: int
    seconds: float


def _doubles(values: Iterable[float]):
    v = [float(x) for x in values]
    return (_native.dbl * len(v))(*v), len(v)


def _ints(values: Iterable[int]):
    v = [int(x) for x in values]
    return (_native.i32 * len(v))(*v), len(v)


class Assembly(_Handle):
    """Named rigid parts in an initial placement (tsep_assembly)."""
    _destroy_name = "tsep_assembly_destroy"

    @property
    def dimension(self) -> int:
        out = _native.i32()
        _check(_native.lib().tsep_assembly_dimension(ctypes.byref(out), self._h()))
        return out.value

    @property
    def parts(self) -> "list[str]":
        """The part names, in index order."""
        lib = _native.lib()
        n = _native.i32()
        _check(lib.tsep_assembly_part_count(ctypes.byref(n), self._h()))
        return [_text(lib.tsep_assembly_part_name, self._h(), i) for i in range(n.value)]

    def __len__(self) -> int:
        n = _native.i32()
        _check(_native.lib().tsep_assembly_part_count(ctypes.byref(n), self._h()))
        return n.value

    def index(self, part: Union[str, int]) -> int:
        """The index of a part given by name (or an index, checked)."""
        if isinstance(part, int):
            if not 0 <= part < len(self):
                raise InvalidArgumentError(_native.ERROR_INVALID_ARGUMENT,
                                           f"part index {part} out of range")
            return part
        out = _native.i32()
        _check(_native.lib().tsep_assembly_find_part(ctypes.byref(out), self._h(),
                                                     str(part).encode("utf-8")))
        if out.value < 0:
            raise InvalidArgumentError(_native.ERROR_INVALID_ARGUMENT, f"no part named {part!r}")
        return out.value

    @property
    def file_format(self) -> Optional[str]:
        """What the assembly was read from ("tsep-assembly", "step", "stl", ...; None: built)."""
        out = _native.i32()
        _check(_native.lib().tsep_assembly_file_format(ctypes.byref(out), self._h()))
        return _native.FILE_FORMATS.get(out.value)

    @property
    def tolerance(self) -> Optional[float]:
        """The contact tolerance of a CAD file's assembly (derived from its tessellation); None
        for others (set it for any assembly)."""
        if self.file_format not in ("step", "brep"):
            return None
        return self.cad_info()["tolerance"]

    @tolerance.setter
    def tolerance(self, value: float) -> None:
        _check(_native.lib().tsep_assembly_set_tolerance(self._h(), float(value)))

    def set_pair_rule(self, a: Union[str, int], b: Union[str, int],
                      tolerance: Optional[float] = None, overlap: bool = True) -> None:
        """The tolerance model of a pair of parts (docs/overlap.md): its own contact tolerance
        (a press fit; None: the assembly's), and whether the overlap query may let it overlap
        beyond it. Replaces an earlier rule for the pair."""
        _check(_native.lib().tsep_assembly_set_pair_rule(
            self._h(), self.index(a), self.index(b),
            -1.0 if tolerance is None else float(tolerance), int(bool(overlap))))

    def set_pair_clearance(self, a: Union[str, int], b: Union[str, int],
                           clearance: float) -> None:
        """Clearance required (docs/overlap.md): b grown by the cube [-c, c]^d may not overlap
        a, at the start and all along every plan; the pair has no contact tolerance and never
        overlaps. Replaces an earlier rule for the pair; 0 removes it."""
        _check(_native.lib().tsep_assembly_set_pair_clearance(
            self._h(), self.index(a), self.index(b), float(clearance)))

    def cad_info(self) -> dict:
        """STEP/BREP: deflection, tolerance, rigid_subassemblies, units, and the seconds of
        reading, tessellating and the overlap check."""
        lib = _native.lib()
        info = _native.CadInfo()
        info.struct_size = ctypes.sizeof(info)
        _check(lib.tsep_assembly_cad_info(ctypes.byref(info), self._h()))
        out = {name: getattr(info, name) for name, _ in _native.CadInfo._fields_[1:]}
        out["rigid_subassemblies"] = bool(out["rigid_subassemblies"])
        out["units"] = _text(lib.tsep_assembly_file_units, self._h())
        return out

    def part_path(self, part: Union[str, int]) -> str:
        """The instance path of a part in the CAD tree (its name for other assemblies)."""
        return _text(_native.lib().tsep_assembly_part_path, self._h(), self.index(part))

    def add_polygon(self, name: str, rings: Sequence[Sequence[Sequence[float]]],
                    fixed: bool = False) -> None:
        """A 2D part bounded by rings of (x, y) points: the outer ring, then holes."""
        sizes, count = _ints(len(r) for r in rings)
        xy, _ = _doubles(c for r in rings for p in r for c in p)
        _check(_native.lib().tsep_assembly_add_polygon_part(
            self._h(), name.encode("utf-8"), int(bool(fixed)), count, sizes, xy))

    def add_boxes(self, name: str, boxes: Sequence[Sequence[float]], fixed: bool = False) -> None:
        """A part that is the union of axis-parallel boxes, each (xmin, ymin, xmax, ymax) in 2D
        or (xmin, ymin, zmin, xmax, ymax, zmax) in 3D."""
        coords, _ = _doubles(c for b in boxes for c in b)
        _check(_native.lib().tsep_assembly_add_boxes_part(
            self._h(), name.encode("utf-8"), int(bool(fixed)), len(boxes), coords))

    def add_mesh(self, name: str, vertices: Sequence[Sequence[float]],
                 triangles: Sequence[Sequence[int]], fixed: bool = False) -> None:
        """A 3D part bounded by a closed triangle mesh: (x, y, z) vertices and triangles of
        vertex indices, counterclockwise seen from outside."""
        xyz, _ = _doubles(c for v in vertices for c in v)
        tri, _ = _ints(i for t in triangles for i in t)
        _check(_native.lib().tsep_assembly_add_mesh_part(
            self._h(), name.encode("utf-8"), int(bool(fixed)), len(vertices), xyz,
            len(triangles), tri))

    def add_convex(self, name: str, pieces: Sequence[Sequence[Sequence[float]]],
                   fixed: bool = False) -> None:
        """A 3D part that is the union of convex polyhedra, each given by its (x, y, z)
        vertices (the piece is their hull; pieces may touch or overlap)."""
        counts, n = _ints(len(p) for p in pieces)
        xyz, _ = _doubles(c for p in pieces for v in p for c in v)
        _check(_native.lib().tsep_assembly_add_convex_part(
            self._h(), name.encode("utf-8"), int(bool(fixed)), n, counts, xyz))

    def check(self, query: str = "disassemble", *, tolerance: Optional[float] = None,
              time_limit: Optional[float] = None, max_cells: Optional[int] = None,
              max_memory: Optional[int] = None, target: Union[str, int, None] = None, fixed: Iterable[Union[str, int]] = (),
              before: Iterable["tuple[Union[str, int], Union[str, int]]"] = (),
              min_hands: bool = False, order: str = "depth_first",
              dnode_reduction: str = "auto", max_groups: Optional[int] = None,
              decouple: bool = True, grid_search: bool = True, reduction: bool = True,
              max_overlap: Optional[float] = None,
              progress: Optional[Callable[[Progress], object]] = None) -> "Result":
        """Checks the geometry and the initial placement and runs the query (CONTRACT.md
        section 3): "disassemble" (default), "single", "oneshot", "sequence", "expand",
        "overlap" (docs/overlap.md; max_overlap its bound). Options as the command's
        (docs/cli.md); max_memory in bytes of the process's resident memory. `progress`, when given, is called about every
        0.2 s of a search with a Progress; a true return value cancels (the result is then
        undecided, reason "cancelled"). Raises BadInputError for invalid geometry or an
        overlapping placement."""
        lib = _native.lib()
        if query not in _native.QUERIES:
            raise InvalidArgumentError(_native.ERROR_INVALID_ARGUMENT,
                                       f"unknown query {query!r} (one of "
                                       f"{', '.join(_native.QUERIES)})")
        opts = _native.QueryOptions()
        _check(lib.tsep_query_options_init(ctypes.byref(opts), ctypes.sizeof(opts)))
        opts.query = _native.QUERIES[query]
        if tolerance is not None:
            opts.tolerance = float(tolerance)
        if time_limit is not None:
            opts.time_limit = float(time_limit)
        if max_cells is not None:
            opts.max_cells = int(max_cells)
        if max_memory is not None:
            opts.max_memory = int(max_memory)
        if target is not None:
            opts.target = self.index(target)
        fixed_parts, fixed_count = _ints(self.index(p) for p in fixed)
        opts.fixed_parts = fixed_parts
        opts.fixed_count = fixed_count
        before_parts, n = _ints(self.index(p) for pair in before for p in pair)
        opts.before_parts = before_parts
        opts.before_count = n // 2
        opts.min_hands = int(bool(min_hands))
        if order not in _native.ORDERS:
            raise InvalidArgumentError(_native.ERROR_INVALID_ARGUMENT, f"unknown order {order!r}")
        opts.order = _native.ORDERS[order]
        if dnode_reduction not in _native.DNODE_REDUCTIONS:
            raise InvalidArgumentError(_native.ERROR_INVALID_ARGUMENT,
                                       f"unknown dnode_reduction {dnode_reduction!r}")
        opts.dnode_reduction = _native.DNODE_REDUCTIONS[dnode_reduction]
        if max_groups is not None:
            opts.max_groups = int(max_groups)
        if max_overlap is not None:
            opts.max_overlap = float(max_overlap)
        opts.decouple = int(bool(decouple))
        opts.grid_search = int(bool(grid_search))
        opts.reduction = int(bool(reduction))
        raised = []
        if progress is not None:
            def call(p, _user):
                try:
                    c = p.contents
                    return 1 if progress(Progress(c.cells, c.door_tests, c.visited,
                                                  c.seconds)) else 0
                except BaseException as e:  # never across the C frames: cancel, re-raise after
                    raised.append(e)
                    return 1
            opts.progress = _native.PROGRESS_CALLBACK(call)
        out = _native.vp()
        status = lib.tsep_assembly_check(ctypes.byref(out), self._h(), ctypes.byref(opts))
        if raised:
            lib.tsep_result_destroy(out.value)
            raise raised[0]
        _check(status)
        return Result(out.value, self._context)


class Result(_Handle):
    """The answer of a query (tsep_result): its tsep-result document (CONTRACT.md section 4) as
    `document`, with properties for the common fields."""
    _destroy_name = "tsep_result_destroy"

    def __init__(self, handle: int, context: Context):
        super().__init__(handle, context)
        self.document = json.loads(_text(_native.lib().tsep_result_json, handle))
        self._blocking = None

    def to_dict(self) -> dict:
        return self.document

    @property
    def query(self) -> str:
        return self.document["query"]

    @property
    def verdict(self) -> str:
        """"separable", "not_separable" or "undecided"."""
        return self.document["verdict"]

    @property
    def separable(self) -> bool:
        return self.verdict == "separable"

    @property
    def reason(self) -> Optional[str]:
        """Why undecided: "time_limit", "cell_limit", "cancelled", "group_bound"; else None."""
        return self.document.get("reason")

    @property
    def parts(self) -> "list[str]":
        return self.document["parts"]

    @property
    def overlap(self) -> Optional[dict]:
        """The overlap query's answer, the "overlap" object of the tsep-result document
        (docs/overlap.md); None for other queries."""
        return self.document["overlap"]

    @property
    def plan(self) -> "list[list[dict]]":
        """The plan's steps, each a list of moves {"part": name, "translation": [...]}
        (disassemble: the first group's plan; the whole tree is in `disassembly`)."""
        plan = self.document.get("plan") or {}
        return [step["moves"] for step in plan.get("steps", [])]

    @property
    def disassembly(self) -> Optional[dict]:
        return self.document.get("disassembly")

    @property
    def verified(self) -> bool:
        """The plan passed the independent exact check (always, for a result with a plan)."""
        return bool(self.document.get("verified"))

    @property
    def stats(self) -> dict:
        return self.document.get("stats") or {}

    AXES = ("+x", "-x", "+y", "-y", "+z", "-z")

    @property
    def axis_blocking(self) -> "dict[str, dict[str, list[str]]]":
        """What blocks what along the axes (3D answers of single, sequence and disassemble that
        are not separable; docs/capi.md): for every part of the group that stayed together,
        per axis direction ("+x", "-x", ...) the parts that block its straight motion out for
        ever, the others resting (an empty list: free that way). {} when there is no such
        answer."""
        if self._blocking is None:
            lib = _native.lib()
            names = self.parts
            n = _native.i32()
            _check(lib.tsep_result_axis_blocking_count(ctypes.byref(n), self._h()))
            out = {}
            for k in range(n.value):
                part = _native.i32()
                _check(lib.tsep_result_axis_blocking_part(ctypes.byref(part), self._h(), k))
                row = {}
                for d, axis in enumerate(self.AXES):
                    count = _native.i32()
                    _check(lib.tsep_result_axis_blockers(ctypes.byref(count), None, 0,
                                                         self._h(), k, d))
                    buf = (_native.i32 * max(count.value, 1))()
                    _check(lib.tsep_result_axis_blockers(ctypes.byref(count), buf, count.value,
                                                         self._h(), k, d))
                    row[axis] = [names[buf[i]] for i in range(count.value)]
                out[names[part.value]] = row
            self._blocking = out
        return self._blocking

    def svg(self) -> str:
        """An SVG drawing of a 2D result (UnsupportedError for 3D)."""
        return _text(_native.lib().tsep_result_svg, self._h())

    def write_exploded_step(self, path: str) -> None:
        """The checked STEP/BREP assembly written as STEP with every part moved by its plan."""
        _check(_native.lib().tsep_result_write_exploded_step(self._h(),
                                                             str(path).encode("utf-8")))


class Cell(_Handle):
    """A convex cell {x in R^d : a.x >= b (ge rows), a.x = b (eq rows)} (Chapter 4)."""
    _destroy_name = "tsep_cell_destroy"

    @property
    def dimension(self) -> int:
        out = _native.i32()
        _check(_native.lib().tsep_cell_dimension(ctypes.byref(out), self._h()))
        return out.value

    def add_row(self, a: Sequence[float], b: float, equal: bool = False) -> None:
        """Appends a.x >= b (or a.x = b with equal=True)."""
        coeffs, n = _doubles(a)
        if n != self.dimension:
            raise InvalidArgumentError(_native.ERROR_INVALID_ARGUMENT,
                                       f"{n} coefficients for a cell of dimension "
                                       f"{self.dimension}")
        _check(_native.lib().tsep_cell_add_row(self._h(), coeffs,
                                               _native.ROW_EQ if equal else _native.ROW_GE,
                                               float(b)))

    def test(self, method: str = "new") -> "CellResult":
        """Empty, bounded or unbounded (with a direction), certificate re-checked exactly."""
        lib = _native.lib()
        opts = _native.CellOptions()
        _check(lib.tsep_cell_options_init(ctypes.byref(opts), ctypes.sizeof(opts)))
        if method not in _native.CELL_METHODS:
            raise InvalidArgumentError(_native.ERROR_INVALID_ARGUMENT, f"unknown method {method!r}")
        opts.method = _native.CELL_METHODS[method]
        out = _native.vp()
        _check(lib.tsep_cell_test(ctypes.byref(out), self._h(), ctypes.byref(opts)))
        return CellResult(out.value, self._context)


class CellResult(_Handle):
    """The answer of a cell test: its tsep-cell-result document as `document`."""
    _destroy_name = "tsep_cell_result_destroy"

    def __init__(self, handle: int, context: Context):
        super().__init__(handle, context)
        self.document = json.loads(_text(_native.lib().tsep_cell_result_json, handle))

    @property
    def verdict(self) -> str:
        """"unbounded", "bounded" or "empty"."""
        return self.document["verdict"]

    @property
    def direction(self) -> Optional["list[float]"]:
        return self.document.get("direction")
