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

# the middle station's readings: one per pass over it, where mid_passes grows; the rows
# between passes repeat the last reading, and the rows before the first pass are none
d = {"passes": np.array([0.0, 0.2, 0.6, 0.9, 1.5, 1.8, 2.5, 2.9]),
     "mid_passes": np.array([0, 0, 1, 1, 2, 2, 3, 3]),
     "rut_mid": np.array([0.0, 0.0, 1e-4, 1e-4, 3e-4, 3e-4, 4e-4, 4e-4])}
cyc, rut = asphalt_io.middle_readings(d)
check(f"middle_readings: the rows where mid_passes grows ({cyc.tolist()}, {rut.tolist()})",
      cyc.tolist() == [0.3, 0.75, 1.25] and rut.tolist() == [1e-4, 3e-4, 4e-4])
cyc, rut = asphalt_io.middle_readings({k: v[:2] for k, v in d.items()})
check("middle_readings: none before the first pass", len(cyc) == 0 and len(rut) == 0)

# tools/standard_results.py (the 3D decks' end-of-run line): the slab's height from its
# data file, WTS over the readings' second half, the LAMMPS variables; n/a before a reading
TOOL2 = os.path.join(HERE, "..", "..", "tools", "standard_results.py")
with tempfile.TemporaryDirectory() as d:
    slab = os.path.join(d, "slab.data")
    with open(slab, "w") as f:
        f.write("a slab\n\n1 atoms\n1 atom types\n\n0 0.04 xlo xhi\n0.0 0.025 ylo yhi\n0 0.06 zlo zhi\n\n"
                "Atoms # sphere\n\n1 1 0.002 2650 0.02 0.01 0.03\n")
    check("data_box reads the mould", asphalt_io.data_box(slab) == ((0.0, 0.04), (0.0, 0.025), (0.0, 0.06)))
    table = os.path.join(d, "run.rut3d.dat")
    with open(table, "w") as f:
        f.write("# step t passes mid_passes rut_mid\n")
        for k in range(40):     # a reading every 4 rows: rut 0.1 mm + 0.5 mm per 1000 cycles
            passes = 100.0 * k
            m = k // 4
            f.write(f"{k} {0.1 * k!r} {passes!r} {m} {(1e-4 + 0.5e-6 * (50.0 * 4 * m)) if m else 0.0!r}\n")
    out = os.path.join(d, "en.in")
    r = subprocess.run([sys.executable, TOOL2, table, "--sample", slab, "--out", out], capture_output=True, text=True)
    check(f"standard_results.py --out exits 0, quietly (the deck prints them) ({r.stderr.strip()[-300:]})",
          r.returncode == 0 and not r.stdout.strip())
    r = subprocess.run([sys.executable, TOOL2, table, "--sample", slab], capture_output=True, text=True)
    check(f"standard_results.py: WTS 0.5 from the readings, PRD (0.1 + 0.5 x 1.8) mm / 25 mm = 4 % ({r.stdout.strip()})",
          "WTS 0.5 mm per 1000 cycles" in r.stdout and "PRD 4 %" in r.stdout and "of the slab's 25 mm" in r.stdout)
    check("standard_results.py: the deck's variables", open(out).read().split("\n")[:2] ==
          ["variable en_wts string 0.5", "variable en_prd string 4"])
    with open(table, "w") as f:
        f.write("# step t passes mid_passes rut_mid\n0 0 0 0 0\n10 0.1 0.2 0 0\n")
    r = subprocess.run([sys.executable, TOOL2, table, "--sample", slab, "--out", out], capture_output=True, text=True)
    check(f"standard_results.py before a reading: n/a ({r.stdout.strip()})",
          r.returncode == 0 and open(out).read() == "variable en_wts string n/a\nvariable en_prd string n/a\n")
    with open(slab, "w") as f:
        f.write("a slab\n\n0 0.04 xlo xhi\n0 0.06 zlo zhi\n\nAtoms # sphere\n")
    r = subprocess.run([sys.executable, TOOL2, table, "--sample", slab], capture_output=True, text=True)
    check(f"a data file without ylo yhi: a clear error ({r.stderr.strip()})",
          r.returncode != 0 and "has no 'ylo yhi' line" in r.stderr)
    # plot_rutting_3d.py takes the height from the run's manifest when --height is not given
    prefix = os.path.join(d, "run")
    with open(table, "w") as f:
        f.write("# " + COLS + "\n")
        for k in range(3):
            row = [k * 100, 0.1 * k, k, k, 0.03, 0.0, 0.0, 1e-3, 1e-3 * k, 3.0, 0.0,
                   2e-4, 15000.0, 10, 0, 0, 0, 0, 1000, 0, 0.5 * k]
            f.write(" ".join(repr(float(v)) for v in row) + "\n")
    with open(slab, "w") as f:
        f.write("a slab\n\n0 0.04 xlo xhi\n0 0.025 ylo yhi\n0 0.06 zlo zhi\n\nAtoms # sphere\n")
    with open(prefix + ".manifest.json", "w") as f:
        f.write('{"sample": {"path": "%s"}}' % slab)
    r = subprocess.run([sys.executable, TOOL, prefix], capture_output=True, text=True)
    check(f"plot_rutting_3d.py: the height from the manifest's slab: PRD 2 mm / 25 mm = 8 % ({r.stdout.strip()[-200:]})",
          r.returncode == 0 and "PRD 8 %" in r.stdout)
check.finish()
