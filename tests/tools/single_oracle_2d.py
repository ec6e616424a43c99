#!/usr/bin/env python3
"""Independent exact decision of the `single` query for 2D assemblies (tolerance 0), as an
oracle for tests: can one subset of the parts translate along one direction to infinity while
the others rest, without the interiors of two parts ever overlapping?

  single_oracle_2d.py ASSEMBLY.json      prints "separable D S" or "not_separable"

Method (no Minkowski sums of polygons, no LP): the parts are cut into convex trapezoids as in
plan_check_2d.py. For trapezoids T of part i and U of part j, the directions d along which i
(alone) runs into j form the open cone spanned by the vertices of U (-) T minus the offset: its
interior, since the open pieces are forbidden and the placement is overlap-free. So the blocking
relation "i moving along d hits j" changes only at the cones' boundary rays. At every boundary
ray and at one direction strictly between each two consecutive ones (exact angular order, no
atan2), the subsets that may move are the sets closed under blocking (i in S and i hits j
imply j in S); a proper non-empty closed set that avoids the fixed parts, or whose complement
avoids them (the complement then moves along -d), answers separable.

Part of tsep; GPL-3.0-or-later.
"""

import functools
import json
import math
import sys

import plan_check_2d as pc


def cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


def half(v):
    return 0 if v[1] > 0 or (v[1] == 0 and v[0] > 0) else 1


def angle_cmp(a, b):
    ha, hb = half(a), half(b)
    if ha != hb:
        return ha - hb
    c = cross(a, b)
    return -1 if c > 0 else (1 if c < 0 else 0)


def primitive(v):
    """v scaled to a canonical representative of its direction (integers, gcd 1)."""
    g = math.gcd(v[0], v[1])
    return (v[0] // g, v[1] // g)


def cone(T, U):
    """The open cone of directions along which T runs into U (T, U: lists of integer
    vertices): (a, b) with d inside iff cross(a, d) > 0 and cross(d, b) > 0; None when the
    placement overlaps already (the vectors surround the origin)."""
    vs = [(u[0] - t[0], u[1] - t[1]) for u in U for t in T]
    vs = [v for v in vs if v != (0, 0)]
    # One pass finds the extremes when the vectors span at most a half-turn; checked below.
    a = b = vs[0]
    for w in vs:
        if cross(a, w) < 0:
            a = w
        if cross(w, b) < 0:
            b = w
    if not all(cross(a, w) >= 0 for w in vs):
        a = next((v for v in vs if all(cross(v, w) >= 0 for w in vs)), None)
    if not all(cross(w, b) >= 0 for w in vs):
        b = next((v for v in vs if all(cross(w, v) >= 0 for w in vs)), None)
    if a is None or b is None:
        return None
    return (a, b)


def decide_single(doc):
    """(True, direction, moving part names) or (False, None, None) for a 2D tsep-assembly
    document with tolerance 0. The direction is a pair of integers."""
    parts, tol = pc.read_assembly(doc)
    if tol != 0:
        raise ValueError("the single oracle handles tolerance 0 only")
    n = len(parts)
    # Integer coordinates: every vertex times the common denominator (directions and signs
    # of cross products do not change).
    den = 1
    for p in parts:
        for piece in p.pieces:
            for x, y in piece.verts:
                den = math.lcm(den, x.denominator, y.denominator)
    polys = [[[(int(x * den), int(y * den)) for x, y in piece.verts] for piece in p.pieces]
             for p in parts]
    if n < 2:
        return False, None, None
    cones = []  # (i, j, a, b): i moving along d relative to j hits j iff d is inside (a, b)
    rays = set()
    for i in range(n):
        for j in range(i + 1, n):
            for T in polys[i]:
                for U in polys[j]:
                    c = cone(T, U)
                    if c is None:
                        raise ValueError(f"initial overlap of {parts[i].name} and {parts[j].name}")
                    a, b = primitive(c[0]), primitive(c[1])
                    na, nb = (-a[0], -a[1]), (-b[0], -b[1])
                    # j moving along d relative to i is i moving along -d relative to j.
                    cones += [(i, j, a, b), (j, i, na, nb)]
                    rays.update((a, b, na, nb))
    order = sorted(rays, key=functools.cmp_to_key(angle_cmp))
    index = {r: k for k, r in enumerate(order)}
    rn = len(order)
    # Candidate directions: position 2k is ray k, position 2k+1 lies strictly between rays k
    # and k+1 (their sum; the rays come in opposite pairs, so no gap exceeds a half-turn).
    candidates = []
    for k, d1 in enumerate(order):
        d2 = order[(k + 1) % rn]
        c = cross(d1, d2)
        if c > 0:
            mid = (d1[0] + d2[0], d1[1] + d2[1])
        elif c == 0:  # opposite rays: the quarter-turn after d1
            mid = (-d1[1], d1[0])
        else:
            mid = (-(d1[0] + d2[0]), -(d1[1] + d2[1]))
        candidates += [d1, mid]
    m = 2 * rn
    # An open cone (a, b) covers the positions strictly between a and b counterclockwise: a
    # cyclic range, marked in a difference array per ordered pair.
    diff = {}
    for i, j, a, b in cones:
        arr = diff.setdefault((i, j), [0] * (m + 1))
        s, e = 2 * index[a] + 1, (2 * index[b] - 1) % m
        if s <= e:
            arr[s] += 1
            arr[e + 1] -= 1
        else:
            arr[s] += 1
            arr[m] -= 1
            arr[0] += 1
            arr[e + 1] -= 1
    blocked = {}
    for key, arr in diff.items():
        run, row = 0, bytearray(m)
        for k in range(m):
            run += arr[k]
            row[k] = run > 0
        blocked[key] = row

    fixed = {k for k, p in enumerate(parts) if p.fixed}
    everything = set(range(n))
    pairs = [(i, j, blocked[(i, j)]) for i in range(n) for j in range(n) if i != j]
    for pos, d in enumerate(candidates):
        succ = [[] for _ in range(n)]
        for i, j, row in pairs:
            if row[pos]:
                succ[i].append(j)
        reach = []
        for i in range(n):
            seen, todo = {i}, [i]
            while todo:
                for j in succ[todo.pop()]:
                    if j not in seen:
                        seen.add(j)
                        todo.append(j)
            reach.append(seen)
        if not fixed:
            # Any proper closed set moves; the rest (with the first part) rests.
            for r in reach:
                if r != everything:
                    return True, d, [parts[k].name for k in sorted(r)]
            continue
        free = set().union(*[r for r in reach if not (r & fixed)])
        if free and free != everything:
            return True, d, [parts[k].name for k in sorted(free)]
        held = set().union(*[reach[f] for f in fixed])
        if held != everything:
            return True, (-d[0], -d[1]), [parts[k].name for k in sorted(everything - held)]
    return False, None, None


def main(argv):
    if len(argv) != 1:
        print(__doc__.split("\n\n")[1])
        return 2
    with open(argv[0], encoding="utf-8") as f:
        doc = json.load(f)
    ok, d, moving = decide_single(doc)
    if ok:
        print(f"separable ({d[0]}, {d[1]}) {moving}")
        return 0
    print("not_separable")
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
