#!/usr/bin/env python3
"""Unit tests of plan_check_2d.py, the independent exact checker of 2D tsep plans: contact,
sliding, motion into a part, a motion that passes through a part between two free end points,
holes, rotated copies, the final-ray rule, fixed parts, groups, velocities, tolerance and
clearance (a peg through a neck, diagonal neighbours, the axis normals of the grown square);
and of single_oracle_2d.py, the independent decision of --query single.

Run with `python3 -m unittest plan_check_2d_test` or `python3 plan_check_2d_test.py` in this
folder. Part of tsep; GPL-3.0-or-later.
"""

import json
import os
import subprocess
import sys
import tempfile
import unittest
from fractions import Fraction

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plan_check_2d  # noqa: E402
import single_oracle_2d  # noqa: E402


def box(name, x0, y0, x1, y1, fixed=False):
    part = {"name": name, "boxes": [[x0, y0, x1, y1]]}
    if fixed:
        part["fixed"] = True
    return part


def poly(name, outer, holes=(), fixed=False):
    part = {"name": name, "polygon": {"outer": outer, "holes": list(holes)}}
    if fixed:
        part["fixed"] = True
    return part


def assembly(*parts, tolerance=0.0, pairs=None):
    doc = {"format": "tsep-assembly", "version": 1, "dimension": 2, "tolerance": tolerance,
           "parts": list(parts)}
    if pairs is not None:
        doc["pairs"] = pairs
    return doc


def result(asm, groups, steps, velocities=None, hands=None):
    """A tsep-result document: steps is a list of {part: [x, y]}."""
    return {"schema": "tsep-result", "schema_version": 1, "query": "sequence", "dimension": 2,
            "parts": [p["name"] for p in asm["parts"]], "verdict": "separable",
            "groups": groups,
            "plan": {"steps": [{"moves": [{"part": k, "translation": v} for k, v in s.items()]}
                               for s in steps]},
            "velocities": velocities, "hands": hands, "verified": True}


def rotate_point(m, p):
    return [m[0][0] * p[0] + m[0][1] * p[1], m[1][0] * p[0] + m[1][1] * p[1]]


def rotate_assembly(asm, m):
    """A copy with every part given as polygons mapped by the integer matrix m."""
    out = json.loads(json.dumps(asm))
    for part in out["parts"]:
        if "boxes" in part:
            regions = [{"outer": [[b[0], b[1]], [b[2], b[1]], [b[2], b[3]], [b[0], b[3]]]}
                       for b in part.pop("boxes")]
        else:
            regions = [part.pop("polygon")]
        part["polygons"] = [{"outer": [rotate_point(m, p) for p in r["outer"]],
                             "holes": [[rotate_point(m, p) for p in h]
                                       for h in r.get("holes", [])]} for r in regions]
    return out


def rotate_steps(steps, m):
    return [{k: rotate_point(m, v) for k, v in s.items()} for s in steps]


# Rotation by atan(4/3), scaled by 5: integer coordinates stay integers, edges become slanted.
ROT = [[3, -4], [4, 3]]
ROT90 = [[0, -1], [1, 0]]

# A fixed frame with a chamber x in [-2, 2], y in [0, 4] and above it a neck x in [-1.25, 1.25],
# y in [4, 6]; the peg P [-1, 1] x [1, 3] in the chamber, 1 from the floor and the walls (and 1
# below the neck's shoulders), 0.25 narrower than the neck on each side.
NECK_FRAME = {"name": "frame", "fixed": True,
              "boxes": [[-4, -1, 4, 0], [-4, 0, -2, 4], [2, 0, 4, 4], [-4, 4, -1.25, 6],
                        [1.25, 4, 4, 6]]}
NECK = assembly(NECK_FRAME, box("P", -1, 1, 1, 3))
NECK_GROUPS = [["frame"], ["P"]]
NECK_UP = [{"P": [0, 8]}]  # up through the neck and out

TABLE = box("table", 0, 0, 10, 1, fixed=True)
BLOCK = box("block", 2, 1, 4, 3)
ON_TABLE = assembly(TABLE, BLOCK)
SPLIT = [["table"], ["block"]]


