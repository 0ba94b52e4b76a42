"""Tests of tools/study_tables.py on synthetic study folders: runs with known curves
(a three-stage unconfined rut with a known flow number, steady confined runs with known
wall forces), so that every number of the tables is known in advance.  The first folder
has two structures per scene in the old table format (without the diagnostics and the
outline columns); the second five structures per 203.3 mm scene and three per 254 mm
scene with every column, the outline's bulges, the diagnostics and the dumps of one run
(the broken bonds' map)."""

import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

import asphalt_io
import flow_number as fn
from asphalt_io import RUT_COLUMNS as HEAD
from checks import Checks

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = os.path.join(HERE, "..", "..", "tools")

check = Checks("study_tables")


# the columns of the tables before aa_touching ... bulge_mean_right (older runs)
OLD_HEAD = HEAD[: HEAD.index("disks") + 1]


def write_run(folder, name, t, cols, wall_s, done=True, head=HEAD):
    n = len(t)
    data = {k: np.zeros(n) for k in HEAD}
    data["step"] = np.arange(n) * 100
    data["t"] = t
    data["passes"] = t / 0.0837
    data["cycles"] = data["passes"] / 2
    data["intact"] = 3000 - cols.get("broken", np.zeros(n))
    data["disks"] = np.full(n, 1486)
    data.update(cols)
    with open(os.path.join(folder, name + ".rut.dat"), "w") as f:
        f.write("# " + " ".join(head) + "\n")
        for i in range(n):
            f.write(" ".join(repr(float(data[k][i])) for k in head) + "\n")
    with open(os.path.join(folder, name + ".log"), "w") as f:
        f.write("wheel-tracking run done: ...\n" if done else "running\n")
    with open(os.path.join(folder, name + ".wall"), "w") as f:
        f.write(f"{wall_s}\n")


work = tempfile.mkdtemp(prefix="asphalt-study-tables-")
t = np.linspace(0.0, 600.0, 601)
# confined: rut 5 mm * t/600 (+ 2 mm seed 2); walls: left x component < 0 (pushed outwards)
for width, wl, wr in (("203", 80.0, 100.0), ("254", 40.0, 60.0)):
    for seed in (1, 2):
        rut = (5.0 + (seed - 1) * 1.0) * 1e-3 * t / 600.0
        broken = np.round(100 * t / 600.0 * seed)
        write_run(work, f"confined_{width}_s{seed}_static", t,
                  {"rut_contact": rut, "wall_left": -wl * seed * t / 600, "wall_right": wr * seed * t / 600,
                   "broken": broken}, wall_s=1800 + seed, head=OLD_HEAD)
# unconfined: Francken curves with known inflections, stopped at 20 mm
A, B, C, D = 2.0e-3, 0.3, 1.0e-4, 0.02
want = {}
for width, scale in (("203", 1.0), ("254", 1.25)):
    for seed in (1, 2):
        s = scale * (1.0 + 0.2 * (seed - 1))
        tt = np.linspace(0.5, 600.0, 1200)
        y = fn.francken(tt / s, A, B, C, D)
        keep = np.nonzero(y < 0.02)[0]
        last = keep[-1] + 2
        tt, y = tt[:last], y[:last]
        want[(width, seed)] = tt[-1]
        lat = 0.5 * y
        write_run(work, f"unconfined_{width}_s{seed}_static", tt,
                  {"rut_contact": y, "lateral_left": lat + 0.003, "lateral_right": lat - 0.003,
                   "broken": np.round(1e4 * y)}, wall_s=900, head=OLD_HEAD)
# a bonds dump cut short: the run stays, without its map
for kind, item in (("atoms", "ATOMS id type radius x y z"), ("bonds", "ENTRIES c_vl[1] c_vl[2] c_vl[3] c_vl[4]")):
    with open(os.path.join(work, f"confined_203_s2_static.{kind}.dump"), "w") as f:
        f.write(f"ITEM: TIMESTEP\n0\nITEM: NUMBER OF {item.split()[0]}\n5\nITEM: BOX BOUNDS ff ff pp\n0 1\n0 1\n0 1\n"
                f"ITEM: {item}\n1 2 2 1\n")
r = subprocess.run([sys.executable, os.path.join(TOOLS, "study_tables.py"), work, "--mscale", "1e4"],
                   capture_output=True, text=True)
check(f"runs without error ({r.stderr[-300:]})", r.returncode == 0)
check(f"a dump cut short: said, the run kept without a map ({r.stderr.strip()[:200]})",
      "confined_203_s2_static: no map of the broken bonds" in r.stderr and "cut short" in r.stderr)
