#!/usr/bin/env bash
# Runs the workbench's headless tests in FreeCADCmd: the plugin linked into a temporary FreeCAD
# user data folder (FREECAD_USER_DATA), libtsep and the command from the build.
#   run.sh SOURCE_DIR LIBTSEP TSEP_CLI
set -euo pipefail
src=$1 lib=$2 cli=$3
tmp=$(mktemp -d)
trap 'rm -rf "${tmp}"' EXIT
mkdir -p "${tmp}/Mod"
ln -s "${src}/plugin_freecad" "${tmp}/Mod/tsep"
export FREECAD_USER_DATA=${tmp} FREECAD_USER_HOME=${tmp} HOME=${tmp}
export TSEP_LIBRARY=${lib} TSEP_CLI=${cli} TSEP_SOURCE_DIR=${src} PYTHONDONTWRITEBYTECODE=1
export PYTHONPATH=${src}/python${PYTHONPATH:+:${PYTHONPATH}}
freecadcmd "${src}/tests/freecad/headless_test.py" 2>&1 | tee "${tmp}/log.txt"
# FreeCADCmd's own exit status is that of os._exit in the script; make sure the script ran.
grep -q '^failures: none$' "${tmp}/log.txt"
# Without libtsep: one clear error naming what is missing and how to fix it.
cat > "${tmp}/missing.py" <<'PY'
import os
from freecad.tsep import _native
try:
    _native.load()
except _native.TsepMissing as e:
    print("missing:", e, flush=True)
    os._exit(0 if "TSEP_LIBRARY" in str(e) and "libtsep" in str(e) else 1)
os._exit(1)
PY
TSEP_LIBRARY=${tmp}/nowhere/libtsep.so.1 freecadcmd "${tmp}/missing.py" > "${tmp}/missing.txt" 2>&1
grep -a '^missing: ' "${tmp}/missing.txt"
