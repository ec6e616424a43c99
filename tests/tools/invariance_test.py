#!/usr/bin/env python3
"""Metamorphic and random tests of `tsep check` on 2D assemblies, every plan checked by the
independent exact checker plan_check_2d.py.

  invariance_test.py TSEP EXAMPLES_DIR [--cases N] [--seed S] [--time-limit SECONDS]
                     [--repro-dir DIR] [--jobs J]

1. Every EXAMPLES_DIR/*.json (globbed at run time; 2D files only) and copies of it rotated by
   90, 180 and 270 degrees, mirrored (x -> -x), translated by (1024.5, -37.25), rotated by
   atan(4/3) and scaled by 5 (slanted edges, still exact; the tolerance scales too; not files
   with a pair clearance, measured along the axes), with the
   parts in reverse order, with the parts rotated in the list by one, and combinations of two
   of these (a copy whose coordinates would not be exact doubles is skipped), each answered
   with --query single, oneshot and oneshot --min-hands. A copy must get the original's
   verdict; every separable answer's plan must pass plan_check_2d; with --min-hands the
   number of hands and hands_minimal must be the original's; for single the number of moving
   parts must be the original's when the file fixes a part or the parts keep their order
   (otherwise tsep holds another part still and only relative motion is invariant). The
   original plan, mapped by the copy's transformation, must pass the checker on the copy too
   (a test of the checker's own invariance). One more copy gets the contact tolerance 2**-6
   (files without a tolerance): a tolerance only relaxes the constraints, so a separable
   original must stay separable and its plan must stay valid.
2. Random assemblies, seeded and deterministic, each with one transformed copy and the
   tolerance copy:
   a) 3-8 disjoint convex polygons (boxes, triangles, hulls) in the cells of a grid, some
      touching, at most one fixed: every pair is separated, so oneshot must be separable
      (dissertation 2.2.3 A: move each part away from a point of the fixed or first part,
      as in a dilation), and single too (Guibas and Yao: disjoint convex bodies in the plane
      can be taken apart one at a time along any direction, the first one alone);
   b) stacks of boxes on a fixed floor, side by side and touching, some parts made of two
      boxes: open (single must be separable: everything but the floor goes up), sunk into
      each other within a tolerance (the same), closed by a fixed frame (nothing is
      separable), or under fixed beams and beside walls (answer not known in advance);
   c) a square cut by random axis-parallel and diagonal lines into 3-8 convex tiles that
      touch along whole edges (single and oneshot must be separable, as in a), or with two
      tiles merged into one non-convex part (answer not known in advance);
   d) a grid split into random polyominoes, free, with one fixed, or in a fixed frame with an
      opening at the top (answer not known in advance).
3. On every assembly, the consistency oracles: single separable implies oneshot separable
   (equivalently, oneshot not separable implies single not separable); oneshot and
   oneshot --min-hands agree; when the fewest hands are proven, hands == 1 iff single is
   separable, and never more hands than plain oneshot uses. With tolerance 0, tsep's single
   verdict must equal that of single_oracle_2d.py, an independent exact decision.

Exit code 0 when everything holds, 1 with a list of failures (each with the file and the
command that reproduces it), 2 on a usage error. When tsep refuses --min-hands as not
available, those checks are skipped and the summary says so. Part of tsep; GPL-3.0-or-later.
"""

import argparse
import concurrent.futures
import copy
import glob
import json
import math
import os
import random
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from fractions import Fraction

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plan_check_2d  # noqa: E402
import single_oracle_2d  # noqa: E402

QUERIES = {"single": ["--query", "single"], "oneshot": ["--query", "oneshot"],
           "minhands": ["--query", "oneshot", "--min-hands"],
           "sequence": ["--query", "sequence"]}
# A shorter time limit per query where expansions can be long (undecided is only a note).
TIME_LIMIT = {"sequence": 2.0}
EXIT_OF_VERDICT = {"separable": 0, "not_separable": 1, "undecided": 2}

# ---- transformations ------------------------------------------------------------------------

SHIFT = (1024.5, -37.25)
# Linear part (a, b, c, d): (x, y) -> (a x + b y, c x + d y).
LINEAR = {"rot90": (0, -1, 1, 0), "rot180": (-1, 0, 0, -1), "rot270": (0, 1, -1, 0),
          "mirror": (-1, 0, 0, 1),
          # Rotation by atan(4/3) and scaling by 5: slanted edges with exact coordinates.
          "rotscale": (3, -4, 4, 3)}
