"""The tsep workbench: registered when FreeCAD starts; the commands are imported when it is
first activated (Initialize)."""
import os

import FreeCADGui as Gui

ICONS = os.path.join(os.path.dirname(__file__), "resources", "icons")
COMMANDS = ["Tsep_CheckRemovability", "Tsep_PlanDisassembly", "Tsep_Animate",
            "Tsep_ExplodedView", "Tsep_WhyStuck"]


class TsepWorkbench(Gui.Workbench):
    MenuText = "tsep"
    ToolTip = "Can the assembly be taken apart by translations? Exact plans and proofs"
    Icon = os.path.join(ICONS, "workbench.svg")

    def Initialize(self):
        from .commands import (animate, check_removability, exploded_view,  # noqa: F401
                               plan_disassembly, why_stuck)
        self.appendToolbar("tsep", COMMANDS)
        self.appendMenu("tsep", COMMANDS)
        from . import _native
        try:
            _native.load()
        except _native.TsepMissing as e:
            import FreeCAD
            FreeCAD.Console.PrintWarning(f"tsep: {e}\n")

    def GetClassName(self):
        return "Gui::PythonWorkbench"


Gui.addWorkbench(TsepWorkbench())
