"""Helpers for the deck tests: run our lmp (serial or under mpirun) on a deck in a
scratch folder and read what it wrote (with tools/asphalt_io.py, on PYTHONPATH: CTest
sets it).  Standard library only."""

import argparse
import os
import shlex
import shutil
import subprocess
import sys
import tempfile

import asphalt_io

HERE = os.path.dirname(os.path.abspath(__file__))


def parser(cases=None):
    """The checks' command line: CASE --lmp LMP [--mpiexec M] [--keep]; a check adds its own."""
    p = argparse.ArgumentParser()
    p.add_argument("case", help="which check to run", choices=cases)
    p.add_argument("--lmp", required=True, help="our lmp (a command, may carry arguments)")
    p.add_argument("--mpiexec", default="mpirun")
    p.add_argument("--keep", action="store_true", help="keep the scratch folder")
    return p


def parse_args(argv=None):
    return parser().parse_args(argv)


def mpi_prefix(mpiexec, np):
    """mpirun with what Open MPI needs here: as root it refuses to run without
    --allow-run-as-root, and on 2 cores -np 2 plus helpers needs --oversubscribe."""
    cmd = [mpiexec, "-np", str(np)]
    try:
        ver = subprocess.run([mpiexec, "--version"], capture_output=True, text=True).stdout
    except OSError:
        ver = ""
    if "Open MPI" in ver or "OpenRTE" in ver:
        cmd.append("--oversubscribe")
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            cmd.append("--allow-run-as-root")
    return cmd


def run_text(args, work, name, text, timeout=300):
    """Write a small deck (text) to work/name and run our lmp on it there, serially, with
    no log file: the completed process (its stdout holds LAMMPS's screen output)."""
    deck = os.path.join(work, name)
    with open(deck, "w") as f:
        f.write(text)
    return subprocess.run(shlex.split(args.lmp) + ["-in", deck, "-log", "none", "-nocite"], cwd=work,
                          capture_output=True, text=True, timeout=timeout)


class Run:
    """One lmp run of a deck from tests/lammps/decks in its own scratch folder."""

    def __init__(self, args, deck, np=1, variables=None, workdir=None):
        self.args = args
        self.dir = workdir or tempfile.mkdtemp(prefix="asphalt-deck-")
        os.makedirs(self.dir, exist_ok=True)
        shutil.copy(os.path.join(HERE, "decks", deck), self.dir)
        cmd = [] if np == 1 else mpi_prefix(args.mpiexec, np)
        cmd += shlex.split(args.lmp) + ["-in", deck, "-log", "log.lammps", "-nocite"]
        # decks find the project's parameter files through ${potdir}
        variables = dict({"potdir": os.path.join(HERE, "..", "..", "potentials")}, **(variables or {}))
        for k, v in variables.items():
            cmd += ["-var", k, str(v)]
        self.cmd = cmd
        r = subprocess.run(cmd, cwd=self.dir, capture_output=True, text=True, timeout=600)
        self.returncode, self.stdout, self.stderr = r.returncode, r.stdout, r.stderr

    def path(self, name):
        return os.path.join(self.dir, name)

    def require_ok(self):
        if self.returncode != 0:
            sys.stdout.write(self.stdout[-4000:])
            sys.stderr.write(self.stderr[-4000:])
            raise SystemExit(f"FAILED: {' '.join(self.cmd)} exited {self.returncode} in {self.dir}")
        return self

    def table(self, name):
        """Columns of a `fix print ... title` file: dict name -> list of floats."""
        return asphalt_io.read_table(self.path(name), arrays=False)

    def cleanup(self):
        if not self.args.keep:
            shutil.rmtree(self.dir, ignore_errors=True)


class Checker:
    """Collects failed assertions so that a test reports all of them, then exits."""

    def __init__(self, name):
        self.name, self.failures, self.count = name, [], 0

    def close(self, what, got, want, rtol=0.0, atol=0.0):
        self.count += 1
        if not abs(got - want) <= atol + rtol * abs(want):
            self.failures.append(f"{what}: got {got!r}, want {want!r} (rtol {rtol}, atol {atol})")

    def true(self, what, cond):
        self.count += 1
        if not cond:
            self.failures.append(what)
        elif os.environ.get("ASPHALT_TEST_VERBOSE"):
            print("ok:", what)

    def finish(self):
        for f in self.failures:
            print("FAIL:", f)
        print(f"{self.name}: {self.count - len(self.failures)} passed, {len(self.failures)} failed")
        sys.exit(1 if self.failures else 0)


def outline_edges(frame, bands, xc):
    """fix wheel/track's outlines recomputed from a dump frame (id type radius x y ...):
    for each band (y_lo, y_hi, dilate), the chords x +- sqrt(R^2 - dy^2) of the particles
    with dy = max(0, y_lo - dilate - y, y - y_hi - dilate) < R; each side from the chords
    whose middle is on its side of xc, the outer end of its runs (chords that overlap or
    lie closer than the widest chord of all bands) of 3 chords or more, or of all if none;
    [left, right] per band, None for an empty side (rig::outline_profile)."""
    import math
    cx, cy, cr = (frame.columns.index(k) for k in ("x", "y", "radius"))
    chords = []
    for y0, y1, dil in bands:
        c = []
        for r in frame.rows:
            x, y, R = r[cx], r[cy], r[cr]
            dy = max(0.0, y0 - dil - y, y - y1 - dil)
            if dy < R:
                h = math.sqrt(R * R - dy * dy)
                c.append((x - h, x + h))
        chords.append(c)
    gap = max((b - a for c in chords for a, b in c), default=0.0)

    def end(c, left):
        runs = []
        for a, b in sorted(c):
            if runs and a <= runs[-1][1] + gap:
                runs[-1] = [runs[-1][0], max(runs[-1][1], b), runs[-1][2] + 1]
            else:
                runs.append([a, b, 1])
        keep = [r for r in runs if r[2] >= 3] or runs
        return (min(r[0] for r in keep) if left else max(r[1] for r in keep)) if keep else None

    return [[end([ch for ch in c if 0.5 * (ch[0] + ch[1]) < xc], True),
             end([ch for ch in c if 0.5 * (ch[0] + ch[1]) >= xc], False)] for c in chords]
