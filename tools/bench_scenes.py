#!/usr/bin/env python3
"""Wall time of the wheel-tracking scenes (issue 7, a benchmark: a table, never a test).
Runs examples/confined (or --scene) on the given samples for a fixed number of steps at
each setting, serial and with mpirun -np N, and reports the cost per step and per disk
step, the speed-up over one rank, and the wall time a full test of --loading seconds
would take at that setting (steps x cost per step, measured after the set-up).

  bench_scenes.py --sample S203.data [--wide S406.data] [--steps 4000] [--np 1,2]
                  [--settings 1:4e-6,1e4:0.5c,1e5:0.5c] [--loading 600]

A setting is mscale:dt, dt in s or as a fraction of the packing's critical estimate
("0.5c", printed by pair gran/vepd at that density scaling)."""

import argparse
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def lmp_cmd(lmp, np, mpiexec):
    pre = [] if np == 1 else [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(np)] \
        if os.geteuid() == 0 else [mpiexec, "-np", str(np)]
    return pre + lmp.split()


def run(lmp, mpiexec, np, scene, sample, mscale, dt, steps, work):
    prefix = os.path.join(work, f"b_{np}_{mscale:g}_{dt:g}")
    cmd = lmp_cmd(lmp, np, mpiexec) + [
        "-in", f"in.{scene}", "-var", "sample", os.path.abspath(sample), "-var", "time", repr(steps * dt),
        "-var", "mscale", repr(mscale), "-var", "dt", repr(dt), "-var", "every", str(max(1, steps // 10)),
        "-var", "prefix", prefix, "-log", prefix + ".log", "-screen", "none", "-nocite"]
    subprocess.run(cmd, cwd=os.path.join(ROOT, "examples", scene), check=True)
    log = open(prefix + ".log").read()
    loop = re.search(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", log)
    crit = re.search(r"the packing is stable below (\S+)", log)
    return float(loop.group(1)), int(loop.group(3)), int(loop.group(4)), float(crit.group(1)) if crit else None


def critical(lmp, mpiexec, scene, sample, mscale, work):
    _, _, _, c = run(lmp, mpiexec, 1, scene, sample, mscale, 1e-9, 0, work)
    return c


def main(argv=None):
    p = argparse.ArgumentParser()
    p.add_argument("--sample", required=True)
    p.add_argument("--wide", default=None, help="a sample twice as wide (weak scaling with 2 ranks)")
    p.add_argument("--scene", default="confined")
    p.add_argument("--steps", type=int, default=4000)
    p.add_argument("--np", default="1,2")
    p.add_argument("--settings", default="1:4e-6,1e4:0.5c,1e5:0.5c")
    p.add_argument("--loading", type=float, default=600.0, help="loading time of the full test (s)")
    p.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"))
    p.add_argument("--mpiexec", default="mpirun")
    a = p.parse_args(argv)
    nps = [int(x) for x in a.np.split(",")]
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for item in a.settings.split(","):
            ms, dts = item.split(":")
            ms = float(ms)
            dt = float(dts[:-1]) * critical(a.lmp, a.mpiexec, a.scene, a.sample, ms, work) if dts.endswith("c") \
                else float(dts)
            base = None
            for np in nps:
                t, n, natoms, _ = run(a.lmp, a.mpiexec, np, a.scene, a.sample, ms, dt, a.steps, work)
                per = t / n
                base = base or per
                rows.append((os.path.basename(a.sample), ms, dt, np, natoms, per, base / per,
                             a.loading / dt * per))
                print(f"{a.sample} mscale {ms:g} dt {dt:.3g} np {np}: {1e3 * per:.3f} ms/step", file=sys.stderr)
            if a.wide and 2 in nps:
                t, n, natoms, _ = run(a.lmp, a.mpiexec, 2, a.scene, a.wide, ms, dt, a.steps, work)
                per = t / n
                rows.append((os.path.basename(a.wide) + " (weak)", ms, dt, 2, natoms, per, base / per,
                             a.loading / dt * per))
    print(f"| sample | density scaling | dt (s) | ranks | disks | ms per step | µs per disk-step x ranks | "
          f"speed-up over 1 rank (weak: efficiency) | full {a.loading:g} s test |")
    print("|---|---|---|---|---|---|---|---|---|")
    for s, ms, dt, np, natoms, per, sp, full in rows:
        h = full / 3600.0
        when = f"{h:.1f} h" if h >= 1 else f"{full / 60:.1f} min"
        print(f"| {s} | {ms:g} | {dt:.3g} | {np} | {natoms} | {1e3 * per:.3f} | {1e6 * per * np / natoms:.3f} | "
              f"{sp:.2f} | {when} |")


if __name__ == "__main__":
    main()
