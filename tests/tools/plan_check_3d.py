#!/usr/bin/env python3
"""Independent exact checker of the plans that `tsep check --json` outputs for 3D assemblies.

  plan_check_3d.py ASSEMBLY.json RESULT.json [--tolerance T] [--fixed PART]...
                   [--clearance A:B=C]...

prints "ok" and exits 0 when the plan of RESULT (a tsep-result document, CONTRACT.md section 4)
is valid for ASSEMBLY (a 3D tsep-assembly document, docs/assembly-format.md); otherwise prints
what is wrong (which pair, which step, at which time) and exits 1. A part that this checker
cannot represent exactly (a non-convex "mesh", see below) gives "unsupported: ..." and exit 2.
Import it and call check_plan() or check_files() for the error string (None when valid; an
unsupported input gives a string that starts with "unsupported:"), initial_overlaps() for the
initial placement alone. The 3D twin of plan_check_2d.py, with the same checks and messages.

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
As plan_check_2d.py, the "disassembly" tree is not checked (only the top-level plan).

Parts as convex pieces (on purpose unlike tsep's own method, which builds Minkowski-difference
hulls):
- "boxes": each box is a piece (8 vertices; face normals and edge directions: the 3 axes);
- "convex_pieces": each hull is a piece; its facets are found by brute force in exact
  arithmetic: for every triple of non-collinear points the plane through them is a facet plane
  iff all points lie (weakly) on one side of it; its edges are the lines where two facet planes
  of different normals share at least two points (two distinct faces of a polytope meet in a
  face; with two points it is an edge), with direction n_f x n_g. O(V^4) per piece: meant for
  pieces of a few dozen vertices;
- "mesh": only convex meshes are supported. The mesh must be closed (every undirected edge in
  exactly two triangles, used once in each direction) and every vertex must lie on or behind
  the plane of every triangle (outward normal (b - a) x (c - a)). Then every triangle lies in a
  supporting plane of the hull of the vertices, the closed surface covers the hull's boundary,
  and the solid is that hull: one piece, with the triangles' normals as face normals and the
  triangles' edge directions as edge directions (a superset of the hull's: see below, extra
  axes never hurt). Otherwise the answer is "unsupported: non-convex mesh" (or not closed /
  inward oriented), exit 2: a non-convex mesh would need a convex decomposition, which this
  checker does not do.

Two parts' interiors overlap iff the interiors of some piece of one and some piece of the other
overlap: the pieces are closed and full-dimensional, so an open set in both unions contains
(Baire: finitely many closed sets, one of them has interior in any open set they cover) an
open set inside one piece of each.

Separating axis theorem, exact for the interiors of convex polytopes T and U: the open convex
sets int T and int U are disjoint iff some plane weakly separates them (separation theorem;
conversely the interiors of two bodies on the two closed sides of a plane lie in the two open
sides). That is: 0 is not in the interior of the polytope M = T - U (Minkowski difference), iff
some facet of M has the origin on or beyond its plane, iff its normal n has max_T(n.x) <=
min_U(n.x). The facets of the Minkowski sum of two 3D polytopes are F + G where F, G are the
faces of T and -U that maximise n; F + G is 2-dimensional, so either F or G is a facet (n is a
face normal of T or U) or both are non-parallel edges (n is the cross product of an edge
direction of T and one of U). So these candidate axes suffice, and any non-zero n is a valid
test the other way round (the projections of overlapping interiors overlap openly), so a
superset of axes changes nothing. For T moving by d + t w relative to U, the open interval of
times at which the interiors overlap is
  intersection over n of { t : min_U(n.x) - max_T(n.x) < n.d + t (n.w) < max_U(n.x) - min_T(n.x) }
(an axis with n.w = 0 contributes all t or none). A step collides iff that interval meets
[0, 1]; the final ray iff it meets [0, infinity).

Tolerance e > 0 (the file's "tolerance", or --tolerance), as plan_check_2d.py: each axis bound
is moved inwards by e * |n|_up, where |n|_up >= |n| is a rational upper bound of the Euclidean
norm, so a pair of pieces counts as overlapping only when its penetration depth exceeds e on
every axis. This is a conservative relaxation: a motion along which the parts never overlap by
a penetration depth of more than e is never rejected, but an overlap deeper than e spread over
several pieces, none of which overlaps by more than e, is accepted. With e = 0 the check is
exact.

Clearance c > 0 for a pair (A, B) (a rule {"parts": [A, B], "clearance": c} of the file's
"pairs", a later rule for the same pair replacing an earlier one as in tsep, or --clearance
A:B=C, which adds to and overrides the file's): B grown by the cube C = [-c, c]^3 (Minkowski sum
B + C) may not overlap the interior of A, at the initial placement, during every step and along
the final ray; touching the grown part is allowed, as touching is for other pairs. So the two
parts never come closer than c along all three axes at once (L-infinity distance >= c). Such a
pair has tolerance 0 (the file's tolerance and --tolerance do not apply to it). Exact: B + C is
the union of the grown pieces U + C, so A and B + C overlap iff some piece T of A and some
U + C do; and since C = -C, (T + d + t w) - (U + C) = (T - U) + C + d + t w, the Minkowski sum
of the three polytopes T, -U and C. Its facets are sums of faces of the three that maximise
their normal n, one of them 2-dimensional (n a face normal of T, of U, or of C: a coordinate
axis) or two of them non-parallel edges (n the cross product of an edge direction of T and one
of U, of T and a coordinate axis, or of U and a coordinate axis; two edges of C give an axis
again). These are the candidate axes of a pair with a clearance, and along an axis n the
support of U + C is that of U widened by c |n|_1 = c (|n.x| + |n.y| + |n.z|) on both sides:
  min_U(n.x) - max_T(n.x) - c |n|_1 < n.d + t (n.w) < max_U(n.x) - min_T(n.x) + c |n|_1.
The bounding box filters widen U's and B's boxes by c, the exact boxes of U + C and B + C.

Part of tsep; GPL-3.0-or-later.
"""

