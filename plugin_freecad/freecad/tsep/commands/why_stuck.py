"""Tsep_WhyStuck: for a result that is not separable, the group that stays together and, for
each of its parts, what blocks it along each axis (painted: the group orange, until the report
is closed). The minimal overlap that would free it comes with the overlap query (a later
version)."""
import FreeCADGui

from .. import api
from . import common


class WhyStuck:
    def GetResources(self):
        return {"Pixmap": common.icon("why_stuck"),
                "MenuText": "Why is it stuck?",
                "ToolTip": "Which parts lock each other in the last result, and what blocks "
                           "each of them"}

    def IsActive(self):
        return common.has_last_result()

    def Activated(self):
        found = common.last_result()
        if found is None:
            return
        _doc, model, result = found
        group = api.stuck_group(result)
        if not group:
            common.message("tsep", "The last result came apart completely: nothing is stuck.")
            return
        rem = common.removability_or_message("tsep: why is it stuck?", model, group)
        if rem is None:
            return
        objects = model.objects_by_name()
        colours = common.Colours()
        lines = [f"{result['verdict'].replace('_', ' ')}: these parts stay together: "
                 + ", ".join(group)]
        for name in group:
            colours.paint(objects[name], common.ORANGE)
            e = rem[name]
            if e["removable"]:
                t = e["translation"]
                lines.append(f"{name}: comes off alone along ({t[0]:g}, {t[1]:g}, {t[2]:g}) "
                             "from the start, but not in any complete plan")
                continue
            for d, b in e["blocking"].items():
                lines.append(f"{name} {d}: " + (", ".join(b) if b else "free, caught later"))
        common.report("tsep: why is it stuck?\n" + "\n".join(lines))
        common.message("tsep: why is it stuck?", "\n".join(lines))
        colours.restore()


FreeCADGui.addCommand("Tsep_WhyStuck", WhyStuck())
