#!/usr/bin/env python3
"""Drop the rows of a `fix print` table at and after a timestep, so that a run resumed
from a restart file at that step appends without duplicated rows (the resumed run prints
that step again).  Comment lines are kept.  The step is the first column.
  trim_rows.py FILE STEP"""

import os
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: trim_rows.py FILE STEP")
    path, step = sys.argv[1], float(sys.argv[2])
    if not os.path.exists(path):
        return    # nothing written yet
    with open(path) as f:
        lines = f.readlines()
    keep = [l for l in lines if l.startswith("#") or not l.strip() or float(l.split()[0]) < step]
    tmp = path + ".trim"
    with open(tmp, "w") as f:
        f.writelines(keep)
    os.replace(tmp, path)
    print(f"trim_rows.py: {path}: kept {len(keep)} of {len(lines)} lines (rows before step {step:g})")


if __name__ == "__main__":
    main()
