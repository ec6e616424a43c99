#!/usr/bin/env python3
"""Generate clearance_neck_3d.json, the 3D example of "clearance required" (docs/overlap.md;
geometry designed for tsep):

    python3 gen_clearance_3d.py   (writes clearance_neck_3d.json, plans/clearance_neck_3d.plan.json)

The 3D twin of examples/2d/clearance_neck.json (gen_clearance.py). A fixed `frame`: a floor, a
chamber 4 x 4 (x, y = -2..2, z = 0..4) and above it a square neck 2.5 x 2.5 (x, y =
-1.25..1.25, z = 4..6). The peg `P` (x, y = -1..1, z = 1..3) rests in the chamber, 1 from its
walls, its floor and the neck's shoulders; in the neck it has 1/4 on every side. The file's
rule asks frame and P to keep a clearance of 1/4: P grown by 1/4 along every axis is exactly
as wide as the neck, so P leaves straight up through the middle, touching the grown walls.

By construction: separable with every clearance up to 1/4 (every query: P straight up), not
separable with any more (the grown peg is wider than the neck in x and in y, and it cannot
leave the chamber otherwise); up to 1 the start keeps the clearance, beyond it the file is bad
input (exit 65). The plan is checked with the clearance by tests/tools/plan_check_3d.py, and the
claims show that any sideways offset in the neck, of the smallest step, breaks it.

Python 3 standard library only; GPL-3.0-or-later, like the rest of tsep.
"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ next to the examples or the checker

from common3d import document, emit, part, result, singletons  # noqa: E402

C = 0.25
FRAME = [[-4, -4, -1, 4, 4, 0], [-4, -4, 0, -2, 4, 4], [2, -4, 0, 4, 4, 4],
         [-2, -4, 0, 2, -2, 4], [-2, 2, 0, 2, 4, 4],
         [-4, -4, 4, -1.25, 4, 6], [1.25, -4, 4, 4, 4, 6], [-1.25, -4, 4, 1.25, -1.25, 6],
         [-1.25, 1.25, 4, 1.25, 4, 6]]
PEG = [[-1, -1, 1, 1, 1, 3]]


def main():
    doc = document(
        "Clearance example (gen_clearance_3d.py, geometry designed for tsep): a peg 2 x 2 in a "
        "chamber 4 x 4 leaves through a square neck 2.5 x 2.5; frame and P must keep a "
        "clearance of 0.25. Separable for clearances up to 1/4 (P straight up the middle of "
        "the neck), not separable beyond.",
        [part("frame", FRAME, fixed=True), part("P", PEG)])
    doc["pairs"] = [{"parts": ["frame", "P"], "clearance": C}]
    plan = result(doc, singletons(doc), [{"P": [0, 0, 8]}],
                  comment="hand-written plan (gen_clearance_3d.py): P straight up through the "
                          "middle of the neck; checked by tests/tools/plan_check_3d.py with "
                          "the file's clearance")
    tiny = 2.0 ** -20
    claims = [
        # Off the middle by the smallest step, in x or in y, the grown peg enters a wall.
        (singletons(doc), [{"P": [tiny, 0, 0]}, {"P": [0, 0, 8]}], ["clearance"]),
        (singletons(doc), [{"P": [0, -tiny, 0]}, {"P": [0, 0, 8]}], ["clearance"]),
    ]
    emit("clearance_neck_3d", doc, plan, claims)


if __name__ == "__main__":
    main()
