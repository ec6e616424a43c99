#!/usr/bin/env python3
"""Independent exact checker of the plans that `tsep check --json` outputs for 2D assemblies.

  plan_check_2d.py ASSEMBLY.json RESULT.json [--tolerance T] [--fixed PART]...
                   [--clearance A:B=C]...

prints "ok" and exits 0 when the plan of RESULT (a tsep-result document, CONTRACT.md section 4)
is valid for ASSEMBLY (a tsep-assembly document, docs/assembly-format.md); otherwise prints what
is wrong (which pair, which step, at which time) and exits 1. Import it and call check_plan() or
check_files() for the error string (None when valid), initial_overlaps() for the initial
placement alone.

What is checked, in exact rationals (fractions.Fraction; every JSON number is read as the
nearest double, as tsep reads it, and that double is taken exactly):

- "parts" are the assembly's names in file order; every part is in exactly one group;
- the steps are applied in order; in each step every listed part translates by its vector
  while the others rest, and the interiors of two parts never overlap at any time t in [0, 1]
  of any step (touching and sliding along each other is allowed); the initial placement too;
- fixed parts (the file's, and --fixed) never move;
- after the last step, two parts of different groups have a non-zero relative translation in
  the last step, and continuing that motion forever (t in [0, infinity)) never makes them
  overlap;
- "velocities", when given for a one-step plan: every part's translation is the same positive
  multiple of its velocity, and "hands" is the number of distinct non-zero velocities.

Method, on purpose unlike tsep's own (Minkowski sums of CGAL's decomposition): every region of
a part (outer ring with its holes) is cut into convex trapezoids by vertical lines through all
its vertices (even-odd rule inside each slab; a region's rings never cross). Two parts overlap
iff some trapezoid of one overlaps some trapezoid of the other (pieces are closed and
full-dimensional, so an open overlap of the unions contains an open overlap of two pieces).
For convex T moving by t*w relative to convex U, the separating axis theorem over the edge
normals n of both gives the open interval of times at which the interiors overlap:
  intersection over n of { t : min_U(n.x) - max_T(n.x) < t (n.w) < max_U(n.x) - min_T(n.x) }.
A step collides iff that interval meets [0, 1]; the final ray iff it meets [0, infinity).

Tolerance e > 0 (the file's "tolerance", or --tolerance): each axis bound is moved inwards by
e * |n|_up, where |n|_up >= |n| is a rational upper bound of the Euclidean norm, so a pair of
trapezoids counts as overlapping only when its penetration depth exceeds e on every axis. This
is a conservative relaxation: a motion along which the parts never overlap by a penetration
depth of more than e is never rejected (a trapezoid pair overlaps at most as deeply as its
parts), but an overlap deeper than e spread over several trapezoids, none of which overlaps by
more than e, is accepted. tsep relaxes its own (other) pieces the same way (cspace-2d.md). With
e = 0 the check is exact.

Clearance c > 0 for a pair (A, B) (a rule {"parts": [A, B], "clearance": c} of the file's
"pairs", a later rule for the same pair replacing an earlier one as in tsep, or --clearance
A:B=C, which adds to and overrides the file's): B grown by the square C = [-c, c]^2 (Minkowski
sum B + C) may not overlap the interior of A, at the initial placement, during every step and
along the final ray; touching the grown part is allowed, as touching is for other pairs. So the
two parts never come closer than c along both axes at once (L-infinity distance >= c). Such a
pair has tolerance 0 (the file's tolerance and --tolerance do not apply to it). Exact: B + C is
the union of the grown trapezoids U + C, so A and B + C overlap iff some trapezoid T of A and
some U + C do; and since C = -C, (T + d + t w) - (U + C) = (T - U) + C + d + t w, a convex
polygon whose edges are edges of T, of U or of C, so the edge normals of T and U and the axis
normals (1, 0) and (0, 1) are all the candidate axes, and along an axis n the support of U + C
is that of U widened by c |n|_1 = c (|n.x| + |n.y|) on both sides:
  min_U(n.x) - max_T(n.x) - c |n|_1 < t (n.w) < max_U(n.x) - min_T(n.x) + c |n|_1.
The bounding box filters widen U's and B's boxes by c, the exact boxes of U + C and B + C.

Part of tsep; GPL-3.0-or-later.
"""

