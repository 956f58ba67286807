#!/usr/bin/env python3
"""The isolated-baffle study of the paper (section 5.2) as a pantopt `command` pipeline.

One evaluation = one 2-D steady RANS case of the baffle's section (a flat plate, section.toml) at
a set angle, running direction and speed, run with Debian's OpenFOAM (v1912):

  generate  blockMesh H-grid around the plate, rotated by the angle about the quarter chord;
            simpleFoam (SIMPLEC), k-omega SST with wall functions, freestream far field, the
            forceCoeffs function object on the plate.
  run       blockMesh, (decomposePar, mpirun -np N) simpleFoam; this script follows the lift
            coefficient in the function object's file and, once it has settled (its swing over the
            last `window` iterations within `rel_tol` of its mean), sets stopAt writeNow with
            foamDictionary: the run stops on the force, not on the residuals.
  post      the result JSON (pantopt's "The result", docs/campaign-file.md) on stdout's last line.

Sign convention (the built-in model's, pantopt/pantograph/baffle_aero.hpp): knuckle-downstream =
air along +x, which sees the set angle as it is (a positive angle lifts the leading edge: positive
lift); knuckle-upstream reverses the inflow over the same mesh, so the section sees minus the
angle. Lift is +y (up) in both directions.

Result: installed baffle lift = (section lift per unit span x span x 3-D factor + the support's
lift) x installation factor (both from Table 4; section.toml says how); uplift_N = the built-in
model's uplift without a baffle (`pantopt eval --angle none --json`) + that lift (the paper: the
baffle's lift reaches the contact whole).

Exit status: 0 with the JSON; 1 (reason on stderr) when OpenFOAM fails or the lift did not settle
within --max-iterations (unless --unsettled noise: then the tail mean is reported with its swing);
2 on bad arguments.

  python3 baffle_case.py --angle 4 --direction downstream --speed 350 --mesh coarse
  python3 baffle_case.py post --case DIR ...      # post-process a finished case again
"""

import argparse
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
DATA_DIR = os.path.normpath(os.path.join(HERE, "..", ".."))
RHO = 1.225  # kg/m^3, pantopt's air density (baffle_aero.hpp)
NU = 1.5e-5  # m^2/s, air at 15 C
DEPTH = 0.01  # m, the 2-D mesh's thickness in z (one cell)

# Mesh levels: cells per block edge. x: far field, chord; y: far field, plate thickness. The
# plate edge cells and the wall-normal first cell are sizes in m (wall functions: y+ about 50).
MESH_LEVELS = {
    "coarse": {"n_far_x": 30, "n_chord": 60, "n_far_y": 35, "n_thick": 4,
               "edge_cell_m": 1.2e-3, "wall_cell_m": 4e-4},
    "medium": {"n_far_x": 60, "n_chord": 120, "n_far_y": 70, "n_thick": 8,
               "edge_cell_m": 0.6e-3, "wall_cell_m": 2e-4},
}
DOMAIN_CHORDS = 10.0  # far field this many chords from the plate on every side

# SIMPLE settings: "simplec" (consistent, U 0.9) converges fastest; "simple" (p 0.3, U 0.7, k and
# omega 0.7) is more damped.
RELAXATION = {
    "simplec": """SIMPLE
{
    nNonOrthogonalCorrectors 0;
    consistent      yes;
}
relaxationFactors
{
    equations
    {
        U               0.9;
        ".*"            0.7;
    }
}
""",
    "simple": """SIMPLE
{
    nNonOrthogonalCorrectors 0;
    consistent      no;
}
relaxationFactors
{
    fields
    {
        p               0.3;
    }
    equations
    {
        U               0.7;
        ".*"            0.7;
    }
}
""",
}

DIRECTIONS = {
    "downstream": +1, "knuckle-downstream": +1, "down": +1,
    "upstream": -1, "knuckle-upstream": -1, "up": -1,
}


class PipelineError(Exception):
    pass


# ----------------------------------------------------------------------------- configuration

