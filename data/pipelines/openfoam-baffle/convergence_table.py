#!/usr/bin/env python3
"""Markdown table of every run of a campaign's work folder: the convergence record each run's
baffle_case.py result carries (last JSON line of <run_dir>/stdout.txt), and Slurm's elapsed time
when a job id is given in job.sh's folder (not needed).

  python3 convergence_table.py data/campaigns/openfoam-baffle-350.work
"""

import json
import os
import sys


def last_json(path):
    try:
        with open(path) as f:
            lines = [ln for ln in f if ln.lstrip().startswith("{")]
        return json.loads(lines[-1]) if lines else None
    except (OSError, json.JSONDecodeError):
        return None


def main():
    work = sys.argv[1]
    print("| run | Cl | Cd | iterations | Cl swing (last 100) | residual p | residual Ux | "
          "solver CPU s | wall s | baffle lift N | uplift N |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name in sorted(os.listdir(work)):
        r = last_json(os.path.join(work, name, "stdout.txt"))
        if r is None:
            print(f"| {name} | (no result) |||||||||")
            continue
        print(f"| {name} | {r['cl']:.4f} | {r['cd']:.4f} | {r['iterations']} | "
              f"{r['cl_swing']:.1e} | {r.get('residual_p', float('nan')):.1e} | "
              f"{r.get('residual_Ux', float('nan')):.1e} | {r.get('solver_cpu_s', 0):.1f} | "
              f"{r['wall_time_s']:.0f} | {r['baffle_lift_N']:.2f} | {r.get('uplift_N', 0):.2f} |")


if __name__ == "__main__":
    main()