SCALE = {"rotscale": 5}  # lengths (the tolerance) grow by this factor
ORDER = ("reverse", "rotlist")
# A contact tolerance on a file without one: only relaxes the constraints, so whatever was
# separable stays separable, by the original plan as well (the answer may improve).
LOOSEN = "loosen"
LOOSE_TOLERANCE = 2.0 ** -6
SINGLE_TRANSFORMS = ["rot90", "rot180", "rot270", "mirror", "translate", "reverse", "rotlist",
                     "rotscale"]
# Combinations of two: each geometric transformation once with another one or a reordering.
PAIR_TRANSFORMS = [("rot90", "mirror"), ("rot180", "translate"), ("mirror", "rotlist"),
                   ("translate", "reverse"), ("rotscale", "reverse"), ("rot270", "rotlist")]


class NotExact(Exception):
    """A translated coordinate does not fit a double exactly."""


def num(x):
    """A Python number for JSON: integers stay integers (no -0.0 surprises either way)."""
    if isinstance(x, float) and x.is_integer() and abs(x) < 2 ** 53:
        return int(x)
    return x


def map_point(name, p):
    x, y = p
    if name in LINEAR:
        a, b, c, d = LINEAR[name]
        out = []
        for p, r in ((a, b), (c, d)):
            w = p * float(x) + r * float(y)
            if Fraction(w) != p * Fraction(float(x)) + r * Fraction(float(y)):
                raise NotExact(f"{p} * {x} + {r} * {y} is not a double")
            out.append(num(w))
        return out
    if name == "translate":
        out = []
        for v, s in zip((x, y), SHIFT):
            w = float(v) + s
            if Fraction(w) != Fraction(float(v)) + Fraction(s):
                raise NotExact(f"{v} + {s} is not a double")
            out.append(num(w))
        return out
    return [x, y]


def map_vector(name, v):
    if name in LINEAR:
        return map_point(name, v)
    return list(v)


def transform_assembly(doc, name):
    out = copy.deepcopy(doc)
    if name == LOOSEN:
        if out.get("tolerance", 0) != 0:
            raise NotExact("the file has a tolerance already")
        out["tolerance"] = LOOSE_TOLERANCE
        return out
    if name in ORDER:
        parts = out["parts"]
        out["parts"] = parts[::-1] if name == "reverse" else parts[1:] + parts[:1]
        return out
    if name in SCALE and out.get("tolerance"):
        out["tolerance"] = out["tolerance"] * SCALE[name]
    if name in SCALE:
        for rule in out.get("pairs", []):
            if "clearance" in rule:
                # The clearance's cube stays axis-parallel: not invariant under this rotation.
                raise NotExact("a clearance is measured along the axes")
            if "tolerance" in rule:
                rule["tolerance"] = rule["tolerance"] * SCALE[name]
    for part in out["parts"]:
        if "boxes" in part and name in SCALE:
            # Not axis-parallel afterwards: the boxes become polygon regions.
            part["polygons"] = [{"outer": [[b[0], b[1]], [b[2], b[1]], [b[2], b[3]],
                                           [b[0], b[3]]]} for b in part.pop("boxes")]
        if "boxes" in part:
            boxes = []
            for b in part["boxes"]:
                p, r = map_point(name, b[0:2]), map_point(name, b[2:4])
                boxes.append([min(p[0], r[0]), min(p[1], r[1]), max(p[0], r[0]),
                              max(p[1], r[1])])
            part["boxes"] = boxes
        for key in ("polygon", "polygons"):
            if key in part:
                regions = [part[key]] if key == "polygon" else part[key]
                for region in regions:
                    region["outer"] = [map_point(name, p) for p in region["outer"]]
                    if "holes" in region:
                        region["holes"] = [[map_point(name, p) for p in h]
                                           for h in region["holes"]]
    return out


def transform_result(res, names, transforms):
    """The original's result mapped by the transformations: the same plan for the copy."""
    out = copy.deepcopy(res)
    out["parts"] = names
    for t in transforms:
        for step in (out.get("plan") or {}).get("steps", []):
            for m in step["moves"]:
                m["translation"] = map_vector(t, m["translation"])
        if out.get("velocities"):
            out["velocities"] = {k: map_vector(t, v) for k, v in out["velocities"].items()}
    return out


# ---- random assemblies ----------------------------------------------------------------------


