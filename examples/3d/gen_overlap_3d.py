#!/usr/bin/env python3
"""Generate lock_bolt_3d_narrow.json, the 3D example of the overlap query (docs/overlap.md;
geometry designed for tsep):

    python3 gen_overlap_3d.py

lock_bolt_3d.json (gen_lock_bolt_3d.py) with the groove across the lock's top narrowed by
D = 1/4 (x = 4..7.75 instead of 4..8): the 4 wide bolt no longer drops into it. Not separable;
with overlap (--max-overlap 0.5) the smallest total is D, the bolt against the groove's wall
(lock / bolt), and every contact can be kept within D / 2 and no less.

Python 3 standard library only; GPL-3.0-or-later, like the rest of tsep.
"""
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ next to the examples or the checker

from common3d import HERE, document, part, solid_minus, write_json  # noqa: E402

D = 0.25
HOUSING = solid_minus([[-2, -2, -2, 18, 6, 8]],
                      [[0, 0, 0, 16, 4, 4], [8, 0, 4, 12, 4, 6], [8, 4, 2, 12, 6, 4]])
LOCK = solid_minus([[0, 0, 0, 12, 4, 4]], [[4, 0, 2, 8 - D, 4, 4]])
BOLT = [[8, 0, 4, 12, 4, 6]]


def main():
    doc = document(
        "Overlap query example (gen_overlap_3d.py, geometry designed for tsep): "
        "lock_bolt_3d.json with the groove across the lock's top narrowed by 1/4 (x = "
        "4..7.75): the 4 wide bolt no longer drops into it. Not separable; with --max-overlap "
        "0.5 the smallest total is 0.25 (lock / bolt, the groove's wall), every contact within "
        "0.125 and no less.",
        [part("housing", HOUSING, fixed=True), part("lock", LOCK), part("bolt", BOLT)])
    write_json(os.path.join(HERE, "lock_bolt_3d_narrow.json"), doc)


if __name__ == "__main__":
    main()
