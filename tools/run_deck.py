#!/usr/bin/env python3
"""One wheel-tracking run that survives interruptions (tools/reproduce_study.sh's runs).

  run_deck.py --lmp LMP --scene SCENE --sample FILE --prefix PREFIX [--restart 200000]
              [--keep-restarts] [--status] [-var NAME VALUE ...]

Runs examples/SCENE/in.SCENE (a wheel-tracking deck: confined, unconfined, confined_254,
unconfined_254, confined_3d, unconfined_3d, slice_3d) with the sample, PREFIX (a path; a
relative one is taken from the current folder) and the -var pairs, writing restart files
every --restart steps (a multiple of the deck's -var every).  Run again after an
interruption (a killed job, a machine that went down), it goes on from the latest
restart file (-var resume yes).  A finished run (PREFIX.log says so) is not run again,
unless -var time asks for more than it ran (by more than an output interval) and it did
not stop at the -var stop_rut it is given at or after its -var stop_after: then it is
extended, from its last restart file, to the new time (the study's unconfined runs: to
20 mm after 600 s).  An extension must keep the run's load, density scaling and
parameter file (checked against PREFIX.manifest.json); use another PREFIX for other
settings.  --status only prints what the same command would do: finished (nothing),
extend: WHY, resume, or start.

Writes, besides the deck's own outputs (PREFIX.log, PREFIX.rut.dat, ...): PREFIX.out
(lmp's screen output, appended by each part), PREFIX.segments.json (each part's start,
end, CPU time, whether it was resumed or interrupted), PREFIX.wall and PREFIX.cpu (the
run's cost in wall and CPU seconds without the work done twice: an interrupted part
counts up to its last restart file).  At the end only the last restart file is kept
(--keep-restarts: all).  Exit status: the run's (asphalt_io.run_deck)."""
import argparse
import os
import shutil
import sys

import asphalt_io

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENES = ("confined", "unconfined", "confined_254", "unconfined_254", "confined_3d", "unconfined_3d", "slice_3d")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--lmp", required=True)
    p.add_argument("--scene", required=True)
    p.add_argument("--sample", required=True)
    p.add_argument("--prefix", required=True)
    p.add_argument("--restart", type=int, default=200000, help="steps between restart files")
    p.add_argument("--keep-restarts", action="store_true", help="keep every restart file (default: the last)")
    p.add_argument("-var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"))
    p.add_argument("--status", action="store_true",
                   help="only print what the command would do (finished, extend, resume, start), and run nothing")
    a = p.parse_args(argv)
    if a.restart < 1:
        raise asphalt_io.InputError(f"--restart {a.restart}: the steps between restart files must be 1 or more")
    if os.path.exists(a.lmp):          # the run starts in examples/SCENE
        a.lmp = os.path.abspath(a.lmp)
    elif not shutil.which(a.lmp.split()[0]):
        raise asphalt_io.InputError(f"--lmp {a.lmp}: no such program (the path of lmp, e.g. build/lmp)")
    if not os.path.exists(a.sample):
        raise asphalt_io.InputError(f"--sample {a.sample}: no such file (make one with tools/make_sample.py)")
    if a.scene not in SCENES:
        raise asphalt_io.InputError(f"--scene {a.scene}: not a wheel-tracking deck (one of {', '.join(SCENES)})")
    names = [n for n, _ in a.var]
    for n in ("sample", "prefix", "restart"):
        if n in names:
            raise asphalt_io.InputError(f"-var {n}: set by run_deck.py itself (use --{n})")
    if "resume" in names:
        raise asphalt_io.InputError("-var resume: set by run_deck.py itself (it resumes an interrupted run on its "
                                    "own; leave it out)")
    prefix = os.path.abspath(a.prefix)
    if a.status:
        if asphalt_io.run_done(prefix):
            why = asphalt_io.extension(prefix, dict(a.var))
            if why is not None and not asphalt_io.restart_files(prefix):
                why, note = None, " (not extended: no restart file)"
            else:
                note = ""
            print(f"finished{note}" if why is None else f"extend: {why}")
        else:
            print("resume" if asphalt_io.restart_files(prefix) and os.path.exists(prefix + ".log") else "start")
        return 0
    if asphalt_io.run_done(prefix) and asphalt_io.extension(prefix, dict(a.var)) is None:
        print(f"run_deck.py: {prefix} finished already ({prefix}.log says so): not run again (another --prefix "
              f"for other settings, or a later -var time to extend it)", file=sys.stderr)
        return 0
    rc = asphalt_io.run_deck(a.lmp, a.scene, a.sample, prefix, dict(a.var), restart=a.restart,
                             keep_restarts=a.keep_restarts, root=ROOT)
    if rc != 0:
        print(f"run_deck.py: {os.path.basename(prefix)}: lmp exited with status {rc} (its messages: {prefix}.log and "
              f"{prefix}.out); the same command goes on from the latest restart file", file=sys.stderr)
    return rc


if __name__ == "__main__":
    sys.exit(asphalt_io.main(main))
