#!/usr/bin/python3
"""Evaluations pantopt needs to a verified equalisation angle, on benchmark cases with known answers.

    bench/campaign_bench.py --pantopt build/app/pantopt --truth PATH/truth.py --cases PATH/cases.json
                            [--window 0:1000] [--case NAME ...] [--tolerance 0.05] [--out DIR]

For each case a campaign file is written that runs `truth.py eval` through pantopt's `command`
evaluator (direction names down/up, initial design -17, 0, 17 deg, 350 km/h, 80 N static uplift);
`pantopt run --json` runs it; the reported angle is compared with the case's theta_star. The limit
on the error is tolerance + 0.1 x noise_sd deg, the limit on evaluations 12 for noise-free cases and
20 for noisy ones (verification included). A case reported infeasible (no angle keeps both contact
forces in the window) is answered by its least-violating angle and is not compared with theta_star. Prints one JSON object per case on stdout and a table on
stderr; exits 1 when a case misses either limit.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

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
argv = ["/usr/bin/python3", "{truth}", "eval", "--case", "{case}", "--cases", "{cases}",
        "--angle", "{{angle_deg}}", "--direction", "{{direction}}", "--speed", "{{speed_kmh}}"]
direction_names = {{ downstream = "down", upstream = "up" }}
timeout_s = 60

[design]
angles_deg = [-17, 0, 17]

[refine]
tolerance_deg = {tol}
max_evaluations = {budget}
{surrogate}"""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pantopt", required=True)
    ap.add_argument("--truth", required=True)
    ap.add_argument("--cases", required=True)
    ap.add_argument("--case", action="append")
    ap.add_argument("--window", default="0:1000")
    ap.add_argument("--tolerance", type=float, default=0.05)
    ap.add_argument("--budget", type=int, default=30)
    ap.add_argument("--surrogate", default="", help="extra TOML appended, e.g. a [surrogate] table")
    ap.add_argument("--out")
    a = ap.parse_args()
    cases = json.load(open(a.cases))["cases"]
    if a.case:
        cases = [c for c in cases if c["name"] in a.case]
    wmin, wmax = a.window.split(":")
    out = a.out or tempfile.mkdtemp(prefix="pantopt-bench-")
    os.makedirs(out, exist_ok=True)
    failures = 0
    print(f"{'case':8} {'theta*':>8} {'pantopt':>8} {'error':>7} {'limit':>6} {'evals':>5} {'max':>4} "
          f"{'verified':>8} {'feasible':>8}", file=sys.stderr)
    for c in cases:
        name = c["name"]
        path = os.path.join(out, f"{name}.toml")
        with open(path, "w") as fh:
            fh.write(CAMPAIGN.format(name=name, wmin=wmin, wmax=wmax, truth=os.path.abspath(a.truth),
                                     case=name, cases=os.path.abspath(a.cases), tol=a.tolerance,
                                     budget=a.budget, surrogate=a.surrogate))
        for suffix in (".db", ".db-wal", ".db-shm"):
            if os.path.exists(os.path.join(out, name + suffix)):
                os.remove(os.path.join(out, name + suffix))
        run = subprocess.run([a.pantopt, "run", path, "--json"], capture_output=True, text=True)
        if run.returncode != 0:
            print(json.dumps({"case": name, "error": run.stderr.strip()}))
            failures += 1
            continue
        r = json.loads(run.stdout)
        noise = c.get("noise_sd", 0.0)
        limit = a.tolerance + 0.1 * noise
        max_evals = 20 if noise > 0 else 12
        error = abs(r["angle_deg"] - c["theta_star"])
        # An infeasible case is answered by its least-violating angle, which need not be theta_star.
        ok = (error <= limit or not r["feasible"]) and r["evaluations"] <= max_evals and r["verified"]
        failures += 0 if ok else 1
        row = {"case": name, "theta_star": c["theta_star"], "angle_deg": r["angle_deg"],
               "error_deg": error, "limit_deg": limit, "evaluations": r["evaluations"],
               "max_evaluations": max_evals, "verified": r["verified"], "feasible": r["feasible"],
               "broken_limits": r.get("broken_limits", []), "ok": ok}
        print(json.dumps(row))
        print(f"{name:8} {c['theta_star']:8.3f} {r['angle_deg']:8.3f} {error:7.3f} {limit:6.2f} "
              f"{r['evaluations']:5d} {max_evals:4d} {str(r['verified']):>8} {str(r['feasible']):>8}"
              + ("" if ok else "  <-- MISSED"), file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
