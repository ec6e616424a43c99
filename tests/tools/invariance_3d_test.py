#!/usr/bin/env python3
"""Metamorphic and random tests of `tsep check` on 3D assemblies, every plan checked by the
independent exact checker plan_check_3d.py.

  invariance_3d_test.py TSEP EXAMPLES_3D_DIR [--cases N] [--seed S] [--time-limit SECONDS]
                        [--jobs J] [--repro-dir DIR] [--without-desk] [--no-grid-search]

1. The small 3D examples (SMALL_EXAMPLES) and copies of them with the axes permuted (all five
   non-trivial permutations), mirrored (x -> -x, z -> -z), translated by the dyadic vector
   (1024.5, -37.25, 3.125), with the parts in reverse order or rotated in the list by one, and
   combinations of two of these, each answered with --query single, oneshot, sequence and
   disassemble.
   A copy must get the original's verdict (and the verdict examples/3d/README.md gives by
   construction, examples_3d_test.EXPECT); every answer passes examples_3d_test.check_answer
   (exit code, document, every plan and every node plan of a disassembly exactly by
   plan_check_3d); the original's plan (and tree), mapped by the copy's transformation, must
   pass the checker on the copy too (the checker's own invariance). desk1 (11 parts; its
   disassembly on a copy with the parts reordered peels one drawer at a time) with four copies only: permuted, mirrored, permuted and mirrored, translated and
   reversed, its runs first and with --time-limit 60 (--without-desk leaves it out).
2. N random voxel assemblies (default 20; seeded, deterministic), unions of unit boxes with
   integer coordinates, overlap-free (checked by plan_check_3d), each with one transformed copy:
   a) a small grid (2-3 cells a side) split into 2-4 random polycubes, a few cells left empty,
      sometimes one part fixed (answer not known in advance);
   b) a hollow box (its cavity 1-2 cells a side) around 1-2 polycubes that fill the cavity:
      closed (not separable by construction: whatever is inside can never leave a bounded
      cavity, and nothing is outside) or with one wall cell removed (not known in advance);
   c) two or three voxel rings linked like a chain (each ring's hole is filled by a bar of the
      next one): not separable by construction (linked rings cannot be pulled apart), or with
      one ring cut open (not known in advance);
   d) an open box (a cup) around 2-3 polycubes that fill its cavity (not known in advance).
3. On every assembly the oracles: single separable implies oneshot separable implies sequence
   separable, and a one-hand oneshot motion implies single separable; disassemble separable
   (into single parts) implies sequence separable; the root of the disassembly tree has the sequence query's verdict (it is that
   query); with two parts the two verdicts are equal. On the random ones an independent one:
   when some part is removable by one straight axis-parallel move (a candidate plan built
   here, each part along +-x, +-y, +-z far away, accepted by plan_check_3d), single and
   sequence must be separable; when the parts can be taken away one after the other so (greedily: taking a part
   away never blocks another), disassemble must be separable.

Exit code 0 when everything holds, 1 with a list of failures (each with the file and the
command that reproduces it), 2 on a usage error. Undecided answers are notes, not compared.
Part of tsep; GPL-3.0-or-later.
"""

import argparse
import concurrent.futures
import copy
import json
import os
import random
import shlex
import shutil
import sys
import tempfile
import time
from fractions import Fraction

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import examples_3d_test as ex  # noqa: E402
import plan_check_3d  # noqa: E402

QUERIES = ("single", "oneshot", "sequence", "disassemble")
SMALL_EXAMPLES = ("lock_bolt_3d", "lock_bolt_3d_locked", "box_in_cage")
# desk1 and its copies: a longer limit (a reordered copy's disassembly takes 12-20 s).
DESK_TIME_LIMIT = 60.0
SEP, NOT = ex.SEP, ex.NOT
# Not separable by construction: by no query.
ALL_NOT = {"single": NOT, "oneshot": NOT, "sequence": NOT, "disassemble": NOT}

# ---- transformations ------------------------------------------------------------------------

SHIFT = (1024.5, -37.25, 3.125)
# New coordinate i is the old coordinate PERM[name][i].
PERM = {"perm_yxz": (1, 0, 2), "perm_xzy": (0, 2, 1), "perm_zyx": (2, 1, 0),
        "perm_yzx": (1, 2, 0), "perm_zxy": (2, 0, 1)}
