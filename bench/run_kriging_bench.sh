#!/bin/bash
# Kriging fit/predict benchmark: pantopt's bench_kriging against the peer libraries (OpenTURNS,
# scikit-learn) on the same data files, with the ratios pantopt / peer. Not run by CI.
#
#   bench/run_kriging_bench.sh PEER [--build DIR] [--starts N] [--dims 2,3,5] [--sizes 200,1000]
#
# PEER is the folder with kriging_bench.py and data/ (e.g. ../shared/bench). DIR is a build tree
# with the bench_kriging target built (default: build). Prints a table on stdout; the raw JSON
# rows go to DIR/kriging_bench/{peer,pantopt}.jsonl.
set -euo pipefail

usage() { sed -n '5,9p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
[[ $# -ge 1 ]] || usage
peer=$(cd "$1" && pwd)
shift
build=build starts=1 dims=2,3,5 sizes=200,1000
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --starts) starts=$2; shift 2 ;;
    --dims) dims=$2; shift 2 ;;
    --sizes) sizes=$2; shift 2 ;;
    *) usage ;;
  esac
done

exe="$build/bench/bench_kriging"
[[ -x "$exe" ]] || { echo "no $exe: cmake --build $build --target bench_kriging" >&2; exit 2; }
[[ -f "$peer/kriging_bench.py" ]] || { echo "no kriging_bench.py in $peer" >&2; exit 2; }
if ! /usr/bin/python3 -c 'import sklearn, openturns' 2>/dev/null; then
  echo "the peers need Debian's python3-sklearn and python3-openturns, and OpenBLAS for fair" >&2
  echo "timings: apt-get install python3-openturns python3-sklearn libopenblas0-pthread" >&2
  exit 2
fi

out="$build/kriging_bench"
mkdir -p "$out"
: > "$out/pantopt.jsonl"
IFS=, read -ra dim_list <<< "$dims"
IFS=, read -ra size_list <<< "$sizes"
for d in "${dim_list[@]}"; do
  for n in "${size_list[@]}"; do
    "$exe" --train "$peer/data/d${d}_train_n${n}.csv" --test "$peer/data/d${d}_test.csv" \
      --starts "$starts" >> "$out/pantopt.jsonl"
  done
done
/usr/bin/python3 "$peer/kriging_bench.py" run --dims "$dims" --sizes "$sizes" \
  --out "$out/peer_results.json" > "$out/peer.jsonl" 2> "$out/peer_table.txt"

/usr/bin/python3 - "$out/pantopt.jsonl" "$out/peer.jsonl" <<'PY'
import json, sys
ours = {(r["d"], r["n"]): r for r in map(json.loads, open(sys.argv[1]))}
peers = {}
for r in map(json.loads, open(sys.argv[2])):
    if r.get("status") == "ok":
        peers[(r["lib"], r["d"], r["n"])] = r
def ratio(a, b):
    return f"{a / b:7.2f}" if b else "      -"
print(f"{'d':>2} {'n':>5} {'peer':>4} | {'fit_s':>7} {'peer':>7} {'ratio':>7} | {'pred_s':>7} {'peer':>7} "
      f"{'ratio':>7} | {'rmse':>9} {'peer':>9} {'ratio':>7} | {'loglik':>9} {'peer':>9}")
for (d, n), r in sorted(ours.items()):
    for lib in ("ot", "sk"):
        p = peers.get((lib, d, n))
        if p is None:
            print(f"{d:>2} {n:>5} {lib:>4} | peer run missing or failed")
            continue
        print(f"{d:>2} {n:>5} {lib:>4} | {r['fit_s']:7.3f} {p['fit_s']:7.3f} {ratio(r['fit_s'], p['fit_s'])} | "
              f"{r['predict_s']:7.3f} {p['predict_s']:7.3f} {ratio(r['predict_s'], p['predict_s'])} | "
              f"{r['rmse']:9.3e} {p['rmse']:9.3e} {ratio(r['rmse'], p['rmse'])} | "
              f"{r['log_likelihood']:9.1f} {p['loglik']:9.1f}")
PY
