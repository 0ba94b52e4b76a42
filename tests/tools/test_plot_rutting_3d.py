"""tools/plot_rutting_3d.py on a synthetic PREFIX.rut3d.dat: a rut depth at the middle
station growing by 0.2 mm per 1000 cycles gives WTS 0.2, PRD = rut / height, and the
two figures are written."""

import os
import subprocess
import sys
import tempfile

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
check.finish()