st = json.load(open(os.path.join(work, "study.json")))
runs = {x["name"]: x for x in st["runs"]}
check("8 runs", len(runs) == 8)
c1 = runs["confined_203_s1_static"]
check(f"confined rut at the end 5 mm ({c1['rut_mm']:.4f})", abs(c1["rut_mm"] - 5.0) < 1e-9)
check(f"walls as outward reactions: 80 / 100 N/m ({c1['wall_left']}, {c1['wall_right']})",
      abs(c1["wall_left"] - 80.0) < 1e-9 and abs(c1["wall_right"] - 100.0) < 1e-9)
check(f"rut at 300 s interpolated: 2.5 mm ({c1.get('rut_mm_300')})", abs(c1.get("rut_mm_300", 0) - 2.5) < 1e-9)
check("wall time from PREFIX.wall", c1["wall_s"] == 1801)
# walls grow linearly: the mean over t >= 300 s of 90 t/600 is 90 * 0.75
check(f"mean wall force over the second half: 67.5 N/m ({c1['wall_mean_late']:.6g})",
      abs(c1["wall_mean_late"] - 67.5) < 1e-9)
ratio = st["width"]["confined_wall_mean"]["ratio"]
# mean wall force: 203: (90, 180) -> 135; 254: (50, 100) -> 75
check(f"wall-force ratio 254 / 203.3 = 75/135 ({ratio:.5f})", abs(ratio - 75.0 / 135.0) < 1e-9)
sp = st["scenes"]["confined_203_static"]["quantities"]["rut_mm_at_600"]
check(f"spread of the confined rut: 5 and 6 mm, range/mean 1/5.5 ({sp['range_rel']:.5f})",
      abs(sp["range_rel"] - 1.0 / 5.5) < 1e-9)
# two structures: n = 2, sd of (5, 6) = 1/sqrt(2), the interval with t(0.975, 1 dof) = 12.706
half = 12.706 * (1 / math.sqrt(2)) / math.sqrt(2)
check(f"2 seeds: n 2, mean 5.5, sd 0.7071, 95 % CI 5.5 +- {half:.3f} ({sp['n']}, {sp['mean']}, {sp['sd']}, {sp['ci95']})",
      sp["n"] == 2 and abs(sp["mean"] - 5.5) < 1e-9 and abs(sp["sd"] - 1 / math.sqrt(2)) < 1e-9
      and abs(sp["ci95"][0] - (5.5 - half)) < 1e-3 and abs(sp["ci95"][1] - (5.5 + half)) < 1e-3)
fn_true = fn.francken_inflection(A, B, C, D, 600.0)
for width, scale in (("203", 1.0), ("254", 1.25)):
    for seed in (1, 2):
        u = runs[f"unconfined_{width}_s{seed}_static"]
        s = scale * (1.0 + 0.2 * (seed - 1))
        check(f"{u['name']}: stopped at 20 mm, at {want[(width, seed)]:.4g} s ({u['t_end']:.4g})",
              u["stopped_at_rut"] and u["t_end"] == want[(width, seed)])
        got = u["fn_vertical"]["francken"]
        check(f"{u['name']}: Francken flow number {fn_true * s:.1f} s ({got})",
              got is not None and abs(got - fn_true * s) < 0.02 * fn_true * s)
        # the two gauges differ by a drift (+-3 mm) that the widening cancels: widening = rut
        gl = u["fn_lateral"]["francken"]
        check(f"{u['name']}: lateral flow number = the vertical one for a proportional curve ({gl})",
              gl is not None and abs(gl - got) < 0.02 * got)
        check(f"{u['name']}: widening (the sum of the gauges) = the rut ({u['spread_mm']:.4f} mm)",
              abs(u["spread_mm"] - u["rut_mm"]) < 1e-9)
        bf = u["broken_at_fn_francken"]
        check(f"{u['name']}: bonds broken at the flow number ({bf})",
              bf is not None and abs(bf - 1e4 * fn.francken(got / s, A, B, C, D)) <= 1.5)
w = st["width"]["unconfined_t_20mm"]
check(f"time to 20 mm: 254 / 203.3 = about 1.25 ({w['ratio']:.4f})", abs(w["ratio"] - 1.25) < 0.01)
for fig in ("fig08_rut_203", "fig15_bonds_unconfined", "fig16_22_damage", "fig21_bonds_confined",
            "fig23_lateral", "fig24_walls_203", "fig25_width_rut", "fig26_width_lateral", "fig27_width_walls"):
    p = os.path.join(work, "figures", fig + ".png")
    check(f"{fig}.png written", os.path.exists(p) and os.path.getsize(p) > 10000)
