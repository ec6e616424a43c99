#!/usr/bin/env python3
"""Generate desk_secured.json: the Desk2 of Fig. 6.10 / Tab. 6.7 of the dissertation, whose eight
drawers slide back and forth but cannot be removed (geometry designed for tsep).

    python3 gen_desk_secured.py        (writes desk_secured.json)

9 parts. The fixed `container` holds two cabinets side by side (inner x = 1..11 and 14..24),
each with four compartments 10 wide, 28 deep (y = 1..29, open at the front y = 29) and 6 high
(z = 1..7, 8..14, 15..21, 22..28; floor, dividers and top 1 thick). At the front of every
compartment a lip hangs from its ceiling (y = 28..29, the top 1 of the compartment). Each
compartment holds a drawer (`drawer_L1` .. `drawer_L4`, `drawer_R1` .. `drawer_R4`, 1 at the
bottom): a body 10 x 27 x 5 (y = 1..28) that passes under the lip, and at its back a stop tab
(y = 1..2) that fills the compartment up to its ceiling. Everything fits with zero clearance.

By construction: a drawer can only slide along y, from 0 to 26 (its tab then meets the lip) —
the tab touches the ceiling everywhere, so it never lifts — and the drawers never meet each
other (floor, dividers and the middle wall lie between them). So no query separates anything
(single, oneshot, sequence: not separable; disassemble: the whole desk is one stuck group), and
the reachable component is the product of eight segments. The container is an articulation
part: the left and the right drawers never interact, so the search splits into two independent
subproblems (3.5.3); without that it meets every combination of the two sides' cells, as the
dissertation's Desk2 (2^8 cells not decoupled against 2 x 2^4 decoupled, up to 50 times
slower).

Python 3 standard library only; GPL-3.0-or-later, like the rest of tsep.
"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ next to the examples or the checker

from common3d import document, emit, part, singletons, solid_minus  # noqa: E402

COMPARTMENTS = [(1, 7), (8, 14), (15, 21), (22, 28)]
SIDES = (("L", 1), ("R", 14))


def container():
    holes = []
    for _, x0 in SIDES:
        for lo, hi in COMPARTMENTS:
            holes.append([x0, 1, lo, x0 + 10, 28, hi])       # behind the lip
            holes.append([x0, 28, lo, x0 + 10, 29, hi - 1])  # under the lip
    return solid_minus([[0, 0, 0, 25, 29, 29]], holes)


def drawer(x0, k):
    lo, hi = COMPARTMENTS[k]
    return [[x0, 1, lo, x0 + 10, 28, hi - 1],    # body, under the lip's height
            [x0, 1, hi - 1, x0 + 10, 2, hi]]     # stop tab at the back, up to the ceiling


def main():
    parts = [part("container", container(), fixed=True)]
    for side, x0 in SIDES:
        for k in range(4):
            parts.append(part(f"drawer_{side}{k + 1}", drawer(x0, k)))
    doc = document("Desk2 of Fig. 6.10 of the dissertation: eight drawers secured against "
                   "falling out (geometry designed for tsep; gen_desk_secured.py). Each drawer "
                   "slides along +y by at most 26 (its back tab meets the lip at the front of "
                   "its compartment) and never lifts (the tab touches the ceiling); drawers "
                   "never meet. By construction: not separable by any query; the container "
                   "separates the left and the right drawers (two independent subproblems).",
                   parts)
    # Claims: every drawer pulled out to its stop is valid; one unit further, or a lift, is not.
    out = {f"drawer_{s}{k}": [0, 26, 0] for s in "LR" for k in range(1, 5)}
    claims = [
        (singletons(doc), [out, {"drawer_L1": [0, 1, 0]}], ["step 1", '"drawer_L1"']),
        (singletons(doc), [out, {"drawer_R3": [0, 0, 1]}], ["step 1", '"drawer_R3"']),
        (singletons(doc), [{"drawer_L4": [0, 10, 0]}, {"drawer_L4": [0, 0, 1]}],
         ["step 1", '"drawer_L4"']),
        (singletons(doc), [{"drawer_R1": [0, -1, 0]}], ["step 0", '"drawer_R1"']),
    ]
    # The claims' errors are at step 1: pulling every drawer to its stop (step 0) is free.
    emit("desk_secured", doc, None, claims)

if __name__ == "__main__":
    main()