def hull(points):
    """Convex hull of integer points, counterclockwise, no collinear vertices."""
    pts = sorted(set(points))
    if len(pts) < 3:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def random_convex(rng, index):
    """Case (a): disjoint convex parts, one per grid cell of side 4 (cells share edges, so
    parts that reach a cell's side may touch their neighbours)."""
    n = rng.randint(3, 8)
    side = math.isqrt(n - 1) + 2
    cells = rng.sample([(i, j) for i in range(side) for j in range(side)], n)
    q = 4  # lattice of quarter units inside a cell: 0..16
    parts = []
    for k, (ci, cj) in enumerate(cells):
        ox, oy = 4 * ci, 4 * cj
        kind = rng.choice(["full", "full", "box", "triangle", "hull"])

        def at(u, v):
            return [num(ox + u / q), num(oy + v / q)]

        if kind == "full":
            geom = {"boxes": [[ox, oy, ox + 4, oy + 4]]}
        elif kind == "box":
            u0, u1 = sorted(rng.sample(range(17), 2))
            v0, v1 = sorted(rng.sample(range(17), 2))
            if rng.random() < 0.5:
                u0, u1 = (0, u1) if rng.random() < 0.5 else (u0, 16)
            geom = {"boxes": [at(u0, v0) + at(u1, v1)]}
        else:
            while True:
                count = 3 if kind == "triangle" else rng.randint(4, 7)
                # Vertices on the cell's sides now and then, to touch the neighbours.
                pts = []
                for _ in range(count):
                    u, v = rng.randint(0, 16), rng.randint(0, 16)
                    if rng.random() < 0.3:
                        u = rng.choice([0, 16])
                    pts.append((u, v))
                ring = hull(pts)
                if len(ring) >= 3:
                    break
            if rng.random() < 0.5:
                ring = ring[::-1]  # orientation of the input is free
            geom = {"polygon": {"outer": [at(u, v) for u, v in ring]}}
        part = {"name": f"c{k}"}
        part.update(geom)
        parts.append(part)
    if rng.random() < 0.5:
        rng.choice(parts)["fixed"] = True
    return {"format": "tsep-assembly", "version": 1, "dimension": 2,
            "comment": f"random convex case {index} (invariance_test.py)", "parts": parts}


def random_stack(rng, index, mode):
    """Case (b): columns of stacked boxes on a fixed floor. mode: open; closed (a fixed frame
    around everything); beams (fixed beams above some columns and walls beside them); sunk (as
    open, but every box sinks 2**-7 into the one below, within the tolerance 2**-6)."""
    ncols = rng.randint(2, 4)
    xs = [0]
    for _ in range(ncols):
        xs.append(xs[-1] + rng.choice([1, 2, 3]))
    width = xs[-1]
    columns = []
    for c in range(ncols):
        h, boxes = 0, []
        for k in range(rng.randint(1, 3)):
            if boxes and rng.random() < 0.2 and mode != "sunk":
                h += 0.5  # a gap: the box above floats, which is allowed
            bh = rng.choice([1, 1.5, 2])
            sink = (k + 1) * 2.0 ** -7 if mode == "sunk" else 0
            boxes.append([xs[c], num(h - sink), xs[c + 1], num(h + bh - sink)])
            h += bh
        columns.append(boxes)
    top = max(b[-1][3] for b in columns)
    parts = []
    frame = [[-1, -1, width + 1, 0]]
    if mode == "closed":
        ceiling = num(top + rng.choice([0, 0.5, 1]))
        frame += [[-1, 0, 0, ceiling], [width, 0, width + 1, ceiling],
                  [-1, ceiling, width + 1, ceiling + 1]]
    parts.append({"name": "floor", "fixed": True, "boxes": frame})
    movable = []
    for c, boxes in enumerate(columns):
        for k, b in enumerate(boxes):
            movable.append({"name": f"s{c}_{k}", "boxes": [b], "col": c})
    if mode != "closed" and rng.random() < 0.6:
        # Two boxes of neighbouring columns become one rigid part (they touch at x = xs[c]).
        c = rng.randrange(ncols - 1)
        left = [p for p in movable if p["col"] == c]
        right = [p for p in movable if p["col"] == c + 1]
        a, b = rng.choice(left), rng.choice(right)
        a["boxes"] = a["boxes"] + b["boxes"]
        a["name"] += "+" + b["name"]
        movable.remove(b)
    if mode == "beams":
        first = 0  # beams over disjoint runs of columns, so that they never overlap
        for k in range(rng.randint(1, 2)):
            if first >= ncols:
                break
            c0 = rng.randrange(first, ncols)
            c1 = rng.randrange(c0, ncols)
            first = c1 + 1
            base = max(b[-1][3] for b in columns[c0:c1 + 1])
            y = num(base + rng.choice([0, 0, 0.5]))
            lo = xs[c0] if rng.random() < 0.5 else num(xs[c0] + 0.5)
            parts.append({"name": f"beam{k}", "fixed": True,
                          "boxes": [[lo, y, xs[c1 + 1], num(y + 1)]]})
        for side in ("left", "right"):
            if rng.random() < 0.5:
                h = rng.choice([1, 2, 3, 5])
                wall = [-1, 0, 0, h] if side == "left" else [width, 0, width + 1, h]
                parts.append({"name": f"wall_{side}", "fixed": True, "boxes": [wall]})
    for p in movable:
        del p["col"]
    rng.shuffle(movable)
    parts += movable
    if rng.random() < 0.3:
        parts = parts[1:] + parts[:1]  # the floor is not always first
    doc = {"format": "tsep-assembly", "version": 1, "dimension": 2,
           "comment": f"random stack case {index} ({mode}) (invariance_test.py)",
           "parts": parts}
    if mode == "sunk":
        doc["tolerance"] = 2.0 ** -6
    return doc