def load_section(section_file, geometry_file):
    """The section and installation: section.toml, dimensions from the geometry file if given."""
    with open(section_file, "rb") as f:
        sec = tomllib.load(f)
    out = {
        "chord_m": float(sec["chord_m"]),
        "thickness_m": float(sec["thickness_m"]),
        "span_each_m": float(sec["span_each_m"]),
        "count": int(sec.get("count", 1)),
        "span_source": "section.toml",
    }
    geometry = {}
    if geometry_file:
        with open(geometry_file, "rb") as f:
            geometry = tomllib.load(f)
        baffles = geometry.get("components", {}).get("baffles")
        if baffles is None:
            raise PipelineError(f"{geometry_file}: no [components.baffles] to put the lift on")
        if "span_m" in baffles:
            out["span_each_m"] = float(baffles["span_m"])
            out["span_source"] = os.path.basename(geometry_file)
        if "chord_m" in baffles:
            out["chord_m"] = float(baffles["chord_m"])
        if "count" in baffles:
            out["count"] = int(baffles["count"])
    out["span_m"] = out["span_each_m"] * out["count"]
    aspect = out["span_each_m"] / out["chord_m"]
    a0 = 2.0 * math.pi
    k = a0 / (math.pi * aspect)
    out["aspect_ratio"] = aspect
    out["three_d_factor"] = 1.0 / (math.sqrt(1.0 + k * k) + k) if sec.get(
        "three_d", "helmbold") == "helmbold" else 1.0
    table = os.path.join(DATA_DIR, sec["installation_table"])
    rows = table4_rows(table)
    if "installation_factor" in sec:
        out["installation_factor"] = float(sec["installation_factor"])
    else:
        out["installation_factor"] = installation_factor(rows, table)
    # The support's lift: the isolated baffle's lift at 0 deg per direction (N at the table's
    # speed, scaled with q); "none" leaves it out.
    out["support_lift_N"] = {}
    if sec.get("support_lift", "table4") == "table4":
        for r in rows:
            if float(r["angle_deg"]) == 0.0:
                sign = DIRECTIONS[r["direction"]]
                out["support_lift_N"][sign] = (float(r["isolated_lift_N"]),
                                               float(r["speed_kmh"]))
        if len(out["support_lift_N"]) != 2:
            raise PipelineError(f"{table}: no 0 deg row for each direction")
    return out


