#!/usr/bin/env python3
"""Benchmark: cost per step of pair_style gran/vepd against LAMMPS's pair_style granular
on the same 2D packing (bench/lammps/in.bench_pair).  Prints a markdown table.
  tools/bench_pair.py [--lmp build/lmp] [--nx 100 --ny 50] [--steps 2000] [--repeat 3]"""

import argparse
import os
import re
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(lmp, style, nx, ny, steps, temp):
    deck = os.path.join(ROOT, "bench", "lammps", "in.bench_pair")
    with tempfile.TemporaryDirectory() as d:
        out = subprocess.run([lmp, "-in", deck, "-log", "none", "-nocite", "-var", "style", style,
                              "-var", "nx", str(nx), "-var", "ny", str(ny), "-var", "steps", str(steps), "-var", "temp", str(temp),
                              "-var", "potdir", os.path.join(ROOT, "potentials")],
                             cwd=d, capture_output=True, text=True, check=True).stdout
    natoms = int(re.search(r"Loop time of \S+ on \d+ procs for \d+ steps with (\d+) atoms", out).group(1))
    pair = float(re.search(r"^Pair\s*\|\s*(\S+)", out, re.M).group(1))
    loop = float(re.search(r"Loop time of (\S+)", out).group(1))
    return natoms, pair / steps, loop / steps


def instructions(lmp, style, nx, ny, steps, temp):
    """Instructions in the pair style's compute(), counted by callgrind (repeatable,
    whatever else the machine is doing)."""
    deck = os.path.join(ROOT, "bench", "lammps", "in.bench_pair")
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "cg.out")
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", lmp, "-in", deck,
                        "-log", "none", "-screen", "none", "-var", "style", style, "-var", "nx", str(nx),
                        "-var", "ny", str(ny), "-var", "steps", str(steps), "-var", "temp", str(temp),
                        "-var", "potdir", os.path.join(ROOT, "potentials")],
                       cwd=d, capture_output=True, check=True)
        ann = subprocess.run(["callgrind_annotate", "--inclusive=yes", out], capture_output=True,
                             text=True, check=True).stdout
    m = re.search(r"^\s*([\d,]+) .*Pair\w*::compute\(int, int\)", ann, re.M)
    return int(m.group(1).replace(",", ""))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"))
    p.add_argument("--nx", type=int, default=100)
    p.add_argument("--ny", type=int, default=50)
    p.add_argument("--steps", type=int, default=2000)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--temp", type=float, default=1e11,
                   help="velocity create temperature (K): 1e11 gives v ~ 1 mm/s, 1e13 ~ 1 cm/s")
    p.add_argument("--callgrind", action="store_true",
                   help="count instructions of the pair compute with valgrind instead of timing")
    a = p.parse_args()
    if a.callgrind:
        counts = {s: instructions(a.lmp, s, a.nx, a.ny, a.steps, a.temp) for s in ("granular", "linear", "vepd")}
        print("| pair style | instructions in compute() | ratio to granular |")
        print("|---|---|---|")
        for s, n in counts.items():
            print(f"| {s} | {n:,} | {n / counts['granular']:.2f} |")
        return
    res = {}
    for style in ("granular", "linear", "vepd"):
        best = None
        for _ in range(a.repeat):
            r = run(a.lmp, style, a.nx, a.ny, a.steps, a.temp)
            best = r if best is None or r[1] < best[1] else best
        res[style] = best
    g = res["granular"][1]
    print(f"| pair style | atoms | pair time per step (µs) | per atom-step (ns) | ratio to granular | whole step (µs) |")
    print("|---|---|---|---|---|---|")
    names = {"granular": "`granular` hooke + linear_history", "linear": "`gran/vepd`, linear law only",
             "vepd": "`gran/vepd`, AC10 bonds (3 arms, VE damage)"}
    for s, (n, pair, loop) in res.items():
        print(f"| {names[s]} | {n} | {pair * 1e6:.1f} | {pair / n * 1e9:.1f} | {pair / g:.2f} | {loop * 1e6:.1f} |")


if __name__ == "__main__":
    main()
