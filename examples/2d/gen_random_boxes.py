#!/usr/bin/env python3
"""Generate random overlap-free placements of small convex parts, as in Sections 6.3.3 and 6.3.4
of the dissertation (geometry designed for tsep).

    python3 gen_random_boxes.py K SEED [--shape box|triangle|octagon] [--region R] > out.json

K parts of one shape, placed at random integer positions in the square [0, R] x [0, R]
(default R = 4 * ceil(sqrt(K)) + 4), rejecting placements that overlap an earlier part
(touching is allowed).  Shapes: ``box`` a 2 x 2 square (the unit boxes, scaled by 2, of
rows C6-C8 of Table 6.3), ``triangle`` a right triangle with legs 3, ``octagon`` a simple
octagon of width 4 (6.3.4).  No part is fixed (tsep holds the first one still) and there is
no container, so every placement is separable (a part on the outside can always leave); the
files exist for the cluttered composite configuration spaces they produce.  The same K and
SEED always give the same file (Python's ``random.Random(SEED)``).

As a module: ``assembly(K, seed, shape, region)`` returns the document as a dict.  Python 3
standard library only; GPL-3.0-or-later, like the rest of tsep.
"""
import json
import math
import random
import sys

SHAPES = {
    "box": [(0, 0), (2, 0), (2, 2), (0, 2)],
    "triangle": [(0, 0), (3, 0), (0, 3)],
    "octagon": [(1, 0), (3, 0), (4, 1), (4, 3), (3, 4), (1, 4), (0, 3), (0, 1)],
}


def _axes(poly):
    n = len(poly)
    for i in range(n):
        (x0, y0), (x1, y1) = poly[i], poly[(i + 1) % n]
        yield (y1 - y0, x0 - x1)


def _overlap(p, q):
    """Interiors of two convex polygons intersect (separating-axis test, exact integers)."""
    for ax in list(_axes(p)) + list(_axes(q)):
        a = [ax[0] * x + ax[1] * y for x, y in p]
        b = [ax[0] * x + ax[1] * y for x, y in q]
        if max(a) <= min(b) or max(b) <= min(a):
            return False
    return True


def assembly(k, seed, shape="box", region=None):
    k, seed = int(k), int(seed)
    if k < 2:
        raise ValueError("K must be at least 2")
    if shape not in SHAPES:
        raise ValueError("unknown shape %r" % shape)
    base = SHAPES[shape]
    size = max(max(x for x, _ in base), max(y for _, y in base))
    r = int(region) if region else 4 * math.ceil(math.sqrt(k)) + 4
    rng = random.Random(seed)
    placed = []
    tries = 0
    while len(placed) < k:
        tries += 1
        if tries > 100000:
            raise ValueError("cannot place %d parts in a region of size %d" % (k, r))
        dx, dy = rng.randint(0, r - size), rng.randint(0, r - size)
        poly = [(x + dx, y + dy) for x, y in base]
        if any(_overlap(poly, q) for q in placed):
            continue
        placed.append(poly)
    parts = []
    for i, poly in enumerate(placed):
        name = "P%d" % (i + 1)
        if shape == "box":
            (x0, y0), (x1, y1) = poly[0], poly[2]
            parts.append({"name": name, "boxes": [[x0, y0, x1, y1]]})
        else:
            parts.append({"name": name, "polygon": {"outer": [list(v) for v in poly]}})
    return {
        "format": "tsep-assembly", "version": 1, "dimension": 2, "units": "mm",
        "comment": "Random overlap-free placement of %d %ses in [0,%d]^2, seed %d (as in Sections 6.3.3/6.3.4 of the "
                   "dissertation; geometry designed for tsep; gen_random_boxes.py %d %d --shape %s). No container: separable."
                   % (k, shape, r, seed, k, seed, shape),
        "parts": parts,
    }


def dumps(doc):
    head = {key: value for key, value in doc.items() if key != "parts"}
    text = json.dumps(head, indent=2)[:-2] + ',\n  "parts": [\n'
    text += ",\n".join("    " + json.dumps(p, separators=(", ", ": ")) for p in doc["parts"])
    return text + "\n  ]\n}\n"


def main(argv):
    args, shape, region = [], "box", None
    it = iter(argv[1:])
    try:
        for a in it:
            if a == "--shape":
                shape = next(it)
            elif a == "--region":
                region = next(it)
            else:
                args.append(a)
        if len(args) != 2:
            raise StopIteration
        doc = assembly(args[0], args[1], shape, region)
    except (StopIteration, ValueError) as e:
        sys.stderr.write("usage: gen_random_boxes.py K SEED [--shape box|triangle|octagon] [--region R]\n")
        if str(e):
            sys.stderr.write("gen_random_boxes.py: %s\n" % e)
        return 64
    sys.stdout.write(dumps(doc))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
