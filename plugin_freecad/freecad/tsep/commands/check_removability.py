"""Tsep_CheckRemovability: for each selected part (default: every part), whether it comes off
alone in one straight motion now, in which direction, and what blocks it; the part is painted
green (removable) or orange, its blockers red, until the report is closed."""
import FreeCADGui

from .. import api
from . import common


class CheckRemovability:
    def GetResources(self):
        return {"Pixmap": common.icon("check_removability"),
                "MenuText": "Check removability",
                "ToolTip": "For each selected part: can it be taken off now, in which "
                           "direction, and which parts block it (exact)"}

    def IsActive(self):
        import FreeCAD
        return FreeCAD.ActiveDocument is not None

    def Activated(self):
        doc = common.active_document()
        if doc is None or common.library_or_message() is None:
            return
        selection = common.selected_or_all()
        try:
            model = api.collect(None, doc)
        except Exception as e:
            common.message("tsep: check removability", str(e), warning=True)
            return
        names = None
        if selection:
            wanted = {o.Name for o in selection}
            names = [p.name for p in model.parts if p.obj.Name in wanted]
            if not names:
                common.message("tsep", "The selection has no solids.", warning=True)
                return
        rem = common.removability_or_message("tsep: check removability", model, names)
        if rem is None:
            return
        colours = common.Colours()
        objects = model.objects_by_name()
        lines = []
        for name, e in rem.items():
            if e["removable"]:
                t = e["translation"]
                lines.append(f"{name}: removable now, along ({t[0]:g}, {t[1]:g}, {t[2]:g})")
                colours.paint(objects[name], common.GREEN)
            elif e["removable"] is False:
                blockers = api.blockers_of(e)
                free = [d for d, b in e["blocking"].items() if not b]
                lines.append(f"{name}: not removable alone; blocked by {', '.join(blockers)}"
                             + (f" (free along {', '.join(free)} but caught later)" if free
                                else ""))
                for d, b in e["blocking"].items():
                    if b:
                        lines.append(f"    {d}: {', '.join(b)}")
                colours.paint(objects[name], common.ORANGE)
                for b in blockers:
                    colours.paint(objects[b], common.RED)
            else:
                lines.append(f"{name}: undecided ({e['reason']})")
        common.report("\n".join(["tsep: removability"] + lines))
        common.message("tsep: removability", "\n".join(lines))
        colours.restore()


FreeCADGui.addCommand("Tsep_CheckRemovability", CheckRemovability())
