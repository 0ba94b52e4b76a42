"""tools/surface_profile.py on a synthetic 3D dump: a layer of 1 mm spheres on a 1.5 mm grid
whose spheres under a 10 x 10 mm patch (x 15..25, z 25..35 mm) sink by 0.5 mm between the
frames: the rut profiles along and across the path show 0.5 mm there and nothing far
from it."""

import os
import subprocess
import sys
import tempfile

from checks import Checks

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "..", "..", "tools", "surface_profile.py")
check = Checks("surface_profile")


def frame(step, sunk):
    rows = []
    k = 0
    for i in range(26):
        for j in range(40):
            x, z = 0.00075 + 0.0015 * i, 0.00075 + 0.0015 * j
            y = 0.01 - (0.0005 if sunk and 0.015 <= x <= 0.025 and 0.025 <= z <= 0.035 else 0.0)
            k += 1
            rows.append(f"{k} 2 0.001 {x!r} {y!r} {z!r}")
    return (f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(rows)}\nITEM: BOX BOUNDS ff ff ff\n"
            "0 0.04\n0 0.02\n0 0.06\nITEM: ATOMS id type radius x y z\n" + "\n".join(rows) + "\n")


with tempfile.TemporaryDirectory() as d:
    prefix = os.path.join(d, "run")
    with open(prefix + ".atoms.dump", "w") as f:
        f.write(frame(0, False) + frame(1000, True))
    csv = os.path.join(d, "p.csv")
    r = subprocess.run([sys.executable, TOOL, prefix, "--x", "0.021", "--z", "0.031", "--band", "0", "--step",
                        "0.002", "--csv", csv, "--plot", os.path.join(d, "p.png")], capture_output=True, text=True)
    check(f"exit 0 ({r.stderr.strip()[-300:]})", r.returncode == 0)
    check(f"the largest rut depth 0.5 mm along and across ({r.stdout.strip()})",
          "largest rut depth 0.5000 mm" in r.stdout and "across it (z = 0.031 m) 0.5000 mm" in r.stdout)
    rows = [l.split() for l in open(csv) if not l.startswith("#")]
    for name, lo, hi in (("along", 0.025, 0.035), ("across", 0.015, 0.025)):
        inside = [float(r[4]) for r in rows if r[0] == name and lo + 0.002 < float(r[1]) < hi - 0.002]
        outside = [float(r[4]) for r in rows if r[0] == name and (float(r[1]) < lo - 0.002 or float(r[1]) > hi + 0.002)]
        check(f"{name}: 0.5 mm inside the patch ({len(inside)} points)",
              inside and all(abs(v - 0.0005) < 1e-12 for v in inside))
        check(f"{name}: no rut far from it ({len(outside)} points)", outside and all(abs(v) < 1e-12 for v in outside))
    check("the plot is written", os.path.getsize(os.path.join(d, "p.png")) > 10000)
check.finish()
