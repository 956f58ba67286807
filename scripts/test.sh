#!/usr/bin/env bash
# Installs what the tests need, builds pantopt with warnings as errors and runs the whole test
# suite with ctest (arguments go to ctest, e.g. -L layering, -LE install, -R Kriging). Then, unless
# PANTOPT_SANITIZERS=0: the library layers' test programs again (core, surrogate, optimize, doe,
# pantograph; the app's end-to-end tests, which start the pantopt executable hundreds of times,
# stay with the normal build) in build-asan, built with AddressSanitizer and
# UndefinedBehaviorSanitizer, and the fuzz targets of the core parsers (CSV tables, pipeline
# results) for PANTOPT_FUZZ_SECONDS each (default 30; scripts/fuzz.sh, clang, build-fuzz).
# PANTOPT_SANITIZE_ALL=1 runs the whole suite under the sanitizers instead (slow: not in CI);
# scripts/fuzz.sh alone also runs the campaign-file target. docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh -DPANTOPT_WERROR=ON
jobs=$(nproc 2>/dev/null || echo 2)
(cd build && ctest --output-on-failure -j"$jobs" "$@")
[ "${PANTOPT_SANITIZERS:-1}" != 0 ] || exit 0

start=$SECONDS
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g1" \
  -DPANTOPT_SANITIZE=address,undefined -DPANTOPT_BUILD_BENCH=OFF -DPANTOPT_WERROR=ON \
  -DCMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE=PRE_TEST >/dev/null
if [ "${PANTOPT_SANITIZE_ALL:-0}" = 1 ]; then
  cmake --build build-asan -j"$jobs"
  (cd build-asan && ctest --output-on-failure -j"$jobs" -LE 'slurm|openfoam|install|report' "$@")
else
  mapfile -t library_tests < <(grep -ho 'pantopt_test(test_[a-z_0-9]*' \
    tests/{core,surrogate,optimize,doe,pantograph}/CMakeLists.txt | sed 's/pantopt_test(//')
  cmake --build build-asan -j"$jobs" --target "${library_tests[@]}"
  # Each program's tests, found by running it (the other targets are not built here).
  for program in "${library_tests[@]}"; do
    binary=$(find build-asan/tests -type f -name "$program" -perm -u+x | head -n 1)
    [ -n "$binary" ] || { echo "test: $program was not built in build-asan" >&2; exit 1; }
    echo "test: $program under ASan + UBSan"
    # ModelEvaluator.IsDeterministicAndFast times the model: meaningless at the sanitizers' 2-5x.
    (cd "$(dirname "$binary")" &&
      timeout 1800 "./$program" --gtest_brief=1 --gtest_filter=-ModelEvaluator.IsDeterministicAndFast)
  done
fi
echo "test: sanitizer build and suite took $((SECONDS - start)) s"
start=$SECONDS
scripts/fuzz.sh "${PANTOPT_FUZZ_SECONDS:-30}" fuzz_evaluation_csv fuzz_json_result
echo "test: fuzzing took $((SECONDS - start)) s"