md = open(os.path.join(work, "runs.md")).read()
first = md.split("\n\n")[0]
check("runs.md: one row per run", first.count("\n| ") == 8 and "confined_254_s2_static" in first)
# old tables (no aa_touching ... bulge_mean_right): what needs the new columns is absent
u1 = runs["unconfined_203_s1_static"]
check("old tables: no diagnostics, no outline flow numbers",
      c1["aa_touching"] is None and c1["mean_dep"] is None and u1["fn_lateral_bulge"] is None
      and u1["fn_ratio_lateral_vertical"]["bulge"] is None and "bulge_left_mm" not in u1)
check("old tables: the gauges' ratio lateral / vertical is there (1 for a proportional curve)",
      abs(u1["fn_ratio_lateral_vertical"]["gauges"]["francken"] - 1.0) < 0.02)
check("old tables: no diagnostics figures and no diagnostics table",
      not [f for f in os.listdir(os.path.join(work, "figures")) if f.startswith(("diag_", "bonds_broken_"))]
      and "Diagnostics" not in md)
check("old tables: no outline rows in the scene statistics",
      "fn_lateral_bulge.rate" not in st["scenes"]["unconfined_203_static"]["quantities"])
# ---- five structures per 203.3 mm scene, three per 254 mm scene, every column of the
# tables: the scene statistics with their intervals, the width effects with Welch's, the
# standard results, the flow number in passes, the outline's lateral flow numbers, the
# diagnostics and the broken bonds' map
T975 = {2: 4.303, 4: 2.776}    # Student t, 0.975, by degrees of freedom (tables)
TP = 0.0837


def exact_inflection(A, B, C, D):
    """d''(N) = 0 of the Francken model by bisection in log form (as test_flow_number.py)."""
    g = lambda N: math.log(A * B * (1 - B)) + (B - 2) * math.log(N) - math.log(C * D * D) - D * N    # noqa: E731
    lo, hi = 1e-6, 1e9
    for _ in range(300):
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if g(mid) > 0 else (lo, mid)
    return math.sqrt(lo * hi)


def expected_ci(v, q):
    m, sd = float(np.mean(v)), float(np.std(v, ddof=1))
    return m, sd, (m - q * sd / math.sqrt(len(v)), m + q * sd / math.sqrt(len(v)))


def close(a, b, rel=1e-9):
    return a is not None and abs(a - b) <= rel * max(abs(b), 1e-12)


def welch_expected(a, b):
    from scipy.stats import t as student_t
    va, vb = np.var(a, ddof=1) / len(a), np.var(b, ddof=1) / len(b)
    dof = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
    d, h = np.mean(b) - np.mean(a), student_t.ppf(0.975, dof) * math.sqrt(va + vb)
    return d, (d - h, d + h)


big = tempfile.mkdtemp(prefix="asphalt-study-seeds-")
R = {"203": [5.0, 5.5, 6.0, 5.2, 5.8], "254": [5.1, 5.6, 5.9]}       # confined rut at 600 s (mm)
W = {"203": [90.0, 95.0, 85.0, 92.0, 88.0], "254": [50.0, 55.0, 48.0]}  # mean wall force (N/m)
for width in R:
    for k, (r600, wm) in enumerate(zip(R[width], W[width])):
        seed = k + 1
        tt = np.linspace(0.0, 599.7, 600) if (width, seed) == ("254", 3) else t    # one run stops short
        n = len(tt)
        write_run(big, f"confined_{width}_s{seed}_static", tt,
                  {"rut_contact": 1e-3 * r600 * tt / 600, "wall_left": np.full(n, -(wm - 5)),
                   "wall_right": np.full(n, wm + 5), "broken": np.round(50 * seed * tt / 600),
                   "aa_touching": 100 + seed * tt / 60, "touching": 400 + tt, "mean_dve": 0.005 * tt / 600,
                   "mean_dep": 0.1 * seed * tt / 600}, wall_s=1800)
# a sixth structure still running (its log not done): left out of the statistics, and said so
write_run(big, "confined_203_s6_static", t[:100], {"rut_contact": 1e-3 * 50.0 * t[:100] / 600,
          "wall_left": np.full(100, -500.0), "wall_right": np.full(100, 500.0)}, wall_s=100, done=False)
