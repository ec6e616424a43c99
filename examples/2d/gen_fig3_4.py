#!/usr/bin/env python3
"""Generate the nested U-shapes and latch of Fig. 3.4 (geometry designed for tsep).

    python3 gen_fig3_4.py K > out.json        K >= 1 U-shaped parts

A fixed container (unnamed in the figure: ``X``) holds K U-shaped parts ``U1`` (outermost) to
``UK``, nested in each other, all open at the top, and a latch ``L``: a bar across the top of
all of them with a tooth that hangs into the innermost U.  Each U, and the tooth, has a
clearance of 1 to the left or right in the part around it and none vertically: every floor
rests on the floor around it, every top touches the latch, and the latch touches the lips
of the container (which is open between the lips, but the opening is narrower than the
latch).  So the free placements reachable by translations are exactly

    0 <= x_U1 <= 1,  0 <= x_U(i+1) - x_Ui <= 1,  0 <= x_L - x_UK <= 1,  all y = 0,

a single convex cell with 2^(K+1) vertices (one per choice of the sign of each relative
placement, Figs. 3.4 a-c), and no part can be separated.

As a module: ``assembly(K)`` returns the document as a dict.  Python 3 standard library only;
GPL-3.0-or-later, like the rest of tsep.
"""
import json
import sys

from rectilinear import document, dumps, geom, rect_region  # noqa: F401 (shared helper)


def assembly(k):
    k = int(k)
    if k < 1:
        raise ValueError("K must be at least 1")
    W0 = 3 * k + 3            # width of the container's lower cavity
    H = k + 3                 # height of the U's tops
    parts = []
    cx0, cx1, cy0 = 0, W0, 0  # the cavity the next part sits in
    us = []
    for i in range(1, k + 1):
        outer = (cx0, cy0, cx1 - 1, H)
        cav = (cx0 + 1, cy0 + 1, cx1 - 2, H)
        us.append(dict(name="U%d" % i, **geom([outer], [cav])))
        cx0, cx1, cy0 = cav[0], cav[2], cav[1]
    tooth = (cx0, cy0, cx1 - 1, H)
    body = (0, H, W0 - 1, H + 1)
    mid = (W0 - 1) // 2
    chamber = (-1, H, W0 + k + 1, H + 1)
    opening = (mid, H + 1, mid + 2, H + 2)
    parts.append(dict(name="X", fixed=True,
                      **geom([(-2, -1, W0 + k + 2, H + 2)], [(0, 0, W0, H), chamber, opening])))
    parts += us
    parts.append(dict(name="L", **geom([body, tooth])))
    comment = ("Fig. 3.4 of the dissertation, K = %d (geometry designed for tsep; gen_fig3_4.py): "
               "a fixed container X with %d nested U-shaped parts and a latch L whose tooth hangs into the innermost U; "
               "each U and the tooth can move by 1 to the right in the part around it, none vertically, "
               "and the latch is held down by the container's lips. Not separable; the reachable placements form one "
               "convex cell with 2^%d vertices." % (k, k, k + 1))
    return document(comment, parts)


def main(argv):
    if len(argv) != 2:
        sys.stderr.write("usage: gen_fig3_4.py K   (K >= 1 U-shaped parts)\n")
        return 64
    try:
        doc = assembly(argv[1])
    except ValueError as e:
        sys.stderr.write("gen_fig3_4.py: %s\n" % e)
        return 64
    sys.stdout.write(dumps(doc))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
