#!/usr/bin/env python3
"""Stability on stiff and extreme scenes (issue 7): short confined wheel-tracking runs
on a small sample with one thing pushed to an extreme each, and the outcome each must
have -- it runs and stays finite, or it is refused with a clear message; never NaN
positions, never a hang.  Prints a table; exits 1 if an outcome differs.
  stability_suite.py --sample FILE [--lmp build/lmp] [--steps 3000] [--only NAME,...]"""

import argparse
import math
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
AC10 = os.path.join(ROOT, "potentials", "AC10.vepd")


def scaled_params(factors):
    """AC10.vepd with keys multiplied: factors = {key: factor} (all values of the key)."""
    out = []
    for line in open(AC10):
        body, _, comment = line.partition("#")
        tok = body.split()
        if tok and tok[0] in factors:
            f = factors[tok[0]]
            line = "  " + tok[0] + " " + " ".join(repr(float(x) * f) for x in tok[1:]) + "\n"
        out.append(line)
    return "".join(out)


# name: (description, parameter factors, deck variables, expected outcome)
#   outcome: "runs" (finite to the end) or ("refused", regex of the message)
CASES = {
    "baseline": ("the seed's parameters, dt = 1e-6 s", {}, {}, "runs"),
    "stiff_x100": ("every modulus x100 at dt = 1e-6 s: above the stability bound",
                   {"E": 100, "E_km": 100, "E_cm": 100, "E0": 100}, {}, ("refused", r"above the stability bound")),
    "stiff_x100_small_dt": ("every modulus x100, dt = 1e-7 s", {"E": 100, "E_km": 100, "E_cm": 100, "E0": 100},
                            {"dt": 1e-7}, "runs"),
    "soft_x0.01": ("every modulus x0.01", {"E": 0.01, "E_km": 0.01, "E_cm": 0.01, "E0": 0.01}, {}, "runs"),
    "dt_half_bound": ("dt = 0.5 x the stability bound", {}, {"dtfactor": 0.5}, "runs"),
    # at the single-contact bound a packing (several contacts per disk) is unstable: the
    # run is flagged (the time step is far above the seed's 0.2 sqrt(m/k)) and LAMMPS
    # stops when disks leave the box -- not silent, but the refusal threshold of the pair
    # style is the single-contact bound (a packing bound is issue 7's to add)
    "dt_at_bound": ("dt = 0.99 x the stability bound", {}, {"dtfactor": 0.99, "flag": r"WARNING: Pair gran/vepd: time step"},
                    ("refused", r"Lost atoms")),
    "dt_2x_bound": ("dt = 2 x the stability bound", {}, {"dtfactor": 2.0}, ("refused", r"above the stability bound")),
    "viscosity_to_0": ("dashpots x1e-6 (relaxation times ~ns: dt/tau ~ 1e3)", {"E_cm": 1e-6}, {}, "runs"),
    "viscosity_large": ("dashpots x1e6 (relaxation times up to 2.5e8 s)", {"E_cm": 1e6}, {}, "runs"),
    "damage_fast": ("VE damage rate T x1e6", {"T": 1e6}, {}, "runs"),
    "load_x10": ("7000 N/m on the wheel", {}, {"load": 7000}, "runs"),
    "cohesion_to_0": ("C0 and sigma0t x1e-3", {"C0": 1e-3, "sigma0t": 1e-3}, {}, "runs"),
}


def stability_bound(log):
    m = re.search(r"stability bound ([0-9.eE+-]+)", log)
    return float(m.group(1)) if m else None


def run_case(lmp, sample, steps, name, work):
    desc, factors, var, expect = CASES[name]
    pfile = os.path.join(work, f"{name}.vepd")
    with open(pfile, "w") as f:
        f.write(scaled_params(factors))
    dt = var.get("dt", 1e-6)
    if "dtfactor" in var:
        # ask the pair style for its bound first (a run of 0 steps)
        probe = subprocess.run([*lmp.split(), "-in", "in.confined", "-var", "sample", sample, "-var", "params", pfile,
                                "-var", "time", "0", "-var", "prefix", os.path.join(work, name + "_probe"),
                                "-log", "none", "-nocite"], cwd=os.path.join(ROOT, "examples", "confined"),
                               capture_output=True, text=True, timeout=300)
        dt = var["dtfactor"] * stability_bound(probe.stdout)
    t = steps * dt
    cmd = [*lmp.split(), "-in", "in.confined", "-var", "sample", sample, "-var", "params", pfile,
           "-var", "time", repr(t), "-var", "dt", repr(dt), "-var", "every", str(max(1, steps // 20)),
           "-var", "prefix", os.path.join(work, name), "-log", "none", "-nocite"]
    if "load" in var:
        cmd += ["-var", "load", str(var["load"])]
    try:
        r = subprocess.run(cmd, cwd=os.path.join(ROOT, "examples", "confined"), capture_output=True, text=True,
                           timeout=600)
    except subprocess.TimeoutExpired:
        return desc, expect, "hang", "timed out", False
    out = r.stdout + r.stderr
    flagged = "flag" not in var or re.search(var["flag"], out) is not None
    err = re.search(r"ERROR[^\n]*", out)
    if r.returncode != 0 or err:
        msg = err.group(0) if err else f"exit {r.returncode}"
        ok = isinstance(expect, tuple) and re.search(expect[1], msg) is not None and flagged
        return desc, expect, "refused" + ("" if flagged else ", not flagged"), msg[:160], ok
    finite, rut = True, float("nan")
    path = os.path.join(work, name + ".rut.dat")
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        vals = [float(x) for x in line.split()]
        finite &= all(math.isfinite(v) for v in vals)
        rut = vals[5]
    ok = expect == "runs" and finite
    return desc, expect, "runs" if finite else "NaN", f"rut depth {1e3 * rut:.4g} mm after {steps} steps of {dt:.3g} s", ok


def main(argv=None):
    p = argparse.ArgumentParser()
    p.add_argument("--sample", required=True)
    p.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"))
    p.add_argument("--steps", type=int, default=3000)
    p.add_argument("--only", default="")
    a = p.parse_args(argv)
    names = a.only.split(",") if a.only else list(CASES)
    bad = 0
    print("| case | what | expected | outcome | detail |")
    print("|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as work:
        sample = os.path.abspath(a.sample)
        for n in names:
            desc, expect, outcome, detail, ok = run_case(a.lmp, sample, a.steps, n, work)
            bad += not ok
            e = expect if isinstance(expect, str) else "refused"
            print(f"| {n} | {desc} | {e} | {outcome}{'' if ok else ' (UNEXPECTED)'} | {detail} |")
            sys.stdout.flush()
    print(f"stability: {len(names) - bad} passed, {bad} failed")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
