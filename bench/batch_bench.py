#!/usr/bin/python3
"""Waves and evaluations to a verified equalisation angle at max_parallel 1, 2 and 4.

    bench/batch_bench.py --pantopt build/app/pantopt --truth PATH/truth.py --cases PATH/cases.json
                         [--window 0:1000] [--parallel 1,2,4] [--case NAME ...] [--tolerance 0.05]
                         [--cache DIR] [--jobs N] [--out DIR]

Each case runs the campaign of bench/campaign_bench.py (`command` evaluator on `truth.py eval`,
design -17, 0, 17 deg, 350 km/h, 80 N, tolerance 0.05 deg, budget 30, default surrogate) with
`[executor] max_parallel = P` and `batch` left to its default. A wave is up to P evaluations
running at once; a step that runs k new evaluations takes ceil(k / P) waves (the campaign's wall
time in units of one evaluation). Printed per case and P: evaluations, waves after the initial
design, evaluations over those of P = 1, the smallest distance between two angles of one batch,
and the farthest angle proposed from the estimate once its root sd was within the tolerance.
Limits checked (P = 4): verified, angle within tolerance + 0.1 x noise_sd of theta_star (unless
reported infeasible), at most 3 waves after the design, at most 1.3 x the evaluations of P = 1, no
two angles of one batch closer than the tolerance, nothing proposed beyond 3 tolerances of a pinned
estimate; the summary line gives the median waves. `--cache DIR` keeps each `truth.py eval` answer
in DIR (truth.py is deterministic, noise included, so the answers are the same; it only saves the
interpreter's start-up). One JSON object per run on stdout, the table on stderr; exit 1 when a
limit is missed.
"""
import argparse
import concurrent.futures
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

CAMPAIGN = """[campaign]
name = "{name}"
store = "{name}.db"

[problem]
angle_deg = [-17.0, 17.0]
speed_kmh = 350
static_uplift_N = 80
window_N = [{wmin}, {wmax}]

[evaluator]
kind = "command"
argv = [{program}, "eval", "--case", "{case}", "--cases", "{cases}",
        "--angle", "{{angle_deg}}", "--direction", "{{direction}}", "--speed", "{{speed_kmh}}"]
direction_names = {{ downstream = "down", upstream = "up" }}
timeout_s = 120

[executor]
kind = "local"
max_parallel = {parallel}

[design]
angles_deg = [-17, 0, 17]

[refine]
tolerance_deg = {tol}
max_evaluations = {budget}
"""

CACHED = """#!/bin/sh
# truth.py eval with its answers kept in {cache} (truth.py is deterministic).
key=$(printf '%s\\n' "$@" | md5sum | cut -d' ' -f1)
file="{cache}/$key"
if [ -s "$file" ]; then cat "$file"; exit 0; fi
out=$(/usr/bin/python3 "{truth}" "$@") || exit $?
printf '%s\\n' "$out" > "$file.$$" && mv "$file.$$" "$file"
printf '%s\\n' "$out"
"""