import argparse
import json
import math
import sys
from fractions import Fraction

ZERO = Fraction(0)
ZERO3 = (ZERO, ZERO, ZERO)


class PlanError(Exception):
    pass


class Unsupported(PlanError):
    """An input this checker cannot represent exactly (message starts with "unsupported:")."""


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


# ---- vectors --------------------------------------------------------------------------------


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def canonical(n):
    """n scaled so that its first non-zero coordinate is 1 (parallel and opposite normals give
    one axis; the tolerance term scales with the axis, so the choice is free); None for 0."""
    for c in n:
        if c != 0:
            return (n[0] / c, n[1] / c, n[2] / c)
    return None


def norm_up(n):
    """A rational upper bound of the Euclidean norm of n, within 2**-40 relatively."""
    sq = n[0] * n[0] + n[1] * n[1] + n[2] * n[2]
    scale = 1 << 40
    num, den = sq.numerator, sq.denominator
    target = num * den * scale * scale
    root = math.isqrt(target)
    if root * root < target:
        root += 1
    return Fraction(root, den * scale)


# ---- pieces ---------------------------------------------------------------------------------

UNIT = ((Fraction(1), ZERO, ZERO), (ZERO, Fraction(1), ZERO), (ZERO, ZERO, Fraction(1)))


class Piece:
    """A closed convex polytope: vertices, canonical face normals, canonical edge directions
    (supersets allowed), bounding box and a cache of projections."""
    __slots__ = ("verts", "faces", "edges", "lo", "hi", "proj", "axes", "label")

    def __init__(self, verts, faces, edges, label):
        self.verts = verts
        self.faces = faces
        self.edges = edges
        self.label = label
        self.lo = tuple(min(p[c] for p in verts) for c in range(3))
        self.hi = tuple(max(p[c] for p in verts) for c in range(3))
        self.proj = {}
        self.axes = {}  # other piece (or (it, True): grown) -> the pair's pair_axes()

    def project(self, n):
        got = self.proj.get(n)
        if got is None:
            vals = [dot(n, p) for p in self.verts]
            got = (min(vals), max(vals))
            self.proj[n] = got
        return got


