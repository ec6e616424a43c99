#!/usr/bin/env bash
# The main job on a bundled example: installs dependencies, builds, and runs tsep on it.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"${root}/scripts/build.sh"
build_dir=${BUILD_DIR:-${root}/build}
example=${1:-${root}/examples/cells/lemma10_step1.json}
echo "\$ tsep cell ${example#${root}/}"
set +e
"${build_dir}/cli/tsep" cell "${example}"
rc=$?
set -e
# Exit 0 = unbounded, 1 = bounded/empty: both are answers, not failures.
if [[ ${rc} -gt 1 ]]; then exit "${rc}"; fi
