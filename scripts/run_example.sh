#!/usr/bin/env bash
# The main job on a bundled example: installs dependencies, builds, and runs tsep on it.
#   scripts/run_example.sh                      tsep check examples/2d/two_hands.json --query oneshot
#   scripts/run_example.sh FILE [OPTIONS...]    tsep check FILE OPTIONS (tsep cell for a tsep-cell file)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"${root}/scripts/build.sh"
build_dir=${BUILD_DIR:-${root}/build}
tsep="${build_dir}/cli/tsep"
if [[ $# -eq 0 ]]; then
  set -- "${root}/examples/2d/two_hands.json" --query oneshot --svg "${build_dir}/two_hands.svg"
fi
file=$1
shift
if grep -q '"tsep-cell"' "${file}" 2>/dev/null; then
  cmd=(cell "${file}" "$@")
else
  cmd=(check "${file}" "$@")
fi
echo "\$ tsep ${cmd[*]}"
set +e
"${tsep}" "${cmd[@]}"
rc=$?
set -e
# Exit 0 = separable (unbounded), 1 = not separable (bounded/empty): both are answers.
if [[ ${rc} -gt 1 ]]; then exit "${rc}"; fi