def split_convex(poly, a, b, c):
    """The parts of convex poly (Fraction points) on both sides of the line a x + b y = c;
    [poly] when the line does not cut through its interior."""
    side = [a * p[0] + b * p[1] - c for p in poly]
    if all(v >= 0 for v in side) or all(v <= 0 for v in side):
        return [poly]
    pos, neg = [], []
    for k, p in enumerate(poly):
        r, vp, vr = poly[(k + 1) % len(poly)], side[k], side[(k + 1) % len(poly)]
        if vp >= 0:
            pos.append(p)
        if vp <= 0:
            neg.append(p)
        if (vp > 0 > vr) or (vp < 0 < vr):
            t = vp / (vp - vr)
            x = (p[0] + t * (r[0] - p[0]), p[1] + t * (r[1] - p[1]))
            pos.append(x)
            neg.append(x)
    return [pos, neg]


def random_cuts(rng, index, merged):
    """Case (c): a square cut by random lines x = a, y = b, x + y = c, x - y = d (integers, so
    every vertex is a multiple of 1/2 and exact) into 3-8 convex tiles that touch along whole
    edges, with T-junctions and slants. merged: two neighbouring tiles become one non-convex
    part (two regions), and nothing is known of the answer."""
    size = 8
    tiles = [[(Fraction(0), Fraction(0)), (Fraction(size), Fraction(0)),
              (Fraction(size), Fraction(size)), (Fraction(0), Fraction(size))]]
    want = rng.randint(3, 8)
    for _ in range(40):
        if len(tiles) >= want:
            break
        kind = rng.randrange(4)
        a, b = ((1, 0), (0, 1), (1, 1), (1, -1))[kind]
        lo, hi = ((1, size - 1), (1, size - 1), (1, 2 * size - 1), (1 - size, size - 1))[kind]
        c = rng.randint(lo, hi)
        cut = [piece for t in tiles for piece in split_convex(t, a, b, c)]
        if len(cut) <= 8:
            tiles = cut
    regions = [[[num(float(x)), num(float(y))] for x, y in t] for t in tiles]
    parts = [{"name": f"t{k}", "polygon": {"outer": r}} for k, r in enumerate(regions)]
    if merged and len(parts) >= 3:
        # Two tiles that share a vertex become one part made of two regions.
        for _ in range(20):
            i, j = rng.sample(range(len(tiles)), 2)
            if set(tiles[i]) & set(tiles[j]):
                a, b = parts[i], parts[j]
                a["polygons"] = [a.pop("polygon"), b["polygon"]]
                a["name"] += "+" + b["name"]
                parts.remove(b)
                break
    if rng.random() < 0.4:
        rng.choice(parts)["fixed"] = True
    rng.shuffle(parts)
    return {"format": "tsep-assembly", "version": 1, "dimension": 2,
            "comment": f"random cut case {index} (invariance_test.py)", "parts": parts}


def random_puzzle(rng, index):
    """Case (d): a grid of unit cells split into 3-5 random polyominoes (unions of unit
    boxes), one of them fixed, or all in a fixed frame with an opening of 1-2 cells in its
    top, or free (answer not known in advance; the single oracle decides it)."""
    w, h = rng.randint(3, 5), rng.randint(3, 4)
    n = rng.randint(3, 5)
    owner = {c: k for k, c in enumerate(rng.sample([(x, y) for x in range(w)
                                                    for y in range(h)], n))}
    while len(owner) < w * h:
        x, y = rng.choice(sorted(owner))
        nb = rng.choice([(x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)])
        if 0 <= nb[0] < w and 0 <= nb[1] < h and nb not in owner:
            owner[nb] = owner[(x, y)]
    parts = [{"name": f"p{k}", "boxes": [[x, y, x + 1, y + 1] for (x, y), o in
                                         sorted(owner.items()) if o == k]} for k in range(n)]
    style = rng.choice(["fixed", "frame", "frame", "free"])
    if style == "fixed":
        rng.choice(parts)["fixed"] = True
    elif style == "frame":
        gx, gw = rng.randrange(w), rng.randint(1, 2)
        frame = [[-1, -1, w + 1, 0], [-1, 0, 0, h], [w, 0, w + 1, h]]
        if gx > 0:
            frame.append([-1, h, gx, h + 1])
        if gx + gw < w + 1:
            frame.append([min(gx + gw, w), h, w + 1, h + 1])
        parts.append({"name": "frame", "fixed": True, "boxes": frame})
    rng.shuffle(parts)
    return {"format": "tsep-assembly", "version": 1, "dimension": 2,
            "comment": f"random puzzle case {index} ({style}) (invariance_test.py)",
            "parts": parts}


