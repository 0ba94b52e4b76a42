"""tools/compare_runs.py on synthetic rut.dat tables with known answers."""

import json
import os
import subprocess
import sys
import tempfile

import numpy as np

from checks import Checks

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "..", "..", "tools", "compare_runs.py")
check = Checks("compare_runs")


def write(path, t, rut, broken):
    with open(path, "w") as f:
        f.write("# step t rut_contact lateral_left lateral_right broken\n")
        for k, (x, y) in enumerate(zip(t, rut)):
            f.write(f"{k} {x:.10g} {y:.10g} {0.1 * y:.10g} {0.1 * y:.10g} {broken}\n")


with tempfile.TemporaryDirectory() as d:
    t = np.linspace(0.0, 300.0, 3001)
    # a decelerating rut curve (no tertiary stage) reaching 20 mm at 200 s, and one 10 %
    # deeper, which stops at 200 s
    a, b = os.path.join(d, "a.rut.dat"), os.path.join(d, "b.rut.dat")
    write(a, t, 0.02 * np.sqrt(t / 200.0), 3)
    write(b, t[:2001], 1.1 * 0.02 * np.sqrt(t[:2001] / 200.0), 5)
    out, png = os.path.join(d, "c.json"), os.path.join(d, "c.png")
    r = subprocess.run([sys.executable, TOOL, a, b, "--labels", "ref,deeper", "--times", "10,100,250",
                        "--json", out, "--plot", png], capture_output=True, text=True)
    check(f"exit 0 ({r.stderr.strip()[-300:]})", r.returncode == 0)
    res = json.load(open(out))["runs"]
    check("--plot writes a PNG", open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n")
    check("time to 20 mm: 200 s", abs(res["ref"]["time_to_rut"] - 200.0) < 1e-6)
    # between rows the tool interpolates linearly (0.1 s rows): within 1e-3 s of 200/1.21
    check("time to 20 mm of the deeper one: 200/1.21 s", abs(res["deeper"]["time_to_rut"] - 200.0 / 1.21) < 1e-3)
    check("rut at 100 s (the table has 10 digits)", abs(res["ref"]["rut_at"]["100"] - 0.02 * np.sqrt(0.5)) < 1e-11)
    check("a time beyond a run's record: none", res["deeper"]["rut_at"]["250"] is None)
    check("the table shows the relative difference", "(+10.0 %)" in r.stdout)
    check("bonds broken at the end", res["ref"]["broken_end"] == 3 and res["deeper"]["broken_end"] == 5)
    check("a decelerating curve has no flow number within its record",
          res["ref"]["flow_rate"] is None and res["ref"]["flow_francken"] is None)
    out2 = os.path.join(d, "u.json")
    r = subprocess.run([sys.executable, TOOL, a, b, "--until", "100", "--json", out2], capture_output=True, text=True)
    res2 = list(json.load(open(out2))["runs"].values())
    check("--until cuts every record there", abs(res2[0]["t_end"] - 100.0) < 1e-9 and abs(res2[1]["t_end"] - 100.0) < 1e-9
          and abs(res2[0]["rut_end"] - 0.02 * np.sqrt(0.5)) < 1e-11)
    out3 = os.path.join(d, "k.json")
    r = subprocess.run([sys.executable, TOOL, a, b, "--labels", "ref,deeper", "--times", "10,100", "--columns",
                        "lateral_left,broken", "--json", out3], capture_output=True, text=True)
    res3 = json.load(open(out3))["runs"]
    check("--columns: a column at the times (linear between rows)",
          abs(res3["ref"]["columns_at"]["lateral_left"]["100"] - 0.1 * 0.02 * np.sqrt(0.5)) < 1e-11
          and res3["deeper"]["columns_at"]["broken"]["10"] == 5.0)
    check("--columns: the second table with the relative difference", "| deeper | broken | 5 (+66.7 %)" in r.stdout)
    r = subprocess.run([sys.executable, TOOL, a, "--columns", "nope"], capture_output=True, text=True)
    check("--columns: an unknown column is a clear error", r.returncode != 0 and "nope" in r.stderr + r.stdout)
    r = subprocess.run([sys.executable, TOOL, a, b, "--labels", "one"], capture_output=True, text=True)
    check("labels must match the runs: a clear error", r.returncode != 0 and "--labels has 1 names for 2 runs"
          in r.stderr + r.stdout)
check.finish()
