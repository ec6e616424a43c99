#!/usr/bin/env python3
"""Generate a Towers-of-Hanoi assembly after Fig. 3.2 c (geometry designed for tsep).

    python3 gen_hanoi.py N [--free-bolt] > out.json        N >= 1 pieces

A fixed container has a closed corridor (as high as the largest piece) over three wells (the
pegs).  The N pieces are nested in the first well: ``H1`` a solid block (4 x 2), ``Hi`` for
i >= 2 an upside-down U (4i wide, 2i high, walls 2) whose cavity is exactly ``H(i-1)``.  A
piece can only be put into a well over smaller pieces (they fit in its cavity) or into an
empty well, and only the outermost piece of a well can be lifted; the corridor is a single
lane for the large pieces (small ones can wait in it or on top of each other: the rule can be
violated there).  The black bolt ``bolt`` is a bar in a shaft under the first well.

 - default (as in the experiment of Section 6.3.3, where container and bolt are fixed): the
   bolt is fixed, nothing can leave, and the reachable placements of the pieces are all
   placements in the container (not separable, a complete expansion).
 - ``--free-bolt``: the bolt is free and the corridor's ceiling has a shaft over the first
   well; the bolt can leave upwards through the first well once the pieces have been moved
   out of its way (into the other wells and the corridor): separable.

As a module: ``assembly(N, free_bolt)`` returns the document as a dict.  Python 3 standard
library only; GPL-3.0-or-later, like the rest of tsep.
"""
import json
import sys

from rectilinear import document, dumps, geom, rect_region  # noqa: F401 (shared helper)


def assembly(n, free_bolt=False):
    n = int(n)
    if n < 1:
        raise ValueError("N must be at least 1")
    W = 4 * n                       # well width
    wx = [2 + j * (W + 2) for j in range(3)]
    right = wx[2] + W + 2
    c = wx[0] + W // 2              # centre of the first well
    cav = [(2, 2 * n, right - 2, 4 * n)]            # corridor
    cav += [(x, 0, x + W, 2 * n) for x in wx]        # wells
    cav.append((c - 1, -4, c + 1, 0))                # bolt shaft
    if free_bolt:
        cav.append((c - 1, 4 * n, c + 1, 4 * n + 2))
    parts = [dict(name="container", fixed=True, **geom([(0, -5, right, 4 * n + 2)], cav))]
    bolt = {"name": "bolt", "boxes": [[c - 1, -4, c + 1, 0]]}
    if not free_bolt:
        bolt["fixed"] = True
    parts.append(bolt)
    for i in range(1, n + 1):
        outer = (c - 2 * i, 0, c + 2 * i, 2 * i)
        if i == 1:
            parts.append({"name": "H1", "boxes": [list(outer)]})
        else:
            parts.append(dict(name="H%d" % i, **geom([outer], [(c - 2 * i + 2, 0, c + 2 * i - 2, 2 * i - 2)])))
    comment = ("Towers of Hanoi after Fig. 3.2 c of the dissertation, N = %d (geometry designed for tsep; gen_hanoi.py): "
               "%d nested pieces in the first of three wells under a closed corridor; %s"
               % (n, n, "the black bolt is free and can leave upwards through the first well once the pieces are out of its way: separable."
                  if free_bolt else "container and black bolt fixed as in the experiment of Section 6.3.3: the pieces move between the wells "
                  "and the corridor but cannot leave: not separable (complete expansion of the reachable placements)."))
    return document(comment, parts)


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    flags = [a for a in argv[1:] if a.startswith("--")]
    if len(args) != 1 or any(f != "--free-bolt" for f in flags):
        sys.stderr.write("usage: gen_hanoi.py N [--free-bolt]\n")
        return 64
    try:
        doc = assembly(args[0], free_bolt=bool(flags))
    except ValueError as e:
        sys.stderr.write("gen_hanoi.py: %s\n" % e)
        return 64
    sys.stdout.write(dumps(doc))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
