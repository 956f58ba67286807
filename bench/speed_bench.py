#!/usr/bin/python3
"""Equalisation angles at speeds between (and beside) those a multi-speed campaign evaluated.

    bench/speed_bench.py [--pantopt build/app/pantopt] [--truth PATH/truth.py] [--cases PATH/cases.json]
                         [--part drift|model|both] [--case NAME ...] [--window 0:1000] [--budget N]
                         [--tolerance 0.05] [--static-uplift 80] [--model-window 110:180] [--out DIR]

Part A (drift): for each case of the cases file a campaign file is written that runs
`truth.py eval` through pantopt's `command` evaluator (direction names down/up, initial design
-17, 0, 17 deg, speed_kmh = [200, 300, 400], 80 N, window --window, tolerance 0.05 deg, budget
--budget, default pantopt's own: 30 per speed); `pantopt run F --json` runs it; then `pantopt optimize --store S --speed 250 --json` and
`--speed 350` give the angles at speeds the campaign never evaluated. They are compared with the
case's theta_star_by_speed["250"] / ["350"]; a speed with no entry (the public cases have none
for 350) is taken from truth.py itself: the root of U_down - U_up of `truth.py eval --no-noise`
over [-17, 17] deg (bracketing, Illinois false position, to 1e-6 deg); when truth.py cannot give
it, that speed is reported and not compared. The limit on the error is 0.03 + 0.1 x noise_sd deg.
An optimize answer reported infeasible is not compared (as in campaign_bench.py). The run's own
answers at 200/300/400 are compared with the truth there too, for information (column "run err";
a verified one off by more than tolerance + 0.1 x noise_sd, campaign_bench.py's limit, is noted,
and so is a speed left unverified, with its stop reason), not as a limit. Evaluations
spent are read twice: from the run JSON (its top-level count, else the sum over its per-speed
answers) and from `pantopt status --json` (the rows the store holds for the campaign); a
difference is flagged. For a noisy case each asked speed also gets `root_sd_bound_deg`: the
least root sd that any design of the run's pairs at its speeds could give there, from the noise
floors the run reports (root_sd_bound_deg() says how); a table sets the reported sd against it.

Part B (model): the built-in model (evaluator kind "model") over speed_kmh = [250, 300, 350, 400]
(window --model-window, static uplift --static-uplift), then `pantopt optimize --speed 330`;
the truth is the model's own equalisation angle: bisection on `pantopt eval --json` uplift_N
downstream - upstream over [0, 17] deg to 1e-4 deg (as tests/support/model_truth.hpp); limit 0.05
deg. The same four speeds then run as four single-speed campaigns, each with its own store: the
evaluation counts of the one campaign over the speeds and of the separate campaigns are printed,
with each campaign's verified angle against the model's truth at 250..400 (information only; an
infeasible answer is the least-violating angle, not the equalisation angle).

`pantopt run` with several speeds may print a JSON array (one object per speed) or an object with
an "answers" array: both are accepted. Campaign files, stores and pantopt's output go to --out
(default: a new temporary folder). Progress and a table go to stderr, one JSON object per case
(and one for part B) to stdout; exits 1 when a limit is missed or a step fails.
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

CAMPAIGN_HEAD = """[campaign]
name = "{name}"
store = "{name}.db"

[problem]
angle_deg = [-17.0, 17.0]
speed_kmh = [{speeds}]
static_uplift_N = {static}
{window}
"""

COMMAND_EVALUATOR = """[evaluator]
kind = "command"
argv = ["{python}", "{truth}", "eval", "--case", "{case}", "--cases", "{cases}",
        "--angle", "{{angle_deg}}", "--direction", "{{direction}}", "--speed", "{{speed_kmh}}"]
direction_names = {{ downstream = "down", upstream = "up" }}
timeout_s = 60
"""

MODEL_EVALUATOR = """[evaluator]
kind = "model"
case = "paper"
"""

CAMPAIGN_TAIL = """
[design]
angles_deg = [-17, 0, 17]

