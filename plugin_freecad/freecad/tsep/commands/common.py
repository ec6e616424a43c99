"""Helpers of the commands: the selection, messages, colours."""
import FreeCAD
import FreeCADGui

from .. import _native, api


def icon(name):
    import os
    return os.path.join(os.path.dirname(os.path.dirname(__file__)), "resources", "icons",
                        name + ".svg")


def message(title, text, warning=False):
    from PySide import QtGui
    box = QtGui.QMessageBox.warning if warning else QtGui.QMessageBox.information
    box(FreeCADGui.getMainWindow(), title, text)


def library_or_message():
    """The tsep package, or None after telling the user what is missing."""
    try:
        return _native.load()
    except _native.TsepMissing as e:
        message("tsep", str(e), warning=True)
        return None


def selected_or_all():
    """The selected objects, or None (meaning: the visible solids of the document)."""
    sel = FreeCADGui.Selection.getSelection()
    return sel or None


class Colours:
    """Temporarily recoloured objects (ShapeColor), put back by restore()."""

    def __init__(self):
        self._saved = {}
        self._saved_faces = {}

    def paint(self, obj, rgb):
        vo = getattr(obj, "ViewObject", None)
        if vo is None or not hasattr(vo, "ShapeColor"):
            return
        self._saved.setdefault(obj.Name, (obj, vo.ShapeColor))
        vo.ShapeColor = rgb

    def paint_faces(self, obj, faces, rgb):
        """Faces (indices in obj.Shape.Faces) in rgb, the others as they are."""
        vo = getattr(obj, "ViewObject", None)
        if vo is None or not hasattr(vo, "DiffuseColor"):
            return
        n = len(obj.Shape.Faces)
        self._saved_faces.setdefault(obj.Name, (obj, list(vo.DiffuseColor)))
        # Per face (r, g, b, a): the alpha is the object's transparency, which a per-face
        # colour list would otherwise reset.
        alpha = getattr(vo, "Transparency", 0) / 100.0
        colours = list(vo.DiffuseColor)
        if len(colours) != n:
            colours = [tuple(vo.ShapeColor)[:3]] * n
        colours = [tuple(c)[:3] + (alpha,) for c in colours]
        for k in faces:
            if 0 <= k < n:
                colours[k] = tuple(rgb) + (alpha,)
        vo.DiffuseColor = colours

    def restore(self):
        for obj, colour in self._saved.values():
            try:
                obj.ViewObject.ShapeColor = colour
            except Exception:  # the object was deleted meanwhile
                pass
        for obj, colours in self._saved_faces.values():
            try:
                obj.ViewObject.DiffuseColor = colours
            except Exception:
                pass
        self._saved.clear()
        self._saved_faces.clear()


GREEN, RED, ORANGE = (0.2, 0.75, 0.3), (0.85, 0.15, 0.15), (0.95, 0.6, 0.1)


def active_document():
    doc = FreeCAD.ActiveDocument
    if doc is None:
        message("tsep", "No document is open.", warning=True)
    return doc


def report(text):
    FreeCAD.Console.PrintMessage(text.rstrip("\n") + "\n")


def format_move(m):
    t = m["translation"]
    return f"{m['part']} by ({t[0]:g}, {t[1]:g}, {t[2]:g})"


def describe(result):
    """The result as lines of text: verdict, steps, the stuck group."""
    lines = [f"verdict: {result['verdict'].replace('_', ' ')}"
             + (f" ({result['reason']})" if result.get("reason") else "")]
    for k, moves in enumerate(api.plan_steps(result), 1):
        lines.append(f"step {k}: " + ", ".join(format_move(m) for m in moves))
    stuck = api.stuck_group(result)
    if stuck:
        lines.append("stuck together: " + ", ".join(stuck))
    return lines


def run_with_progress(title, fn):
    """fn(progress) in a thread (session.Job) behind a progress dialog that stays live and can
    cancel; returns fn's value or raises its exception. progress is tsep's callback."""
    import time
    from PySide import QtCore, QtGui
    from ..session import Job
    dialog = QtGui.QProgressDialog(title, "Cancel", 0, 0, FreeCADGui.getMainWindow())
    dialog.setWindowTitle("tsep")
    dialog.setWindowModality(QtCore.Qt.WindowModal)
    dialog.setMinimumDuration(300)
    job = Job(fn)
    while not job.done:
        QtGui.QApplication.processEvents(QtCore.QEventLoop.AllEvents, 50)
        if dialog.wasCanceled():
            job.cancel()
        p = job.progress
        dialog.setLabelText(title if p is None else
                            f"{title}\n{p.seconds:.1f} s, {p.cells} cells, {p.door_tests} "
                            "door tests")
        time.sleep(0.02)
    dialog.close()
    if job.error is not None:
        raise job.error
    return job.result


def has_last_result():
    """For IsActive: a document with an analysis to show."""
    from ..session import last
    doc = FreeCAD.ActiveDocument
    return doc is not None and last(doc.Name) is not None


def last_result():
    """(document, model, result) of the active document's last analysis, or None after
    telling the user to run Plan disassembly first."""
    from ..session import last
    doc = active_document()
    found = last(doc.Name) if doc is not None else None
    if found is None:
        if doc is not None:
            message("tsep", "Run Plan disassembly first.", warning=True)
        return None
    return (doc,) + tuple(found)


def removability_or_message(title, model, names=None):
    """api.removability behind a progress dialog, or None after showing the error."""
    try:
        return run_with_progress("Checking what blocks what...",
                                 lambda progress: api.removability(
                                     model, names, should_stop=lambda: progress(None)))
    except Exception as e:
        message(title, str(e), warning=True)
        return None
