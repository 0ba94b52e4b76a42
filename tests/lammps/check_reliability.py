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


def scene(args, work, prefix, *extra, scene="confined", np=1, time="0.002", stdout=None, check=True, sample=SAMPLE):
    """examples/<scene>/in.<scene> on the regression sample; stdout to a file (as a user's
    `lmp ... > out.txt`, where LAMMPS buffers its screen output) or captured."""
    cmd = [] if np == 1 else lmptest.mpi_prefix(args.mpiexec, np)
    cmd += [*lmptest.shlex.split(args.lmp), "-in", f"in.{scene}", "-var", "sample", sample, "-var", "time", time,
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


def full_load_mscale(args, c):
    """Item 3: the full-load event does not depend on the mass scaling.  The confined deck
    for 0.5 s of loading at -var mscale 1 and 1000: the event at the same loading time
    (the end of the ramp) to one time step; the run's last line leads with the rut depth
    since first contact (what the study bounds), and those of the two runs agree within
    the study's bound for mscale 1000 (tools/accuracy/confined.json: rut_max of the
    reference's final rut depth).  The event used to wait for the wheel's force: it came
    at different times, and after 2 s the rut depth since the full load differed by 46 %.
    (0.5 s: past most of mscale 1000's slower start; at 0.1 s the two differ by 3.3 % of
    the reference, at 0.5 s by 0.1 %.)"""
    import json
    import re
    work = tempfile.mkdtemp(prefix="asphalt-rel-mscale-")
    ev, dts, rut = {}, {}, {}
    for m in ("1", "1000"):
        scene(args, work, f"m{m}", "-var", "mscale", m, time="0.5")
        log = open(os.path.join(work, f"m{m}.log")).read()
        hit = re.search(r"fix wheel/track: full load: .* \(loading time (\S+) s\)", log)
        ev[m] = float(hit.group(1)) if hit else None
        dts[m] = float(re.search(r"^time step: .* = (\S+) s$", log, re.M).group(1))
        last = [l for l in log.splitlines() if l.startswith("wheel-tracking run done")][-1]
        c.true(f"mscale {m}: the full-load event in the log (loading time {ev[m]}, dt {dts[m]:.3g} s)",
               ev[m] is not None)
        hit = re.search(r"s of loading, rut depth (\S+) mm since first contact \((\S+) mm since the full load\)", last)
        c.true(f"mscale {m}: the last line leads with the rut depth since first contact ({last})", hit is not None)
        rut[m] = (1e-3 * float(hit.group(1)), 1e-3 * float(hit.group(2))) if hit else (None, None)
    if ev["1"] is not None and ev["1000"] is not None:
        step = max(dts.values())
        c.true(f"the same full-load event time to one time step ({ev['1']:.6g} s, {ev['1000']:.6g} s; "
               f"dt {step:.3g} s)", abs(ev["1"] - ev["1000"]) <= step * (1 + 1e-9))
        c.true("at the end of the ramp (0.01 s)", all(0.01 - 1e-12 <= v <= 0.01 + step for v in ev.values()))
    study = json.load(open(os.path.join(ROOT, "tools", "accuracy", "confined.json")))
    row = next(x for x in study["runs"] if x["mscale"] == 1000.0 and x["dt_fraction"] == 0.5)
    bound = row["rut_max"] * study["final_rut_reference"]
    if rut["1"][0] is not None and rut["1000"][0] is not None:
        diff = abs(rut["1000"][0] - rut["1"][0])
        c.true(f"rut depth since first contact: {rut['1000'][0]:.4g} m at mscale 1000, {rut['1'][0]:.4g} m at 1: "
               f"{diff:.3g} m apart, within the study's bound {bound:.3g} m", diff <= bound)
        print(f"rut depth since the full load: {rut['1000'][1]:.4g} m at mscale 1000, {rut['1'][1]:.4g} m at 1 "
              f"(not bounded by the study: the reference is taken while mscale 1000's sample still lags the load)")
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def stiff_params(args, c):
    """Item 2: a parameter file that does not fit the sample.  potentials/AC10.vepd with
    every modulus x 1000 (tests/lammps/param_files/AC10_moduli_x1000.vepd) on the
    regression sample: the set-up warns (the bonds, against the unbonded contacts'
    overlaps; the rig, against the load), and the expected-error report gives no estimate
    (the parameter file is not the study's).  It used to run on and blow the sample apart
    (346 of 436 bonds broken within 0.01 s, even at load 0.001) without a word.  AC10.vepd
    itself: none of this."""
    work = tempfile.mkdtemp(prefix="asphalt-rel-stiff-")
    stiff = os.path.join(lmptest.HERE, "param_files", "AC10_moduli_x1000.vepd")
    for name, params in (("ac10", os.path.join(ROOT, "potentials", "AC10.vepd")), ("stiff", stiff)):
        r = scene(args, work, name, "-var", "params", params, time="0.0005")
        out = r.stdout
        bonds = "WARNING: Pair gran/vepd: the packing's unbonded contacts overlap by up to" in out
        rig = "WARNING: Fix wheel/track: an unbonded contact of the packing" in out
        report = [l for l in out.splitlines() if l.startswith("expected error")]
        other = len(report) == 1 and "no estimate applies: the parameter file differs from the study" in report[0]
        if name == "stiff":
            c.true("x 1000: the bonds' warning, with the way out",
                   bonds and "re-pack it so that its unbonded overlaps stay below" in out)
            c.true("x 1000: the rig's warning against the load", rig and "times the wheel's whole load 700 N/m" in out)
            c.true(f"x 1000: the report gives no estimate ({report})", other)
        else:
            c.true("AC10: no warning of either", not bonds and not rig)
            c.true(f"AC10: the report quotes the study ({report})",
                   len(report) == 1 and "rut depth since first contact within" in report[0])
    r = scene(args, work, "tiny_load", "-var", "load", "0.001", time="0.0005")
    c.true("AC10 under a load of 0.001 N/m: the rig's warning (the packing's own forces dominate)",
           "WARNING: Fix wheel/track: an unbonded contact of the packing" in r.stdout)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def resume_outputs(args, c):
    """Item 4: a run killed between two restart files (kill -9) and resumed (-var resume
    yes) has every row and frame from step 0 exactly once, in order, in PREFIX.rut.dat,
    PREFIX.rig.dat and both dumps, and the log of the first part is still there (the deck
    appends the resumed part to PREFIX.log).  The dumps, rig.dat and the log used to be
    written again from the restart step, the frames before it lost."""
    import signal
    import time as clock
    work = tempfile.mkdtemp(prefix="asphalt-rel-resume-")
    prefix = os.path.join(work, "out")
    every, dump, restart = 200, 400, 2000
    base = [*lmptest.shlex.split(args.lmp), "-in", "in.confined", "-var", "sample", SAMPLE, "-var", "time", "2",
            "-var", "prefix", prefix, "-var", "every", str(every), "-var", "dump", str(dump),
            "-var", "restart", str(restart), "-nocite", "-screen", "none"]
    deck_dir = os.path.join(ROOT, "examples", "confined")
    first = subprocess.Popen(base + ["-log", prefix + ".log"], cwd=deck_dir, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)

    def past_second_restart():
        # the restart file at 2 * restart is complete once a later row is printed
        if not os.path.exists(f"{prefix}.restart.{2 * restart}") or not os.path.exists(prefix + ".rut.dat"):
            return False
        rows = [l.split()[0] for l in open(prefix + ".rut.dat") if l.strip() and not l.startswith("#")]
        return bool(rows) and float(rows[-1]) > 2 * restart
    t0 = clock.time()
    while first.poll() is None and not past_second_restart() and clock.time() - t0 < 600:
        clock.sleep(0.02)
    killed = first.poll() is None
    if killed:
        os.kill(first.pid, signal.SIGKILL)
    first.wait()
    restarts = sorted(int(f.rsplit(".", 1)[1]) for f in os.listdir(work) if f.startswith("out.restart."))
    rows_before = [float(l.split()[0]) for l in open(prefix + ".rut.dat") if l.strip() and not l.startswith("#")]
    c.true(f"the first part was killed between restart files (restarts {restarts}, last row {rows_before[-1]:g})",
           killed and len(restarts) >= 2 and rows_before[-1] < restarts[-1] + restart)
    log_first = open(prefix + ".log").read()
    r = subprocess.run(base + ["-var", "resume", "yes", "-log", "none"], cwd=deck_dir, capture_output=True,
                       text=True, timeout=900)
    c.true(f"the resumed run completes ({r.returncode})", r.returncode == 0)
    if r.returncode != 0:
        sys.stdout.write(r.stdout[-3000:] + r.stderr[-2000:])
    log = open(prefix + ".log").read()
    c.true("the log of the first part is still there, the resumed part appended to it",
           log.startswith(log_first[:2000]) and len(log) > len(log_first) and "wheel-tracking run done" in log)
    c.true("the resumed part's trim report in the log, once", sum(l.startswith("trim_rows.py: ") for l in log.splitlines()) == 4)
    m = [l for l in log.splitlines() if l.startswith("wheel-tracking run done")]
    d = asphalt_io.read_table(prefix + ".rut.dat", arrays=False)
    last = int(d["step"][-1])

    def series(name, steps, interval):
        want = list(range(0, last + 1, interval))
        c.true(f"{name}: every {interval} steps from 0 to {last}, each once, in order "
               f"({len(steps)} of {len(want)}; {sorted({s for s in steps if steps.count(s) > 1})[:5]} twice)",
               [int(s) for s in steps] == want)
    c.true(f"the run reached its end ({m[-1] if m else None})", bool(m) and last > restarts[-1])
    series("rut.dat", d["step"], every)
    series("rig.dat", asphalt_io.read_table(prefix + ".rig.dat", arrays=False)["step"], dump)
    for dump_file in ("atoms.dump", "bonds.dump"):
        steps = [fr.step for fr in asphalt_io.read_dump(f"{prefix}.{dump_file}", arrays=False)]
        series(dump_file, steps, dump)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def spaces(args, c):
    """Item 8: paths with spaces.  potentials/AC10.vepd and the regression sample copied
    into a folder whose name has spaces, -var params, -var sample and -var prefix in it:
    the confined deck runs (with dumps) and writes its manifest, its expected-error line
    (the study's parameter file: its estimate) and every output there.  It used to stop
    at pair_coeff ("got 6 arguments"), and the Python tools called through `shell` got
    the paths split in words."""
    import json
    work = os.path.join(tempfile.mkdtemp(prefix="asphalt-rel-spaces-"), "a folder with  spaces")
    os.makedirs(work)
    params = os.path.join(work, "AC10 copy.vepd")
    sample = os.path.join(work, "the sample.data")
    shutil.copy(os.path.join(ROOT, "potentials", "AC10.vepd"), params)
    shutil.copy(SAMPLE, sample)
    r = scene(args, work, "my run", "-var", "params", params, "-var", "dump", "10", "-var", "every", "10",
              check=False, sample=sample)
    c.true(f"the deck completes (exit {r.returncode})", r.returncode == 0 and "wheel-tracking run done" in r.stdout)
    if r.returncode != 0:
        sys.stdout.write(r.stdout[-3000:])
    prefix = os.path.join(work, "my run")
    report = [l for l in r.stdout.splitlines() if l.startswith("expected error")]
    c.true(f"the expected-error line, with the study's estimate ({report})",
           len(report) == 1 and "rut depth since first contact within" in report[0])
    try:
        m = json.load(open(prefix + ".manifest.json"))
    except OSError:
        m = {}
    c.true("the manifest names the files with spaces",
           m.get("parameter_file", {}).get("path") == params and m.get("sample", {}).get("path") == sample)
    for suffix in (".rut.dat", ".rig.dat", ".atoms.dump", ".bonds.dump", ".log", ".error.in"):
        c.true(f"{suffix} in the folder", os.path.exists(prefix + suffix))
    if os.path.exists(prefix + ".atoms.dump"):
        c.true("the dump has frames", len(list(asphalt_io.read_dump(prefix + ".atoms.dump", arrays=False))) > 1)
    if not args.keep:
        shutil.rmtree(os.path.dirname(work), ignore_errors=True)


def remass(args, c):
    """A run resumed at another density scaling and time step (-var resume yes -var remass
    yes -var mscale M -var dt DT: the windows of bench/stock_deck.py): the masses become
    rho x M, the time step DT, and the run ends when the simulated time reaches -var time
    (not at the step count of the restart file's time step)."""
    work = tempfile.mkdtemp(prefix="asphalt-rel-remass-")
    # 343 steps at density scaling 1000 and its default time step, a restart file at 200
    scene(args, work, "out", "-var", "restart", "200", "-var", "every", "100", "-screen", "none", time="0.02")
    restarts = sorted(int(f.rsplit(".", 1)[1]) for f in os.listdir(work) if f.startswith("out.restart."))
    c.true(f"a restart file was written ({restarts})", restarts == [200])

    def lightest_mass(log):  # the pair's time-step report names the lightest disk's mass
        return float(log.split("seed estimate 0.2 sqrt(m/k) = ")[-1].split("(m = ")[1].split(",")[0])
    m_before = lightest_mass(open(os.path.join(work, "out.log")).read())
    rows = asphalt_io.read_table(os.path.join(work, "out.rut.dat"), arrays=False)
    t_rut = float(rows["t"][list(map(int, rows["step"])).index(200)])
    # the simulated time of the restart file: 200 steps of the first run's time step
    first = open(os.path.join(work, "out.log")).read()
    dt0 = float(first.split("time step: 0.5 x the critical estimate ")[1].split(" s = ")[1].split(" s")[0])
    dt, steps = 2e-6, 300
    r = scene(args, work, "out", "-var", "resume", "yes", "-var", "remass", "yes", "-var", "mscale", "1",
              "-var", "dt", repr(dt), "-var", "every", "100", "-var", "restart", "0", "-screen", "none",
              time=repr(200 * dt0 + steps * dt), check=False)
    log = open(os.path.join(work, "out.log")).read()
    c.true(f"the resumed run completes ({r.returncode})", r.returncode == 0)
    c.true("the deck says the masses were set", "NOTE: the masses of the restart file set to density scaling 1" in log)
    c.true("and the new time step", f"time step: {dt:g} s (-var dt" in log)
    loops = [l for l in log.splitlines() if l.startswith("Loop time")]
    c.true(f"{steps} steps of the new time step ({loops[-1] if loops else None})",
           bool(loops) and f"for {steps} steps" in loops[-1])
    d = asphalt_io.read_table(os.path.join(work, "out.rut.dat"), arrays=False)
    c.true(f"the loading time went on by {steps} x dt ({t_rut} -> {d['t'][-1]})",
           abs(float(d["t"][-1]) - (t_rut + steps * dt)) < 1e-9)
    m_after = lightest_mass(log)
    c.true(f"the lightest mass went from density scaling 1000 to 1 ({m_before} -> {m_after})",
           abs(m_after * 1000 / m_before - 1) < 1e-5)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


CASES = {"remass": remass, "spaces": spaces, "resume_outputs": resume_outputs, "stiff_params": stiff_params, "report_order": report_order, "renumber": renumber, "full_load_mscale": full_load_mscale}

if __name__ == "__main__":
    args = lmptest.parse_args()
    c = lmptest.Checker(f"reliability.{args.case}")
    CASES[args.case](args, c)
    c.finish()
