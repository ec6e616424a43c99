#!/usr/bin/env python3
"""Unit tests of plan_check_3d.py, the independent exact checker of 3D tsep plans: contact,
sliding through a zero-clearance tunnel, motion into a part, a motion that passes through a part
between two free end points, a swept diagonal past a pillar, a pair that only an edge-edge cross
product separates, convex pieces and convex meshes (and the refusal of non-convex ones), rotated
copies, the final-ray rule, fixed parts, groups, velocities and tolerance; and that the plans of
examples/3d/plans/ are valid.

Run with `python3 -m unittest plan_check_3d_test` or `python3 plan_check_3d_test.py` in this
folder. Part of tsep; GPL-3.0-or-later.
"""

import glob
import json
import os
import subprocess
import sys
import tempfile
import unittest
from fractions import Fraction

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import plan_check_3d  # noqa: E402

EXAMPLES = os.path.join(HERE, "..", "..", "examples", "3d")


def box(name, x0, y0, z0, x1, y1, z1, fixed=False):
    part = {"name": name, "boxes": [[x0, y0, z0, x1, y1, z1]]}
    if fixed:
        part["fixed"] = True
    return part


def boxes(name, bs, fixed=False):
    part = {"name": name, "boxes": [list(b) for b in bs]}
    if fixed:
        part["fixed"] = True
    return part


def pieces(name, vertex_lists, fixed=False):
    part = {"name": name, "convex_pieces": [{"vertices": v} for v in vertex_lists]}
    if fixed:
        part["fixed"] = True
    return part


def assembly(*parts, tolerance=0.0):
    return {"format": "tsep-assembly", "version": 1, "dimension": 3, "tolerance": tolerance,
            "parts": list(parts)}


def result(asm, groups, steps, velocities=None, hands=None):
    """A tsep-result document: steps is a list of {part: [x, y, z]}."""
    return {"schema": "tsep-result", "schema_version": 1, "query": "sequence", "dimension": 3,
            "parts": [p["name"] for p in asm["parts"]], "verdict": "separable",
            "groups": groups,
            "plan": {"steps": [{"moves": [{"part": k, "translation": v} for k, v in s.items()]}
                               for s in steps]},
            "velocities": velocities, "hands": hands, "verified": True}


def mat_point(m, p):
    return [sum(m[r][c] * p[c] for c in range(3)) for r in range(3)]


def box_corners(b):
    return [[x, y, z] for x in (b[0], b[3]) for y in (b[1], b[4]) for z in (b[2], b[5])]


def rotate_assembly(asm, m):
    """A copy with every box part given as convex pieces mapped by the integer matrix m."""
    out = json.loads(json.dumps(asm))
    for part in out["parts"]:
        bs = part.pop("boxes")
        part["convex_pieces"] = [{"vertices": [mat_point(m, p) for p in box_corners(b)]}
                                 for b in bs]
    return out


def rotate_steps(steps, m):
    return [{k: mat_point(m, v) for k, v in s.items()} for s in steps]


# A rotation by atan(4/3) about z followed by one about x, scaled by 25: integer entries, all
# faces slanted.
ROT = [[15, -20, 0], [12, 9, -20], [16, 12, 15]]

TABLE = box("table", 0, 0, 0, 10, 10, 1, fixed=True)
BLOCK = box("block", 2, 2, 1, 4, 4, 3)
ON_TABLE = assembly(TABLE, BLOCK)
SPLIT = [["table"], ["block"]]

# A fixed frame with a closed tunnel along y, x in [4, 6], z in [1, 3]; a block filling its
# cross-section exactly.
FRAME = boxes("frame", [[0, 0, 0, 10, 10, 1], [0, 0, 3, 10, 10, 4], [0, 0, 1, 4, 10, 3],
                        [6, 0, 1, 10, 10, 3]], fixed=True)
TUNNEL = assembly(FRAME, box("peg", 4, 4, 1, 6, 6, 3))

# Two tetrahedra whose only separating axis is z = (edge of A along x) x (edge of B along y):
# A's top edge along x at z = 0, B's bottom edge along y at z = eps.
TET_A = [[-1, 0, 0], [1, 0, 0], [0, -1, -1], [0, 1, -1]]


def tet_b(eps):
    return [[0, -1, eps], [0, 1, eps], [-1, 0, 1 + eps], [1, 0, 1 + eps]]


