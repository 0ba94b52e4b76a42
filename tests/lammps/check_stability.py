"""tools/stability_suite.py on a small generated sample: every extreme case ends as
expected (runs and stays finite, or is refused with its message)."""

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
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "make_sample.py"), "--width", "0.06",
                    "--height", "0.025", "--seed", "1", "--out", sample, "--quiet", "--lmp", lmp],
                   check=True, capture_output=True)
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "stability_suite.py"), "--sample", sample,
                        "--lmp", args.lmp, "--steps", "2000"], text=True)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    sys.exit(r.returncode)
