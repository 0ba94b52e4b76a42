"""tools/plot_rutting_3d.py on a synthetic PREFIX.rut3d.dat: a rut depth at the middle
station growing by 0.2 mm per 1000 cycles gives WTS 0.2, PRD = rut / height, and the
two figures are written.  The standard results are asphalt_io.standard_results, the one
copy that tools/study_tables.py uses too: checked here on its own."""

import os
import subprocess
import sys
import tempfile

import math

import numpy as np

import asphalt_io
import plot_rutting_3d
from checks import Checks

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "..", "..", "tools", "plot_rutting_3d.py")
COLS = ("step t passes mid_passes wheel_z wheel_vz wheel_omega rut_contact rut_mid wheel_force wheel_fz "
        "patch_area patch_pressure wheel_contacts wall_left wall_right end_lo end_hi intact broken cpu")
check = Checks("plot_rutting_3d")

with tempfile.TemporaryDirectory() as d:
    prefix = os.path.join(d, "run")
    with open(prefix + ".rut3d.dat", "w") as f:
        f.write("# " + COLS + "\n")
        for k in range(41):
            passes = 1000.0 * k                 # 500 cycles per row
            rut_mid = 1e-3 + 0.2e-3 * (passes / 2) / 1000.0
            row = [k * 100, 0.1 * k, passes, passes, 0.03, 0.0, 0.0, rut_mid + 1e-4, rut_mid, 3.0, 0.0,
                   2e-4, 15000.0, 10, 0, 0, 0, 0, 1000, 0, 0.5 * k]
            f.write(" ".join(repr(float(v)) for v in row) + "\n")
    r = subprocess.run([sys.executable, TOOL, prefix, "--height", "0.05"], capture_output=True, text=True)
    check(f"exit 0 ({r.stderr.strip()[-300:]})", r.returncode == 0)
    check(f"WTS 0.2 mm per 1000 cycles ({r.stdout.strip()[-300:]})", "WTS 0.2 mm per 1000 cycles" in r.stdout)
    # the last rut depth at the middle: 1 + 0.2 x 20 = 5 mm on a 50 mm slab: 10 %
    check("PRD 10 %", "PRD 10 %" in r.stdout)
    check("5.0000 mm at the middle station", "5.0000 mm at the middle station" in r.stdout)
    for name in ("rut3d", "wheel3d"):
        check(f"{name}.png written", os.path.getsize(prefix + f".{name}.png") > 10000)
    r = subprocess.run([sys.executable, TOOL, os.path.join(d, "none")], capture_output=True, text=True)
    check("a missing table: a clear error", r.returncode != 0 and "not found (run the deck first)" in r.stderr)
# the shared function: WTS over the second half of the cycles only (a different slope in
# the first half does not count), PRD from the last rut depth; NaN where undefined
check("plot_rutting_3d.py has no copy of standard_results (asphalt_io's)", not hasattr(plot_rutting_3d, "standard_results"))
cyc = np.linspace(0.0, 4000.0, 81)
rut = np.where(cyc < 2000, 1e-6 * cyc, 2e-3 + 0.3e-6 * (cyc - 2000))    # m: 1, then 0.3 mm per 1000 cycles
wts, prd = asphalt_io.standard_results(cyc, rut, 0.05)
check(f"standard_results: WTS 0.3 mm per 1000 cycles over the second half ({wts})", abs(wts - 0.3) < 1e-9)
check(f"standard_results: PRD = 2.6 mm / 50 mm = 5.2 % ({prd})", abs(prd - 5.2) < 1e-9)
wts, prd = asphalt_io.standard_results(np.array([10.0]), np.array([1e-3]), 0.0)
check(f"standard_results: one row, no height: NaN, NaN ({wts}, {prd})", math.isnan(wts) and math.isnan(prd))
check.finish()
