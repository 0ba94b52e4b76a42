#!/usr/bin/env python3
"""Stability on stiff and extreme scenes (issue 7): short confined wheel-tracking runs
on a small sample with one thing pushed to an extreme each, and the outcome each must
have -- it runs and stays finite, or it is refused with a clear message; never NaN
positions, never a hang.  Prints a table; exits 1 if an outcome differs.
  stability_suite.py --sample FILE [--lmp build/lmp] [--steps 3000] [--only NAME,...] [--dim 3]
--dim 3: the same cases on the 3D test (examples/confined_3d: the rolling wheel, here with
a 10 mm wide wheel on a travel of a third of the slab's length, at 20 cycles/s so that it
moves within the run), on a slab of spheres (tools/make_sample.py --dim 3); load_x10 is
ten times the mean pressure on the wheel's patch."""

import argparse
import math
import os
import re
import subprocess
import sys
import tempfile

import asphalt_io

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def scaled_sample(src, dst, factor):
    """The data file with every diameter times factor: overlaps of a few percent become
    tens of percent (a sample that was not settled, or radii changed after packing)."""
    out, atoms = [], False
    for line in open(src):
        tok = line.split()
        if line.startswith("Atoms"):
            atoms = True
        elif atoms and len(tok) >= 7 and tok[0].isdigit():
            tok[2] = repr(float(tok[2]) * factor)
            line = " ".join(tok) + "\n"
        elif atoms and tok and not tok[0].isdigit():
            atoms = False
        out.append(line)
    with open(dst, "w") as f:
        f.writelines(out)


MAY_BE_UNSTABLE = r"WARNING: Pair gran/vepd: time step \S+ is above the packing's guaranteed-stable bound"
ALL_MODULI = {"E": 100, "E_km": 100, "E_cm": 100, "E0": 100}
# name: (description, parameter factors, deck variables, expected outcome)
#   outcome: "runs" (finite to the end, and no "may be unstable" warning unless "flag"
#   asks for one), ("refused", regex of the message), or ("flagged", regex): the warning
#   is printed, and the run either stays finite or stops with a LAMMPS error -- never NaN
#   dt factors refer to the bounds the pair style prints at set-up: "stable below" (the
#   critical estimate) and "unstable above" (the stability limit)
CASES = {
    "baseline": ("the seed's parameters, dt = 1e-6 s", {}, {}, "runs"),
    "stiff_x100": ("every modulus x100 at dt = 1e-6 s: above the single-contact bound", ALL_MODULI, {},
                   ("refused", r"above the stability bound \S+ of the stiffest contact")),
    "stiff_x100_small_dt": ("every modulus x100, dt = 1e-7 s", ALL_MODULI, {"dt": 1e-7}, "runs"),
    "soft_x0.01": ("every modulus x0.01", {"E": 0.01, "E_km": 0.01, "E_cm": 0.01, "E0": 0.01}, {}, "runs"),
    "dt_half_critical": ("dt = 0.5 x the critical estimate (the packing's stable bound)", {},
                         {"dtfactor": ("stable", 0.5)}, "runs"),
    "dt_at_critical": ("dt = 1 x the critical estimate", {}, {"dtfactor": ("stable", 0.9999)}, "runs"),
    "dt_2x_critical": ("dt = 2 x the critical estimate: may be unstable", {}, {"dtfactor": ("stable", 2.0)},
                       ("flagged", MAY_BE_UNSTABLE)),
    "dt_above_limit": ("dt = 1.05 x the packing's stability limit", {}, {"dtfactor": ("unstable", 1.05)},
                       ("refused", r"above the stability limit \S+ of the packing")),
    "viscosity_to_0": ("dashpots x1e-6 (relaxation times ~ns: dt/tau ~ 1e3)", {"E_cm": 1e-6}, {}, "runs"),
    "viscosity_large": ("dashpots x1e6 (relaxation times up to 2.5e8 s)", {"E_cm": 1e6}, {}, "runs"),
    "damage_fast": ("VE damage rate T x1e6", {"T": 1e6}, {}, "runs"),
    "load_x10": ("7000 N/m on the wheel", {}, {"load": 7000}, "runs"),
    "cohesion_to_0": ("C0 and sigma0t x1e-3", {"C0": 1e-3, "sigma0t": 1e-3}, {}, "runs"),
    "overlaps_large": ("every diameter x1.06 after packing: overlaps up to ~30 % of the radius", {},
                       {"diameter": 1.06, "flag": r"unbonded contacts overlap by up to"},
                       ("refused", r"has passed through")),
    "escape_soft_rig": ("the rig's surfaces (plate, walls, wheel) x1e-4 softer (E = 40 Pa): disks pass through",
                        {"wall:E": 1e-4}, {"steps": 40000},
                        ("refused", r"particle \d+ has passed through the (bottom plate|wheel)")),
}


# 3D (--dim 3): the outcomes that differ.  Diameters x1.06 in a slab of spheres are
# flagged but do not push a sphere through a surface within the run (measured: the slab
# swells, the wheel rises 0.15 mm in 3000 steps).
CASES_3D = {
    "load_x10": ("10 x the mean pressure on the wheel's patch (140 kPa)", {}, {"load": 7000}, "runs"),
    "overlaps_large": ("every diameter x1.06 after packing: overlaps up to ~30 % of the radius", {},
                       {"diameter": 1.06, "flag": r"unbonded contacts overlap by up to"},
                       ("flagged", r"unbonded contacts overlap by up to")),
}


