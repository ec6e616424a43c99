#!/usr/bin/env python3
"""Unit tests of plan_check_3d.py, the independent exact checker of 3D tsep plans: contact,
sliding through a zero-clearance tunnel, motion into a part, a motion that passes through a part
between two free end points, a swept diagonal past a pillar, a pair that only an edge-edge cross
product separates, convex pieces and convex meshes (and the refusal of non-convex ones), rotated
copies, the final-ray rule, fixed parts, groups, velocities, tolerance and clearance (a peg
through a neck, diagonal neighbours, octahedra that only an edge x axis cross product of the
grown pair separates, agreement with the Minkowski difference); and that the plans of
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


def assembly(*parts, tolerance=0.0, pairs=None):
    doc = {"format": "tsep-assembly", "version": 1, "dimension": 3, "tolerance": tolerance,
           "parts": list(parts)}
    if pairs is not None:
        doc["pairs"] = pairs
    return doc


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

# A fixed frame with a chamber [-2, 2]^2 x [0, 4] and above it a square neck [-1.25, 1.25]^2 x
# [4, 6]; the peg P [-1, 1]^2 x [1, 3] in the chamber, 1 from the floor and the walls (and 1
# below the neck's shoulders), 0.25 narrower than the neck on each side.
NECK_FRAME = boxes("frame", [[-4, -4, -1, 4, 4, 0], [-4, -4, 0, -2, 4, 4], [2, -4, 0, 4, 4, 4],
                             [-2, -4, 0, 2, -2, 4], [-2, 2, 0, 2, 4, 4],
                             [-4, -4, 4, -1.25, 4, 6], [1.25, -4, 4, 4, 4, 6],
                             [-1.25, -4, 4, 1.25, -1.25, 6], [-1.25, 1.25, 4, 1.25, 4, 6]],
                   fixed=True)
NECK = assembly(NECK_FRAME, box("P", -1, -1, 1, 1, 1, 3))
NECK_GROUPS = [["frame"], ["P"]]
NECK_UP = [{"P": [0, 0, 8]}]  # up through the neck and out

# The octahedron |x| + |y| + |z| <= 1 around a centre.
OCTA = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]]


def octahedron(name, centre, fixed=False):
    return pieces(name, [[[v[k] + centre[k] for k in range(3)] for v in OCTA]], fixed)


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

    # -- clearance

    def test_clearance_neck(self):
        res = result(NECK, NECK_GROUPS, NECK_UP)
        self.ok(NECK, res)
        # 0.25: the grown neck walls end at x, y = -1 and 1, touching P all the way up.
        self.ok(NECK, res, clearances={("frame", "P"): 0.25})
        self.ok(NECK, res, clearances={("P", "frame"): 0.125})
        err = self.bad(NECK, res, "step 0", '"frame"', '"P"', "closer than their clearance",
                       clearances={("frame", "P"): 0.25 + 2 ** -20})
        self.assertIn("come closer than their clearance 262145/1048576", err)
        self.assertNotIn("initial placement", err)
        # P is 1 from the floor, the walls and the shoulders: clearance 1 touches the grown
        # frame (valid at the start), 1.5 does not fit.
        still = result(NECK, [["frame", "P"]], [])
        self.ok(NECK, still, clearances={("frame", "P"): 1})
        self.assertIsNone(plan_check_3d.initial_overlaps(NECK, clearances={("frame", "P"): 1}))
        self.bad(NECK, res, "step 0", clearances={("frame", "P"): 1})
        err = self.bad(NECK, still, "initial placement", '"frame"', '"P"',
                       "closer than their clearance 3/2", clearances={("frame", "P"): 1.5})
        self.assertEqual(err, plan_check_3d.initial_overlaps(
            NECK, clearances={("P", "frame"): 1.5}))
        self.bad(NECK, still, "initial placement", clearances={("frame", "P"): 1 + 2 ** -20})
        # Sideways by 0.75 keeps 0.25 from the wall; the final ray (up, under the shoulder)
        # then hits the grown frame.
        side = result(NECK, NECK_GROUPS, [{"P": [0, 0.75, 0]}])
        self.bad(NECK, side, "after the last step", "come closer than their clearance 1/4",
                 clearances={("frame", "P"): 0.25})
        side = result(NECK, NECK_GROUPS, [{"P": [0, 0.75, 0]}, {"P": [0, -0.75, 0]},
                                          {"P": [0, 0, 8]}])
        self.ok(NECK, side, clearances={("frame", "P"): 0.25})
        self.bad(NECK, side, "step 0", "come closer than their clearance",
                 clearances={("frame", "P"): 0.25 + 2 ** -20})

    def test_clearance_pair_rules_of_the_file(self):
        res = result(NECK, NECK_GROUPS, NECK_UP)

        def with_pairs(pairs, tolerance=0.0):
            return assembly(NECK_FRAME, box("P", -1, -1, 1, 1, 1, 3), tolerance=tolerance,
                            pairs=pairs)
        tight = with_pairs([{"parts": ["P", "frame"], "clearance": 0.25 + 2 ** -20}])
        self.bad(tight, res, "step 0", "closer than their clearance")
        self.ok(with_pairs([{"parts": ["frame", "P"], "clearance": 0.25}]), res)
        self.ok(tight, res, clearances={("frame", "P"): 0.25})  # the argument overrides
        self.ok(tight, res, clearances={("P", "frame"): 0})
        # A later rule of the same pair replaces an earlier one.
        self.ok(with_pairs([{"parts": ["P", "frame"], "clearance": 0.5},
                            {"parts": ["frame", "P"], "tolerance": 0.1}]), res)
        # The pair's tolerance is 0: the file's tolerance does not relax the clearance.
        self.bad(with_pairs([{"parts": ["P", "frame"], "clearance": 0.25 + 2 ** -20}],
                            tolerance=0.5), res, "step 0", "closer than their clearance")
        self.bad(with_pairs([{"parts": ["P", "frame"], "clearance": 0}]), res, "pair rule 0")
        self.bad(with_pairs([{"parts": ["P", "P"], "clearance": 1}]), res, "pair rule 0")
        self.bad(NECK, res, "chair", clearances={("chair", "P"): 1})

    def test_clearance_of_diagonal_neighbours(self):
        # Unit cubes 0.5 apart along each axis, neighbours only across a corner: the clearance
        # is an L-infinity distance, so 0.5 touches and 0.5 + 2**-20 does not fit.
        asm = assembly(box("A", 0, 0, 0, 1, 1, 1), box("B", 1.5, 1.5, 1.5, 2.5, 2.5, 2.5))
        still = result(asm, [["A", "B"]], [])
        self.ok(asm, still, clearances={("A", "B"): 0.5})
        self.bad(asm, still, "initial placement", "closer than their clearance",
                 clearances={("B", "A"): 0.5 + 2 ** -20})

    def test_clearance_needs_the_edge_axis_cross_products(self):
        # Octahedra |x| + |y| + |z| <= 1 around (0, 0, 0) (A) and p = (1.5, 1.5, 0) (B). B - A
        # is the octahedron of radius 2 around p, whose support along n is n.p + 2 |n|_inf;
        # the L-infinity distance of A and B is 0.5: |m|_inf >= (m.x + m.y) / 2 >= (3 - 2) / 2
        # for every m in B - A, reached at m = (0.5, 0.5, 0). So clearance 0.5 touches and
        # 0.5 + 2**-20 does not fit. Along an axis n, B grown by [-c, c]^3 is apart from A iff
        # n.p >= 2 |n|_inf + c |n|_1 (n.p >= 0). The axes without the cube's edges are the
        # octahedra's face normals (1, +-1, +-1) and their edge crosses (the coordinate axes):
        # (1, 1, 1) and (1, 1, -1) need 3 >= 2 + 3c (c <= 1/3), (1, -1, +-1) have n.p = 0, x and
        # y need 1.5 >= 2 + c, z has n.p = 0: at c = 0.5 none of them separates, and they would
        # wrongly report an overlap (a missing axis can only make the check reject: each axis
        # is a valid test on its own). The separating axis is (1, 1, 0) = (edge (1, -1, 0) of
        # B) x z: 3 >= 2 + 2c, equality at c = 0.5.
        asm = assembly(octahedron("A", [0, 0, 0], fixed=True), octahedron("B", [1.5, 1.5, 0]))
        groups = [["A"], ["B"]]
        half = {("A", "B"): 0.5}
        more = {("A", "B"): 0.5 + 2 ** -20}
        self.ok(asm, result(asm, [["A", "B"]], []), clearances=half)
        self.ok(asm, result(asm, groups, [{"B": [5, 5, 0]}]), clearances=half)
        self.bad(asm, result(asm, [["A", "B"]], []), "initial placement",
                 "closer than their clearance", clearances=more)
        # B slides along the grown facet of normal (1, 1, 0) (n.p stays 3), then leaves.
        self.ok(asm, result(asm, groups, [{"B": [3, -3, 0]}, {"B": [0, 0, 5]}]),
                clearances=half)
        self.ok(asm, result(asm, groups, [{"B": [-1, 1, 7]}]), clearances=half)
        closer = result(asm, [["A", "B"]], [{"B": [-0.25, -0.25, 0]}])
        self.bad(asm, closer, "step 0", "come closer than their clearance 1/2", clearances=half)
        self.ok(asm, closer)  # without a clearance: apart along (1, 1, 1), 2.5 > 2
        # The old candidate axes alone would reject clearance 0.5; the grown pair's add (1, 1, 0).
        T = plan_check_3d.part_pieces(asm["parts"][0], "A")[0]
        U = plan_check_3d.part_pieces(asm["parts"][1], "B")[0]
        c = Fraction(1, 2)

        def apart(n):
            s = c * sum(abs(x) for x in n)
            return T.project(n)[1] <= U.project(n)[0] - s or \
                U.project(n)[1] + s <= T.project(n)[0]
        old = plan_check_3d.pair_axes(T, U) + list(plan_check_3d.UNIT)
        self.assertEqual([n for n in old if apart(n)], [])
        one = Fraction(1)
        self.assertEqual([n for n in plan_check_3d.pair_axes(T, U, True) if apart(n)],
                         [(one, one, Fraction(0))])
        self.assertIs(plan_check_3d.overlap_times(T, U, plan_check_3d.ZERO3, plan_check_3d.ZERO3,
                                                  0, c), False)

    def test_clearance_agrees_with_the_minkowski_difference(self):
        # Random tetrahedra T, U at random offsets d, apart: their L-infinity gap g (the largest
        # separation along a candidate axis n of the grown pair, divided by |n|_1). With c = g
        # the grown pieces touch, with g + 2**-20 they overlap; independently: T + d and
        # U + [-c, c]^3 overlap iff the hull of (T + d) - U (brute-force facets) overlaps the
        # cube [-c, c]^3 (c = -c). Some cases need an edge x axis cross product.
        import random
        rng = random.Random(5)
        F = Fraction
        Z = plan_check_3d.ZERO3

        def gap(T, U, d, axes):
            return max(max(U.project(n)[0] - T.project(n)[1] - plan_check_3d.dot(n, d),
                           T.project(n)[0] + plan_check_3d.dot(n, d) - U.project(n)[1]) /
                       sum(abs(x) for x in n) for n in axes)
        cases = needs_cross = 0
        for _ in range(60):
            pa = [tuple(F(rng.randint(0, 4)) for _ in range(3)) for _ in range(4)]
            pb = [tuple(F(rng.randint(0, 4)) for _ in range(3)) for _ in range(4)]
            try:
                T = plan_check_3d.hull_piece(pa, "a")
                U = plan_check_3d.hull_piece(pb, "b")
            except plan_check_3d.PlanError:
                continue  # flat
            d = tuple(F(rng.randint(-5, 5)) for _ in range(3))
            g = gap(T, U, d, plan_check_3d.pair_axes(T, U, True))
            if g <= 0:
                continue  # the pieces touch or overlap
            diff = plan_check_3d.hull_piece(
                [plan_check_3d.sub(plan_check_3d.add(p, d), r) for p in T.verts for r in U.verts],
                "a - b")
            for c, overlap in ((g, False), (g + F(1, 2 ** 20), True)):
                cube = plan_check_3d.box_piece([-c, -c, -c, c, c, c], "cube")
                self.assertEqual(plan_check_3d.overlap_times(diff, cube, Z, Z, 0) is not False,
                                 overlap, (pa, pb, d, c))
                self.assertEqual(plan_check_3d.overlap_times(T, U, d, Z, 0, c) is not False,
                                 overlap, (pa, pb, d, c))
            cases += 1
            old_axes = plan_check_3d.pair_axes(T, U) + list(plan_check_3d.UNIT)
            needs_cross += gap(T, U, d, old_axes) < g
        self.assertGreater(cases, 30)
        self.assertGreater(needs_cross, 4)  # 8 of 42 with this seed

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

    def test_command_line_clearance(self):
        with tempfile.TemporaryDirectory() as tmp:
            a = os.path.join(tmp, "a.json")
            r = os.path.join(tmp, "r.json")
            for path, doc in ((a, NECK), (r, result(NECK, NECK_GROUPS, NECK_UP))):
                with open(path, "w", encoding="utf-8") as f:
                    json.dump(doc, f)
            script = os.path.join(HERE, "plan_check_3d.py")

            def run(*args):
                return subprocess.run([sys.executable, "-B", script, a, r] + list(args),
                                      capture_output=True, text=True)
            p = run("--clearance", "frame:P=0.25")
            self.assertEqual((p.returncode, p.stdout), (0, "ok\n"))
            p = run("--clearance", "P:frame=0.2500001")
            self.assertEqual(p.returncode, 1)
            self.assertIn("closer than their clearance", p.stdout)
            p = run("--clearance", "frame:P=1.5")
            self.assertEqual(p.returncode, 1)
            self.assertIn("initial placement", p.stdout)
            self.assertEqual(run("--clearance", "frame:P").returncode, 2)  # argparse: usage


if __name__ == "__main__":
    unittest.main()
