#!/usr/bin/env python3
"""Benchmark: passes per hour of the full-size 3D test at 16, 64 and 256 ranks, projected
from a measured pass (issue 19).  Not a test.

  bench/project_3d.py PASS.log [--comm-share 8.3 --comm-atoms 2270] [--passes-per-min 53]

PASS.log is the deck's own log of a run on the full-size slab (examples/confined_3d or
unconfined_3d, PREFIX.log; a resumed run appends its parts to it).  The script sums its
loading runs (every "Loop time" line with steps, and the Comm row of each part's MPI
timing breakdown) and takes:
  * the cost per atom-step on one rank, net of communication: loop time x ranks x
    (1 - Comm share) / (steps x atoms);
  * the time step (the log's "time step:" line) and a pass of 60 / (passes/min) s;
  * the communication share at P ranks from one measured point (--comm-share % at
    --comm-atoms atoms per rank; default the small slab's 8.3 % at 2270 atoms per rank on
    2 ranks, docs/performance.md, which is nearer a cluster's atoms per rank than the full
    slab's own 2 ranks), scaled as (atoms per rank)^(-1/3), a sub-domain's surface over
    its volume.
It assumes this machine's core speed, no load imbalance, the network's latency hidden,
and the measured pass's cost per step for every pass (a long test adds plastic returns
and broken bonds: docs/performance.md, "A full 600 s confined test")."""

import argparse
import re

LOOP = re.compile(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms")
COMM = re.compile(r"^Comm\s*\|\s*\S+\s*\|\s*(\S+)\s*\|", re.M)
DT = re.compile(r"^time step: .* = (\S+) s", re.M)


def measured(text):
    """(seconds, steps, ranks, atoms, comm seconds (the ranks' mean), dt) of a log's runs with steps."""
    seconds = steps = comm = 0.0
    ranks = atoms = None
    runs = list(LOOP.finditer(text))
    for k, m in enumerate(runs):
        n = int(m.group(3))
        if n == 0:
            continue
        end = runs[k + 1].start() if k + 1 < len(runs) else len(text)
        c = COMM.search(text, m.end(), end)
        if c is None:
            raise SystemExit(f"the run of {n} steps at {m.start()} has no Comm row (a log cut short?)")
        seconds += float(m.group(1))
        steps += n
        comm += float(c.group(1))
        ranks, atoms = int(m.group(2)), int(m.group(4))
    dts = DT.findall(text)
    if not steps or not dts:
        raise SystemExit("no run with steps, or no 'time step:' line, in the log")
    return seconds, int(steps), ranks, atoms, comm, float(dts[-1])


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("log")
    p.add_argument("--comm-share", type=float, default=8.3, help="%% of the step in Comm at --comm-atoms per rank")
    p.add_argument("--comm-atoms", type=float, default=2270.0)
    p.add_argument("--passes-per-min", type=float, default=53.0)
    a = p.parse_args()
    seconds, steps, ranks, atoms, comm, dt = measured(open(a.log).read())
    share_here = comm / seconds
    cost = 1e6 * seconds * ranks * (1.0 - share_here) / (steps * atoms)    # us per atom-step, one rank
    steps_pass = 60.0 / a.passes_per_min / dt
    print(f"measured: {steps} steps on {ranks} ranks, {atoms} atoms, loop time {seconds:.0f} s "
          f"({1e3 * seconds / steps:.1f} ms per step, {1e6 * seconds * ranks / (steps * atoms):.3f} us per "
          f"atom-step x ranks), Comm {100 * share_here:.1f} %; net of it {cost:.3f} us per atom-step on one rank; "
          f"dt {dt:.4g} s, {steps_pass:.0f} steps per pass")
    print(f"communication: {a.comm_share:.1f} % at {a.comm_atoms:.0f} atoms per rank, scaled as (atoms per rank)^(-1/3)")
    print("\n| ranks | atoms per rank | communication share | ms per step | s per pass | passes per hour |")
    print("|---|---|---|---|---|---|")
    for P in (ranks, 16, 64, 256):
        n = atoms / P
        share = share_here if P == ranks else 0.01 * a.comm_share * (n / a.comm_atoms) ** (-1.0 / 3.0)
        ms = 1e-3 * n * cost / (1.0 - share)
        per_pass = 1e-3 * ms * steps_pass
        tag = f"{P} (measured)" if P == ranks else str(P)
        print(f"| {tag} | {n:.0f} | {100 * share:.1f} % | {ms:.2f} | {per_pass:.0f} | {3600.0 / per_pass:.1f} |")


if __name__ == "__main__":
    main()
