"""Tsep_ExplodedView: a new group in the document with a copy of every part moved by its total
translation in the last plan (one undo step)."""
import FreeCAD
import FreeCADGui

from .. import api, session
from . import common


class ExplodedView:
    def GetResources(self):
        return {"Pixmap": common.icon("exploded_view"),
                "MenuText": "Exploded view",
                "ToolTip": "Copy the assembly into a new group with every part moved where "
                           "the last plan takes it"}

    def IsActive(self):
        doc = FreeCAD.ActiveDocument
        return doc is not None and session.last(doc.Name) is not None

    def Activated(self):
        doc = common.active_document()
        last = session.last(doc.Name) if doc else None
        if last is None:
            common.message("tsep", "Run Plan disassembly first.", warning=True)
            return
        model, result = last
        group = api.exploded_view(model, result, doc)
        common.report(f"tsep: exploded view in the group {group.Label}")


FreeCADGui.addCommand("Tsep_ExplodedView", ExplodedView())
