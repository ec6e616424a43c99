"""Tsep_PlanDisassembly: the complete plan of the selection (or of every visible solid) in a
task panel: options (query, tolerance, time limit, fixed parts), a run in a thread with
progress and cancel, and the ordered list of steps. The result is kept for Animate, Exploded
view and Why is it stuck?."""
import os

import FreeCAD
import FreeCADGui

from .. import api, session
from . import common

QUERIES = ["disassemble", "sequence", "single", "oneshot"]


class PlanPanel:
    def __init__(self, doc, objects=None):
        from PySide import QtCore
        ui = os.path.join(os.path.dirname(os.path.dirname(__file__)), "resources", "ui",
                          "plan.ui")
        self.form = FreeCADGui.PySideUic.loadUi(ui)
        self.form.query.addItems(QUERIES)
        self.doc = doc
        self.objects = objects
        self.job = None
        self.model = None
        self.result = None
        self.timer = QtCore.QTimer()
        self.timer.setInterval(100)
        self.timer.timeout.connect(self.poll)
        self.form.run.clicked.connect(self.run)
        self.form.cancel.clicked.connect(self.cancel)

    # The options, checked before anything is computed.
    def options(self):
        fixed = [s.strip() for s in self.form.fixed.text().split(",") if s.strip()]
        labels = {o.Label for o in self.doc.Objects}
        unknown = [f for f in fixed if f not in labels]
        if unknown:
            raise ValueError("no object labelled " + ", ".join(unknown))
        tolerance = self.form.tolerance.value() or None
        time_limit = self.form.timeLimit.value() or None
        return self.form.query.currentText(), tolerance, time_limit, fixed

    def run(self, wait=False):
        try:
            query, tolerance, time_limit, fixed = self.options()
            self.model = api.collect(self.objects, self.doc, fixed)
        except Exception as e:
            self.form.status.setText(f"Cannot run: {e}")
            return
        self.form.steps.clear()
        self.form.run.setEnabled(False)
        self.form.cancel.setEnabled(True)
        self.form.status.setText(f"Running {query} on {len(self.model.parts)} parts...")
        model = self.model

        def work(progress):
            ctx, assembly = api.build(model, tolerance=tolerance)
            with ctx:
                return assembly.check(query, time_limit=time_limit, progress=progress).document
        self.job = session.Job(work)
        if wait:  # scripts and tests: no event loop needed
            self.job.wait()
            self.poll()
        else:
            self.timer.start()

    def cancel(self):
        if self.job is not None:
            self.job.cancel()

    def poll(self):
        job = self.job
        if job is None:
            return
        if not job.done:
            p = job.progress
            if p is not None:
                self.form.status.setText(f"{p.seconds:.1f} s: {p.cells} cells, "
                                         f"{p.door_tests} door tests")
            return
        self.timer.stop()
        self.job = None
        self.form.run.setEnabled(True)
        self.form.cancel.setEnabled(False)
        if job.error is not None:
            self.form.status.setText(f"Error: {job.error}")
            return
        self.result = job.result
        session.remember(self.doc.Name, self.model, self.result)
        lines = common.describe(self.result)
        self.form.status.setText(lines[0] + f" (deflection {self.model.deflection:.3g} mm, "
                                 f"tolerance {self.model.tolerance:.3g} mm)")
        self.form.steps.addItems(lines[1:])
        common.report("tsep: plan\n" + "\n".join(lines))

    def accept(self):
        self.cancel()
        FreeCADGui.Control.closeDialog()

    def reject(self):
        self.cancel()
        FreeCADGui.Control.closeDialog()

    def getStandardButtons(self):
        from PySide import QtGui
        return int(QtGui.QDialogButtonBox.Close)


class PlanDisassembly:
    def GetResources(self):
        return {"Pixmap": common.icon("plan_disassembly"),
                "MenuText": "Plan disassembly",
                "ToolTip": "The complete disassembly plan of the selection (or of every "
                           "visible solid): which parts come off first, how, in which order"}

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None and not FreeCADGui.Control.activeDialog()

    def Activated(self):
        doc = common.active_document()
        if doc is None or common.library_or_message() is None:
            return
        FreeCADGui.Control.showDialog(PlanPanel(doc, common.selected_or_all()))


FreeCADGui.addCommand("Tsep_PlanDisassembly", PlanDisassembly())