def box_piece(b, label):
    x0, y0, z0, x1, y1, z1 = b
    verts = [(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)]
    return Piece(verts, list(UNIT), list(UNIT), label)


def hull_piece(points, label):
    """The piece of the convex hull of points (brute-force exact facets, see the docstring)."""
    pts = []
    for p in points:
        if p not in pts:
            pts.append(p)
    n = len(pts)
    facets = {}  # (canonical normal, offset) -> set of indices on the plane
    for i in range(n):
        for j in range(i + 1, n):
            u = sub(pts[j], pts[i])
            for k in range(j + 1, n):
                nrm = cross(u, sub(pts[k], pts[i]))
                c = canonical(nrm)
                if c is None:
                    continue
                off = dot(c, pts[i])
                if (c, off) in facets:
                    continue
                pos = neg = False
                on = set()
                for m, p in enumerate(pts):
                    s = dot(c, p) - off
                    if s > 0:
                        pos = True
                    elif s < 0:
                        neg = True
                    else:
                        on.add(m)
                    if pos and neg:
                        break
                if pos and neg:
                    continue
                if not pos and not neg:
                    raise PlanError(f"{label}: the piece is flat (its vertices are coplanar)")
                facets[(c, off)] = on
    if not facets:
        raise PlanError(f"{label}: the piece is flat or degenerate (fewer than 4 points off a "
                        f"plane)")
    keys = list(facets)
    faces = []
    for c, _ in keys:
        if c not in faces:
            faces.append(c)
    edges = []
    for a in range(len(keys)):
        for b in range(a + 1, len(keys)):
            if keys[a][0] == keys[b][0]:
                continue
            if len(facets[keys[a]] & facets[keys[b]]) >= 2:
                e = canonical(cross(keys[a][0], keys[b][0]))
                if e not in edges:
                    edges.append(e)
    return Piece(pts, faces, edges, label)


def mesh_piece(verts, tris, label):
    """The piece of a closed, outward oriented, convex triangle mesh; Unsupported otherwise."""
    directed = {}
    for t, (a, b, c) in enumerate(tris):
        if len({a, b, c}) != 3:
            raise Unsupported(f"unsupported: {label}: triangle {t} repeats a vertex")
        for e in ((a, b), (b, c), (c, a)):
            directed[e] = directed.get(e, 0) + 1
    for (a, b), count in directed.items():
        if count != 1 or directed.get((b, a), 0) != 1:
            raise Unsupported(f"unsupported: {label}: the mesh is not closed and consistently "
                              f"oriented (edge {a}-{b})")
    used = sorted({i for t in tris for i in t})
    pts = [verts[i] for i in used]
    faces, edges = [], []
    for t, (a, b, c) in enumerate(tris):
        pa, pb, pc = verts[a], verts[b], verts[c]
        nrm = cross(sub(pb, pa), sub(pc, pa))
        if nrm == ZERO3:
            continue  # a degenerate triangle bounds nothing
        off = dot(nrm, pa)
        for m in used:
            if dot(nrm, verts[m]) > off:
                raise Unsupported(
                    f"unsupported: non-convex mesh: {label}: vertex {m} lies in front of "
                    f"triangle {t} (or the mesh is oriented inwards); only convex meshes are "
                    f"checked")
        f = canonical(nrm)
        if f not in faces:
            faces.append(f)
        for e in (sub(pb, pa), sub(pc, pb), sub(pa, pc)):
            e = canonical(e)
            if e is not None and e not in edges:
                edges.append(e)
    if len(faces) < 4:
        raise PlanError(f"{label}: the mesh is flat or degenerate")
    return Piece(pts, faces, edges, label)


