"""tools/stability_suite.py on a small generated sample: every extreme case ends as
expected (runs and stays finite, or is refused with its message).  Case suite: the 2D
confined test on a 60 x 25 mm sample; case suite_3d: the 3D test (the rolling wheel) on a
20 x 15 x 20 mm slab of spheres."""

import os
import shutil
import subprocess
import sys
import tempfile

import lmptest

ROOT = os.path.abspath(os.path.join(lmptest.HERE, "..", ".."))

if __name__ == "__main__":
    args = lmptest.parse_args()
    work = tempfile.mkdtemp(prefix="asphalt-stability-")
    lmp = lmptest.shlex.split(args.lmp)[0]
    sample = os.path.join(work, "sample.data")
    three = args.case == "suite_3d"
    size = (["--dim", "3", "--width", "0.02", "--height", "0.015", "--depth", "0.02", "--porosity", "0.35"] if three
            else ["--width", "0.06", "--height", "0.025"])
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "make_sample.py"), *size, "--seed", "1", "--out",
                    sample, "--quiet", "--lmp", lmp], check=True, capture_output=True)
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "stability_suite.py"), "--sample", sample,
                        "--lmp", args.lmp, "--steps", "2000"] + (["--dim", "3"] if three else []), text=True)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    sys.exit(r.returncode)
