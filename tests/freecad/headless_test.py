"""Headless tests of the FreeCAD workbench (run by FreeCADCmd: tests/freecad/run.sh): documents
built from Part primitives and from a STEP import, analysed through freecad.tsep.analyze; every
verdict checked with its plan, and compared with the command on the same geometry where there
is a file. FreeCADCmd exits 0 on an uncaught exception: the outcome is the exit code of
os._exit, and a line per test."""
import json
import os
import subprocess
import sys
import tempfile
import traceback

import FreeCAD
import Part

import freecad.tsep as ftsep
from freecad.tsep import api

ROOT = os.environ["TSEP_SOURCE_DIR"]
CLI = os.environ.get("TSEP_CLI")
failures = []


def check(cond, message):
    if not cond:
        raise AssertionError(message)


def new_doc(name):
    doc = FreeCAD.newDocument(name)
    FreeCAD.setActiveDocument(doc.Name)
    return doc


def feature(doc, label, shape):
    obj = doc.addObject("Part::Feature", label)
    obj.Label = label
    obj.Shape = shape
    return obj


def plate_and_pin_in_container(doc, rotation):
    """A plate with a through hole and a pin in it, both in an App::Part placed at (100, 0, 0)
    with the given rotation: (container, plate, pin)."""
    container = doc.addObject("App::Part", "Assembly")
    plate = feature(doc, "plate", Part.makeBox(40, 40, 5).cut(
        Part.makeCylinder(4, 7, FreeCAD.Vector(20, 20, -1))))
    pin = feature(doc, "pin", Part.makeCylinder(4, 25, FreeCAD.Vector(20, 20, -10)))
    container.addObject(plate)
    container.addObject(pin)
    container.Placement = FreeCAD.Placement(FreeCAD.Vector(100, 0, 0), rotation)
    doc.recompute()
    return container, plate, pin


def moves_of(doc):
    return [m for step in api.plan_steps(doc) for m in step]


def test_peg_in_blind_hole():
    # The peg stands in a blind hole with zero clearance: it comes out upwards only.
    doc = new_doc("blind")
    block = Part.makeBox(40, 40, 20).cut(
        Part.makeCylinder(5, 11, FreeCAD.Vector(20, 20, 10)))
    feature(doc, "block", block)
    feature(doc, "peg", Part.makeCylinder(5, 30, FreeCAD.Vector(20, 20, 10)))
    doc.recompute()
    r = ftsep.analyze(query="single")
    check(r["verdict"] == "separable", r["verdict"])
    check(r["parts"] == ["block", "peg"], r["parts"])
    (move,) = moves_of(r)
    t = move["translation"]
    # Held: the block (the first part); the peg moves straight up.
    check(move["part"] == "peg" and t[0] == 0 and t[1] == 0 and t[2] > 0, move)
    check(r["verified"], "plan not verified")
    # Held as fixed explicitly, the peg again; with the peg fixed, the block goes down.
    r = ftsep.analyze(query="single", fixed=[doc.getObject("peg")])
    (move,) = moves_of(r)
    check(move["part"] == "block" and move["translation"][2] < 0, move)
    FreeCAD.closeDocument(doc.Name)


def test_peg_through_plate_in_a_container():
    # A plate with a through hole and a pin, both inside an App::Part moved by (100, 0, 0):
    # placements are composed, and the pin leaves along the hole's axis (either way).
    doc = new_doc("through")
    container, plate, pin = plate_and_pin_in_container(doc, FreeCAD.Rotation())
    model = api.collect(None, doc)
    check(model.names() == ["plate", "pin"], model.names())
    box = model.parts[1].solid.BoundBox
    check(abs(box.XMin - 116) < 1e-6, f"the container's placement is missing: {box}")
    r = ftsep.analyze(query="disassemble")
    check(r["verdict"] == "separable", r["verdict"])
    (move,) = moves_of(r)
    t = move["translation"]
    check(move["part"] == "pin" and t[0] == 0 and t[1] == 0 and t[2] != 0, move)
    # Selecting the container gives the same parts.
    check(api.collect([container], doc).names() == ["plate", "pin"], "container selection")
    FreeCAD.closeDocument(doc.Name)