def vertex3(p, where):
    if not isinstance(p, list) or len(p) != 3:
        raise PlanError(f"{where}: not [x, y, z]")
    return tuple(q(c, where) for c in p)


def part_pieces(part, where):
    keys = [k for k in ("mesh", "boxes", "convex_pieces") if k in part]
    if len(keys) != 1:
        raise PlanError(f"{where}: expected exactly one of mesh, boxes, convex_pieces")
    key = keys[0]
    pieces = []
    if key == "boxes":
        if not isinstance(part["boxes"], list) or not part["boxes"]:
            raise PlanError(f"{where}: \"boxes\" is not a non-empty list")
        for b, box in enumerate(part["boxes"]):
            if not isinstance(box, list) or len(box) != 6:
                raise PlanError(f"{where}: box {b} is not [xmin, ymin, zmin, xmax, ymax, zmax]")
            v = [q(c, f"{where} box {b}") for c in box]
            if not (v[0] < v[3] and v[1] < v[4] and v[2] < v[5]):
                raise PlanError(f"{where}: box {b} is empty")
            pieces.append(box_piece(v, f"box {b} of {where}"))
    elif key == "convex_pieces":
        if not isinstance(part["convex_pieces"], list) or not part["convex_pieces"]:
            raise PlanError(f"{where}: \"convex_pieces\" is not a non-empty list")
        for k, piece in enumerate(part["convex_pieces"]):
            vs = piece.get("vertices") if isinstance(piece, dict) else None
            if not isinstance(vs, list) or len(vs) < 4:
                raise PlanError(f"{where}: convex piece {k} needs at least 4 vertices")
            pts = [vertex3(p, f"{where} convex piece {k} vertex {m}") for m, p in enumerate(vs)]
            pieces.append(hull_piece(pts, f"convex piece {k} of {where}"))
    else:
        mesh = part["mesh"]
        if not isinstance(mesh, dict) or not isinstance(mesh.get("vertices"), list) or \
                not isinstance(mesh.get("triangles"), list):
            raise PlanError(f"{where}: \"mesh\" needs \"vertices\" and \"triangles\"")
        verts = [vertex3(p, f"{where} mesh vertex {m}") for m, p in enumerate(mesh["vertices"])]
        tris = []
        for t, tri in enumerate(mesh["triangles"]):
            if not isinstance(tri, list) or len(tri) != 3 or \
                    not all(isinstance(i, int) and not isinstance(i, bool) and
                            0 <= i < len(verts) for i in tri):
                raise PlanError(f"{where}: triangle {t} is not three vertex indices")
            tris.append(tuple(tri))
        if len(verts) < 4 or len(tris) < 4:
            raise PlanError(f"{where}: a mesh needs at least 4 vertices and 4 triangles")
        pieces.append(mesh_piece(verts, tris, f"the mesh of {where}"))
    return pieces


class Part:
    def __init__(self, name, fixed, pieces):
        self.name = name
        self.fixed = fixed
        self.pieces = pieces
        self.lo = tuple(min(p.lo[c] for p in pieces) for c in range(3))
        self.hi = tuple(max(p.hi[c] for p in pieces) for c in range(3))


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
    """The parts of a 3D tsep-assembly document and its tolerance."""
    if not isinstance(doc, dict) or doc.get("format") != "tsep-assembly":
        raise PlanError("not a tsep-assembly document")
    if doc.get("dimension") != 3:
        raise PlanError(f"only 3D assemblies are checked (dimension {doc.get('dimension')!r})")
    parts = []
    names = set()
    for i, p in enumerate(doc.get("parts", [])):
        name = p.get("name") if isinstance(p, dict) else None
        if not isinstance(name, str) or not name or name in names:
            raise PlanError(f"part {i}: missing or repeated name")
        names.add(name)
        parts.append(Part(name, p.get("fixed", False) is True,
                          part_pieces(p, f"part {json.dumps(name)}")))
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
    """read_assembly() for a document seen recently again (pieces are immutable once built)."""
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

