#!/usr/bin/env python3
"""One coarse case of data/pipelines/openfoam-baffle/ end to end with Debian's OpenFOAM (label
`openfoam`): blockMesh, simpleFoam to a settled lift, the result JSON, checked against thin-aerofoil
theory at a small angle and against the built-in model's no-baffle uplift.

Thin-aerofoil theory gives Cl = 2 pi alpha for a flat plate (0.2193 at 2 deg). The coarse RANS
section (a 2.5 % thick plate with square edges, wall functions, 8.6k cells) gives about 15 % more
(measured: 0.253 at 2 deg, 0.531 at 4 deg; thickness alone adds about 0.77 t/c = 2 %, viscosity
takes some away, and the rest is the coarse mesh and the blunt edges). The accepted band is
0.85 <= Cl / (2 pi alpha) <= 1.35: it catches a wrong sign, a lost factor of 2 (Aref, the span
depth, q) or a reversed direction, not a 10 % physics error.

  python3 coarse_case_test.py PIPELINE_DIR PANTOPT WORK_DIR
"""

import json
import math
import os
import shutil
import subprocess
import sys
import time

ANGLE_DEG = 2.0
BAND = (0.85, 1.35)


def fail(msg):
    print(f"FAIL: {msg}", file=sys.stderr)
    sys.exit(1)


def main():
    pipeline, pantopt, work = (os.path.abspath(a) for a in sys.argv[1:4])
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    argv = [sys.executable, os.path.join(pipeline, "baffle_case.py"), "--angle", str(ANGLE_DEG),
            "--direction", "knuckle-downstream", "--speed", "350", "--mesh", "coarse",
            "--pantopt", pantopt, "--max-iterations", "1500"]
    env = {k: v for k, v in os.environ.items() if k != "WM_PROJECT_DIR"}  # it sets its own
    t0 = time.monotonic()
    out = subprocess.run(argv, cwd=work, env=env, capture_output=True, text=True)
    wall = time.monotonic() - t0
    sys.stderr.write(out.stderr)
    if out.returncode != 0:
        fail(f"pipeline exit {out.returncode}: {out.stderr.strip().splitlines()[-1:]}")
    r = json.loads(out.stdout.strip().splitlines()[-1])
    thin = 2.0 * math.pi * math.radians(ANGLE_DEG)
    ratio = r["cl"] / thin
    print(f"Cl {r['cl']:.4f} at {ANGLE_DEG} deg, thin aerofoil {thin:.4f}, ratio {ratio:.3f}; "
          f"Cd {r['cd']:.4f}; {r['iterations']} iterations, swing {r['cl_swing']:.2e}; "
          f"{r['cells']} cells; {wall:.0f} s")
    if not r["cl"] > 0:
        fail(f"a positive angle knuckle-downstream must lift: Cl {r['cl']}")
    if not BAND[0] <= ratio <= BAND[1]:
        fail(f"Cl / (2 pi alpha) = {ratio:.3f} outside {BAND}")
    if r["settled"] != 1 or r["cl_swing_rel"] > 0.005:
        fail(f"not settled: {r}")
    if not 300 <= r["iterations"] < 1500:
        fail(f"stopped at {r['iterations']} iterations: the force criterion did not stop it")
    for field in ("Ux", "Uy", "p", "k", "omega"):
        if not 0 < r[f"residual_{field}"] < 1e-2:
            fail(f"residual_{field} = {r.get('residual_' + field)}")
    if not 0.01 < r["cd"] < 0.1:
        fail(f"Cd {r['cd']}")
    q = 0.5 * 1.225 * (350 / 3.6) ** 2
    if abs(r["section_lift_N_per_m"] - q * 0.2 * r["cl"]) > 1e-6:
        fail("section lift is not q c Cl")
    if abs(r["uplift_N"] - (r["no_baffle_uplift_N"] + r["baffle_lift_N"])) > 1e-9:
        fail("uplift_N is not no-baffle uplift + baffle lift")
    model = subprocess.run([pantopt, "eval", "--angle", "none", "--direction", "downstream",
                            "--speed", "350", "--json"], capture_output=True, text=True, check=True)
    no_baffle = json.loads(model.stdout)["uplift_N"]
    if abs(r["no_baffle_uplift_N"] - no_baffle) > 1e-9:
        fail(f"no-baffle uplift {r['no_baffle_uplift_N']} != pantopt eval's {no_baffle}")
    if os.path.exists(os.path.join(work, "openfoam-case", "constant", "polyMesh")):
        fail("without --keep the mesh is removed")
    print("OK")


if __name__ == "__main__":
    main()