S = {"203": [1.0, 1.1, 1.2, 1.3, 1.4], "254": [1.25, 1.4, 1.55]}    # time scales of the Francken curves
want5 = {}
for width in S:
    for k, s in enumerate(S[width]):
        seed = k + 1
        kk = 0.8 + 0.05 * seed    # the outline's flow number / the vertical one
        tt = np.linspace(0.5, 800.0, 1600)
        y = fn.francken(tt / s, A, B, C, D)
        last = np.nonzero(y < 0.02)[0][-1] + 2
        tt, y = tt[:last], y[:last]
        bul = 0.6 * fn.francken(tt / (kk * s), A, B, C, D)
        lat_left = 0.5 * y + 0.003
        if (width, seed) == ("254", 2):
            lat_left[100] += 0.5    # a gauge artefact: 500 mm for one row
        write_run(big, f"unconfined_{width}_s{seed}_static", tt,
                  {"rut_contact": y, "lateral_left": lat_left, "lateral_right": 0.5 * y - 0.003,
                   "broken": np.round(1e4 * y), "bulge_left": 0.5 * bul + 0.002, "bulge_right": 0.5 * bul - 0.002,
                   "bulge_mean_left": 0.25 * bul, "bulge_mean_right": 0.25 * bul, "aa_touching": 80 - seed * tt / 100,
                   "touching": 300 + tt, "mean_dve": 0.01 * tt / 300, "mean_dep": 0.1 * tt / 300}, wall_s=900)
        # (the time to 20 mm: the crossing between the two rows around it)
        want5[(width, seed)] = (float(np.interp(0.02, y, tt)), s, kk, float(tt[-1]))


# the dumps of confined_203_s1_static: 6 bonds at the start; at step 30000 (300 s of
# loading: rut.dat's rows are 100 steps and 1 s apart) two intact, one a broken bond in
# contact, one gone, two with disk 6 (lost) gone
def dump_frame(step, time, item, cols, rows):
    return (f"ITEM: TIME\n{time!r}\nITEM: TIMESTEP\n{step}\nITEM: NUMBER OF {item}\n{len(rows)}\n"
            f"ITEM: BOX BOUNDS ff ff pp\n0 0.1\n0 0.05\n-0.5 0.5\nITEM: {item} {cols}\n"
            + "".join(" ".join(repr(float(v)) for v in r) + "\n" for r in rows))


disks = [(i, 1 + i % 2, 0.004, 0.01 * i, 0.02, 0.0) for i in range(1, 7)]
b0 = [(1, 2, 2, 1), (2, 3, 3, 1), (3, 4, 3, 1), (4, 5, 2, 1), (5, 6, 3, 1), (1, 6, 2, 1), (1, 3, 1, 0)]
b1 = [(1, 2, 2, 1), (3, 2, 3, 1), (3, 4, 3, 0), (1, 3, 1, 0)]
prefix = os.path.join(big, "confined_203_s1_static")
with open(prefix + ".atoms.dump", "w") as f:
    for step, tm, rows in ((0, 0.35, disks), (10000, 100.35, disks), (30000, 300.35, disks[:5])):
        f.write(dump_frame(step, tm, "ATOMS", "id type radius x y z", rows))
with open(prefix + ".bonds.dump", "w") as f:
    for step, tm, rows in ((0, 0.35, b0), (10000, 100.35, b0), (30000, 300.35, b1)):
        f.write(dump_frame(step, tm, "ENTRIES", "c_vl[1] c_vl[2] c_vl[3] c_vl[4] c_vl[5] c_vl[6] c_vl[7] c_vl[8]",
                           [r + (1.0, 0.5, 0.0, 0.0) for r in rows]))
check("frame_time: the loading time from PREFIX.rut.dat at the frame's step",
      asphalt_io.frame_time(30000, 300.35, prefix + ".rut.dat") == (300.0, "s of loading"))
check("frame_time: without the table, the dump's simulated time; without either, None",
      asphalt_io.frame_time(30000, 300.35, None) == (300.35, "s simulated") and asphalt_io.frame_time(30000) is None)