import argparse
import json
import math
import sys
from fractions import Fraction

ZERO = Fraction(0)


class PlanError(Exception):
    pass


def q(value, where):
    """A JSON number as the exact rational of the double tsep reads for it."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise PlanError(f"{where}: not a number ({value!r})")
    as_double = float(value)  # integers above 2**53 round once, as in tsep's reader
    if not math.isfinite(as_double):
        raise PlanError(f"{where}: not a finite double ({value!r})")
    return Fraction(as_double)


def fmt(x):
    """A rational for a message: exact, with its decimal value when it is not an integer."""
    if x.denominator == 1:
        return str(x.numerator)
    return f"{x} (~{float(x):.6g})"


def fmt_vec(v):
    return "(" + ", ".join(fmt(c) for c in v) + ")"


# ---- geometry -------------------------------------------------------------------------------


def read_ring(ring, where):
    if not isinstance(ring, list):
        raise PlanError(f"{where}: a ring must be an array of [x, y]")
    pts = []
    for k, p in enumerate(ring):
        if not isinstance(p, list) or len(p) != 2:
            raise PlanError(f"{where}: vertex {k} is not [x, y]")
        pts.append((q(p[0], f"{where} vertex {k}"), q(p[1], f"{where} vertex {k}")))
    # Repeated consecutive vertices (cyclically, so also a closing copy of the first) go.
    out = []
    for p in pts:
        if not out or out[-1] != p:
            out.append(p)
    while len(out) > 1 and out[0] == out[-1]:
        out.pop()
    if len(out) < 3:
        raise PlanError(f"{where}: fewer than 3 distinct vertices")
    return out


def part_regions(part, where):
    """The regions of a 2D part: a list of rings lists (outer ring first, then its holes)."""
    keys = [k for k in ("polygon", "polygons", "boxes") if k in part]
    if len(keys) != 1:
        raise PlanError(f"{where}: expected exactly one of polygon, polygons, boxes")
    key = keys[0]
    regions = []
    if key == "boxes":
        for b, box in enumerate(part["boxes"]):
            if not isinstance(box, list) or len(box) != 4:
                raise PlanError(f"{where}: box {b} is not [xmin, ymin, xmax, ymax]")
            x0, y0, x1, y1 = (q(v, f"{where} box {b}") for v in box)
            if not (x0 < x1 and y0 < y1):
                raise PlanError(f"{where}: box {b} is empty")
            regions.append([[(x0, y0), (x1, y0), (x1, y1), (x0, y1)]])
    else:
        polys = [part["polygon"]] if key == "polygon" else part["polygons"]
        for r, poly in enumerate(polys):
            rings = [read_ring(poly["outer"], f"{where} region {r} outer ring")]
            for h, hole in enumerate(poly.get("holes", [])):
                rings.append(read_ring(hole, f"{where} region {r} hole {h}"))
            regions.append(rings)
    return regions


def trapezoids(rings):
    """Vertical slab decomposition of one region (outer ring and holes, pairwise disjoint
    boundaries): a list of convex pieces, each a list of distinct vertices counterclockwise."""
    edges = []
    xs = set()
    for ring in rings:
        for i, p in enumerate(ring):
            r = ring[(i + 1) % len(ring)]
            xs.add(p[0])
            if p[0] == r[0]:
                continue  # vertical edges bound no slab interior
            a, b = (p, r) if p[0] < r[0] else (r, p)
            edges.append((a, b))
    xs = sorted(xs)

    def y_at(e, x):
        (ax, ay), (bx, by) = e
        return ay + (by - ay) * (x - ax) / (bx - ax)

    pieces = []
    for x0, x1 in zip(xs, xs[1:]):
        xm = (x0 + x1) / 2
        crossing = [e for e in edges if e[0][0] <= x0 and e[1][0] >= x1]
        crossing.sort(key=lambda e: y_at(e, xm))
        if len(crossing) % 2:
            raise PlanError("internal: odd number of edges across a slab (invalid region)")
        for lo, hi in zip(crossing[0::2], crossing[1::2]):
            ring = [(x0, y_at(lo, x0)), (x1, y_at(lo, x1)), (x1, y_at(hi, x1)),
                    (x0, y_at(hi, x0))]
            piece = []
            for p in ring:
                if not piece or piece[-1] != p:
                    piece.append(p)
            if len(piece) > 1 and piece[0] == piece[-1]:
                piece.pop()
            pieces.append(piece)
    return pieces


def canonical_axis(dx, dy):
    """The normal of edge (dx, dy), scaled so that its first non-zero coordinate is 1 (parallel
    edges give one axis; the tolerance term scales with the axis, so the choice is free)."""
    nx, ny = dy, -dx
    if nx != 0:
        return (Fraction(1), ny / nx)
    return (Fraction(0), Fraction(1))


def norm_up(n):
    """A rational upper bound of the Euclidean norm of n, within 2**-40 relatively."""
    sq = n[0] * n[0] + n[1] * n[1]
    scale = 1 << 40
    num, den = sq.numerator, sq.denominator
    # sqrt(num/den) = sqrt(num*den*scale^2) / (den*scale); round the integer root up.
    target = num * den * scale * scale
    root = math.isqrt(target)
    if root * root < target:
        root += 1
    return Fraction(root, den * scale)


AXES = ((Fraction(1), ZERO), (ZERO, Fraction(1)))  # the edge normals of the square C


class Piece:
    __slots__ = ("verts", "axes", "proj", "xmin", "xmax", "ymin", "ymax")

    def __init__(self, verts):
        self.verts = verts
        axes = []
        for i, p in enumerate(verts):
            r = verts[(i + 1) % len(verts)]
            a = canonical_axis(r[0] - p[0], r[1] - p[1])
            if a not in axes:
                axes.append(a)
        self.axes = axes
        self.proj = {}
        self.xmin = min(p[0] for p in verts)
        self.xmax = max(p[0] for p in verts)
        self.ymin = min(p[1] for p in verts)
        self.ymax = max(p[1] for p in verts)

    def project(self, n):
        got = self.proj.get(n)
        if got is None:
            vals = [n[0] * p[0] + n[1] * p[1] for p in self.verts]
            got = (min(vals), max(vals))
            self.proj[n] = got
        return got


class Part:
    def __init__(self, name, fixed, regions):
        self.name = name
        self.fixed = fixed
        self.pieces = [Piece(v) for rings in regions for v in trapezoids(rings)]
        self.xmin = min(p.xmin for p in self.pieces)
        self.xmax = max(p.xmax for p in self.pieces)
        self.ymin = min(p.ymin for p in self.pieces)
        self.ymax = max(p.ymax for p in self.pieces)


def read_clearances(doc, parts):
    """The clearances of the file's "pairs" rules: {(i, j): c} with part indices i < j and
    c > 0. A later rule for the same pair replaces an earlier one (as in tsep), so a rule
    without "clearance" removes the pair's clearance; a rule's "tolerance" and "overlap" are
    not checked here (only its "clearance")."""
    rules = doc.get("pairs", [])
    if not isinstance(rules, list):
        raise PlanError("\"pairs\" is not a list of pair rules")
    index = {p.name: k for k, p in enumerate(parts)}
    out = {}
    for r, rule in enumerate(rules):
        if not isinstance(rule, dict):
            continue
        has = "clearance" in rule
        names = rule.get("parts")
        if not isinstance(names, list) or len(names) != 2 or \
                any(not isinstance(x, str) or x not in index for x in names) or \
                names[0] == names[1]:
            if has:
                raise PlanError(f"pair rule {r}: \"parts\" must be two different part names "
                                f"(got {names!r})")
            continue
        key = tuple(sorted((index[names[0]], index[names[1]])))
        if not has:
            out.pop(key, None)
            continue
        c = q(rule["clearance"], f"pair rule {r}: clearance")
        if c <= 0:
            raise PlanError(f"pair rule {r}: clearance must be > 0 (got {fmt(c)})")
        out[key] = c
    return out


def merge_clearances(parts, clear, clearances):
    """clear (read_clearances()) with the clearances argument {(name_a, name_b): c} (either
    order; or a list of ((name_a, name_b), c), later ones overriding earlier ones) added and
    overriding; a c of 0 removes the pair's clearance."""
    out = dict(clear)
    if not clearances:
        return out
    index = {p.name: k for k, p in enumerate(parts)}
    items = clearances.items() if isinstance(clearances, dict) else clearances
    for names, value in items:
        if not isinstance(names, (tuple, list)) or len(names) != 2 or \
                any(x not in index for x in names) or names[0] == names[1]:
            raise PlanError(f"--clearance: {names!r} is not a pair of two different parts")
        try:
            c = Fraction(value)
        except (TypeError, ValueError, OverflowError):
            raise PlanError(f"--clearance: {value!r} is not a finite number") from None
        if c < 0:
            raise PlanError(f"--clearance: clearance < 0 for {json.dumps(names[0])} and "
                            f"{json.dumps(names[1])}")
        key = tuple(sorted((index[names[0]], index[names[1]])))
        if c == 0:
            out.pop(key, None)
        else:
            out[key] = c
    return out


