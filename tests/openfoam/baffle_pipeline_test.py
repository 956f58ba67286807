#!/usr/bin/env python3
"""Fast tests of data/pipelines/openfoam-baffle/baffle_case.py that need no OpenFOAM: the case
generator (mesh size, rotation, inflow direction, function object) and the post-processor on a
canned forceCoeffs file in OpenFOAM v1912's format (settle rule, residuals, the result's sums).

  python3 baffle_pipeline_test.py PIPELINE_DIR
"""

import json
import math
import os
import re
import subprocess
import sys
import tempfile
import unittest

PIPELINE = None  # the module, imported in main()
SCRIPT = None

V1912_HEADER = """# Force coefficients
# dragDir       : (1.00000000e+00 0.00000000e+00 0.00000000e+00)
# liftDir       : (0.00000000e+00 1.00000000e+00 0.00000000e+00)
# magUInf       : 9.72222222e+01
#
# Time          \tCd              \tCs              \tCl              \tCmRoll          \t\
CmPitch         \tCmYaw           \tCd(f)           \tCd(r)           \tCs(f)           \t\
Cs(r)           \tCl(f)           \tCl(r)           
"""


def canned_case(folder, cl_final, iterations, decay, amplitude=0.05, partial_last=True):
    """A solved case's files: forceCoeffs of a damped oscillation around cl_final, and a log."""
    coef_dir = os.path.join(folder, "postProcessing", "forceCoeffs", "0")
    os.makedirs(coef_dir)
    with open(os.path.join(coef_dir, "coefficient.dat"), "w") as f:
        f.write(V1912_HEADER)
        for it in range(1, iterations + 1):
            cl = cl_final + amplitude * math.exp(-it / decay) * math.cos(it / 7.0)
            cd = 0.04 + 0.01 * math.exp(-it / decay)
            cols = [cd, 0.0, cl, 0.0, -0.001, 0.0, cd / 2, cd / 2, 0.0, 0.0, cl / 2, cl / 2]
            f.write(f"{it}\t" + "\t".join(f"{c:.8e}" for c in cols) + "\n")
        if partial_last:
            f.write(f"{iterations + 1}\t3.6e-02\t0.0")  # a line still being written
    with open(os.path.join(folder, "log.simpleFoam"), "w") as f:
        for it in (iterations - 1, iterations):
            scale = 1.0 if it < iterations else 0.5
            f.write(f"Time = {it}\n\n")
            for field, r in (("Ux", 2e-5), ("Uy", 8e-5), ("omega", 1e-5), ("k", 7e-7)):
                f.write(f"smoothSolver:  Solving for {field}, Initial residual = {r * scale}, "
                        f"Final residual = 1e-9, No Iterations 2\n")
            f.write(f"GAMG:  Solving for p, Initial residual = {1e-4 * scale}, Final residual "
                    f"= 1e-6, No Iterations 3\n")


def read(case, rel):
    with open(os.path.join(case, rel)) as f:
        return f.read()


class Generator(unittest.TestCase):
    def setUp(self):
        self.section = PIPELINE.load_section(os.path.join(PIPELINE.HERE, "section.toml"),
                                             PIPELINE.DATA_DIR + "/pantographs/generic-1600.toml")

    def vertices(self, text):
        block = text.split("vertices")[1].split(");")[0]
        return [tuple(map(float, m)) for m in re.findall(r"\(([-\d.e+]+) ([-\d.e+]+) ([-\d.e+]+)\)",
                                                         block)]

    def test_coarse_and_medium_cell_counts(self):
        _, coarse = PIPELINE.block_mesh_dict(4.0, 0.2, 0.005, "coarse")
        _, medium = PIPELINE.block_mesh_dict(4.0, 0.2, 0.005, "medium")
        self.assertTrue(8000 <= coarse <= 10000, coarse)  # "about 9k cells"
        self.assertEqual(medium, 4 * coarse)

    def test_positive_angle_lifts_the_leading_edge_about_the_quarter_chord(self):
        text, _ = PIPELINE.block_mesh_dict(5.0, 0.2, 0.005, "coarse")
        v = self.vertices(text)
        self.assertEqual(len(v), 32)
        # vertex (i, j) = j * 4 + i at z-; plate corners (1, 1), (2, 1), (1, 2), (2, 2).
        le_mid_y = (v[5][1] + v[9][1]) / 2
        te_mid_y = (v[6][1] + v[10][1]) / 2
        le_mid_x = (v[5][0] + v[9][0]) / 2
        a = math.radians(5.0)
        self.assertAlmostEqual(le_mid_y, 0.05 * math.sin(a), places=9)
        self.assertAlmostEqual(te_mid_y, -0.15 * math.sin(a), places=9)
        self.assertAlmostEqual(le_mid_x, 0.05 - 0.05 * math.cos(a), places=9)
        # the quarter chord stays where it was; the plate keeps its chord
        chord = math.hypot(v[6][0] - v[5][0], v[6][1] - v[5][1])
        self.assertAlmostEqual(chord, 0.2, places=9)

    def test_upstream_reverses_the_inflow_over_the_same_mesh(self):
        with tempfile.TemporaryDirectory() as d:
            down, up = os.path.join(d, "down"), os.path.join(d, "up")
            PIPELINE.write_case(down, 3.0, +1, 350.0, "coarse", self.section, 500, 1)
            PIPELINE.write_case(up, 3.0, -1, 350.0, "coarse", self.section, 500, 2)
            self.assertEqual(read(down, "system/blockMeshDict"), read(up, "system/blockMeshDict"))
            self.assertIn("uniform (97.22222222 0 0)", read(down, "0/U"))
            self.assertIn("uniform (-97.22222222 0 0)", read(up, "0/U"))
            self.assertIn("dragDir         (-1 0 0)", read(up, "system/controlDict"))
            self.assertIn("liftDir         (0 1 0)", read(up, "system/controlDict"))
            self.assertIn("kOmegaSST", read(up, "constant/turbulenceProperties"))
            self.assertIn("method          simple", read(up, "system/decomposeParDict"))
            self.assertIn("numberOfSubdomains 2", read(up, "system/decomposeParDict"))
            self.assertIn("endTime         500", read(up, "system/controlDict"))

    def test_installation_factor_is_the_table4_fit(self):
        # sum(isolated * installed) / sum(isolated^2) over data/paper/isolated_baffle_350kmh.csv
        self.assertAlmostEqual(self.section["installation_factor"], 2.0418, places=3)
        self.assertAlmostEqual(self.section["three_d_factor"], 1 / (math.sqrt(17) + 4), places=12)
        self.assertAlmostEqual(self.section["span_m"], 0.2)
        self.assertEqual(self.section["support_lift_N"][+1], (16.13, 350.0))
        self.assertEqual(self.section["support_lift_N"][-1], (17.91, 350.0))


