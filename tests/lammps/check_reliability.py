"""Issue 15 "Nothing silent": the scene decks and styles on the regression sample
(tests/lammps/regression/sample_60x25_s1.data): what used to go wrong without a word
either works or stops with a message that says why (docs/input-checks.md)."""

import os
import shutil
import subprocess
import sys
import tempfile

import asphalt_io
import lmptest

ROOT = os.path.abspath(os.path.join(lmptest.HERE, "..", ".."))
SAMPLE = os.path.join(lmptest.HERE, "regression", "sample_60x25_s1.data")


def scene(args, work, prefix, *extra, scene="confined", np=1, time="0.002", stdout=None, check=True):
    """examples/<scene>/in.<scene> on the regression sample; stdout to a file (as a user's
    `lmp ... > out.txt`, where LAMMPS buffers its screen output) or captured."""
    cmd = [] if np == 1 else lmptest.mpi_prefix(args.mpiexec, np)
    cmd += [*lmptest.shlex.split(args.lmp), "-in", f"in.{scene}", "-var", "sample", SAMPLE, "-var", "time", time,
            "-var", "prefix", os.path.join(work, prefix), "-log", os.path.join(work, prefix + ".log"), "-nocite",
            *extra]
    deck_dir = os.path.join(ROOT, "examples", scene)
    if stdout:
        with open(stdout, "w") as out:
            r = subprocess.run(cmd, cwd=deck_dir, stdout=out, stderr=subprocess.STDOUT, text=True, timeout=900)
        r.stdout = open(stdout).read()
    else:
        r = subprocess.run(cmd, cwd=deck_dir, capture_output=True, text=True, timeout=900)
        r.stdout += r.stderr
    if check and r.returncode != 0:
        sys.stdout.write(r.stdout[-3000:])
        raise SystemExit(f"FAILED: {' '.join(cmd)}")
    return r


def report_order(args, c):
    """Item 10: with stdout a file, the end-of-run report is one line of its own, once, in
    order (after the run, before the closing line); it used to be printed twice, once by
    the tool itself ahead of LAMMPS's buffered output ("Setexpected error ...")."""
    work = tempfile.mkdtemp(prefix="asphalt-rel-report-")
    r = scene(args, work, "out", stdout=os.path.join(work, "screen.txt"))
    lines = r.stdout.splitlines()
    hits = [k for k, l in enumerate(lines) if "expected error (docs/accuracy.md)" in l]
    c.true(f"the report is on the screen once ({len(hits)})", len(hits) == 1)
    c.true("on a line of its own", all(lines[k].startswith("expected error") for k in hits))
    done = [k for k, l in enumerate(lines) if l.startswith("wheel-tracking run done")]
    loop = [k for k, l in enumerate(lines) if l.startswith("Loop time")]
    c.true("after the run's last output, before the closing line",
           len(hits) == 1 and len(done) == 1 and loop and loop[-1] < hits[0] < done[0])
    log = open(os.path.join(work, "out.log")).read().splitlines()
    c.true("and once in the log", sum(l.startswith("expected error") for l in log) == 1)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def renumber(args, c):
    """Item 1: after delete_atoms ... compress yes and after reset_atom_ids (the IDs of the
    atoms change), the intact bonds and every atom's force and torque equal those after
    delete_atoms ... compress no (atoms matched by position); serial and 2 ranks.  It used to
    leave 6-7 of 436 bonds, without a word."""
    work = tempfile.mkdtemp(prefix="asphalt-rel-renumber-")
    res = {}
    for mode, np in (("no", 1), ("yes", 1), ("reset", 1), ("yes", 2)):
        r = lmptest.Run(args, "in.renumber", np=np, workdir=work,
                        variables={"mode": mode, "out": f"{mode}_{np}", "sample": SAMPLE,
                                   "potdir": os.path.join(ROOT, "potentials")}).require_ok()
        line = [l for l in r.stdout.splitlines() if l.startswith("renumber:")][-1].split()
        frame = asphalt_io.last_frame(os.path.join(work, f"{mode}_{np}.dump"), arrays=False).by_name()
        atoms = {(round(x, 12), round(y, 12)): (fx, fy, tq)
                 for x, y, fx, fy, tq in zip(frame["x"], frame["y"], frame["fx"], frame["fy"], frame["tqz"])}
        res[(mode, np)] = (int(line[2]), int(line[6]), atoms, r.stdout)
    ref_intact, ref_atoms, ref = res[("no", 1)][0], res[("no", 1)][1], res[("no", 1)][2]
    c.true(f"compress no: the bonds outside the hole stay ({ref_intact} intact)", ref_intact > 400)
    fscale = max(max(abs(v) for v in f) for f in ref.values())
    for key in (("yes", 1), ("reset", 1), ("yes", 2)):
        intact, natoms, atoms, out = res[key]
        c.true(f"{key}: the same intact bonds ({intact} vs {ref_intact})", intact == ref_intact)
        c.true(f"{key}: the same atoms, matched by position", natoms == ref_atoms and set(atoms) == set(ref))
        worst = max((max(abs(a - b) for a, b in zip(atoms[p], ref[p])) for p in ref if p in atoms), default=1e9)
        c.true(f"{key}: every force and torque as with compress no ({worst:.3g} of {fscale:.3g})",
               worst <= 1e-9 * fscale)
        c.true(f"{key}: the log says the bonds followed the new IDs", "their bonds and contacts follow them" in out)
    # the five highest IDs deleted (compress no), then given again to five new disks far
    # away: they must not take the deleted disks' bonds and contacts (fix neigh/history
    # keeps partners by ID)
    for mode in ("top", "topnew"):
        r = lmptest.Run(args, "in.renumber", workdir=work,
                        variables={"mode": mode, "out": mode, "sample": SAMPLE,
                                   "potdir": os.path.join(ROOT, "potentials")}).require_ok()
        line = [l for l in r.stdout.splitlines() if l.startswith("renumber:")][-1].split()
        frame = asphalt_io.last_frame(os.path.join(work, f"{mode}.dump"), arrays=False).by_name()
        res[mode] = (int(line[2]), int(line[6]), frame)
    c.true(f"top: bonds left after deleting the five highest IDs ({res['top'][0]})", 0 < res["top"][0] < ref_intact + 50)
    c.true(f"topnew: the new disks with the reused IDs have no bond ({res['topnew'][0]} intact, {res['top'][0]} "
           f"without them)", res["topnew"][0] == res["top"][0])
    fr = res["topnew"][2]
    far = [abs(fx) + abs(fy) for x, fx, fy in zip(fr["x"], fr["fx"], fr["fy"]) if x > 0.12]
    c.true(f"topnew: the five new disks feel no force ({len(far)} found, largest {max(far, default=-1):.3g} N)",
           len(far) == 5 and max(far) == 0.0)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


CASES = {"report_order": report_order, "renumber": renumber}

if __name__ == "__main__":
    args = lmptest.parse_args()
    c = lmptest.Checker(f"reliability.{args.case}")
    CASES[args.case](args, c)
    c.finish()
