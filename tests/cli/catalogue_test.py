"""A catalogue of bad inputs for the tsep command, each made here in a temporary directory
(truncated or corrupted copies of files of examples/, tests/data/ and tests/cli/data/, or
written from scratch): tsep-assembly JSON, STL and OBJ meshes, BurrTools and DESIA puzzles,
STEP and BREP files, tsep-cell files, a missing file and a directory.

Every case runs `tsep check FILE --json` (`tsep cell FILE --json` for cells) with a timeout of
60 s and checks what docs/cli.md promises for errors: the documented exit code (65 bad input,
66 missing or unreadable, 64 unsupported), nothing on stdout, exactly one line on stderr,
`tsep: error: <message>`, that names the file (docs/assembly-format.md, "Messages") and the
problem (the case's substring: the part, the pair, the line, the triangle ...). The few valid
inputs among them (one part, a coordinate of 1e300, 1,024 parts) must be answered: exit 0, 1
or 2, one tsep-result document on stdout (checked against its schema), nothing on stderr.

A case whose behaviour is known to be wrong carries KNOWN_BAD (with what is wrong): it prints
"known bad: ..." instead of failing, and a note once it passes (remove the flag then). STEP and
BREP cases are skipped, with a note, when the OpenCASCADE adapter cannot be loaded (exit 64).
The 1,024 parts are also timed against their --time-limit (a second look at the same run).

    catalogue_test.py TSEP SOURCE_DIR [NAME_PREFIX...]

NAME_PREFIX: run only the cases whose names start so. CATALOGUE_ALL=1 in the environment: run
every case and list every failure, instead of stopping at the first.
"""
import gzip
import json
import os
import random
import struct
import subprocess
import sys
import tempfile
import time

SRC = sys.argv[2]
sys.path.insert(0, os.path.join(SRC, "tests", "cli"))
import schema_check  # noqa: E402

with open(os.path.join(SRC, "docs", "schema", "tsep-result.schema.json")) as _f:
    SCHEMA = json.load(_f)

TIMEOUT = 60
PREFIX = "tsep: error: "
KNOWN_BAD = "known_bad"  # flags: {KNOWN_BAD: "what is wrong"}
CAD = "cad"              # needs the OpenCASCADE adapter
ROOT = "root"            # meaningless when running as root (permissions do not apply)
MAX_SECONDS = "max_seconds"  # the run may take at most that long (wall clock)
SAME_RUN = "same_run"    # checks the run of the case of that name again (no second run)


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def source(rel):
    with open(os.path.join(SRC, rel), "rb") as f:
        return f.read()


# ---- builders -----------------------------------------------------------------------------

def assembly(parts, dimension=2, **top):
    doc = {"format": "tsep-assembly", "version": 1, "dimension": dimension}
    doc.update(top)
    doc["parts"] = parts
    return json.dumps(doc)


def box2(name, x0, y0, x1, y1, **extra):
    return dict({"name": name, "boxes": [[x0, y0, x1, y1]]}, **extra)


def box3(name, lo, hi, **extra):
    return dict({"name": name, "boxes": [list(lo) + list(hi)]}, **extra)


def ring(name, points):
    return {"name": name, "polygon": {"outer": points}}


TABLE2 = box2("table", 0, 0, 4, 1, fixed=True)
TABLE3 = box3("table", (0, 0, 0), (4, 4, 1), fixed=True)

# A unit cube as a closed outward mesh: vertex x + 2y + 4z, two triangles per face.
CUBE_V = [[x, y, z] for z in (0, 1) for y in (0, 1) for x in (0, 1)]
CUBE_T = [[0, 2, 3], [0, 3, 1], [4, 5, 7], [4, 7, 6], [0, 1, 5], [0, 5, 4],
          [2, 6, 7], [2, 7, 3], [0, 4, 6], [0, 6, 2], [1, 3, 7], [1, 7, 5]]


def cube_mesh(offset=(0, 0, 1), triangles=None, vertices=None):
    v = vertices if vertices is not None else [
        [a + b for a, b in zip(p, offset)] for p in CUBE_V]
    return {"vertices": v, "triangles": triangles if triangles is not None else CUBE_T}


def mesh3(mesh):
    return assembly([TABLE3, {"name": "lid", "mesh": mesh}], 3)


def truncated(rel, where):
    """The first bytes of a file: `where` is a byte count or a fraction of its size."""
    def build(path):
        data = source(rel)
        n = where if isinstance(where, int) else int(len(data) * where)
        return data[:n]
    return build


def garbage(size, seed, first=None):
    def build(path):
        rng = random.Random(seed)
        data = bytes(rng.randrange(256) for _ in range(size))
        return data if first is None else first + data
    return build


def cube_triangles_xyz():
    return [[CUBE_V[i] for i in t] for t in CUBE_T]


def binary_stl(triangles, header=b"tsep catalogue binary stl"):
    out = header.ljust(80, b" ") + struct.pack("<I", len(triangles))
    for t in triangles:
        out += struct.pack("<3f", 0, 0, 0)
        for v in t:
            out += struct.pack("<3f", *v)
        out += b"\0\0"
    return out


def ascii_stl(triangles, name="cube", vertex_line=None):
    lines = [f"solid {name}"]
    for k, t in enumerate(triangles):
        lines += ["  facet normal 0 0 0", "    outer loop"]
        for j, v in enumerate(t):
            if vertex_line is not None and (k, j) == vertex_line[0]:
                lines.append("      " + vertex_line[1])
            else:
                lines.append("      vertex %r %r %r" % tuple(v))
        lines += ["    endloop", "  endfacet"]
    lines.append(f"endsolid {name}")
    return "\n".join(lines) + "\n"


def obj_cube(faces=None, extra=""):
    lines = ["# a unit cube", "o cube"] + ["v %d %d %d" % tuple(v) for v in CUBE_V]
    for t in (CUBE_T if faces is None else faces):
        lines.append("f " + " ".join(str(i + 1) for i in t))
    return "\n".join(lines) + "\n" + extra


def xml_of(rel):
    return gzip.decompress(source(rel)).decode("utf-8")


def puzzle_xml(edit):
    """CubeInCage's XML, edited (str -> str), gzip-compressed again."""
    def build(path):
        text = edit(xml_of("tests/data/puzzles/CubeInCage.xmpuzzle"))
        return gzip.compress(text.encode("utf-8"), mtime=0)
    return build


