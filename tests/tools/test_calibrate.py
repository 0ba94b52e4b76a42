"""tools/calibrate.py on the small regression sample: a synthetic target from the tool's
own forward run at known values (load 850 N/m, Maxwell dashpots x 1.3) is recovered from
the default start (700 N/m, x 1) within 2 %; the fit is interrupted after 6 runs and the
same command goes on from the cache; bad input is refused with a message."""

import argparse
import json
import os
import subprocess
import sys
import tempfile

from checks import Checks

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TOOL = os.path.join(ROOT, "tools", "calibrate.py")
SAMPLE = os.path.join(ROOT, "tests", "lammps", "regression", "sample_60x25_s1.data")
WANT = {"load": 850.0, "viscosity": 1.3}

ap = argparse.ArgumentParser()
ap.add_argument("--lmp", required=True)
lmp = ap.parse_args().lmp
check = Checks("calibrate")
work = tempfile.mkdtemp(prefix="asphalt-calibrate-")


def tool(*args):
    r = subprocess.run([sys.executable, TOOL, "--sample", SAMPLE, "--lmp", lmp, *args],
                       capture_output=True, text=True, cwd=work)
    return r.returncode, r.stdout + r.stderr


target = os.path.join(work, "target.csv")
rc, out = tool("--make-target", target, "--at", "load=850,viscosity=1.3", "--time", "5", "--out", "cal")
check(f"the synthetic target is written ({out.strip()[-200:]})", rc == 0 and os.path.exists(target))
fit = ["--target", target, "--fit", "load=400:1400", "--fit", "viscosity=0.5:2", "--out", "cal", "--jobs", "2"]
rc, first = tool(*fit, "--max-runs", "6")
check("a fit stopped by --max-runs says so and how to go on",
      rc == 0 and "--max-runs 6 new runs used (the same command goes on from the cache)" in first)
check("it made 6 runs", first.count("calibrate: run ") == 6 and "(cached)" not in first)
rc, second = tool(*fit)
print(second)
check("the same command goes on: the first 6 runs come from the cache",
      rc == 0 and second.count("(cached)") == 6 and "calibrate: converged" in second)
res = json.load(open(os.path.join(work, "cal", "fit.json")))
for name, want in WANT.items():
    got = res["fitted"][name]
    check(f"{name} recovered: {got:.5g} against {want:g} (within 2 %), started at {res['start'][name]:g}",
          abs(got / want - 1) < 0.02)
check(f"the misfit is below 1 % of the target's RMS ({100 * res['misfit_relative']:.3g} %)",
      res["misfit_relative"] < 0.01)
check(f"the fit moved: the start's misfit {res['misfit_start_rms_mm']:.3g} mm is more than 10 x the fit's",
      res["misfit_start_rms_mm"] > 10 * res["misfit_rms_mm"])
check("fit.csv and fit.png are written",
      all(os.path.getsize(os.path.join(work, "cal", f)) > 0 for f in ("fit.csv", "fit.png")))
check("nothing is at a bound", res["at_bound"] == [])

# a start on a bound (SciPy moves it inside; the start reported is the first run)
rc, out = tool("--target", target, "--fit", "load=400:1400", "--start", "load=400", "--out", "edge",
               "--max-runs", "2")
check(f"a start on a bound runs ({out.strip()[-160:]})", rc == 0 and "Traceback" not in out
      and json.load(open(os.path.join(work, "edge", "fit.json")))["start"]["load"] >= 400.0)
# the cache keeps the settings the curves depend on: another fixed load is refused
rc, out = tool("--target", target, "--fit", "viscosity=0.5:2", "--load", "850", "--out", "fixed", "--max-runs", "1")
rc2, out2 = tool("--target", target, "--fit", "viscosity=0.5:2", "--load", "600", "--out", "fixed", "--max-runs", "1")
check(f"a cache made at another --load is refused ({out2.strip()[-120:]})",
      rc == 0 and rc2 == 1 and "was made with other settings" in out2)
# a run that fails (a time step far above the packing's limit): the fit stops, says why
rc, out = tool("--target", target, "--fit", "load=400:1400", "--var", "dt=1e-2", "--out", "fails")
check(f"a failed run stops the fit with its message ({out.strip()[-200:]})",
      rc == 1 and "failed" in out and "narrow the --fit bounds" in out and "Traceback" not in out)

# bad input: a clear message, exit status 1, no traceback
bad = os.path.join(work, "bad.csv")
with open(bad, "w") as f:
    f.write("time,depth\n1,0.1\n2,0.2\n")
for args, msg in [
    (["--target", target, "--fit", "stiffness=0.5:2"], "--fit stiffness: not a parameter"),
    (["--target", target, "--fit", "load=900:400"], "the bounds must be LO:HI with 0 < LO < HI"),
    (["--target", target, "--fit", "load=400:900", "--start", "viscosity=1"], "--start viscosity: not fitted"),
    (["--target", target, "--fit", "vepd:Ekm=0.5:2"], "no vepd:Ekm to scale"),
    (["--target", bad, "--fit", "load=400:900"], "the target needs a column t (s) or passes, and rut (mm)"),
    (["--target", target, "--fit", "load=400:900", "--time", "1"], "is shorter than the target"),
    (["--target", target, "--fit", "load=400:900", "--var", "load=900"], "the tool sets load itself"),
    (["--target", target, "--fit", "load=400:900", "--max-runs", "0"], "--max-runs 0: at least 1"),
]:
    rc, out = tool("--out", "bad", "--max-runs", "1", *args)
    check(f"refused: {msg}", rc == 1 and msg in out and "Traceback" not in out)
sys.exit(check.finish())
