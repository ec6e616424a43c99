"""tsep workbench for FreeCAD: can the parts of the assembly in the document be taken apart by
translations, in which order, and what blocks what (docs/freecad.md).

`analyze(objects, query="disassemble", tolerance=None, time_limit=None)` is the function for
scripts; the commands of the workbench use the same code (api.py).
"""
__version__ = "0.1.0"


def analyze(*args, **kwargs):
    """See api.analyze."""
    from .api import analyze as _analyze
    return _analyze(*args, **kwargs)
