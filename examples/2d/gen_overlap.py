#!/usr/bin/env python3
"""Generate the examples of the overlap query (docs/overlap.md), geometry designed for tsep:

    python3 gen_overlap.py            (writes overlap_peg_cover.json and lock_bolt_narrow.json)
    python3 gen_overlap.py --peg D    (prints the peg-and-cover assembly too long by D)

overlap_peg_cover.json: a fixed `frame` (a floor with a pocket 2 deep), a fixed `cover` above
it and a plate `P` whose peg sits in the pocket. P must rise by 2 to pull the peg out, but the
cover lets it rise by 2 - D only (D = 1/4): the peg is D too long for the gap. Every contact
can be kept within D / 2 (P pressed D / 2 into the cover, the peg D / 2 into the floor as it
slides out), and no less; the smallest total is D.

lock_bolt_narrow.json: lock_bolt_removable.json with the lock's notch (x = 8..12) narrowed by
D = 1/4 on its left (x = 8.25..12): the 4 wide bolt no longer drops into it. The lock can centre
the notch under the bolt, which then presses D / 2 into both walls: every contact within D / 2
and no less, total D, on lock / bolt alone.

Coordinates are dyadic, so the JSON doubles are exact. Python 3 standard library only;
GPL-3.0-or-later, like the rest of tsep.
"""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def peg_cover(d):
    gap = 2 - d
    return {
        "format": "tsep-assembly", "version": 1, "dimension": 2,
        "comment": ("Overlap query example (gen_overlap.py, geometry designed for tsep): a fixed "
                    "frame with a pocket 2 deep, a fixed cover, and a plate P whose peg sits in "
                    "the pocket. P must rise by 2 to pull the peg out, the cover lets it rise by "
                    f"{gap} only: the peg is {d} too long. Not separable; with overlap every "
                    f"contact within {d / 2} (and no less), total {d}."),
        "parts": [
            {"name": "frame", "fixed": True,
             "boxes": [[-10, -5, -1, 0], [1, -5, 10, 0], [-1, -5, 1, -2]]},
            {"name": "cover", "fixed": True, "boxes": [[-6, 1 + gap, 6, 4]]},
            {"name": "P", "boxes": [[-4, 0, 4, 1], [-1, -2, 1, 0]]},
        ],
    }


def lock_bolt_narrow():
    with open(os.path.join(HERE, "lock_bolt_removable.json")) as f:
        doc = json.load(f)
    for p in doc["parts"]:
        if p["name"] == "lock":
            ring = p["polygon"]["outer"]
            p["polygon"]["outer"] = [[8.25 if x == 8 else x, y] for x, y in ring]
    doc["comment"] = ("Overlap query example (gen_overlap.py, geometry designed for tsep): "
                      "lock_bolt_removable.json with the lock's notch narrowed by 1/4 "
                      "(x = 8.25..12): the 4 wide bolt no longer drops into it. Not separable; "
                      "with overlap the lock centres the notch under the bolt, which presses "
                      "0.125 into both walls: total 0.25 on lock / bolt, every contact within "
                      "0.125 and no less.")
    return doc


def dump(doc):
    head = {k: v for k, v in doc.items() if k != "parts"}
    lines = [json.dumps(head)[:-1] + ', "parts": [']
    lines += ["  " + json.dumps(p) + ("," if i + 1 < len(doc["parts"]) else "")
              for i, p in enumerate(doc["parts"])]
    return "\n".join(lines) + "\n]}\n"


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--peg":
        sys.stdout.write(dump(peg_cover(float(sys.argv[2]))))
        return
    for name, doc in [("overlap_peg_cover.json", peg_cover(0.25)),
                      ("lock_bolt_narrow.json", lock_bolt_narrow())]:
        with open(os.path.join(HERE, name), "w") as f:
            f.write(dump(doc))


if __name__ == "__main__":
    main()