def pair_axes(T, U, grown=False):
    """The candidate separating axes of pieces T and U: both pieces' face normals and the
    non-zero cross products of an edge direction of T with one of U (canonical, distinct).
    grown: of T and U grown by a cube (a pair with a clearance): also the coordinate axes (the
    cube's face normals) and the cross products of every edge direction of T and of U with
    each coordinate axis (the cube's edge directions)."""
    key = (U, True) if grown else U
    got = T.axes.get(key)
    if got is None:
        seen = set()
        got = []

        def put(n):
            if n is not None and n not in seen:
                seen.add(n)
                got.append(n)
        for n in T.faces:
            put(n)
        for n in U.faces:
            put(n)
        for e in T.edges:
            for f in U.edges:
                put(canonical(cross(e, f)))
        if grown:
            for n in UNIT:
                put(n)
            for e in list(T.edges) + list(U.edges):
                for f in UNIT:
                    put(canonical(cross(e, f)))
        T.axes[key] = got
    return got


def overlap_times(T, U, d, w, tol, clearance=ZERO):
    """The open interval (lo, hi) of t where int(T + d + t w) meets int(U), None for +-infinity,
    or False when it is empty (separating axis theorem over the candidate axes). With a
    clearance c > 0 (and tol 0), U grown by the cube [-c, c]^3 instead of U: the axes of
    pair_axes(T, U, grown=True), and U's support widens by c |n|_1 (see the docstring)."""
    lo = hi = None
    for n in pair_axes(T, U, bool(clearance)):
        tmin, tmax = T.project(n)
        umin, umax = U.project(n)
        nd = dot(n, d)
        a = umin - tmax - nd
        b = umax - tmin - nd
        if clearance:
            s = clearance * (abs(n[0]) + abs(n[1]) + abs(n[2]))
            a -= s
            b += s
        if tol:
            s = tol * norm_up(n)
            a += s
            b -= s
        if a >= b:
            return False
        nw = dot(n, w)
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


def swept_box(P, shift, w, t_end):
    """The bounding box of P shifted by shift and swept by t w, t in [0, t_end] (None:
    infinity, then an unbounded side is None): ((lo, hi) per coordinate)."""
    out = []
    for c in range(3):
        lo, hi = P.lo[c] + shift[c], P.hi[c] + shift[c]
        wc = w[c]
        if t_end is None:
            lo = None if wc < 0 else lo
            hi = None if wc > 0 else hi
        else:
            lo, hi = lo + min(ZERO, wc * t_end), hi + max(ZERO, wc * t_end)
        out.append((lo, hi))
    return out


def boxes_apart(swept, B, clearance=ZERO):
    """True when a swept bounding box (swept_box()) and B's box, widened by the clearance on
    every side (the box of B grown by [-c, c]^3), share no interior point."""
    for c in range(3):
        lo, hi = swept[c]
        if (hi is not None and hi <= B.lo[c] - clearance) or \
                (lo is not None and lo >= B.hi[c] + clearance):
            return True
    return False


def pair_collision(A, dA, B, dB, w, tol, t_end, clearance=ZERO):
    """The first collision of A moving by t w (t in [0, t_end], None: infinity) relative to B,
    both at their offsets: (time, piece index of A, piece index of B) or None; with a clearance
    c > 0 (and tol 0), of A with B grown by [-c, c]^3. The bounding box filters only skip pairs
    whose boxes (B's and its pieces' widened by c) stay interior-disjoint, which cannot overlap
    deeper than any tolerance."""
    d = sub(dA, dB)
    if boxes_apart(swept_box(A, d, w, t_end), B, clearance):
        return None
    swept = [swept_box(T, d, w, t_end) for T in A.pieces]
    best = None
    for j, U in enumerate(B.pieces):
        for i, sw in enumerate(swept):
            if boxes_apart(sw, U, clearance):
                continue
            t = hit_time(overlap_times(A.pieces[i], U, d, w, tol, clearance), t_end)
            if t is not None and (best is None or t < best[0]):
                best = (t, i, j)
    return best


