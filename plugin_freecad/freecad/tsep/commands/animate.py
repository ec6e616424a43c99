"""Tsep_Animate: plays the document's last plan (Plan disassembly) step by step: a slider over
the steps (ten frames a step), play/pause; closing the panel puts every placement back."""
import os

import FreeCADGui

from .. import api
from . import common

FRAMES_PER_STEP = 10


class AnimatePanel:
    def __init__(self, doc, model, result):
        from PySide import QtCore
        ui = os.path.join(os.path.dirname(os.path.dirname(__file__)), "resources", "ui",
                          "animate.ui")
        self.form = FreeCADGui.PySideUic.loadUi(ui)
        self.doc = doc
        self.motion = api.PlanMotion(model, result)
        steps = len(self.motion.steps)
        self.form.slider.setRange(0, steps * FRAMES_PER_STEP)
        self.form.slider.valueChanged.connect(self.show_frame)
        self.form.play.clicked.connect(self.toggle)
        self.form.rewind.clicked.connect(lambda: self.form.slider.setValue(0))
        self.timer = QtCore.QTimer()
        self.timer.setInterval(40)
        self.timer.timeout.connect(self.advance)
        self.show_frame(0)

    def show_frame(self, frame):
        s = frame / FRAMES_PER_STEP
        self.motion.set(s)
        self.doc.recompute()
        whole = min(int(s), len(self.motion.steps))
        self.form.step.setText(f"step {whole} of {len(self.motion.steps)}")

    def toggle(self):
        if self.timer.isActive():
            self.timer.stop()
            self.form.play.setText("Play")
        else:
            if self.form.slider.value() == self.form.slider.maximum():
                self.form.slider.setValue(0)
            self.timer.start()
            self.form.play.setText("Pause")

    def advance(self):
        v = self.form.slider.value()
        if v >= self.form.slider.maximum():
            self.toggle()
            return
        self.form.slider.setValue(v + 1)

    def close(self):
        self.timer.stop()
        self.motion.restore()
        self.doc.recompute()

    def accept(self):
        self.close()
        FreeCADGui.Control.closeDialog()

    def reject(self):
        self.close()
        FreeCADGui.Control.closeDialog()

    def getStandardButtons(self):
        from PySide import QtGui
        return int(QtGui.QDialogButtonBox.Close)


class Animate:
    def GetResources(self):
        return {"Pixmap": common.icon("animate"),
                "MenuText": "Animate the plan",
                "ToolTip": "Play the last disassembly plan of this document step by step; "
                           "the placements are restored afterwards"}

    def IsActive(self):
        return common.has_last_result() and not FreeCADGui.Control.activeDialog()

    def Activated(self):
        found = common.last_result()
        if found is None:
            return
        doc, model, result = found
        if not api.plan_steps(result):
            common.message("tsep", "The last result has no plan to play.", warning=True)
            return
        FreeCADGui.Control.showDialog(AnimatePanel(doc, model, result))


FreeCADGui.addCommand("Tsep_Animate", Animate())
