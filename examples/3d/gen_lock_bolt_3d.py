#!/usr/bin/env python3
"""Generate lock_bolt_3d.json and lock_bolt_3d_locked.json: the lock-and-bolt mechanism of
Fig. 1.1 / 6.8 of the dissertation, in space (geometry designed for tsep).

    python3 gen_lock_bolt_3d.py        (writes both files and plans/lock_bolt_3d.plan.json)

A fixed `housing` (the box [-2,18]x[-2,6]x[-2,8]) with three cavities: a closed channel
[0,16]x[0,4]x[0,4] along x, a pocket [8,12]x[0,4]x[4,6] above it (closed at the top and on its
sides) and a tunnel [8,12]x[4,6]x[2,4] from the channel's +y wall out through the housing's
+y face. The `lock` is a bar [0,12]x[0,4]x[0,4] in the channel (it fills its cross-section, so
it can only slide along +x, by at most 4); in lock_bolt_3d.json its top has a groove
[4,8]x[0,4]x[2,4] running across it (along y). The `bolt` [8,12]x[0,4]x[4,6] fills the
pocket and rests on the lock.

lock_bolt_3d.json: the lock slides +x by 4 (the groove comes under the bolt), the bolt drops by
2 into the groove, which is level with the tunnel, and leaves along +y through the tunnel.
Separable by a sequence of 3 translations, not by one (the bolt can only move down from its
pocket, and the downward ray ends on the channel floor); the first moving part is the lock.
The lock itself never leaves the closed channel: the groups are {housing, lock} and {bolt}.

lock_bolt_3d_locked.json: the same without the groove (the notch is missing): however far the
lock slides (0..4), its flat top stays under the bolt, so the bolt never moves; the lock's
reachable placements are a bounded segment. Not separable.

Python 3 standard library only; GPL-3.0-or-later, like the rest of tsep.
"""
import sys

sys.dont_write_bytecode = True  # no __pycache__ next to the examples or the checker

from common3d import document, emit, part, result, solid_minus  # noqa: E402

HOUSING = solid_minus([[-2, -2, -2, 18, 6, 8]],
                      [[0, 0, 0, 16, 4, 4], [8, 0, 4, 12, 4, 6], [8, 4, 2, 12, 6, 4]])
BOLT = [[8, 0, 4, 12, 4, 6]]
LOCK = solid_minus([[0, 0, 0, 12, 4, 4]], [[4, 0, 2, 8, 4, 4]])
LOCK_LOCKED = [[0, 0, 0, 12, 4, 4]]

COMMON = ("A fixed housing with a closed channel along x, a closed pocket above the channel at "
          "x = 8..12 and a tunnel from the channel out through the +y face at x = 8..12, "
          "z = 2..4. The lock (a bar filling the channel's cross-section) can only slide +x, "
          "by at most 4; the bolt fills the pocket and rests on the lock. ")


def main():
    doc = document(
        "3D lock and bolt after Fig. 1.1 / 6.8 of the dissertation (geometry designed for "
        "tsep; gen_lock_bolt_3d.py). " + COMMON + "The lock's top has a groove across it at "
        "x = 4..8, 2 deep. By construction: separable by a sequence, not by one translation: "
        "the lock slides +x by 4 (the groove comes under the bolt), the bolt drops by 2 into "
        "the groove and leaves along +y through the tunnel. The first moving part is the lock; "
        "the lock stays in the closed channel (groups {housing, lock}, {bolt}).",
        [part("housing", HOUSING, fixed=True), part("lock", LOCK), part("bolt", BOLT)])
    plan = result(doc, [["housing", "lock"], ["bolt"]],
                  [{"lock": [4, 0, 0]}, {"bolt": [0, 0, -2]}, {"bolt": [0, 10, 0]}],
                  "hand-written plan (gen_lock_bolt_3d.py), checked by "
                  "tests/tools/plan_check_3d.py")
    g = [["housing", "lock"], ["bolt"]]
    claims = [
        (g, [{"bolt": [0, 0, -1]}], ["step 0", '"bolt"']),       # onto the lock's top
        (g, [{"bolt": [0, 0, 1]}], ["step 0", '"bolt"']),        # into the pocket's ceiling
        (g, [{"bolt": [0, 1, 0]}], ["step 0"]),                  # into the pocket's wall
        (g, [{"lock": [-1, 0, 0]}], ["step 0"]),                 # the channel's end
        (g, [{"lock": [5, 0, 0]}], ["step 0"]),                  # at most 4
        (g, [{"lock": [4, 0, 0]}, {"bolt": [0, 0, -2]}, {"bolt": [0, 0, -1]}], ["step 2"]),
        (g, [{"lock": [4, 0, 0]}, {"bolt": [0, 0, -2]}], ["after the last step"]),
        ([["housing"], ["lock", "bolt"]], [{"lock": [4, 0, 0]}, {"bolt": [0, 0, -2]},
                                           {"lock": [0, 10, 0], "bolt": [0, 10, 0]}],
         ["step 2", '"lock"']),                                  # the lock cannot follow
    ]
    emit("lock_bolt_3d", doc, plan, claims)

    locked = document(
        "3D lock and bolt, locked (geometry designed for tsep; gen_lock_bolt_3d.py): as "
        "lock_bolt_3d.json without the lock's groove. " + COMMON + "By construction: not "
        "separable: the lock's flat top stays under the bolt wherever it slides (0..4), so the "
        "bolt never moves, and the lock never leaves the closed channel.",
        [part("housing", HOUSING, fixed=True), part("lock", LOCK_LOCKED), part("bolt", BOLT)])
    emit("lock_bolt_3d_locked", locked, None, [
        (g, [{"lock": [4, 0, 0]}, {"bolt": [0, 0, -2]}], ["step 1", '"bolt"']),
        (g, [{"lock": [2, 0, 0]}, {"bolt": [0, 0, -1]}], ["step 1", '"bolt"']),
        (g, [{"lock": [4, 0, 0]}, {"lock": [0, 1, 0]}], ["step 1", '"lock"']),
    ])


if __name__ == "__main__":
    main()
