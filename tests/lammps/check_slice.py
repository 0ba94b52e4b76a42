"""The 2D wheel-tracking test on a thin 3D slice (issue 19; examples/slice_3d/in.slice_3d):
a slab of spheres periodic along z under the 2D section's rig extruded along z (fix
wheel/track section yes), serial and with mpirun -np 2.  The slice's sample comes from
tools/make_sample.py --dim 3 --periodic-z with a small gradation (top sieve 4.75 mm), so
that a 12 mm slice is longer than twice a contact's reach.  Checks: the wheel carries the
700 N/m load per unit thickness of the slice, the plate balances it with the slice's own
weight (unconfined), the bonds across the periodic boundary are made, 2 ranks give the same
history; a slice too thin for its spheres and a section on a box not periodic along z
are refused with their messages."""

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import asphalt_io
import lmptest

ROOT = os.path.abspath(os.path.join(lmptest.HERE, "..", ".."))
W, H, D = 0.06, 0.015, 0.012          # x across (the 50 mm wheel fits), y up, z periodic
GRADATION = "sieve_mm,passing_pct\n4.75,100\n3.35,70\n2.36,40\n"


def make_slice(args, work, depth=D):
    grad = os.path.join(work, "small.csv")
    with open(grad, "w") as f:
        f.write(GRADATION)
    out = os.path.join(work, "slice.data")
    lmp = lmptest.shlex.split(args.lmp)[0]
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "make_sample.py"), "--dim", "3",
                        "--periodic-z", "--gradation", grad, "--width", str(W), "--height", str(H),
                        "--depth", str(depth), "--porosity", "0.35", "--seed", "2", "--out", out, "--quiet", "--lmp", lmp],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.stdout.write(r.stdout[-3000:] + r.stderr[-3000:])
        raise SystemExit("FAILED: make_sample.py --periodic-z")
    return out


def run_slice(args, work, np, sample, prefix, mode="confined", time="0.02", extra=(), ok=True):
    cmd = [] if np == 1 else lmptest.mpi_prefix(args.mpiexec, np)
    cmd += [*lmptest.shlex.split(args.lmp), "-in", "in.slice_3d", "-var", "sample", sample, "-var", "mode", mode,
            "-var", "time", time, "-var", "mscale", "1", "-var", "dt", "1e-6", "-var", "every", "500",
            "-var", "prefix", os.path.join(work, prefix), "-log", os.path.join(work, prefix + ".log"),
            "-screen", "none", "-nocite", *extra]
    r = subprocess.run(cmd, cwd=os.path.join(ROOT, "examples", "slice_3d"), capture_output=True, text=True,
                       timeout=900)
    if not ok:
        return r
    if r.returncode != 0:
        sys.stdout.write(r.stdout[-3000:] + r.stderr[-3000:])
        raise SystemExit(f"FAILED: {' '.join(cmd)}")
    return asphalt_io.read_table(os.path.join(work, prefix + ".rut.dat"), arrays=False)


def slice_weight(sample):
    """The slice's real weight per unit thickness (N/m): rho 4/3 pi r^3 g over its length."""
    import math
    with open(sample) as f:
        text = f.read()
    zlo, zhi = map(float, re.search(r"^(\S+) (\S+) zlo zhi", text, re.M).groups())
    body = text.split("Atoms # sphere", 1)[1].strip().splitlines()
    m = 0.0
    for line in body:
        w = line.split()
        d, rho = float(w[2]), float(w[3])
        m += rho * math.pi / 6.0 * d ** 3
    return m * 9.81 / (zhi - zlo)