def read_assembly(doc, extra_fixed=()):
    """The parts of a 2D tsep-assembly document and its tolerance."""
    if not isinstance(doc, dict) or doc.get("format") != "tsep-assembly":
        raise PlanError("not a tsep-assembly document")
    if doc.get("dimension") != 2:
        raise PlanError(f"only 2D assemblies are checked (dimension {doc.get('dimension')!r})")
    parts = []
    names = set()
    for i, p in enumerate(doc.get("parts", [])):
        name = p.get("name")
        if not isinstance(name, str) or not name or name in names:
            raise PlanError(f"part {i}: missing or repeated name")
        names.add(name)
        parts.append(Part(name, p.get("fixed", False) is True,
                          part_regions(p, f"part {json.dumps(name)}")))
    if not parts:
        raise PlanError("the assembly has no parts")
    for name in extra_fixed:
        if name not in names:
            raise PlanError(f"--fixed: no part named {json.dumps(name)}")
    for p in parts:
        if p.name in extra_fixed:
            p.fixed = True
    tol = q(doc.get("tolerance", 0), "tolerance")
    if tol < 0:
        raise PlanError("tolerance < 0")
    return parts, tol


_CACHE = {}


def _read_cached(doc, extra_fixed):
    """read_assembly() for a document seen recently again (the tests check several plans of
    one assembly; the pieces and their projections are immutable once built)."""
    key = (json.dumps(doc, sort_keys=True), tuple(sorted(extra_fixed)))
    got = _CACHE.get(key)
    if got is None:
        parts, tol = read_assembly(doc, extra_fixed)
        got = (parts, tol, read_clearances(doc, parts))
        if len(_CACHE) >= 64:
            _CACHE.pop(next(iter(_CACHE)))
        _CACHE[key] = got
    return got


