#!/usr/bin/env bash
# The libFuzzer targets of fuzz/ (docs/fuzzing.md), built with Clang, AddressSanitizer and
# UndefinedBehaviorSanitizer in build-fuzz/ (BUILD_DIR overrides), each run for FUZZ_SECONDS
# (default 30) from a seed corpus of the examples, the test data and fuzz/seeds. A crash, a
# sanitizer report, an undocumented exception, a leak or an input slower than 20 s is a failure;
# the input is kept in build-fuzz/findings/ and printed as the command that reproduces it.
# FUZZ_SEED (default 1) fixes libFuzzer's random seed, so that a run is the same sequence of
# inputs wherever it runs (a faster machine goes further along it); FUZZ_SEED=0 draws a new
# seed each run, for hunting.
# Installs its packages (group "fuzz" of scripts/packages.txt) like build.sh.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"${root}/scripts/setup_deps.sh" build
"${root}/scripts/setup_deps.sh" fuzz
build_dir=${BUILD_DIR:-${root}/build-fuzz}
seconds=${FUZZ_SECONDS:-30}
fuzz_seed=${FUZZ_SEED:-1}
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all"
CC=clang CXX=clang++ cmake -S "${root}" -B "${build_dir}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS="${flags}" -DCMAKE_CXX_FLAGS="${flags}" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DTSEP_BUILD_FUZZ=ON -DTSEP_BUILD_TESTS=OFF -DTSEP_BUILD_BENCH=OFF -DTSEP_BUILD_CLI=OFF \
  -DTSEP_BUILD_OCCT=OFF >/dev/null
targets=(fuzz_assembly_json fuzz_puzzle fuzz_mesh fuzz_cell fuzz_capi)
cmake --build "${build_dir}" -j"${JOBS:-2}" --target "${targets[@]}"

# Seeds: copied into a fresh corpus per target (libFuzzer adds what it finds there).
corpus=${build_dir}/corpus
rm -rf "${corpus}"
seed() {  # seed TARGET FILE...
  mkdir -p "${corpus}/$1"
  local t=$1
  shift
  for f in "$@"; do [[ -f "${f}" ]] && cp "${f}" "${corpus}/${t}/"; done
  return 0
}
seed fuzz_assembly_json "${root}"/examples/2d/*.json "${root}"/examples/3d/*.json
seed fuzz_puzzle "${root}"/tests/data/puzzles/*.xmpuzzle "${root}"/tests/data/puzzles/*.puz
seed fuzz_mesh "${root}"/fuzz/seeds/mesh/*
seed fuzz_cell "${root}"/examples/cells/*.json
seed fuzz_capi "${root}"/fuzz/seeds/capi/*

export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
mkdir -p "${build_dir}/findings"
failed=()
for t in "${targets[@]}"; do
  echo "fuzz: ${t} for ${seconds} s, seed ${fuzz_seed}"
  # -rss_limit_mb: the readers' own limits (puzzle grids, gunzip) keep far below it.
  if ! "${build_dir}/fuzz/${t}" -max_total_time="${seconds}" -seed="${fuzz_seed}" -timeout=20 -rss_limit_mb=2560 \
      -max_len=16384 -print_final_stats=1 -artifact_prefix="${build_dir}/findings/${t}-" \
      "${corpus}/${t}" > "${build_dir}/${t}.log" 2>&1; then
    failed+=("${t}")
    tail -40 "${build_dir}/${t}.log"
  fi
  grep -E "^stat::number_of_executed_units|^stat::new_units_added" "${build_dir}/${t}.log" \
    | sed "s/^/fuzz: ${t}: /" || true
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz: FAILED: ${failed[*]}; inputs in ${build_dir}/findings:"
  ls -l "${build_dir}/findings"
  for f in "${build_dir}"/findings/*; do
    [[ -f "${f}" ]] && echo "  reproduce: ${build_dir}/fuzz/$(basename "${f}" | cut -d- -f1) ${f}"
  done
  exit 1
fi
echo "fuzz: ok, no findings in ${#targets[@]} targets x ${seconds} s"