r = subprocess.run([sys.executable, os.path.join(TOOLS, "study_tables.py"), big], capture_output=True, text=True)
check(f"5 + 3 seeds: runs without error ({r.stderr[-300:]})", r.returncode == 0)
st = json.load(open(os.path.join(big, "study.json")))
runs = {x["name"]: x for x in st["runs"]}
sc = st["scenes"]
check(f"17 runs (one unfinished), 4 scenes ({len(runs)}, {sorted(sc)})", len(runs) == 17 and len(sc) == 4)
# confined 203.3 mm, 5 seeds: rut at 600 s, t(0.975, 4) = 2.776
check("an unfinished run is left out of the scene statistics and named in the notes",
      sc["confined_203_static"]["left_out_unfinished"] == [6] and
      sc["confined_203_static"]["quantities"]["wall_mean"]["n"] == 5 and
      "unfinished, left out: seed 6" in sc["confined_203_static"]["quantities"]["wall_mean"]["note"])
q = sc["confined_203_static"]["quantities"]["rut_mm_at_600"]
m, sd, ci = expected_ci(R["203"], T975[4])
check(f"5 seeds: n 5, mean {m}, sd {sd:.5f} ({q['n']}, {q['mean']}, {q['sd']})",
      q["n"] == 5 and close(q["mean"], m) and close(q["sd"], sd))
check(f"5 seeds: t quantile 2.776 for 4 dof ({q['t975']})", abs(q["t975"] - 2.776) < 5e-4)
check(f"5 seeds: 95 % CI [{ci[0]:.4f}, {ci[1]:.4f}] ({q['ci95']})",
      abs(q["ci95"][0] - ci[0]) < 1e-3 and abs(q["ci95"][1] - ci[1]) < 1e-3)
# 254 mm, 3 seeds, one 599.7 s long: its rut at 600 s is its rut at the end, and the note says so
q = sc["confined_254_static"]["quantities"]["rut_mm_at_600"]
v254 = [5.1, 5.6, 5.9 * 599.7 / 600]
m, sd, ci = expected_ci(v254, T975[2])
check(f"3 seeds: mean {m:.5f}, 95 % CI with t 4.303 [{ci[0]:.4f}, {ci[1]:.4f}] ({q['mean']}, {q['ci95']})",
      q["n"] == 3 and close(q["mean"], m) and abs(q["ci95"][0] - ci[0]) < 1e-3 and abs(q["ci95"][1] - ci[1]) < 1e-3)
check(f"the shorter run is said ({q['note']!r})", "1 of 3 runs shorter than 600 s" in q["note"] and "599.7" in q["note"])
# the width effects: the rut inside the spread, the wall forces outside
w = st["width"]["confined_rut_mm_at_600"]
d, ci = welch_expected(R["203"], v254)
check(f"width, rut at 600 s: difference {d:+.4f}, Welch [{ci[0]:.3f}, {ci[1]:.3f}], inside the spread "
      f"({w['diff']:+.4f}, {w['ci95']}, {w['inside_spread']})",
      close(w["diff"], d, 1e-9) and abs(w["ci95"][0] - ci[0]) < 1e-6 and abs(w["ci95"][1] - ci[1]) < 1e-6
      and w["inside_spread"] is True)
w = st["width"]["confined_wall_mean_late"]
d, ci = welch_expected(W["203"], W["254"])
check(f"width, wall force: difference {d:+.3f}, Welch [{ci[0]:.2f}, {ci[1]:.2f}], outside the spread "
      f"({w['diff']:+.3f}, {w['ci95']}, {w['inside_spread']})",
      close(w["diff"], d) and abs(w["ci95"][0] - ci[0]) < 1e-6 and abs(w["ci95"][1] - ci[1]) < 1e-6
      and w["inside_spread"] is False)
cmp_md = open(os.path.join(big, "comparison.md")).read()
check("comparison.md: inside and outside the spread",
      "| confined | rut depth at 600 s (mm) |" in cmp_md and "inside the spread" in cmp_md
      and "outside the spread (203.3: unfinished, left out: seed 6) |" in cmp_md)
# EN 12697-22: a rut linear in time is linear in the cycles (passes / 2): WTS is its slope
for width in R:
    for k, r600 in enumerate(R[width]):
        c = runs[f"confined_{width}_s{k + 1}_static"]
        wts = 1e3 * (r600 / 600.0) * 2 * TP            # mm per 1000 cycles
        prd = 100 * c["rut_mm"] / 50.0
        check(f"{c['name']}: WTS {wts:.5f} mm per 1000 cycles, PRD {prd:.4f} % "
              f"({c['wts_mm_per_1000_cycles']:.5f}, {c['prd_percent']:.4f})",
              close(c["wts_mm_per_1000_cycles"], wts, 1e-6) and close(c["prd_percent"], prd, 1e-9))
