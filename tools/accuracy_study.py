#!/usr/bin/env python3
"""Error against run time of a wheel-tracking scene (issue 7, first version): runs a
deck of examples/ at a ladder of numerical settings -- density (mass) scaling factor and
time step -- and reports, for each, the wall time and the error against the most
accurate run (the first of the ladder): rut depth over time (largest and RMS, relative
to the final rut depth of the reference), intact bonds at the end, wall forces.
Writes a markdown table and a log-log PNG of error against run time.
  accuracy_study.py --sample FILE [--scene confined] [--time 0.2]
                    [--ladder 1:1e-6,100:1e-5,1e4:1e-4] [--out study]"""

import argparse
import os
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load(path):
    with open(path) as f:
        head = next(l for l in f if l.startswith("#")).lstrip("# ").split()
    d = np.loadtxt(path, comments="#", ndmin=2)
    return {k: d[:, i] for i, k in enumerate(head)}


def run(lmp, scene, sample, t_load, mscale, dt, prefix, rows=200):
    every = max(1, int(round(t_load / dt / rows)))
    cmd = [*lmp.split(), "-in", f"in.{scene}", "-var", "sample", os.path.abspath(sample),
           "-var", "time", str(t_load), "-var", "mscale", str(mscale), "-var", "dt", str(dt),
           "-var", "every", str(every), "-var", "prefix", os.path.abspath(prefix),
           "-log", os.path.abspath(prefix) + ".log", "-screen", "none", "-nocite"]
    t0 = time.time()
    subprocess.run(cmd, cwd=os.path.join(ROOT, "examples", scene), check=True)
    return time.time() - t0, load(prefix + ".rut.dat")


def errors(ref, d):
    t = ref["t"]
    rut = np.interp(t, d["t"], d["rut_contact"])
    scale = abs(ref["rut_contact"][-1]) or 1.0
    e = (rut - ref["rut_contact"]) / scale
    wall = max(abs(ref["wall_right"][-1]), 1e-30)
    return {"rut_max": float(np.max(np.abs(e))), "rut_rms": float(np.sqrt(np.mean(e * e))),
            "rut_end": float(e[-1]),
            "intact": int(d["intact"][-1] - ref["intact"][-1]),
            "wall": float((d["wall_right"][-1] - ref["wall_right"][-1]) / wall)}


def main(argv=None):
    p = argparse.ArgumentParser()
    p.add_argument("--sample", required=True)
    p.add_argument("--scene", default="confined")
    p.add_argument("--time", type=float, default=0.2, help="loading time of each run (s)")
    p.add_argument("--ladder", default="1:1e-6,100:1e-5,1e4:1e-4",
                   help="mscale:dt pairs, the first is the reference")
    p.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"))
    p.add_argument("--out", default="study")
    a = p.parse_args(argv)
    ladder = [(float(x.split(":")[0]), float(x.split(":")[1])) for x in a.ladder.split(",")]
    results = []
    for k, (ms, dt) in enumerate(ladder):
        wall, d = run(a.lmp, a.scene, a.sample, a.time, ms, dt, f"{a.out}_{k}")
        results.append((ms, dt, wall, d))
        print(f"run {k}: mscale {ms:g}, dt {dt:g} s: {wall:.1f} s", file=sys.stderr)
    ref = results[0][3]
    lines = [f"| density scaling | dt (s) | wall time (s) | speed-up | rut depth error max | RMS | at the end | intact bonds (diff) | right-wall force (rel. diff) |",
             "|---|---|---|---|---|---|---|---|---|"]
    pts = []
    for ms, dt, wall, d in results:
        e = errors(ref, d)
        pts.append((wall, e["rut_max"]))
        lines.append(f"| {ms:g} | {dt:g} | {wall:.1f} | {results[0][2] / wall:.1f} | {100 * e['rut_max']:.2f} % | "
                     f"{100 * e['rut_rms']:.2f} % | {100 * e['rut_end']:+.2f} % | {e['intact']:+d} | {100 * e['wall']:+.2f} % |")
    table = "\n".join(lines)
    print(table)
    with open(a.out + ".md", "w") as f:
        f.write(table + "\n")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for (ms, dt, wall, d), (w, e) in zip(results[1:], pts[1:]):
        ax.loglog(w, max(e, 1e-6), "o")
        ax.annotate(f"x{ms:g}, dt {dt:g}", (w, max(e, 1e-6)), fontsize=8)
    ax.set_xlabel("wall time (s)")
    ax.set_ylabel("largest rut-depth error (relative)")
    ax.set_title(f"{a.scene}: error against run time ({a.time:g} s of loading)")
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.out + ".png", dpi=110)
    print(f"table: {a.out}.md, plot: {a.out}.png", file=sys.stderr)


if __name__ == "__main__":
    main()
