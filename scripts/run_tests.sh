#!/usr/bin/env bash
# The whole test suite: installs dependencies, builds, and runs every test with ctest.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"${root}/scripts/build.sh"
build_dir=${BUILD_DIR:-${root}/build}
ctest --test-dir "${build_dir}" --output-on-failure -j"${JOBS:-2}"
