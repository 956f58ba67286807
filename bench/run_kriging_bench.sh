#!/bin/bash
# Kriging fit/predict benchmark: pantopt's bench_kriging against the peer libraries (OpenTURNS,
# scikit-learn) on the same data files, in one run, with pantopt's speed-ups over the fastest peer.
#
#   bench/run_kriging_bench.sh PEER [--build DIR] [--starts N] [--dims 2,3,5] [--sizes 1000,2000]
#                                   [--peer-rows FILE]
#
# PEER is the folder with kriging_bench.py and data/ (e.g. ../shared/bench). DIR is a build tree
# with the bench_kriging target built (default: build). Prints a table on stdout (the load average
# before and after); the raw JSON rows go to DIR/kriging_bench/{peer,pantopt}.jsonl. --peer-rows
# takes the peers' rows from an earlier kriging_peers.py run instead of running them again.
set -euo pipefail

usage() { sed -n '5,11p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
[[ $# -ge 1 ]] || usage
peer=$(cd "$1" && pwd)
shift
build=build starts=1 dims=2,3,5 sizes=1000,2000 peer_rows=
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --starts) starts=$2; shift 2 ;;
    --dims) dims=$2; shift 2 ;;
    --sizes) sizes=$2; shift 2 ;;
    --peer-rows) peer_rows=$2; shift 2 ;;
    *) usage ;;
  esac
done

here=$(cd "$(dirname "$0")" && pwd)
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
echo "start: $(date -u '+%F %T') UTC, load average $(cut -d' ' -f1-3 /proc/loadavg)"
IFS=, read -ra dim_list <<< "$dims"
IFS=, read -ra size_list <<< "$sizes"
for d in "${dim_list[@]}"; do
  for n in "${size_list[@]}"; do
    "$exe" --train "$peer/data/d${d}_train_n${n}.csv" --test "$peer/data/d${d}_test.csv" \
      --starts "$starts" >> "$out/pantopt.jsonl"
  done
done
if [[ -n "$peer_rows" ]]; then
  cp "$peer_rows" "$out/peer.jsonl"
else
  /usr/bin/python3 "$here/kriging_peers.py" "$peer" --dims "$dims" --sizes "$sizes" \
    > "$out/peer.jsonl"
fi
echo "end:   $(date -u '+%F %T') UTC, load average $(cut -d' ' -f1-3 /proc/loadavg)"

/usr/bin/python3 - "$out/pantopt.jsonl" "$out/peer.jsonl" <<'PY'
import json, sys
ours = {(r["d"], r["n"]): r for r in map(json.loads, open(sys.argv[1]))}
peers = {}
for r in map(json.loads, open(sys.argv[2])):
    if r.get("lib") == "gemm":
        print(f"numpy/BLAS dgemm 2000 x 2000: {r['gemm_gflops_2000']:.1f} GFlop/s "
              f"(load {' '.join(r['load'])} when the peers started)")
    if r.get("status") == "ok":
        peers[(r["lib"], r["d"], r["n"])] = r
print("times in s; x = fastest peer's time / pantopt's (speed-up); rmse ratio = pantopt / best "
      "peer; dll = pantopt's log-lik - best peer's")
head = (f"{'d':>2} {'n':>5} {'lib':>7} | {'fit_s':>8} {'mean+var_s':>10} {'mean_s':>8} | "
        f"{'rmse':>9} {'loglik':>10}")
print(head)
for (d, n), r in sorted(ours.items()):
    rows = [("pantopt", r["fit_s"], r["predict_s"], r["predict_mean_s"], r["rmse"],
             r["log_likelihood"])]
    got = [peers[(lib, d, n)] for lib in ("ot", "sk") if (lib, d, n) in peers]
    for lib in ("ot", "sk"):
        p = peers.get((lib, d, n))
        if p is None:
            print(f"{d:>2} {n:>5} {lib:>7} | peer run missing, failed or timed out")
            continue
        rows.append((lib, p["fit_s"], p["predict_s"], p["predict_mean_s"], p["rmse"], p["loglik"]))
    for lib, fit, pred, mean, rmse, ll in rows:
        print(f"{d:>2} {n:>5} {lib:>7} | {fit:8.3f} {pred:10.4f} {mean:8.4f} | {rmse:9.3e} {ll:10.1f}")
    if got:
        fx = min(p["fit_s"] for p in got) / r["fit_s"]
        px = min(p["predict_s"] for p in got) / r["predict_s"]
        mx = min(p["predict_mean_s"] for p in got) / r["predict_mean_s"]
        rr = r["rmse"] / min(p["rmse"] for p in got)
        dll = r["log_likelihood"] - max(p["loglik"] for p in got)
        print(f"{d:>2} {n:>5} {'ratio':>7} | {fx:7.2f}x {px:9.2f}x {mx:7.2f}x | {rr:9.3f} {dll:+10.1f}")
PY
