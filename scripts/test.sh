#!/usr/bin/env bash
# Installs what the tests need, builds pantopt with warnings as errors and runs the whole test
# suite with ctest (arguments go to ctest, e.g. -L layering, -LE install, -R Kriging). Then, unless
# PANTOPT_SANITIZERS=0:
# - the whole suite again in build-asan, built with AddressSanitizer + UndefinedBehaviorSanitizer
#   (LeakSanitizer too; -O1 -g0; the pantopt executable and every test program, no benchmarks or
#   header examples; the app's test programs unity-built), the app's end-to-end and report tests
#   included, each starting the sanitized pantopt. Left out there (PANTOPT_ASAN_EXCLUDE, a ctest
#   -LE regex): `install` (cmake --install and a consumer build: no memory to check), `layering`
#   (a Python check of the include graph) and `slurm` (11 tests, about 3 min waiting on a real
#   cluster's scheduler, which would take CI past its 40 min; the Slurm executor's parsing and
#   refusals run under the sanitizers in test_core_evaluation and test_slurm_config).
# - the three libFuzzer targets (campaign file, CSV tables, pipeline results) for
#   PANTOPT_FUZZ_SECONDS each (default 60; scripts/fuzz.sh, clang, build-fuzz).
# Each stage prints its time. docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh -DPANTOPT_WERROR=ON
jobs=$(nproc 2>/dev/null || echo 2)
(cd build && ctest --output-on-failure -j"$jobs" "$@")
[ "${PANTOPT_SANITIZERS:-1}" != 0 ] || exit 0

start=$SECONDS
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g0" \
  -DPANTOPT_SANITIZE=address,undefined -DPANTOPT_BUILD_BENCH=OFF -DPANTOPT_WERROR=ON \
  -DPANTOPT_UNITY_TESTS=ON -DCMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE=PRE_TEST >/dev/null
# The executable and every test program (the header examples, compiled by the normal build
# already, and the benchmarks are not built here).
mapfile -t test_programs < <(grep -ho -E '(pantopt_test|add_executable)\(test_[a-z_0-9]+' \
  tests/*/CMakeLists.txt | sed 's/.*(//' | sort -u)
cmake --build build-asan -j"$jobs" --target pantopt "${test_programs[@]}"
echo "test: sanitizer build took $((SECONDS - start)) s"
start=$SECONDS
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
excluded=${PANTOPT_ASAN_EXCLUDE:-install|layering|slurm}
(cd build-asan && ctest --output-on-failure -j"$jobs" -LE "$excluded" "$@")
echo "test: sanitizer suite took $((SECONDS - start)) s"
start=$SECONDS
scripts/fuzz.sh "${PANTOPT_FUZZ_SECONDS:-60}"
echo "test: fuzzing took $((SECONDS - start)) s"