# ---- motion ---------------------------------------------------------------------------------


def overlap_times(T, U, d, w, tol, clearance=ZERO):
    """The open interval (lo, hi) of t where int(T + d + t w) meets int(U), None for +-infinity,
    or False when it is empty (separating axis theorem over both pieces' edge normals). With a
    clearance c > 0 (and tol 0), U grown by the square [-c, c]^2 instead of U: the axis normals
    join the candidate axes and U's support widens by c |n|_1 (see the docstring)."""
    lo = hi = None
    for axes in ((T.axes, U.axes, AXES) if clearance else (T.axes, U.axes)):
        for n in axes:
            tmin, tmax = T.project(n)
            umin, umax = U.project(n)
            nd = n[0] * d[0] + n[1] * d[1]
            a = umin - tmax - nd
            b = umax - tmin - nd
            if clearance:
                s = clearance * (abs(n[0]) + abs(n[1]))
                a -= s
                b += s
            if tol:
                s = tol * norm_up(n)
                a += s
                b -= s
            if a >= b:
                return False
            nw = n[0] * w[0] + n[1] * w[1]
            if nw == 0:
                if a < 0 < b:
                    continue
                return False
            a, b = a / nw, b / nw
            if nw < 0:
                a, b = b, a
            lo = a if lo is None or a > lo else lo
            hi = b if hi is None or b < hi else hi
            if lo >= hi:
                return False
    return (lo, hi)