class PostProcessor(unittest.TestCase):
    def run_post(self, folder, *extra):
        argv = [sys.executable, SCRIPT, "post", "--case", folder, "--angle", "2", "--direction",
                "downstream", "--speed", "350", "--no-model", "--min-iterations", "300", *extra]
        return subprocess.run(argv, capture_output=True, text=True)

    def test_settled_case_gives_the_section_and_installed_lift(self):
        with tempfile.TemporaryDirectory() as d:
            canned_case(d, 0.25, 600, decay=40.0)
            out = self.run_post(d)
            self.assertEqual(out.returncode, 0, out.stderr)
            r = json.loads(out.stdout.strip().splitlines()[-1])
            q = 0.5 * 1.225 * (350 / 3.6) ** 2
            self.assertAlmostEqual(r["cl"], 0.25, places=6)
            self.assertAlmostEqual(r["section_lift_N_per_m"], q * 0.2 * r["cl"], places=6)
            isolated = r["section_lift_N_per_m"] * 0.2 / (math.sqrt(17) + 4) + 16.13
            self.assertAlmostEqual(r["isolated_baffle_lift_N"], isolated, places=6)
            self.assertAlmostEqual(r["baffle_lift_N"], isolated * r["installation_factor"],
                                   places=6)
            self.assertEqual(r["settled"], 1)
            self.assertEqual(r["iterations"], 600)  # the partial line is not a row
            self.assertLess(r["cl_swing"], 1e-6)
            self.assertEqual(r["residual_p"], 5e-5)  # the last iteration's initial residuals
            self.assertEqual(r["residual_Uy"], 4e-5)
            self.assertNotIn("uplift_N", r)  # --no-model

    def test_unsettled_case_fails_unless_its_swing_counts_as_noise(self):
        with tempfile.TemporaryDirectory() as d:
            canned_case(d, 0.80, 600, decay=1e9, amplitude=0.02)  # oscillates for ever
            out = self.run_post(d)
            self.assertEqual(out.returncode, 1)
            self.assertIn("lift not settled after 600 iterations", out.stderr)
            noise = self.run_post(d, "--unsettled", "noise")
            self.assertEqual(noise.returncode, 0, noise.stderr)
            r = json.loads(noise.stdout.strip().splitlines()[-1])
            self.assertEqual(r["settled"], 0)
            self.assertAlmostEqual(r["cl"], 0.80, delta=0.005)  # tail mean
            self.assertGreater(r["cl_swing"], 0.03)  # about 2 x amplitude

    def test_short_history_is_not_settled(self):
        with tempfile.TemporaryDirectory() as d:
            canned_case(d, 0.25, 150, decay=5.0)  # flat, but fewer than --min-iterations
            self.assertEqual(self.run_post(d).returncode, 1)

    def test_settle_rule_uses_the_absolute_floor_near_zero_lift(self):
        rows = [{"Time": i, "Cl": 1e-5 * (-1) ** i, "Cd": 0.03} for i in range(1, 400)]
        self.assertTrue(PIPELINE.settle_state(rows, 100, 0.005, 2.5e-4, 300)[0])
        rows = [{"Time": i, "Cl": 0.5 + 0.01 * (-1) ** i, "Cd": 0.03} for i in range(1, 400)]
        self.assertFalse(PIPELINE.settle_state(rows, 100, 0.005, 2.5e-4, 300)[0])


def main():
    global PIPELINE, SCRIPT
    folder = os.path.abspath(sys.argv.pop(1))
    SCRIPT = os.path.join(folder, "baffle_case.py")
    sys.path.insert(0, folder)
    sys.dont_write_bytecode = True  # no __pycache__ in the source tree (it would be installed)
    import baffle_case  # noqa: E402
    PIPELINE = baffle_case
    unittest.main(verbosity=2)


if __name__ == "__main__":
    main()
