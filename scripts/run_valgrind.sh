#!/usr/bin/env bash
# The C ABI tests (tests/capi) under valgrind's memcheck, on the build of run_tests.sh (build/,
# BUILD_DIR overrides; built here when missing): an invalid read or write, a use of an
# uninitialised value or a definite leak fails (--error-exitcode). Valgrind runs code some 30 to
# 50 times slower, so the tests whose work is long searches (the same answers under the
# sanitizers, run_sanitizers.sh), the ones that count progress calls in wall-clock time (slowed
# down 30 times, a search is cancelled before its first cell) and the ones through OpenCASCADE
# (not ours to fix; its static allocations look like leaks) are left out: VALGRIND_FILTER
# overrides the gtest filter.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"${root}/scripts/setup_deps.sh" valgrind
build_dir=${BUILD_DIR:-${root}/build}
if [[ ! -x "${build_dir}/tests/capi/tsep_capi_tests" ]]; then
  "${root}/scripts/build.sh"
fi
filter=${VALGRIND_FILTER:--CadFiles.*:AssemblyProgress.*:AssemblySearchOptions.ChangeTheWorkNotTheVerdict:AssemblyOverlap.PegTooLongByAQuarter}
start=$(date +%s)
valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite \
  --show-leak-kinds=definite --track-origins=yes --quiet \
  "${build_dir}/tests/capi/tsep_capi_tests" --gtest_filter="${filter}" --gtest_brief=1
echo "valgrind: the C ABI tests clean ($(( $(date +%s) - start )) s)"