def hit_time(interval, t_end):
    """A time of [0, t_end] (t_end None: infinity) inside the open interval, or None."""
    if interval is False:
        return None
    lo, hi = interval
    if t_end is not None and lo is not None and lo >= t_end:
        return None
    if hi is not None and hi <= 0:
        return None
    start = ZERO if lo is None or lo < 0 else lo
    if hi is None and t_end is None:
        return start + 1
    end = t_end if hi is None else (hi if t_end is None or hi < t_end else t_end)
    return (start + end) / 2


def boxes_apart(A, dA, B, dB, w, t_end, clearance=ZERO):
    """True when the bounding boxes of A (at offset dA, sweeping by t w, t in [0, t_end], None:
    infinity) and of B (at offset dB, widened by the clearance on every side: the box of B
    grown by [-c, c]^2) never share an interior point: then no pair of their pieces collides.
    A and B are Parts or Pieces (anything with xmin, xmax, ymin, ymax)."""
    c = clearance
    for amin, amax, bmin, bmax, shift, wc in (
            (A.xmin, A.xmax, B.xmin - c, B.xmax + c, dA[0] - dB[0], w[0]),
            (A.ymin, A.ymax, B.ymin - c, B.ymax + c, dA[1] - dB[1], w[1])):
        lo, hi = amin + shift, amax + shift
        if t_end is None:
            # The ray sweeps without end towards the sign of wc.
            if (wc <= 0 and hi <= bmin) or (wc >= 0 and lo >= bmax):
                return True
            continue
        if hi + max(ZERO, wc * t_end) <= bmin or lo + min(ZERO, wc * t_end) >= bmax:
            return True
    return False


def swept_box(P, shift, w, t_end):
    """The bounding box of P shifted by shift and swept by t w, t in [0, t_end] (None:
    infinity, then an unbounded side is None): (xlo, xhi, ylo, yhi)."""
    out = []
    for lo, hi, s, wc in ((P.xmin, P.xmax, shift[0], w[0]), (P.ymin, P.ymax, shift[1], w[1])):
        lo, hi = lo + s, hi + s
        if t_end is None:
            lo = None if wc < 0 else lo
            hi = None if wc > 0 else hi
        else:
            lo, hi = lo + min(ZERO, wc * t_end), hi + max(ZERO, wc * t_end)
        out += [lo, hi]
    return out


def pair_collision(A, dA, B, dB, w, tol, t_end, clearance=ZERO):
    """The first collision of A moving by t w (t in [0, t_end], None: infinity) relative to B,
    both at their offsets: (time, piece of A, piece of B) or None; with a clearance c > 0 (and
    tol 0), of A with B grown by [-c, c]^2. The bounding box filters only skip pairs whose
    boxes (B's and its pieces' widened by c) stay interior-disjoint, which cannot overlap
    deeper than any tolerance."""
    if boxes_apart(A, dA, B, dB, w, t_end, clearance):
        return None
    d = (dA[0] - dB[0], dA[1] - dB[1])
    swept = [swept_box(T, d, w, t_end) for T in A.pieces]
    c = clearance
    best = None
    for j, U in enumerate(B.pieces):
        uxmin, uxmax, uymin, uymax = U.xmin - c, U.xmax + c, U.ymin - c, U.ymax + c
        for i, (xlo, xhi, ylo, yhi) in enumerate(swept):
            if (xhi is not None and xhi <= uxmin) or (xlo is not None and xlo >= uxmax) or \
                    (yhi is not None and yhi <= uymin) or (ylo is not None and ylo >= uymax):
                continue
            t = hit_time(overlap_times(A.pieces[i], U, d, w, tol, clearance), t_end)
            if t is not None and (best is None or t < best[0]):
                best = (t, i, j)
    return best