def placement_error(doc):
    """What is wrong with the initial placement of doc (None: overlap-free), by the checker."""
    names = [p["name"] for p in doc["parts"]]
    res = {"schema": "tsep-result", "verdict": "separable", "parts": names, "groups": [names],
           "plan": {"steps": []}, "velocities": None}
    return plan_check_2d.check_plan(doc, res)


# ---- running tsep ---------------------------------------------------------------------------


class Run:
    def __init__(self, path, query, argv):
        self.path, self.query, self.argv = path, query, argv
        self.rc = None
        self.doc = None
        self.err = ""


def execute(run, timeout):
    try:
        p = subprocess.run(run.argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        run.rc, run.err = "timeout", f"no answer within {timeout} s"
        return run
    run.rc = p.returncode
    run.err = p.stderr.decode("utf-8", errors="replace").strip()
    if p.returncode in (0, 1, 2):
        try:
            run.doc = json.loads(p.stdout.decode("utf-8"))
        except ValueError as e:
            run.err += f" (stdout is not one JSON document: {e})"
    return run


class Case:
    """One assembly file and its answers; original is the Case it was transformed from."""

    def __init__(self, label, path, doc, original=None, transforms=()):
        self.label, self.path, self.doc = label, path, doc
        self.original, self.transforms = original, tuple(transforms)
        self.runs = {}
        self.expect = {}  # query -> verdict required by construction

    @property
    def names(self):
        return [p["name"] for p in self.doc["parts"]]

    @property
    def has_fixed(self):
        return any(p.get("fixed") is True for p in self.doc["parts"])

    @property
    def reordered(self):
        return any(t in ORDER for t in self.transforms)


class Report:
    def __init__(self, repro_dir):
        self.failures = []
        self.notes = []
        self.repro_dir = repro_dir
        self.plans_checked = 0

    def fail(self, case, message, run=None):
        path = case.path
        if self.repro_dir:
            os.makedirs(self.repro_dir, exist_ok=True)
            target = os.path.join(self.repro_dir, os.path.basename(path))
            shutil.copyfile(path, target)
            path = target
        line = f"{case.label}: {message}\n    file: {path}"
        if case.original is not None:
            orig = case.original.path
            if self.repro_dir and not orig.startswith(os.path.abspath(self.repro_dir)):
                target = os.path.join(self.repro_dir, os.path.basename(orig))
                shutil.copyfile(orig, target)
                orig = target
            line += f"\n    original: {orig}"
        if run is not None:
            argv = list(run.argv)
            argv[argv.index(run.path)] = path
            line += "\n    command: " + " ".join(shlex.quote(a) for a in argv)
        self.failures.append(line)


def moving_parts(doc):
    steps = doc["plan"]["steps"]
    return sum(1 for m in steps[0]["moves"] if any(v != 0 for v in m["translation"])) \
        if steps else 0


# Known bugs, reported as such (not hidden, not counted as failures) until fixed: (example,
# transform label, query, text of the error). Each is listed in the summary.
# (file, transform, query, text of the error): failures reported, not counted. Empty: the
# 3-4-5 rotation of lock_bolt_removable (a slanted zero-clearance channel cut at a non-dyadic
# point) is planned through a grid point of the next cell now.
KNOWN_BUGS = []


def known_bug(case, query, run):
    for name, transform, q, text in KNOWN_BUGS:
        if (q == query and case.label.startswith(name + "~") and transform in case.label
                and text in (run.err or "")):
            return True
    return False


def check_run(case, query, run, report):
    """The answer of one run on its own: exit code, document, plan."""
    if run.rc == "timeout" or run.rc not in (0, 1, 2) or run.doc is None:
        if run.rc == 70 and known_bug(case, query, run):
            report.notes.append(f"KNOWN BUG {case.label}: {query}: exit code 70, {run.err}")
            return False
        report.fail(case, f"{query}: exit code {run.rc}, {run.err}", run)
        return False
    doc = run.doc
    verdict = doc.get("verdict")
    if EXIT_OF_VERDICT.get(verdict) != run.rc:
        report.fail(case, f"{query}: exit code {run.rc} with verdict {verdict!r}", run)
        return False
    if doc.get("parts") != case.names:
        report.fail(case, f"{query}: parts {doc.get('parts')} are not the file's {case.names}",
                    run)
    if verdict == "separable":
        if doc.get("verified") is not True:
            report.fail(case, f"{query}: a separable answer with verified != true", run)
        error = plan_check_2d.check_plan(case.doc, doc)
        report.plans_checked += 1
        if error is not None:
            report.fail(case, f"{query}: the plan fails the exact check: {error}", run)
    elif verdict == "undecided":
        report.notes.append(f"{case.label}: {query} undecided ({doc.get('reason')})")
    want = case.expect.get(query)
    if want is not None and verdict not in (want, "undecided"):
        report.fail(case, f"{query}: verdict {verdict}, but {want} by construction", run)
    return True


def check_oracles(case, report):
    got = {q: r.doc for q, r in case.runs.items() if r.doc is not None}
    single, oneshot, minh = got.get("single"), got.get("oneshot"), got.get("minhands")
    decided = {q: d["verdict"] for q, d in got.items() if d["verdict"] != "undecided"}
    if decided.get("single") == "separable" and decided.get("oneshot") == "not_separable":
        report.fail(case, "single is separable but oneshot is not separable (a single-handed "
                          "plan is a one-shot plan)", case.runs["oneshot"])
    if decided.get("oneshot") == "separable" and decided.get("sequence") == "not_separable":
        report.fail(case, "oneshot is separable but sequence is not separable (a one-shot plan "
                          "is a plan of one step)", case.runs["sequence"])
    if decided.get("sequence") == "not_separable" and decided.get("single") == "separable":
        report.fail(case, "single is separable but sequence is not separable",
                    case.runs["sequence"])
    if "minhands" in decided and "oneshot" in decided and \
            decided["minhands"] != decided["oneshot"]:
        report.fail(case, f"oneshot says {decided['oneshot']}, oneshot --min-hands says "
                          f"{decided['minhands']}", case.runs["minhands"])
    if minh is not None and minh["verdict"] == "separable":
        hands = minh.get("hands")
        if minh.get("hands_minimal") is True and "single" in decided:
            if (hands == 1) != (decided["single"] == "separable"):
                report.fail(case, f"--min-hands proves {hands} hands, but single says "
                                  f"{decided['single']}", case.runs["minhands"])
        if oneshot is not None and oneshot["verdict"] == "separable" and \
                isinstance(hands, int) and isinstance(oneshot.get("hands"), int) and \
                hands > oneshot["hands"]:
            report.fail(case, f"--min-hands uses {hands} hands, plain oneshot only "
                              f"{oneshot['hands']}", case.runs["minhands"])
    if single is not None and single["verdict"] == "separable" and single.get("hands") != 1:
        report.fail(case, f"single plan with hands = {single.get('hands')}", case.runs["single"])


def check_single_oracle(case, report):
    """tsep's single verdict against single_oracle_2d (tolerance 0 and no pair rules only: the
    oracle models neither pair tolerances nor clearances); the oracle's own plan must pass the
    checker too."""
    run = case.runs.get("single")
    if run is None or run.doc is None or run.doc["verdict"] == "undecided" or \
            case.doc.get("tolerance", 0) != 0 or case.doc.get("pairs") or \
            case.original is not None:
        return False  # copies are compared with their original instead
    try:
        ok, d, moving = single_oracle_2d.decide_single(case.doc)
    except ValueError as e:
        report.fail(case, f"single oracle: {e}", run)
        return False
    want = "separable" if ok else "not_separable"
    if run.doc["verdict"] != want:
        report.fail(case, f"single: tsep says {run.doc['verdict']}, the independent oracle "
                          f"(single_oracle_2d.py) says {want}"
                    + (f": {moving} along ({d[0]}, {d[1]})" if ok else ""), run)
    if ok:
        rest = [n for n in case.names if n not in moving]
        res = {"schema": "tsep-result", "verdict": "separable", "parts": case.names,
               "groups": [moving, rest],
               "plan": {"steps": [{"moves": [{"part": n, "translation": [float(d[0]),
                                                                         float(d[1])]}
                                             for n in moving]}]}}
        if Fraction(float(d[0])) == d[0] and Fraction(float(d[1])) == d[1]:
            error = plan_check_2d.check_plan(case.doc, res)
            report.plans_checked += 1
            if error is not None:
                report.fail(case, f"ORACLE: its single plan fails the checker: {error}")
    return True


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
        if LOOSEN in case.transforms:
            # Monotone only: separable stays separable, and the original plan stays valid.
            if a["verdict"] == "separable" and b["verdict"] != "separable":
                report.fail(case, f"{query}: verdict {b['verdict']} with the tolerance "
                                  f"{LOOSE_TOLERANCE} ({what}), but the original with "
                                  f"tolerance 0 is separable (a tolerance only relaxes)",
                            run)
            if a["verdict"] == "separable":
                mapped = transform_result(a, case.names, case.transforms)
                error = plan_check_2d.check_plan(case.doc, mapped)
                report.plans_checked += 1
                if error is not None:
                    report.fail(case, f"{query}: CHECKER: the original plan fails with the "
                                      f"tolerance: {error}")
            continue
        if a["verdict"] != b["verdict"]:
            report.fail(case, f"{query}: verdict {b['verdict']} after {what}, the original "
                              f"says {a['verdict']}", run)
            continue
        if b["verdict"] != "separable":
            continue
        if query == "single" and (case.has_fixed or not case.reordered):
            if moving_parts(a) != moving_parts(b):
                report.fail(case, f"single moves {moving_parts(b)} parts after {what}, the "
                                  f"original {moving_parts(a)}", run)
        if query == "minhands":
            if a.get("hands_minimal") != b.get("hands_minimal"):
                report.fail(case, f"--min-hands: hands_minimal {b.get('hands_minimal')} after "
                                  f"{what}, the original {a.get('hands_minimal')}", run)
            elif a.get("hands") != b.get("hands"):
                if a.get("hands_minimal") is True:
                    report.fail(case, f"--min-hands: {b.get('hands')} hands after {what}, the "
                                      f"original {a.get('hands')} (both proven fewest)", run)
                else:
                    report.notes.append(f"{case.label}: --min-hands {b.get('hands')} vs "
                                        f"{a.get('hands')} hands, neither proven fewest")
        # The original plan mapped to the copy is a valid plan of the copy: the checker's
        # own invariance (a failure here is the checker's).
        try:
            mapped = transform_result(a, case.names, case.transforms)
        except NotExact:
            continue
        error = plan_check_2d.check_plan(case.doc, mapped)
        report.plans_checked += 1
        if error is not None:
            report.fail(case, f"{query}: CHECKER: the original plan mapped by {what} fails: "
                              f"{error}")


# ---- main -----------------------------------------------------------------------------------


def write(path, doc):
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def make_variants(case, transforms_list, workdir, report):
    out = []
    for transforms in transforms_list:
        doc = case.doc
        try:
            for t in transforms:
                doc = transform_assembly(doc, t)
        except NotExact as e:
            report.notes.append(f"{case.label}: {'+'.join(transforms)} skipped ({e})")
            continue
        label = f"{case.label}~{'+'.join(transforms)}"
        path = os.path.join(workdir, label.replace("~", ".") + ".json")
        write(path, doc)
        v = Case(label, path, doc, case, transforms)
        v.expect = dict(case.expect)
        if LOOSEN in transforms:
            v.expect = {q: w for q, w in v.expect.items() if w == "separable"}
        out.append(v)
    return out


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("tsep")
    ap.add_argument("examples")
    ap.add_argument("--cases", type=int, default=16,
                    help="random assemblies of each kind (default 16)")
    ap.add_argument("--seed", type=int, default=20240615)
    ap.add_argument("--time-limit", type=float, default=20.0,
                    help="--time-limit passed to tsep (default 20 s)")
    ap.add_argument("--repro-dir", default=None,
                    help="copy the files of failing cases here (default: keep the work folder "
                         "when something fails)")
    ap.add_argument("--jobs", type=int, default=max(1, min(4, os.cpu_count() or 1)))
    try:
        args = ap.parse_args(argv)
    except SystemExit as e:
        return 2 if e.code else 0
    start = time.monotonic()
    report = Report(args.repro_dir)
    workdir = tempfile.mkdtemp(prefix="tsep-invariance-")

    # Is --min-hands available? (Refused with exit 64 "not available yet" before it is.)
    files = sorted(glob.glob(os.path.join(args.examples, "*.json")))
    if not files:
        print(f"no examples in {args.examples}")
        return 1
    probe = execute(Run(files[0], "minhands", [args.tsep, "check", files[0], "--json",
                                               *QUERIES["minhands"]]), 120)
    queries = dict(QUERIES)
    if probe.rc == 64:
        del queries["minhands"]
        report.notes.append(f"--min-hands is not available in this tsep ({probe.err}); its "
                            f"checks are skipped")

    # Examples and their copies.
    cases = []
    skipped = []
    for path in files:
        try:
            with open(path, encoding="utf-8") as f:
                doc = json.load(f)
        except (OSError, ValueError) as e:
            report.failures.append(f"{path}: unreadable example: {e}")
            continue
        if doc.get("format") != "tsep-assembly" or doc.get("dimension") != 2:
            skipped.append(os.path.basename(path))
            continue
        name = os.path.splitext(os.path.basename(path))[0]
        orig = Case(name, path, doc)
        cases.append(orig)
        cases += make_variants(orig, [(t,) for t in SINGLE_TRANSFORMS] + PAIR_TRANSFORMS +
                               [(LOOSEN,)], workdir, report)
    n_example_files = sum(1 for c in cases if c.original is None)

    # Random assemblies, each with one random copy.
    rng = random.Random(args.seed)
    all_transforms = [(t,) for t in SINGLE_TRANSFORMS] + PAIR_TRANSFORMS
    random_cases = 0
    for i in range(args.cases):
        for kind in ("convex", "stack", "cuts", "puzzle"):
            if kind == "puzzle":
                doc = random_puzzle(rng, i)
                expect = {}
            elif kind == "convex":
                doc = random_convex(rng, i)
                expect = {"single": "separable", "oneshot": "separable",
                          "minhands": "separable"}
            elif kind == "cuts":
                merged = i % 2 == 1
                doc = random_cuts(rng, i, merged)
                expect = {} if merged else {"single": "separable", "oneshot": "separable",
                                            "minhands": "separable"}
                kind = "cuts_merged" if merged else "cuts"
            else:
                mode = ("open", "closed", "beams", "sunk", "beams")[i % 5]
                doc = random_stack(rng, i, mode)
                free = {"single": "separable", "oneshot": "separable", "minhands": "separable"}
                expect = {"open": free, "sunk": free,
                          "closed": {"single": "not_separable", "oneshot": "not_separable",
                                     "minhands": "not_separable"}}.get(mode, {})
                kind = f"stack_{mode}"
            label = f"random_{kind}_{i:02d}"
            error = placement_error(doc)
            if error is not None:
                raise AssertionError(f"generator bug, {label}: {error}")
            path = os.path.join(workdir, label + ".json")
            write(path, doc)
            case = Case(label, path, doc)
            case.expect = expect
            cases.append(case)
            copies = [rng.choice(all_transforms)]
            if doc.get("tolerance", 0) == 0:
                copies.append((LOOSEN,))
            cases += make_variants(case, copies, workdir, report)
            random_cases += 1

    # Run tsep: every case, every query, in parallel (the checks below are serial).
    runs = []
    for case in cases:
        for query, qargs in queries.items():
            limit = min(args.time_limit, TIME_LIMIT.get(query, args.time_limit))
            run = Run(case.path, query, [args.tsep, "check", case.path, "--json", *qargs,
                                         "--time-limit", repr(limit)])
            case.runs[query] = run
            runs.append(run)
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        list(pool.map(lambda r: execute(r, args.time_limit + 60), runs))
    tsep_seconds = time.monotonic() - start

    oracle_cases = 0
    for case in cases:
        for query, run in case.runs.items():
            check_run(case, query, run, report)
        check_oracles(case, report)
        if check_single_oracle(case, report):
            oracle_cases += 1
        if case.original is not None:
            compare_with_original(case, report)

    wall = time.monotonic() - start
    verdicts = {}
    for case in cases:
        for query, run in case.runs.items():
            v = run.doc["verdict"] if run.doc else f"exit {run.rc}"
            verdicts[(query, v)] = verdicts.get((query, v), 0) + 1
    print(f"invariance_test: {n_example_files} example files "
          f"({len([c for c in cases if c.original and not c.label.startswith('random_')])} "
          f"transformed copies), {random_cases} random assemblies "
          f"({len([c for c in cases if c.original and c.label.startswith('random_')])} copies), "
          f"{len(runs)} tsep runs, {report.plans_checked} plans checked exactly, "
          f"{oracle_cases} single verdicts decided independently, "
          f"{wall:.1f} s wall ({tsep_seconds:.1f} s until all tsep answers)")
    if skipped:
        print("  skipped (not 2D tsep-assembly): " + ", ".join(skipped))
    print("  verdicts: " + ", ".join(f"{q} {v}: {n}" for (q, v), n in sorted(verdicts.items())))
    for note in report.notes:
        print("  note: " + note)
    if args.repro_dir or not report.failures:
        shutil.rmtree(workdir, ignore_errors=True)  # failing files were copied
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
