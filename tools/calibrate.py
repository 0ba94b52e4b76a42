#!/usr/bin/env python3
"""Fit the wheel load and/or groups of contact parameters to a target rut-depth curve
(issue 20): each evaluation runs the wheel-tracking deck on a sample; SciPy's bounded
least squares (trust-region reflective) moves the parameters.

  calibrate.py --target T.csv --fit load=400:1400 --fit viscosity=0.5:2 --sample S.data
               [--scene unconfined|confined] [--time T] [--mscale M] [--start NAME=V ...]
               [--var NAME=VALUE ...] [--lateral-weight W] [--max-runs N] [--jobs J]
               [--out DIR] [--lmp PATH] [--params FILE]
  calibrate.py --make-target T.csv --at load=850,viscosity=1.3 --sample S.data [...]

The target (CSV, a header line of names): a first column `t` (s of equivalent static
loading, as the decks' rut.dat) or `passes`, a column `rut` (rut depth since the first
contact, mm) and optionally `lateral` (the sum of the two side gauges, mm, unconfined).
--make-target writes one from the tool's own forward run at --at (a synthetic target:
the test of the tool recovers those values).

The parameters (--fit NAME=LO:HI, bounds; --start NAME=VALUE, default 700 N/m for the
load when inside its bounds, else the bounds' geometric mean; 1 for a factor):
  load        the wheel load, N/m (the decks' -var load)
  maxwell     factor on the Maxwell moduli E_km (Table 2)
  viscosity   factor on the Maxwell dashpots E_cm (Table 2)
  strength    factor on C0 and sigma0t (Table 2: the cohesion and tensile strength)
  softening   factor on uc_n and uc_s (Table 2)
  threshold   factor on sigma_max_n and sigma_max_s (Table 2: the VE-damage thresholds)
  E0          factor on E_f^0 (Table 2)
  T, B        factors on the VE-damage parameters T and B (Table 2)
  friction    factor on the plate's, walls' and wheel's friction (Table 1, wall mu)
  BLOCK:KEY   factor on one key of the parameter file (vepd:E_km, linear:mu, ...)
Factors act on every block of the file (mastic-mastic and mastic-aggregate alike).

The misfit: the residuals are model minus target at the target's points (the model's
rut depth interpolated in its rows; after a run that stopped early its last value), in
mm, plus W x the lateral residuals; the optimiser minimises their sum of squares in the
parameters' log space (each parameter scaled by its bounds), with its own forward
differences of one step of --fd-step there.  It stops at a relative change of 1e-3 in
the misfit or the parameters, or after --max-runs runs.

Restartable: every run's curve is kept in DIR/evaluations.json as it ends; the same
command again replays the optimiser's path from it (the runs are deterministic) and goes
on.  Progress: one line per run.  Writes DIR/fit.json (the fitted values, the misfit,
the runs, the settings), DIR/fit.csv (target, start and fit at the target's points) and
DIR/fit.png (target against start and fit).  Numerics: the deck's, at --mscale (default
10 000, the study's density scaling; docs/accuracy.md gives its error); say which when
quoting a fitted value."""

import argparse
import concurrent.futures
import json
import math
import os
import shutil
import subprocess
import sys
import time

import numpy as np

import asphalt_io

ROOT = asphalt_io.ROOT
GROUPS, BLOCKS = asphalt_io.PARAM_GROUPS, asphalt_io.PARAM_BLOCKS
# the deck variables the tool sets, and the option that sets each
RESERVED = {"load": "load or --fit load=LO:HI", "mscale": "mscale", "time": "time", "params": "params",
            "prefix": "out", "sample": "sample", "stop_rut": "target (1.5 x its deepest rut)",
            "every": "rows-every"}
DEFAULT_LOAD = 700.0