def test_three_boxes_one_order():
    # A cup (fixed) holding a slab, a bar lying across its rim: the slab can rise only 3 before
    # it meets the bar, so the bar must move before the slab comes out.
    doc = new_doc("boxes")
    cup = Part.makeBox(10, 10, 6).cut(Part.makeBox(8, 8, 6, FreeCAD.Vector(1, 1, 1)))
    feature(doc, "cup", cup)
    feature(doc, "slab", Part.makeBox(8, 8, 2, FreeCAD.Vector(1, 1, 1)))
    feature(doc, "bar", Part.makeBox(10, 2, 1, FreeCAD.Vector(0, 4, 6)))
    doc.recompute()
    r = ftsep.analyze(query="disassemble", fixed=["cup"])
    check(r["verdict"] == "separable", r["verdict"])
    # Replayed: before the bar's first move the slab has risen at most 3.
    slab_z, bar_moved = 0.0, False
    for m in moves_of(r):
        if m["part"] == "bar":
            bar_moved = True
        elif m["part"] == "slab":
            slab_z += m["translation"][2]
            check(bar_moved or slab_z <= 3 + 1e-9, f"the slab passed the bar: {moves_of(r)}")
    check(bar_moved and slab_z > 3, moves_of(r))
    after = api.offsets_after(r)
    check(after["cup"] == (0.0, 0.0, 0.0), after)
    # The same geometry exported as STEP and checked by the command: the same verdict and the
    # same plan (the tessellations differ; the answer does not).
    if CLI:
        import Import
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "cup.step")
            Import.export([doc.getObject(n) for n in ("cup", "slab", "bar")], path)
            p = subprocess.run([CLI, "check", path, "--json", "--fixed", "cup"],
                               capture_output=True, text=True)
            want = json.loads(p.stdout)
        check(want["verdict"] == r["verdict"], f"command: {want['verdict']}")
        got_moves = [(m["part"], m["translation"]) for m in moves_of(r)]
        want_moves = [(m["part"], m["translation"]) for m in moves_of(want)]
        check(got_moves == want_moves, f"{got_moves} vs the command's {want_moves}")
    # Without the bar the slab comes straight out.
    r = ftsep.analyze([doc.getObject("cup"), doc.getObject("slab")], query="single",
                      fixed=["cup"])
    (move,) = moves_of(r)
    check(move["part"] == "slab" and move["translation"][:2] == [0, 0], move)
    FreeCAD.closeDocument(doc.Name)


def test_removability_and_the_stuck_group():
    # Two cubes stacked in a tube closed at both ends, a third cube outside on the tube: the
    # outer cube comes off upwards, the inner ones are blocked by the tube and each other.
    doc = new_doc("tube")
    tube = Part.makeBox(3, 3, 6).cut(Part.makeBox(1, 1, 4, FreeCAD.Vector(1, 1, 1)))
    feature(doc, "tube", tube)
    feature(doc, "low", Part.makeBox(1, 1, 2, FreeCAD.Vector(1, 1, 1)))
    feature(doc, "high", Part.makeBox(1, 1, 2, FreeCAD.Vector(1, 1, 3)))
    feature(doc, "lid", Part.makeBox(3, 3, 1, FreeCAD.Vector(0, 0, 6)))
    doc.recompute()
    model = api.collect(None, doc)
    rem = api.removability(model)
    check(rem["lid"]["removable"] is True, rem["lid"])
    t = rem["lid"]["translation"]
    check(t[2] >= 0 and any(c != 0 for c in t), f"the lid goes into the tube: {t}")
    for name, other in (("low", "high"), ("high", "low")):
        e = rem[name]
        check(e["removable"] is False, e)
        # Sideways only the tube; along z the other cube and the tube's ends (and, upwards,
        # the lid beyond them: "for ever" counts every part the straight motion would meet).
        check(all(e["blocking"][d] == ["tube"] for d in ("+x", "-x", "+y", "-y")), e)
        check({"tube", other} <= set(e["blocking"]["+z"] + e["blocking"]["-z"]), e)
        check(e["blocking"]["-z"] == (["tube"] if name == "low" else ["tube", "low"]), e)
    check(rem["tube"]["removable"] is False, rem["tube"])
    # Stopped after the first part: the others are undecided, cancelled.
    asked = []
    rem = api.removability(model, should_stop=lambda: asked.append(1) or len(asked) > 1)
    check(rem["tube"]["removable"] is False and all(
        rem[n]["reason"] == "cancelled" for n in ("low", "high", "lid")), rem)
    # Disassembly: the lid comes off, then {tube, low, high} is stuck: not separable.
    r = ftsep.analyze(query="disassemble")
    check(r["verdict"] == "not_separable", r["verdict"])
    check(sorted(api.stuck_group(r)) == ["high", "low", "tube"], api.stuck_group(r))
    FreeCAD.closeDocument(doc.Name)


