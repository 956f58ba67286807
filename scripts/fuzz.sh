#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang (build directory build-fuzz, -DPANTOPT_FUZZ=ON:
# coverage, AddressSanitizer, UndefinedBehaviorSanitizer) and runs them side by side, each for
# SECONDS (default 60) from its committed seeds in fuzz/corpus/<target>/ (copied; what a run adds
# stays in build-fuzz/corpus/). Exits non-zero when a target found something; the input that
# caused it is written to build-fuzz/findings/ (replay: build-fuzz/fuzz/<target> build-fuzz/findings/<file>).
#
#   scripts/fuzz.sh            # each target 60 s
#   scripts/fuzz.sh 300        # each target 5 min
#   scripts/fuzz.sh 30 fuzz_json_result
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_campaign_file fuzz_evaluation_csv fuzz_json_result)
build=build-fuzz
jobs=$(nproc 2>/dev/null || echo 2)

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g1" \
  -DCMAKE_CXX_COMPILER=clang++ -DPANTOPT_FUZZ=ON -DBUILD_TESTING=OFF -DPANTOPT_BUILD_BENCH=OFF \
  "${launcher[@]}" >/dev/null
cmake --build "$build" -j"$jobs" --target "${targets[@]}"

# The targets run side by side (libFuzzer is single-threaded; on 2 cores three targets of 60 s
# take about 65 s of wall time, each with 40 s or more of CPU).
mkdir -p "$build/findings"
pids=()
# An aborted run (Ctrl-C, a CI timeout) takes the fuzzers with it.
trap '[ ${#pids[@]} -eq 0 ] || kill "${pids[@]}" 2>/dev/null || true' EXIT
for target in "${targets[@]}"; do
  seeds="fuzz/corpus/${target#fuzz_}"
  corpus="$build/corpus/${target#fuzz_}"
  mkdir -p "$corpus"
  for seed in "$seeds"/*; do
    [ -e "$corpus/${seed##*/}" ] || cp "$seed" "$corpus/"
  done
  echo "fuzz: $target for $seconds s (seeds $seeds)"
  "$build/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/findings/$target-" "$corpus" \
    >"$build/$target.log" 2>&1 &
  pids+=($!)
done
found=()
for i in "${!targets[@]}"; do
  target=${targets[$i]}
  if wait "${pids[$i]}"; then
    echo "fuzz: $target: $(grep -E '^stat::(number_of_executed_units|new_units_added)' \
      "$build/$target.log" | tr '\n' ' ')"
  else
    tail -n 60 "$build/$target.log"
    found+=("$target")
  fi
done
if [ ${#found[@]} -gt 0 ]; then
  echo "fuzz: ${found[*]} found a problem; the inputs are in $build/findings/" >&2
  exit 1
fi
echo "fuzz: no finding in ${targets[*]}"
