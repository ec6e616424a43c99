#!/usr/bin/env python3
"""Generate the nested interlocking parts of Fig. 6.4 f and Table 6.4 (geometry designed for tsep).

    python3 gen_fig6_4f.py K [--no-center] > out.json     K = 4 L + 1 parts (5, 9, 17, ...)

One level (5 parts) generalises Fig. 3.4 to two degrees of freedom per part: a frame ``F``
(the outermost part; no part is fixed, so tsep holds the first one still), two nested
U-shaped parts ``Ua`` (outer) and ``Ub`` open at the top, a latch ``L`` (a bar over both U's,
under the frame's lip, with a tooth that hangs into ``Ub``) and the centre rectangle ``R`` in
``Ub`` beside the tooth.  Every part has a clearance of 1 in x and in y in the part around it
(``R`` may rise by 3, or 4 with the latch raised, never above the legs of ``Ub``), so each inner part can be moved into different corners of its
surrounding part.  The frame's lip has an opening on the left as wide as the latch: the latch
would come out if it could move left by w + 1 (w the width of ``R``), but the tooth meets ``R``
after 1, and ``Ub``, ``Ua`` can only move right by 1 each.  The latch holds both U's down, and
the U's cannot leave the frame's lower cavity sideways: not separable, and only the initial
cell is reachable.

Without the centre part (``--no-center``) the tooth can move left through ``Ub``, the latch
reaches the opening and comes out (left, then up): separable by a sequence of two
translations.

Larger members of the family (Table 6.4: 5, 9 and 17 parts) replace the centre rectangle with
a copy of the entire assembly (here: the assembly is built around a smaller copy; the copy's
frame has the size of the rectangle it replaces), so K = 4 L + 1 for L levels; K = 9 has two
levels, K = 17 four.

As a module: ``assembly(K, center=True)`` returns the document as a dict.  Python 3 standard
library only; GPL-3.0-or-later, like the rest of tsep.
"""
import json
import sys

from rectilinear import document, dumps, geom, rect_region  # noqa: F401 (shared helper)


T = 2          # width of a latch tooth


def level(w, h, tag):
    """Parts of one level around an inner block [0, w] x [0, h] (local coordinates), and the
    bounding box of its frame."""
    t = T
    ub = ([(-1, -1, w + t + 3, h + 2)], [(0, 0, w + t + 2, h + 2)])
    ua = ([(-2, -2, w + t + 5, h + 2)], [(-1, -1, w + t + 4, h + 2)])
    latch = [(-2, h + 3, w + t + 5, h + 4), (w + 1, 1, w + 1 + t, h + 3)]
    op0, op1 = -w - 3, t + 4                     # opening of the frame's lip
    lower = (-2, -2, w + t + 6, h + 3)
    chamber = (op0 - 1, h + 3, w + t + 9, h + 5)
    opening = (op0, h + 5, op1, h + 6)
    box = (op0 - 2, -3, w + t + 10, h + 6)
    frame = ([box], [lower, chamber, opening])
    return [("F" + tag, frame), ("Ua" + tag, ua), ("Ub" + tag, ub), ("L" + tag, (latch, []))], box


def shift(rects, dx, dy):
    return [(a + dx, b + dy, c + dx, d + dy) for (a, b, c, d) in rects]


def assembly(k, center=True):
    k = int(k)
    if k < 5 or (k - 1) % 4:
        raise ValueError("K must be 5, 9, 13, ... (4 L + 1)")
    levels = (k - 1) // 4
    # build from the inside out: the centre rectangle, then the levels around it
    w, h = 3, 4            # h > 2: R never rises above the legs of Ub
    inner = [("R", ([(0, 0, w, h)], []))]         # parts in the coordinates of the current block
    for j in range(levels, 0, -1):
        tag = "" if levels == 1 else str(j)
        lp, box = level(w, h, tag)
        # the block [0,w]x[0,h] stays where it is; translate everything so that box starts at 0
        dx, dy = -box[0], -box[1]
        inner = [(n, (shift(s, dx, dy), shift(e, dx, dy))) for (n, (s, e)) in lp + inner]
        w, h = box[2] - box[0], box[3] - box[1]
    # order: outermost frame first (tsep holds the first part still), then by level
    parts = []
    for n, (s, e) in inner:
        if n == "R" and not center:
            continue
        if not e and len(s) == 1:
            parts.append({"name": n, "boxes": [list(s[0])]})
        else:
            parts.append(dict(name=n, **geom(s, e)))
    comment = ("Fig. 6.4 f of the dissertation, %d parts (%d level%s%s; geometry designed for tsep; gen_fig6_4f.py): "
               "nested interlocking parts, each with a clearance of 1 in x and y in the part around it: a frame, two "
               "nested U's, a latch over them whose tooth hangs into the inner U, and %s. %s"
               % (k if center else k - 1, levels, "s" if levels > 1 else "", "" if center else ", without the centre part",
                  "the centre rectangle beside the tooth; inner levels replace the centre rectangle of the level around them"
                  if center else "no centre rectangle",
                  "The centre rectangle keeps the latch from reaching the opening of the frame's lip: not separable."
                  if center else "Without the centre rectangle the latch moves left to the opening and out: separable."))
    return document(comment, parts)


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    flags = [a for a in argv[1:] if a.startswith("--")]
    if len(args) != 1 or any(f != "--no-center" for f in flags):
        sys.stderr.write("usage: gen_fig6_4f.py K [--no-center]   (K = 5, 9, 13, 17, ...)\n")
        return 64
    try:
        doc = assembly(args[0], center=not flags)
    except ValueError as e:
        sys.stderr.write("gen_fig6_4f.py: %s\n" % e)
        return 64
    sys.stdout.write(dumps(doc))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
