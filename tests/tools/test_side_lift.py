"""tools/side_lift.py on a synthetic dump: a sample whose right side is lifted by 3 mm."""

import os
import subprocess
import sys
import tempfile

from checks import Checks

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "..", "..", "tools", "side_lift.py")
check = Checks("side_lift")

with tempfile.TemporaryDirectory() as d:
    path = os.path.join(d, "s.dump")
    rows = []
    for k in range(21):                      # a row of disks of radius 1 mm on the plate at y = 0
        x = 0.001 + 0.01 * k
        y = 0.001 + (0.003 if x > 0.18 else 0.0)   # the right end lifted by 3 mm
        rows.append((k + 1, x, y, 0.001))
    rows.append((22, 0.1, 0.0105, 0.0015))    # a disk higher up does not count
    with open(path, "w") as f:
        f.write(f"ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n{len(rows)}\nITEM: BOX BOUNDS ff ff pp\n"
                "-0.1 0.3\n-0.1 0.1\n-0.001 0.001\nITEM: ATOMS id x y radius\n")
        for r in rows:
            f.write(" ".join(str(v) for v in r) + "\n")
    r = subprocess.run([sys.executable, TOOL, path, "--plate-y", "0", "--xlo", "0", "--xhi", "0.2033"],
                       capture_output=True, text=True)
    check(f"exit 0 ({r.stderr.strip()[-200:]})", r.returncode == 0)
    check(f"left on the plate, right lifted by 3 mm ({r.stdout.strip()})",
          "lift left 0.000 mm, right 3.000 mm" in r.stdout)
    r = subprocess.run([sys.executable, TOOL, path, "--plate-y", "0", "--xlo", "0.5", "--xhi", "0.6"],
                       capture_output=True, text=True)
    check("no disk near a side: a clear error", r.returncode != 0 and "no disk within" in r.stderr + r.stdout)
check.finish()
