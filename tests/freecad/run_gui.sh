#!/usr/bin/env bash
# The workbench in FreeCAD's GUI under a virtual X server (tests/freecad/gui_test.py); the
# screenshots go to SCREENSHOT_DIR.
#   run_gui.sh SOURCE_DIR LIBTSEP SCREENSHOT_DIR
set -euo pipefail
src=$1 lib=$2 shots=$3
tmp=$(mktemp -d)
trap 'rm -rf "${tmp}"' EXIT
mkdir -p "${tmp}/Mod" "${shots}"
ln -s "${src}/plugin_freecad" "${tmp}/Mod/tsep"
export FREECAD_USER_DATA=${tmp} FREECAD_USER_HOME=${tmp} HOME=${tmp}
export TSEP_LIBRARY=${lib} TSEP_SCREENSHOTS=${shots} PYTHONDONTWRITEBYTECODE=1
export PYTHONPATH=${src}/python${PYTHONPATH:+:${PYTHONPATH}}
export QTWEBENGINE_DISABLE_SANDBOX=1
rm -f "${shots}/tsep_gui_start.png" "${shots}/tsep_gui_animate.png"
timeout 300 xvfb-run -a -s '-screen 0 1280x1024x24' freecad "${src}/tests/freecad/gui_test.py" \
  > "${tmp}/log.txt" 2>&1 || { cat "${tmp}/log.txt"; exit 1; }
grep -a '^ok: ' "${tmp}/log.txt"
# The screenshots exist and are not empty images.
for f in tsep_gui_start.png tsep_gui_animate.png; do
  [[ $(stat -c %s "${shots}/${f}") -gt 5000 ]] || { echo "${f} missing or blank"; exit 1; }
done