[refine]
tolerance_deg = {tol}
{budget}"""

DRIFT_SPEEDS = [200, 300, 400]
DRIFT_ASKED = [250, 350]
MODEL_SPEEDS = [250, 300, 350, 400]
MODEL_ASKED = 330.0


def log(msg):
    print(msg, file=sys.stderr, flush=True)


def exact(x):
    """A number as text that reads back exactly."""
    return repr(float(x))


def speed_key(v):
    return str(int(v)) if float(v).is_integer() else repr(float(v))


def window_toml(text):
    m = re.fullmatch(r"\s*([-+0-9.eE]+)\s*:\s*([-+0-9.eE]+)\s*", text)
    if m:
        return f"window_N = [{float(m.group(1))!r}, {float(m.group(2))!r}]"
    return f'window = "{text}"'


class Pantopt:
    """The pantopt executable; waits when it is missing for a moment (being rebuilt)."""

    def __init__(self, path, timeout_s):
        self.path = os.path.abspath(path)
        self.timeout_s = timeout_s

    def _wait(self):
        waited = 0
        while not os.access(self.path, os.X_OK):
            if waited >= 900:
                raise RuntimeError(f"{self.path} missing for {waited} s")
            if waited == 0:
                log(f"  (waiting for {self.path} to reappear)")
            time.sleep(5)
            waited += 5

    def mtime(self):
        self._wait()
        return os.stat(self.path).st_mtime

    def __call__(self, args, log_prefix=None):
        """Runs pantopt with args; returns (exit status, stdout, stderr)."""
        for attempt in range(5):
            self._wait()
            try:
                r = subprocess.run([self.path] + args, capture_output=True, text=True,
                                   timeout=self.timeout_s)
            except OSError as e:  # replaced while starting (ETXTBSY, ENOENT): try again
                log(f"  (cannot start pantopt: {e}; retrying)")
                time.sleep(5)
                continue
            if log_prefix:
                with open(log_prefix + ".stdout", "w") as fh:
                    fh.write(r.stdout)
                with open(log_prefix + ".stderr", "w") as fh:
                    fh.write(r.stderr)
            return r.returncode, r.stdout, r.stderr
        raise RuntimeError(f"cannot start {self.path}")


def parse_json(text):
    try:
        return json.loads(text)
    except ValueError:
        for line in reversed(text.strip().splitlines()):
            try:
                return json.loads(line)
            except ValueError:
                pass
    raise ValueError("no JSON in pantopt's output")


def last_line(text):
    lines = [l for l in text.strip().splitlines() if l.strip()]
    return lines[-1] if lines else ""


def run_answers(out):
    """The per-speed answers and the evaluation count of `pantopt run --json`, either shape."""
    if isinstance(out, list):
        answers, top = out, None
    elif isinstance(out, dict) and isinstance(out.get("answers"), list):
        answers, top = out["answers"], out.get("evaluations")
    else:
        answers, top = [out], None
    total = top if isinstance(top, int) else sum(int(a.get("evaluations", 0)) for a in answers)
    return {float(a["speed_kmh"]): a for a in answers}, total


def store_count(pantopt, store, campaign):
    """Rows the store holds for the campaign (ok, failed, pending), from `pantopt status --json`."""
    rc, out, err = pantopt(["status", "--store", store, "--json"])
    if rc != 0:
        return None, last_line(err)
    for c in parse_json(out).get("campaigns", []):
        if c.get("name") == campaign:
            n = int(c.get("ok", 0)) + int(c.get("failed", 0)) + int(c.get("pending", 0))
            listed = len(c.get("evaluations", []))
            if listed and listed != n:
                return n, f"status lists {listed} rows but counts {n}"
            return n, ""
    return 0, f"no campaign {campaign} in the store"


def fresh(out, name):
    for suffix in (".db", ".db-wal", ".db-shm", ".db.lock"):
        p = os.path.join(out, name + suffix)
        if os.path.exists(p):
            os.remove(p)
    work = os.path.join(out, name + ".work")
    if os.path.isdir(work):
        shutil.rmtree(work)


def run_campaign(pantopt, out, name, text):
    """Writes and runs a campaign on a fresh store. Returns a dict (error set on failure)."""
    path = os.path.join(out, f"{name}.toml")
    with open(path, "w") as fh:
        fh.write(text)
    fresh(out, name)
    store = os.path.join(out, f"{name}.db")
    t0 = time.time()
    rc, stdout, stderr = pantopt(["run", path, "--json"], os.path.join(out, f"{name}.run"))
    res = {"file": path, "store": store, "seconds": round(time.time() - t0, 1)}
    if rc != 0:
        res["error"] = f"pantopt run exit {rc}: {last_line(stderr)}"
        return res
    try:
        res["answers"], res["run_evaluations"] = run_answers(parse_json(stdout))
    except (ValueError, KeyError, TypeError) as e:
        res["error"] = f"pantopt run output not understood: {e}"
        return res
    res["store_evaluations"], note = store_count(pantopt, store, name)
    if note:
        res["store_note"] = note
    return res


def optimize(pantopt, store, speed, prefix):
    rc, stdout, stderr = pantopt(["optimize", "--store", store, "--speed", exact(speed), "--json"],
                                 prefix)
    if rc != 0:
        return {"error": f"pantopt optimize --speed {speed:g} exit {rc}: {last_line(stderr)}"}
    try:
        return parse_json(stdout)
    except ValueError as e:
        return {"error": str(e)}


# ---------------------------------------------------------------- roots of the truths

def false_position(f, lo, hi, tol):
    """Root of f in [lo, hi] by Illinois false position (bracketing), or None without a sign
    change; stops when the bracket is narrower than tol."""
    flo, fhi = f(lo), f(hi)
    if flo == 0:
        return lo
    if fhi == 0:
        return hi
    if flo * fhi > 0:
        return None
    side = 0
    for _ in range(200):
        if hi - lo <= tol:
            break
        x = (lo * fhi - hi * flo) / (fhi - flo)
        if not lo < x < hi:
            x = 0.5 * (lo + hi)
        # Not closer than tol / 2 to an end: a step that lands beside the root closes the bracket.
        x = min(max(x, lo + 0.5 * tol), hi - 0.5 * tol)
        fx = f(x)
        if fx == 0:
            return x
        if (fx < 0) == (flo < 0):
            lo, flo = x, fx
            if side == -1:
                fhi *= 0.5
            side = -1
        else:
            hi, fhi = x, fx
            if side == 1:
                flo *= 0.5
            side = 1
    return 0.5 * (lo + hi)


def bisection(f, lo, hi, tol):
    """Bisection on f over [lo, hi] to tol (tests/support/model_truth.hpp), None without a sign
    change."""
    at_lo = f(lo)
    if at_lo * f(hi) >= 0:
        return None
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if (f(mid) < 0) == (at_lo < 0):
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def truth_uplift(python, truth, cases, case, angle, direction, speed):
    r = subprocess.run([python, truth, "eval", "--case", case, "--cases", cases, "--angle",
                        exact(angle), "--direction", direction, "--speed", exact(speed),
                        "--no-noise"], capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        raise RuntimeError(f"truth.py eval: {last_line(r.stderr)}")
    return float(parse_json(r.stdout)["uplift_N"])


def truth_theta_star(a, case, speed):
    """(angle, source) at speed: the cases file's entry, else the root of truth.py's curves."""
    by_speed = case.get("theta_star_by_speed") or {}
    key = speed_key(speed)
    if by_speed.get(key) is not None:
        return by_speed[key], f"theta_star_by_speed[{key}]"
    try:
        f = lambda t: (truth_uplift(a.python, a.truth, a.cases, case["name"], t, "down", speed)
                       - truth_uplift(a.python, a.truth, a.cases, case["name"], t, "up", speed))
        root = false_position(f, -17.0, 17.0, 1e-6)
    except (RuntimeError, ValueError, KeyError, subprocess.TimeoutExpired) as e:
        return None, f"no {key} entry; truth.py gives none ({e})"
    if root is None:
        return None, f"no {key} entry; no sign change of U_down - U_up over [-17, 17]"
    return root, f"no {key} entry: root of truth.py eval --no-noise"


def model_truth(pantopt, speed):
    def uplift(angle, direction):
        rc, out, err = pantopt(["eval", "--angle", exact(angle), "--direction", direction,
                                "--speed", exact(speed), "--json"])
        if rc != 0:
            raise RuntimeError(f"pantopt eval: {last_line(err)}")
        return float(parse_json(out)["uplift_N"])
    try:
        return bisection(lambda t: uplift(t, "downstream") - uplift(t, "upstream"), 0.0, 17.0,
                         1e-4)
    except (RuntimeError, ValueError, KeyError) as e:
        log(f"  model truth at {speed:g} km/h: {e}")
        return None


# ---------------------------------------------------------------- part A

def part_drift(a, pantopt, out):
    cases = json.load(open(a.cases))["cases"]
    if a.case:
        wanted = [n for arg in a.case for n in arg.split(",") if n]
        unknown = set(wanted) - {c["name"] for c in cases}
        if unknown:
            raise SystemExit(f"unknown case(s): {', '.join(sorted(unknown))}")
        cases = [c for c in cases if c["name"] in wanted]
    v_ref = json.load(open(a.cases)).get("v_ref_kmh", float("nan"))
    rows, failures = [], 0
    for i, c in enumerate(cases, 1):
        name = c["name"]
        noise = float(c.get("noise_sd", 0.0))
        limit = 0.03 + 0.1 * noise
        log(f"[drift {i}/{len(cases)}] {name}: pantopt run over {DRIFT_SPEEDS} km/h ...")
        text = (CAMPAIGN_HEAD.format(name=name, speeds=", ".join(map(str, DRIFT_SPEEDS)),
                                     static=a.static_uplift, window=window_toml(a.window))
                + "\n" + COMMAND_EVALUATOR.format(python=a.python, truth=a.truth, case=name,
                                                  cases=a.cases)
                + CAMPAIGN_TAIL.format(tol=a.tolerance, budget=budget_line(a.budget)))
        res = run_campaign(pantopt, out, name, text)
        row = {"part": "drift", "case": name, "noise_sd": noise, "limit_deg": limit,
               "run_limit_deg": a.tolerance + 0.1 * noise,
               "campaign_speeds_kmh": DRIFT_SPEEDS, "seconds_run": res["seconds"]}
        if "error" in res:
            row.update(error=res["error"], ok=False)
            failures += 1
            rows.append(row)
            print(json.dumps(row), flush=True)
            log(f"  {res['error']}")
            continue
        row.update(run_evaluations=res["run_evaluations"],
                   store_evaluations=res["store_evaluations"],
                   evaluations_by_speed={speed_key(v): ans.get("evaluations")
                                         for v, ans in sorted(res["answers"].items())},
                   verified_by_speed={speed_key(v): ans.get("verified")
                                      for v, ans in sorted(res["answers"].items())})
        if "store_note" in res:
            row["store_note"] = res["store_note"]
        # The run's own answers at its speeds against the truth there (information, no limit).
        row["campaign_answers"] = {}
        for v, ans in sorted(res["answers"].items()):
            t, source = truth_theta_star(a, c, v)
            row["campaign_answers"][speed_key(v)] = {
                "angle_deg": ans.get("angle_deg"), "theta_star": t, "truth_source": source,
                "error_deg": None if t is None else abs(ans["angle_deg"] - t),
                "evaluations": ans.get("evaluations"), "verified": ans.get("verified"),
                "feasible": ans.get("feasible"), "stop_reason": ans.get("stop_reason"),
                "noise_floor_deg": ans.get("noise_floor_deg")}
        floors = {v: ans.get("noise_floor_deg") for v, ans in res["answers"].items()}
        ok = True
        row["at"] = {}
        for v in DRIFT_ASKED:
            log(f"  optimize --speed {v}; truth ...")
            o = optimize(pantopt, res["store"], v, os.path.join(out, f"{name}.optimize{v}"))
            t, source = truth_theta_star(a, c, v)
            at = {"theta_star": t, "truth_source": source}
            if float(v_ref) == v and c.get("theta_star") is not None:  # the file's own answer there
                at["theta_star_file_at_v_ref"] = c["theta_star"]
            if "error" in o:
                at["error"] = o["error"]
                ok = False
            else:
                at.update(angle_deg=o["angle_deg"], feasible=o.get("feasible"),
                          extrapolated=o.get("extrapolated"), root_sd_deg=o.get("root_sd_deg"),
                          root_sd_bound_deg=root_sd_bound_deg(floors, v,
                                                              res["run_evaluations"] // 2))
                if t is None:
                    at["compared"] = False
                elif o.get("feasible") is False:
                    at.update(error_deg=abs(o["angle_deg"] - t), compared=False)
                else:
                    at.update(error_deg=abs(o["angle_deg"] - t), compared=True)
                    ok = ok and at["error_deg"] <= limit
            row["at"][speed_key(v)] = at
        row["ok"] = ok
        failures += 0 if ok else 1
        rows.append(row)
        print(json.dumps(row), flush=True)
    return rows, failures


def root_sd_bound_deg(floors_deg, speed, pairs):
    """The smallest root sd at `speed` that any `pairs` evaluation pairs at the campaign's speeds
    could give under a simple model: the equalisation angle linear in speed and the mismatch's
    slope known, a pair at speed s locating its root to floors_deg[s] (the noise floor the run
    reports there). Estimating a line's value at v is a c-optimal design (Elfving): at most two
    support speeds i, j, with the interpolation (or extrapolation) weights a_i, a_j of v, and each
    speed's share of the pairs in proportion to |a| x floor; its sd is min over i, j of
    (|a_i| floor_i + |a_j| floor_j) / sqrt(pairs). pantopt's model over speed shares more between
    the speeds than that line (the shape in angle), so a ratio below 1 is possible; `pairs` counts
    every evaluation of the run, the design's too, which only makes the bound smaller. None
    without noise (every floor 0 or missing)."""
    support = [(float(s), f) for s, f in floors_deg.items() if f is not None and f >= 0]
    if not any(f > 0 for _, f in support) or pairs < 1:
        return None
    best = min((f for s, f in support if s == speed), default=float("inf"))
    for k, (si, fi) in enumerate(support):
        for sj, fj in support[k + 1:]:
            ai, aj = (sj - speed) / (sj - si), (speed - si) / (sj - si)
            best = min(best, abs(ai) * fi + abs(aj) * fj)
    return best / math.sqrt(pairs) if math.isfinite(best) else None


def fmt(x, spec):
    return format(x, spec) if isinstance(x, (int, float)) and not isinstance(x, bool) else "-"


def drift_table(rows):
    log("")
    log("Part A: campaign at 200/300/400 km/h, optimize at 250 and 350 (angles in deg; "
        "run err: the run's worst answer at its own speeds, for information)")
    log(f"{'case':8} {'noise':>5} {'evals':>5} {'store':>5} {'verif':>5} "
        f"{'th*250':>8} {'pt250':>8} {'err250':>7} {'th*350':>8} {'pt350':>8} {'err350':>7} "
        f"{'limit':>6} {'run err':>9}  result")
    notes, sources = [], {}
    for r in rows:
        if "error" in r:
            log(f"{r['case']:8} {r['noise_sd']:5.1f}  ERROR: {r['error']}")
            continue
        ver = r["verified_by_speed"]
        cells = []
        for v in map(str, DRIFT_ASKED):
            at = r["at"][v]
            err = fmt(at.get("error_deg"), "7.3f")
            if at.get("compared") is False and "error_deg" in at:
                err += "*"
            cells += [fmt(at.get("theta_star"), "8.3f"), fmt(at.get("angle_deg"), "8.3f"),
                      f"{err:>7}"]
            if not at["truth_source"].startswith("theta_star_by_speed"):
                sources.setdefault(f"{v} km/h truth: {at['truth_source']}", []).append(r["case"])
            if "error" in at:
                notes.append(f"{r['case']} {v} km/h: {at['error']}")
            if at.get("feasible") is False:
                notes.append(f"{r['case']} {v} km/h: optimize answer infeasible, not compared")
        run_errs = [(x["error_deg"], v) for v, x in r["campaign_answers"].items()
                    if x.get("error_deg") is not None]
        worst = max(run_errs) if run_errs else None
        run_err = f"{worst[0]:.3f}@{worst[1]}" if worst else "-"
        unverified = [v for v, x in r["campaign_answers"].items() if not x.get("verified")]
        if unverified:
            reasons = sorted({r["campaign_answers"][v].get("stop_reason") or "?" for v in unverified})
            notes.append(f"{r['case']}: not verified at {', '.join(unverified)} km/h: "
                         + "; ".join(reasons))
        far = [f"{v} km/h {x['angle_deg']:.3f} vs {x['theta_star']:.3f}"
               for v, x in r["campaign_answers"].items()
               if x.get("verified") and x.get("feasible") is not False
               and x.get("error_deg") is not None and x["error_deg"] > r["run_limit_deg"]]
        if far:
            notes.append(f"{r['case']}: verified answer(s) of the run off by more than "
                         f"tolerance + 0.1 x noise_sd = {r['run_limit_deg']:.2f} deg: "
                         + ", ".join(far))
        same = r["run_evaluations"] == r["store_evaluations"]
        if not same:
            notes.append(f"{r['case']}: run JSON says {r['run_evaluations']} evaluations, "
                         f"the store holds {r['store_evaluations']}")
        if r.get("store_note"):
            notes.append(f"{r['case']}: {r['store_note']}")
        log(f"{r['case']:8} {r['noise_sd']:5.1f} {r['run_evaluations']:5d} "
            f"{fmt(r['store_evaluations'], '5d')}{'' if same else '!'} "
            f"{sum(1 for x in ver.values() if x)}/{len(ver):<3} " + " ".join(cells)
            + f" {r['limit_deg']:6.2f} {run_err:>9}  " + ("ok" if r["ok"] else "MISSED"))
    bounded = [r for r in rows if "error" not in r
               and any(r["at"][v].get("root_sd_bound_deg") for v in map(str, DRIFT_ASKED))]
    if bounded:
        log("Root sd at the asked speeds against its bound (root_sd_bound_deg: the least any "
            "design of the run's pairs at its speeds could give with the root linear in speed "
            "and its slope known)")
        log(f"{'case':8} {'pairs':>5} " + " ".join(
            f"{'sd' + v:>7} {'bound' + v:>8} {'ratio':>5}" for v in map(str, DRIFT_ASKED)))
        for r in bounded:
            cells = []
            for v in map(str, DRIFT_ASKED):
                sd, bound = r["at"][v].get("root_sd_deg"), r["at"][v].get("root_sd_bound_deg")
                ratio = sd / bound if sd is not None and bound else None
                cells.append(f"{fmt(sd, '7.3f')} {fmt(bound, '8.3f')} {fmt(ratio, '5.2f')}")
            log(f"{r['case']:8} {r['run_evaluations'] // 2:5d} " + " ".join(cells))
    for text, names in sources.items():
        log(f"  note: {text} ({', '.join(names)})")
    for n in notes:
        log("  note: " + n)


def budget_line(budget):
    """The [refine] max_evaluations line, or none (pantopt's default) when no budget was given."""
    return "" if budget is None else f"max_evaluations = {budget}\n"


# ---------------------------------------------------------------- part B

def part_model(a, pantopt, out):
    speeds = MODEL_SPEEDS
    head = dict(static=a.static_uplift, window=window_toml(a.model_window))
    tail = CAMPAIGN_TAIL.format(tol=a.tolerance, budget=budget_line(a.budget))
    log(f"[model] one campaign over {speeds} km/h ...")
    multi = run_campaign(pantopt, out, "model-speeds",
                         CAMPAIGN_HEAD.format(name="model-speeds", speeds=", ".join(map(str, speeds)),
                                              **head) + "\n" + MODEL_EVALUATOR + tail)
    row = {"part": "model", "campaign_speeds_kmh": speeds, "speed_kmh": MODEL_ASKED,
           "limit_deg": 0.05, "window": a.model_window, "static_uplift_N": a.static_uplift}
    ok = True
    log(f"[model] truth at {MODEL_ASKED:g} km/h (bisection on pantopt eval) ...")
    truth330 = model_truth(pantopt, MODEL_ASKED)
    row["theta_star"] = truth330
    if "error" in multi:
        row["error"] = multi["error"]
        ok = False
    else:
        row.update(run_evaluations=multi["run_evaluations"],
                   store_evaluations=multi["store_evaluations"])
        o = optimize(pantopt, multi["store"], MODEL_ASKED, os.path.join(out, "model-speeds.optimize"))
        if "error" in o:
            row["optimize_error"] = o["error"]
            ok = False
        else:
            row.update(angle_deg=o["angle_deg"], feasible=o.get("feasible"),
                       root_sd_deg=o.get("root_sd_deg"))
            if truth330 is None:
                row["note"] = "no sign change of the model's mismatch over [0, 17] deg"
                ok = False
            else:
                row["error_deg"] = abs(o["angle_deg"] - truth330)
                ok = row["error_deg"] <= 0.05
    separate_total = 0
    row["speeds"] = []
    for v in speeds:
        log(f"[model] single-speed campaign at {v} km/h; truth at {v} km/h ...")
        name = f"model-{v}"
        sep = run_campaign(pantopt, out, name, CAMPAIGN_HEAD.format(name=name, speeds=str(v), **head)
                           + "\n" + MODEL_EVALUATOR + tail)
        t = model_truth(pantopt, v)
        s = {"speed_kmh": v, "theta_star": t}
        for label, res in (("campaign", multi), ("separate", sep)):
            if "error" in res:
                s[label] = {"error": res["error"]}
                continue
            ans = res["answers"].get(float(v))
            if ans is None:
                s[label] = {"error": f"no answer at {v} km/h"}
                continue
            s[label] = {"angle_deg": ans["angle_deg"], "evaluations": ans.get("evaluations"),
                        "verified": ans.get("verified"), "feasible": ans.get("feasible"),
                        "error_deg": None if t is None else abs(ans["angle_deg"] - t)}
        if "error" in sep:
            ok = False
        else:
            s["separate"]["store_evaluations"] = sep["store_evaluations"]
            s["separate"]["run_evaluations"] = sep["run_evaluations"]
            separate_total += sep["store_evaluations"] or 0
        row["speeds"].append(s)
    row["separate_store_evaluations"] = separate_total
    row["ok"] = ok
    print(json.dumps(row), flush=True)
    return row, 0 if ok else 1


def model_table(r, tol):
    log("")
    log(f"Part B: built-in model, window {r['window']} N, static {r['static_uplift_N']:g} N")
    if "error" in r:
        log(f"  one campaign over {r['campaign_speeds_kmh']}: ERROR {r['error']}")
    else:
        same = r["run_evaluations"] == r["store_evaluations"]
        log(f"  one campaign over {r['campaign_speeds_kmh']} km/h: {r['store_evaluations']} "
            f"evaluations in the store (run JSON: {r['run_evaluations']}{'' if same else ', DIFFERS'})")
    log(f"  separate single-speed campaigns: {r['separate_store_evaluations']} evaluations in all")
    if "optimize_error" in r:
        log(f"  optimize --speed {r['speed_kmh']:g}: ERROR {r['optimize_error']}")
    elif "angle_deg" in r:
        log(f"  optimize --speed {r['speed_kmh']:g}: {r['angle_deg']:.4f} deg, truth "
            f"{fmt(r['theta_star'], '.4f')}, error {fmt(r.get('error_deg'), '.4f')}, limit 0.05: "
            + ("ok" if r["ok"] else "MISSED"))
    log(f"  {'speed':>5} {'truth':>8} {'campaign':>8} {'err':>7} {'evals':>5} {'ver':>3} {'feas':>4}"
        f" | {'separate':>8} {'err':>7} {'evals':>5} {'ver':>3} {'feas':>4}")
    for s in r["speeds"]:
        cells = []
        for label in ("campaign", "separate"):
            x = s[label]
            if "error" in x:
                cells.append(f"ERROR {x['error']}")
                continue
            mark = "" if x.get("feasible") is False or (x.get("error_deg") or 0) <= tol else "!"
            cells.append(f"{x['angle_deg']:8.4f} {fmt(x.get('error_deg'), '7.4f')}{mark:1}"
                         f"{fmt(x.get('evaluations'), '4d')} {'y' if x.get('verified') else 'n':>3} "
                         f"{'y' if x.get('feasible') else 'n':>4}")
        log(f"  {s['speed_kmh']:5d} {fmt(s['theta_star'], '8.4f')} " + " | ".join(cells))
    log("  (evals per speed as the run JSON gives them; an infeasible answer is the least-violating"
        f" angle; '!' marks an error above the tolerance {tol:g})")


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pantopt", default=os.path.join(ROOT, "build", "app", "pantopt"))
    ap.add_argument("--truth", default=os.path.join(os.path.dirname(ROOT), "shared", "bench",
                                                    "truth.py"))
    ap.add_argument("--cases", help="default: cases-public.json beside truth.py")
    ap.add_argument("--python", default="/usr/bin/python3", help="interpreter for truth.py")
    ap.add_argument("--case", action="append", help="part A cases (repeat or comma-separate)")
    ap.add_argument("--part", choices=["drift", "model", "both"], default="both")
    ap.add_argument("--window", default="0:1000", help="part A contact window MIN:MAX N")
    ap.add_argument("--model-window", default="110:180", help="part B contact window")
    ap.add_argument("--static-uplift", type=float, default=80.0)
    ap.add_argument("--tolerance", type=float, default=0.05)
    ap.add_argument("--budget", type=int, default=None,
                    help="[refine] max_evaluations (default: none written, so pantopt's own "
                         "default applies: 30 per speed of the campaign)")
    ap.add_argument("--timeout", type=float, default=3600, help="seconds per pantopt call")
    ap.add_argument("--out")
    a = ap.parse_args()
    a.truth = os.path.abspath(a.truth)
    a.cases = os.path.abspath(a.cases or os.path.join(os.path.dirname(a.truth),
                                                      "cases-public.json"))
    pantopt = Pantopt(a.pantopt, a.timeout)
    out = os.path.abspath(a.out or tempfile.mkdtemp(prefix="pantopt-speed-bench-"))
    os.makedirs(out, exist_ok=True)
    start_mtime = pantopt.mtime()
    rc, version, _ = pantopt(["--version"])
    log(f"{version.strip()} ({pantopt.path}, built {time.ctime(start_mtime)}); output in {out}")
    t0 = time.time()
    failures = 0
    drift_rows, model_row = [], None
    if a.part in ("drift", "both"):
        drift_rows, f = part_drift(a, pantopt, out)
        failures += f
    if a.part in ("model", "both"):
        model_row, f = part_model(a, pantopt, out)
        failures += f
    if drift_rows:
        drift_table(drift_rows)
    if model_row:
        model_table(model_row, a.tolerance)
    log(f"\n{time.time() - t0:.0f} s; {failures} case(s) missed a limit or failed")
    if pantopt.mtime() != start_mtime:
        log(f"warning: {pantopt.path} was rebuilt during the run: the results mix builds")
        failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
