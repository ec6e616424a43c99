#!/usr/bin/env bash
# The C ABI tests (tests/capi: every entry point, the C header test, the exported symbols) under
# AddressSanitizer and UndefinedBehaviorSanitizer, in build-asan/ (BUILD_DIR overrides): every
# report is an error (halt_on_error, no recovery), leaks included. Installs the dependencies like
# build.sh.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"${root}/scripts/setup_deps.sh" build
build_dir=${BUILD_DIR:-${root}/build-asan}
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
cmake -S "${root}" -B "${build_dir}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS="${flags}" -DCMAKE_CXX_FLAGS="${flags}" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DTSEP_BUILD_BENCH=OFF >/dev/null
cmake --build "${build_dir}" -j"${JOBS:-2}" --target tsep_capi_tests tsep_capi_headertest
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=${root}/scripts/lsan.supp"
# Left out: CadFiles.SmallModelsAreMeshedAtTheirScale, whose capacitor takes 100 s to decompose
# under ASan and whose exit once crashed LeakSanitizer's own tracer ("Tracer caught signal 11",
# no report); the adapter runs under ASan in CadFiles.As1ThroughTheAdapter.
ctest --test-dir "${build_dir}" --output-on-failure -j"${JOBS:-2}" -R '^capi\.' \
  -E 'CadFiles\.SmallModelsAreMeshedAtTheirScale'
