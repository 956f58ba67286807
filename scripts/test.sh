#!/usr/bin/env bash
# Installs what the tests need, builds pantopt with warnings as errors and runs the whole test
# suite with ctest (arguments go to ctest, e.g. -L layering, -LE install, -R Kriging). Then, unless
# PANTOPT_SANITIZERS=0: the suite again in build-asan, built with AddressSanitizer and
# UndefinedBehaviorSanitizer (without the slurm, openfoam and install tests, which test the
# machine rather than pantopt's memory), and each libFuzzer target for PANTOPT_FUZZ_SECONDS
# (default 30) from its seeds (scripts/fuzz.sh, clang, build-fuzz). docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh -DPANTOPT_WERROR=ON
jobs=$(nproc 2>/dev/null || echo 2)
(cd build && ctest --output-on-failure -j"$jobs" "$@")
[ "${PANTOPT_SANITIZERS:-1}" != 0 ] || exit 0

start=$SECONDS
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g1" \
  -DPANTOPT_SANITIZE=address,undefined -DPANTOPT_BUILD_BENCH=OFF -DPANTOPT_WERROR=ON >/dev/null
cmake --build build-asan -j"$jobs"
(cd build-asan && ctest --output-on-failure -j"$jobs" -LE 'slurm|openfoam|install' "$@")
echo "test: sanitizer build and suite took $((SECONDS - start)) s"
start=$SECONDS
scripts/fuzz.sh "${PANTOPT_FUZZ_SECONDS:-30}"
echo "test: fuzzing took $((SECONDS - start)) s"