def piece_text(part, i):
    return f"trapezoid {i} of {json.dumps(part.name)} " + \
        "[" + ", ".join(fmt_vec(p) for p in part.pieces[i].verts) + "]"


# ---- the result document --------------------------------------------------------------------


def vec(value, where):
    if not isinstance(value, list) or len(value) != 2:
        raise PlanError(f"{where}: not a 2D vector")
    return (q(value[0], where), q(value[1], where))


def check_plan(assembly_doc, result_doc, tolerance=None, extra_fixed=(), clearances=None):
    """The first thing wrong with the plan of result_doc for assembly_doc, or None when the
    plan is valid. tolerance overrides the file's (like tsep check --tolerance); clearances
    {(name_a, name_b): c} (either order) adds to and overrides the clearances of the file's
    "pairs" (c = 0: none)."""
    try:
        _check(assembly_doc, result_doc, tolerance, tuple(extra_fixed), clearances)
    except PlanError as e:
        return str(e)
    return None


def initial_overlaps(assembly_doc, tolerance=None, clearances=None):
    """The first overlapping pair (or pair closer than its clearance) of the initial placement
    as a message, or None."""
    try:
        parts, tol, clear = _setup(assembly_doc, tolerance, (), clearances)
        _check_initial(parts, tol, clear)
    except PlanError as e:
        return str(e)
    return None


def _setup(assembly_doc, tolerance, extra_fixed, clearances):
    parts, tol, clear = _read_cached(assembly_doc, extra_fixed)
    if tolerance is not None:
        tol = Fraction(tolerance)
        if tol < 0:
            raise PlanError("tolerance < 0")
    return parts, tol, merge_clearances(parts, clear, clearances)


def pair_rule(tol, clear, i, j):
    """(tolerance, clearance) of the pair of parts i < j: a pair with a clearance has
    tolerance 0."""
    c = clear.get((i, j), ZERO)
    return (ZERO, c) if c else (tol, ZERO)


def overlap_words(c):
    """How a collision is named: "overlap", or "come closer than their clearance c"."""
    return f"come closer than their clearance {fmt(c)}" if c else "overlap"


def _check_initial(parts, tol, clear):
    n = len(parts)
    zero = (ZERO, ZERO)
    for i in range(n):
        for j in range(i + 1, n):
            tij, c = pair_rule(tol, clear, i, j)
            hit = pair_collision(parts[i], zero, parts[j], zero, zero, tij, Fraction(1), c)
            if hit is not None:
                what = f"are closer than their clearance {fmt(c)}" if c else "overlap"
                raise PlanError(
                    f"initial placement: {json.dumps(parts[i].name)} and "
                    f"{json.dumps(parts[j].name)} {what} ({piece_text(parts[i], hit[1])} and "
                    f"{piece_text(parts[j], hit[2])})")