def gz(data):
    return lambda path: gzip.compress(data.encode() if isinstance(data, str) else data, mtime=0)


def corrupt_gzip(path):
    data = bytearray(source("tests/data/puzzles/SolidSixPieceBurrs.xmpuzzle"))
    for k in range(len(data) // 2, len(data) // 2 + 16):
        data[k] ^= 0x5A
    return bytes(data)


def desia(edit):
    def build(path):
        return edit(source("tests/data/puzzles/result_puz__Cube_4x4x4_K9.puz").decode())
    return build


def directory(path):
    os.mkdir(path)


def missing(path):
    return None  # nothing is written: the file does not exist


def unreadable(path):
    with open(path, "w") as f:
        f.write(assembly([TABLE2]))
    os.chmod(path, 0)


def dangling_symlink(path):
    os.symlink(path + ".nowhere", path)


def mesh_file_part(target, **placement):
    """An assembly whose part "beam" takes its mesh from a file written next to it."""
    def build(path):
        side = os.path.splitext(path)[0] + "_beam.obj"
        if target is not None:
            with open(side, "w") as f:
                f.write(target)
        ref = os.path.basename(side)
        spec = dict({"path": ref}, **placement) if placement else ref
        return assembly([box3("table", (0, 0, -1), (4, 4, 0), fixed=True),
                         {"name": "beam", "mesh_file": spec}], 3)
    return build


def deep_nesting(where, depth):
    """Arrays nested `depth` deep as the value of "parts", "version", a part's "fixed" or "name",
    or of an ignored top-level key."""
    deep = "[" * depth + "]" * depth
    def build(path):
        if where == "parts":
            return ('{"format": "tsep-assembly", "version": 1, "dimension": 2, "parts": ' + deep +
                    "}")
        doc = {"fixed": assembly([TABLE2, box2("b", 0, 1, 1, 2, fixed="@")]),
               "name": assembly([TABLE2, box2("@", 0, 1, 1, 2)]),
               "version": assembly([TABLE2]).replace('"version": 1', '"version": "@"'),
               "comment": assembly([TABLE2, box2("b", 0, 1, 1, 2)], comment="@")}[where]
        return doc.replace('"@"', deep)
    return build


def squares(n):
    return assembly([box2(f"s{i}", i, 0, i + 1, 1) for i in range(n)])


def cell(rows, dimension=2, **top):
    doc = {"format": "tsep-cell", "version": 1, "dimension": dimension, "rows": rows}
    doc.update(top)
    return json.dumps(doc)


FIG = "examples/2d/fig6_4c.json"
LOCK = "examples/3d/lock_bolt_3d.json"
AS1 = "tests/data/cad/as1-tu-203.stp"
MOTOR = "tests/data/cad/Motor-c.brep"
LEMMA = "examples/cells/lemma10_step1.json"
CHECK = ("check",)
CELL = ("cell",)
SINGLE = ("check", "--query", "single")

# (name, file contents or builder(path) -> contents | None, args, exit code, substring[, flags])
# args: the subcommand and its options; FILE comes after the subcommand, --json last. For an
# error the substring is looked for in the message; for an answer (exit 0, 1 or 2, a tuple of
# them when any will do) in the JSON on stdout.
CASES = [
    # ---- tsep-assembly JSON: the document ----
    ("json.malformed", '{"format": "tsep-assembly", "version": 1,, "dimension": 2}', CHECK, 65,
     "malformed JSON"),
    ("json.malformed_with_problem", '{"format": "tsep-assembly", "version": 1,, "dimension": 2}',
     ("check", "--problem", "0"), 65, "malformed JSON"),
    ("json.malformed_multiline_excerpt",
     '{"format": "tsep-assembly",\n"version": 1,\n"dimension": 2,\n"parts": [\n{"name": "a",\n'
     '"boxes": [[0,\n0,\n1,\n\n\n}', CHECK, 65, "malformed JSON"),
    ("json.empty", b"", CHECK, 65, "malformed JSON"),
    ("json.blank", b" \n\t\n", CHECK, 65, "malformed JSON"),
    # Bytes no reader takes: the formats tried, and what a binary STL of that header would need.
    ("json.garbage", garbage(4096, 20240601, first=b"\xff"), CHECK, 65,
     "not a file tsep reads (neither a tsep-assembly JSON document"),
    ("json.garbage_with_brace", garbage(4096, 7, first=b'{"'), CHECK, 65, "malformed JSON"),
    ("json.nul_bytes", b"\0" * 1000, CHECK, 65, "as a binary STL its header gives 0 triangles"),
    ("json.top_level_array", "[1, 2, 3]", CHECK, 65, "must be a JSON object"),
    ("json.trailing_garbage", assembly([TABLE2]) + " }{", CHECK, 65, "malformed JSON"),
    ("json.deep_nesting", deep_nesting("parts", 20000), CHECK, 65, "part 0 must be an object"),
    ("json.deeper_nesting", deep_nesting("parts", 200000), CHECK, 65, "part 0 must be an object",
     ),
    ("json.deep_nesting_fixed", deep_nesting("fixed", 200000), CHECK, 65,
     'part "b": "fixed" must be true or false'),
    ("json.deep_nesting_version", deep_nesting("version", 200000), CHECK, 65, "version"),
    ("json.deep_nesting_name", deep_nesting("name", 200000), CHECK, 65,
     'part 1: "name" must be a string'),
    # Nested as deep in a key that is ignored: valid (read, then dropped).
    ("json.deep_nesting_ignored", deep_nesting("comment", 200000), SINGLE, 0,
     '"verdict":"separable"'),
    ("json.no_format", '{"version": 1, "dimension": 2, "parts": []}', CHECK, 65, "format"),
    ("json.wrong_format", assembly([TABLE2]).replace("tsep-assembly", "tsep-asembly"), CHECK, 65,
     "tsep-assembly"),
    ("json.wrong_version", assembly([TABLE2]).replace('"version": 1', '"version": 2'), CHECK, 65,
     "version 2"),
    ("json.dimension_4", assembly([TABLE2], 4), CHECK, 65, "dimension"),
    ("json.dimension_float", assembly([TABLE2]).replace('"dimension": 2', '"dimension": 2.0'),
     CHECK, 65, "dimension"),
    ("json.negative_tolerance", assembly([TABLE2], tolerance=-1), CHECK, 65, "tolerance"),
    ("json.null_tolerance", assembly([TABLE2], tolerance=None), CHECK, 65, "tolerance"),
    ("json.parts_not_array", assembly({"a": 1}), CHECK, 65, "parts"),
    ("json.duplicate_key", assembly([TABLE2]).replace('"version": 1', '"version": 1, "version": 1'),
     CHECK, 65, "twice"),
    ("json.a_cell_file", lambda p: source(LEMMA), CHECK, 65, "tsep-assembly"),
    # Truncated copies of real examples: every cut is malformed JSON.
    *[(f"json.truncated.fig6_4c.{n}", truncated(FIG, n), CHECK, 65, "malformed JSON")
      for n in (1, 2, 17, 64, 300, 600, 900, 1066)],
    *[(f"json.truncated.lock_bolt_3d.{n}", truncated(LOCK, n), CHECK, 65, "malformed JSON")
      for n in (1, 40, 200, 700, 1200, 1352)],
    # ---- numbers ----
    ("json.nan", assembly([TABLE2, box2("b", 0, 1, 1, 2)]).replace("[[0, 1, 1, 2]]",
                                                                   "[[0, 1, NaN, 2]]"),
     CHECK, 65, 'part "b"'),
    ("json.infinity", assembly([TABLE2, box2("b", 0, 1, 1, 2)]).replace("[[0, 1, 1, 2]]",
                                                                        "[[0, 1, Infinity, 2]]"),
     CHECK, 65, 'part "b"'),
    ("json.minus_infinity", assembly([TABLE2, ring("g", [[0, 1], [1, 1], [0, 2]])]).replace(
        "[1, 1]", "[-Infinity, 1]"), CHECK, 65, 'part "g"'),
    ("json.1e400", assembly([TABLE2, box2("big", 0, 1, 1, 2)]).replace("[[0, 1, 1, 2]]",
                                                                       "[[0, 1, 1e400, 2]]"),
     CHECK, 65, 'part "big": number at parts[1].boxes[0][2] does not fit a double'),
    ("json.1e400_3d", assembly([TABLE3, box3("big", (0, 0, 1), (1, 1, 2))], 3).replace(
        "[0, 0, 1, 1, 1, 2]", "[0, 0, 1, 1, 1, 1e400]"), CHECK, 65, 'part "big"'),
    ("json.string_coordinate", assembly([TABLE2, box2("s", 0, 1, 1, "2")]), CHECK, 65,
     'part "s"'),
    # Magnitudes up to 1e30 are valid input (docs/assembly-format.md): a block of width 1e30 on
    # the table leaves upwards. Beyond, the number is refused with its place and the limit
    # (fuzz_capi found coordinates near 1e308 that overflowed the doubles of the pair spaces).
    ("json.1e30_box", assembly([TABLE2, box2("wide", 0, 1, 1e30, 2)]), SINGLE, 0,
     '"verdict":"separable"'),
    ("json.1e30_box_3d", assembly([TABLE3, box3("wide", (0, 0, 1), (1e30, 1, 2))], 3), SINGLE,
     0, '"verdict":"separable"'),
    ("json.1e30_overlap", assembly([TABLE2, box2("wide", -1e30, 0.5, 1e30, 2)]), SINGLE, 65,
     '"table" and "wide"'),
    ("json.1e300_box", assembly([TABLE2, box2("wide", 0, 1, 1e300, 2)]), SINGLE, 65,
     'part "wide": xmax of box 0 is 1e+300, beyond the largest magnitude tsep accepts (1e30)'),
    ("json.1e31_ring", assembly([TABLE2, ring("g", [[0, 1], [1, 1], [0, -1e31]])]), CHECK, 65,
     'part "g": outer ring vertex 2: y is'),
    ("json.1e300_box_3d", assembly([TABLE3, box3("wide", (0, 0, 1), (1e300, 1, 2))], 3), SINGLE,
     65, 'part "wide": xmax of box 0 is 1e+300'),
    ("json.1e31_tolerance", assembly([TABLE2, box2("b", 0, 1, 1, 2)], tolerance=1e31), CHECK, 65,
     "tolerance"),
    # ---- parts ----
    ("json.no_parts", assembly([]), CHECK, 65, '"parts" is empty'),
    # One part is valid input (docs/assembly-format.md): nothing to separate, the trivial
    # answer separable (exit 0), for the default query and for single.
    ("json.one_part", assembly([TABLE2]), CHECK, 0, '"verdict":"separable"'),
    ("json.one_part_single", assembly([TABLE2]), SINGLE, 0, '"verdict":"separable"'),
    ("json.one_part_3d", assembly([TABLE3], 3), CHECK, 0, '"verdict":"separable"'),
    ("json.duplicate_names", assembly([TABLE2, box2("block", 0, 1, 1, 2),
                                       box2("block", 1, 1, 2, 2)]), CHECK, 65,
     'part "block" (index 2): the name is already used by part 1'),
    ("json.duplicate_names_with_newline", assembly([TABLE2, box2("a\nb", 0, 1, 1, 2),
                                                    box2("a\nb", 1, 1, 2, 2)]), CHECK, 65,
     "the name is already used by part 1"),
    ("json.empty_name", assembly([TABLE2, box2("", 0, 1, 1, 2)]), CHECK, 65,
     'part 1: "name" is empty'),
    ("json.no_name", assembly([TABLE2, {"boxes": [[0, 1, 1, 2]]}]), CHECK, 65,
     'part 1 has no "name"'),
    ("json.name_not_string", assembly([TABLE2, box2(7, 0, 1, 1, 2)]), CHECK, 65, "part 1"),
    ("json.part_not_object", assembly([TABLE2, 42]), CHECK, 65, "part 1"),
    ("json.fixed_not_bool", assembly([TABLE2, box2("b", 0, 1, 1, 2, fixed="yes")]), CHECK, 65,
     'part "b": "fixed" must be true or false'),
    ("json.no_geometry", assembly([TABLE2, {"name": "ghost"}]), CHECK, 65,
     'part "ghost": no geometry'),
    ("json.two_geometry_keys", assembly([TABLE2, {"name": "twice", "boxes": [[0, 1, 1, 2]],
                                                  "polygon": {"outer": [[0, 1], [1, 1], [0, 2]]}}]),
     CHECK, 65, 'part "twice": more than one geometry key'),
    ("json.3d_key_in_2d", assembly([TABLE2, {"name": "m", "mesh": cube_mesh()}]), CHECK, 65,
     'part "m": "mesh" is a 3D geometry key'),
    ("json.2d_key_in_3d", assembly([TABLE3, ring("r", [[0, 0], [1, 0], [0, 1]])], 3), CHECK, 65,
     'part "r"'),
    ("json.unknown_polygon_key", assembly([TABLE2, {"name": "h", "polygon": {
        "outer": [[0, 1], [3, 1], [3, 4], [0, 4]], "hole": [[[1, 2], [2, 2], [2, 3]]]}}]),
     CHECK, 65, 'part "h": "polygon" has an unknown key "hole"'),
    ("json.empty_boxes", assembly([TABLE2, {"name": "e", "boxes": []}]), CHECK, 65, 'part "e"'),
    ("json.box_wrong_length", assembly([TABLE2, {"name": "e", "boxes": [[0, 1, 1]]}]), CHECK, 65,
     'part "e"'),
    # ---- 2D geometry ----
    ("json.box_lo_eq_hi", assembly([TABLE2, box2("g", 2, 1, 2, 2)]), CHECK, 65,
     'part "g": box 0: xmin must be less than xmax (got 2 and 2)'),
    ("json.box_lo_gt_hi", assembly([TABLE2, box2("g", 0, 3, 1, 2)]), CHECK, 65,
     'part "g": box 0: ymin must be less than ymax (got 3 and 2)'),
    ("json.box3_lo_eq_hi", assembly([TABLE3, box3("bricks", (0, 0, 2), (1, 1, 2))], 3), CHECK,
     65, 'part "bricks": box 0: zmin must be less than zmax (got 2 and 2)'),
    ("json.ring_two_vertices", assembly([TABLE2, ring("pin", [[0, 1], [1, 2]])]), CHECK, 65,
     'part "pin": outer ring has fewer than 3 distinct vertices'),
    ("json.ring_repeated_vertices",
     assembly([TABLE2, ring("pin", [[0, 1], [1, 2], [1, 2], [0, 1]])]),
     CHECK, 65, 'part "pin": outer ring has fewer than 3 distinct vertices'),
    ("json.ring_self_intersecting", assembly([TABLE2, ring("bowtie", [[0, 1], [2, 3], [2, 1],
                                                                      [0, 3]])]),
     CHECK, 65, 'part "bowtie": outer ring self-intersects (edges 0 and 2 cross)'),
    ("json.ring_zero_area", assembly([TABLE2, ring("pin", [[0, 1], [1, 2], [2, 3]])]), CHECK, 65,
     'part "pin": outer ring has zero area'),
    ("json.ring_spike", assembly([TABLE2, ring("spike", [[0, 1], [4, 1], [4, 2], [6, 2], [5, 2],
                                                         [0, 2]])]),
     CHECK, 65, 'part "spike": outer ring doubles back at vertex 3 (edges 2 and 3 overlap)'),
    ("json.hole_outside", assembly([TABLE2, {"name": "block", "polygon": {
        "outer": [[0, 1], [3, 1], [3, 4], [0, 4]], "holes": [[[5, 2], [6, 2], [6, 3]]]}}]),
     CHECK, 65, 'part "block": hole 0 is not inside the outer ring'),
    ("json.region_self_intersecting", assembly([TABLE2, {"name": "union", "polygons": [
        {"outer": [[0, 1], [1, 1], [1, 2], [0, 2]]},
        {"outer": [[1, 1], [3, 3], [3, 1], [1, 3]]}]}]),
     CHECK, 65, 'part "union": region 1: outer ring self-intersects'),
    ("json.overlap_2d", assembly([TABLE2, box2("sunken", 1, 0.5, 2, 2)]), CHECK, 65,
     '"table" and "sunken" by 0.5'),
    ("json.overlap_2d_three",
     assembly([TABLE2, box2("a", 0, 0.75, 1, 2), box2("b", 0.5, 1.5, 2, 3)]),
     CHECK, 65, '"table" and "a" by 0.25'),
    # ---- 3D geometry ----
    ("json.overlap_3d", assembly([TABLE3, box3("sunken", (1, 1, 0.5), (2, 2, 2))], 3), CHECK, 65,
     '"table" and "sunken" by 0.5'),
    ("json.overlap_3d_mesh", mesh3(cube_mesh(offset=(1, 1, 0.75))), CHECK, 65,
     '"table" and "lid" by 0.25'),
    ("json.mesh_ok", mesh3(cube_mesh()), SINGLE, 0, '"verdict":"separable"'),
    ("json.mesh_not_closed", mesh3(cube_mesh(triangles=CUBE_T[:-1])), CHECK, 65,
     'part "lid": the mesh is not closed'),
    ("json.mesh_inside_out", mesh3(cube_mesh(triangles=[t[::-1] for t in CUBE_T])), CHECK, 65,
     'part "lid"'),
    ("json.mesh_one_triangle_flipped",
     mesh3(cube_mesh(triangles=CUBE_T[:-1] + [CUBE_T[-1][::-1]])), CHECK, 65, 'part "lid"'),
    ("json.mesh_degenerate_triangle",
     mesh3(cube_mesh(vertices=[[a + b for a, b in zip(p, (0, 0, 1))] for p in CUBE_V] +
                     [[0.5, 0, 1]],
                     triangles=CUBE_T[:4] + [[0, 1, 5], [0, 5, 4]] + CUBE_T[6:] + [[0, 8, 1]])),
     CHECK, 65, "triangle 12"),
    # Zero-area triangles of an otherwise closed mesh are removed (docs/assembly-format.md): a
    # "triangle" that repeats a corner, and a sliver along an edge split at its midpoint.
    ("json.mesh_repeated_corner", mesh3(cube_mesh(triangles=CUBE_T + [[0, 0, 1]])), SINGLE, 0,
     '"verdict":"separable"'),
    ("json.mesh_sliver_removed",
     mesh3(cube_mesh(vertices=[[a + b for a, b in zip(p, (0, 0, 1))] for p in CUBE_V] +
                     [[0.5, 0, 1]],
                     triangles=CUBE_T[:4] + [[0, 8, 5], [8, 1, 5]] + CUBE_T[5:] + [[1, 8, 0]])),
     SINGLE, 0, '"verdict":"separable"'),
    ("json.mesh_index_out_of_range",
     mesh3(cube_mesh(triangles=CUBE_T[:2] + [[4, 5, 99]] + CUBE_T[3:])), CHECK, 65,
     'part "lid": triangle 2 refers to vertex 99, but the mesh has 8 vertices'),
    ("json.mesh_negative_index",
     mesh3(cube_mesh(triangles=CUBE_T[:2] + [[4, 5, -1]] + CUBE_T[3:])), CHECK, 65,
     'part "lid": triangle 2'),
    ("json.mesh_fractional_index",
     mesh3(cube_mesh(triangles=CUBE_T[:2] + [[4, 5, 7.5]] + CUBE_T[3:])), CHECK, 65,
     'part "lid": triangle 2'),
    ("json.mesh_too_few_triangles", mesh3(cube_mesh(triangles=CUBE_T[:3])), CHECK, 65,
     'part "lid"'),
    ("json.mesh_edge_in_four_triangles",
     mesh3(cube_mesh(triangles=CUBE_T + [[0, 3, 1], [0, 1, 3]])), CHECK, 65, 'part "lid"'),
    # The corner (1, 1, 1) of the cube pushed through its bottom face, just below it.
    ("json.mesh_self_intersecting",
     mesh3(cube_mesh(offset=(0, 0, 2), vertices=[[a + b for a, b in zip(p, (0, 0, 2))]
                                                 for p in CUBE_V[:7]] + [[0.9, 0.9, 1.9]])),
     CHECK, 65, 'part "lid": the mesh intersects itself'),
    # Two overlapping closed solids in one mesh: a valid union (docs/assembly-format.md).
    ("json.mesh_two_overlapping_solids",
     mesh3({"vertices": [[a + b for a, b in zip(p, (0, 0, 1))] for p in CUBE_V] +
            [[a + b for a, b in zip(p, (0.5, 0.5, 1.5))] for p in CUBE_V],
            "triangles": CUBE_T + [[i + 8 for i in t] for t in CUBE_T]}), SINGLE, 0,
     '"verdict":"separable"'),
    ("json.mesh_nan_vertex", mesh3(cube_mesh()).replace("[1, 1, 2]", "[1, NaN, 2]", 1), CHECK, 65,
     'part "lid"'),
    ("json.convex_piece_flat", assembly([TABLE3, {"name": "hull", "convex_pieces": [
        {"vertices": [[0, 0, 1], [1, 0, 1], [0, 1, 1], [1, 1, 1]]}]}], 3), CHECK, 65,
     'part "hull": convex piece 0 is flat'),
    ("json.convex_piece_three_vertices", assembly([TABLE3, {"name": "hull", "convex_pieces": [
        {"vertices": [[0, 0, 1], [1, 0, 1], [0, 1, 2]]}]}], 3), CHECK, 65, 'part "hull"'),
    # A "mesh_file" that does not exist: exit 66, naming the assembly file, the part and the file
    # it wants (cannot open ...).
    ("json.mesh_file_missing", mesh_file_part(None), CHECK, 66,
     'part "beam": "mesh_file": cannot open {dir}/json_mesh_file_missing_beam.obj'),
    ("json.mesh_file_bad_obj", mesh_file_part("o beam\nv 0 0 0\nf 1 2 3\n"), CHECK, 65,
     "vertex 2 is not defined"),
    ("json.mesh_file_mirror", mesh_file_part(obj_cube(), rotation=[[-1, 0, 0], [0, 1, 0],
                                                                   [0, 0, 1]]),
     CHECK, 65, 'part "beam"'),
    ("json.mesh_file_unknown_object", mesh_file_part(obj_cube(), object="pin"), CHECK, 65,
     '"pin"'),
    # ---- pair rules ----
    ("json.pair_unknown_part", assembly([TABLE2, box2("b", 0, 1, 1, 2)],
                                        pairs=[{"parts": ["b", "ghost"], "tolerance": 0.1}]),
     CHECK, 65, 'pair rule 0: no part is named "ghost"'),
    ("json.pair_same_part", assembly([TABLE2, box2("b", 0, 1, 1, 2)],
                                     pairs=[{"parts": ["b", "b"], "tolerance": 0.1}]),
     CHECK, 65, "pair rule 0"),
    ("json.pair_negative_tolerance", assembly([TABLE2, box2("b", 0, 1, 1, 2)],
                                              pairs=[{"parts": ["b", "table"], "tolerance": -1}]),
     CHECK, 65, "pair rule 0"),
    ("json.pair_unknown_key", assembly([TABLE2, box2("b", 0, 1, 1, 2)],
                                       pairs=[{"parts": ["b", "table"], "tolerence": 1}]),
     CHECK, 65, "pair rule 0"),
    ("json.pair_clearance_violated", assembly([TABLE2, box2("b", 0, 1.25, 1, 2)],
                                              pairs=[{"parts": ["table", "b"], "clearance": 0.5}]),
     CHECK, 65, 'parts closer than their clearance: "table" and "b"'),
    # ---- many parts: valid; answered within the limit, no crash, no hang ----
    ("json.1024_squares", squares(1024), SINGLE + ("--time-limit", "20"), (0, 1, 2),
     '"schema":"tsep-result"'),
    # The same run: --time-limit 20 holds (docs/cli.md: 1,000 boxes with --time-limit 2 end
    # after 2.3 s), here with a quarter more and a second for starting and ending.
    ("json.1024_squares_time_limit", None, SINGLE + ("--time-limit", "20"), (0, 1, 2),
     '"schema":"tsep-result"', {SAME_RUN: "json.1024_squares", MAX_SECONDS: 26}),
    # ---- STL and OBJ meshes ----
    ("stl.binary_ok", binary_stl(cube_triangles_xyz()), SINGLE, 0, '"verdict":"separable"'),
    ("stl.binary_truncated", lambda p: binary_stl(cube_triangles_xyz())[:-1], CHECK, 65,
     "as a binary STL its header gives 12 triangles, which need 684 bytes, and the file has 683"),
    ("stl.binary_truncated_solid_header",
     lambda p: binary_stl(cube_triangles_xyz(), header=b"solid cube")[:-20], CHECK, 65,
     'starts as an ASCII STL ("solid") but no "facet" or "endsolid" follows, and as a binary '
     "STL its header gives 12 triangles, which need 684 bytes, and the file has 664"),
    ("stl.binary_no_triangles", lambda p: binary_stl([]), CHECK, 65, "the file holds no triangle"),
    ("stl.binary_nan", lambda p: binary_stl(cube_triangles_xyz()).replace(
        struct.pack("<3f", 1, 1, 1), struct.pack("<3f", 1, float("nan"), 1), 1), CHECK, 65,
     "binary STL triangle"),
    ("stl.binary_open", lambda p: binary_stl(cube_triangles_xyz()[:-1]), CHECK, 65,
     "not closed"),
    ("stl.ascii_ok", ascii_stl(cube_triangles_xyz()), SINGLE, 0, '"verdict":"separable"'),
    ("stl.ascii_bad_vertex", ascii_stl(cube_triangles_xyz(), vertex_line=((1, 2), "vertex 1 x 0")),
     CHECK, 65, "STL line 13"),
    ("stl.ascii_short_vertex", ascii_stl(cube_triangles_xyz(), vertex_line=((0, 1), "vertex 1 0")),
     CHECK, 65, "STL line 5"),
    ("stl.ascii_four_vertices", lambda p: ascii_stl(cube_triangles_xyz()).replace(
        "    endloop", "      vertex 0 0 0\n    endloop", 1), CHECK, 65,
     "STL line 7: a facet has three vertices"),
    ("stl.ascii_truncated", lambda p: ascii_stl(cube_triangles_xyz())[:400], CHECK, 65,
     'the file ends inside solid "cube"'),
    ("stl.ascii_open", ascii_stl(cube_triangles_xyz()[:-1]), CHECK, 65, "not closed"),
    ("obj.ok", obj_cube(), SINGLE, 0, '"verdict":"separable"'),
    ("obj.face_out_of_range", obj_cube(faces=CUBE_T[:5] + [[0, 5, 40]] + CUBE_T[6:]), CHECK, 65,
     "OBJ line 16: vertex 41 is not defined (8 vertices so far)"),
    ("obj.face_zero_index", obj_cube(faces=CUBE_T[:5] + [[0, 5, -1]] + CUBE_T[6:]), CHECK, 65,
     "OBJ line 16"),
    ("obj.face_negative_out_of_range", lambda p: obj_cube().replace("f 1 6 5", "f 1 6 -9"),
     CHECK, 65, "OBJ line 16"),
    ("obj.face_two_vertices", lambda p: obj_cube().replace("f 1 6 5", "f 1 6"), CHECK, 65,
     "OBJ line 16"),
    ("obj.face_not_a_number", lambda p: obj_cube().replace("f 1 6 5", "f 1 six 5"), CHECK, 65,
     "OBJ line 16"),
    ("obj.vertex_not_a_number", lambda p: obj_cube().replace("v 1 1 1", "v 1 one 1"), CHECK, 65,
     "OBJ line 10"),
    ("obj.no_faces", "# vertices only\no cube\n" + "\n".join("v %d %d %d" % tuple(v)
                                                              for v in CUBE_V) + "\n",
     CHECK, 65, "the file holds no triangle"),
    ("obj.vertices_only_no_object", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", CHECK, 65,
     "the file holds no triangle"),
    ("obj.free_form", obj_cube(extra="cstype bspline\n"), CHECK, 65, "cstype"),
    ("obj.open", obj_cube(faces=CUBE_T[:-1]), CHECK, 65, "not closed"),
    # ---- BurrTools and DESIA puzzles ----
    *[(f"puzzle.truncated_gzip.{n}", truncated("tests/data/puzzles/CubeInCage.xmpuzzle", n),
       CHECK, 65, "truncated gzip data") for n in (2, 10, 100, 500, 945)],
    # The file is read before --problem / --solution apply (docs/cli.md).
    ("puzzle.truncated_gzip_with_solution",
     truncated("tests/data/puzzles/CubeInCage.xmpuzzle", 300),
     ("check", "--solution", "3"), 65, "truncated gzip data"),
    ("puzzle.corrupt_gzip", corrupt_gzip, CHECK, 65, "corrupt gzip data"),
    ("puzzle.garbage_gzip", garbage(4096, 3, first=b"\x1f\x8b"), CHECK, 65, "gzip"),
    ("puzzle.garbage_xml", garbage(4096, 3, first=b"<"), CHECK, 65, "malformed XML at line"),
    ("puzzle.garbage_desia", garbage(4096, 3, first=b"4 4 4\n"), CHECK, 65, "label"),
    ("puzzle.gzip_malformed_xml", puzzle_xml(lambda x: x.replace("</shapes>", "</shape>", 1)),
     CHECK, 65, "malformed XML at line"),
    ("puzzle.gzip_truncated_xml", puzzle_xml(lambda x: x[:len(x) // 2]), CHECK, 65,
     "malformed XML at line"),
    ("puzzle.gzip_not_xml", gz("just some text, no markup\n"), CHECK, 65, "XML"),
    ("puzzle.gzip_empty", gz(b""), CHECK, 65, "XML"),
    ("puzzle.gzip_of_json", gz(assembly([TABLE2])), CHECK, 65, "XML"),
    ("puzzle.wrong_root", "<?xml version=\"1.0\"?>\n<assembly/>\n", CHECK, 65, "puzzle"),
    ("puzzle.plain_malformed_xml", "<puzzle version=\"2\">\n  <shapes>\n</puzzle>\n", CHECK, 65,
     "malformed XML at line"),
    ("puzzle.voxel_count_short", puzzle_xml(lambda x: x.replace(
        ">######___##___##___##___##__#######<", ">######___##___##___##___##__######<", 1)),
     CHECK, 65, "shape 1: the voxel string has 34 cells, but the size 5x7x1 needs 35"),
    ("puzzle.voxel_bad_character", puzzle_xml(lambda x: x.replace(
        ">######___##___##___##___##__#######<", ">######___##___##___##___##__###X###<", 1)),
     CHECK, 65, "X"),
    ("puzzle.unknown_shape_id", puzzle_xml(lambda x: x.replace('<shape id="1" count="1"',
                                                               '<shape id="99" count="1"', 1)),
     CHECK, 65, "99"),
    ("puzzle.unsupported_grid", puzzle_xml(lambda x: x.replace('<gridType type="0"/>',
                                                               '<gridType type="1"/>', 1)),
     CHECK, 64, "gridType 1"),
    ("puzzle.desia_too_few_labels", desia(lambda t: t.rstrip().rsplit(None, 1)[0] + "\n"),
     CHECK, 65,
     "truncated: 63 of 64 voxel labels"),
    ("puzzle.desia_too_many_labels", desia(lambda t: t + " 3\n"), CHECK, 65,
     "more than 4x4x4 = 64 voxel labels"),
    ("puzzle.desia_wrong_header", desia(lambda t: "4 4 5" + t[5:]), CHECK, 65,
     "truncated: 64 of 80 voxel labels"),
    ("puzzle.desia_negative_label", desia(lambda t: t.replace("4 1 1 1", "4 -1 1 1", 1)), CHECK,
     65, "label"),
    ("puzzle.desia_all_empty", "2 2 1\n0 0\n0 0\n", CHECK, 65, "label"),
    ("puzzle.desia_zero_size", "0 4 4\n", CHECK, 65, "nx must be positive (got 0)"),
    ("puzzle.desia_header_only", "4 4 4\n", CHECK, 65, "truncated: 0 of 64 voxel labels"),
    # ---- STEP and BREP (the OpenCASCADE adapter) ----
    # OpenCASCADE's own words (its parser's line number) are part of tsep's one line.
    ("cad.step_truncated_half", truncated(AS1, 0.5), CHECK, 65,
     "malformed STEP file (the STEP parser rejected it) (OpenCASCADE: Undefined Parsing: Line 1487",
     {CAD: True}),
    ("cad.step_truncated_header", truncated(AS1, 300), CHECK, 65,
     "malformed STEP file (the STEP parser rejected it) (OpenCASCADE: Undefined Parsing: Line",
     {CAD: True}),
    ("cad.step_garbage", garbage(4096, 99, first=b"ISO-10303-21;\n"), CHECK, 65,
     "malformed STEP file (the STEP parser rejected it) (OpenCASCADE:", {CAD: True}),
    ("cad.step_header_only", b"ISO-10303-21;\n", CHECK, 65,
     "malformed STEP file (the STEP parser rejected it) (OpenCASCADE:", {CAD: True}),
    ("cad.step_no_shape", lambda p: source("tests/cli/data/step_header.stp"), CHECK, 65,
     "the STEP file holds no shape that can be transferred", {CAD: True}),
    # Motor-c.brep is itself bad input (docs/step.md): two pairs of solids overlap.
    ("cad.brep_motor_overlap", lambda p: source(MOTOR), CHECK, 65,
     'parts overlap in the file (B-rep common volume above', {CAD: True}),
    ("cad.brep_motor_overlap_pairs", lambda p: source(MOTOR), CHECK, 65,
     '"solid5" and "solid14" by 9096 mm^3, "solid8" and "solid15" by', {CAD: True}),
    ("cad.brep_truncated_half", truncated(MOTOR, 0.5), CHECK, 65,
     "malformed BREP file (OpenCASCADE: Not a TShape table)", {CAD: True}),
    ("cad.brep_truncated_header", truncated(MOTOR, 40), CHECK, 65,
     "malformed BREP file (OpenCASCADE: File was not written with this version of the topology)",
     {CAD: True}),
    ("cad.brep_garbage", garbage(4096, 5, first=b"DBRep_DrawableShape\n"), CHECK, 65,
     "malformed BREP file (OpenCASCADE: File was not written with this version of the topology)",
     {CAD: True}),
    # ---- tsep-cell files ----
    *[(f"cell.truncated.{n}", truncated(LEMMA, n), CELL, 65, "malformed JSON")
      for n in (1, 30, 80, 159)],
    ("cell.empty", b"", CELL, 65, "malformed JSON"),
    ("cell.garbage", garbage(2048, 11), CELL, 65, "malformed JSON"),
    ("cell.wrong_format", cell([{"a": [1, 0], "b": 0}], format="tsep-cells"), CELL, 65,
     "tsep-cell"),
    ("cell.an_assembly", assembly([TABLE2]), CELL, 65, "tsep-cell"),
    ("cell.wrong_version", cell([{"a": [1, 0], "b": 0}], version=3), CELL, 65, "version"),
    ("cell.nan", cell([{"a": [1, 0], "b": 0}]).replace("[1, 0]", "[NaN, 0]"), CELL, 65,
     "malformed JSON"),
    ("cell.1e400", cell([{"a": [1, 0], "b": 0}]).replace('"b": 0', '"b": 1e400'), CELL, 65,
     "1e400"),
    ("cell.row_wrong_length", cell([{"a": [1, 0], "b": 0}, {"a": [1, 0, 1], "b": 0}]), CELL, 65,
     "row 1"),
    ("cell.no_rows", cell([]), CELL, (0, 1), '"schema":"tsep-cell-result"'),
    ("cell.dimension_0", cell([], dimension=0), CELL, 65, "dimension"),
    ("cell.deep_nesting", lambda p: cell("@").replace('"@"', "[" * 200000 + "]" * 200000), CELL,
     65, "row 0 is not an object"),
    # A key twice: the last "b" wins silently (here -x >= 5: empty; with the first, -x >= -1:
    # bounded), where the tsep-assembly reader refuses any repeated key (JSON readers disagree
    # on which value wins).
    ("cell.duplicate_key", cell([{"a": [1], "b": 0}, {"a": [-1], "b": -1}], dimension=1).replace(
        '"b": -1', '"b": -1, "b": 5'), CELL, 65, 'key "b" appears twice in one object'),
    ("cell.missing", missing, CELL, 66, "cannot open"),
    ("cell.directory", directory, CELL, 66, "is a directory"),
    # ---- files that cannot be read ----
    ("file.missing", missing, CHECK, 66, "cannot open"),
    ("file.directory", directory, CHECK, 66, "is a directory"),
    ("file.dangling_symlink", dangling_symlink, CHECK, 66, "cannot open"),
    ("file.unreadable", unreadable, CHECK, 66, "cannot open", {ROOT: True}),
]


# ---- the runner ---------------------------------------------------------------------------

def adapter_available(tsep):
    p = subprocess.run([tsep, "check", os.path.join(SRC, "tests/cli/data/step_header.stp"),
                        "--json"], capture_output=True, text=True, timeout=TIMEOUT)
    if p.returncode == 64 and "adapter" in p.stderr:
        return False, p.stderr.strip()
    return True, None


SUFFIX = {"json": ".json", "stl": ".stl", "obj": ".obj", "puzzle": ".xmpuzzle", "cell": ".json",
          "file": ".json"}


def case_path(tmp, name):
    group = name.split(".")[0]
    if name.startswith("puzzle.desia"):
        suffix = ".puz"
    elif group == "cad":
        suffix = ".brep" if ".brep" in name else ".stp"
    else:
        suffix = SUFFIX[group]
    return os.path.join(tmp, name.replace(".", "_") + suffix)


def run_tsep(tsep, path, args):
    """(exit code or None after the timeout, stdout, stderr, seconds)."""
    argv = [tsep, args[0], path, *args[1:], "--json"]
    start = time.monotonic()
    try:
        p = subprocess.run(argv, capture_output=True, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        return None, "", "", time.monotonic() - start
    return (p.returncode, p.stdout.decode("utf-8", "replace"),
            p.stderr.decode("utf-8", "replace"), time.monotonic() - start)


def check_case(run, path, args, code, needle, flags):
    """(what is wrong or None, what tsep said: the message or the verdict) of a run."""
    rc, out, err, seconds = run
    codes = code if isinstance(code, tuple) else (code,)
    seen = f"exit {rc}, stdout {out[:300]!r}, stderr {err[:600]!r}"

    def result(wrong, said=None):
        return wrong, said

    if rc is None:
        return result(f"no answer within {TIMEOUT} s (hang)")
    if rc < 0:
        return result(f"killed by signal {-rc}; {seen}")
    if rc not in codes:
        return result(f"exit {rc}, expected {code}; {seen}")
    if flags.get(MAX_SECONDS) and seconds > flags[MAX_SECONDS]:
        return result(f"{seconds:.1f} s, more than {flags[MAX_SECONDS]} s; {seen}")
    if codes[0] <= 2:  # an answer: one document on stdout, nothing on stderr
        if err:
            return result(f"an answer with stderr {err[:600]!r}")
        if not out.endswith("\n") or "\n" in out[:-1]:
            return result(f"stdout is not one line: {out[:300]!r}")
        try:
            doc = json.loads(out)
        except ValueError as e:
            return result(f"stdout is not JSON ({e}): {out[:300]!r}")
        if args[0] == "check":
            errors = schema_check.validate(doc, SCHEMA)
            if errors:
                return result(f"not a valid tsep-result: {errors[:3]}")
        if needle not in out:
            return result(f"{needle!r} not in the answer: {out[:300]!r}")
        reason = f", reason {doc['reason']}" if doc.get("reason") else ""
        return result(None, f"exit {rc}, {doc['verdict']}{reason}")
    if out:
        return result(f"stdout is not empty; {seen}")
    lines = err[:-1].split("\n") if err.endswith("\n") else err.split("\n")
    if len(lines) != 1 or not err.endswith("\n"):
        return result(f"stderr is not exactly one line; {seen}")
    message = lines[0]
    if not message.startswith(PREFIX):
        return result(f"stderr does not start with {PREFIX!r}; {seen}")
    if path not in message:
        return result(f"the message does not name the file; {seen}")
    said = message[len(PREFIX):].replace(path, "FILE")  # the substring may not match the path
    if needle not in said:
        return result(f"{needle!r} not in the message; {seen}")
    return result(None, f"exit {rc}: {said}")


def main():
    tsep = sys.argv[1]
    names = [c[0] for c in CASES]
    if len(set(names)) != len(names):
        fail("two cases of the same name")
    only = sys.argv[3:]  # optional: run only the cases whose names start so
    cad, why = adapter_available(tsep)
    if not cad:
        print(f"note: STEP and BREP cases skipped, the adapter is not available: {why}")
    root = os.geteuid() == 0
    begin = time.monotonic()
    known, failures, ran, runs = [], [], 0, {}
    with tempfile.TemporaryDirectory() as tmp:
        for case in CASES:
            name, data, args, code, needle = case[:5]
            flags = case[5] if len(case) > 5 else {}
            if only and not any(name.startswith(o) for o in only):
                continue
            if flags.get(CAD) and not cad:
                print(f"skipped {name}: no OpenCASCADE adapter")
                continue
            if flags.get(ROOT) and root:
                print(f"skipped {name}: running as root, file permissions do not apply")
                continue
            if flags.get(SAME_RUN):
                path, run = runs[flags[SAME_RUN]]
            else:
                path = case_path(tmp, name)
                if callable(data):
                    data = data(path)
                if data is not None:
                    with open(path, "wb") as f:
                        f.write(data.encode("utf-8") if isinstance(data, str) else data)
                run = run_tsep(tsep, path, args)
                runs[name] = path, run
            if flags.get(CAD) and run[0] == 64 and "adapter" in run[2]:
                print(f"skipped {name}: the OpenCASCADE adapter is not available: {run[2].strip()}")
                continue
            seconds = run[3]
            wrong, said = check_case(run, path, args, code, needle.replace("{dir}", tmp), flags)
            ran += 1
            cmd = f"tsep {args[0]} {path} {' '.join(args[1:])} --json".replace("  ", " ")
            if flags.get(KNOWN_BAD):
                if wrong is None:
                    print(f"note: {name} is marked KNOWN_BAD ({flags[KNOWN_BAD]}) but passes now: "
                          f"remove the flag")
                else:
                    known.append(name)
                    print(f"known bad: {name} ({flags[KNOWN_BAD]}): {cmd}: {wrong}")
                continue
            if wrong is not None:
                failures.append(f"{name}: {cmd}: {wrong}")
                if not os.environ.get("CATALOGUE_ALL"):
                    break
                continue
            print(f"ok {name} ({seconds:.2f} s): {said[:160]}")
    total = time.monotonic() - begin
    print(f"{ran} cases in {total:.1f} s, {len(known)} known bad: {', '.join(known) or 'none'}")
    for f in failures:
        print("FAIL: " + f)
    if failures:
        sys.exit(1)


if __name__ == "__main__":
    main()
