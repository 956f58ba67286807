#!/usr/bin/env bash
# Installs pantopt's build and test dependencies from Debian 12 packages (run as root), then
# configures and builds pantopt in build/. Safe to re-run: installed packages and an up-to-date
# build are left as they are. Arguments are passed to the configure step as cmake options, e.g.
#   scripts/setup.sh -DPANTOPT_WERROR=ON       # warnings as errors (scripts/test.sh, CI)
# (cmake keeps them in build/CMakeCache.txt for later runs).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config git python3
  libeigen3-dev libceres-dev coinor-libipopt-dev libsqlite3-dev sqlite3
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libboost-dev libgtest-dev
  libopenblas-dev                      # the Kriging's large factorisations (Eigen's kernels without it)
  slurmctld slurmd slurm-client munge  # the `slurm` tests start a one-node cluster of their own
  openfoam                             # the OpenFOAM pipeline and its `openfoam` test
  gnuplot-nox chromium                 # `pantopt report` plots; the report test's headless browser
  libbenchmark-dev                     # bench/ micro-benchmarks (Google Benchmark)
  clang libclang-rt-14-dev             # libFuzzer targets and the sanitizer build
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j"$jobs"