def _check(assembly_doc, res, tolerance, extra_fixed, clearances=None):
    parts, tol, clear = _setup(assembly_doc, tolerance, extra_fixed, clearances)
    names = [p.name for p in parts]
    by_name = {p.name: k for k, p in enumerate(parts)}
    if not isinstance(res, dict) or res.get("schema") != "tsep-result":
        raise PlanError("not a tsep-result document")
    if res.get("verdict") != "separable":
        raise PlanError(f"verdict is {res.get('verdict')!r}: there is no plan to check")
    if res.get("parts") != names:
        raise PlanError(f"\"parts\" {res.get('parts')!r} are not the assembly's names in file "
                        f"order {names!r}")
    plan = res.get("plan")
    if not isinstance(plan, dict) or not isinstance(plan.get("steps"), list):
        raise PlanError("a separable result without plan.steps")

    # Groups: a partition of the parts.
    groups = res.get("groups")
    if not isinstance(groups, list):
        raise PlanError("\"groups\" is not a list")
    group_of = {}
    for g, group in enumerate(groups):
        if not isinstance(group, list) or not group:
            raise PlanError(f"group {g} is empty or not a list")
        for name in group:
            if name not in by_name:
                raise PlanError(f"group {g} names {json.dumps(name)}, which is not a part")
            if name in group_of:
                raise PlanError(f"part {json.dumps(name)} is in groups {group_of[name]} and {g}")
            group_of[name] = g
    for name in names:
        if name not in group_of:
            raise PlanError(f"part {json.dumps(name)} is in no group")

    # Steps.
    steps = []
    for s, step in enumerate(plan["steps"]):
        moves = step.get("moves") if isinstance(step, dict) else None
        if not isinstance(moves, list):
            raise PlanError(f"step {s}: no \"moves\" list")
        trans = [(ZERO, ZERO)] * len(parts)
        seen = set()
        for m in moves:
            name = m.get("part") if isinstance(m, dict) else None
            if name not in by_name:
                raise PlanError(f"step {s}: move of {json.dumps(name)}, which is not a part")
            if name in seen:
                raise PlanError(f"step {s}: part {json.dumps(name)} is moved twice")
            seen.add(name)
            v = vec(m.get("translation"), f"step {s}, translation of {json.dumps(name)}")
            k = by_name[name]
            if parts[k].fixed and v != (ZERO, ZERO):
                raise PlanError(f"step {s}: fixed part {json.dumps(name)} moves by {fmt_vec(v)}")
            trans[k] = v
        steps.append(trans)

    n = len(parts)
    pos = [(ZERO, ZERO)] * n
    zero = (ZERO, ZERO)
    # The initial placement, then every step. A pair that does not move relative to each
    # other in a step keeps a placement already checked.
    _check_initial(parts, tol, clear)
    for s, trans in enumerate(steps):
        for i in range(n):
            for j in range(i + 1, n):
                w = (trans[i][0] - trans[j][0], trans[i][1] - trans[j][1])
                if w == zero:
                    continue
                tij, c = pair_rule(tol, clear, i, j)
                hit = pair_collision(parts[i], pos[i], parts[j], pos[j], w, tij, Fraction(1), c)
                if hit is not None:
                    t, a, b = hit
                    raise PlanError(
                        f"step {s}: {json.dumps(parts[i].name)} and {json.dumps(parts[j].name)} "
                        f"{overlap_words(c)} at t = {fmt(t)} of the step (relative translation "
                        f"{fmt_vec(w)}; {piece_text(parts[i], a)} at offset "
                        f"{fmt_vec(pos[i])}, {piece_text(parts[j], b)} at offset "
                        f"{fmt_vec(pos[j])})")
        pos = [(p[0] + v[0], p[1] + v[1]) for p, v in zip(pos, trans)]

    # After the last step: different groups are apart along the last step's motion.
    if len(groups) > 1:
        if not steps:
            raise PlanError(f"{len(groups)} groups but no step: nothing moves them apart")
        last = steps[-1]
        for i in range(n):
            for j in range(i + 1, n):
                if group_of[names[i]] == group_of[names[j]]:
                    continue
                w = (last[i][0] - last[j][0], last[i][1] - last[j][1])
                if w == zero:
                    raise PlanError(
                        f"after the last step: {json.dumps(names[i])} and {json.dumps(names[j])} "
                        f"are in different groups but do not move relative to each other in "
                        f"the last step")
                tij, c = pair_rule(tol, clear, i, j)
                hit = pair_collision(parts[i], pos[i], parts[j], pos[j], w, tij, None, c)
                if hit is not None:
                    t, a, b = hit
                    raise PlanError(
                        f"after the last step: continuing its motion, {json.dumps(names[i])} and "
                        f"{json.dumps(names[j])} (different groups) {overlap_words(c)} at "
                        f"t = {fmt(t)} "
                        f"beyond the end of step {len(steps) - 1} (relative translation per "
                        f"step {fmt_vec(w)}; {piece_text(parts[i], a)}, "
                        f"{piece_text(parts[j], b)})")

    check_velocities(res, parts, steps)


