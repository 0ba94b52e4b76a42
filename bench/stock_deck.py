#!/usr/bin/env python3
"""Benchmark: our production confined wheel-tracking step (examples/confined: pair
gran/vepd, fix wheel/track, fix damping/cundall/asphalt, the sample's weight) against the
cheapest fair stock-LAMMPS deck on the same disks (bench/lammps/in.stock_confined: pair
gran/hooke/history, three fix wall/gran, fix viscous, the weight; no wheel, no bonds), back
to back and alternating, so that the shared machine's drift hits both alike.  Prints a
markdown table: the best and median 'Loop time' per step of each and the ratio ours/stock.
Not a test.

--window RESTART (repeatable) adds our deck continued from a restart file of a run at the
defaults, the masses set back to --mscale and the time step to --dt (the deck's -var
resume yes -var remass yes): the step later in the test, with damage and plastic returns.
--floor adds bench/floor_vepd, the same bond physics on the same packing without LAMMPS.

  bench/stock_deck.py --sample FILE [--lmp build/lmp] [--steps 4000] [--repeat 3]
      [--mscale 1] [--dt 4e-6] [--workdir DIR] [--callgrind STEPS] [--window RESTART ...] [--floor]

The stock deck's Hooke springs cannot start from the packing's overlaps, so its stage
settle first relaxes them (about 4000 steps) and writes the settled state to --workdir
(default: a temporary folder), where later calls reuse it while it is newer than the sample
and the deck.  Each timed run is --steps steps of --dt: our deck's loading run (its longest
run), the stock deck's stage time.  --mscale scales the masses of both (our -var mscale,
the stock deck's time stage alike), so that a larger --dt stays stable in both.

--callgrind N: each deck once more under valgrind --tool=callgrind for N steps and once
for 0 steps; the instructions per step are (N-step total - 0-step total) / N.  The 0-step
run has the whole set-up (reading, bonding, the first neighbour build and force
computation, the end-of-run reports), so the difference is the loop alone, and the
same first N steps that the wall-time runs begin with; N and 2N steps would measure steps
N+1..2N instead, at twice the callgrind time."""

import argparse
import glob
import os
import re
import shutil
import tempfile

import benchlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STOCK = os.path.join(ROOT, "bench", "lammps", "in.stock_confined")


def stock_cmd(a, stage, settled, log, steps=None):
    cmd = [a.lmp, "-in", STOCK, "-var", "stage", stage, "-var", "sample", os.path.abspath(a.sample),
           "-var", "settled", settled, "-log", log, "-screen", "none", "-nocite"]
    # the settled state is always made at real masses and the deck's dt (4e-6 s)
    return cmd if steps is None else cmd + ["-var", "steps", str(steps), "-var", "dt", repr(a.dt),
                                            "-var", "mscale", repr(a.mscale)]


def settle(a):
    """The stock deck's settled state in the work folder (made if missing or older than the
    sample or the deck), and the settle stage's report lines."""
    stem = os.path.splitext(os.path.basename(a.sample))[0]
    settled, log = (os.path.join(a.workdir, f"stock_settled.{stem}.{ext}") for ext in ("data", "log"))
    if not (os.path.exists(settled) and os.path.getmtime(settled) > max(map(os.path.getmtime, (a.sample, STOCK)))):
        benchlib.run(stock_cmd(a, "settle", settled, log), cwd=a.workdir)
    report = [l.strip() for l in open(log) if l.startswith(("settle:", "WARNING: settle"))]
    return settled, report


def restart_time(a, restart):
    """The simulated time of a restart file of our deck (its loading time)."""
    script = os.path.join(a.workdir, "restart_time.in")
    with open(script, "w") as f:
        f.write(f"read_restart {restart}\nprint \"restart time $(time:%.17g)\"\n")
    out = benchlib.run([a.lmp, "-in", script, "-log", "none", "-nocite"], cwd=a.workdir)
    return float(re.search(r"^restart time (\S+)", out, re.M).group(1))


def run_window(a, restart, steps):
    """Our deck continued for `steps` steps from a restart file made at the defaults, the
    masses set back to the real ones and the time step --dt (-var resume yes -var remass yes):
    seconds per step and the log."""
    step = int(restart.rsplit(".", 1)[1])
    prefix = os.path.join(a.workdir, f"window.{step}")
    for old in glob.glob(prefix + ".*"):
        os.remove(old)
    shutil.copy(restart, f"{prefix}.restart.{step}")
    t = restart_time(a, restart) + steps * a.dt
    cmd = [a.lmp, "-in", "in.confined", "-log", "none", "-nocite", "-screen", "none", "-var", "sample",
           os.path.abspath(a.sample), "-var", "prefix", prefix, "-var", "resume", "yes", "-var", "remass", "yes",
           "-var", "mscale", repr(a.mscale), "-var", "dt", repr(a.dt), "-var", "time", repr(t),
           "-var", "every", str(steps)]
    benchlib.run(cmd, cwd=os.path.join(ROOT, "examples", "confined"))
    text = open(prefix + ".log").read()
    return benchlib.seconds_per_step(text), text


def run_floor(a, steps):
    """The floor (bench/floor_vepd): seconds per step, best of one run."""
    out = benchlib.run([a.floor, a.sample, os.path.join(ROOT, "potentials", "AC10.vepd"), "--steps", str(steps),
                        "--dt", repr(a.dt), "--mscale", repr(a.mscale), "--repeat", "1"])
    return float(re.search(r"best of 1 (\S+) us/step", out).group(1)) * 1e-6, out


