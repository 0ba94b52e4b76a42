"""The seed's scene decks (examples/confined, examples/unconfined) as a user runs them:
on a small generated sample, serial and with mpirun -np 2.  Checks that the run does
what the rig and the law promise (the wheel carries the load, the rut grows, the walls
push back in the confined test, nothing fails to converge) and that 2 ranks give the
same rut-depth history."""

import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import asphalt_io
import lmptest

ROOT = os.path.abspath(os.path.join(lmptest.HERE, "..", ".."))


# the weight in a scene's log: -var fused yes (the default) adds it in the damping fix
GRAVITY = r"^fix damp all damping/cundall/asphalt \S+ \S+ integrate disc gravity ([0-9][0-9.eE+-]*) 0 -1 0"

def run_deck(args, scene, work, np, sample, prefix, time="0.02", extra=(), defaults=False):
    """The scene's deck; real masses and dt = 1e-6 s unless extra sets mscale, dt, or
    defaults asks for the deck's own: the tests here count steps (rows every 1000,
    restarts every 5000)."""
    deck_dir = os.path.join(ROOT, "examples", scene)
    given = extra[0::2]
    if not defaults:
        extra = tuple(extra) + (() if "mscale" in given else ("-var", "mscale", "1")) + \
            (() if "dt" in given or "dtfrac" in given else ("-var", "dt", "1e-6"))
    cmd = [] if np == 1 else lmptest.mpi_prefix(args.mpiexec, np)
    cmd += [*lmptest.shlex.split(args.lmp), "-in", f"in.{scene}", "-var", "sample", sample,
            "-var", "time", time, "-var", "prefix", os.path.join(work, prefix),
            "-log", os.path.join(work, prefix + ".log"), "-screen", "none", "-nocite", *extra]
    r = subprocess.run(cmd, cwd=deck_dir, capture_output=True, text=True, timeout=900)
    if r.returncode != 0:
        sys.stdout.write(r.stdout[-3000:] + r.stderr[-3000:])
        raise SystemExit(f"FAILED: {' '.join(cmd)}")
    return asphalt_io.read_table(os.path.join(work, prefix + ".rut.dat"), arrays=False)


def make_sample(args, work):
    sample = os.path.join(work, "sample.data")
    lmp = lmptest.shlex.split(args.lmp)[0]
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "make_sample.py"), "--width", "0.06",
                    "--height", "0.025", "--seed", "3", "--out", sample, "--quiet", "--lmp", lmp],
                   check=True, capture_output=True)
    return sample


