#!/usr/bin/env python3
"""Generate the boxes-in-container-slots assemblies of Fig. 3.8 and 3.13 (geometry designed for tsep).

    python3 gen_boxes_in_slots.py K [--closed | --holes] > out.json      K >= 1 boxes

A fixed container X with K slots (2 wide, 2 deep, walls 1 wide between them) in its top, and
K boxes (2 x 2) ``A``, ``B``, ... one in each slot, touching its walls and floor.

 - default (Fig. 3.8 a, open): nothing is above the slots: every box can be lifted straight out
   (separable by a single translation of one box).
 - ``--closed``: the slots open into a common closed chamber (as high as a box) above them:
   the boxes can rise into the chamber, slide along it and drop into other slots, but none
   can leave (not separable).  The reachable placements are the arrangements of the boxes in
   the slots and the chamber: a combinatorial expansion, the "boxes in interconnected but
   bounded channels" of Section 3.5.3.
 - ``--holes`` (Fig. 3.13 a): every slot is a separate closed L-shaped hole: above its slot the
   hole widens to the right by 2, so a box can rise and slide right by 2, but not leave.  Each
   box's free region is non-convex (two convex pieces), so at least 2^K convex cells cover the
   free composite configuration space although the K subproblems are unrelated (not
   separable).

As a module: ``assembly(K, variant)`` (variant "open", "closed" or "holes") returns the document
as a dict.  Python 3 standard library only; GPL-3.0-or-later, like the rest of tsep.
"""
import json
import sys

# ---- rectilinear region -> polygon rings (copied into generators) ----
def rect_region(solid, empty=()):
    """Region = union(solid rects) minus union(empty rects); rects (x0,y0,x1,y1).
    Returns a list of {"outer": ring, "holes": [rings]} (integer coordinates)."""
    xs = sorted({v for r in list(solid) + list(empty) for v in (r[0], r[2])})
    ys = sorted({v for r in list(solid) + list(empty) for v in (r[1], r[3])})
    def inside(rs, cx, cy):
        return any(r[0] <= cx < r[2] and r[1] <= cy < r[3] for r in rs)
    cell = {}
    for i in range(len(xs) - 1):
        for j in range(len(ys) - 1):
            cx, cy = xs[i], ys[j]
            cell[i, j] = inside(solid, cx, cy) and not inside(empty, cx, cy)
    on = lambda i, j: cell.get((i, j), False)
    # directed boundary edges with the solid on the left (counterclockwise outer rings)
    nxt = {}
    for (i, j), v in cell.items():
        if not v:
            continue
        if not on(i, j - 1): nxt.setdefault((i, j), []).append((i + 1, j))
        if not on(i + 1, j): nxt.setdefault((i + 1, j), []).append((i + 1, j + 1))
        if not on(i, j + 1): nxt.setdefault((i + 1, j + 1), []).append((i, j + 1))
        if not on(i - 1, j): nxt.setdefault((i, j + 1), []).append((i, j))
    for k, v in nxt.items():
        if len(v) != 1:
            raise ValueError("pinched vertex at %r" % ((xs[k[0]], ys[k[1]]),))
    rings, seen = [], set()
    for start in sorted(nxt):
        if start in seen:
            continue
        ring, p = [], start
        while p not in seen:
            seen.add(p); ring.append(p); p = nxt[p][0]
        pts = [(xs[a], ys[b]) for a, b in ring]
        # drop collinear vertices
        out = []
        n = len(pts)
        for k in range(n):
            a, b, c = pts[k - 1], pts[k], pts[(k + 1) % n]
            if (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) != 0:
                out.append([b[0], b[1]])
        rings.append(out)
    def area(r):
        return sum(r[k - 1][0] * r[k][1] - r[k][0] * r[k - 1][1] for k in range(len(r))) / 2
    def contains(r, p):
        x, y = p; c = False
        for k in range(len(r)):
            (x0, y0), (x1, y1) = r[k - 1], r[k]
            if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
                c = not c
        return c
    outers = [r for r in rings if area(r) > 0]
    holes = [r for r in rings if area(r) < 0]
    res = [{"outer": o, "holes": []} for o in outers]
    for h in holes:
        p = (h[0][0] + 0.5 * (1 if h[1][0] != h[0][0] else 0), h[0][1])
        # a point just off the hole's first vertex: use the hole's centroid of first edge
        mx = (h[0][0] + h[1][0]) / 2; my = (h[0][1] + h[1][1]) / 2
        cands = [o for o in res if contains(o["outer"], (mx + 1e-3, my + 1e-3)) or contains(o["outer"], (mx - 1e-3, my - 1e-3))]
        cands.sort(key=lambda o: abs(area(o["outer"])))
        cands[0]["holes"].append(h)
    for o in res:
        if not o["holes"]:
            del o["holes"]
    return res


