#!/usr/bin/env python3
"""Benchmark: the 3D wheel-tracking deck (examples/confined_3d) on 1 and 2 MPI ranks.
Strong scaling on one slab, weak scaling on a slab twice as wide across the path, and
the ranks' load balance without and with fix balance (-var balance N).  Prints a
markdown table: atoms, ranks, us/step, us per atom-step, the share of the step spent in
communication (LAMMPS's Comm row), and the imbalance of the Pair row (max/avg over the
ranks).  Not a test.

  bench/scaling_3d.py --slab SLAB.data --wide WIDE.data [--lmp build/lmp] [--time 0.3]
      [--balance 1000] [--repeat 3] [--project-atoms 3.5e5]

It ends with a projection for a slab of --project-atoms spheres (the full-size
305 x 50 x 305 mm slab: 3.5e5, our estimate) at 16, 64 and 256 ranks: passes per hour,
from the measured cost per atom-step on one rank, the communication share on two ranks
scaled as (atoms per rank)^(-1/3) (a sub-domain's surface over its volume), the time
step of the run (dtfrac x the critical estimate at the deck's density scaling), and a
pass of 60 / (passes/min) s of loading.  It assumes this machine's core speed, no load
imbalance (measured here: see the table) and the network's latency hidden.

SLAB: e.g. tools/make_sample.py --dim 3 --width 0.04 --height 0.025 --depth 0.06;
WIDE: the same with --width 0.08 (twice the atoms: weak scaling, one slab per rank)."""

import argparse
import os
import re
import subprocess
import sys
import tempfile

import benchlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path[:0] = [os.path.join(ROOT, "tests", "lammps"), os.path.join(ROOT, "tools")]
import lmptest  # noqa: E402  (the mpirun words Open MPI needs here)


def timing_row(text, name):
    """(min, avg, max seconds, %total) of a row of LAMMPS's MPI task timing breakdown."""
    m = re.search(rf"^{name}\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*\S+\s*\|\s*(\S+)", text, re.M)
    return tuple(float(v) for v in m.groups()) if m else (0.0, 0.0, 0.0, 0.0)


def run_deck(a, slab, np, balance, work, tag):
    prefix = os.path.join(work, tag)
    cmd = ([] if np == 1 else lmptest.mpi_prefix("mpirun", np)) + [
        a.lmp, "-in", "in.confined_3d", "-var", "sample", os.path.abspath(slab), "-var", "time", repr(a.time),
        "-var", "travel", "0.04", "-var", "width", "0.02", "-var", "every", "1000", "-var", "balance", str(balance),
        "-var", "prefix", prefix, "-log", prefix + ".log", "-screen", "none", "-nocite"]
    benchlib.run(cmd, cwd=os.path.join(ROOT, "examples", "confined_3d"))
    text = open(prefix + ".log").read()
    seconds, steps, tail = benchlib.longest_run(text)
    atoms = int(re.search(r"Loop time of \S+ on \d+ procs for \d+ steps with (\d+) atoms", tail).group(1))
    pair, comm = timing_row(tail, "Pair"), timing_row(tail, "Comm")
    dt = float(re.search(r"^time step: .* = (\S+) s", text, re.M).group(1))
    return {"us": 1e6 * seconds / steps, "atoms": atoms, "comm": comm[3],
            "imbalance": pair[2] / pair[1] if pair[1] > 0 else 1.0, "steps": steps, "dt": dt}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"))
    p.add_argument("--slab", required=True)
    p.add_argument("--wide", required=True)
    p.add_argument("--time", type=float, default=0.3, help="s of loading per run")
    p.add_argument("--balance", type=int, default=1000, help="fix balance every N steps in the balanced run")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--project-atoms", type=float, default=3.5e5)
    p.add_argument("--passes-per-min", type=float, default=53.0)
    a = p.parse_args()
    work = tempfile.mkdtemp(prefix="scaling3d-")
    cases = [("slab", 1, 0), ("slab", 2, 0), ("slab", 2, a.balance), ("wide", 2, 0), ("wide", 2, a.balance)]
    best, times = {}, {}
    for rep in range(a.repeat):
        for name, np, bal in cases:
            r = run_deck(a, a.slab if name == "slab" else a.wide, np, bal, work, f"{name}.{np}.{bal}")
            key = (name, np, bal)
            times.setdefault(key, []).append(r["us"])
            if key not in best or r["us"] < best[key]["us"]:
                best[key] = r
            print(f"# run {rep + 1} {name} np {np} balance {bal}: {r['us']:.0f} us/step", flush=True)
    # (this shared machine's speed drifts by 25 % and more between minutes: the runs
    # alternate, and the table gives the best and the median of each)
    one = best[("slab", 1, 0)]
    print(f"\n| slab | atoms | ranks | fix balance | us/step (best of {a.repeat}) | median | us per atom-step x ranks | "
          "speed-up / weak efficiency | Comm share | Pair max/avg |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, np, bal in cases:
        r = best[(name, np, bal)]
        cost = r["us"] * np / r["atoms"]
        vs = (f"{one['us'] / r['us']:.2f} x (strong)" if name == "slab" and np > 1 else
              f"{one['us'] / r['us']:.2f} (weak)" if name == "wide" else "1")
        med = sorted(times[(name, np, bal)])[len(times[(name, np, bal)]) // 2]
        print(f"| {name} | {r['atoms']} | {np} | {bal or 'no'} | {r['us']:.0f} | {med:.0f} | {cost:.3f} | {vs} | "
              f"{r['comm']:.1f} % | {r['imbalance']:.3f} |")
    print(f"\nlmp = {a.lmp}, {one['steps']} steps each, work folder {work}")
    # the projection (the assumptions: the docstring)
    c = one["us"] / one["atoms"]                       # us per atom-step, one rank
    two = best[("slab", 2, 0)]
    n2, share2 = two["atoms"] / 2, two["comm"] / 100.0
    steps_pass = 60.0 / a.passes_per_min / one["dt"]
    print(f"\nprojection for {a.project_atoms:.3g} spheres: {c:.3f} us per atom-step (1 rank), communication "
          f"{100 * share2:.1f} % at {n2:.0f} atoms per rank, dt {one['dt']:.4g} s ({steps_pass:.0f} steps per pass)")
    print("\n| ranks | atoms per rank | communication share (scaled) | ms per step | s per pass | passes per hour |")
    print("|---|---|---|---|---|---|")
    for P in (16, 64, 256):
        n = a.project_atoms / P
        share = share2 * (n / n2) ** (-1.0 / 3.0)
        ms = 1e-3 * n * c * (1.0 + share)
        per_pass = 1e-3 * ms * steps_pass
        print(f"| {P} | {n:.0f} | {100 * share:.1f} % | {ms:.2f} | {per_pass:.0f} | {3600.0 / per_pass:.0f} |")


if __name__ == "__main__":
    main()
