#!/usr/bin/env python3
"""One wheel-tracking run that survives interruptions (tools/reproduce_study.sh's runs).

  run_deck.py --lmp LMP --scene SCENE --sample FILE --prefix PREFIX [--restart 200000]
              [--keep-restarts] [-var NAME VALUE ...]

Runs examples/SCENE/in.SCENE with the sample, PREFIX and the -var pairs, writing restart
files every --restart steps.  Run again after an interruption (a killed job, a machine
that went down), it goes on from the latest restart file (-var resume yes); a finished
run (its log says so) is not run again.  PREFIX.wall: the run's cost in wall seconds
without the work done twice (asphalt_io.run_deck).  Exit status: the run's."""
import argparse
import os
import shutil
import sys

import asphalt_io

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--lmp", required=True)
    p.add_argument("--scene", required=True)
    p.add_argument("--sample", required=True)
    p.add_argument("--prefix", required=True)
    p.add_argument("--restart", type=int, default=200000, help="steps between restart files")
    p.add_argument("--keep-restarts", action="store_true", help="keep every restart file (default: the last)")
    p.add_argument("-var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"))
    a = p.parse_args(argv)
    if a.restart < 1:
        raise asphalt_io.InputError(f"--restart {a.restart}: the steps between restart files must be 1 or more")
    if os.path.exists(a.lmp):          # the run starts in examples/SCENE
        a.lmp = os.path.abspath(a.lmp)
    elif not shutil.which(a.lmp.split()[0]):
        raise asphalt_io.InputError(f"--lmp {a.lmp}: no such program (the path of lmp, e.g. build/lmp)")
    if not os.path.exists(a.sample):
        raise asphalt_io.InputError(f"--sample {a.sample}: no such file (make one with tools/make_sample.py)")
    if not os.path.isfile(os.path.join(ROOT, "examples", a.scene, f"in.{a.scene}")):
        raise asphalt_io.InputError(f"--scene {a.scene}: no examples/{a.scene}/in.{a.scene}")
    names = [n for n, _ in a.var]
    for n in ("sample", "prefix", "restart", "resume"):
        if n in names:
            raise asphalt_io.InputError(f"-var {n}: set by run_deck.py itself (use --{n} or leave it out)")
    return asphalt_io.run_deck(a.lmp, a.scene, a.sample, a.prefix, dict(a.var), restart=a.restart,
                               keep_restarts=a.keep_restarts, root=ROOT)


if __name__ == "__main__":
    sys.exit(asphalt_io.main(main))
