#!/usr/bin/env python3
"""Generate clearance_neck.json, the 2D example of "clearance required" (docs/overlap.md),
geometry designed for tsep:

    python3 gen_clearance.py            (writes clearance_neck.json)
    python3 gen_clearance.py --rule C   (prints it with the clearance C instead of 1/4)

A fixed `frame`: a floor, a chamber 4 wide (x = -2..2, y = 0..4) and above it a neck 2.5 wide
(x = -1.25..1.25, y = 4..6). The peg `P` (x = -1..1, y = 1..3) rests in the chamber, 1 from
its walls, its floor and the neck's shoulders; in the neck it has 1/4 on each side. The file's
rule asks frame and P to keep a clearance of 1/4: P grown by 1/4 along both axes is 2.5 wide,
the neck's width, so P leaves straight up through the middle of the neck, touching the grown
walls. By construction: separable with every clearance up to 1/4 (every query), not separable
with any more (the grown peg is wider than the neck: `--clearance frame:P=0.2500001`); up to 1
the start keeps the clearance, beyond it the file is bad input (exit 65).

Coordinates are dyadic, so the JSON doubles are exact. Python 3 standard library only;
GPL-3.0-or-later, like the rest of tsep.
"""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def neck(clearance=0.25):
    return {
        "format": "tsep-assembly", "version": 1, "dimension": 2,
        "comment": ("Clearance example (gen_clearance.py, geometry designed for tsep): a peg 2 "
                    "wide in a chamber 4 wide leaves through a neck 2.5 wide; frame and P must "
                    f"keep a clearance of {clearance}. Separable for clearances up to 1/4 (P "
                    "straight up the middle of the neck), not separable beyond."),
        "parts": [
            {"name": "frame", "fixed": True,
             "boxes": [[-4, -1, 4, 0], [-4, 0, -2, 4], [2, 0, 4, 4], [-4, 4, -1.25, 6],
                       [1.25, 4, 4, 6]]},
            {"name": "P", "boxes": [[-1, 1, 1, 3]]},
        ],
        "pairs": [{"parts": ["frame", "P"], "clearance": clearance}],
    }


def dump(doc):
    head = {k: v for k, v in doc.items() if k not in ("parts", "pairs")}
    lines = [json.dumps(head)[:-1] + ', "parts": [']
    lines += ["  " + json.dumps(p) + ("," if i + 1 < len(doc["parts"]) else "")
              for i, p in enumerate(doc["parts"])]
    return "\n".join(lines) + "\n], \"pairs\": " + json.dumps(doc["pairs"]) + "}\n"


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--rule":
        sys.stdout.write(dump(neck(float(sys.argv[2]))))
        return
    with open(os.path.join(HERE, "clearance_neck.json"), "w") as f:
        f.write(dump(neck()))


if __name__ == "__main__":
    main()
