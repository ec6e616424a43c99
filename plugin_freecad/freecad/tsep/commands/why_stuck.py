"""Tsep_WhyStuck: for a result that is not separable, the group that stays together and, for
each of its parts, what blocks it along each axis (painted: the group orange, until the report
is closed); then what would have to change (the overlap query on the group, docs/overlap.md):
the pairs that would have to overlap, by how much, and their faces, painted red."""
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
        lines += self.what_to_change(model, group, colours)
        common.report("tsep: why is it stuck?\n" + "\n".join(lines))
        common.message("tsep: why is it stuck?", "\n".join(lines))
        colours.restore()

    @staticmethod
    def what_to_change(model, group, colours):
        """The overlap query on the stuck group: lines for the report, the faces painted."""
        try:
            doc = common.run_with_progress(
                "Finding the least overlap that frees it...",
                lambda progress: api.overlap(model, group, time_limit=60, progress=progress))
        except Exception as e:
            return [f"what would have to change: not found ({e})"]
        o = doc.get("overlap") or {}
        if doc["verdict"] == "undecided":
            return ["what would have to change: not found within 60 s"]
        if o.get("total") is None:
            return [f"no overlap up to {o.get('bound', 0):g} frees it"]
        if not o["pairs"]:
            return ["it comes apart alone: the rest of the assembly holds it"]
        out = [f"what would have to change: {o['total']:g} in all (every contact can be kept "
               f"within {o['least_contact_max']:g})"]
        for p in o["pairs"]:
            out.append(f"  {p['parts'][0]} / {p['parts'][1]}: {p['amount']:g}")
        objects = {obj.Name: obj for obj in model.objects_by_name().values()}
        for name, faces in api.feature_faces(model, doc).items():
            obj = objects[name]
            colours.paint_faces(obj, faces, common.RED)
            out.append(f"  faces of {obj.Label}: "
                       + ", ".join(f"Face{k + 1}" for k in sorted(faces)))
        return out


FreeCADGui.addCommand("Tsep_WhyStuck", WhyStuck())
