#!/usr/bin/env python3
"""Generate bookcase_17.json: a bookcase of 17 parts whose shelves rest on hooks, after
Fig. 6.9 of the dissertation (geometry designed for tsep).

    python3 gen_bookcase.py        (writes bookcase_17.json and plans/bookcase_17.plan.json)

The fixed `left_panel` is the side [0,1]x[0,20]x[0,124] with a plinth [1,40]x[0,20]x[0,2] and
a top board [1,40]x[0,20]x[122,124]; the `right_panel` [39,40]x[0,20]x[2,122] stands on the
plinth, under the top board. 15 shelves `shelf_01` .. `shelf_15` ([1,39]x[0,20], 2 thick,
bottoms at z = 4, 12, .., 116) rest on hooks: each panel carries one hook under every shelf, a
bar 2 long (x), 4 wide (y = 8..12), 1 high, sticking out of the panel's inner face, with an
upturned tip (1x2x1, y = 9..11) at its end; the tip sits in a pocket of the same size in the
underside of the shelf.

By construction: separable by a sequence, not by one translation (single: not separable;
oneshot: not separable, see below); completely by `disassemble`. A shelf's pockets hold it on
the tips in x and y, the hooks below it; it can only rise, by 5 at most (the hooks of the next
shelf; 4 for the top shelf, under the top board), and only once lifted by 1 (the tips out of
its pockets) can it be pulled out along +y or -y. The right panel is held in z by plinth and
top board, and in x and y by its tips in the pockets of all 15 shelves. So every motion's first
step lifts shelves (one or more, straight up) and moves nothing else; the right panel can
leave (+x, or along y) once every shelf is lifted or gone. Oneshot: relative to the fixed left
panel every shelf could only move straight up, and that ray ends at the next hook, so no shelf
moves; then the right panel cannot move either (its tips in the shelves' pockets allow only
vertical relative motion, the plinth only horizontal).

Python 3 standard library only; GPL-3.0-or-later, like the rest of tsep.
"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ next to the examples or the checker

from common3d import document, emit, part, result, singletons, solid_minus  # noqa: E402

SHELVES = 15
Z0 = [4 + 8 * k for k in range(SHELVES)]


def hooks(inner, out):
    """The hooks of a panel whose inner face is at x = inner, pointing along out (+1/-1)."""
    boxes = []
    x_base = sorted((inner, inner + 2 * out))
    x_tip = sorted((inner + out, inner + 2 * out))
    for z0 in Z0:
        boxes.append([x_base[0], 8, z0 - 1, x_base[1], 12, z0])
        boxes.append([x_tip[0], 9, z0, x_tip[1], 11, z0 + 1])
    return boxes


LEFT = [[0, 0, 0, 1, 20, 124], [1, 0, 0, 40, 20, 2], [1, 0, 122, 40, 20, 124]] + hooks(1, 1)
RIGHT = [[39, 0, 2, 40, 20, 122]] + hooks(39, -1)


def shelf(z0):
    return solid_minus([[1, 0, z0, 39, 20, z0 + 2]],
                       [[2, 9, z0, 3, 11, z0 + 1], [37, 9, z0, 38, 11, z0 + 1]])


NAMES = [f"shelf_{k + 1:02d}" for k in range(SHELVES)]


def main():
    doc = document(
        "Bookcase of 17 parts after Fig. 6.9 of the dissertation (geometry designed for tsep; "
        "gen_bookcase.py): a fixed left panel with plinth and top board, a right panel "
        "standing on the plinth, 15 shelves resting on hooks of both panels; each hook's "
        "upturned tip sits in a pocket in the shelf's underside. By construction: a shelf "
        "must be lifted by 1 before it can be pulled out along y; the right panel leaves "
        "once all shelves are lifted. Separable by a sequence (first step: shelves rise, "
        "nothing else moves), not by one translation (single and oneshot: not separable); "
        "completely by disassemble.",
        [part("left_panel", LEFT, fixed=True), part("right_panel", RIGHT)] +
        [part(n, shelf(z0)) for n, z0 in zip(NAMES, Z0)])
    last = {n: [0, 30 + 2 * k, 0] for k, n in enumerate(NAMES)}
    last["right_panel"] = [10, 0, 0]
    plan = result(doc, singletons(doc), [{n: [0, 0, 1] for n in NAMES}, last],
                  "hand-written plan (gen_bookcase.py): all shelves up by 1, then every shelf "
                  "out along +y with its own speed while the right panel moves off along +x; "
                  "checked by tests/tools/plan_check_3d.py")
    s = singletons(doc)
    claims = [
        (s, [{"shelf_07": [0, 20, 0]}], ["step 0", '"shelf_07"']),          # tips in pockets
        (s, [{"shelf_07": [0, 20, 0.5]}], ["step 0", '"shelf_07"']),        # not lifted enough
        (s, [{"shelf_07": [0, 0, 6]}], ["step 0", '"shelf_07"', '"left_panel"']),   # next hooks
        (s, [{"shelf_15": [0, 0, 5]}], ["step 0", '"shelf_15"', '"left_panel"']),   # top board
        (s, [{"shelf_07": [0, 0, 5]}, {"shelf_07": [0, 0, 1]}], ["step 1"]),
        (s, [{"right_panel": [1, 0, 0]}], ["step 0", '"right_panel"']),
        (s, [{n: [0, 0, 1] for n in NAMES[1:]}, {"right_panel": [1, 0, 0]}],
         ["step 1", '"right_panel"', '"shelf_01"']),                        # one shelf left
        (s, [{n: [0, 0, 1] for n in NAMES}, {"right_panel": [0, 0, 1]}], ["step 1"]),
    ]
    emit("bookcase_17", doc, plan, claims)


if __name__ == "__main__":
    main()
