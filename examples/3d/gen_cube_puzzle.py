#!/usr/bin/env python3
"""Generate cube_puzzle_12.json: a 12-part cube puzzle that comes apart only by a sequence of
translations, in the spirit of Fig. 3.1 of the dissertation (geometry designed for tsep).

    python3 gen_cube_puzzle.py        (writes cube_puzzle_12.json and its plan in plans/)

The pieces fill the cube [0,16]^3 (apart from small inner free spaces; a 2x2 keyhole, the end
of the latch's channel, shows on the +x face). Nothing is fixed: the queries hold the first
part, `base`, still.
- `base`: the lower half [0,16]^2x[0,8], a cup with the cavity [4,12]^2x[4,8]; in its front
  wall (y = 0..4) a channel [2,16]x[1,3]x[4,6] along x, open at the +x face; above it a slot
  [8,12]x[1,2]x[6,8] up to the top face; below it a pocket [8,12]x[1,2]x[2,4] and a pin hole
  [3,4]x[2,3]x[2,4].
- `lid`: the upper half [0,16]^2x[8,16], a cup upside down with the cavity [4,12]^2x[8,12],
  and a tongue [8,10]x[1,2]x[2,8] hanging down through the slot into the pocket, with a foot
  [10,12]x[1,2]x[2,4] that fills the rest of the pocket.
- `latch`: the bar [2,12]x[1,3]x[4,6] in the channel (its cross-section), with a window
  [6,10]x[1,2]x[4,6] through which the tongue passes (at the window's +x end) and a notch
  [3,4]x[2,3]x[4,5] in its underside. Its part [10,12] lies on the foot.
- `pin`: [3,4]x[2,3]x[3,5], in the pin hole (1 of free space below it) and the latch's notch.
- `c000` .. `c111`: 8 cubes of side 4 filling the cavity [4,12]^3 (cXYZ at [4+4X, 8+4X] x
  [4+4Y, 8+4Y] x [4+4Z, 8+4Z]).

By construction (the argument, with zero clearance everywhere, relative to the base):
the lid can only rise (tongue and foot in the pocket), but the foot lies under the latch;
the latch can only slide along x (channel), not -x (the tongue at the window's +x end), not
+x while the pin is in its notch; the pin can only drop, by at most 1; the cubes fill a closed
cavity. So the first step of every plan moves the pin alone, down (the first moving part is
`pin`). Then: latch +x by 2 (its window now covers tongue and foot), lid up and away, the 8
cubes up and out, latch out along +x through the channel, pin up by 2 into the channel and out
along +x: completely disassemblable (12 single parts). Not separable by one translation, not
even with every part moving at once (oneshot): along rays the latch's +x motion ends at the
tongue after 2 unless the lid rises, the lid cannot rise unless the latch does, which the
channel forbids, the latch cannot move unless the pin drops, and the pin's ray down ends after
1; with lid, latch and pin still, the cubes are enclosed.

Python 3 standard library only; GPL-3.0-or-later, like the rest of tsep.
"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ next to the examples or the checker

from common3d import document, emit, part, result, singletons, solid_minus  # noqa: E402

BASE = solid_minus([[0, 0, 0, 16, 16, 8]],
                   [[4, 4, 4, 12, 12, 8], [2, 1, 4, 16, 3, 6], [8, 1, 6, 12, 2, 8],
                    [8, 1, 2, 12, 2, 4], [3, 2, 2, 4, 3, 4]])
LID = solid_minus([[0, 0, 8, 16, 16, 16]], [[4, 4, 8, 12, 12, 12]]) + \
    [[8, 1, 2, 10, 2, 8], [10, 1, 2, 12, 2, 4]]
LATCH = solid_minus([[2, 1, 4, 12, 3, 6]], [[6, 1, 4, 10, 2, 6], [3, 2, 4, 4, 3, 5]])
PIN = [[3, 2, 3, 4, 3, 5]]
CUBES = [(f"c{x}{y}{z}", [[4 + 4 * x, 4 + 4 * y, 4 + 4 * z, 8 + 4 * x, 8 + 4 * y, 8 + 4 * z]])
         for z in (0, 1) for y in (0, 1) for x in (0, 1)]


def main():
    doc = document(
        "12-part cube puzzle in the spirit of Fig. 3.1 of the dissertation (geometry designed "
        "for tsep; gen_cube_puzzle.py): base and lid (two cups forming the cube [0,16]^3 "
        "around a cavity holding 8 cubes), a latch in a channel of the base whose bar lies on "
        "the foot of the lid's tongue, and a pin in the latch's notch. Nothing fixed. By "
        "construction: not separable by one translation (single or oneshot); separable by a "
        "sequence whose first step moves the pin alone, down by at most 1; then latch +x by "
        "2, lid up, cubes up, latch out along +x, pin up by 2 and out along +x (completely "
        "disassemblable).",
        [part("base", BASE), part("lid", LID), part("latch", LATCH), part("pin", PIN)] +
        [part(n, b) for n, b in CUBES])
    top = [n for n, _ in CUBES if n.endswith("1")]
    bottom = [n for n, _ in CUBES if n.endswith("0")]
    last = {"lid": [0, 0, 100], "latch": [0, 10, 0], "pin": [10, 0, 0]}
    for k, n in enumerate(top):
        last[n] = [0, 0, 10 * (k + 1)]
    for k, n in enumerate(bottom):
        last[n] = [0, 0, k + 1]
    steps = [{"pin": [0, 0, -1]}, {"latch": [2, 0, 0]}, {"lid": [0, 0, 20]},
             {"latch": [20, 0, 0]}, {"pin": [0, 0, 2]}, last]
    plan = result(doc, singletons(doc), steps,
                  "hand-written plan (gen_cube_puzzle.py): pin down 1, latch +x 2, lid up, "
                  "latch out, pin up 2, then every part away with its own velocity; checked "
                  "by tests/tools/plan_check_3d.py")
    s = singletons(doc)
    pin_dropped = [{"pin": [0, 0, -1]}]
    unlatched = pin_dropped + [{"latch": [2, 0, 0]}]
    claims = [
        (s, [{"lid": [0, 0, 1]}], ["step 0", '"lid"', '"latch"']),           # foot under latch
        (s, [{"latch": [1, 0, 0]}], ["step 0", '"latch"', '"pin"']),         # the pin's notch
        (s, [{"latch": [-1, 0, 0]}], ["step 0", '"latch"']),
        (s, [{"pin": [0, 0, 1]}], ["step 0", '"pin"']),
        (s, [{"pin": [0, 0, -2]}], ["step 0", '"base"', '"pin"']),           # the hole's floor
        (s, [{"lid": [0, 0, 1], "latch": [0, 0, 1]}], ["step 0", '"base"', '"latch"']),
        (s, [{"c001": [0, 0, 1]}], ["step 0", '"lid"', '"c001"']),
        (s, pin_dropped + [{"lid": [0, 0, 1]}], ["step 1", '"lid"', '"latch"']),
        (s, pin_dropped + [{"latch": [3, 0, 0]}], ["step 1", '"lid"', '"latch"']),   # tongue
        (s, pin_dropped + [{"latch": [1, 0, 0]}, {"lid": [0, 0, 1]}], ["step 2", '"lid"']),
        (s, unlatched + [{"latch": [1, 0, 0]}], ["step 2", '"lid"', '"latch"']),
        # The pin may rise into the channel once the latch has moved, but not leave past it.
        (s, unlatched + [{"pin": [0, 0, 2]}, {"pin": [10, 0, 0]}], ["step 3", '"latch"',
                                                                    '"pin"']),
        (s, unlatched + [{"pin": [0, 0, 3]}], ["step 2", '"pin"']),
    ]
    emit("cube_puzzle_12", doc, plan, claims)


if __name__ == "__main__":
    main()