def geom(solid, empty=()):
    """tsep-assembly geometry entry for a rectilinear region."""
    polys = rect_region(solid, empty)
    if len(polys) == 1:
        return {"polygon": polys[0]}
    return {"polygons": polys}


def dumps(doc):
    import json
    head = {key: value for key, value in doc.items() if key != "parts"}
    text = json.dumps(head, indent=2)[:-2] + ',\n  "parts": [\n'
    text += ",\n".join("    " + json.dumps(p, separators=(", ", ": ")) for p in doc["parts"])
    return text + "\n  ]\n}\n"


def document(comment, parts):
    return {"format": "tsep-assembly", "version": 1, "dimension": 2, "units": "mm",
            "comment": comment, "parts": parts}
# ---- end of the rectilinear helper ----


def assembly(k, variant="open"):
    k = int(k)
    if k < 1:
        raise ValueError("K must be at least 1")
    parts = []
    names = [chr(ord("A") + i) if i < 26 else "B%d" % i for i in range(k)]
    if variant == "holes":
        width = 5 * k + 1
        cavity = []
        for i in range(k):
            x = 1 + 5 * i
            cavity += [(x, 1, x + 2, 3), (x, 3, x + 4, 5)]
        parts.append(dict(name="X", fixed=True, **geom([(0, 0, width, 6)], cavity)))
        boxes = [(1 + 5 * i, 1) for i in range(k)]
        comment = ("Fig. 3.13 a of the dissertation (geometry designed for tsep; gen_boxes_in_slots.py %d --holes): "
                   "%d boxes in %d separate closed L-shaped holes of a fixed container; each box can rise by 2 and then slide "
                   "right by 2, but never leave: %d unrelated non-separable subproblems, whose product needs at least 2^%d convex cells." % (k, k, k, k, k))
    else:
        width = 3 * k + 1
        cavity = [(1 + 3 * i, 1, 3 + 3 * i, 3) for i in range(k)]
        if variant == "closed":
            cavity.append((1, 3, width - 1, 5))
            solid = [(0, 0, width, 6)]
            comment = ("Fig. 3.8 of the dissertation, closed (geometry designed for tsep; gen_boxes_in_slots.py %d --closed): "
                       "%d boxes in the %d slots of a fixed container whose slots open into a common closed chamber as high as a box; "
                       "the boxes can rise into the chamber, slide along it and change slots, but none can leave: not separable." % (k, k, k))
        else:
            solid = [(0, 0, width, 3)]
            comment = ("Fig. 3.8 a of the dissertation (geometry designed for tsep; gen_boxes_in_slots.py %d): "
                       "a fixed container X with %d slots and a box in each, the slots open at the top: every box can be lifted out." % (k, k))
        parts.append(dict(name="X", fixed=True, **geom(solid, cavity)))
        boxes = [(1 + 3 * i, 1) for i in range(k)]
    for n, (x, y) in zip(names, boxes):
        parts.append({"name": n, "boxes": [[x, y, x + 2, y + 2]]})
    return document(comment, parts)


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    flags = [a for a in argv[1:] if a.startswith("--")]
    if len(args) != 1 or any(f not in ("--closed", "--holes") for f in flags) or len(flags) > 1:
        sys.stderr.write("usage: gen_boxes_in_slots.py K [--closed | --holes]\n")
        return 64
    variant = flags[0][2:] if flags else "open"
    try:
        doc = assembly(args[0], variant)
    except ValueError as e:
        sys.stderr.write("gen_boxes_in_slots.py: %s\n" % e)
        return 64
    sys.stdout.write(dumps(doc))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
