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
