#!/usr/bin/env bash
# Installs what the tests need, builds pantopt with warnings as errors and runs the whole test
# suite with ctest (arguments go to that ctest and to the sanitizer stage's, e.g. -L layering,
# -LE install, -R Kriging). Then, unless PANTOPT_SANITIZERS=0:
# - in build-asan, built with AddressSanitizer + UndefinedBehaviorSanitizer (LeakSanitizer too;
#   -O1 -g0; no benchmarks or header examples; the kernel loops of kriging/cross_correlation.cpp
#   for the baseline ISA only, PANTOPT_KERNEL_CLONES=OFF, so that the clone a CPU without AVX2
#   runs is tested too): the pantopt executable and every test program,
#   and the whole suite again there with ctest, the app's end-to-end and report tests included
#   (each starting the sanitized pantopt), less PANTOPT_ASAN_EXCLUDE (a ctest -LE regex, default
#   install|layering|slurm: no memory of pantopt's to check in the first two; the scheduler's
#   waits in the third). PANTOPT_SANITIZE_ALL=0 builds and runs the library layers' test programs
#   only (core, surrogate, optimize, doe, pantograph), for a quicker local check;
# - the three libFuzzer targets (campaign file, CSV tables, pipeline results) for
#   PANTOPT_FUZZ_SECONDS each (default 60, side by side; scripts/fuzz.sh, clang, build-fuzz).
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
  -DPANTOPT_UNITY_TESTS=ON -DCMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE=PRE_TEST \
  -DPANTOPT_KERNEL_CLONES=OFF >/dev/null
if [ "${PANTOPT_SANITIZE_ALL:-1}" = 1 ]; then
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
else
  mapfile -t library_tests < <(grep -ho -E '(pantopt_test|add_executable)\(test_[a-z_0-9]+' \
    tests/{core,surrogate,optimize,doe,pantograph}/CMakeLists.txt | sed 's/.*(//' | sort -u)
  cmake --build build-asan -j"$jobs" --target "${library_tests[@]}"
  echo "test: sanitizer build took $((SECONDS - start)) s"
  start=$SECONDS
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
  # Each program's tests, found by running it (the other targets are not built here).
  for program in "${library_tests[@]}"; do
    binary=$(find build-asan/tests -type f -name "$program" -perm -u+x | head -n 1)
    [ -n "$binary" ] || { echo "test: $program was not built in build-asan" >&2; exit 1; }
    echo "test: $program under ASan + UBSan"
    (cd "$(dirname "$binary")" && timeout 1800 "./$program" --gtest_brief=1)
  done
fi
echo "test: sanitizer suite took $((SECONDS - start)) s"
start=$SECONDS
scripts/fuzz.sh "${PANTOPT_FUZZ_SECONDS:-60}"
echo "test: fuzzing took $((SECONDS - start)) s"