def piece_text(part, i):
    p = part.pieces[i]
    return f"{p.label} [bounding box {fmt_vec(p.lo)} - {fmt_vec(p.hi)}]"


# ---- the result document --------------------------------------------------------------------


def vec(value, where):
    if not isinstance(value, list) or len(value) != 3:
        raise PlanError(f"{where}: not a 3D vector")
    return tuple(q(c, where) for c in value)


def check_plan(assembly_doc, result_doc, tolerance=None, extra_fixed=(), clearances=None):
    """The first thing wrong with the plan of result_doc for assembly_doc, or None when the
    plan is valid. tolerance overrides the file's (like tsep check --tolerance); clearances
    {(name_a, name_b): c} (either order) adds to and overrides the clearances of the file's
    "pairs" (c = 0: none). A string that starts with "unsupported:" means the assembly has a
    part this checker cannot handle."""
    try:
        _check(assembly_doc, result_doc, tolerance, tuple(extra_fixed), clearances)
    except PlanError as e:
        return str(e)
    return None


def initial_overlaps(assembly_doc, tolerance=None, clearances=None):
    """The first overlapping pair (or pair closer than its clearance) of the initial placement
    as a message, or None (also used to validate the example files)."""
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
    for i in range(n):
        for j in range(i + 1, n):
            tij, c = pair_rule(tol, clear, i, j)
            hit = pair_collision(parts[i], ZERO3, parts[j], ZERO3, ZERO3, tij, Fraction(1), c)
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
        trans = [ZERO3] * len(parts)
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
            if parts[k].fixed and v != ZERO3:
                raise PlanError(f"step {s}: fixed part {json.dumps(name)} moves by {fmt_vec(v)}")
            trans[k] = v
        steps.append(trans)

    n = len(parts)
    pos = [ZERO3] * n
    _check_initial(parts, tol, clear)
    for s, trans in enumerate(steps):
        for i in range(n):
            for j in range(i + 1, n):
                w = sub(trans[i], trans[j])
                if w == ZERO3:
                    continue  # a placement already checked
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
        pos = [add(p, v) for p, v in zip(pos, trans)]

    # After the last step: different groups are apart along the last step's motion.
    if len(groups) > 1:
        if not steps:
            raise PlanError(f"{len(groups)} groups but no step: nothing moves them apart")
        last = steps[-1]
        for i in range(n):
            for j in range(i + 1, n):
                if group_of[names[i]] == group_of[names[j]]:
                    continue
                w = sub(last[i], last[j])
                if w == ZERO3:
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
        v = vec(vels[name], f"velocity of {json.dumps(name)}") if name in vels else ZERO3
        t = steps[0][k]
        if v != ZERO3:
            distinct.add(v)
        for c in range(3):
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
    ap = argparse.ArgumentParser(description="Check a tsep plan exactly (3D).")
    ap.add_argument("assembly")
    ap.add_argument("result")
    ap.add_argument("--tolerance", type=lambda s: Fraction(float(s)), default=None,
                    help="override the file's tolerance (as tsep check --tolerance)")
    ap.add_argument("--fixed", action="append", default=[],
                    help="hold this part still as well (as tsep check --fixed)")
    ap.add_argument("--clearance", action="append", default=[], type=parse_clearance,
                    metavar="A:B=C",
                    help="parts A and B must keep clearance C (B grown by [-C, C]^3 may not "
                         "overlap A); adds to and overrides the file's pair rules")
    args = ap.parse_args(argv)
    error = check_files(args.assembly, args.result, args.tolerance, args.fixed, args.clearance)
    if error is None:
        print("ok")
        return 0
    print(error)
    return 2 if error.startswith("unsupported:") else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