MIRROR = {"mirror_x": 0, "mirror_z": 2}
ORDER = ("reverse", "rotlist")
SINGLE_TRANSFORMS = list(PERM) + list(MIRROR) + ["translate"] + list(ORDER)
PAIR_TRANSFORMS = [("perm_yzx", "mirror_x"), ("translate", "reverse"),
                   ("perm_zyx", "translate"), ("mirror_z", "rotlist"),
                   ("perm_xzy", "reverse")]


def num(x):
    if isinstance(x, float) and x.is_integer() and abs(x) < 2 ** 53:
        return int(x)
    return x


def map_vector(name, v):
    """The linear part of a transformation applied to a vector (translations are free)."""
    if name in PERM:
        return [v[PERM[name][i]] for i in range(3)]
    if name in MIRROR:
        out = list(v)
        c = MIRROR[name]
        out[c] = num(-v[c]) if v[c] != 0 else v[c]
        return out
    return list(v)


def map_point(name, p):
    if name == "translate":
        out = []
        for c in range(3):
            w = float(p[c]) + SHIFT[c]
            assert Fraction(w) == Fraction(float(p[c])) + Fraction(SHIFT[c]), "not exact"
            out.append(num(w))
        return out
    return map_vector(name, p)


def flips_orientation(name):
    if name in MIRROR:
        return True
    if name in PERM:
        p = PERM[name]
        inversions = sum(1 for i in range(3) for j in range(i + 1, 3) if p[i] > p[j])
        return inversions % 2 == 1
    return False


def transform_assembly(doc, name):
    out = copy.deepcopy(doc)
    if name in ORDER:
        parts = out["parts"]
        out["parts"] = parts[::-1] if name == "reverse" else parts[1:] + parts[:1]
        return out
    for part in out["parts"]:
        if "boxes" in part:
            boxes = []
            for b in part["boxes"]:
                p, r = map_point(name, b[0:3]), map_point(name, b[3:6])
                boxes.append([min(p[c], r[c]) for c in range(3)] +
                             [max(p[c], r[c]) for c in range(3)])
            part["boxes"] = boxes
        if "convex_pieces" in part:
            for piece in part["convex_pieces"]:
                piece["vertices"] = [map_point(name, v) for v in piece["vertices"]]
        if "mesh" in part:
            part["mesh"]["vertices"] = [map_point(name, v) for v in part["mesh"]["vertices"]]
            if flips_orientation(name):  # keep the normals outward
                part["mesh"]["triangles"] = [[a, c, b] for a, b, c in part["mesh"]["triangles"]]
    return out


def map_plan(plan, transforms):
    if plan is None:
        return None
    plan = copy.deepcopy(plan)
    for t in transforms:
        for step in plan["steps"]:
            for m in step["moves"]:
                m["translation"] = map_vector(t, m["translation"])
    return plan


def transform_result(res, names, transforms):
    """The original's answer mapped by the transformations: the same plan (and tree) for the
    copy, whose parts are `names` in its own file order."""
    out = copy.deepcopy(res)
    out["parts"] = names
    out["plan"] = map_plan(out.get("plan"), transforms)
    # Velocities are not mapped: the checker then holds the mapped plan alone.
    out["velocities"] = None
    out["hands"] = None

    def tree(node):
        node["plan"] = map_plan(node.get("plan"), transforms)
        for c in node.get("children") or []:
            tree(c)

    if isinstance(out.get("disassembly"), dict):
        tree(out["disassembly"])
        out["disassembly"]["parts"] = names
    return out


# ---- random voxel assemblies ----------------------------------------------------------------


def cells_to_boxes(cells):
    """Unit cells (x, y, z) as boxes, runs along x merged."""
    boxes = []
    for (x, y, z) in sorted(cells, key=lambda c: (c[2], c[1], c[0])):
        if boxes and boxes[-1][1:3] == [y, z] and boxes[-1][3] == x and \
                boxes[-1][4:6] == [y + 1, z + 1]:
            boxes[-1][3] = x + 1
        else:
            boxes.append([x, y, z, x + 1, y + 1, z + 1])
    return boxes


NEIGHBOURS = ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1))


