#!/usr/bin/env bash
# Installs what the tests need, builds pantopt with warnings as errors and runs the whole test
# suite with ctest (arguments go to that ctest and to the sanitizer stage's, e.g. -L layering,
# -LE install, -R Kriging). Then, unless PANTOPT_SANITIZERS=0, in one clang build, build-asan
# (AddressSanitizer + UndefinedBehaviorSanitizer, LeakSanitizer at each exit; -O1 -g0; the layers
# with libFuzzer's coverage instrumentation, -DPANTOPT_FUZZ=ON; no benchmarks or header examples):
# - the whole suite again under the sanitizers, ctest -j(2 x cores): the pantopt executable and
#   every test program, the app's end-to-end and report tests included (each starting the
#   sanitized pantopt). Left out there, by PANTOPT_ASAN_EXCLUDE (a ctest -LE regex, default
#   install|layering|slurm): `install` and `layering` run cmake, a consumer build and a Python
#   check, no memory of pantopt's to check; `slurm` waits on a real cluster's scheduler (a serial
#   chain of about 3 min; the Slurm executor's code runs under the sanitizers in the FakeSlurm
#   tests of test_core_evaluation and in test_slurm_config). The normal suite above runs them all;
# - the three libFuzzer targets (campaign file, CSV tables, pipeline results), built in build-asan
#   too, for PANTOPT_FUZZ_SECONDS each (default 30; scripts/fuzz.sh).
# Each stage prints its wall time and the CPU time (user + sys) of its processes. Measured and
# explained in docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)

# cpu: the CPU seconds (user + sys) of the finished child processes so far, from bash's `times`
# run in this shell (in a subshell, $(...), it would count that subshell's children only).
times_file=$(mktemp)
trap 'rm -f "$times_file"' EXIT
read_cpu() {
  times >"$times_file"
  cpu=$(awk 'NR == 2 { split($1 $2, p, /[ms]/); printf "%d", 60 * (p[1] + p[3]) + p[2] + p[4] }' \
    "$times_file")
}
stage_start() {
  start=$SECONDS
  read_cpu
  start_cpu=$cpu
}
stage_end() {
  read_cpu
  echo "test: $1 took $((SECONDS - start)) s ($((cpu - start_cpu)) s CPU user+sys)"
}

stage_start
scripts/setup.sh -DPANTOPT_WERROR=ON
stage_end "setup and build"
stage_start
(cd build && ctest --output-on-failure -j"$jobs" "$@")
stage_end "suite"
[ "${PANTOPT_SANITIZERS:-1}" != 0 ] || exit 0

stage_start
# Warnings as errors stay with the GCC build above; clang's own warnings do not fail CI here.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g0" \
  -DCMAKE_CXX_COMPILER=clang++ -DPANTOPT_FUZZ=ON -DPANTOPT_BUILD_BENCH=OFF \
  -DPANTOPT_UNITY_TESTS=ON -DCMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE=PRE_TEST >/dev/null
# The executable, every test program and the fuzz targets (not the header examples, compiled by
# the normal build already).
mapfile -t test_programs < <(grep -ho -E '(pantopt_test|add_executable)\(test_[a-z_0-9]+' \
  tests/*/CMakeLists.txt | sed 's/.*(//' | sort -u)
fuzz_targets=(fuzz_campaign_file fuzz_evaluation_csv fuzz_json_result)
cmake --build build-asan -j"$jobs" --target pantopt "${test_programs[@]}" "${fuzz_targets[@]}"
stage_end "sanitizer build"

stage_start
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
excluded=${PANTOPT_ASAN_EXCLUDE:-install|layering|slurm}
(cd build-asan && ctest --output-on-failure -j"$((2 * jobs))" -LE "$excluded" "$@")
stage_end "sanitizer suite"

stage_start
PANTOPT_FUZZ_BUILD=build-asan scripts/fuzz.sh "${PANTOPT_FUZZ_SECONDS:-30}" "${fuzz_targets[@]}"
stage_end "fuzzing"
