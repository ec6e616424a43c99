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

from rectilinear import document, dumps, geom, rect_region  # noqa: F401 (shared helper)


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