q = sc["confined_203_static"]["quantities"]["wts_mm_per_1000_cycles"]
check("WTS scene mean", q["n"] == 5 and close(q["mean"], np.mean([1e3 * r / 600 * 2 * TP for r in R["203"]]), 1e-6))
check("PRD in the scene statistics", sc["confined_254_static"]["quantities"]["prd_percent"]["n"] == 3)
# unconfined: the flow number in passes, the outline's, their ratios
fn_t = exact_inflection(A, B, C, D)
for (width, seed), (_, s, kk, t20) in sorted(want5.items()):
    u = runs[f"unconfined_{width}_s{seed}_static"]
    # y = A (t/s)^B + C (exp(D t/s) - 1) with t = TP x passes: a Francken curve in passes
    want_p = exact_inflection(A * (TP / s) ** B, B, C, D * TP / s)
    got = u["fn_vertical_passes"]["francken"]
    check(f"{u['name']}: Francken in passes {want_p:.1f} ({got})", got is not None and abs(got - want_p) < 0.02 * want_p)
    got = u["fn_vertical_passes"]["rate"]
    check(f"{u['name']}: minimum rate in passes near it ({got})", got is not None and abs(got - want_p) < 0.05 * want_p)
    for key in ("fn_lateral_bulge", "fn_lateral_bulge_mean"):
        got = u[key]["francken"]
        want_l = kk * s * fn_t
        check(f"{u['name']}: {key} {want_l:.1f} s ({got})", got is not None and abs(got - want_l) < 0.02 * want_l)
    rq = u["fn_ratio_lateral_vertical"]
    check(f"{u['name']}: lateral (bulges) / vertical {kk:.2f} ({rq['bulge']['francken']})",
          abs(rq["bulge"]["francken"] - kk) < 0.03 * kk and abs(rq["bulge_mean"]["francken"] - kk) < 0.03 * kk)
    want_w = 1e3 * 0.6 * fn.francken(t20 / (kk * s), A, B, C, D)
    check(f"{u['name']}: the bulges' widening at the end (drift cancels): {want_w:.4f} mm ({u['bulge_widening_mm']})",
          close(u["bulge_widening_mm"], want_w, 1e-6))
q = sc["unconfined_203_static"]["quantities"]["fn_ratio_lateral_vertical.bulge.francken"]
kks = [0.8 + 0.05 * s for s in range(1, 6)]
check(f"scene mean of lateral / vertical: {np.mean(kks):.3f} ({q['mean']:.4f}), its CI contains it ({q['ci95']})",
      q["n"] == 5 and abs(q["mean"] - np.mean(kks)) < 0.02 and q["ci95"][0] < np.mean(kks) < q["ci95"][1])
q = sc["unconfined_203_static"]["quantities"]["t_20mm"]
t20s = [want5[("203", s)][0] for s in range(1, 6)]
m, sd, ci = expected_ci(t20s, T975[4])
check(f"time to 20 mm over 5 seeds: mean {m:.4g}, CI [{ci[0]:.1f}, {ci[1]:.1f}] ({q['mean']:.4g}, {q['ci95']})",
      close(q["mean"], m) and abs(q["ci95"][0] - ci[0]) < 1e-3 * m and abs(q["ci95"][1] - ci[1]) < 1e-3 * m)
w = st["width"]["unconfined_t_20mm"]
d, ci = welch_expected(t20s, [want5[("254", s)][0] for s in range(1, 4)])
check(f"width, time to 20 mm: Welch [{ci[0]:.1f}, {ci[1]:.1f}] ({w['ci95']})",
      abs(w["ci95"][0] - ci[0]) < 1e-6 * abs(d) and abs(w["ci95"][1] - ci[1]) < 1e-6 * abs(d))
# the diagnostics at the end, the broken bonds' map
c1 = runs["confined_203_s1_static"]
check(f"aggregate-aggregate pairs in touch at the end: 110 ({c1['aa_touching']})", c1["aa_touching"] == 110)
check(f"mean D_ep at the end 0.1 ({c1['mean_dep']})", close(c1["mean_dep"], 0.1))
bm = c1.get("broken_map") or {}
check(f"map: 4 of the 6 first-frame bonds broken, two of category 2 and two of 3, 2 drawn (disk 6 lost) ({bm})",
      bm.get("bonds_first") == 6 and bm.get("broken") == 4 and bm.get("drawn") == 2
      and bm.get("broken_by_category") == {"2": 2, "3": 2})
