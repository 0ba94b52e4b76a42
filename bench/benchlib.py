"""What the bench/ scripts share: running a LAMMPS command (under callgrind if asked), the
cost per step of a deck's longest run from its "Loop time" line, callgrind's instruction
total, and the markdown table of best and median times.  Used by compare_builds.py and
stock_deck.py; not a script."""

import os
import re
import statistics
import subprocess

LOOP = re.compile(r"Loop time of (\S+) on \d+ procs for (\d+) steps")


def callgrind_prefix(out):
    """The valgrind words to put before a command so that it writes its profile to out."""
    return ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}"]


def scene_cmd(lmp, scene, sample, steps, dt, every, prefix):
    """Our scene deck examples/<scene>/in.<scene> (run it from that folder) for steps steps of
    dt, output every `every` steps to prefix.*; the deck logs to prefix.log whatever -log says."""
    return [lmp, "-in", f"in.{scene}", "-log", "none", "-nocite", "-var", "sample", os.path.abspath(sample),
            "-var", "time", repr(steps * dt), "-var", "dt", repr(dt), "-var", "every", str(every),
            "-var", "prefix", prefix]


def run(cmd, cwd=None):
    """Run cmd; stop with its last output when it fails.  Returns its stdout."""
    res = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if res.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed:\n{res.stdout[-2000:]}\n{res.stderr[-2000:]}")
    return res.stdout


def longest_run(text):
    """(seconds, steps, the log from that run's Loop time line on) of the run with the most
    steps: a deck's loading run (the others are set-up runs of 0 steps)."""
    runs = [(float(m.group(1)), int(m.group(2)), m.start()) for m in LOOP.finditer(text)]
    t, n, at = max(runs, key=lambda x: x[1])
    return t, n, text[at:]


def seconds_per_step(text):
    t, n, _ = longest_run(text)
    return t / n


def run_stats(text):
    """'Ave neighs/atom' and 'Neighbor list builds' of the longest run (None if absent)."""
    _, _, tail = longest_run(text)
    neighs = re.search(r"Ave neighs/atom = (\S+)", tail)
    builds = re.search(r"Neighbor list builds = (\d+)", tail)
    return (float(neighs.group(1)) if neighs else None, int(builds.group(1)) if builds else None)


def callgrind_total(out):
    """The total instruction count ('summary:') of a callgrind output file."""
    with open(out) as f:
        total = re.search(r"^summary:\s*(\d+)", f.read(), re.M) or None
    return int(total.group(1))


def print_times(title, keys, times, repeat, names=None):
    """The markdown table's head and its best/median rows, in us/step: one column per key,
    then the ratio of each other key to the first (names: the keys' column titles)."""
    names = names or {}
    name = [names.get(k, k) for k in keys]
    rows = [("best of %d, us/step" % repeat, min), ("median, us/step", statistics.median)]
    ratios = [f"{n}/{name[0]}" for n in name[1:]]
    print(f"\n| {title} | {' | '.join(name)} | {' | '.join(ratios)} |\n|---{'|---' * (len(keys) + len(ratios))}|")
    for label, f in rows:
        t = [f(times[k]) * 1e6 for k in keys]
        print(f"| {label} | {' | '.join(f'{x:.1f}' for x in t)} | {' | '.join(f'{x / t[0]:.3f}' for x in t[1:])} |")