def run_case(a, out, program, case, parallel):
    name = f"{case['name']}-p{parallel}"
    path = os.path.join(out, f"{name}.toml")
    wmin, wmax = a.window.split(":")
    with open(path, "w") as fh:
        fh.write(CAMPAIGN.format(name=name, wmin=wmin, wmax=wmax, program=program,
                                 case=case["name"], cases=os.path.abspath(a.cases),
                                 parallel=parallel, tol=a.tolerance, budget=a.budget))
    for suffix in (".db", ".db-wal", ".db-shm"):
        if os.path.exists(os.path.join(out, name + suffix)):
            os.remove(os.path.join(out, name + suffix))
    started = time.monotonic()
    run = subprocess.run([a.pantopt, "run", path, "--json", "--log-format", "json"],
                         capture_output=True, text=True)
    seconds = time.monotonic() - started
    if run.returncode != 0:
        return {"case": case["name"], "parallel": parallel, "error": run.stderr.strip()[-2000:]}
    r = json.loads(run.stdout)
    events = [json.loads(line) for line in run.stderr.splitlines() if line.startswith("{")]
    proposals = [e["angles_deg"] for e in events if e.get("event") == "proposal"]
    iterations = r["iterations"]
    counts = [it["evaluations"] for it in iterations]
    waves = sum(math.ceil((b - c) / parallel) for c, b in zip(counts, counts[1:]))
    if r["evaluations"] > counts[-1]:  # evaluations after the last fit (a stop on the budget)
        waves += math.ceil((r["evaluations"] - counts[-1]) / parallel)
    spacing = min((abs(x - y) for p in proposals for i, x in enumerate(p) for y in p[i + 1:]),
                  default=None)
    far = 0.0
    for it, p in zip(iterations, proposals):
        if it["sd_deg"] is not None and it["sd_deg"] <= a.tolerance:
            far = max([far] + [abs(x - it["angle_deg"]) for x in p])
    noise = case.get("noise_sd", 0.0)
    error = abs(r["angle_deg"] - case["theta_star"])
    return {"case": case["name"], "parallel": parallel, "evaluations": r["evaluations"],
            "design_evaluations": counts[0], "waves_after_design": waves,
            "batches": proposals, "min_batch_spacing_deg": spacing, "far_when_pinned_deg": far,
            "verified": r["verified"], "feasible": r["feasible"], "angle_deg": r["angle_deg"],
            "theta_star": case["theta_star"], "error_deg": error,
            "limit_deg": a.tolerance + 0.1 * noise, "seconds": seconds}


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pantopt", required=True)
    ap.add_argument("--truth", required=True)
    ap.add_argument("--cases", required=True)
    ap.add_argument("--case", action="append")
    ap.add_argument("--window", default="0:1000")
    ap.add_argument("--parallel", default="1,2,4")
    ap.add_argument("--tolerance", type=float, default=0.05)
    ap.add_argument("--budget", type=int, default=30)
    ap.add_argument("--cache")
    ap.add_argument("--jobs", type=int, default=1, help="campaigns run at once")
    ap.add_argument("--out")
    a = ap.parse_args()
    cases = json.load(open(a.cases))["cases"]
    if a.case:
        cases = [c for c in cases if c["name"] in a.case]
    parallels = [int(p) for p in a.parallel.split(",")]
    out = a.out or tempfile.mkdtemp(prefix="pantopt-batch-bench-")
    os.makedirs(out, exist_ok=True)
    program = f'"/usr/bin/python3", "{os.path.abspath(a.truth)}"'
    if a.cache:
        os.makedirs(a.cache, exist_ok=True)
        script = os.path.join(out, "truth-cached.sh")
        with open(script, "w") as fh:
            fh.write(CACHED.format(cache=os.path.abspath(a.cache), truth=os.path.abspath(a.truth)))
        program = f'"/bin/sh", "{script}"'
    jobs = [(c, p) for c in cases for p in parallels]
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        rows = list(pool.map(lambda job: run_case(a, out, program, *job), jobs))
    by = {(r["case"], r["parallel"]): r for r in rows}
    failures = 0
    head = f"{'case':6} " + " ".join(f"{'P=' + str(p) + ' ev/waves':>14}" for p in parallels)
    print(head + f" {'ratio':>5} {'spacing':>7} {'far':>5} {'error':>6}  result", file=sys.stderr)
    waves4 = []
    for c in cases:
        cells, ok, last = [], True, None
        base = by.get((c["name"], 1))
        for p in parallels:
            r = by[(c["name"], p)]
            if "error" in r:
                cells.append(f"{'error':>14}")
                ok = False
                print(json.dumps(r))
                continue
            if base and "error" not in base:
                r["ratio_to_one_at_a_time"] = r["evaluations"] / base["evaluations"]
            good = r["verified"] and (r["error_deg"] <= r["limit_deg"] or not r["feasible"])
            if p == 4:
                waves4.append(r["waves_after_design"])
                good = good and r["waves_after_design"] <= 3
                good = good and r.get("ratio_to_one_at_a_time", 1.0) <= 1.3
                good = good and (r["min_batch_spacing_deg"] is None
                                 or r["min_batch_spacing_deg"] >= a.tolerance - 1e-9)
                good = good and r["far_when_pinned_deg"] <= 3 * a.tolerance + 1e-9
            r["ok"] = good
            ok = ok and good
            print(json.dumps(r))
            cells.append(f"{str(r['evaluations']) + ' / ' + str(r['waves_after_design']):>14}")
            last = r
        failures += 0 if ok else 1
        spacing = last.get("min_batch_spacing_deg") if last else None
        print(f"{c['name']:6} " + " ".join(cells) +
              f" {last.get('ratio_to_one_at_a_time', float('nan')) if last else float('nan'):5.2f}"
              f" {spacing if spacing is not None else float('nan'):7.3f}"
              f" {last['far_when_pinned_deg'] if last else float('nan'):5.3f}"
              f" {last['error_deg'] if last else float('nan'):6.3f}  " + ("ok" if ok else "MISSED"),
              file=sys.stderr)
    if waves4:
        print(f"P=4: waves after the design median {statistics.median(waves4)}, max {max(waves4)}",
              file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