def table4_rows(csv_path):
    rows, header = [], None
    with open(csv_path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            cells = line.split(",")
            if header is None:
                header = cells
                continue
            rows.append(dict(zip(header, cells)))
    return rows


def installation_factor(rows, csv_path):
    """Least-squares ratio installed / isolated through the origin over Table 4's rows."""
    num = den = 0.0
    for row in rows:
        iso, inst = float(row["isolated_lift_N"]), float(row["installed_lift_N"])
        num += iso * inst
        den += iso * iso
    if den <= 0.0:
        raise PipelineError(f"{csv_path}: no isolated/installed lift rows")
    return num / den


def support_lift_N(section, sign, speed_kmh):
    entry = section["support_lift_N"].get(sign)
    if entry is None:
        return 0.0
    lift, at_kmh = entry
    return lift * (speed_kmh / at_kmh) ** 2


# ----------------------------------------------------------------------------- case generation

def expansion_for(length, n, first):
    """blockMesh expansion (last cell / first cell) of n geometric cells over length, first size."""
    if n <= 1 or first * n >= length:
        return 1.0
    lo, hi = 1.0 + 1e-12, 10.0
    for _ in range(200):  # bisection on the growth rate r: first * (r^n - 1) / (r - 1) = length
        r = 0.5 * (lo + hi)
        if first * (r ** n - 1.0) / (r - 1.0) > length:
            hi = r
        else:
            lo = r
    return r ** (n - 1)


def rotate(x, y, px, py, angle_deg):
    """Clockwise by angle_deg about (px, py): a positive angle lifts the leading edge (x = 0)."""
    a = -math.radians(angle_deg)
    dx, dy = x - px, y - py
    return (px + dx * math.cos(a) - dy * math.sin(a), py + dx * math.sin(a) + dy * math.cos(a))


def block_mesh_dict(angle_deg, chord, thickness, level, domain_chords=DOMAIN_CHORDS):
    m = MESH_LEVELS[level]
    far = domain_chords * chord
    xs = [-far, 0.0, chord, chord + far]
    ys = [-far, -thickness / 2, thickness / 2, far]
    px, py = chord / 4.0, 0.0
    verts = []
    for k, z in enumerate((-DEPTH / 2, DEPTH / 2)):
        for j in range(4):
            for i in range(4):
                x, y = rotate(xs[i], ys[j], px, py, angle_deg)
                verts.append((x, y, z))

    def v(i, j, k):
        return k * 16 + j * 4 + i

    # Chord: cells fine at both edges (edge_cell_m), coarser mid-chord.
    half = chord / 2
    e_half = expansion_for(half, m["n_chord"] // 2, m["edge_cell_m"])
    ex_far = expansion_for(far, m["n_far_x"], m["edge_cell_m"])
    ey_far = expansion_for(far - thickness / 2, m["n_far_y"], m["wall_cell_m"])
    nx = [m["n_far_x"], m["n_chord"], m["n_far_x"]]
    ny = [m["n_far_y"], m["n_thick"], m["n_far_y"]]
    gx = [f"{1 / ex_far:.8g}", f"((0.5 0.5 {e_half:.8g}) (0.5 0.5 {1 / e_half:.8g}))",
          f"{ex_far:.8g}"]
    gy = [f"{1 / ey_far:.8g}", "1", f"{ey_far:.8g}"]
    blocks = []
    for j in range(3):
        for i in range(3):
            if i == 1 and j == 1:
                continue  # the plate
            hexv = [v(i, j, 0), v(i + 1, j, 0), v(i + 1, j + 1, 0), v(i, j + 1, 0),
                    v(i, j, 1), v(i + 1, j, 1), v(i + 1, j + 1, 1), v(i, j + 1, 1)]
            blocks.append(f"    hex ({' '.join(map(str, hexv))}) ({nx[i]} {ny[j]} 1) "
                          f"simpleGrading ({gx[i]} {gy[j]} 1)")

    def quad(a, b):  # the face between the (i, j) points a and b, both z levels
        return f"            ({v(*a, 0)} {v(*b, 0)} {v(*b, 1)} {v(*a, 1)})"

    far_faces = []
    for j in range(3):
        far_faces.append(quad((0, j), (0, j + 1)))
        far_faces.append(quad((3, j), (3, j + 1)))
    for i in range(3):
        far_faces.append(quad((i, 0), (i + 1, 0)))
        far_faces.append(quad((i, 3), (i + 1, 3)))
    plate_faces = [quad((1, 1), (1, 2)), quad((2, 1), (2, 2)), quad((1, 1), (2, 1)),
                   quad((1, 2), (2, 2))]
    empty = []
    for j in range(3):
        for i in range(3):
            if i == 1 and j == 1:
                continue
            empty.append(f"            ({v(i, j, 0)} {v(i, j + 1, 0)} {v(i + 1, j + 1, 0)} "
                         f"{v(i + 1, j, 0)})")
            empty.append(f"            ({v(i, j, 1)} {v(i + 1, j, 1)} {v(i + 1, j + 1, 1)} "
                         f"{v(i, j + 1, 1)})")
    vtext = "\n".join(f"    ({x:.10g} {y:.10g} {z:.10g})" for x, y, z in verts)
    cells = sum(nx[i] * ny[j] for j in range(3) for i in range(3) if not (i == 1 and j == 1))
    text = f"""{header("dictionary", "blockMeshDict")}
// baffle section: chord {chord} m, thickness {thickness} m, angle {angle_deg} deg (clockwise
// about the quarter chord), mesh {level}: {cells} cells
scale 1;

vertices
(
{vtext}
);

blocks
(
{chr(10).join(blocks)}
);

boundary
(
    farfield
    {{
        type patch;
        faces
        (
{chr(10).join(far_faces)}
        );
    }}
    plate
    {{
        type wall;
        faces
        (
{chr(10).join(plate_faces)}
        );
    }}
    frontAndBack
    {{
        type empty;
        faces
        (
{chr(10).join(empty)}
        );
    }}
);
"""
    return text, cells


def header(cls, obj, location=None):
    loc = f'    location    "{location}";\n' if location else ""
    return f"""FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
{loc}    object      {obj};
}}"""


def turbulence_inflow(speed_m_s):
    intensity = 0.001  # 0.1 %: a clean free stream
    k = 1.5 * (intensity * speed_m_s) ** 2
    nut_ratio = 1.0
    omega = k / (NU * nut_ratio)
    return k, omega


def write_case(case, angle_deg, sign, speed_kmh, level, section, max_iterations, cores,
               domain_chords=DOMAIN_CHORDS, relaxation="simplec"):
    chord, thickness = section["chord_m"], section["thickness_m"]
    u = speed_kmh / 3.6
    ux = sign * u
    k0, omega0 = turbulence_inflow(u)
    for sub in ("0", "constant", "system"):
        os.makedirs(os.path.join(case, sub), exist_ok=True)

    def put(rel, text):
        with open(os.path.join(case, rel), "w") as f:
            f.write(text)

    mesh, cells = block_mesh_dict(angle_deg, chord, thickness, level, domain_chords)
    put("system/blockMeshDict", mesh)
    put("0/U", f"""{header("volVectorField", "U", "0")}
dimensions      [0 1 -1 0 0 0 0];
internalField   uniform ({ux:.10g} 0 0);
boundaryField
{{
    farfield {{ type freestreamVelocity; freestreamValue $internalField; }}
    plate {{ type noSlip; }}
    frontAndBack {{ type empty; }}
}}
""")
    put("0/p", f"""{header("volScalarField", "p", "0")}
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField
{{
    farfield {{ type freestreamPressure; freestreamValue $internalField; }}
    plate {{ type zeroGradient; }}
    frontAndBack {{ type empty; }}
}}
""")
    put("0/k", f"""{header("volScalarField", "k", "0")}
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform {k0:.8g};
boundaryField
{{
    farfield {{ type inletOutlet; inletValue $internalField; value $internalField; }}
    plate {{ type kqRWallFunction; value $internalField; }}
    frontAndBack {{ type empty; }}
}}
""")
    put("0/omega", f"""{header("volScalarField", "omega", "0")}
dimensions      [0 0 -1 0 0 0 0];
internalField   uniform {omega0:.8g};
boundaryField
{{
    farfield {{ type inletOutlet; inletValue $internalField; value $internalField; }}
    plate {{ type omegaWallFunction; value $internalField; }}
    frontAndBack {{ type empty; }}
}}
""")
    put("0/nut", f"""{header("volScalarField", "nut", "0")}
dimensions      [0 2 -1 0 0 0 0];
internalField   uniform 0;
boundaryField
{{
    farfield {{ type calculated; value uniform 0; }}
    plate {{ type nutkWallFunction; value uniform 0; }}
    frontAndBack {{ type empty; }}
}}
""")
    put("constant/transportProperties", f"""{header("dictionary", "transportProperties")}
transportModel  Newtonian;
nu              [0 2 -1 0 0 0 0] {NU};
""")
    put("constant/turbulenceProperties", f"""{header("dictionary", "turbulenceProperties")}
simulationType  RAS;
RAS
{{
    RASModel        kOmegaSST;
    turbulence      on;
    printCoeffs     off;
}}
""")
    put("system/controlDict", f"""{header("dictionary", "controlDict")}
application     simpleFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {max_iterations};
deltaT          1;
writeControl    timeStep;
writeInterval   {max_iterations};
purgeWrite      1;
writeFormat     ascii;
writePrecision  8;
timeFormat      general;
timePrecision   8;
runTimeModifiable true;

// baffle_case.py sets stopAt writeNow here once the lift has settled; no skew, so that the
// solver sees the change at its next iteration.
OptimisationSwitches
{{
    fileModificationSkew 0;
    fileModificationChecking timeStamp;
}}

functions
{{
    forceCoeffs
    {{
        type            forceCoeffs;
        libs            ("libforces.so");
        writeControl    timeStep;
        writeInterval   1;
        log             false;
        patches         (plate);
        rho             rhoInf;
        rhoInf          {RHO};
        liftDir         (0 1 0);
        dragDir         ({sign} 0 0);
        CofR            ({chord / 4:.10g} 0 0);
        pitchAxis       (0 0 1);
        magUInf         {u:.10g};
        lRef            {chord};
        Aref            {chord * DEPTH:.10g};
    }}
}}
""")
    put("system/fvSchemes", f"""{header("dictionary", "fvSchemes")}
ddtSchemes {{ default steadyState; }}
gradSchemes
{{
    default         Gauss linear;
    grad(U)         cellLimited Gauss linear 1;
    grad(k)         cellLimited Gauss linear 1;
    grad(omega)     cellLimited Gauss linear 1;
}}
divSchemes
{{
    default         none;
    div(phi,U)      bounded Gauss linearUpwind grad(U);
    div(phi,k)      bounded Gauss upwind;
    div(phi,omega)  bounded Gauss upwind;
    div((nuEff*dev2(T(grad(U))))) Gauss linear;
}}
laplacianSchemes {{ default Gauss linear corrected; }}
interpolationSchemes {{ default linear; }}
snGradSchemes {{ default corrected; }}
wallDist {{ method meshWave; }}
""")
    put("system/fvSolution", f"""{header("dictionary", "fvSolution")}
solvers
{{
    p
    {{
        solver          GAMG;
        smoother        GaussSeidel;
        tolerance       1e-7;
        relTol          0.1;
    }}
    "(U|k|omega)"
    {{
        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       1e-8;
        relTol          0.1;
    }}
}}
{RELAXATION[relaxation]}""")
    put("system/decomposeParDict", f"""{header("dictionary", "decomposeParDict")}
numberOfSubdomains {cores};
method          simple;
coeffs
{{
    n               ({cores} 1 1);
}}
""")
    return cells


# ----------------------------------------------------------------------------- post-processing

def read_coefficients(path):
    """Rows of the forceCoeffs file as dicts (columns from its '# Time ...' header)."""
    names, rows = None, []
    if not os.path.exists(path):
        return rows
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                parts = line[1:].split()
                if parts and parts[0] == "Time":
                    names = parts
                continue
            cells = line.split()
            if names is None or len(cells) != len(names):
                continue  # a line being written
            try:
                rows.append(dict(zip(names, map(float, cells))))
            except ValueError:
                continue
    return rows


def coefficient_file(case):
    base = os.path.join(case, "postProcessing", "forceCoeffs")
    if not os.path.isdir(base):
        return None
    for start in sorted(os.listdir(base)):
        for name in ("coefficient.dat", "forceCoeffs.dat"):
            p = os.path.join(base, start, name)
            if os.path.exists(p):
                return p
    return None


def settle_state(rows, window, rel_tol, abs_tol, min_iterations):
    """(settled, tail mean Cl, Cl swing, tail mean Cd, Cd swing) over the last `window` rows."""
    if not rows:
        return False, math.nan, math.nan, math.nan, math.nan
    tail = rows[-window:]
    cl = [r["Cl"] for r in tail]
    cd = [r["Cd"] for r in tail]
    cl_mean, cd_mean = sum(cl) / len(cl), sum(cd) / len(cd)
    cl_swing, cd_swing = max(cl) - min(cl), max(cd) - min(cd)
    settled = (len(rows) >= max(min_iterations, window)
               and cl_swing <= max(rel_tol * abs(cl_mean), abs_tol))
    return settled, cl_mean, cl_swing, cd_mean, cd_swing


def final_residuals(log_path):
    """The last initial residual of each solved field in a simpleFoam log, and its CPU time."""
    res = {}
    if not os.path.exists(log_path):
        return res
    with open(log_path) as f:
        for line in f:
            if line.startswith("ExecutionTime ="):
                try:
                    res["solver_cpu_s"] = float(line.split("=")[1].split()[0])
                except (IndexError, ValueError):
                    pass
            if "Solving for" in line and "Initial residual" in line:
                try:
                    field = line.split("Solving for")[1].split(",")[0].strip()
                    value = float(line.split("Initial residual =")[1].split(",")[0])
                except (IndexError, ValueError):
                    continue
                res[field] = value
    return res


def no_baffle_model(pantopt, direction, speed_kmh):
    """The built-in model without a baffle (`pantopt eval --angle none --json`)."""
    argv = [pantopt, "eval", "--angle", "none", "--direction", direction, "--speed",
            f"{speed_kmh:.17g}", "--json"]
    try:
        out = subprocess.run(argv, capture_output=True, text=True, timeout=60)
    except OSError as e:
        raise PipelineError(f"cannot run {pantopt}: {e}") from e
    if out.returncode != 0:
        raise PipelineError(f"{' '.join(argv)} failed: {out.stderr.strip()}")
    try:
        return json.loads(out.stdout)
    except json.JSONDecodeError as e:
        raise PipelineError(f"{' '.join(argv)} printed no JSON object: {e}") from e


def find_pantopt(given):
    if given:
        return given
    env = os.environ.get("PANTOPT_EXE")
    if env:
        return env
    on_path = shutil.which("pantopt")
    if on_path:
        return on_path
    built = os.path.normpath(os.path.join(DATA_DIR, "..", "build", "app", "pantopt"))
    if os.path.exists(built):
        return built
    raise PipelineError("pantopt not found: give --pantopt PATH or set PANTOPT_EXE")


def result(args, section, sign, rows, residuals, settled, cl, cl_swing, cd, cd_swing, cells,
           wall_s, model):
    q = 0.5 * RHO * (args.speed / 3.6) ** 2
    chord = section["chord_m"]
    lift_per_m = q * chord * cl
    drag_per_m = q * chord * cd
    support = support_lift_N(section, sign, args.speed)
    isolated = lift_per_m * section["span_m"] * section["three_d_factor"] + support
    installed = isolated * section["installation_factor"]
    drag = drag_per_m * section["span_m"]
    out = {}
    no_baffle = None
    if model is not None:
        no_baffle = float(model["uplift_N"])
        out["uplift_N"] = no_baffle + installed
    out.update({
        "baffle_lift_N": installed,
        "isolated_baffle_lift_N": isolated,
        "support_lift_N": support,
        "baffle_drag_N": drag,
        "section_lift_N_per_m": lift_per_m,
        "section_drag_N_per_m": drag_per_m,
        "cl": cl, "cd": cd,
        "cl_swing": cl_swing, "cd_swing": cd_swing,
        "cl_swing_rel": cl_swing / abs(cl) if cl else math.inf,
        "settled": 1 if settled else 0,
        "iterations": int(rows[-1]["Time"]) if rows else 0,
        "cells": cells,
        "wall_time_s": wall_s,
        "span_m": section["span_m"],
        "three_d_factor": section["three_d_factor"],
        "installation_factor": section["installation_factor"],
    })
    if no_baffle is not None:
        out["no_baffle_uplift_N"] = no_baffle
    for field, value in sorted(residuals.items()):
        out[field if field == "solver_cpu_s" else f"residual_{field}"] = value
    out["span_source"] = section["span_source"]
    return out


# ----------------------------------------------------------------------------- running

def foam_env():
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    if not os.path.isdir(env["WM_PROJECT_DIR"]):
        raise PipelineError(f"WM_PROJECT_DIR {env['WM_PROJECT_DIR']} is not a folder: install "
                            "Debian's openfoam package (scripts/setup.sh)")
    for tool in ("blockMesh", "simpleFoam", "foamDictionary"):
        if shutil.which(tool, path=env.get("PATH")) is None:
            raise PipelineError(f"{tool} not on PATH: install Debian's openfoam package")
    return env


def run_tool(argv, case, env, log_name):
    log = os.path.join(case, log_name)
    with open(log, "w") as f:
        rc = subprocess.run(argv, cwd=case, env=env, stdout=f, stderr=subprocess.STDOUT).returncode
    if rc != 0:
        raise PipelineError(f"{argv[0]} failed (exit {rc}): {last_line(log)} (see {log})")


def last_line(path):
    try:
        with open(path) as f:
            lines = [ln.strip() for ln in f if ln.strip()]
        return lines[-1] if lines else "(no output)"
    except OSError:
        return "(no log)"


def mpi_prefix(cores):
    argv = ["mpirun", "-np", str(cores)]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        argv.append("--allow-run-as-root")
    return argv


def solve(args, case, env):
    """Runs simpleFoam, stops it once the lift has settled. Returns the coefficient rows."""
    if args.cores > 1:
        run_tool(["decomposePar", "-force"], case, env, "log.decomposePar")
        argv = mpi_prefix(args.cores) + ["simpleFoam", "-parallel"]
    else:
        argv = ["simpleFoam"]
    log_path = os.path.join(case, "log.simpleFoam")
    stop_sent = None
    with open(log_path, "w") as log:
        # In this process group: a timeout's SIGTERM/SIGKILL of the group (pantopt's local runs)
        # and Slurm's end of the job reach the solver too.
        proc = subprocess.Popen(argv, cwd=case, env=env, stdout=log, stderr=subprocess.STDOUT)
        try:
            while proc.poll() is None:
                time.sleep(args.poll_s)
                coef = coefficient_file(case)
                rows = read_coefficients(coef) if coef else []
                settled = settle_state(rows, args.window, args.rel_tol, args.abs_tol,
                                       args.min_iterations)[0]
                if settled and stop_sent is None:
                    subprocess.run(["foamDictionary", "system/controlDict", "-entry", "stopAt",
                                    "-set", "writeNow"], cwd=case, env=env,
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                   check=False)
                    stop_sent = (time.monotonic(), int(rows[-1]["Time"]))
                if stop_sent and time.monotonic() - stop_sent[0] > args.stop_grace_s:
                    proc.terminate()  # the solver did not pick up writeNow: end it
        except BaseException:
            proc.kill()
            proc.wait()
            raise
    rc = proc.wait()
    coef = coefficient_file(case)
    rows = read_coefficients(coef) if coef else []
    if rc != 0 and not (stop_sent and rows):
        raise PipelineError(f"simpleFoam failed (exit {rc}): {last_line(log_path)} "
                            f"(see {log_path})")
    if stop_sent:
        print(f"baffle_case: lift settled at iteration {stop_sent[1]}, writeNow set; solver "
              f"stopped at iteration {int(rows[-1]['Time']) if rows else 0}", file=sys.stderr)
    return rows


def tidy(case):
    """Without --keep: drop the mesh, fields and processor folders; keep system/, logs, forces."""
    for name in os.listdir(case):
        p = os.path.join(case, name)
        if name.startswith("processor") or (name not in ("0", "system", "constant",
                                                          "postProcessing")
                                            and os.path.isdir(p)):
            shutil.rmtree(p, ignore_errors=True)
    shutil.rmtree(os.path.join(case, "constant", "polyMesh"), ignore_errors=True)


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("mode", nargs="?", default="run", choices=["run", "generate", "post"],
                   help="run (default): generate, solve, print the result; generate: write "
                        "the case only; post: the result of a solved --case again")
    p.add_argument("--angle", type=float, required=True, help="baffle angle, deg")
    p.add_argument("--direction", required=True, choices=sorted(DIRECTIONS),
                   help="running direction (knuckle-downstream: air along +x)")
    p.add_argument("--speed", type=float, required=True, help="train speed, km/h")
    p.add_argument("--mesh", default="coarse", choices=sorted(MESH_LEVELS))
    p.add_argument("--cores", type=int, default=1,
                   help="> 1: decomposePar (method simple) and mpirun -np N")
    p.add_argument("--max-iterations", type=int, default=2000)
    p.add_argument("--min-iterations", type=int, default=300)
    p.add_argument("--window", type=int, default=100,
                   help="iterations over which the lift's swing is measured")
    p.add_argument("--rel-tol", type=float, default=0.005,
                   help="settled: Cl swing over the window <= rel-tol x |mean Cl| ...")
    p.add_argument("--abs-tol", type=float, default=2.5e-4, help="... or <= abs-tol")
    p.add_argument("--unsettled", choices=["fail", "noise"], default="fail",
                   help="not settled at --max-iterations: fail (exit 1), or report the tail "
                        "mean and its swing as noise")
    p.add_argument("--noise-window", type=int, default=400,
                   help="with --unsettled noise: iterations of the tail mean and swing reported")
    p.add_argument("--case", default="openfoam-case", help="case folder (default ./openfoam-case)")
    p.add_argument("--keep", action="store_true", help="keep mesh and fields")
    p.add_argument("--section", default=os.path.join(HERE, "section.toml"))
    p.add_argument("--geometry", default=os.path.join(DATA_DIR, "pantographs",
                                                       "generic-1600.toml"))
    p.add_argument("--pantopt", default=None,
                   help="pantopt executable for the no-baffle uplift (default: $PANTOPT_EXE, "
                        "PATH, the source tree's build/app/pantopt)")
    p.add_argument("--no-model", action="store_true",
                   help="section forces only: no uplift_N, no components")
    p.add_argument("--relaxation", choices=sorted(RELAXATION), default="simplec",
                   help="SIMPLE variant and relaxation factors (default simplec)")
    p.add_argument("--domain-chords", type=float, default=DOMAIN_CHORDS, help=argparse.SUPPRESS)
    p.add_argument("--poll-s", type=float, default=1.0, help=argparse.SUPPRESS)
    p.add_argument("--stop-grace-s", type=float, default=30.0, help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.cores < 1 or args.max_iterations < 1 or args.window < 2 or args.noise_window < 2:
        p.error("--cores, --max-iterations must be >= 1, --window and --noise-window >= 2")
    if args.speed <= 0 or not math.isfinite(args.speed) or not math.isfinite(args.angle):
        p.error("--speed must be positive and --angle finite")
    if abs(args.angle) >= 45.0:
        p.error("--angle must be within +-45 deg (the H-grid is built for a small incidence)")
    return args


def main(argv):
    args = parse_args(argv)
    sign = DIRECTIONS[args.direction]
    canonical = "downstream" if sign > 0 else "upstream"
    section = load_section(args.section, args.geometry)
    case = os.path.abspath(args.case)
    t0 = time.monotonic()
    if args.mode in ("run", "generate"):
        if os.path.isdir(case):
            shutil.rmtree(case)  # a rerun of a killed evaluation starts afresh
        cells = write_case(case, args.angle, sign, args.speed, args.mesh, section,
                           args.max_iterations, args.cores, args.domain_chords, args.relaxation)
        if args.mode == "generate":
            print(json.dumps({"case": case, "cells": cells}))
            return 0
        env = foam_env()
        run_tool(["blockMesh"], case, env, "log.blockMesh")
        rows = solve(args, case, env)
    else:
        cells = block_mesh_dict(args.angle, section["chord_m"], section["thickness_m"],
                                args.mesh)[1]
        coef = coefficient_file(case)
        rows = read_coefficients(coef) if coef else []
    wall_s = time.monotonic() - t0
    if not rows:
        raise PipelineError(f"no forces in {case}/postProcessing/forceCoeffs")
    settled, cl, cl_swing, cd, cd_swing = settle_state(rows, args.window, args.rel_tol,
                                                       args.abs_tol, args.min_iterations)
    if not settled and args.unsettled == "noise":
        # an oscillating run: mean and swing over a longer tail, several of its cycles
        _, cl, cl_swing, cd, cd_swing = settle_state(rows, args.noise_window, args.rel_tol,
                                                     args.abs_tol, args.min_iterations)
    residuals = final_residuals(os.path.join(case, "log.simpleFoam"))
    model = None if args.no_model else no_baffle_model(find_pantopt(args.pantopt), canonical,
                                                       args.speed)
    out = result(args, section, sign, rows, residuals, settled, cl, cl_swing, cd, cd_swing,
                 cells, wall_s, model)
    if args.mode == "run" and not args.keep:
        tidy(case)
    print(json.dumps(out))
    if not settled:
        tail = args.noise_window if args.unsettled == "noise" else args.window
        msg = (f"lift not settled after {out['iterations']} iterations: Cl swing {cl_swing:.3g} "
               f"over the last {tail} (tail mean {cl:.4g}, rel {out['cl_swing_rel']:.2g} "
               f"> {args.rel_tol:g})")
        if args.unsettled == "fail":
            print(f"baffle_case: {msg}", file=sys.stderr)
            return 1
        print(f"baffle_case: {msg}; reported as noise (--unsettled noise)", file=sys.stderr)
    return 0


def on_sigterm(signum, frame):
    del frame
    raise SystemExit(128 + signum)  # through solve()'s clean-up: the solver is ended too


if __name__ == "__main__":
    signal.signal(signal.SIGTERM, on_sigterm)
    try:
        sys.exit(main(sys.argv[1:]))
    except PipelineError as e:
        print(f"baffle_case: {e}", file=sys.stderr)
        sys.exit(1)
    except KeyboardInterrupt:
        sys.exit(130)