class Checker(unittest.TestCase):
    def ok(self, asm, res, **kw):
        self.assertIsNone(plan_check_2d.check_plan(asm, res, **kw))

    def bad(self, asm, res, *needles, **kw):
        error = plan_check_2d.check_plan(asm, res, **kw)
        self.assertIsNotNone(error, "the checker accepted an invalid plan")
        for needle in needles:
            self.assertIn(needle, error)
        return error

    # -- contact and sliding

    def test_slide_along_contact_is_valid(self):
        self.ok(ON_TABLE, result(ON_TABLE, SPLIT, [{"block": [20, 0]}]))
        self.ok(ON_TABLE, result(ON_TABLE, SPLIT, [{"block": [-20, 0]}]))
        self.ok(ON_TABLE, result(ON_TABLE, SPLIT, [{"block": [3, 2]}]))

    def test_slot_of_exactly_the_parts_height_is_free(self):
        # Floor and roof touch the block above and below all the way: contact, not overlap.
        asm = assembly(box("floor", 0, 0, 10, 1, fixed=True), box("roof", 3, 2, 6, 3, fixed=True),
                       box("block", 0, 1, 2, 2))
        self.ok(asm, result(asm, [["floor", "roof"], ["block"]], [{"block": [12, 0]}]))

    def test_move_into_a_part_is_invalid(self):
        error = self.bad(ON_TABLE, result(ON_TABLE, SPLIT, [{"block": [0, -0.5]}]),
                         "step 0", '"table"', '"block"')
        self.assertIn("t = ", error)

    def test_slightly_into_a_part_is_invalid(self):
        # One ulp below the table's top, at the end of a long sideways slide.
        self.bad(ON_TABLE, result(ON_TABLE, SPLIT, [{"block": [3, -2.0 ** -52]}]), "step 0")

    def test_passing_through_a_part_is_invalid_though_both_ends_are_free(self):
        asm = assembly(box("wall", 5, 0, 6, 10, fixed=True), box("block", 0, 4, 1, 5))
        res = result(asm, [["wall"], ["block"]], [{"block": [10, 0]}])
        error = self.bad(asm, res, "step 0", '"wall"', '"block"')
        # The collision is reported in the middle of the motion: t in (0.4, 0.6).
        t = error.split("t = ")[1].split()[0]
        self.assertTrue(Fraction(2, 5) < Fraction(t) < Fraction(3, 5), error)
        # Over the wall in two steps: valid.
        self.ok(asm, result(asm, [["wall"], ["block"]], [{"block": [0, 6]}, {"block": [10, 0]}]))
        # Both end points are free and the ray beyond the end is free: a check of the end
        # points and of the final ray alone would accept the first plan.
        moved = assembly(box("wall", 5, 0, 6, 10, fixed=True), box("block", 10, 4, 11, 5))
        self.ok(moved, result(moved, [["wall"], ["block"]], [{"block": [10, 0]}]))

    def test_second_step_collision_uses_the_positions_after_the_first(self):
        asm = assembly(box("wall", 5, 0, 6, 10, fixed=True), box("block", 0, 4, 1, 5))
        res = result(asm, [["wall"], ["block"]], [{"block": [10, 6]}, {"block": [0, -10]}])
        self.bad(asm, res, "step 0")
        res = result(asm, [["wall"], ["block"]], [{"block": [0, 6]}, {"block": [10, 0]},
                                                  {"block": [-8, -1]}])
        self.bad(asm, res, "step 2")

    # -- holes

    def test_part_with_a_hole(self):
        frame = poly("frame", [[0, 0], [10, 0], [10, 10], [0, 10]],
                     [[[1, 1], [1, 9], [9, 9], [9, 1]]], fixed=True)
        asm = assembly(frame, box("block", 3, 3, 5, 5))
        # Inside the hole up to its wall: valid (one group: nothing comes apart).
        self.ok(asm, result(asm, [["frame", "block"]], [{"block": [4, 4]}]))
        self.ok(asm, result(asm, [["frame", "block"]], [{"block": [-2, 0]}]))
        # Into the wall: the end [8, 10] x [3, 5] overlaps the ring.
        self.bad(asm, result(asm, [["frame", "block"]], [{"block": [5, 0]}]), "step 0")
        # Out through the wall to the outside: invalid in the middle.
        self.bad(asm, result(asm, [["frame"], ["block"]], [{"block": [20, 0]}]), "step 0")
        # Free inside the hole, but not apart: the final ray hits the inner wall.
        self.bad(asm, result(asm, [["frame"], ["block"]], [{"block": [1, 0]}]),
                 "after the last step")
        # A block in the hole's corner (CONTRACT.md section 1) touches two walls: valid start.
        corner = assembly(poly("frame", [[0, 0], [10, 0], [10, 6], [0, 6]],
                               [[[1, 1], [1, 5], [9, 5], [9, 1]]], fixed=True),
                          box("block", 1, 1, 4, 2))
        self.ok(corner, result(corner, [["frame", "block"]], [{"block": [5, 3]}]))
        self.bad(corner, result(corner, [["frame", "block"]], [{"block": [5.5, 3]}]), "step 0")

    def test_part_inside_the_hole_of_a_moving_ring(self):
        # The block sits in the hole of a moving ring: they leave together, apart from a post.
        ring = poly("ring", [[0, 0], [10, 0], [10, 10], [0, 10]],
                    [[[2, 2], [2, 8], [8, 8], [8, 2]]])
        asm = assembly(box("post", 20, 0, 21, 10, fixed=True), ring, box("block", 3, 3, 7, 7))
        groups = [["post"], ["ring", "block"]]
        self.ok(asm, result(asm, groups, [{"ring": [-5, 0], "block": [-5, 0]}]))
        self.bad(asm, result(asm, groups, [{"ring": [-5, 0], "block": [-3, 0]}]), "step 0",
                 '"ring"', '"block"')

    def test_trapezoids_cover_the_part_exactly(self):
        # The pieces' areas add up to the region's area (shoelace), holes and slants included.
        def area(ring):
            return abs(sum(Fraction(a[0]) * Fraction(b[1]) - Fraction(b[0]) * Fraction(a[1])
                           for a, b in zip(ring, ring[1:] + ring[:1]))) / 2

        outer = [[0, 0], [7, -1], [12, 3], [9, 9], [4, 6.5], [-1, 8]]
        holes = [[[1, 1], [3, 1], [2, 3]], [[6, 2], [9, 3], [8, 6], [5.5, 4]]]
        part = plan_check_2d.Part("p", False, [[plan_check_2d.read_ring(outer, "o")] +
                                               [plan_check_2d.read_ring(h, "h") for h in holes]])
        got = sum(area([list(v) for v in piece.verts]) for piece in part.pieces)
        self.assertEqual(got, area(outer) - sum(area(h) for h in holes))
        for piece in part.pieces:
            self.assertGreaterEqual(len(piece.verts), 3)

    def test_overlapping_regions_of_one_part(self):
        # Boxes of one part may overlap; only pairs of different parts are tested.
        asm = assembly(TABLE, {"name": "block", "boxes": [[2, 1, 4, 3], [3, 1, 5, 2]]})
        self.ok(asm, result(asm, SPLIT, [{"block": [0, 1]}]))
        self.bad(asm, result(asm, SPLIT, [{"block": [0, -0.25]}]), "step 0")

    # -- rotated copies

    def test_rotated_slide_and_push(self):
        for m in (ROT, ROT90):
            asm = rotate_assembly(ON_TABLE, m)
            self.ok(asm, result(asm, SPLIT, rotate_steps([{"block": [20, 0]}], m)))
            self.ok(asm, result(asm, SPLIT, rotate_steps([{"block": [-3, 1]}], m)))
            self.bad(asm, result(asm, SPLIT, rotate_steps([{"block": [20, -1]}], m)), "step 0")

    def test_rotated_pass_through(self):
        asm = assembly(box("wall", 5, 0, 6, 10, fixed=True), box("block", 0, 4, 1, 5))
        asm = rotate_assembly(asm, ROT)
        self.bad(asm, result(asm, [["wall"], ["block"]], rotate_steps([{"block": [10, 0]}], ROT)),
                 "step 0")
        self.ok(asm, result(asm, [["wall"], ["block"]],
                            rotate_steps([{"block": [0, 6]}, {"block": [10, 0]}], ROT)))

    def test_rotated_wedges_slide_along_the_slant(self):
        # two_wedges: "right" may leave up and to the left along the shared slant (4,4)-(6,1).
        asm = assembly(TABLE, poly("left", [[2, 1], [6, 1], [4, 4], [2, 4]]),
                       poly("right", [[6, 1], [8, 1], [8, 4], [4, 4]]))
        groups = [["table", "left"], ["right"]]
        self.ok(asm, result(asm, groups, [{"right": [-2, 3]}]))
        self.bad(asm, result(asm, groups, [{"right": [-2, 2.9]}]), "step 0", '"left"')
        self.bad(asm, result(asm, [["table"], ["left", "right"]], [{"left": [0, 1]}]), "step 0")
        rot = rotate_assembly(asm, ROT)
        self.ok(rot, result(rot, groups, rotate_steps([{"right": [-2, 3]}], ROT)))
        self.bad(rot, result(rot, groups, rotate_steps([{"right": [-2, 2.9]}], ROT)), "step 0")

    # -- the final ray

    def test_final_ray(self):
        asm = assembly(TABLE, BLOCK, box("wall", 12, 0, 13, 5, fixed=True))
        groups = [["table", "wall"], ["block"]]
        # The step is free, but continuing it runs into the wall.
        self.bad(asm, result(asm, groups, [{"block": [1, 0]}]), "after the last step",
                 '"block"', '"wall"')
        self.ok(asm, result(asm, groups, [{"block": [0, 1]}]))
        # Continuing an earlier step does not matter, only the last one.
        self.ok(asm, result(asm, groups, [{"block": [1, 0]}, {"block": [0, 1]}]))
        # Different groups must move relative to each other in the last step.
        two = assembly(box("a", 0, 0, 1, 1), box("b", 1, 0, 2, 1))
        self.bad(two, result(two, [["a"], ["b"]], [{"a": [5, 5], "b": [5, 5]}]),
                 "do not move relative")
        self.bad(two, result(two, [["a"], ["b"]], [{"b": [5, 0]}, {}]), "do not move relative")
        self.ok(two, result(two, [["a", "b"]], [{"a": [5, 5], "b": [5, 5]}]))
        self.ok(two, result(two, [["a"], ["b"]], [{"b": [0, 1]}]))
        # Groups without a step.
        self.bad(two, result(two, [["a"], ["b"]], []), "no step")
        self.ok(two, result(two, [["a", "b"]], []))

    def test_final_ray_far_away(self):
        # The obstacle is far beyond the end of the step along its direction.
        asm = assembly(box("a", 0, 0, 1, 1, fixed=True), box("b", 2, 0, 3, 1),
                       box("far", 1e6, -1, 1e6 + 1, 2, fixed=True))
        self.bad(asm, result(asm, [["a", "far"], ["b"]], [{"b": [1, 0]}]), "after the last step")
        self.ok(asm, result(asm, [["a", "far"], ["b"]], [{"b": [1, 1e-5]}]))

    # -- fixed parts, names, groups

    def test_fixed_part_moving_is_invalid(self):
        self.bad(ON_TABLE, result(ON_TABLE, SPLIT, [{"table": [0, -2]}]), "fixed part",
                 '"table"')
        self.bad(ON_TABLE, result(ON_TABLE, SPLIT, [{"block": [0, 2]}]), "fixed part", '"block"',
                 extra_fixed=["block"])
        # A zero translation of a fixed part is no motion.
        self.ok(ON_TABLE, result(ON_TABLE, SPLIT, [{"table": [0, 0], "block": [0, 2]}]))

    def test_groups_and_names(self):
        self.bad(ON_TABLE, result(ON_TABLE, [["block"]], [{"block": [0, 2]}]), "in no group")
        self.bad(ON_TABLE, result(ON_TABLE, [["table", "block"], ["block"]], [{"block": [0, 2]}]),
                 "groups 0 and 1")
        self.bad(ON_TABLE, result(ON_TABLE, SPLIT + [["chair"]], [{"block": [0, 2]}]), "chair")
        self.bad(ON_TABLE, result(ON_TABLE, SPLIT, [{"chair": [0, 2]}]), "chair")
        res = result(ON_TABLE, SPLIT, [{"block": [0, 2]}])
        res["plan"]["steps"][0]["moves"].append({"part": "block", "translation": [0, 1]})
        self.bad(ON_TABLE, res, "moved twice")
        res = result(ON_TABLE, SPLIT, [{"block": [0, 2]}])
        res["parts"] = ["block", "table"]
        self.bad(ON_TABLE, res, "file order")
        res = result(ON_TABLE, SPLIT, [{"block": [0, 2]}])
        res["verdict"] = "not_separable"
        self.bad(ON_TABLE, res, "no plan")

    def test_initial_overlap_is_invalid(self):
        asm = assembly(TABLE, box("block", 2, 0.5, 4, 3))
        self.bad(asm, result(asm, SPLIT, [{"block": [0, 2]}]), "initial placement")

    # -- velocities and hands

    def test_velocities(self):
        asm = assembly(TABLE, box("a", 0, 1, 1, 2), box("b", 5, 1, 6, 2))
        groups = [["table"], ["a"], ["b"]]
        steps = [{"a": [0, 4], "b": [8, 0]}]
        vel = {"table": [0, 0], "a": [0, 1], "b": [2, 0]}
        self.ok(asm, result(asm, groups, steps, vel, 2))
        self.bad(asm, result(asm, groups, steps, vel, 1), "hands")
        self.bad(asm, result(asm, groups, steps, {"table": [0, 0], "a": [0, 1], "b": [1, 0]}, 2),
                 "times")
        self.bad(asm, result(asm, groups, [{"a": [0, 4], "b": [-8, 0]}], vel, 2), "positive")
        self.bad(asm, result(asm, groups, [{"a": [1, 4], "b": [8, 0]}], vel, 2), "multiple")

    # -- tolerance

    def test_tolerance(self):
        sunk = assembly(TABLE, box("block", 2, 0.75, 4, 3), tolerance=0.5)
        self.ok(sunk, result(sunk, SPLIT, [{"block": [20, 0]}]))
        self.ok(sunk, result(sunk, SPLIT, [{"block": [0, -0.25]}, {"block": [0, 5]}]))
        self.bad(sunk, result(sunk, SPLIT, [{"block": [0, -0.3]}, {"block": [0, 5]}]), "step 0")
        self.bad(sunk, result(sunk, SPLIT, [{"block": [20, 0]}]), "initial placement",
                 tolerance=0)
        self.ok(sunk, result(sunk, SPLIT, [{"block": [20, 0]}]), tolerance=0.25)
        self.bad(sunk, result(sunk, SPLIT, [{"block": [20, 0]}]), tolerance=0.125)

    # -- clearance

    def test_clearance_neck(self):
        res = result(NECK, NECK_GROUPS, NECK_UP)
        self.ok(NECK, res)
        # 0.25: the grown neck walls end at x = -1 and 1, touching P all the way up.
        self.ok(NECK, res, clearances={("frame", "P"): 0.25})
        self.ok(NECK, res, clearances={("P", "frame"): 0.125})
        error = self.bad(NECK, res, "step 0", '"frame"', '"P"', "closer than their clearance",
                         clearances={("frame", "P"): 0.25 + 2 ** -20})
        self.assertIn("come closer than their clearance 262145/1048576", error)
        self.assertNotIn("initial placement", error)
        # P is 1 from the floor, the walls and the shoulders: clearance 1 touches the grown
        # frame (valid at the start), 1.5 does not fit.
        still = result(NECK, [["frame", "P"]], [])
        self.ok(NECK, still, clearances={("frame", "P"): 1})
        self.assertIsNone(plan_check_2d.initial_overlaps(NECK, clearances={("frame", "P"): 1}))
        self.bad(NECK, res, "step 0", clearances={("frame", "P"): 1})
        error = self.bad(NECK, still, "initial placement", '"frame"', '"P"',
                         "closer than their clearance 3/2", clearances={("frame", "P"): 1.5})
        self.assertEqual(error, plan_check_2d.initial_overlaps(
            NECK, clearances={("P", "frame"): 1.5}))
        self.bad(NECK, still, "initial placement", clearances={("frame", "P"): 1 + 2 ** -20})
        # Sideways in the chamber by 0.75 keeps 0.25 from the wall; the final ray (straight
        # up, the shoulders above) then hits the grown frame.
        side = result(NECK, NECK_GROUPS, [{"P": [0.75, 0]}])
        self.bad(NECK, side, "after the last step", "come closer than their clearance 1/4",
                 clearances={("frame", "P"): 0.25})
        side = result(NECK, NECK_GROUPS, [{"P": [0.75, 0]}, {"P": [-0.75, 0]}, {"P": [0, 8]}])
        self.ok(NECK, side, clearances={("frame", "P"): 0.25})
        self.bad(NECK, side, "step 0", "come closer than their clearance",
                 clearances={("frame", "P"): 0.25 + 2 ** -20})

    def test_clearance_pair_rules_of_the_file(self):
        res = result(NECK, NECK_GROUPS, NECK_UP)

        def with_pairs(pairs, tolerance=0.0):
            return assembly(NECK_FRAME, box("P", -1, 1, 1, 3), tolerance=tolerance, pairs=pairs)
        tight = with_pairs([{"parts": ["P", "frame"], "clearance": 0.25 + 2 ** -20}])
        self.bad(tight, res, "step 0", "closer than their clearance")
        self.ok(with_pairs([{"parts": ["frame", "P"], "clearance": 0.25}]), res)
        # The argument overrides the file's rule (0 removes it) and adds pairs.
        self.ok(tight, res, clearances={("frame", "P"): 0.25})
        self.ok(tight, res, clearances={("frame", "P"): 0})
        # A later rule of the same pair replaces an earlier one; tolerance and overlap keys of
        # the other rules are ignored.
        self.ok(with_pairs([{"parts": ["P", "frame"], "clearance": 0.5},
                            {"parts": ["frame", "P"], "clearance": 0.25}]), res)
        self.ok(with_pairs([{"parts": ["P", "frame"], "clearance": 0.5},
                            {"parts": ["frame", "P"], "tolerance": 0.1, "overlap": False}]), res)
        # The pair's tolerance is 0: the file's tolerance does not relax the clearance.
        self.bad(with_pairs([{"parts": ["P", "frame"], "clearance": 0.25 + 2 ** -20}],
                            tolerance=0.5), res, "step 0", "closer than their clearance")
        self.bad(NECK, res, "step 0", clearances={("frame", "P"): 0.25 + 2 ** -20},
                 tolerance=0.5)
        # Bad rules and arguments.
        self.bad(with_pairs([{"parts": ["P", "frame"], "clearance": -1}]), res, "pair rule 0",
                 "> 0")
        self.bad(with_pairs([{"parts": ["P", "chair"], "clearance": 1}]), res, "pair rule 0")
        self.bad(NECK, res, "chair", clearances={("P", "chair"): 1})
        self.bad(NECK, res, "clearance < 0", clearances={("P", "frame"): -1})

    def test_clearance_of_diagonal_neighbours(self):
        # Two unit squares 0.5 apart along each axis, neighbours only diagonally (Euclidean
        # distance 0.5 sqrt 2 ~ 0.71): the clearance is an L-infinity distance, so 0.5 touches
        # (B grown by [-0.5, 0.5]^2 has its corner at (1, 1)) and 0.5 + 2**-20 does not fit.
        asm = assembly(box("A", 0, 0, 1, 1), box("B", 1.5, 1.5, 2.5, 2.5))
        still = result(asm, [["A", "B"]], [])
        self.ok(asm, still, clearances={("A", "B"): 0.5})
        self.assertIsNone(plan_check_2d.initial_overlaps(asm, clearances={("A", "B"): 0.5}))
        self.bad(asm, still, "initial placement", '"A"', '"B"', "closer than their clearance",
                 clearances={("A", "B"): 0.5 + 2 ** -20})
        self.assertIn("closer than their clearance", plan_check_2d.initial_overlaps(
            asm, clearances={("B", "A"): 0.6}))
        # Moving B away along x, the grown pieces slide along each other's corner: the pair
        # comes apart without coming closer.
        self.ok(asm, result(asm, [["A"], ["B"]], [{"B": [5, 0]}]), clearances={("A", "B"): 0.5})
        self.bad(asm, result(asm, [["A"], ["B"]], [{"B": [-0.25, -0.25]}]), "step 0",
                 clearances={("A", "B"): 0.5})

    def test_clearance_needs_the_axis_normals(self):
        # Diamonds |x| + |y| <= 1 centred at (0, 0) and (0, 2.5): their tips are 0.5 apart
        # along y, and no two points are closer in L-infinity (B - A is the diamond of radius
        # 2 around (0, 2.5), whose lowest point (0, 0.5) is nearest to the origin). The
        # trapezoids (triangles cut at x = 0) have edge normals (1, 1), (1, -1) and (1, 0).
        # With the clearance 0.5 those do not separate the grown pieces: along (1, 1) the
        # supports are [-1, 1] and [1.5, 3.5], widened by 0.5 |(1, 1)|_1 = 1: they overlap
        # (only c <= 0.25 separates there), and along (1, 0) they always overlap. Only the
        # square's normal (0, 1) separates: [-1, 1] and [1.5 - 0.5, 3.5 + 0.5] touch at 1.
        a = poly("A", [[1, 0], [0, 1], [-1, 0], [0, -1]])
        b = poly("B", [[1, 2.5], [0, 3.5], [-1, 2.5], [0, 1.5]])
        asm = assembly(a, b)
        still = result(asm, [["A", "B"]], [])
        self.ok(asm, still, clearances={("A", "B"): 0.5})
        self.bad(asm, still, "initial placement", "closer than their clearance",
                 clearances={("A", "B"): 0.5 + 2 ** -20})
        # The pieces' own axes alone would reject the valid clearance 0.5.
        parts = plan_check_2d.read_assembly(asm)[0]
        c, zero = Fraction(1, 2), (Fraction(0), Fraction(0))
        for T in parts[0].pieces:
            for U in parts[1].pieces:
                self.assertIs(plan_check_2d.overlap_times(T, U, zero, zero, 0, c), False)
        for T in parts[0].pieces:
            for U in parts[1].pieces:
                own = [n for n in T.axes + U.axes
                       if T.project(n)[1] <= U.project(n)[0] - c * (abs(n[0]) + abs(n[1])) or
                       U.project(n)[1] + c * (abs(n[0]) + abs(n[1])) <= T.project(n)[0]]
                self.assertEqual(own, [])
        # Rotated by 90 degrees (tips 0.5 apart along x) the same.
        rot = rotate_assembly(asm, ROT90)
        self.ok(rot, still, clearances={("A", "B"): 0.5})
        self.bad(rot, still, "initial placement", clearances={("A", "B"): 0.5 + 2 ** -20})

    def test_norm_up(self):
        for n in [(Fraction(1), Fraction(1)), (Fraction(3), Fraction(4)),
                  (Fraction(1), Fraction(1, 3)), (Fraction(0), Fraction(1))]:
            up = plan_check_2d.norm_up(n)
            self.assertGreaterEqual(up * up, n[0] ** 2 + n[1] ** 2)
            self.assertLess(up - Fraction(2 ** -30), (float(n[0]) ** 2 + float(n[1]) ** 2) ** .5)
        self.assertEqual(plan_check_2d.norm_up((Fraction(3), Fraction(4))), 5)

    # -- the command

    def test_command_line(self):
        with tempfile.TemporaryDirectory() as tmp:
            a = os.path.join(tmp, "a.json")
            good = os.path.join(tmp, "good.json")
            bad = os.path.join(tmp, "bad.json")
            for path, doc in ((a, ON_TABLE),
                              (good, result(ON_TABLE, SPLIT, [{"block": [0, 2]}])),
                              (bad, result(ON_TABLE, SPLIT, [{"block": [0, -2]}]))):
                with open(path, "w", encoding="utf-8") as f:
                    json.dump(doc, f)
            script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "plan_check_2d.py")
            p = subprocess.run([sys.executable, "-B", script, a, good], capture_output=True,
                               text=True)
            self.assertEqual((p.returncode, p.stdout), (0, "ok\n"))
            p = subprocess.run([sys.executable, "-B", script, a, bad], capture_output=True,
                               text=True)
            self.assertEqual(p.returncode, 1)
            self.assertIn("step 0", p.stdout)
            p = subprocess.run([sys.executable, "-B", script, a, good, "--fixed", "block"],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 1)

    def test_command_line_clearance(self):
        with tempfile.TemporaryDirectory() as tmp:
            a = os.path.join(tmp, "a.json")
            r = os.path.join(tmp, "r.json")
            for path, doc in ((a, NECK), (r, result(NECK, NECK_GROUPS, NECK_UP))):
                with open(path, "w", encoding="utf-8") as f:
                    json.dump(doc, f)
            script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "plan_check_2d.py")

            def run(*args):
                return subprocess.run([sys.executable, "-B", script, a, r] + list(args),
                                      capture_output=True, text=True)
            p = run("--clearance", "frame:P=0.25")
            self.assertEqual((p.returncode, p.stdout), (0, "ok\n"))
            p = run("--clearance", "P:frame=0.2500001")
            self.assertEqual(p.returncode, 1)
            self.assertIn("closer than their clearance", p.stdout)
            # The last one given counts.
            self.assertEqual(run("--clearance", "P:frame=1.5", "--clearance",
                                 "frame:P=0.25").returncode, 0)
            p = run("--clearance", "frame:P=1.5")
            self.assertEqual(p.returncode, 1)
            self.assertIn("initial placement", p.stdout)
            self.assertEqual(run("--clearance", "frame=1").returncode, 2)  # argparse: usage


