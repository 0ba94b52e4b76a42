#!/usr/bin/env python3
"""Drop what a run wrote at and after a timestep, so that a run resumed from a restart
file at that step appends without duplicates (the resumed run writes that step again):
the rows of `fix print` tables (the step is the first column; comment lines are kept)
and the frames of LAMMPS text dumps (custom and local).  examples/common/wheel_tracking.in
calls it when it resumes (-var resume yes):

  trim_rows.py --step STEP [--table FILE ...] [--dump FILE ...] [--log FILE] [--out FILE]
  trim_rows.py FILE STEP                      (one table; the older form)

A path may be given as env:NAME[suffix] (asphalt_io.path_arg: how the deck passes paths
that may hold spaces).

--log FILE: the run's own log, which the resumed run appends to: if it lacks the first
part (LAMMPS empties the file it is given with -log when it starts), say so.  --out FILE:
write the report as LAMMPS print commands to FILE, which the deck includes (LAMMPS then
prints it to the screen and the log in order with its own buffered output), instead of
to stdout.  A file that does not exist is left alone (nothing written yet)."""

import argparse
import os
import sys

import asphalt_io


def trim_table(path, step):
    with open(path) as f:
        lines = f.readlines()
    keep = [l for l in lines if l.startswith("#") or not l.strip() or float(l.split()[0]) < step]
    return lines, keep, f"kept {len(keep)} of {len(lines)} lines (rows before step {step:g})"


def dump_frames(lines):
    """The frames of a text dump as lists of lines, with their steps (a frame starts at
    ITEM: TIME, written before ITEM: TIMESTEP with dump_modify time yes, or at ITEM: TIMESTEP)."""
    frames, cur, have_step, step = [], [], False, None
    for k, line in enumerate(lines):
        timestep = line.startswith("ITEM: TIMESTEP")
        if (line.startswith("ITEM: TIME") and not timestep and cur) or (timestep and have_step):
            frames.append((step, cur))
            cur, have_step, step = [], False, None
        if timestep:
            have_step = True
            step = int(lines[k + 1].split()[0]) if k + 1 < len(lines) and lines[k + 1].split() else None
        cur.append(line)
    if cur:
        frames.append((step, cur))
    return frames


def trim_dump(path, step):
    with open(path) as f:
        lines = f.readlines()
    frames = dump_frames(lines)
    kept = [fr for s, fr in frames if s is not None and s < step]
    keep = [l for fr in kept for l in fr]
    return lines, keep, f"kept {len(kept)} of {len(frames)} frames (before step {step:g})"


def first_part_missing(path):
    """The deck's log of a fresh run has its 'time step' line; an emptied one has not."""
    if not os.path.exists(path):
        return f"{path} does not exist"
    with open(path, errors="replace") as f:
        text = f.read()
    if "wheel-tracking run" in text or text.count("\ntime step: ") or text.startswith("time step: "):
        return ""
    return f"{path} holds no earlier part"


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) == 2 and not argv[0].startswith("-"):
        argv = ["--table", argv[0], "--step", argv[1]]
    p = argparse.ArgumentParser(prog="trim_rows.py")
    p.add_argument("--step", type=float, required=True)
    p.add_argument("--table", action="append", default=[], type=asphalt_io.path_arg)
    p.add_argument("--dump", action="append", default=[], type=asphalt_io.path_arg)
    p.add_argument("--log", default=None, type=asphalt_io.path_arg)
    p.add_argument("--out", default=None, type=asphalt_io.path_arg)
    a = p.parse_args(argv)
    if a.out and not os.path.isdir(os.path.dirname(os.path.abspath(a.out))):
        sys.exit(f"trim_rows.py: --out {a.out}: the output folder {os.path.dirname(os.path.abspath(a.out))} "
                 f"does not exist")
    report = []
    for kind, paths in (("table", a.table), ("dump", a.dump)):
        for path in paths:
            if not os.path.exists(path):
                continue
            lines, keep, what = (trim_table if kind == "table" else trim_dump)(path, a.step)
            if keep != lines:
                tmp = path + ".trim"
                with open(tmp, "w") as f:
                    f.writelines(keep)
                os.replace(tmp, path)
            report.append(f"trim_rows.py: {path}: {what}")
    if a.log:
        missing = first_part_missing(a.log)
        if missing:
            report.append(f"WARNING: {missing}: the log of the run before this resumed part is lost (LAMMPS empties "
                          f"the file named by -log when it starts: launch a resumed run with -log none or another "
                          f"name; the deck appends to {a.log} itself)")
    if not a.out:
        print("\n".join(report))
    else:
        with open(a.out, "w") as f:
            # as expected_error.py --out: no quote of either kind, no $ inside
            for line in report:
                f.write('print "' + line.replace('"', "`").replace("'", "`").replace("$", "") + '"\n')
    return 0


if __name__ == "__main__":
    sys.exit(main())