def resume(args, c):
    """A run stopped after 12 000 steps and resumed from its restart file at 10 000
    (-var resume yes) continues the same run: the same rows, none missing or twice, the
    same values as the run that was not interrupted."""
    work = tempfile.mkdtemp(prefix="asphalt-scene-resume-")
    sample = make_sample(args, work)
    a = run_deck(args, "confined", work, 1, sample, "whole", time="0.02")
    run_deck(args, "confined", work, 1, sample, "parts", time="0.012", extra=("-var", "restart", "5000"))
    b = run_deck(args, "confined", work, 1, sample, "parts", time="0.02",
                 extra=("-var", "restart", "5000", "-var", "resume", "yes"))
    c.true(f"the same steps, none missing or twice ({len(b['step'])} rows)", b["step"] == a["step"])
    # The resumed run equals the uninterrupted one to round-off.  Last-bit differences (the
    # force sums' order after read_restart re-sorts the atoms) are then amplified by the
    # sample's dynamics (under its weight, with the damping's sign switches; 1e-9 without
    # the weight): measured over the first 2000 steps after the resume, below 1e-9 of the
    # range with LAMMPS 2021 and up to 1e-7 with 2025; 1e-5 of a wall force's range 8000
    # steps later.  So: within 1e-6 over the first 2000 steps (where a lost history would
    # show at once), and within 1e-3 to the end.
    for k in ("rut_contact", "wheel_force", "wall_left", "wall_right", "intact", "damaged_ve"):
        scale = max(abs(x) for x in a[k]) or 1.0
        near = [abs(x - y) for s, x, y in zip(a["step"], a[k], b[k]) if s <= 12000]
        worst = max(abs(x - y) for x, y in zip(a[k], b[k]))
        c.true(f"resumed {k} as uninterrupted, first 2000 steps ({max(near):.3g} of {scale:.3g})",
               max(near) <= 1e-6 * scale)
        c.true(f"resumed {k} as uninterrupted, to the end ({worst:.3g} of {scale:.3g})", worst <= 1e-3 * scale)
    c.true("the resumed part moved on", b["rut_contact"][-1] > b["rut_contact"][len(b["step"]) // 2])
    # -var time is where a resumed run ends: a time before its restart file's is refused
    # with a message (LAMMPS alone would say 'Invalid run command upto value')
    cmd = [*lmptest.shlex.split(args.lmp), "-in", "in.confined", "-var", "sample", sample, "-var", "time", "0.005",
           "-var", "prefix", os.path.join(work, "parts"), "-var", "resume", "yes", "-var", "mscale", "1",
           "-log", "none", "-nocite"]
    r = subprocess.run(cmd, cwd=os.path.join(ROOT, "examples", "confined"), capture_output=True, text=True, timeout=300)
    c.true(f"a resumed run to a time before its restart file's is refused ({r.stdout.strip()[-200:]})",
           r.returncode != 0 and "ERROR: -var time 0.005 is before the time of the restart file" in r.stdout
           and "Invalid run" not in r.stdout)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def dtfrac(args, c):
    """-var dtfrac 0.5: the time step is half the packing's critical estimate at this
    density scaling (a run of 0 steps measures it), and the run equals one given that
    time step directly."""
    work = tempfile.mkdtemp(prefix="asphalt-scene-dtfrac-")
    sample = make_sample(args, work)
    a = run_deck(args, "confined", work, 1, sample, "frac", time="0.004",
                 extra=("-var", "every", "20", "-var", "dt", "0", "-var", "dtfrac", "0.5", "-var", "mscale", "100"))
    with open(os.path.join(work, "frac.log")) as f:
        log = f.read()
    m = re.search(r"^time step: 0.5 x the critical estimate (\S+) s = (\S+) s", log, re.M)
    c.true("the deck prints the time step it chose", m is not None)
    crit = re.search(r"the packing is stable below (\S+)", log)
    if m and crit:
        c.close("dt = 0.5 x the critical estimate the pair printed", float(m.group(2)), 0.5 * float(crit.group(1)),
                rtol=1e-5)
        b = run_deck(args, "confined", work, 1, sample, "given", time="0.004",
                     extra=("-var", "every", "20", "-var", "dt", m.group(2), "-var", "mscale", "100"))
        diff = [k for k in a if k != "cpu" and a[k] != b[k]]
        same = not diff
        c.true(f"the same run as with that time step given (differ: {diff})", same and len(a["t"]) == len(b["t"]) > 5)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def defaults(args, c):
    """The decks' defaults (docs/accuracy.md: density scaling 1000, dt = 0.5 x the critical
    estimate): 0.5 s of loading carry the load, the rut grows, and the end-of-run line
    gives the study's error for these settings."""
    work = tempfile.mkdtemp(prefix="asphalt-scene-defaults-")
    sample = make_sample(args, work)
    d = run_deck(args, "confined", work, 1, sample, "def", time="0.5", extra=("-var", "every", "500"), defaults=True)
    with open(os.path.join(work, "def.log")) as f:
        log = f.read()
    c.true("density scaling 1000 and half the critical estimate",
           "time step: 0.5 x the critical estimate" in log and "density scaling 1000" in log)
    c.close("the wheel carries the 700 N/m load", d["wheel_force"][-1], 700.0, rtol=0.01)
    c.true("the rut grows", d["rut_contact"][-1] > d["rut_contact"][len(d["t"]) // 2] > 0)
    c.true("the expected error of the study is printed",
           re.search(r"^expected error .*: rut depth since first contact within \S+ % of the reference run", log, re.M) is not None)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def stop_rut(args, c):
    """-var stop_rut D ends the run at the first output with a rut depth above D, and the
    deck goes on to its end-of-run report."""
    work = tempfile.mkdtemp(prefix="asphalt-scene-stop-")
    sample = make_sample(args, work)
    d = run_deck(args, "unconfined", work, 1, sample, "stop", time="0.05",
                 extra=("-var", "stop_rut", "2e-5", "-var", "every", "500"))
    with open(os.path.join(work, "stop.log")) as f:
        log = f.read()
    c.true(f"stopped before the end ({d['t'][-1]:g} s of 0.05 s)", d["t"][-1] < 0.045)
    c.true("at the first row above the rut depth", d["rut_contact"][-1] > 2e-5 >= d["rut_contact"][-2])
    c.true("the deck went on to its end", "wheel-tracking run done" in log and "expected error" in log)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def lost(args, c):
    """A free disk above the sample beside the wheel, moving up at 5 m/s (in a long run a
    free disk kicked off the top by the load take-up drifts away in the same way), leaves
    the box: the run goes on without it, the disks column counts it, and the end of the
    run says so."""
    work = tempfile.mkdtemp(prefix="asphalt-scene-lost-")
    sample = make_sample(args, work)
    # one more disk, free, above the sample beside the wheel's footprint, moving up
    lines = open(sample).read().splitlines()
    i = lines.index(next(l for l in lines if l.startswith("Atoms")))
    rows = [l.split() for l in lines[i + 1:] if len(l.split()) >= 7]
    n = len(rows)
    W = max(float(r[4]) + 0.5 * float(r[2]) for r in rows)
    top = max(float(r[5]) + 0.5 * float(r[2]) for r in rows)
    R = 1.1e-3
    extra = f"{n + 1} 1 {2 * R!r} {3 * 2650.0 / (4 * R)!r} {0.5 * W + 0.025 + 2 * R!r} {top + 3 * R!r} 0"
    lines[i + 1 + next(k for k, l in enumerate(lines[i + 1:]) if len(l.split()) >= 7) + n - 1] += "\n" + extra
    # (the data file's box is the mould: let it reach above the free disk)
    lines = [f"0 {top + 6 * R!r} ylo yhi" if l.endswith("ylo yhi") else l for l in lines]
    text = "\n".join(lines).replace(f"{n} atoms", f"{n + 1} atoms", 1)
    text += "\nVelocities\n\n" + "\n".join(f"{k} 0 {5.0 if k == n + 1 else 0.0} 0 0 0 0" for k in range(1, n + 2)) + "\n"
    with open(sample, "w") as f:
        f.write(text)
    d = run_deck(args, "confined", work, 1, sample, "lost", time="0.02", extra=("-var", "every", "500"))
    n += 1
    with open(os.path.join(work, "lost.log")) as f:
        log = f.read()
    c.true(f"the run reached its end ({d['t'][-1]:g} s)", d["t"][-1] > 0.0195)
    c.true(f"disks: {int(d['disks'][0])} at the start, {int(d['disks'][-1])} at the end",
           d["disks"][0] == n and d["disks"][-1] == n - 1)
    c.true("the end of the run says one disk left", "NOTE: 1 disk(s) left the box and were dropped" in log)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def frames(args, c):
    """-var frames F: F + 1 dump frames, at steps k * floor(steps / F); without it (and
    without -var dump) no dump."""
    work = tempfile.mkdtemp(prefix="asphalt-scene-frames-")
    sample = make_sample(args, work)
    run_deck(args, "confined", work, 1, sample, "fr", time="0.005", extra=("-var", "frames", "4"))

    for dump in ("fr.atoms.dump", "fr.bonds.dump"):
        got = [f.step for f in asphalt_io.read_dump(os.path.join(work, dump), arrays=False)]
        c.true(f"{dump}: frames at steps 0, 1250, ..., 5000 ({got})", got == [0, 1250, 2500, 3750, 5000])
    run_deck(args, "confined", work, 1, sample, "none", time="0.001")
    c.true("no dump by default", not os.path.exists(os.path.join(work, "none.atoms.dump")))
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def weight(sample, rho=2650.0, g=9.81):
    """The sample's real weight per metre of thickness (disks: pi r^2 rho g)."""
    return sum(math.pi * (0.5 * a[2]) ** 2 * rho * g for a in asphalt_io.read_data(sample).atoms)


def gravity(args, c):
    """Gravity is on by default, the real weight at any density scaling, with cyclic and
    static loading alike: while the load is off, the plate carries the sample's weight (it
    stays on the plate); -var gravity 0 turns it off."""
    work = tempfile.mkdtemp(prefix="asphalt-scene-gravity-")
    sample = make_sample(args, work)
    W = weight(sample)
    d = run_deck(args, "unconfined", work, 1, sample, "cyc", time="0.6",
                 extra=("-var", "loading", "cyclic", "-var", "mscale", "10", "-var", "dt", "0", "-var", "every", "200"))
    with open(os.path.join(work, "cyc.log")) as f:
        log = f.read()
    # (the damping fix adds the weight in its walk: -var fused yes, the decks' default)
    m = re.search(GRAVITY, log, re.M)
    c.true("cyclic: gravity g / mscale on the scaled masses", m is not None and abs(float(m.group(1)) - 0.981) < 1e-9)
    rest = [p for t, p in zip(d["t"], d["plate"]) if 0.3 <= t <= 0.6]
    mean = sum(rest) / max(1, len(rest))
    c.close(f"cyclic, load off: the plate carries the real weight ({len(rest)} rows)", mean, W, rtol=0.05)
    c.true("cyclic, load off: the sample stays on the plate", len(rest) > 10 and min(rest) > 0.5 * W)
    c.true("the wheel carried the pulse", max(d["wheel_force"]) > 0.9 * 700.0)
    run_deck(args, "unconfined", work, 1, sample, "stat", time="0.001")
    with open(os.path.join(work, "stat.log")) as f:
        m = re.search(GRAVITY, f.read(), re.M)
    c.true("static: gravity 9.81 by default (real masses here)", m is not None and abs(float(m.group(1)) - 9.81) < 1e-12)
    run_deck(args, "unconfined", work, 1, sample, "off", time="0.001",
             extra=("-var", "loading", "cyclic", "-var", "gravity", "0", "-var", "mscale", "1000"))
    run_deck(args, "unconfined", work, 1, sample, "statoff", time="0.001", extra=("-var", "gravity", "0"))
    for prefix in ("stat", "off", "statoff"):
        with open(os.path.join(work, prefix + ".log")) as f:
            text = f.read()
        if prefix != "stat":
            c.true(f"{prefix}: no gravity", re.search(r"^fix grav ", text, re.M) is None)
        # the default density scaling (1000) is too large for cyclic loading: the deck says so
        c.true(f"{prefix}: the cyclic warning only with cyclic loading at mscale > 100",
               (re.search(r"^WARNING: cyclic loading with density scaling 1000", text, re.M) is not None)
               == (prefix == "off"))
    c.true("cyc: no warning at mscale 10", re.search(r"^WARNING: cyclic loading", log, re.M) is None)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def scene(args, c, name):
    work = tempfile.mkdtemp(prefix=f"asphalt-scene-{name}-")
    sample = make_sample(args, work)
    s = run_deck(args, name, work, 1, sample, "serial")
    p = run_deck(args, name, work, 2, sample, "np2")
    c.true(f"rows written ({len(s['t'])})", len(s["t"]) >= 20 and len(s["t"]) == len(p["t"]))
    c.close("the wheel carries the 700 N/m load", s["wheel_force"][-1], 700.0, rtol=0.01)
    c.true("the rut grows", s["rut_contact"][-1] > s["rut_contact"][len(s["t"]) // 2] > 0)
    c.true("no return failed to converge", max(s["nonconverged"]) == 0)
    c.true("bonds were made", s["intact"][0] > 300)
    if name == "confined":
        c.true("both walls push back", -s["wall_left"][-1] > 1.0 and s["wall_right"][-1] > 1.0)
    else:
        c.true("no wall forces without walls", max(map(abs, s["wall_left"] + s["wall_right"])) == 0.0)
    scale = max(abs(x) for x in s["rut_contact"])
    worst = max(abs(a - b) for a, b in zip(s["rut_contact"], p["rut_contact"]))
    # round-off (summation order across ranks) grows: slowly in the confined mould, faster
    # on the free sides of the unconfined sample, where contacts switch between sticking
    # and sliding (measured: equal to 9 digits at 3 ms, 2e-4 relative after 20 ms); with
    # the sample's weight on (issue 17) the confined one differs by 1e-6 after 20 ms
    tol = 1e-5 if name == "confined" else 1e-3
    c.true(f"2 ranks: the same rut-depth history ({worst:.3g} m of {scale:.3g} m, tolerance {tol:g})",
           worst <= tol * scale)
    c.true("2 ranks: the same bond counts", s["intact"] == p["intact"] and s["broken"] == p["broken"])

    def bounds(prefix):
        with open(os.path.join(work, prefix + ".log")) as f:
            return [l for l in f if "the packing is stable below" in l]
    b1, b2 = bounds("serial"), bounds("np2")
    c.true(f"2 ranks: the same stability bounds of the packing ({b1[:1]} vs {b2[:1]})", b1 and b1 == b2)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def diagnostics(args, c):
    """The diagnostics of rut.dat (issue 20: touching aggregate-aggregate pairs, all touching
    pairs that are not intact bonds, the mean D_ve and D_ep of the intact bonds; compute
    vepd/bonds 29, 38, 36, 37) against the same quantities counted from the contacts of
    bonds.dump (compute vepd/local) at the same steps, serial and on 2 ranks (a pair counts
    once across ranks).  An unconfined run at 3000 N/m, so that bonds yield and break."""
    work = tempfile.mkdtemp(prefix="asphalt-scene-diag-")
    sample = make_sample(args, work)
    extra = ("-var", "mscale", "1e4", "-var", "dt", "0", "-var", "load", "3000", "-var", "every", "5000",
             "-var", "dump", "5000")
    runs = {}
    for np in (1, 2):
        rows = run_deck(args, "unconfined", work, np, sample, f"np{np}", time="4", extra=extra)
        frames = {f.step: f for f in asphalt_io.read_dump(os.path.join(work, f"np{np}.bonds.dump"))}
        runs[np] = rows
        worst, compared, damaged = 0.0, 0, False
        for k, step in enumerate(rows["step"]):
            f = frames.get(int(step))
            if f is None:
                continue
            cat, bonded = f.columns.index("c_vl[3]"), f.columns.index("c_vl[4]")
            dve, dep = f.columns.index("c_vl[7]"), f.columns.index("c_vl[8]")
            unb = [r for r in f.rows if r[bonded] == 0]
            bonds = [r for r in f.rows if r[bonded] == 1]
            mean = lambda col: sum(r[col] for r in bonds) / len(bonds)
            c.true(f"{np} rank(s), step {int(step)}: touching aggregate-aggregate pairs {rows['aa_touching'][k]:g} "
                   f"= the dump's {sum(1 for r in unb if r[cat] == 1)}",
                   rows["aa_touching"][k] == sum(1 for r in unb if r[cat] == 1))
            c.true(f"{np} rank(s), step {int(step)}: touching pairs that are not bonds {rows['touching'][k]:g} "
                   f"= the dump's {len(unb)}", rows["touching"][k] == len(unb))
            for name, col in (("mean_dve", dve), ("mean_dep", dep)):
                worst = max(worst, abs(rows[name][k] - mean(col)) / max(mean(col), 1e-12))
            damaged = damaged or rows["mean_dep"][k] > 0.05
            compared += 1
        c.true(f"{np} rank(s): the mean D_ve and D_ep equal the dump's means over its intact bonds (largest "
               f"relative difference {worst:.2g} over {compared} steps; rut.dat prints 7 digits)",
               compared >= 4 and worst < 1e-5)
        c.true(f"{np} rank(s): the bonds yield (mean D_ep {rows['mean_dep'][-1]:.3g} > 0.05) and break "
               f"({rows['broken'][-1]:g} > 0)", damaged and rows["broken"][-1] > 0)
    c.true("2 ranks: the same touching counts as serial",
           runs[1]["aa_touching"] == runs[2]["aa_touching"] and runs[1]["touching"] == runs[2]["touching"])
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def outline(args, c):
    """fix wheel/track's bulge outputs (the lateral deformation over the sample's height,
    issue 20) against the same measurement made here from the atoms dump: the first run
    finds the full-load step S, the second (the same run, deterministic) dumps every S
    steps, so that a frame holds the reference; unconfined at 3000 N/m, serial and 2 ranks."""
    work = tempfile.mkdtemp(prefix="asphalt-scene-outline-")
    sample = make_sample(args, work)
    base = ("-var", "mscale", "1e4", "-var", "dt", "0", "-var", "load", "3000")
    run_deck(args, "unconfined", work, 1, sample, "probe", time="0.05", extra=base)
    with open(os.path.join(work, "probe.log")) as f:
        m = re.search(r"full load: .* at step (\d+) ", f.read())
    c.true("the probe run reports its full-load step", m is not None)
    S = int(m.group(1))
    for np in (1, 2):
        rows = run_deck(args, "unconfined", work, np, sample, f"np{np}", time="3",
                        extra=base + ("-var", "every", str(S), "-var", "dump", str(S)))
        frames = {f.step: f for f in asphalt_io.read_dump(os.path.join(work, f"np{np}.atoms.dump"))}
        rig = asphalt_io.read_rig(os.path.join(work, f"np{np}.rig.dat"))
        first = rig[min(rig)]
        # the bins span the plate (its top at set-up) to the sample's top at set-up
        y0 = first["plate_y"]
        f0 = frames[0]
        cy, cr = f0.columns.index("y"), f0.columns.index("radius")
        y1 = max(r[cy] + r[cr] for r in f0.rows)
        # the bins, then the gauges' band (its chords count for the gap): half-way, 2 mm
        h = (y1 - y0) / 10
        bands = [(y0 + k * h, y0 + (k + 1) * h, 0.0) for k in range(10)]
        gy = y0 + 0.5 * (y1 - y0)
        bands.append((gy, gy, 0.002))
        cx = f0.columns.index("x")
        xc = 0.5 * (min(r[cx] - r[cr] for r in f0.rows) + max(r[cx] + r[cr] for r in f0.rows))
        profile = lambda frame: lmptest.outline_edges(frame, bands, xc)    # noqa: E731
        ref = profile(frames[S])
        worst, compared, largest, gauge_worst = 0.0, 0, 0.0, 0.0
        for k, step in enumerate(rows["step"]):
            if int(step) <= S or int(step) not in frames:
                continue
            now = profile(frames[int(step)])
            # the gauges: the band's outline since the full load (lateral_left/right)
            gauge_worst = max(gauge_worst, abs(rows["lateral_left"][k] - (ref[10][0] - now[10][0])),
                              abs(rows["lateral_right"][k] - (now[10][1] - ref[10][1])))
            for side, name in ((0, "left"), (1, "right")):
                moves = [(ref[b][0] - now[b][0]) if side == 0 else (now[b][1] - ref[b][1])
                         for b in range(10) if ref[b][side] is not None and now[b][side] is not None]
                want = {"bulge_" + name: max(moves), "bulge_mean_" + name: sum(moves) / len(moves)}
                for col, v in want.items():
                    worst = max(worst, abs(rows[col][k] - v))
                largest = max(largest, want["bulge_" + name])
            compared += 1
        c.true(f"{np} rank(s): bulge_left/right and their means equal the dump's outline over 10 bins "
               f"(largest difference {worst:.2g} m over {compared} rows; the dump prints 10 digits)",
               compared >= 5 and worst < 1e-9)
        c.true(f"{np} rank(s): a side moves out (largest bulge {1e3 * largest:.3f} mm > 0.01 mm)", largest > 1e-5)
        c.true(f"{np} rank(s): the gauges equal the dump's outline in their band by the same rule (largest "
               f"difference {gauge_worst:.2g} m)", compared >= 5 and gauge_worst < 1e-9)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


CASES = {"resume": resume, "dtfrac": dtfrac, "defaults": defaults, "stop_rut": stop_rut, "lost": lost,
         "frames": frames, "gravity": gravity, "diagnostics": diagnostics,
         "outline": outline}

if __name__ == "__main__":
    args = lmptest.parse_args()
    c = lmptest.Checker(f"scene.{args.case}")
    if args.case in CASES:
        CASES[args.case](args, c)
    else:
        scene(args, c, args.case)    # a scene deck: confined, unconfined, ...
    c.finish()