def runs(args, c):
    work = tempfile.mkdtemp(prefix="asphalt-slice-")
    sample = make_slice(args, work)
    s = run_slice(args, work, 1, sample, "serial")
    p = run_slice(args, work, 2, sample, "np2")
    n = len(s["t"])
    c.true(f"rows written ({n})", n >= 30 and n == len(p["t"]))
    c.close("the wheel carries the 700 N/m load (per unit thickness of the slice)", s["wheel_force"][-1], 700.0,
            rtol=0.01)
    c.true("the rut grows", s["rut_contact"][-1] > s["rut_contact"][n // 2] > 0)
    # the bonds across the periodic boundary too: as many as the generator's report counts
    # by the nearest image
    with open(sample[:-5] + ".report.json") as f:
        rep = json.load(f)
    c.close("bonds gran/vepd makes on the slice = the report's count (nearest images)", s["intact"][0],
            rep["bonded_pairs_gap_0.05"], atol=0)
    c.true("bonds were made", s["intact"][0] > 300)
    c.true("both walls push back", -s["wall_left"][-1] > 1.0 and s["wall_right"][-1] > 1.0)
    c.true("no sphere left", s["disks"][-1] == s["disks"][0])
    scale = max(abs(x) for x in s["rut_contact"])
    worst = max(abs(a - b) for a, b in zip(s["rut_contact"], p["rut_contact"]))
    # the summation order across ranks: as the 2D confined scene's tolerance
    c.true(f"2 ranks: the same rut-depth history ({worst:.3g} m of {scale:.3g} m, tolerance 1e-5)",
           worst <= 1e-5 * scale)
    c.true("2 ranks: the same bond counts", s["intact"] == p["intact"] and s["broken"] == p["broken"])
    with open(os.path.join(work, "serial.log")) as f:
        log = f.read()
    c.true("the deck puts the section's rig on the slice", re.search(r"wheel/track .* section yes", log) is not None)
    c.true(f"the slice's thickness is the box's z length ({D} m)",
           re.search(r"the section on a slice of spheres periodic along z, thickness 0\.012 m", log) is not None)
    c.true("the end line reports the run", "wheel-tracking run done: confined" in log)
    c.true("no error study for the slice: the end says so",
           re.search(r"no study for scene confined \(3D slice\)", log) is not None)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def unconfined(args, c):
    """Unconfined: the plate carries the wheel's load and the slice's weight (per unit
    thickness), and the spheres stay in the periodic box along z."""
    work = tempfile.mkdtemp(prefix="asphalt-slice-unc-")
    sample = make_slice(args, work)
    s = run_slice(args, work, 1, sample, "unc", mode="unconfined", time="0.03",
                  extra=("-var", "dump", "30000"))
    wt = slice_weight(sample)
    c.close("the wheel carries the 700 N/m load", s["wheel_force"][-1], 700.0, rtol=0.01)
    c.true("no wall forces without walls", max(map(abs, s["wall_left"] + s["wall_right"])) == 0.0)
    c.close(f"the plate carries the load and the slice's weight {wt:.4g} N/m", s["plate"][-1], 700.0 + wt,
            rtol=0.03)
    last = asphalt_io.last_frame(os.path.join(work, "unc.atoms.dump"), arrays=False).by_name()
    zs = last["z"]
    lo, hi = min(zs), max(zs)
    c.true(f"the spheres stay in the periodic box along z ([{lo:.4g}, {hi:.4g}] within [0, {D:g}])",
           lo >= 0.0 and hi < D)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def errors(args, c):
    work = tempfile.mkdtemp(prefix="asphalt-slice-err-")
    sample = make_slice(args, work)
    # the same slice in a box 8 mm long along z: shorter than twice a contact's reach
    with open(sample) as f:
        text = f.read()
    thin = os.path.join(work, "thin.data")
    with open(thin, "w") as f:
        f.write(re.sub(r"^\S+ \S+ zlo zhi", "0 0.008 zlo zhi", text, count=1, flags=re.M))
    r = run_slice(args, work, 1, thin, "thin", ok=False)
    with open(os.path.join(work, "thin.log")) as f:    # (-screen none: the message is in the log)
        out = r.stdout + r.stderr + f.read()
    c.true("a slice too thin for its spheres is refused",
           r.returncode != 0 and re.search(r"ERROR: Pair gran/vepd: the box is periodic along z and 0\.008 m long, "
                                           r"not longer than twice the reach of a contact", out) is not None)
    # section yes on a box with walls along z (boundary f f f)
    r = lmptest.run_text(args, work, "in.nonperiodic",
                         f"units si\ndimension 3\natom_style sphere\nboundary f f f\ncomm_modify vel yes\n"
                         f"read_data {sample}\npair_style gran/vepd\n"
                         f"pair_coeff * * {os.path.join(ROOT, 'potentials', 'AC10.vepd')} aggregate mastic\n"
                         f"fix rig all wheel/track mode confined load 700 section yes\n")
    out = r.stdout + r.stderr
    c.true("section yes on a box not periodic along z is refused",
           r.returncode != 0 and "ERROR: Fix wheel/track section yes needs a box periodic along z" in out)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


CASES = {"runs": runs, "unconfined": unconfined, "errors": errors}

if __name__ == "__main__":
    args = lmptest.parse_args()
    c = lmptest.Checker(f"slice.{args.case}")
    CASES[args.case](args, c)
    c.finish()