def grow(rng, cells, n):
    """Splits the set `cells` into n connected polycubes (random seeds, random growth); cells
    not reachable from a seed stay unowned (returned in the last list)."""
    cells = sorted(cells)
    seeds = rng.sample(cells, n)
    owner = {c: k for k, c in enumerate(seeds)}
    free = set(cells) - set(seeds)
    for _ in range(10 * len(cells)):
        if not free:
            break
        c = rng.choice(sorted(owner))
        d = rng.choice(NEIGHBOURS)
        nb = (c[0] + d[0], c[1] + d[1], c[2] + d[2])
        if nb in free:
            owner[nb] = owner[c]
            free.discard(nb)
    return [[c for c, o in owner.items() if o == k] for k in range(n)], sorted(free)


def document(label, parts):
    return {"format": "tsep-assembly", "version": 1, "dimension": 3,
            "comment": f"{label} (invariance_3d_test.py)", "parts": parts}


def random_polycubes(rng, index):
    dims = [rng.randint(2, 3) for _ in range(3)]
    cells = [(x, y, z) for x in range(dims[0]) for y in range(dims[1]) for z in range(dims[2])]
    n = rng.randint(2, min(4, len(cells) // 2))
    pieces, _ = grow(rng, cells, n)
    parts = []
    for k, piece in enumerate(pieces):
        # A few cells left empty (never a whole part).
        if len(piece) > 2 and rng.random() < 0.3:
            piece = piece[:]
            piece.remove(rng.choice(piece))
        parts.append({"name": f"p{k}", "boxes": cells_to_boxes(piece)})
    if rng.random() < 0.5:
        rng.choice(parts)["fixed"] = True
    rng.shuffle(parts)
    return document(f"random polycubes {index}", parts), {}


def random_shell(rng, index, closed):
    cav = [rng.randint(1, 2) for _ in range(3)]
    outer = [c + 2 for c in cav]
    inside = {(x, y, z) for x in range(1, cav[0] + 1) for y in range(1, cav[1] + 1)
              for z in range(1, cav[2] + 1)}
    wall = {(x, y, z) for x in range(outer[0]) for y in range(outer[1]) for z in range(outer[2])
            } - inside
    if not closed:
        # A wall cell next to the cavity (not on an edge of the box) goes.
        holes = [c for c in sorted(wall) if sum(1 for d in NEIGHBOURS if
                                                (c[0] + d[0], c[1] + d[1], c[2] + d[2]) in
                                                inside) == 1]
        wall.discard(rng.choice(holes))
    n = rng.randint(1, min(2, len(inside)))
    pieces, _ = grow(rng, inside, n)
    parts = [{"name": "shell", "boxes": cells_to_boxes(wall)}]
    parts += [{"name": f"in{k}", "boxes": cells_to_boxes(p)} for k, p in enumerate(pieces)]
    if rng.random() < 0.5:
        parts[0]["fixed"] = True
    rng.shuffle(parts)
    # Closed: every inner part stays in the bounded cavity forever, so it never gets apart from
    # the shell (cells that grow() leaves unowned only add room inside).
    expect = ALL_NOT if closed else {}
    return document(f"random shell {index} ({'closed' if closed else 'open'})", parts), expect


def random_cup(rng, index):
    """An open box (a cup: the hollow box of random_shell without the wall over its cavity's top)
    around 2-3 polycubes that fill the cavity (2-3 cells a side, 1-2 high); not known in
    advance."""
    cav = [rng.randint(2, 3), rng.randint(2, 3), rng.randint(1, 2)]
    inside = {(x, y, z) for x in range(1, cav[0] + 1) for y in range(1, cav[1] + 1)
              for z in range(1, cav[2] + 1)}
    wall = {(x, y, z) for x in range(cav[0] + 2) for y in range(cav[1] + 2)
            for z in range(cav[2] + 1)} - inside
    pieces, _ = grow(rng, inside, rng.randint(2, 3))
    parts = [{"name": "cup", "boxes": cells_to_boxes(wall)}]
    parts += [{"name": f"in{k}", "boxes": cells_to_boxes(p)} for k, p in enumerate(pieces)]
    if rng.random() < 0.5:
        parts[0]["fixed"] = True
    rng.shuffle(parts)
    return document(f"random cup {index}", parts), {}


def ring_cells(plane, origin, length=3):
    """A square ring of unit cells, 3 wide and `length` long along x, its hole the cells inside
    the border, in the plane "xy" (z = origin's) or "xz" (y = origin's), lower corner at
    origin."""
    ox, oy, oz = origin
    out = []
    for a in range(length):
        for b in range(3):
            if 0 < a < length - 1 and b == 1:
                continue
            out.append((ox + a, oy + b, oz) if plane == "xy" else (ox + a, oy, oz + b))
    return out


def random_chain(rng, index, cut):
    """Voxel rings linked like a chain. Ring A in the plane z = 1 (x, y in 0..2, hole (1,1,1));
    ring B in the plane y = 1 (x in 1..3, z in 0..2, hole (2,1,1)): B's cell (1,1,1) passes
    through A's hole and A's cell (2,1,1) fills B's hole. With three rings B is longer (x in
    1..4, hole (2,1,1) and (3,1,1)) and ring C lies in the plane z = 1 (x in 3..5, y in 0..2,
    hole (4,1,1)): B's cell (4,1,1) passes through C's hole, C's cell (3,1,1) fills the rest
    of B's hole. Linked rings never come apart, by any motion: not separable. cut: one cell of
    the last ring, not one of the linking cells, is removed (not known in advance then)."""
    three = rng.random() < 0.5
    rings = [("A", ring_cells("xy", (0, 0, 1))),
             ("B", ring_cells("xz", (1, 1, 0), 4 if three else 3))]
    if three:
        rings.append(("C", ring_cells("xy", (3, 0, 1))))
    links = {(1, 1, 1), (2, 1, 1), (3, 1, 1), (4, 1, 1)}
    parts = []
    for k, (name, cells) in enumerate(rings):
        if cut and k == len(rings) - 1:
            cells = list(cells)
            cells.remove(rng.choice([c for c in cells if c not in links]))
        parts.append({"name": name, "boxes": cells_to_boxes(cells)})
    if rng.random() < 0.5:
        rng.choice(parts)["fixed"] = True
    rng.shuffle(parts)
    expect = {} if cut else ALL_NOT
    kind = ("three" if three else "two") + (" cut" if cut else " linked")
    return document(f"random chain {index} ({kind})", parts), expect


def random_case(rng, index):
    kind = index % 5
    if kind in (0, 3):
        return "polycubes", random_polycubes(rng, index)
    if kind == 1:
        closed = index % 10 == 1
        return ("shell_closed" if closed else "shell_open"), random_shell(rng, index, closed)
    if kind == 2:
        cut = index % 10 == 7
        return ("chain_cut" if cut else "chain"), random_chain(rng, index, cut)
    return "cup", random_cup(rng, index)


# ---- the straight-move oracle ---------------------------------------------------------------


def span(doc):
    lo = [min(b[c] for p in doc["parts"] for b in p["boxes"]) for c in range(3)]
    hi = [max(b[c + 3] for p in doc["parts"] for b in p["boxes"]) for c in range(3)]
    return max(h - l for l, h in zip(lo, hi))


def straight_removal(doc):
    """A part that leaves by one axis-parallel straight move, with its direction, proven by a
    plan that plan_check_3d accepts (one step: the part, or when it is fixed all the others the
    other way, by more than the assembly's size); None when there is none."""
    names = [p["name"] for p in doc["parts"]]
    fixed = {p["name"] for p in doc["parts"] if p.get("fixed") is True}
    far = span(doc) + 1
    for name in names:
        others = [n for n in names if n != name]
        if name in fixed and fixed - {name}:
            continue
        for axis in range(3):
            for sign in (1, -1):
                d = [0, 0, 0]
                d[axis] = sign * far
                if name in fixed:
                    moves = [{"part": n, "translation": [-c for c in d]} for n in others]
                else:
                    moves = [{"part": name, "translation": d}]
                res = {"schema": "tsep-result", "verdict": SEP, "parts": names,
                       "groups": [[name], others], "plan": {"steps": [{"moves": moves}]}}
                if plan_check_3d.check_plan(doc, res) is None:
                    return name, tuple(d)
    return None


def straight_disassembly(doc):
    """Parts taken away one after the other, each by one straight axis move (greedy: taking a
    part away never blocks another one); the order, or None when it gets stuck."""
    doc = copy.deepcopy(doc)
    order = []
    while len(doc["parts"]) > 1:
        got = straight_removal(doc)
        if got is None:
            return None
        order.append(got)
        doc["parts"] = [p for p in doc["parts"] if p["name"] != got[0]]
    return order


# ---- cases, runs, checks --------------------------------------------------------------------


class Case:
    def __init__(self, label, path, doc, original=None, transforms=()):
        self.label, self.path, self.doc = label, path, doc
        self.original, self.transforms = original, tuple(transforms)
        self.runs = {}
        self.expect = {}

    @property
    def names(self):
        return [p["name"] for p in self.doc["parts"]]

    @property
    def reordered(self):
        return any(t in ORDER for t in self.transforms)


class Report:
    def __init__(self, repro_dir):
        self.failures, self.notes = [], []
        self.repro_dir = repro_dir
        self.plans_checked = 0
        self.oracle_plans = 0

    def keep(self, path):
        if not self.repro_dir:
            return path
        os.makedirs(self.repro_dir, exist_ok=True)
        target = os.path.join(self.repro_dir, os.path.basename(path))
        if os.path.abspath(path) != os.path.abspath(target):
            shutil.copyfile(path, target)
        return target

    def fail(self, case, message, run=None):
        path = self.keep(case.path)
        line = f"{case.label}: {message}\n    file: {path}"
        if case.original is not None:
            line += f"\n    original: {self.keep(case.original.path)}"
        if run is not None:
            argv = list(run.argv)
            argv[argv.index(run.path)] = path
            line += "\n    command: " + " ".join(shlex.quote(a) for a in argv)
        self.failures.append(line)


def write(path, doc):
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def make_variants(case, transforms_list, workdir):
    out = []
    for transforms in transforms_list:
        doc = case.doc
        for t in transforms:
            doc = transform_assembly(doc, t)
        label = f"{case.label}~{'+'.join(transforms)}"
        path = os.path.join(workdir, label.replace("~", ".") + ".json")
        write(path, doc)
        v = Case(label, path, doc, case, transforms)
        v.expect = dict(case.expect)
        out.append(v)
    return out


def check_case(case, report):
    for query, run in case.runs.items():
        try:
            checked, _ = ex.check_answer(case.doc, run)
            report.plans_checked += checked
        except ex.Failure as e:
            report.fail(case, f"{query}: {e}", run)
            continue
        verdict = run.doc["verdict"]
        if verdict == "undecided":
            report.notes.append(f"{case.label}: {query} undecided ({run.doc.get('reason')}, "
                                f"{run.seconds:.1f} s)")
        want = case.expect.get(query)
        if want is not None and verdict not in (want, "undecided"):
            report.fail(case, f"{query}: verdict {verdict}, but {want} by construction", run)
    got = {q: r.doc["verdict"] for q, r in case.runs.items()
           if r.doc is not None and r.doc.get("verdict") in (SEP, NOT)}
    seq, dis = got.get("sequence"), got.get("disassemble")
    one, many = got.get("single"), got.get("oneshot")
    # One subset along one direction is a one-shot motion, and a one-shot motion a sequence.
    for weaker, w, stronger, s in (("single", one, "oneshot", many),
                                   ("oneshot", many, "sequence", seq)):
        if w == SEP and s == NOT:
            report.fail(case, f"{weaker} is separable but {stronger} is not", case.runs[stronger])
    if one is not None and many == SEP and case.runs["oneshot"].doc.get("hands") == 1 and \
            one == NOT:
        report.fail(case, "oneshot found a one-hand motion but single is not separable",
                    case.runs["single"])
    if dis == SEP and seq == NOT:
        report.fail(case, "disassemble is separable (into single parts) but sequence is not "
                          "separable", case.runs["sequence"])
    if seq is not None and dis is not None:
        root = case.runs["disassemble"].doc["disassembly"]["verdict"]
        if root in (SEP, NOT) and root != seq:
            report.fail(case, f"the disassembly's root is {root}, the sequence query {seq}",
                        case.runs["disassemble"])
        if len(case.names) == 2 and seq != dis:
            report.fail(case, f"two parts, but sequence {seq} and disassemble {dis}",
                        case.runs["disassemble"])


def check_oracle(case, report):
    """Random originals only: the straight-move oracle (see the module docstring)."""
    removal = straight_removal(case.doc)
    report.oracle_plans += 1
    seq = case.runs["sequence"].doc
    if removal is not None and seq is not None and seq["verdict"] == NOT:
        report.fail(case, f"sequence: not separable, but {removal[0]!r} leaves by the straight "
                          f"move {removal[1]} (plan_check_3d accepts it)", case.runs["sequence"])
    order = straight_disassembly(case.doc) if removal is not None else None
    dis = case.runs["disassemble"].doc
    if order is not None and dis is not None and dis["verdict"] == NOT:
        report.fail(case, f"disassemble: not separable, but the parts leave one by one by "
                          f"straight moves: {order}", case.runs["disassemble"])
    single = case.runs["single"].doc
    if removal is not None and single is not None and single["verdict"] == NOT:
        report.fail(case, f"single: not separable, but {removal[0]!r} leaves by the straight "
                          f"move {removal[1]} (plan_check_3d accepts it)", case.runs["single"])
    if case.expect.get("sequence") == NOT and removal is not None:
        report.fail(case, f"GENERATOR: not separable by construction, but {removal[0]!r} leaves "
                          f"by {removal[1]}")
    return removal is not None, order is not None


def compare_with_original(case, report):
    orig = case.original
    what = "+".join(case.transforms)
    for query, run in case.runs.items():
        base = orig.runs.get(query)
        if base is None or base.doc is None or run.doc is None:
            continue
        a, b = base.doc, run.doc
        if "undecided" in (a["verdict"], b["verdict"]):
            if a["verdict"] != b["verdict"]:
                report.notes.append(f"{case.label}: {query} {b['verdict']} vs the original's "
                                    f"{a['verdict']} (a limit, not compared)")
            continue
        if a["verdict"] != b["verdict"]:
            report.fail(case, f"{query}: verdict {b['verdict']} after {what}, the original "
                              f"says {a['verdict']}", run)
            continue
        # The original's plan mapped to the copy: valid there too (the checker's invariance).
        mapped = transform_result(a, case.names, case.transforms)
        if query in ("single", "oneshot", "sequence") and a["verdict"] == SEP:
            error = plan_check_3d.check_plan(case.doc, mapped)
            report.plans_checked += 1
            if error is not None:
                report.fail(case, f"{query}: CHECKER: the original plan mapped by {what} fails: "
                                  f"{error}")
        if query == "disassemble" and not case.reordered and \
                a["disassembly"]["verdict"] == SEP:
            # (Reordered copies hold another part still when none is fixed: skipped.)
            try:
                _, n = ex.check_disassembly(case.doc, mapped)
                report.plans_checked += n
            except ex.Failure as e:
                report.fail(case, f"{query}: CHECKER: the original tree mapped by {what} fails: "
                                  f"{e}")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("tsep")
    ap.add_argument("examples")
    ap.add_argument("--cases", type=int, default=20, help="random assemblies (default 20)")
    ap.add_argument("--seed", type=int, default=20241215)
    ap.add_argument("--time-limit", type=float, default=20.0,
                    help="--time-limit passed to tsep (default 20 s)")
    ap.add_argument("--jobs", type=int, default=max(1, min(2, os.cpu_count() or 1)))
    ap.add_argument("--repro-dir", default=None,
                    help="copy the files of failing cases here (default: keep the work folder "
                         "when something fails)")
    ap.add_argument("--no-grid-search", action="store_true",
                    help="pass --no-grid-search to every run: the exact search alone (the grid "
                         "search over unit axis moves answers most box assemblies first)")
    ap.add_argument("--without-desk", action="store_true",
                    help="leave out desk1 and its four copies (about 25 s of the run)")
    try:
        args = ap.parse_args(argv)
    except SystemExit as e:
        return 2 if e.code else 0
    start = time.monotonic()
    report = Report(args.repro_dir)
    workdir = tempfile.mkdtemp(prefix="tsep-invariance-3d-")

    cases = []
    examples = list(SMALL_EXAMPLES) + ([] if args.without_desk else ["desk1"])
    for name in examples:
        path = os.path.join(args.examples, name + ".json")
        try:
            with open(path, encoding="utf-8") as f:
                doc = json.load(f)
        except (OSError, ValueError) as e:
            report.failures.append(f"{path}: unreadable example: {e}")
            continue
        orig = Case(name, path, doc)
        orig.expect = dict(ex.EXPECT.get(name, {}))
        cases.append(orig)
        if name == "desk1":
            transforms = [("perm_zxy",), ("mirror_x",), ("translate", "reverse"),
                          ("perm_yzx", "mirror_x")]
        else:
            transforms = [(t,) for t in SINGLE_TRANSFORMS] + PAIR_TRANSFORMS
        cases += make_variants(orig, transforms, workdir)
    n_examples = sum(1 for c in cases if c.original is None)

    rng = random.Random(args.seed)
    all_transforms = [(t,) for t in SINGLE_TRANSFORMS] + PAIR_TRANSFORMS
    random_originals = []
    kinds = {}
    for i in range(args.cases):
        kind, (doc, expect) = random_case(rng, i)
        kinds[kind] = kinds.get(kind, 0) + 1
        label = f"random_{kind}_{i:02d}"
        error = plan_check_3d.initial_overlaps(doc)
        if error is not None:
            raise AssertionError(f"generator bug, {label}: {error}")
        path = os.path.join(workdir, label + ".json")
        write(path, doc)
        case = Case(label, path, doc)
        case.expect = expect
        cases.append(case)
        random_originals.append(case)
        cases += make_variants(case, [rng.choice(all_transforms)], workdir)

    runs = []
    for case in cases:
        desk = case.label.startswith("desk1")
        limit = max(args.time_limit, DESK_TIME_LIMIT) if desk else args.time_limit
        for query in QUERIES:
            argv = ex.tsep_argv(args.tsep, case.path, query, limit)
            if args.no_grid_search:
                argv.append("--no-grid-search")
            run = ex.Run(case.path, query, argv, case.label)
            run.limit = limit
            case.runs[query] = run
            runs.append(run)
    # The long ones first, so that the other workers take the many short ones meanwhile.
    runs.sort(key=lambda r: (not r.label.startswith("desk1"), r.query != "disassemble"))
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        list(pool.map(lambda r: ex.run_tsep(r, r.limit + 60), runs))
    tsep_seconds = time.monotonic() - start

    straight = complete = 0
    for case in cases:
        check_case(case, report)
        if case.original is not None:
            compare_with_original(case, report)
    for case in random_originals:
        s, c = check_oracle(case, report)
        straight += s
        complete += c

    wall = time.monotonic() - start
    verdicts = {}
    for run in runs:
        v = run.doc["verdict"] if run.doc else f"exit {run.rc}"
        verdicts[(run.query, v)] = verdicts.get((run.query, v), 0) + 1
    slowest = max(runs, key=lambda r: r.seconds or 0)
    per_query = {q: sum(r.seconds or 0 for r in runs if r.query == q) for q in QUERIES}
    n_copies = len(cases) - n_examples - len(random_originals)
    print(f"invariance_3d_test: {n_examples} examples and {len(random_originals)} random "
          f"assemblies ({', '.join(f'{k} {n}' for k, n in sorted(kinds.items()))}), "
          f"{n_copies} transformed copies, {len(runs)} tsep runs "
          f"({', '.join(f'{q} {s:.1f} s' for q, s in per_query.items())} in all, slowest "
          f"{slowest.label} {slowest.query} {slowest.seconds:.2f} s), "
          f"{report.plans_checked} plans checked exactly, {report.oracle_plans} oracle cases "
          f"({straight} with a straight removal, {complete} taken apart by straight moves), "
          f"{wall:.1f} s wall ({tsep_seconds:.1f} s until all tsep answers)")
    print("  verdicts: " + ", ".join(f"{q} {v}: {n}" for (q, v), n in sorted(verdicts.items())))
    for note in report.notes:
        print("  note: " + note)
    if args.repro_dir or not report.failures:
        shutil.rmtree(workdir, ignore_errors=True)
    if report.failures:
        print(f"FAILED: {len(report.failures)} failure(s); the files are in "
              f"{args.repro_dir or workdir}")
        for line in report.failures:
            print("- " + line)
        return 1
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
