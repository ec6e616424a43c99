"""Where the workbench gets libtsep: through the Python package `tsep` (python/tsep, ctypes over
the C ABI), which is the one place that uses ctypes.

The package is imported from, in order: Python's path (an installed tsep: Debian's
/usr/lib/python3/dist-packages); the source tree this workbench sits in (plugin_freecad/../python).
The library is the one named by the environment variable TSEP_LIBRARY, else by the preference
User parameter:BaseApp/Preferences/Mod/Tsep/LibraryPath, else a copy bundled in this folder
(freecad/tsep/libtsep.so.1), else what the package finds itself (next to an installed package,
the system's). When nothing loads, `load()` raises one TsepMissing whose message says what was
tried and how to fix it; the workbench still loads and shows that message.
"""
import os
import sys

_HERE = os.path.dirname(os.path.realpath(__file__))  # through a symlinked Mod folder
_SOURCE_PYTHON = os.path.normpath(os.path.join(_HERE, "..", "..", "..", "python"))
_SOURCE_BUILD_LIB = os.path.normpath(os.path.join(_HERE, "..", "..", "..", "build", "capi",
                                                  "libtsep.so.1"))
PREFERENCES = "User parameter:BaseApp/Preferences/Mod/Tsep"


class TsepMissing(RuntimeError):
    """libtsep or the tsep Python package cannot be loaded."""


_module = None


def _preference_path():
    try:
        import FreeCAD
    except ImportError:
        return ""
    return FreeCAD.ParamGet(PREFERENCES).GetString("LibraryPath", "")


def load():
    """The tsep package with its library loaded (raises TsepMissing)."""
    global _module
    if _module is not None:
        return _module
    if not os.environ.get("TSEP_LIBRARY"):
        for path in (_preference_path(), os.path.join(_HERE, "libtsep.so.1"), _SOURCE_BUILD_LIB):
            if path and os.path.exists(path):
                os.environ["TSEP_LIBRARY"] = path
                break
    try:
        import tsep
    except ImportError:
        if os.path.isdir(os.path.join(_SOURCE_PYTHON, "tsep")):
            sys.path.append(_SOURCE_PYTHON)
        try:
            import tsep
        except ImportError as e:
            raise TsepMissing(
                "the Python package tsep is not installed (install the Debian package tsep, or "
                f"put its python/ folder on PYTHONPATH): {e}") from e
    try:
        tsep.version()
    except OSError as e:  # tsep.LibraryNotFound
        raise TsepMissing(f"libtsep cannot be loaded: {e}. Install the Debian package tsep, "
                          f"or set the preference {PREFERENCES}/LibraryPath to the full path "
                          "of libtsep.so.1.") from e
    _module = tsep
    return tsep