class Problem:
    """The forward model: one deck run per parameter point, cached by the point."""

    def __init__(self, args, names):
        self.args, self.names = args, names
        self.out = os.path.abspath(args.out)
        self.cache_path = os.path.join(self.out, "evaluations.json")
        self.cache = {}
        if os.path.exists(self.cache_path):
            with open(self.cache_path) as f:
                saved = json.load(f)
            if saved.get("settings") != self.settings():
                raise asphalt_io.InputError(
                    f"{self.cache_path} was made with other settings ({saved.get('settings')}); "
                    f"use another --out or delete it")
            self.cache = {tuple(e["key"]): e for e in saved["runs"]}
        self.new_runs = 0
        self.order = []          # the runs in the order the optimiser asked for them

    def settings(self):
        a = self.args
        # everything a run's curve depends on (the target only through the stopping depth)
        return {"scene": a.scene, "sample": os.path.abspath(a.sample), "time": a.time, "mscale": a.mscale,
                "params": os.path.abspath(a.params), "var": sorted(a.var), "names": self.names,
                "load": None if "load" in self.names else a.load, "stop_rut": a.stop_rut,
                "rows_every": a.rows_every}

    @staticmethod
    def key(values):
        return tuple(float(f"{v:.12g}") for v in values)

    def save(self):
        tmp = self.cache_path + ".tmp"
        with open(tmp, "w") as f:
            json.dump({"settings": self.settings(), "runs": list(self.cache.values())}, f)
        os.replace(tmp, self.cache_path)

    def parameter_file(self, point, folder):
        """The parameter file of the point {name: value}, scaled by its factors."""
        pfile = os.path.join(folder, "params.vepd")
        with open(pfile, "w") as f:
            f.write(asphalt_io.scaled_params(asphalt_io.group_factors(point), self.args.params))
        return pfile

    def run(self, values):
        """The run's rows (t, passes, rut mm, lateral mm) at the point; cached."""
        k = self.key(values)
        if k in self.cache:
            return self.cache[k], False
        point = dict(zip(self.names, k))
        a = self.args
        folder = os.path.join(self.out, "runs", "run_" + "_".join(f"{n}{v:.6g}" for n, v in point.items()))
        os.makedirs(folder, exist_ok=True)
        prefix = os.path.join(folder, "run")
        every = max(1, int(a.rows_every))
        v = {"time": a.time, "mscale": a.mscale, "every": str(every), "stop_rut": a.stop_rut,
             "params": self.parameter_file(point, folder), "load": point.get("load", a.load)}
        v.update(nv.split("=", 1) for nv in a.var)
        cmd = asphalt_io.deck_command(a.lmp, a.scene, a.sample, prefix, v)
        t0 = time.time()
        r = subprocess.run(cmd, cwd=os.path.join(ROOT, "examples", a.scene), capture_output=True, text=True)
        if r.returncode != 0:
            # kept in the cache: the runs are deterministic, the same command fails there again
            tail = "\n".join((r.stdout + r.stderr).strip().splitlines()[-5:])
            return {"key": list(k), "point": point, "failed": f"exit {r.returncode} ({prefix}.log):\n{tail}"}, True
        d = asphalt_io.read_table(prefix + ".rut.dat", need=("t", "passes", "rut_contact", "lateral_left",
                                                            "lateral_right"))
        entry = {"key": list(k), "point": point, "wall_s": round(time.time() - t0, 2),
                 "t": d["t"].tolist(), "passes": d["passes"].tolist(),
                 "rut": (1e3 * d["rut_contact"]).tolist(),
                 "lateral": (1e3 * (d["lateral_left"] + d["lateral_right"])).tolist()}
        shutil.rmtree(folder, ignore_errors=True)      # the curve is kept; the run's files are not needed
        return entry, True

    def evaluate(self, many):
        """The runs of several points, --jobs at a time; each saved as it ends."""
        todo = [v for v in many if self.key(v) not in self.cache]
        with concurrent.futures.ThreadPoolExecutor(max(1, self.args.jobs)) as pool:
            for entry, fresh in pool.map(self.run, todo):
                self.cache[tuple(entry["key"])] = entry
                self.new_runs += 1
                self.save()
        out = [self.cache.get(self.key(v)) for v in many]
        for e in out:
            if e is not None and "failed" in e:
                raise RunFailed(e)
        return out