def run_deck(a, deck, settled, steps, valgrind=False):
    """One run of a deck: seconds per step of its timed run and its log, or with valgrind the
    instruction total.  deck: stock, ours, floor, or a restart file of ours (a window)."""
    if deck == "floor":
        return run_floor(a, steps)
    if deck not in ("stock", "ours"):
        return run_window(a, deck, steps)
    tag = f"{deck}.{steps}" + (".cg" if valgrind else "")
    out = os.path.join(a.workdir, f"cg.{tag}.out")
    pre = benchlib.callgrind_prefix(out) if valgrind else []
    if deck == "stock":
        log = os.path.join(a.workdir, f"stock_time.{tag}.log")
        benchlib.run(pre + stock_cmd(a, "time", settled, log, steps), cwd=a.workdir)
    else:
        prefix = os.path.join(a.workdir, f"ours.{tag}")
        log = prefix + ".log"      # the deck's own log (it writes PREFIX.log whatever -log says)
        # (every = steps, at least 1: one rut.dat row at the end; the 0-step callgrind run
        # gets the N-step run's, so that the set-up is the same)
        every = max(a.callgrind if valgrind else steps, 1)
        cmd = benchlib.scene_cmd(a.lmp, "confined", a.sample, steps, a.dt, every, prefix)
        benchlib.run(pre + cmd + ["-var", "mscale", repr(a.mscale), "-screen", "none"],
                     cwd=os.path.join(ROOT, "examples", "confined"))
    if valgrind:
        return benchlib.callgrind_total(out)
    text = open(log).read()
    return benchlib.seconds_per_step(text), text


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"))
    p.add_argument("--sample", required=True, help="data file (tools/make_sample.py)")
    p.add_argument("--steps", type=int, default=4000)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--mscale", type=float, default=1.0, help="density scaling of both decks")
    p.add_argument("--dt", type=float, default=4e-6)
    p.add_argument("--workdir", help="folder for the settled state (kept) and the runs' outputs")
    p.add_argument("--callgrind", type=int, default=0, help="steps of a callgrind run of each (0: none)")
    p.add_argument("--window", action="append", default=[], metavar="RESTART",
                   help="also time our deck continued from this restart file of a run at the defaults "
                        "(PREFIX.restart.STEP), at --mscale and --dt (repeatable)")
    p.add_argument("--floor", nargs="?", const=os.path.join(ROOT, "build", "bench", "floor_vepd"), default=None,
                   help="also time the floor, bench/floor_vepd (default: build/bench/floor_vepd)")
    a = p.parse_args()
    a.lmp = os.path.abspath(a.lmp)
    a.window = [os.path.abspath(w) for w in a.window]
    tmp = None
    if a.workdir:
        os.makedirs(a.workdir, exist_ok=True)
    else:
        tmp = tempfile.TemporaryDirectory()
        a.workdir = tmp.name
    a.workdir = os.path.abspath(a.workdir)
    settled, report = settle(a)
    for line in report:
        print(f"# stock {line}")
    keys = ["stock", "ours"] + a.window + (["floor"] if a.floor else [])
    times, logs = {k: [] for k in keys}, {}
    for r in range(a.repeat):
        for key in keys if r % 2 == 0 else keys[::-1]:
            t, logs[key] = run_deck(a, key, settled, a.steps)
            times[key].append(t)
            print(f"# run {r + 1} {key}: {t * 1e6:.1f} us/step", flush=True)
    # what each deck's step has to do: neighbour pairs (half list) and rebuilds of the timed
    # run; the stock deck's contacts, our deck's bonds (their last report lines)
    for key in keys if a.repeat else []:
        if key == "floor":    # (its own report line)
            print(f"# floor: {logs[key].strip()}")
            continue
        neighs, builds = benchlib.run_stats(logs[key])
        last = [l.strip() for l in logs[key].splitlines() if l.startswith(("time: after", "wheel-tracking run done"))]
        print(f"# {key}: Ave neighs/atom {neighs}, Neighbor list builds {builds}; {last[-1] if last else ''}")
    if a.repeat:
        names = {"ours": "ours, first steps"}
        names.update({w: f"ours, from {restart_time(a, w):.1f} s" for w in a.window})
        benchlib.print_times(f"confined, {os.path.basename(a.sample)}, {a.steps} steps, dt {a.dt:g}, "
                             f"mscale {a.mscale:g}", keys, times, a.repeat, names)
    if a.callgrind:
        n = a.callgrind
        total = {k: run_deck(a, k, settled, n, valgrind=True) for k in ("stock", "ours")}
        setup = {k: run_deck(a, k, settled, 0, valgrind=True) for k in ("stock", "ours")}
        per = {k: (total[k] - setup[k]) / n for k in ("stock", "ours")}
        print(f"\n| callgrind, {n} steps | stock | ours | ours/stock |\n|---|---|---|---|")
        print(f"| instructions, {n} steps + set-up | {total['stock'] / 1e6:.1f} M | {total['ours'] / 1e6:.1f} M "
              f"| {total['ours'] / total['stock']:.3f} |")
        print(f"| instructions, 0 steps (set-up) | {setup['stock'] / 1e6:.1f} M | {setup['ours'] / 1e6:.1f} M "
              f"| {setup['ours'] / setup['stock']:.3f} |")
        print(f"| instructions per step (difference / {n}) | {per['stock'] / 1e3:.1f} k | {per['ours'] / 1e3:.1f} k "
              f"| {per['ours'] / per['stock']:.3f} |")
    print(f"\nlmp = {a.lmp}, work folder = {a.workdir}" + (" (removed)" if tmp else ""))
    if tmp:
        tmp.cleanup()


if __name__ == "__main__":
    main()
