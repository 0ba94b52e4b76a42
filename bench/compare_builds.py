#!/usr/bin/env python3
"""Benchmark: the same scene deck run by two builds, back to back (alternating), so that
the machine's drift hits both alike.  Reports the best and median 'Loop time' per step
and, with --callgrind, the instructions of one short run of each (repeatable on a
shared machine).  Not a test: it prints a markdown table to paste into docs/performance.md.

  bench/compare_builds.py --a OLD_CHECKOUT --b NEW_CHECKOUT [--scene confined]
      [--sample FILE] [--steps 10000] [--repeat 5] [--callgrind 300] [--window RESTART]
      [-- extra -var args]

A checkout is a source tree with its build in build/ (build/lmp, examples/, potentials/);
each build runs its own deck (examples/<scene>/in.<scene>), so a deck-syntax change
between the two does not matter.  The time step is fixed (--dt) so both run the same
number of steps.  --window RESTART: instead of the deck's first steps, --steps steps
continued from a restart file of the deck (-var resume yes; e.g. made by a study run), at
the restart file's own time step unless --dt is given: the steps late in a test, with
damage and plastic returns (give the run's -var mscale, -var load ... after --).

  bench/compare_builds.py --a /tmp/old --b . --scene unconfined --sample s.data \
      --window study/unconfined_203_s1_static.restart.1000000 --steps 3000 --callgrind 2000 \
      -- -var mscale 1e4 -var load 556"""

import argparse
import os
import re
import shutil
import tempfile

import benchlib


def restart_clock(lmp, restart):
    """(time, dt) of a restart file."""
    with tempfile.TemporaryDirectory() as d:
        script = os.path.join(d, "clock.in")
        with open(script, "w") as f:
            f.write(f"read_restart {os.path.abspath(restart)}\nprint \"clock $(time:%.17g) $(dt:%.17g)\"\n")
        out = benchlib.run([lmp, "-in", script, "-log", "none", "-nocite"], cwd=d)
    m = re.search(r"^clock (\S+) (\S+)", out, re.M)
    return float(m.group(1)), float(m.group(2))


def run_deck(checkout, scene, sample, steps, dt, extra, valgrind=None, window=None):
    checkout = os.path.abspath(checkout)    # (the deck runs from its own folder)
    deck_dir = os.path.join(checkout, "examples", scene)
    lmp = os.path.join(checkout, "build", "lmp")
    with tempfile.TemporaryDirectory() as d:
        if window:
            # the deck goes on from PREFIX.restart.STEP: a copy of the window's file
            step = window.rsplit(".", 1)[1]
            shutil.copy(window, os.path.join(d, f"out.restart.{step}"))
            t0, dt0 = restart_clock(lmp, window)
            dt = dt or dt0
            cmd = [lmp, "-in", f"in.{scene}", "-log", "none", "-nocite", "-var", "sample", os.path.abspath(sample),
                   "-var", "resume", "yes", "-var", "time", repr(t0 + steps * dt), "-var", "every", str(steps),
                   "-var", "prefix", os.path.join(d, "out")] + (["-var", "dt", repr(dt)] if dt != dt0 else []) + extra
        else:
            cmd = benchlib.scene_cmd(lmp, scene, sample, steps, dt, max(steps, 1000), os.path.join(d, "out")) + extra
        out = os.path.join(d, "cg.out")
        stdout = benchlib.run((benchlib.callgrind_prefix(out) if valgrind else []) + cmd, cwd=deck_dir)
        # callgrind: the instructions; else the cost per step of the loading run (the longest)
        return benchlib.callgrind_total(out) if valgrind else benchlib.seconds_per_step(stdout)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--a", required=True, help="checkout of the reference build")
    p.add_argument("--b", required=True, help="checkout of the build to compare")
    p.add_argument("--scene", default="confined")
    p.add_argument("--sample", required=True, help="data file (tools/make_sample.py)")
    p.add_argument("--steps", type=int, default=10000)
    p.add_argument("--dt", type=float, default=None, help="time step (default 5.46e-5; --window: the restart file's)")
    p.add_argument("--window", default=None, help="a restart file of the deck to go on from")
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--callgrind", type=int, default=0, help="steps of a callgrind run of each (0: none)")
    p.add_argument("extra", nargs="*", help="more deck arguments, e.g. -var mscale 1000")
    a = p.parse_args()
    if a.window and not os.path.isfile(a.window):
        raise SystemExit(f"--window {a.window}: no such restart file")
    if not a.window and a.dt is None:
        a.dt = 5.46e-5
    times = {"a": [], "b": []}
    for r in range(a.repeat):
        for key in ("a", "b") if r % 2 == 0 else ("b", "a"):
            times[key].append(run_deck(getattr(a, key), a.scene, a.sample, a.steps, a.dt, a.extra, window=a.window))
            print(f"# run {r + 1} {key}: {times[key][-1] * 1e6:.1f} us/step", flush=True)
    where = f"from {os.path.basename(a.window)}" if a.window else "from the start"
    dt = f"dt {a.dt:g}" if a.dt else "the restart file's dt"
    benchlib.print_times(f"{a.scene}, {a.steps} steps {where}, {dt}", ["a", "b"], times, a.repeat)
    if a.callgrind:
        ia = run_deck(a.a, a.scene, a.sample, a.callgrind, a.dt, a.extra, valgrind=True, window=a.window)
        ib = run_deck(a.b, a.scene, a.sample, a.callgrind, a.dt, a.extra, valgrind=True, window=a.window)
        print(f"| instructions, {a.callgrind} steps + set-up (callgrind) | {ia / 1e6:.1f} M | {ib / 1e6:.1f} M "
              f"| {ib / ia:.3f} |")
    print(f"\na = {os.path.abspath(a.a)}, b = {os.path.abspath(a.b)}")


if __name__ == "__main__":
    main()
