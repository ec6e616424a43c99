"""GUI test of the workbench under Xvfb (tests/freecad/run_gui.sh): activates the workbench,
builds a cup with a slab and a bar across its rim, runs Plan disassembly in its task panel,
plays the plan in the Animate panel, saves screenshots (TSEP_SCREENSHOTS), and checks that the
placements are back where they were. Exit status through os._exit (FreeCAD ignores
exceptions)."""
import os
import traceback

import FreeCAD
import FreeCADGui as Gui
import Part

out = os.environ.get("TSEP_SCREENSHOTS", "/tmp")
code = 1
try:
    Gui.activateWorkbench("TsepWorkbench")
    wb = Gui.activeWorkbench()
    assert wb.name() == "TsepWorkbench", wb.name()
    for c in ("Tsep_CheckRemovability", "Tsep_PlanDisassembly", "Tsep_Animate",
              "Tsep_ExplodedView", "Tsep_WhyStuck"):
        assert c in Gui.listCommands(), c
    doc = FreeCAD.newDocument("gui")

    def feature(label, shape, rgb):
        o = doc.addObject("Part::Feature", label)
        o.Label = label
        o.Shape = shape
        o.ViewObject.ShapeColor = rgb
        return o
    cup = feature("cup", Part.makeBox(10, 10, 6).cut(
        Part.makeBox(8, 8, 6, FreeCAD.Vector(1, 1, 1))), (0.6, 0.6, 0.65))
    slab = feature("slab", Part.makeBox(8, 8, 2, FreeCAD.Vector(1, 1, 1)), (0.9, 0.6, 0.2))
    bar = feature("bar", Part.makeBox(10, 2, 1, FreeCAD.Vector(0, 4, 6)), (0.2, 0.5, 0.9))
    doc.recompute()
    view = Gui.ActiveDocument.ActiveView
    view.viewIsometric()
    Gui.SendMsgToActiveView("ViewFit")
    before = {o.Name: tuple(o.Placement.toMatrix().A) for o in (cup, slab, bar)}

    from freecad.tsep.commands import animate, plan_disassembly
    from freecad.tsep import session
    panel = plan_disassembly.PlanPanel(doc)
    panel.form.fixed.setText("cup")
    Gui.Control.showDialog(panel)
    panel.run(wait=True)
    items = [panel.form.steps.item(k).text() for k in range(panel.form.steps.count())]
    print("plan:", panel.form.status.text(), items, flush=True)
    assert panel.result["verdict"] == "separable", panel.result["verdict"]
    assert items and items[0].startswith("step 1: bar"), items
    panel.form.resize(340, 400)
    panel.form.grab().save(os.path.join(out, "tsep_gui_plan_panel.png"))
    Gui.Control.closeDialog()
    assert session.last(doc.Name) is not None
    view.saveImage(os.path.join(out, "tsep_gui_start.png"), 1024, 768, "White")

    model, result = session.last(doc.Name)
    anim = animate.AnimatePanel(doc, model, result)
    Gui.Control.showDialog(anim)
    steps = len(anim.motion.steps)
    anim.form.slider.setValue(anim.form.slider.maximum() // 2 + 5)
    Gui.updateGui()
    view.saveImage(os.path.join(out, "tsep_gui_animate.png"), 1024, 768, "White")
    moved = tuple(bar.Placement.toMatrix().A) != before[bar.Name]
    assert moved, "the bar did not move"
    anim.reject()  # closes the panel: the placements go back
    Gui.updateGui()
    after = {o.Name: tuple(o.Placement.toMatrix().A) for o in (cup, slab, bar)}
    assert after == before, "placements not restored"
    # The other commands through FreeCAD's command system, their message boxes recorded
    # instead of shown (a modal box would wait for a click).
    from freecad.tsep.commands import common
    shown = []
    common.message = lambda title, text, warning=False: shown.append((title, text, warning))
    Gui.Selection.clearSelection()
    Gui.Selection.addSelection(doc.Name, "bar")
    Gui.runCommand("Tsep_CheckRemovability")
    assert shown and "bar: removable now" in shown[-1][1], shown
    colour = tuple(bar.ViewObject.ShapeColor[:3])
    assert all(abs(a - b) < 0.01 for a, b in zip(colour, (0.2, 0.5, 0.9))), \
        f"colours not restored: {colour}"
    Gui.Selection.clearSelection()
    n = len(doc.Objects)
    Gui.runCommand("Tsep_ExplodedView")
    assert len(doc.Objects) == n + 4, [o.Label for o in doc.Objects]
    Gui.runCommand("Tsep_WhyStuck")
    assert "nothing is stuck" in shown[-1][1], shown[-1]
    # A stuck document: two cubes in a closed tube.
    stuck = FreeCAD.newDocument("stuck")
    for label, shape in (("tube", Part.makeBox(3, 3, 6).cut(
            Part.makeBox(1, 1, 4, FreeCAD.Vector(1, 1, 1)))),
            ("low", Part.makeBox(1, 1, 2, FreeCAD.Vector(1, 1, 1))),
            ("high", Part.makeBox(1, 1, 2, FreeCAD.Vector(1, 1, 3)))):
        o = stuck.addObject("Part::Feature", label)
        o.Label = label
        o.Shape = shape
    stuck.recompute()
    splan = plan_disassembly.PlanPanel(stuck)
    splan.run(wait=True)
    assert splan.result["verdict"] == "not_separable", splan.result["verdict"]
    Gui.runCommand("Tsep_WhyStuck")
    title, text, _ = shown[-1]
    assert "these parts stay together: tube, low, high" in text and "low +z: tube, high" in text, \
        text
    # What would have to change: the lid's boss is 1/4 too long for the gap under the cover.
    # While the report is shown, the faces that carry the overlap are red (screenshot), and
    # afterwards the colours are back.
    boss = FreeCAD.newDocument("boss")
    parts = {}
    for label, shape in (
            ("plate", Part.makeBox(40, 40, 5).cut(Part.makeBox(8, 8, 4, FreeCAD.Vector(16, 16, 2)))),
            ("lid", Part.makeBox(20, 20, 2, FreeCAD.Vector(10, 10, 5)).fuse(
                Part.makeBox(6, 6, 3, FreeCAD.Vector(17, 17, 2))).removeSplitter()),
            ("cover", Part.makeBox(40, 40, 2.25, FreeCAD.Vector(0, 0, 9.75)))):
        o = boss.addObject("Part::Feature", label)
        o.Label = label
        o.Shape = shape
        parts[label] = o
    boss.recompute()
    parts["cover"].ViewObject.Transparency = 70
    Gui.activeDocument().activeView().viewIsometric()
    Gui.SendMsgToActiveView("ViewFit")
    bplan = plan_disassembly.PlanPanel(boss)
    bplan.form.fixed.setText("plate, cover")
    bplan.run(wait=True)
    painted = {}

    def record(title, text, warning=False):
        shown.append((title, text, warning))
        for label, o in parts.items():
            painted[label] = list(o.ViewObject.DiffuseColor)
        Gui.activeDocument().activeView().saveImage(
            os.path.join(out, "tsep_gui_why_stuck.png"), 1024, 768, "White")
    common.message = record
    Gui.runCommand("Tsep_WhyStuck")
    title, text, _ = shown[-1]
    assert "what would have to change" in text and "faces of lid" in text, text
    def red(c):
        return all(abs(a - b) < 1e-3 for a, b in zip(c[:3], common.RED))
    assert any(red(c) for c in painted["lid"]), painted["lid"]
    assert not any(red(c) for c in parts["lid"].ViewObject.DiffuseColor), \
        "face colours not restored"
    print(f"ok: {steps} steps animated and restored; removability, exploded view and why "
          f"stuck run (what would have to change: {text.splitlines()[-1]}); screenshots in "
          f"{out}", flush=True)
    code = 0
except Exception:
    traceback.print_exc()
os._exit(code)
