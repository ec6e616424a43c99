#!/usr/bin/env python3
"""Generate the PARTITION assembly of Fig. 3.2 a/b (geometry designed for tsep).

    python3 gen_partition.py A1 A2 ... An > out.json      positive integers, even sum

The construction (after the reduction from PARTITION in [6], as Fig. 3.2 of the dissertation
describes it): every number a is a block of length 2a and height 4 inside a closed container.
The container's cavity is a rectangle of width W = sum(a) (two rows of length sum/2, in units of
2) and height 10, plus a parking bay of width P = 2 max(a) on its right, and a bolt (the black
bolt of the figure) of height 2 and length W + P sits in a tunnel on the right, level with the
band y = 4..6 between the rows.  The bolt can leave only to the left, through the whole band
and a tunnel in the left wall.

 - The rows are y = 0..4 and y = 6..10 (x = 0..W); the parking bay is x = W..W+P, y = 1..9.
   A block that lies in the bay, or reaches into it, necessarily meets the band y = 4..6 (the
   bay is 8 high, a block 4, and the band is in its middle).
 - Once the bolt has entered the cavity it covers the band from its left end to the right wall;
   when its left end reaches the left wall every block must lie in one of the rows, so the
   blocks in the lower row and those in the upper one split the numbers into two halves of
   equal sum (each row holds at most W / 2 = sum / 2 in the original units, and all of them
   together fill both).  Conversely, with such a split the blocks can be packed into the rows
   and the bolt slides out.
 - Blocks cannot leave (every opening is 2 high) and the container is fixed, so the assembly
   is separable exactly when the numbers can be partitioned.

Initial placement: the numbers are placed in the given order, each into the row with the
smaller sum so far (the other one if it does not fit); the last one is placed in the parking
bay, across the band, so that the bolt is blocked at first.  The order thus chooses the
initial placement (the rows must hold all but the last number).

As a module: ``assembly(numbers)`` returns the document as a dict.  Python 3 standard library
only; GPL-3.0-or-later, like the rest of tsep.
"""
import json
import sys

from rectilinear import document, dumps, geom, rect_region  # noqa: F401 (shared helper)


def assembly(numbers):
    nums = [int(a) for a in numbers]
    if len(nums) < 2 or min(nums) < 1:
        raise ValueError("need at least two positive integers")
    total = sum(nums)
    if total % 2:
        raise ValueError("the sum must be even (otherwise the numbers cannot be split)")
    W = total                 # two rows of length 2 * (total / 2)
    P = 2 * max(nums)
    L = W + P                 # bolt length
    parts = []
    rows = [0, 0]             # filled length of the lower / upper row
    blocks = []
    for k, a in enumerate(nums[:-1]):
        order = [0, 1] if rows[0] <= rows[1] else [1, 0]
        for r in order:
            if rows[r] + 2 * a <= W:
                y = 0 if r == 0 else 6
                blocks.append((a, [rows[r], y, rows[r] + 2 * a, y + 4]))
                rows[r] += 2 * a
                break
        else:
            raise ValueError("the rows cannot hold the first numbers in this order")
    a = nums[-1]
    blocks.append((a, [W, 3, W + 2 * a, 7]))      # in the parking bay, across the band
    cavity = [(0, 0, W, 10), (W, 1, W + P, 9), (-2, 4, 0, 6), (W + P, 4, W + P + L, 6)]
    parts.append(dict(name="container", fixed=True,
                      **geom([(-2, -1, W + P + L + 1, 11)], cavity)))
    parts.append({"name": "bolt", "boxes": [[W + P, 4, W + P + L, 6]]})
    for k, (a, box) in enumerate(blocks):
        parts.append({"name": "b%d_%d" % (k + 1, a), "boxes": [box]})
    half = total // 2
    reach = {0}
    for a in nums:
        reach |= {s + a for s in reach}
    ok = half in reach
    comment = ("PARTITION reduction of Fig. 3.2 a/b of the dissertation for the numbers %s "
               "(geometry designed for tsep; gen_partition.py): blocks of length 2a in a closed "
               "container with two rows of length %d and a parking bay; the bolt can leave "
               "(to the left, through the band between the rows) only when all blocks lie in "
               "the rows, i.e. iff the numbers split into two halves of sum %d: %s."
               % (" ".join(map(str, nums)), W, half,
                  "they do, separable" if ok else "they do not, not separable"))
    return document(comment, parts)


def main(argv):
    if len(argv) < 3:
        sys.stderr.write("usage: gen_partition.py A1 A2 ... An   (positive integers, even sum)\n")
        return 64
    try:
        doc = assembly(argv[1:])
    except ValueError as e:
        sys.stderr.write("gen_partition.py: %s\n" % e)
        return 64
    sys.stdout.write(dumps(doc))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