def curve(entry, x_name, x):
    """The entry's rut depth (and lateral) at the target's x; held at its last row beyond."""
    xs = np.asarray(entry[x_name])
    return (np.interp(x, xs, entry["rut"], right=entry["rut"][-1]),
            np.interp(x, xs, entry["lateral"], right=entry["lateral"][-1]))


class OutOfRuns(Exception):
    pass


class RunFailed(Exception):
    """A deck run that failed (its cache entry)."""


def read_target(path):
    d = asphalt_io.read_csv(path)
    cols = d.names
    x_name = "t" if "t" in cols else "passes" if "passes" in cols else None
    if x_name is None or "rut" not in cols:
        raise asphalt_io.InputError(f"{path}: the target needs a column t (s) or passes, and rut (mm); "
                                    f"it has {' '.join(cols)}")
    x, rut = np.asarray(d[x_name], float), np.asarray(d["rut"], float)
    if len(x) < 2 or np.any(np.diff(x) <= 0):
        raise asphalt_io.InputError(f"{path}: {x_name} must increase, with at least 2 rows")
    lateral = np.asarray(d["lateral"], float) if "lateral" in cols else None
    for name, col in ((x_name, x), ("rut", rut), ("lateral", lateral)):
        if col is not None and not np.all(np.isfinite(col)):
            raise asphalt_io.InputError(f"{path}: column {name} has a value that is not a finite number")
    if not np.any(rut != 0.0):
        raise asphalt_io.InputError(f"{path}: the rut column is all zero: nothing to fit")
    return x_name, x, rut, lateral


def parse_pairs(items, what, bounds=False):
    out = {}
    for item in items:
        for part in item.split(","):
            name, eq, value = part.partition("=")
            name = name.strip()
            if not eq or not name:
                raise asphalt_io.InputError(f"{what} {part!r}: expected NAME={'LO:HI' if bounds else 'VALUE'}")
            if name != "load" and name not in GROUPS and (
                    ":" not in name or name.split(":", 1)[0] not in BLOCKS):
                raise asphalt_io.InputError(
                    f"{what} {name}: not a parameter (load, {', '.join(GROUPS)}, or BLOCK:KEY with BLOCK one of "
                    f"{', '.join(BLOCKS)})")
            try:
                v = tuple(float(w) for w in value.split(":")) if bounds else float(value)
            except ValueError:
                raise asphalt_io.InputError(f"{what} {part!r}: not a number")
            if bounds and (len(v) != 2 or not 0 < v[0] < v[1]):
                raise asphalt_io.InputError(f"{what} {part!r}: the bounds must be LO:HI with 0 < LO < HI")
            if not bounds and not v > 0:
                raise asphalt_io.InputError(f"{what} {part!r}: the value must be > 0")
            out[name] = v
    return out