def bounds(log):
    m = re.search(r"stable below ([0-9.eE+-]+) \(atom \d+\) and unstable above ([0-9.eE+-]+)", log)
    return {"stable": float(m.group(1)), "unstable": float(m.group(2))} if m else None


def deck(dim):
    """(folder, deck, table suffix, extra variables) of the scene the suite runs."""
    if dim == 3:
        return ("confined_3d", "in.confined_3d", ".rut3d.dat",
                ["-var", "width", "0.01", "-var", "travel", "0.006", "-var", "cpm", "1200"])
    return "confined", "in.confined", ".rut.dat", []


def run_case(lmp, sample, steps, name, work, dim=2):
    desc, factors, var, expect = CASES_3D[name] if dim == 3 and name in CASES_3D else CASES[name]
    folder, infile, table, extra = deck(dim)
    pfile = os.path.join(work, f"{name}.vepd")
    with open(pfile, "w") as f:
        f.write(asphalt_io.scaled_params(factors))
    dt = var.get("dt", 1e-6)
    if "diameter" in var:
        scaled = os.path.join(work, f"{name}.data")
        scaled_sample(sample, scaled, var["diameter"])
        sample = scaled
    if "dtfactor" in var:
        # ask the pair style for the packing's bounds first (a run of 0 steps)
        probe = subprocess.run([*lmp.split(), "-in", infile, "-var", "sample", sample, "-var", "params", pfile,
                                "-var", "mscale", "1", "-var", "dt", "1e-6",
                                "-var", "time", "0", "-var", "prefix", os.path.join(work, name + "_probe"),
                                "-log", "none", "-nocite", *extra], cwd=os.path.join(ROOT, "examples", folder),
                               capture_output=True, text=True, timeout=300)
        which, factor = var["dtfactor"]
        dt = factor * bounds(probe.stdout)[which]
    steps = var.get("steps", steps)
    t = steps * dt
    cmd = [*lmp.split(), "-in", infile, "-var", "sample", sample, "-var", "params", pfile,
           "-var", "time", repr(t), "-var", "dt", repr(dt), "-var", "mscale", "1",
           "-var", "every", str(max(1, steps // 20)),
           "-var", "prefix", os.path.join(work, name), "-log", "none", "-nocite", *extra]
    if "load" in var:  # (3D: the same factor on the mean pressure of the wheel's patch)
        cmd += ["-var", "load", str(var["load"])] if dim == 2 else ["-var", "pressure", str(14000.0 * var["load"] / 700)]
    try:
        r = subprocess.run(cmd, cwd=os.path.join(ROOT, "examples", folder), capture_output=True, text=True,
                           timeout=600)
    except subprocess.TimeoutExpired:
        return desc, expect, "hang", "timed out", False
    out = r.stdout + r.stderr
    want_flag = var.get("flag") or (expect[1] if isinstance(expect, tuple) and expect[0] == "flagged" else None)
    flagged = want_flag is None or re.search(want_flag, out) is not None
    warned = re.search(MAY_BE_UNSTABLE, out) is not None
    err = re.search(r"ERROR[^\n]*", out)
    if r.returncode != 0 or err:
        msg = err.group(0) if err else f"exit {r.returncode}"
        if isinstance(expect, tuple) and expect[0] == "flagged":
            return desc, expect, "flagged, stopped", msg[:160], flagged
        ok = isinstance(expect, tuple) and re.search(expect[1], msg) is not None and flagged
        return desc, expect, "refused" + ("" if flagged else ", not flagged"), msg[:160], ok
    d = asphalt_io.read_table(os.path.join(work, name + table), need=("rut_contact",), arrays=False)
    finite = all(math.isfinite(v) for c in d.values() for v in c)
    rut = d["rut_contact"][-1] if d["rut_contact"] else float("nan")
    detail = f"rut depth {1e3 * rut:.4g} mm after {steps} steps of {dt:.3g} s"
    if isinstance(expect, tuple) and expect[0] == "flagged":
        return desc, expect, "flagged, runs" if finite else "NaN", detail, finite and flagged
    if warned:
        return desc, expect, "runs, flagged (UNEXPECTED)", detail, False
    ok = expect == "runs" and finite
    return desc, expect, "runs" if finite else "NaN", f"rut depth {1e3 * rut:.4g} mm after {steps} steps of {dt:.3g} s", ok


def main(argv=None):
    p = argparse.ArgumentParser()
    p.add_argument("--sample", required=True)
    p.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"))
    p.add_argument("--steps", type=int, default=3000)
    p.add_argument("--only", default="")
    p.add_argument("--dim", type=int, default=2, choices=(2, 3))
    a = p.parse_args(argv)
    names = a.only.split(",") if a.only else list(CASES)
    bad = 0
    print("| case | what | expected | outcome | detail |")
    print("|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as work:
        sample = os.path.abspath(a.sample)
        for n in names:
            desc, expect, outcome, detail, ok = run_case(a.lmp, sample, a.steps, n, work, a.dim)
            bad += not ok
            e = expect if isinstance(expect, str) else expect[0]
            print(f"| {n} | {desc} | {e} | {outcome}{'' if ok else ' (UNEXPECTED)'} | {detail} |")
            sys.stdout.flush()
    print(f"stability: {len(names) - bad} passed, {bad} failed")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    asphalt_io.main(main)
