"""tools/load_anchor.py on a synthetic sweep whose three times follow known power laws of
the load, so that the load meeting each of the seed's times is known exactly: the
divergence from the confined twin, the flow number (minimum rut rate) and the time at
which 5 % of the bonds have broken; an unfinished run is left out, bad input refused."""

import json
import os
import subprocess
import sys
import tempfile

import numpy as np

from checks import Checks

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(os.path.dirname(os.path.dirname(HERE)), "tools", "load_anchor.py")
check = Checks("load_anchor")
work = tempfile.mkdtemp(prefix="asphalt-anchor-")
MADE = 3000
# the truths: t_div = 50 s at 600 N/m, t_flow = 200 s at 550 N/m, t_crack = 480 s at 520 N/m
t_div = lambda L: 50.0 * (L / 600.0) ** -1.5
t_flow = lambda L: 200.0 * (L / 550.0) ** -2.0
t_crack = lambda L: 480.0 * (L / 520.0) ** -3.0


def write(name, t, rut, broken, done=True):
    cols = np.column_stack([t, rut * 1e-3, MADE - broken, broken])
    np.savetxt(os.path.join(work, name + ".rut.dat"), cols, header="t rut_contact intact broken", comments="# ")
    with open(os.path.join(work, name + ".log"), "w") as f:
        f.write("wheel-tracking run done: ...\n" if done else "Step ...\n")


for L in (400.0, 500.0, 600.0, 700.0, 800.0):
    t = np.arange(0.0, 600.5, 0.5)
    # rut rate 0.01 + 3k (t - t_f)^2: its minimum at the flow number
    unc = 1.0 + 0.01 * t + 2e-8 * (t - t_flow(L)) ** 3
    broken = np.floor(0.05 * MADE * t / t_crack(L))
    write(f"unconfined_203_s1_L{L:g}", t, unc, broken, done=L != 800.0)
    tc = t[t <= 100.0]
    write(f"confined_203_s1_L{L:g}", tc, unc[: len(tc)] / (1.0 + 0.1 * tc / t_div(L)), broken[: len(tc)])

out = os.path.join(work, "anchor.json")
r = subprocess.run([sys.executable, TOOL, work, "--json", out, "--png", os.path.join(work, "anchor.png")],
                   capture_output=True, text=True)
print(r.stdout + r.stderr)
check("the tool runs", r.returncode == 0)
res = json.load(open(out))
check("the unfinished run (800 N/m) is left out and said so",
      [row["load"] for row in res["rows"]] == [400, 500, 600, 700] and "left out" in r.stdout and "800" in r.stdout)
for key, want in (("t_div", 600.0), ("t_flow", 550.0), ("t_crack", 520.0)):
    got = res["anchored"][key]
    check(f"{key}: the load meeting the seed's time, {got} N/m, within 2 % of {want:g}",
          got is not None and abs(got / want - 1) < 0.02)
check(f"the median of the three, {res['median']:.1f} N/m, is t_flow's", abs(res["median"] / 550.0 - 1) < 0.02)
row = {r_["load"]: r_ for r_ in res["rows"]}
check(f"a proxy not reached in the run is None (t_crack at 400 N/m would be {t_crack(400):.0f} s > 600 s)",
      row[400]["t_crack"] is None)
check("the figure is written", os.path.getsize(os.path.join(work, "anchor.png")) > 0)

# a second sweep as the real one: the divergence never reached within the confined runs (a
# bound above the highest load), an unconfined run stopped (at 20 mm) before its confined
# twin ends, a file that names no load
work2 = tempfile.mkdtemp(prefix="asphalt-anchor2-")
work_saved, work = work, work2
for L in (400.0, 500.0, 600.0, 700.0):
    t = np.arange(0.0, 600.5, 0.5)
    unc = 1.0 + 0.01 * t + 2e-8 * (t - t_flow(L)) ** 3
    broken = np.floor(0.05 * MADE * t / t_crack(L))
    end = {600.0: 320.0, 700.0: 80.0}.get(L, 600.0)       # stopped (at 20 mm, say) at 320 s and 80 s
    write(f"unconfined_203_s1_L{L:g}", t[t <= end], unc[t <= end], broken[t <= end])
    tc = t[t <= 100.0]
    write(f"confined_203_s1_L{L:g}", tc, unc[: len(tc)] / 1.05, broken[: len(tc)])   # always within 10 %
write("unconfined_203_s1_L1e3", t, unc, broken)
work = work_saved
r = subprocess.run([sys.executable, TOOL, work2, "--json", os.path.join(work2, "a.json")], capture_output=True,
                   text=True)
print(r.stdout + r.stderr)
res2 = json.load(open(os.path.join(work2, "a.json")))
row2 = {r_["load"]: r_ for r_ in res2["rows"]}
check("a file that names no load is left out and said so", "L1e3.rut.dat: not a load" in r.stdout)
check(f"the divergence is compared only while both runs go on: > 80 s at 700 N/m ({row2[700]['t_div_above']})",
      row2[700]["t_div"] is None and abs(row2[700]["t_div_above"] - 80.0) < 1.0)
check("t_div never reached: the load is a bound above the highest swept load",
      res2["anchored_kind"]["t_div"] == "above" and res2["anchored"]["t_div"] == 700.0)
check(f"the median of three with that bound is the middle exact one ({res2['median']:.1f}, {res2['median_kind']})",
      res2["median_kind"] == "exact" and abs(res2["median"] / 550.0 - 1) < 0.02)
r = subprocess.run([sys.executable, TOOL, work2, "--crack", "0"], capture_output=True, text=True)
check(f"--crack 0 refused ({r.stderr.strip()})", r.returncode == 1 and "must be in (0, 1)" in r.stderr)

r = subprocess.run([sys.executable, TOOL, os.path.join(work, "nothing-here")], capture_output=True, text=True)
check(f"an empty folder is refused with a message ({r.stderr.strip()})",
      r.returncode == 1 and "fewer than two" in r.stderr and "Traceback" not in r.stderr)
sys.exit(check.finish())