def plot(path, x_name, x, rut, start, fit, names, start_pt, fit_pt):
    plt = asphalt_io.pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(x, rut, "ko", ms=4, label="target")
    ax.plot(x, start, "C0--", label="start: " + ", ".join(f"{n} {start_pt[n]:.4g}" for n in names))
    ax.plot(x, fit, "C3-", label="fit: " + ", ".join(f"{n} {fit_pt[n]:.4g}" for n in names))
    ax.set_xlabel("loading time (s)" if x_name == "t" else "passes")
    ax.set_ylabel("rut depth (mm)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    asphalt_io.save_figure(fig, path)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--target", help="the target curve (CSV): t or passes, rut (mm)[, lateral (mm)]")
    p.add_argument("--make-target", metavar="CSV", help="write a synthetic target from a run at --at")
    p.add_argument("--at", action="append", default=[], help="NAME=VALUE[,...]: the point of --make-target")
    p.add_argument("--points", type=int, default=20, help="rows of --make-target (default 20)")
    p.add_argument("--fit", action="append", default=[], help="NAME=LO:HI: a parameter to fit and its bounds")
    p.add_argument("--start", action="append", default=[], help="NAME=VALUE[,...]: the starting point")
    p.add_argument("--sample", required=True, help="the sample (tools/make_sample.py)")
    p.add_argument("--scene", default="unconfined", choices=("unconfined", "confined"))
    p.add_argument("--time", type=float, help="loading time of each run (s; default: the target's last t, "
                                              "or with passes the deck's -var time must be given)")
    p.add_argument("--mscale", type=float, default=1e4, help="density scaling (default 1e4, the study's)")
    p.add_argument("--load", type=float, default=DEFAULT_LOAD, help="the load when it is not fitted (N/m)")
    p.add_argument("--var", action="append", default=[], help="NAME=VALUE: another deck variable")
    p.add_argument("--params", default=asphalt_io.AC10, help="the parameter file the factors act on")
    p.add_argument("--lateral-weight", type=float, default=0.0, help="weight of the lateral residuals")
    p.add_argument("--max-runs", type=int, default=40, help="new runs at most (default 40)")
    p.add_argument("--fd-step", type=float, default=0.02, help="forward-difference step in scaled log space")
    p.add_argument("--rows-every", type=int, default=200, help="rut.dat interval of the runs (steps)")
    p.add_argument("--jobs", type=int, default=1, help="runs at a time (the differences' columns)")
    p.add_argument("--out", default="calibration", help="folder of the runs' cache and the results")
    p.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"), help="the lmp to run")
    a = p.parse_args(argv)
    for nv in a.var:
        if "=" not in nv:
            raise asphalt_io.InputError(f"--var {nv!r}: expected NAME=VALUE")
        if nv.split("=", 1)[0] in RESERVED:
            raise asphalt_io.InputError(f"--var {nv}: the tool sets {nv.split('=', 1)[0]} itself (use --"
                                        f"{RESERVED[nv.split('=', 1)[0]]})")
    if a.max_runs < 1:
        raise asphalt_io.InputError(f"--max-runs {a.max_runs}: at least 1")
    if not os.path.isfile(a.sample):
        raise asphalt_io.InputError(f"--sample {a.sample}: no such file (make one with tools/make_sample.py)")
    if not os.path.isfile(a.lmp.split()[0]) and shutil.which(a.lmp.split()[0]) is None:
        raise asphalt_io.InputError(f"--lmp {a.lmp}: not found (build it with tools/setup.sh)")
    os.makedirs(a.out, exist_ok=True)

    if a.make_target:
        asphalt_io.output_path(a.make_target, "--make-target")
        at = parse_pairs(a.at, "--at")
        if not at or a.time is None:
            raise asphalt_io.InputError("--make-target needs --at NAME=VALUE[,...] and --time")
        a.stop_rut = 0.0
        names = sorted(at)
        prob = Problem(a, names)
        entry, _ = prob.run([at[n] for n in names])
        t = np.asarray(entry["t"])
        x = np.linspace(t[-1] / a.points, t[-1], a.points)
        rut, lat = curve(entry, "t", x)
        with open(a.make_target, "w") as f:
            f.write("# synthetic target: tools/calibrate.py --make-target at " +
                    ", ".join(f"{n}={at[n]:g}" for n in names) +
                    f"; scene {a.scene}, mscale {a.mscale:g}, sample {os.path.basename(a.sample)}\n")
            f.write("t,rut,lateral\n" if a.scene == "unconfined" else "t,rut\n")
            for k in range(len(x)):
                f.write(f"{x[k]:.6g},{rut[k]:.6g}" + (f",{lat[k]:.6g}\n" if a.scene == "unconfined" else "\n"))
        print(f"calibrate: wrote {a.make_target} ({a.points} rows to t = {x[-1]:.4g} s; rut {rut[-1]:.4g} mm)")
        return 0

    if not a.target or not a.fit:
        raise asphalt_io.InputError("give --target CSV and at least one --fit NAME=LO:HI (or --make-target)")
    x_name, x, rut, lateral = read_target(a.target)
    if a.lateral_weight > 0 and lateral is None:
        raise asphalt_io.InputError(f"--lateral-weight needs a lateral column in {a.target}")
    bounds = parse_pairs(a.fit, "--fit", bounds=True)
    names = sorted(bounds)
    start = parse_pairs(a.start, "--start")
    for n in start:
        if n not in bounds:
            raise asphalt_io.InputError(f"--start {n}: not fitted (give --fit {n}=LO:HI)")
    if a.time is None:
        if x_name != "t":
            raise asphalt_io.InputError("a target in passes needs --time (s of loading per run)")
        a.time = float(x[-1])
    if x_name == "t" and a.time < x[-1] * (1 - 1e-9):
        raise asphalt_io.InputError(f"--time {a.time:g} is shorter than the target ({x[-1]:g} s): the fit would "
                                    f"compare the target's end with the run's last row; give --time {x[-1]:g} or more")
    # a run that ruts far past the target has said enough: stop it at 1.5 x the target's depth
    a.stop_rut = 1.5e-3 * float(np.max(rut)) + 1e-4
    lo = np.log([bounds[n][0] for n in names])
    hi = np.log([bounds[n][1] for n in names])

    def default_start(n):
        if n in start:
            return start[n]
        b = bounds[n]
        ref = DEFAULT_LOAD if n == "load" else 1.0
        return ref if b[0] <= ref <= b[1] else math.sqrt(b[0] * b[1])

    s0 = np.array([default_start(n) for n in names])
    u0 = (np.log(s0) - lo) / (hi - lo)
    if np.any(u0 < -1e-9) or np.any(u0 > 1 + 1e-9):
        raise asphalt_io.InputError("--start: the starting point must lie inside the --fit bounds")
    to_u = lambda v: np.clip((np.log(v) - lo) / (hi - lo), 0.0, 1.0)
    to_v = lambda u: np.exp(lo + np.clip(u, 0.0, 1.0) * (hi - lo))
    prob = Problem(a, names)
    t_start = time.time()

    def residuals_of(entry):
        m_rut, m_lat = curve(entry, x_name, x)
        r = m_rut - rut
        if a.lateral_weight > 0:
            r = np.concatenate([r, a.lateral_weight * (m_lat - lateral)])
        return r

    def report(values, entry, fresh):
        xs = entry[x_name]
        ends, step = xs[-1], (xs[-1] - xs[-2] if len(xs) > 1 else 0.0)    # (the rows' spacing)
        if ends < x[-1] - step * (1 + 1e-6) and entry["rut"][-1] < 1e3 * a.stop_rut:
            raise asphalt_io.InputError(f"the run at {entry['point']} ended at {x_name} = {ends:.4g}, before the "
                                        f"target's last point ({x[-1]:.4g}), without reaching the stopping depth: "
                                        f"give a longer --time")
        r = residuals_of(entry)
        prob.order.append(entry)
        print(f"calibrate: run {len(prob.order):3d} " + " ".join(f"{n}={v:.5g}" for n, v in zip(names, values)) +
              f"  misfit {math.sqrt(np.mean(r ** 2)):.4g} mm" + ("" if fresh else "  (cached)"), flush=True)

    def fun(u):
        v = to_v(u)
        if prob.key(v) not in prob.cache and prob.new_runs >= a.max_runs:
            raise OutOfRuns()
        fresh = prob.key(v) not in prob.cache
        (entry,) = prob.evaluate([v])
        report(v, entry, fresh)
        return residuals_of(entry)

    def jac(u):
        # forward differences in u, backward at the upper bound; the columns' runs at once
        pts, steps = [], []
        for k in range(len(u)):
            h = a.fd_step if u[k] + a.fd_step <= 1.0 else -a.fd_step
            e = np.array(u, float)
            e[k] += h
            pts.append(e)
            steps.append(h)
        todo = [to_v(e) for e in pts]
        if sum(prob.key(v) not in prob.cache for v in todo) + prob.new_runs > a.max_runs:
            raise OutOfRuns()
        fresh = [prob.key(v) not in prob.cache for v in todo]
        entries = prob.evaluate(todo)
        r0 = residuals_of(prob.cache[prob.key(to_v(u))])
        J = np.empty((len(r0), len(u)))
        for k, (v, entry) in enumerate(zip(todo, entries)):
            report(v, entry, fresh[k])
            J[:, k] = (residuals_of(entry) - r0) / steps[k]
        return J

    from scipy.optimize import least_squares
    status = "converged"
    try:
        res = least_squares(fun, to_u(s0), jac=jac, bounds=(0.0, 1.0), method="trf", x_scale=1.0,
                            ftol=1e-3, xtol=1e-3, gtol=1e-8, max_nfev=4 * a.max_runs)
        if not res.success:
            status = f"stopped: {res.message}"
    except OutOfRuns:
        status = f"stopped: --max-runs {a.max_runs} new runs used (the same command goes on from the cache)"
    except RunFailed as e:
        status = (f"stopped: the run at {e.args[0]['point']} failed, {e.args[0]['failed']}\n(the runs are "
                  f"deterministic, so the same command stops there again: narrow the --fit bounds)")
        if not prob.order:
            raise asphalt_io.InputError(status[len("stopped: "):])
    # the best point the optimiser saw; the start is its first run (SciPy may move a start
    # on a bound inside)
    best = min(prob.order, key=lambda e: float(np.sum(residuals_of(e) ** 2)))
    first = prob.order[0]
    fit_pt, start_pt = best["point"], first["point"]
    r = residuals_of(best)
    m_fit, _ = curve(best, x_name, x)
    m_start, _ = curve(first, x_name, x)
    rms = math.sqrt(np.mean(r ** 2))
    summary = {
        "status": status, "fitted": fit_pt, "start": start_pt, "bounds": bounds,
        "misfit_rms_mm": rms, "misfit_relative": rms / math.sqrt(np.mean(rut ** 2)),
        "misfit_start_rms_mm": math.sqrt(np.mean(residuals_of(first) ** 2)),
        "runs": len(prob.order), "new_runs": prob.new_runs, "target": os.path.abspath(a.target),
        "lateral_weight": a.lateral_weight, "settings": prob.settings(),
        "wall_s": round(time.time() - t_start, 1),
        "at_bound": [n for n in names if min(abs(math.log(fit_pt[n] / bounds[n][0])),
                                             abs(math.log(fit_pt[n] / bounds[n][1]))) < 1e-6],
    }
    with open(os.path.join(a.out, "fit.json"), "w") as f:
        json.dump(summary, f, indent=1)
    with open(os.path.join(a.out, "fit.csv"), "w") as f:
        f.write(f"{x_name},target_rut,start_rut,fit_rut\n")
        for k in range(len(x)):
            f.write(f"{x[k]:.6g},{rut[k]:.6g},{m_start[k]:.6g},{m_fit[k]:.6g}\n")
    plot(os.path.join(a.out, "fit.png"), x_name, x, rut, m_start, m_fit, names, start_pt, fit_pt)
    print(f"calibrate: {status}")
    print("calibrate: fitted " + ", ".join(f"{n} = {fit_pt[n]:.5g}" for n in names) +
          f"; misfit {rms:.4g} mm RMS ({100 * summary['misfit_relative']:.2g} % of the target's RMS); "
          f"{len(prob.order)} runs, {prob.new_runs} new; {a.out}/fit.json, fit.png")
    if summary["at_bound"]:
        print(f"calibrate: WARNING: {', '.join(summary['at_bound'])} at a bound: widen --fit to see the optimum")
    return 1 if "failed" in status else 0


if __name__ == "__main__":
    sys.exit(asphalt_io.main(main))
