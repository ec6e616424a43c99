#!/usr/bin/env python3
"""Generate the extensible assembly of Fig. 6.2 (geometry designed for tsep).

    python3 gen_fig6_2.py K > out.json        K >= 2 moving parts

As a module: ``assembly(K)`` returns the tsep-assembly document as a dict.
Python 3 standard library only; GPL-3.0-or-later, like the rest of tsep.

The assembly has K + 1 parts: a fixed floor ``F`` and K nested parts ``P1`` (innermost) to
``PK`` (outermost).  ``P1`` is a bar; every other ``Pj`` is an upside-down U whose legs touch
the sides of ``P(j-1)`` and whose top bar lies on it.  The right leg of every part ends in a
foot that sits in a slanted pocket of the floor: the pocket of ``Pj`` leans along ``(-1, j)``
(depth j), so the floor lets ``Pj`` move only in that direction, and the pockets of the outer
parts are steeper.  The left legs stop one unit above the floor.

No pair of parts is separated by a line: every part lies inside the convex hull of each part
that covers it, and every foot inside the hull of the floor.  So every pair's set of separating
directions is convex (no disjunction) and one convex cell is tested (Table 2.1).  The nesting
only lets a part lift straight up off the part it covers, so all parts keep the same horizontal
speed; with the slopes of the pockets that leaves a single motion up to its speed: ``Pj`` moves
with the velocity ``(-1, j)`` times a common factor.  All K parts move, each with its own
velocity: the separation needs K hands, and no motion with fewer exists.
"""
import json
import sys

LEG = 4      # width of a leg (and of the bar P1)
BAR = 2      # thickness of a top bar
GAP = 1      # clearance between a left leg and the floor
H1 = 6       # height of P1


def assembly(k):
    """The tsep-assembly document (a dict) of the Fig. 6.2 family with k moving parts."""
    k = int(k)
    if k < 2:
        raise ValueError("K must be at least 2 (got %d)" % k)
    # Foot of Pj: its top edge is [a, b] x {0}, its bottom edge [a + 1, b + 1] x {-j}.
    feet = [(j, LEG * j - 3, LEG * j - 1, j) for j in range(1, k + 1)]
    left = -LEG * (k - 1) - 2 * LEG
    right = LEG * k + 2 * LEG
    bottom = -k - 2
    floor = [[left, bottom], [right, bottom], [right, 0]]
    for (_, a, b, d) in reversed(feet):
        floor += [[b, 0], [b + 1, -d], [a + 1, -d], [a, 0]]
    floor += [[left, 0]]
    parts = [{"name": "F", "fixed": True, "polygon": {"outer": floor}}]
    for (j, a, b, d) in feet:
        top = H1 + BAR * (j - 1)
        x0, x1 = LEG * (j - 1), LEG * j                 # the right leg
        ring = [[x0, 0], [a, 0], [a + 1, -d], [b + 1, -d], [b, 0], [x1, 0],
                [x1, top]]
        if j == 1:
            ring += [[x0, top]]
        else:
            l0, l1 = -LEG * (j - 1), -LEG * (j - 2)     # the left leg
            ring += [[l0, top], [l0, GAP], [l1, GAP], [l1, top - BAR], [x0, top - BAR]]
        parts.append({"name": "P%d" % j, "polygon": {"outer": ring}})
    return {
        "format": "tsep-assembly",
        "version": 1,
        "dimension": 2,
        "units": "mm",
        "comment": "Fig. 6.2 family, K = %d (geometry designed for tsep; gen_fig6_2.py)" % k,
        "parts": parts,
    }


def dumps(doc):
    """The document as JSON text: one part per line."""
    head = {key: value for key, value in doc.items() if key != "parts"}
    text = json.dumps(head, indent=2)[:-2] + ',\n  "parts": [\n'
    text += ",\n".join("    " + json.dumps(p, separators=(", ", ": ")) for p in doc["parts"])
    return text + "\n  ]\n}\n"


def main(argv):
    if len(argv) != 2:
        sys.stderr.write("usage: gen_fig6_2.py K   (K >= 2: the number of moving parts)\n")
        return 64
    try:
        doc = assembly(int(argv[1]))
    except ValueError as error:
        sys.stderr.write("gen_fig6_2.py: %s\n" % error)
        return 64
    sys.stdout.write(dumps(doc))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