def tet_mesh(verts):
    """A tetrahedron as a mesh with outward triangles."""
    tris = []
    for skip in range(4):
        a, b, c = [i for i in range(4) if i != skip]
        pa, pb, pc, pd = (verts[i] for i in (a, b, c, skip))
        n = plan_check_3d.cross(plan_check_3d.sub(pb, pa), plan_check_3d.sub(pc, pa))
        if plan_check_3d.dot(n, plan_check_3d.sub(pd, pa)) > 0:
            b, c = c, b
        tris.append([a, b, c])
    return {"vertices": verts, "triangles": tris}


class PlanCheck3D(unittest.TestCase):
    def ok(self, asm, res, **kw):
        self.assertIsNone(plan_check_3d.check_plan(asm, res, **kw))

    def bad(self, asm, res, *words, **kw):
        err = plan_check_3d.check_plan(asm, res, **kw)
        self.assertIsNotNone(err, "expected an invalid plan")
        for w in words:
            self.assertIn(w, err)
        return err

    # -- contact and sliding

    def test_valid_lift_and_slide(self):
        self.ok(ON_TABLE, result(ON_TABLE, SPLIT, [{"block": [0, 0, 2]}]))
        self.ok(ON_TABLE, result(ON_TABLE, SPLIT, [{"block": [20, 0, 0]}]))  # slides along
        self.ok(ON_TABLE, result(ON_TABLE, SPLIT, [{"block": [-3, 5, 1]}]))
        self.ok(ON_TABLE, result(ON_TABLE, [["table", "block"]], []))

    def test_colliding_step(self):
        self.bad(ON_TABLE, result(ON_TABLE, SPLIT, [{"block": [0, 0, -0.5]}]), "step 0",
                 '"table"', '"block"', "t = ")
        self.bad(ON_TABLE, result(ON_TABLE, SPLIT, [{"block": [20, 0, -0.001]}]), "step 0")

    def test_zero_clearance_tunnel(self):
        groups = [["frame"], ["peg"]]
        self.ok(TUNNEL, result(TUNNEL, groups, [{"peg": [0, 10, 0]}]))
        self.ok(TUNNEL, result(TUNNEL, groups, [{"peg": [0, -3, 0]}, {"peg": [0, 20, 0]}]))
        self.bad(TUNNEL, result(TUNNEL, groups, [{"peg": [0, 10, 0.5]}]), "step 0")
        self.bad(TUNNEL, result(TUNNEL, groups, [{"peg": [0.001, 10, 0]}]), "step 0")
        # Out of the tunnel (y > 10) the peg may leave upwards.
        self.ok(TUNNEL, result(TUNNEL, groups, [{"peg": [0, 6, 0]}, {"peg": [0, 0, 5]}]))
        self.bad(TUNNEL, result(TUNNEL, groups, [{"peg": [0, 5.5, 0]}, {"peg": [0, 0, 5]}]),
                 "step 1")

    def test_pass_through_between_free_end_points(self):
        asm = assembly(box("wall", 5, 0, 0, 6, 10, 10, fixed=True), box("block", 0, 4, 4, 1, 5, 5))
        self.bad(asm, result(asm, [["wall"], ["block"]], [{"block": [10, 0, 0]}]), "step 0")
        self.ok(asm, result(asm, [["wall"], ["block"]],
                            [{"block": [0, 0, 6]}, {"block": [10, 0, 0]}]))
        self.bad(asm, result(asm, [["wall"], ["block"]],
                             [{"block": [0, 0, 6]}, {"block": [10, 0, 0]}, {"block": [-8, 0, -1]}]),
                 "step 2")

    def test_diagonal_sweep_past_a_pillar(self):
        # The block [0,1]^3 moves by (4, 4, 0): [4t, 4t+1]^2 in x, y.
        clear = assembly(box("pillar", 3, 0, 0, 4, 1, 1, fixed=True), box("b", 0, 0, 0, 1, 1, 1))
        self.ok(clear, result(clear, [["pillar"], ["b"]], [{"b": [4, 4, 0]}]))
        hit = assembly(box("pillar", 1, 0, 0, 2, 1.5, 1, fixed=True), box("b", 0, 0, 0, 1, 1, 1))
        err = self.bad(hit, result(hit, [["pillar"], ["b"]], [{"b": [4, 4, 0]}]), "step 0")
        self.assertIn("t = 3/16", err)  # the middle of the overlap times (0, 3/8)

    # -- convex pieces, edge-edge axes, meshes

    def test_edge_edge_axis(self):
        for eps, valid in ((0, True), (0.25, True), (-0.125, False)):
            asm = assembly(pieces("A", [TET_A], fixed=True), pieces("B", [tet_b(eps)]))
            groups = [["A"], ["B"]]
            if not valid:
                self.bad(asm, result(asm, groups, [{"B": [0, 0, 5]}]), "initial placement")
                continue
            # B slides its bottom edge across A's top edge: never into A.
            self.ok(asm, result(asm, groups, [{"B": [3, 0, 0]}, {"B": [0, 0, 5]}]))
            self.ok(asm, result(asm, groups, [{"B": [0, -3, 0]}, {"B": [0, 0, 5]}]))
            self.ok(asm, result(asm, groups, [{"B": [0, 0, -eps]}, {"B": [0, 0, 5]}]))
            err = self.bad(asm, result(asm, groups, [{"B": [0, 0, -eps - 0.5]}]), "step 0")
            if eps == 0.25:
                self.assertIn("t = 2/3", err)  # overlap for t in (1/3, 1]: reported mid-way

    def test_sat_agrees_with_the_minkowski_difference(self):
        # Random small hulls at random integer offsets (many touch): SAT over faces and edge
        # crosses says "interiors overlap" iff 0 is strictly inside every facet plane of the
        # hull of all differences (an independent test that needs no edge axes).
        import random
        rng = random.Random(7)
        F = Fraction
        agree = {True: 0, False: 0}
        touch = 0
        for _ in range(80):
            pa = [tuple(F(rng.randint(0, 3)) for _ in range(3)) for _ in range(4)]
            pb = [tuple(F(rng.randint(0, 3)) for _ in range(3)) for _ in range(4)]
            try:
                A = plan_check_3d.hull_piece(pa, "a")
                B = plan_check_3d.hull_piece(pb, "b")
            except plan_check_3d.PlanError:
                continue  # flat
            d = tuple(F(rng.randint(-1, 1)) for _ in range(3))
            sat = plan_check_3d.overlap_times(A, B, d, plan_check_3d.ZERO3, 0) is not False
            diff = plan_check_3d.hull_piece(
                [plan_check_3d.sub(plan_check_3d.add(p, d), r) for p in A.verts for r in B.verts],
                "a - b")
            inside = all(diff.project(n)[0] < 0 < diff.project(n)[1] for n in diff.faces)
            self.assertEqual(sat, inside, (pa, pb, d))
            agree[sat] += 1
            touch += not sat and all(diff.project(n)[0] <= 0 <= diff.project(n)[1]
                                     for n in diff.faces)
        self.assertGreater(min(agree.values()), 5)
        self.assertGreater(touch, 5)  # contact without overlap: the exact boundary

    def test_hull_facets_and_edges(self):
        cube = [[x, y, z] for x in (0, 2) for y in (0, 2) for z in (0, 2)] + [[1, 1, 1], [0, 0, 0]]
        p = plan_check_3d.part_pieces(pieces("c", [cube]), "c")[0]
        self.assertEqual(sorted(p.faces), sorted(plan_check_3d.UNIT))
        self.assertEqual(sorted(p.edges), sorted(plan_check_3d.UNIT))
        octa = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]
        p = plan_check_3d.part_pieces(pieces("o", [octa]), "o")[0]
        self.assertEqual(len(p.faces), 4)
        self.assertEqual(len(p.edges), 6)
        flat = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]
        asm = assembly(pieces("f", [flat]))
        self.bad(asm, result(asm, [["f"]], []), "flat")

    def test_convex_mesh_like_pieces(self):
        for eps in (0, 0.25):
            asm = assembly({"name": "A", "fixed": True, "mesh": tet_mesh(TET_A)},
                           {"name": "B", "mesh": tet_mesh(tet_b(eps))})
            groups = [["A"], ["B"]]
            self.ok(asm, result(asm, groups, [{"B": [3, 0, 0]}, {"B": [0, 0, 5]}]))
            self.bad(asm, result(asm, groups, [{"B": [0, 0, -eps - 0.5]}]), "step 0")

    def test_non_convex_or_inward_mesh_is_unsupported(self):
        # An L-shaped prism (two unit cubes side by side and one on top of the left one) as a
        # closed outward mesh: non-convex.
        verts = [[0, 0, 0], [2, 0, 0], [2, 0, 1], [1, 0, 1], [1, 0, 2], [0, 0, 2],
                 [0, 1, 0], [2, 1, 0], [2, 1, 1], [1, 1, 1], [1, 1, 2], [0, 1, 2]]
        front = [[0, 1, 2], [0, 2, 3], [0, 3, 5], [3, 4, 5]]  # y = 0, normal -y
        back = [[6 + c, 6 + b, 6 + a] for a, b, c in front]
        sides = []
        for i in range(6):
            j = (i + 1) % 6
            sides += [[i, i + 6, j + 6], [i, j + 6, j]]
        mesh = {"vertices": verts, "triangles": front + back + sides}
        # Orientation check of the construction: the signed volume is positive.
        vol = 0
        for a, b, c in mesh["triangles"]:
            pa, pb, pc = (tuple(Fraction(x) for x in verts[k]) for k in (a, b, c))
            vol += plan_check_3d.dot(pa, plan_check_3d.cross(pb, pc))
        self.assertEqual(vol, 6 * 3)
        asm = assembly(box("far", 10, 10, 10, 11, 11, 11, fixed=True), {"name": "L", "mesh": mesh})
        err = plan_check_3d.check_plan(asm, result(asm, [["far"], ["L"]], [{"L": [0, 0, -5]}]))
        self.assertTrue(err.startswith("unsupported: non-convex mesh"), err)
        inward = tet_mesh(TET_A)
        inward["triangles"] = [[a, c, b] for a, b, c in inward["triangles"]]
        asm = assembly(box("far", 10, 10, 10, 11, 11, 11, fixed=True),
                       {"name": "t", "mesh": inward})
        err = plan_check_3d.check_plan(asm, result(asm, [["far"], ["t"]], [{"t": [0, 0, -5]}]))
        self.assertTrue(err.startswith("unsupported:"), err)
        holey = tet_mesh(TET_A)
        holey["triangles"] = holey["triangles"][:3] + [holey["triangles"][0]]
        asm = assembly({"name": "t", "mesh": holey})
        err = plan_check_3d.check_plan(asm, result(asm, [["t"]], []))
        self.assertTrue(err.startswith("unsupported:"), err)

    def test_overlapping_boxes_of_one_part(self):
        asm = assembly(TABLE, boxes("block", [[2, 2, 1, 4, 4, 3], [3, 3, 1, 5, 5, 2]]))
        self.ok(asm, result(asm, SPLIT, [{"block": [0, 0, 1]}]))
        self.bad(asm, result(asm, SPLIT, [{"block": [0, 0, -0.25]}]), "step 0")

    # -- rotated copies

    def test_rotated_tunnel_and_table(self):
        asm = rotate_assembly(TUNNEL, ROT)
        groups = [["frame"], ["peg"]]
        self.ok(asm, result(asm, groups, rotate_steps([{"peg": [0, 10, 0]}], ROT)))
        self.bad(asm, result(asm, groups, rotate_steps([{"peg": [0, 10, 0.5]}], ROT)), "step 0")
        self.bad(asm, result(asm, groups, rotate_steps([{"peg": [0, 5.5, 0]}, {"peg": [0, 0, 5]}],
                                                       ROT)), "step 1")
        self.ok(asm, result(asm, groups, rotate_steps([{"peg": [0, 6, 0]}, {"peg": [0, 0, 5]}],
                                                      ROT)))
        tab = rotate_assembly(ON_TABLE, ROT)
        self.ok(tab, result(tab, SPLIT, rotate_steps([{"block": [20, -3, 0]}], ROT)))
        self.bad(tab, result(tab, SPLIT, rotate_steps([{"block": [20, 0, -1]}], ROT)), "step 0")
        walled = rotate_assembly(assembly(TABLE, BLOCK, box("wall", 12, 0, 0, 13, 10, 5,
                                                            fixed=True)), ROT)
        self.bad(walled, result(walled, [["table", "wall"], ["block"]],
                                rotate_steps([{"block": [1, 0, 0]}], ROT)), "after the last step")
        self.ok(walled, result(walled, [["table", "wall"], ["block"]],
                               rotate_steps([{"block": [1, 0, 0]}, {"block": [0, 1, 0]}], ROT)))

    # -- the final ray

    def test_final_ray(self):
        asm = assembly(TABLE, BLOCK, box("wall", 12, 0, 0, 13, 10, 5, fixed=True))
        groups = [["table", "wall"], ["block"]]
        self.bad(asm, result(asm, groups, [{"block": [1, 0, 0]}]), "after the last step",
                 '"block"', '"wall"')
        self.ok(asm, result(asm, groups, [{"block": [0, 0, 1]}]))
        self.ok(asm, result(asm, groups, [{"block": [1, 0, 0]}, {"block": [0, 0, 1]}]))
        self.ok(asm, result(asm, groups, [{"block": [1, 0, 0]}, {"block": [0, 1, 0]}]))
        two = assembly(box("a", 0, 0, 0, 1, 1, 1), box("b", 1, 0, 0, 2, 1, 1))
        self.bad(two, result(two, [["a"], ["b"]], [{"a": [5, 5, 5], "b": [5, 5, 5]}]),
                 "do not move relative")
        self.bad(two, result(two, [["a"], ["b"]], [{"b": [5, 0, 0]}, {}]), "do not move relative")
        self.ok(two, result(two, [["a", "b"]], [{"a": [5, 5, 5], "b": [5, 5, 5]}]))
        self.ok(two, result(two, [["a"], ["b"]], [{"b": [0, 0, 1]}]))
        self.bad(two, result(two, [["a"], ["b"]], []), "no step")

    def test_final_ray_far_away(self):
        asm = assembly(box("a", 0, 0, 0, 1, 1, 1, fixed=True), box("b", 2, 0, 0, 3, 1, 1),
                       box("far", 1e6, -1, -1, 1e6 + 1, 2, 2, fixed=True))
        self.bad(asm, result(asm, [["a", "far"], ["b"]], [{"b": [1, 0, 0]}]), "after the last step")
        self.ok(asm, result(asm, [["a", "far"], ["b"]], [{"b": [1, 0, 1e-5]}]))

    # -- fixed parts, names, groups

    def test_fixed_part_moving_is_invalid(self):
        self.bad(ON_TABLE, result(ON_TABLE, SPLIT, [{"table": [0, 0, -2]}]), "fixed part",
                 '"table"')
        self.bad(ON_TABLE, result(ON_TABLE, SPLIT, [{"block": [0, 0, 2]}]), "fixed part",
                 '"block"', extra_fixed=["block"])
        self.ok(ON_TABLE, result(ON_TABLE, SPLIT, [{"table": [0, 0, 0], "block": [0, 0, 2]}]))

    def test_groups_and_names(self):
        self.bad(ON_TABLE, result(ON_TABLE, [["block"]], [{"block": [0, 0, 2]}]), "in no group")
        self.bad(ON_TABLE, result(ON_TABLE, [["table", "block"], ["block"]],
                                  [{"block": [0, 0, 2]}]), "groups 0 and 1")
        self.bad(ON_TABLE, result(ON_TABLE, SPLIT + [["chair"]], [{"block": [0, 0, 2]}]), "chair")
        self.bad(ON_TABLE, result(ON_TABLE, SPLIT + [[]], [{"block": [0, 0, 2]}]), "empty")
        self.bad(ON_TABLE, result(ON_TABLE, SPLIT, [{"chair": [0, 0, 2]}]), "chair")
        res = result(ON_TABLE, SPLIT, [{"block": [0, 0, 2]}])
        res["plan"]["steps"][0]["moves"].append({"part": "block", "translation": [0, 0, 1]})
        self.bad(ON_TABLE, res, "moved twice")
        res = result(ON_TABLE, SPLIT, [{"block": [0, 0, 2]}])
        res["parts"] = ["block", "table"]
        self.bad(ON_TABLE, res, "file order")
        res = result(ON_TABLE, SPLIT, [{"block": [0, 0, 2]}])
        res["verdict"] = "not_separable"
        self.bad(ON_TABLE, res, "no plan")
        self.bad(ON_TABLE, result(ON_TABLE, SPLIT, [{"block": [0, 2]}]), "not a 3D vector")

    def test_initial_overlap_is_invalid(self):
        asm = assembly(TABLE, box("block", 2, 2, 0.5, 4, 4, 3))
        self.bad(asm, result(asm, SPLIT, [{"block": [0, 0, 2]}]), "initial placement")
        self.assertIsNotNone(plan_check_3d.initial_overlaps(asm))
        self.assertIsNone(plan_check_3d.initial_overlaps(ON_TABLE))

    # -- velocities and hands

    def test_velocities(self):
        asm = assembly(TABLE, box("a", 0, 0, 1, 1, 1, 2), box("b", 5, 5, 1, 6, 6, 2))
        groups = [["table"], ["a"], ["b"]]
        steps = [{"a": [0, 0, 4], "b": [8, 0, 2]}]
        vel = {"table": [0, 0, 0], "a": [0, 0, 2], "b": [4, 0, 1]}
        self.ok(asm, result(asm, groups, steps, vel, 2))
        self.bad(asm, result(asm, groups, steps, vel, 1), "hands")
        self.bad(asm, result(asm, groups, steps, {"a": [0, 0, 1], "b": [4, 0, 1]}, 2), "times")
        self.bad(asm, result(asm, groups, [{"a": [0, 0, 4], "b": [-8, 0, 2]}], vel, 2),
                 "positive")
        self.bad(asm, result(asm, groups, [{"a": [1, 0, 4], "b": [8, 0, 2]}], vel, 2), "multiple")
        self.bad(asm, result(asm, groups, steps + steps, vel, 2), "expected one")

    # -- tolerance

    def test_tolerance(self):
        sunk = assembly(TABLE, box("block", 2, 2, 0.75, 4, 4, 3), tolerance=0.5)
        self.ok(sunk, result(sunk, SPLIT, [{"block": [20, 0, 0]}]))
        self.ok(sunk, result(sunk, SPLIT, [{"block": [0, 0, -0.25]}, {"block": [0, 0, 5]}]))
        self.bad(sunk, result(sunk, SPLIT, [{"block": [0, 0, -0.3]}, {"block": [0, 0, 5]}]),
                 "step 0")
        self.bad(sunk, result(sunk, SPLIT, [{"block": [20, 0, 0]}]), "initial placement",
                 tolerance=0)
        self.ok(sunk, result(sunk, SPLIT, [{"block": [20, 0, 0]}]), tolerance=0.25)
        self.bad(sunk, result(sunk, SPLIT, [{"block": [20, 0, 0]}]), tolerance=0.125)

    def test_norm_up(self):
        for n in [(1, 1, 1), (3, 4, 12), (1, Fraction(1, 3), 2), (0, 0, 1)]:
            n = tuple(Fraction(c) for c in n)
            up = plan_check_3d.norm_up(n)
            self.assertGreaterEqual(up * up, sum(c * c for c in n))
            self.assertLess(up - Fraction(2 ** -30), sum(float(c) ** 2 for c in n) ** .5)
        self.assertEqual(plan_check_3d.norm_up(tuple(map(Fraction, (3, 4, 12)))), 13)

    # -- the examples' hand-written plans

    def test_example_plans(self):
        plans = sorted(glob.glob(os.path.join(EXAMPLES, "plans", "*.plan.json")))
        for path in plans:
            name = os.path.basename(path)[:-len(".plan.json")]
            with self.subTest(example=name):
                err = plan_check_3d.check_files(os.path.join(EXAMPLES, name + ".json"), path)
                self.assertIsNone(err)

    # -- the command

    def test_command_line(self):
        with tempfile.TemporaryDirectory() as tmp:
            a = os.path.join(tmp, "a.json")
            good = os.path.join(tmp, "good.json")
            bad = os.path.join(tmp, "bad.json")
            nc = os.path.join(tmp, "nc.json")
            verts = [[0, 0, 0], [4, 0, 0], [0, 4, 0], [1, 1, 1], [0, 0, 4]]
            # A tetrahedron whose slanted face is dented in at (1, 1, 1).
            tris = [[0, 2, 1], [0, 1, 4], [0, 4, 2], [1, 2, 3], [2, 4, 3], [4, 1, 3]]
            for path, doc in ((a, ON_TABLE),
                              (good, result(ON_TABLE, SPLIT, [{"block": [0, 0, 2]}])),
                              (bad, result(ON_TABLE, SPLIT, [{"block": [0, 0, -2]}])),
                              (nc, assembly(box("x", 9, 9, 9, 10, 10, 10),
                                            {"name": "m", "mesh": {"vertices": verts,
                                                                   "triangles": tris}}))):
                with open(path, "w", encoding="utf-8") as f:
                    json.dump(doc, f)
            script = os.path.join(HERE, "plan_check_3d.py")

            def run(*args):
                return subprocess.run([sys.executable, "-B", script] + list(args),
                                      capture_output=True, text=True)
            p = run(a, good)
            self.assertEqual((p.returncode, p.stdout), (0, "ok\n"))
            p = run(a, bad)
            self.assertEqual(p.returncode, 1)
            self.assertIn("step 0", p.stdout)
            self.assertEqual(run(a, good, "--fixed", "block").returncode, 1)
            p = run(nc, good)
            self.assertEqual(p.returncode, 2, p.stdout)
            self.assertIn("unsupported", p.stdout)


if __name__ == "__main__":
    unittest.main()
