#!/usr/bin/env bash
# Configures and builds tsep in build/ (Release by default; BUILD_DIR and BUILD_TYPE override).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"${root}/scripts/setup_deps.sh" build
build_dir=${BUILD_DIR:-${root}/build}
build_type=${BUILD_TYPE:-Release}
cmake -S "${root}" -B "${build_dir}" -DCMAKE_BUILD_TYPE="${build_type}" \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON "$@" >/dev/null
cmake --build "${build_dir}" -j"${JOBS:-2}"
