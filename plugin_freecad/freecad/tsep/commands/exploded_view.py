"""Tsep_ExplodedView: a new group in the document with a copy of every part moved by its total
translation in the last plan (one undo step)."""
import FreeCADGui

from .. import api
from . import common


class ExplodedView:
    def GetResources(self):
        return {"Pixmap": common.icon("exploded_view"),
                "MenuText": "Exploded view",
                "ToolTip": "Copy the assembly into a new group with every part moved where "
                           "the last plan takes it"}

    def IsActive(self):
        return common.has_last_result()

    def Activated(self):
        found = common.last_result()
        if found is None:
            return
        doc, model, result = found
        group = api.exploded_view(model, result, doc)
        common.report(f"tsep: exploded view in the group {group.Label}")


FreeCADGui.addCommand("Tsep_ExplodedView", ExplodedView())