class SingleOracle(unittest.TestCase):
    """single_oracle_2d.py, the independent decision of --query single used by
    invariance_test.py: known answers, and its plans pass the checker."""

    def decide(self, asm, want):
        ok, d, moving = single_oracle_2d.decide_single(asm)
        self.assertEqual(ok, want)
        if ok:
            names = [p["name"] for p in asm["parts"]]
            rest = [n for n in names if n not in moving]
            res = result(asm, [moving, rest], [{n: [float(d[0]), float(d[1])] for n in moving}])
            self.assertIsNone(plan_check_2d.check_plan(asm, res))

    def test_known_answers(self):
        self.decide(ON_TABLE, True)
        frame = poly("frame", [[0, 0], [10, 0], [10, 10], [0, 10]],
                     [[[1, 1], [1, 9], [9, 9], [9, 1]]], fixed=True)
        self.decide(assembly(frame, box("block", 3, 3, 5, 5)), False)
        u = poly("frame", [[0, 0], [10, 0], [10, 10], [9, 10], [9, 1], [1, 1], [1, 10], [0, 10]],
                 fixed=True)
        self.decide(assembly(u, box("low", 1, 1, 9, 3), box("high", 1, 3, 9, 5)), True)
        # two_hands (examples/2d): only the two hands together separate it.
        f = {"name": "F", "fixed": True,
             "boxes": [[-1, -1, 10, 0], [-1, 0, 0, 9], [0, 2, 1, 9], [2.5, 2, 10, 9]]}
        a = poly("A", [[1, 2], [2.5, 1.25], [2.125, 2], [2.5, 2], [2.5, 8], [1, 8]])
        b = poly("B", [[0, 0], [6, 0], [6, 2], [2.125, 2], [2.5, 1.25], [1, 2], [0, 2]])
        self.decide(assembly(f, a, b), False)
        # Without the fixed frame's slot walls, B slides out to the right.
        self.decide(assembly(box("F", -1, -1, 10, 0, fixed=True), a, b), True)

    def test_no_fixed_part_and_complements(self):
        # A peg in a closed ring, nothing fixed: the ring and the peg stay together, but the
        # far block separates from both.
        ring = poly("ring", [[0, 0], [6, 0], [6, 6], [0, 6]], [[[1, 1], [1, 5], [5, 5], [5, 1]]])
        self.decide(assembly(ring, box("peg", 2, 2, 4, 4)), False)
        self.decide(assembly(ring, box("peg", 2, 2, 4, 4), box("far", 10, 0, 11, 1)), True)
        # Fixed part in the middle of a closed frame that is free: the frame goes (with the
        # inner block staying), i.e. the complement of the fixed part's closure moves.
        self.decide(assembly(ring, box("peg", 2, 2, 4, 4, fixed=True)), False)
        self.decide(assembly(box("base", 0, -1, 6, 0, fixed=True), ring, box("peg", 2, 2, 4, 4)),
                    True)


if __name__ == "__main__":
    unittest.main()
