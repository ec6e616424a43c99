#!/usr/bin/env python3
"""Generate desk1.json and desk2.json: a desk with two cabinets of 4 drawers each, after
Fig. 6.10 of the dissertation (geometry designed for tsep).

    python3 gen_desk.py        (writes both files and their plans in plans/)

11 parts. The fixed `frame` is the desk: a top plate [0,60]x[0,30]x[30,32] over four
upright panels (x = 0..1, 13..14, 46..47, 59..60) and, in each of the two bays (x = 1..13 and
47..59, y = 1..30, z = 1..30, open at the front y = 30), a back panel (y = 0..1) and a floor
(z = 0..1). Each bay holds a cabinet (`cabinet_L`, `cabinet_R`) that fills it exactly: a shell
open at the front with a bottom, a top and three dividers that leave four compartments
(10 wide, 28 deep, 6 high). Each compartment holds a drawer (`drawer_L1` .. `drawer_L4`,
`drawer_R1` .. `drawer_R4`, 1 at the bottom) that fills it exactly, with a knob in front.
Everything fits with zero clearance, so a drawer can only slide out of its cabinet along +y,
and a cabinet only out of its bay along +y. The left and the right side touch only the frame:
the frame is an articulation part between them (two independent subproblems once the frame
is held still).

desk1.json: demountable. Every drawer slides out along +y, and so does every cabinet (with
its drawers or after them): separable by one translation of one part (a drawer), by one
m-handed motion (every part with its own speed along +y: plans/desk1.plan.json), by a
sequence, and completely by `disassemble` (11 single parts).

desk2.json: the frame has a lip [1,13]x[30,31]x[1,2] (and [47,59]x...) in front of each
cabinet's bottom, so neither cabinet can move at all; the drawers slide over the lip.
`sequence`: separable (any drawer comes out); `disassemble`: not completely: the 8 drawers come
apart as single parts and the group {frame, cabinet_L, cabinet_R} is stuck.

Python 3 standard library only; GPL-3.0-or-later, like the rest of tsep.
"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ next to the examples or the checker

from common3d import (document, emit, part, plan_check_3d, result, singletons,  # noqa: E402
                      solid_minus)

COMPARTMENTS = [(2, 8), (9, 15), (16, 22), (23, 29)]


def frame(lip):
    boxes = [[0, 0, 30, 60, 30, 32]]
    for x in (0, 13, 46, 59):
        boxes.append([x, 0, 0, x + 1, 30, 30])
    for x0 in (1, 47):
        boxes.append([x0, 0, 0, x0 + 12, 1, 30])     # back panel
        boxes.append([x0, 1, 0, x0 + 12, 31, 1])     # floor (1 beyond the front)
        if lip:
            boxes.append([x0, 30, 1, x0 + 12, 31, 2])
    return boxes


def cabinet(x0):
    return solid_minus([[x0, 1, 1, x0 + 12, 30, 30]],
                       [[x0 + 1, 2, lo, x0 + 11, 30, hi] for lo, hi in COMPARTMENTS])


def drawer(x0, k):
    lo, hi = COMPARTMENTS[k]
    return [[x0 + 1, 2, lo, x0 + 11, 30, hi], [x0 + 5, 30, lo + 2, x0 + 7, 31, lo + 3]]


def parts(lip):
    out = [part("frame", frame(lip), fixed=True),
           part("cabinet_L", cabinet(1)), part("cabinet_R", cabinet(47))]
    for side, x0 in (("L", 1), ("R", 47)):
        for k in range(4):
            out.append(part(f"drawer_{side}{k + 1}", drawer(x0, k)))
    return out


DRAWERS = [f"drawer_{s}{k}" for s in "LR" for k in range(1, 5)]

GEOMETRY = ("A fixed frame (a top plate on four upright panels, with a back panel and a floor "
            "in each of its two bays) holds a cabinet in each bay, each cabinet four drawers "
            "(1 at the bottom); everything fits with zero clearance, drawers slide out of "
            "their cabinets along +y, cabinets out of their bays along +y. The two sides touch "
            "only the frame (an articulation part). ")


def main():
    doc = document("Desk after Fig. 6.10 of the dissertation, demountable (geometry designed "
                   "for tsep; gen_desk.py). " + GEOMETRY + "By construction: separable by a "
                   "single translation (a drawer along +y) and completely by disassemble "
                   "(11 single parts).", parts(False))
    steps = [{}]
    for n, name in enumerate(DRAWERS):
        steps[0][name] = [0, 40 + 5 * n, 0]
    steps[0]["cabinet_L"] = [0, 20, 0]
    steps[0]["cabinet_R"] = [0, 25, 0]
    plan = result(doc, singletons(doc), steps,
                  "hand-written plan (gen_desk.py): one step, every drawer and cabinet along "
                  "+y with its own speed (drawers faster than their cabinet); checked by "
                  "tests/tools/plan_check_3d.py", query="oneshot")
    g = [["frame"], ["cabinet_L", "drawer_L1", "drawer_L2", "drawer_L3", "drawer_L4"],
         ["cabinet_R", "drawer_R1", "drawer_R2", "drawer_R3", "drawer_R4"]]
    claims = [
        (singletons(doc), [{"drawer_L2": [0, 0, 1]}], ["step 0", '"drawer_L2"']),
        (singletons(doc), [{"drawer_R4": [1, 40, 0]}], ["step 0", '"drawer_R4"']),
        (singletons(doc), [{"cabinet_L": [0, 0, 1]}], ["step 0", '"cabinet_L"']),
        (singletons(doc), [{"cabinet_R": [0, -1, 0]}], ["step 0", '"cabinet_R"']),
    ]
    emit("desk1", doc, plan, claims)
    # A cabinet with its drawers (one rigid group) slides out: valid in desk1 only.
    step = {n: [0, 40, 0] for n in g[1]}
    step.update({n: [0, 50, 0] for n in g[2]})
    together = result(doc, g, [step])
    err = plan_check_3d.check_plan(doc, together)
    if err:
        raise SystemExit(f"desk1: the cabinets should slide out with their drawers: {err}")

    doc2 = document("Desk after Fig. 6.10 of the dissertation, not demountable (geometry "
                    "designed for tsep; gen_desk.py). " + GEOMETRY + "Here the frame has a "
                    "lip in front of each cabinet's bottom: the cabinets cannot move, the "
                    "drawers slide out over the lips. By construction: sequence separable (any "
                    "drawer); disassemble not complete: the 8 drawers come apart, the group "
                    "{frame, cabinet_L, cabinet_R} is stuck.", parts(True))
    steps2 = [{name: [0, 40 + 5 * n, 0] for n, name in enumerate(DRAWERS)}]
    plan2 = result(doc2, [["frame", "cabinet_L", "cabinet_R"]] + [[d] for d in DRAWERS], steps2,
                   "hand-written plan (gen_desk.py): every drawer out along +y with its own "
                   "speed; the frame and the cabinets stay; checked by "
                   "tests/tools/plan_check_3d.py", query="oneshot")
    claims2 = [
        (singletons(doc2), [{"cabinet_L": [0, 40, 0]}], ["step 0", '"frame"', '"cabinet_L"']),
        (singletons(doc2), [{d: [0, 40, 0] for d in DRAWERS}, {"cabinet_R": [0, 1, 0]}],
         ["step 1", '"frame"', '"cabinet_R"']),
        (singletons(doc2), [{d: [0, 40, 0] for d in DRAWERS}, {"cabinet_L": [0, 0, 1]}],
         ["step 1", '"cabinet_L"']),
    ]
    emit("desk2", doc2, plan2, claims2)


if __name__ == "__main__":
    main()