def test_plan_motion_restores_and_exploded_view():
    # The pin through the plate inside a moved container: replaying the plan moves the pin's
    # object by the plan's translation in global coordinates, restore puts it back, and the
    # exploded view is a new group of moved copies, undone in one step.
    doc = new_doc("motion")
    doc.UndoMode = 1
    # Turned about x: the pin's axis (local z) is global y, and so is the plan's motion, which
    # the pin's local placement must express along its local z.
    container, plate, pin = plate_and_pin_in_container(
        doc, FreeCAD.Rotation(FreeCAD.Vector(1, 0, 0), 90))
    model = api.collect(None, doc)
    r = ftsep.analyze(query="disassemble")
    (move,) = moves_of(r)
    check(move["translation"][0] == 0 and move["translation"][2] == 0, move)
    motion = api.PlanMotion(model, r)
    before = {o.Name: o.Placement.copy() for o in (plate, pin)}
    pin_box = api._global_shape(pin).BoundBox
    motion.set(len(motion.steps))
    doc.recompute()
    t = api.offsets_after(r)["pin"]
    moved = api._global_shape(pin).BoundBox
    check(abs(moved.XMin - pin_box.XMin - t[0]) < 1e-6 and abs(moved.YMin - pin_box.YMin - t[1])
          < 1e-6 and abs(moved.ZMin - pin_box.ZMin - t[2]) < 1e-6,
          f"moved by {moved.YMin - pin_box.YMin}, plan {t}")
    motion.set(0.5)  # half of the first step
    motion.restore()
    same = lambda p, q: tuple(p.toMatrix().A) == tuple(q.toMatrix().A)
    check(all(same(o.Placement, before[o.Name]) for o in (plate, pin)), "not restored")
    n = len(doc.Objects)
    group = api.exploded_view(model, r, doc)
    check(len(group.Group) == 2 and len(doc.Objects) == n + 3, [o.Label for o in doc.Objects])
    copy = [o for o in group.Group if o.Label.startswith("pin")][0]
    check(abs(copy.Shape.BoundBox.YMin - pin_box.YMin - t[1]) < 1e-6, "copy not moved")
    doc.undo()
    check(len(doc.Objects) == n, "the exploded view is not one undo step")
    FreeCAD.closeDocument(doc.Name)


def test_links_are_parts_where_they_are_placed():
    # A link to a hidden peg, placed by the link over a second hole: the original does not
    # count (hidden), the link does, at the link's placement.
    doc = new_doc("links")
    block = Part.makeBox(40, 20, 20).cut(
        Part.makeCylinder(5, 11, FreeCAD.Vector(10, 10, 10))).cut(
        Part.makeCylinder(5, 11, FreeCAD.Vector(30, 10, 10)))
    feature(doc, "block", block)
    peg = feature(doc, "peg", Part.makeCylinder(5, 30, FreeCAD.Vector(10, 10, 10)))
    first = doc.addObject("App::Link", "first")
    first.Label = "first"
    first.LinkedObject = peg
    second = doc.addObject("App::Link", "second")
    second.Label = "second"
    second.LinkedObject = peg
    second.Placement = FreeCAD.Placement(FreeCAD.Vector(20, 0, 0), FreeCAD.Rotation())
    peg.Visibility = False
    doc.recompute()
    model = api.collect(None, doc)
    check(model.names() == ["block", "first", "second"], model.names())
    check(abs(model.parts[2].solid.BoundBox.XMin - 25) < 1e-6, model.parts[2].solid.BoundBox)
    r = ftsep.analyze(query="disassemble", fixed=["block"])
    check(r["verdict"] == "separable", r["verdict"])
    for m in moves_of(r):
        t = m["translation"]
        check(m["part"] in ("first", "second") and t[0] == 0 and t[1] == 0 and t[2] > 0, m)
    FreeCAD.closeDocument(doc.Name)


def test_overlap_is_reported_with_the_pair():
    doc = new_doc("overlap")
    feature(doc, "a", Part.makeBox(10, 10, 10))
    feature(doc, "b", Part.makeBox(10, 10, 10, FreeCAD.Vector(5, 0, 0)))
    doc.recompute()
    from freecad.tsep import _native
    tsep = _native.load()
    try:
        ftsep.analyze(query="single")
    except tsep.BadInputError as e:
        check('"a"' in str(e) and '"b"' in str(e), str(e))
    else:
        raise AssertionError("overlapping boxes analysed")
    FreeCAD.closeDocument(doc.Name)