def check_velocities(res, parts, steps):
    """One-step plans with velocities: translation = s * velocity for one s > 0; hands."""
    vels = res.get("velocities")
    if vels is None:
        return
    if not isinstance(vels, dict):
        raise PlanError("\"velocities\" is not an object")
    if len(steps) != 1:
        raise PlanError(f"velocities with a plan of {len(steps)} steps (expected one)")
    names = [p.name for p in parts]
    for name in vels:
        if name not in names:
            raise PlanError(f"velocity of {json.dumps(name)}, which is not a part")
    scale = None
    distinct = set()
    for k, name in enumerate(names):
        v = vec(vels[name], f"velocity of {json.dumps(name)}") if name in vels else (ZERO, ZERO)
        t = steps[0][k]
        if v != (ZERO, ZERO):
            distinct.add(v)
        for c in range(2):
            if v[c] == 0:
                if t[c] != 0:
                    raise PlanError(f"{json.dumps(name)}: translation {fmt_vec(t)} is not a "
                                    f"multiple of its velocity {fmt_vec(v)}")
                continue
            r = t[c] / v[c]
            if r <= 0:
                raise PlanError(f"{json.dumps(name)}: translation {fmt_vec(t)} is not a "
                                f"positive multiple of its velocity {fmt_vec(v)}")
            if scale is None:
                scale = r
            elif r != scale:
                raise PlanError(f"{json.dumps(name)}: translation {fmt_vec(t)} is velocity "
                                f"{fmt_vec(v)} times {fmt(r)}, other parts use {fmt(scale)}")
    hands = res.get("hands")
    if hands is not None and hands != len(distinct):
        raise PlanError(f"\"hands\" is {hands!r} but there are {len(distinct)} distinct non-zero "
                        f"velocities")


def check_files(assembly_path, result_path, tolerance=None, extra_fixed=(), clearances=None):
    """check_plan() on two files; unreadable files are errors too."""
    try:
        with open(assembly_path, encoding="utf-8") as f:
            assembly = json.load(f)
        with open(result_path, encoding="utf-8") as f:
            result = json.load(f)
    except (OSError, ValueError) as e:
        return f"cannot read input: {e}"
    return check_plan(assembly, result, tolerance, extra_fixed, clearances)


def parse_clearance(text):
    """--clearance A:B=C: ((A, B), C) with C read as a double and taken exactly."""
    names, eq, value = text.rpartition("=")
    a, colon, b = names.partition(":")
    if not eq or not colon or not a or not b or ":" in b:
        raise argparse.ArgumentTypeError(f"expected A:B=C (two part names and a number), got "
                                         f"{text!r}")
    try:
        c = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {value!r}") from None
    if not math.isfinite(c) or c < 0:
        raise argparse.ArgumentTypeError(f"a clearance must be a finite number >= 0, got "
                                         f"{value!r}")
    return (a, b), Fraction(c)


def main(argv):
    ap = argparse.ArgumentParser(description="Check a tsep plan exactly (2D).")
    ap.add_argument("assembly")
    ap.add_argument("result")
    ap.add_argument("--tolerance", type=lambda s: Fraction(float(s)), default=None,
                    help="override the file's tolerance (as tsep check --tolerance)")
    ap.add_argument("--fixed", action="append", default=[],
                    help="hold this part still as well (as tsep check --fixed)")
    ap.add_argument("--clearance", action="append", default=[], type=parse_clearance,
                    metavar="A:B=C",
                    help="parts A and B must keep clearance C (B grown by [-C, C]^2 may not "
                         "overlap A); adds to and overrides the file's pair rules")
    args = ap.parse_args(argv)
    error = check_files(args.assembly, args.result, args.tolerance, args.fixed, args.clearance)
    if error is None:
        print("ok")
        return 0
    print(error)
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
