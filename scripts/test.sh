#!/usr/bin/env bash
# Installs what the tests need, builds pantopt with warnings as errors and runs the whole test
# suite with ctest (arguments go to ctest, e.g. -L layering, -LE install, -R Kriging).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh -DPANTOPT_WERROR=ON
cd build
ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" "$@"