def test_step_import_same_as_command():
    # AS1 imported with FreeCAD's STEP importer: the same parts and verdict as the command on
    # the file (the tessellations differ, the answer may not).
    import Import
    FreeCAD.ParamGet("User parameter:BaseApp/Preferences/Mod/Import").SetBool("UseLinkGroup",
                                                                             False)
    path = os.path.join(ROOT, "tests", "data", "cad", "as1-tu-203.stp")
    doc = new_doc("as1")
    Import.insert(path, doc.Name)
    doc.recompute()
    model = api.collect(None, doc)
    check(len(model.parts) == 18, f"{len(model.parts)} solids")
    r = ftsep.analyze(query="disassemble", time_limit=120)
    check(r["verdict"] == "separable", f"{r['verdict']} {r.get('reason')}")
    if CLI:
        p = subprocess.run([CLI, "check", path, "--json"], capture_output=True, text=True)
        want = json.loads(p.stdout)
        check(want["verdict"] == r["verdict"], f"command {want['verdict']}")
        check(len(want["parts"]) == len(r["parts"]), "part counts differ")
    # Every part comes off: each is a single-part leaf of the tree.
    leaves = []

    def walk(node):
        if not node.get("children"):
            leaves.append(node["parts"])
        for c in node.get("children", []):
            walk(c)
    walk(r["disassembly"])
    check(all(len(l) == 1 for l in leaves) and len(leaves) == 18, leaves)
    FreeCAD.closeDocument(doc.Name)


def test_what_would_have_to_change():
    # The boss of the lid is 1/4 too long for the gap under the cover (the STEP test's boss,
    # docs/overlap.md), exactly tessellated (boxes) with tolerance 0: the overlap query names
    # the plate / lid and lid / cover pairs, 1/8 each, and the faces that carry it: the plate's
    # top, the boss's bottom, the lid's top and the cover's bottom among them.
    doc = new_doc("boss")
    plate = feature(doc, "plate", Part.makeBox(40, 40, 5).cut(
        Part.makeBox(8, 8, 4, FreeCAD.Vector(16, 16, 2))))
    lid = feature(doc, "lid", Part.makeBox(20, 20, 2, FreeCAD.Vector(10, 10, 5)).fuse(
        Part.makeBox(6, 6, 3, FreeCAD.Vector(17, 17, 2))).removeSplitter())
    cover = feature(doc, "cover", Part.makeBox(40, 40, 2.25, FreeCAD.Vector(0, 0, 9.75)))
    doc.recompute()
    model = api.collect([plate, lid, cover], fixed=[plate, cover])
    model.tolerance = 0.0
    model.deflection = 0.1
    seq = api.overlap(model)
    o = seq["overlap"]
    check(seq["verdict"] == "not_separable" and o["total"] == 0.25 and o["minimal"], o)
    check(sorted(tuple(p["parts"]) for p in o["pairs"]) == [("lid", "cover"), ("plate", "lid")],
          o["pairs"])
    faces = api.feature_faces(model, seq)
    # The faces named are faces of the three objects, and include the horizontal faces that
    # meet: z = 5 of the plate, z = 2 of the boss, z = 7 of the lid and z = 9.75 of the cover.
    def z_faces(obj, z):
        return {k for k, f in enumerate(obj.Shape.Faces)
                if abs(f.BoundBox.ZMin - z) < 1e-9 and abs(f.BoundBox.ZMax - z) < 1e-9}
    check(set(faces) == {"plate", "lid", "cover"}, faces)
    check(z_faces(cover, 9.75) & set(faces["cover"]), (faces, z_faces(cover, 9.75)))
    check(z_faces(lid, 7) & set(faces["lid"]), (faces, z_faces(lid, 7)))
    check(z_faces(plate, 5) & set(faces["plate"]) or z_faces(lid, 2) & set(faces["lid"]), faces)
    FreeCAD.closeDocument(doc.Name)


def main():
    tests = [v for k, v in sorted(globals().items()) if k.startswith("test_")]
    only = os.environ.get("TSEP_FREECAD_TEST")
    for t in tests:
        if only and t.__name__ != only:
            continue
        try:
            t()
            print(f"ok {t.__name__}", flush=True)
        except Exception:
            failures.append(t.__name__)
            print(f"FAIL {t.__name__}\n{traceback.format_exc()}", flush=True)
    print("failures: " + (", ".join(failures) if failures else "none"), flush=True)
    os._exit(1 if failures else 0)


main()
