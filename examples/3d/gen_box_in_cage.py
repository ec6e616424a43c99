#!/usr/bin/env python3
"""Generate box_in_cage.json: a box inside a cage of bars, after Fig. 2.11 of the dissertation
(geometry designed for tsep).

    python3 gen_box_in_cage.py        (writes box_in_cage.json and plans/box_in_cage.plan.json)

The fixed `cage` is the cube [0,12]^3 built of bars of section 1x1 along its 12 edges, with a
full plate as its floor (z = 0..1) and another as its -x side (x = 0..1), and a middle bar
[11,12]x[5,7]x[0,12] that splits its +x side into two windows. The `box` [5,7]x[5,7]x[1,3]
stands on the floor in the middle. Five openings are left: the top ([1,11]^2), the +y and -y
sides ([1,11] in x and z), and the two +x windows (y in [1,5] and [7,11], z in [1,11]).

By construction: separable by one translation of the box (single and oneshot: 1 hand). The
box leaves along a direction iff, at the moment it crosses the wall plane of some opening, its
cross-section lies in that opening: one convex cone of directions per opening (linear
conditions on the direction), so the set of separating directions is a union of 5 convex cones
and is not convex: straight up (0, 0, 1) is free, and (1, 9/16, 0) and (1, -9/16, 0) are free
(through the upper and the lower +x window: (1, a, 0) passes the upper window iff
1/2 <= a <= 4/7), but their mean (1, 0, 0) runs into the middle bar, and (-1, 0, 0) into the
-x plate, (0, 0, -1) into the floor.

Python 3 standard library only; GPL-3.0-or-later, like the rest of tsep.
"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ next to the examples or the checker

from common3d import document, emit, part, plan_check_3d, result, solid_minus  # noqa: E402

N = 12
EDGES = []
for a in (0, N - 1):
    for b in (0, N - 1):
        EDGES.append([0, a, b, N, a + 1, b + 1])      # along x
        EDGES.append([a, 0, b, a + 1, N, b + 1])      # along y
        EDGES.append([a, b, 0, a + 1, b + 1, N])      # along z
CAGE = solid_minus(EDGES + [[0, 0, 0, N, N, 1],          # floor
                            [0, 0, 0, 1, N, N],          # -x plate
                            [11, 5, 0, 12, 7, N]])       # the +x middle bar
BOX = [[5, 5, 1, 7, 7, 3]]


def main():
    doc = document(
        "Box in a cage after Fig. 2.11 of the dissertation (geometry designed for tsep; "
        "gen_box_in_cage.py). A fixed cage of 1x1 bars along the 12 edges of [0,12]^3, with a "
        "full floor plate, a full -x plate and a middle bar splitting the +x side into two "
        "windows; the box [5,7]x[5,7]x[1,3] stands on the floor. By construction: separable "
        "by one translation (one hand); the separating directions are a union of 5 convex "
        "cones (one per opening: top, +y, -y, two +x windows), not convex: (1, 9/16, 0) and "
        "(1, -9/16, 0) are free, (1, 0, 0) hits the middle bar.",
        [part("cage", CAGE, fixed=True), part("box", BOX)])
    g = [["cage"], ["box"]]
    plan = result(doc, g, [{"box": [16, 9, 0]}],
                  "hand-written plan (gen_box_in_cage.py): out through the upper +x window; "
                  "checked by tests/tools/plan_check_3d.py", query="single")
    free = [[0, 0, 20], [16, -9, 0], [0, 20, 0], [0, -20, 0], [2, 1, 0], [7, 4, 0],
            [0, 20, 20], [1, 1, 4]]
    for v in free:  # more free directions (an assertion of the construction, not written out)
        err = plan_check_3d.check_plan(doc, result(doc, g, [{"box": v}]))
        if err:
            raise SystemExit(f"direction {v} should be free: {err}")
    claims = [(g, [{"box": v}], words) for v, words in (
        ([20, 0, 0], ["step 0"]),                     # the middle bar
        ([-20, 0, 0], ["step 0"]),                    # the -x plate
        ([0, 0, -1], ["step 0"]),                     # the floor
        ([16, 7, 0], ["step 0"]),                     # a = 7/16 < 1/2: the middle bar
        ([16, 10, 0], ["step 0"]),                    # a = 5/8 > 4/7: the +x+y edge bar
        ([20, 20, 0], ["step 0"]),                    # the vertical edge bar at (11..12)^2
        ([20, 0, 20], ["step 0"]),                    # the top +x edge bar
    )]
    emit("box_in_cage", doc, plan, claims)


if __name__ == "__main__":
    main()