check(f"map: 0 to 300 s of loading ({bm.get('t_first')}, {bm.get('t_last')}, {bm.get('time_unit')})",
      bm.get("t_first") == 0.0 and bm.get("t_last") == 300.0 and bm.get("time_unit") == "s of loading")
figs = os.path.join(big, "figures")
for fig in ["diag_touching_confined_203", "diag_damage_confined_203", "diag_touching_unconfined_254",
            "diag_damage_unconfined_254", "bonds_broken_confined_203_s1_static", "fig16_22_damage", "fig23_lateral",
            "fig26_width_lateral"]:
    p = os.path.join(figs, fig + ".png")
    check(f"{fig}.png written", os.path.exists(p) and os.path.getsize(p) > 10000)
md = open(os.path.join(big, "runs.md")).read()
check("runs.md: the flow number in passes, WTS / PRD, the lateral and the diagnostics tables",
      "vertical flow number in passes" in md and "WTS (mm / 1000 cycles) / PRD (%)" in md
      and "largest bulges (sum)" in md and "Diagnostics at the end" in md and "4 of 6 (0 to 300 s of loading)" in md)
# fig26's y range: a gauge artefact (500 mm for 5 s) does not set it; a widening that
# ends steeply (the tertiary stage) keeps its end
import study_tables    # noqa: E402
tr = np.linspace(0, 100, 201)
rut = 0.2 * tr
wid = 0.1 * tr
wid[50:60] = 500.0
lim, cut = study_tables.robust_limits([rut], [(tr, wid)])
check(f"robust y limits: the rut's range, not the 500 mm artefact ({lim}, {cut} cut)",
      lim[0] < 0 and 20 < lim[1] < 22 and cut == 10)
wid = 0.1 * tr
wid[-4:] = [25.0, 27.0, 29.0, 31.0]
lim, cut = study_tables.robust_limits([rut], [(tr, wid)])
check(f"robust y limits: a steep end is kept ({lim}, {cut} cut)", lim[1] > 31 and cut == 0)

# a cyclic run with known passes: within pass k (1-based) the rut rises from 0.1 k to
# 0.1 k + 1 mm and is held between passes; the static twin ruts 1 mm per second of loading
cw = tempfile.mkdtemp(prefix="asphalt-study-cyclic-")
T, TP, NP = 60 / 53, 0.0837, 6
tt = np.arange(0.0, NP * T + 1e-9, 0.004)
k = np.floor(tt / T)
tm = tt - k * T
on = tm < TP
passes = k + np.minimum(tm, TP) / TP
rut = 1e-3 * (0.1 * (k + 1) + np.where(on, np.sin(np.pi * tm / TP) ** 2, 0.0))
write_run(cw, "unconfined_203_s1_cyclic", tt, {"passes": passes, "rut_contact": rut,
                                                "wheel_contacts": np.where(on, 3.0, 0.0)}, wall_s=60)
ts = np.linspace(0.0, (NP + 1) * TP, 400)
write_run(cw, "unconfined_203_s1_static", ts, {"rut_contact": 1e-3 * ts}, wall_s=5)
r = subprocess.run([sys.executable, os.path.join(TOOLS, "study_tables.py"), cw], capture_output=True, text=True)
check(f"cyclic: runs ({r.stderr[-200:]})", r.returncode == 0)
cy = {x["name"]: x for x in json.load(open(os.path.join(cw, "study.json")))["runs"]}["unconfined_203_s1_cyclic"]["cyclic"]
check(f"cyclic: {NP - 1} complete passes (the last has no rest row after it... {cy['passes']})",
      cy["passes"] == list(range(1, NP + 1)) or cy["passes"] == list(range(1, NP)))
n = cy["passes"][-1]
check(f"cyclic: peak of pass {n} = 0.1 n + 1 mm ({cy['peak_mm'][-1]:.4f})", abs(cy["peak_mm"][-1] - (0.1 * n + 1)) < 6e-3)    # sampled every 4 ms
check(f"cyclic: unloaded at its start = 0.1 n mm ({cy['unloaded_mm'][-1]:.4f})", abs(cy["unloaded_mm"][-1] - 0.1 * n) < 2e-3)
check(f"cyclic: static at the same time n x pass ({cy['static_mm'][-1]})", abs(cy["static_mm"][-1] - n * TP) < 1e-6)
check(f"cyclic: static after the same impulse, half that ({cy['static_same_impulse_mm'][-1]:.5f})",
      abs(cy["static_same_impulse_mm"][-1] - 0.5 * n * TP) < 1e-6)
check(f"cyclic: growth per pass 0.1 mm ({cy['peak_growth_per_pass_mm']:.4f})", abs(cy["peak_growth_per_pass_mm"] - 0.1) < 2e-3)
one = [x for x in open(os.path.join(cw, "comparison.md")).read().splitlines()
       if x.startswith("| unconfined 203.3 mm | EN 12697-22 WTS")]
cells = [c.strip() for c in one[0].strip("|").split("|")] if len(one) == 1 else []
check(f"one structure: n = 1, no sd and no interval ('–') ({one})", cells[2:3] + cells[4:6] == ["1", "–", "–"])
r = subprocess.run([sys.executable, os.path.join(TOOLS, "study_tables.py"), tempfile.mkdtemp()],
                   capture_output=True, text=True)
check(f"an empty folder is an error that says so ({r.stderr.strip()[:80]})",
      r.returncode != 0 and "no runs" in r.stderr)
# the study's rule for unconfined runs (reproduce_study.sh --until): on past 600 s to
# 20 mm, and past 20 mm to 600 s.  The end quantities are read at 600 s, the time to
# 20 mm at the crossing, the flow numbers on the record up to 20 mm.
ext = tempfile.mkdtemp(prefix="asphalt-study-until-")
for seed, s in ((1, 3.3), (2, 1.5)):     # seed 1: 20 mm at about 755 s; seed 2: at about 345 s
    tt = np.linspace(0.5, 1000.0, 2000)
    y = fn.francken(tt / s, A, B, C, D)
    y = np.where(y > 0.03, 0.03, y)     # (past 20 mm the curve is held: it must not be read)
    last = (np.nonzero(y < 0.02)[0][-1] + 2) if seed == 1 else np.nonzero(tt <= 600.0)[0][-1] + 1
    tt, y = tt[:last], y[:last]
    write_run(ext, f"unconfined_203_s{seed}_static", tt,
              {"rut_contact": y, "lateral_left": 0.5 * y, "lateral_right": 0.5 * y, "broken": np.round(1e4 * y)},
              wall_s=100)
r = subprocess.run([sys.executable, os.path.join(TOOLS, "study_tables.py"), ext], capture_output=True, text=True)
check(f"past 600 s and past 20 mm: runs without error ({r.stderr[-300:]})", r.returncode == 0)
er = {x["name"]: x for x in json.load(open(os.path.join(ext, "study.json")))["runs"]}
for seed, s in ((1, 3.3), (2, 1.5)):
    u = er[f"unconfined_203_s{seed}_static"]
    tt = np.linspace(0.5, 1000.0, 2000)
    y = fn.francken(tt / s, A, B, C, D)
    t20 = float(np.interp(0.02, np.minimum(y, 0.03), tt))
    r600 = 1e3 * min(float(np.interp(600.0, tt, y)), 30e-3)
    check(f"s{seed}: the end is 600 s ({u['t_end']:.4g}; run to {u['t_run']:.4g})",
          abs(u["t_end"] - 600.0) < 0.5 and (u["t_run"] > 700 if seed == 1 else u["t_run"] < 600.5))
    check(f"s{seed}: the rut depth at 600 s {r600:.4f} mm ({u['rut_mm_at_600']:.4f})",
          abs(u["rut_mm_at_600"] - r600) < 2e-3 * r600 and abs(u["rut_mm"] - u["rut_mm_at_600"]) < 0.05 * r600)
    if seed == 1:    # (its record passes 600 s: the row past it is kept, 600 s is interpolated)
        check(f"s1: the rut at 600 s read between the rows around it ({u.get('rut_mm_600')}, t_end {u['t_end']})",
              u.get("rut_mm_600") is not None and abs(u["rut_mm_600"] - r600) < 1e-6 * r600 and u["t_end"] >= 600.0
              and not u["stopped_at_rut"])
    check(f"s{seed}: the time to 20 mm at the crossing, {t20:.2f} s ({u['t_20mm']})",
          u["t_20mm"] is not None and abs(u["t_20mm"] - t20) < 1e-6 * t20)
    got = u["fn_vertical"]["francken"]
    check(f"s{seed}: the flow number from the record up to 20 mm, {fn_true * s:.1f} s ({got})",
          got is not None and abs(got - fn_true * s) < 0.02 * fn_true * s)
    check(f"s{seed}: bonds broken read at 600 s ({u['broken']})",
          abs(u["broken"] - round(1e4 * r600 / 1e3)) <= 1)
check.finish()
