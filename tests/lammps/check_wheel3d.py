"""The 3D wheel-tracking rig (issue 19; examples/confined_3d/in.confined_3d) on a small generated
slab of spheres, serial and with mpirun -np 2.  The wheel must follow its stroke
z(t) = z_mid - A cos(2 pi f (t - t_full)) from the low end once the load is full, roll
without slip (omega = v_z / R), count its passes over the middle station, carry the mean
pressure on its measured contact patch, and 2 ranks must give the same history."""

import json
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
W, H, D = 0.02, 0.015, 0.02          # x across, y up, z along the travel
TRAVEL, WIDTH, RADIUS, CPM = 0.008, 0.01, 0.1015, 1200.0   # a fast stroke: several passes in 0.1 s
PRESSURE = 14000.0


def make_slab(args, work):
    slab = os.path.join(work, "slab.data")
    lmp = lmptest.shlex.split(args.lmp)[0]
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "make_sample.py"), "--dim", "3", "--width", str(W),
                    "--height", str(H), "--depth", str(D), "--porosity", "0.35", "--seed", "1", "--out", slab,
                    "--quiet", "--lmp", lmp], check=True, capture_output=True)
    return slab


def run_demo(args, work, np, slab, prefix, extra=(), scene="confined_3d", time="0.1", every="100"):
    cmd = [] if np == 1 else lmptest.mpi_prefix(args.mpiexec, np)
    cmd += [*lmptest.shlex.split(args.lmp), "-in", f"in.{scene}", "-var", "sample", slab, "-var", "time", time,
            "-var", "travel", str(TRAVEL), "-var", "width", str(WIDTH), "-var", "cpm", str(CPM),
            "-var", "every", every, "-var", "prefix", os.path.join(work, prefix),
            "-log", os.path.join(work, prefix + ".log"), "-screen", "none", "-nocite", *extra]
    r = subprocess.run(cmd, cwd=os.path.join(ROOT, "examples", scene), capture_output=True, text=True,
                       timeout=900)
    if r.returncode != 0:
        sys.stdout.write(r.stdout[-3000:] + r.stderr[-3000:])
        raise SystemExit(f"FAILED: {' '.join(cmd)}")
    with open(os.path.join(work, prefix + ".log")) as f:
        log = f.read()
    return asphalt_io.read_table(os.path.join(work, prefix + ".rut3d.dat"), arrays=False), log


def rolls(args, c):
    work = tempfile.mkdtemp(prefix="asphalt-wheel3d-")
    slab = make_slab(args, work)
    s, log = run_demo(args, work, 1, slab, "serial")
    m = re.search(r"full load: the wheel carries .* \(loading time (\S+) s\)", log)
    c.true("the full-load event is reported", m is not None)
    t_full = float(m.group(1)) if m else 0.0
    # the run's manifest and, at its end, its expected error and contact-law version
    with open(os.path.join(work, "serial.manifest.json")) as fm:
        manifest = json.load(fm)
    c.true("the manifest records the 3D scene and the slab's hash",
           manifest["numerics"].get("scene") == "confined_3d" and len(manifest["sample"]["sha256"]) == 64)
    c.true("the end prints the expected error of the 3D settings",
           re.search(r"^expected error \(docs/accuracy.md\): density scaling 1000, .*(3D, rolling wheel|within)",
                     log, re.M) is not None)
    c.true("the end line gives the contact-law version",
           re.search(r"^3D wheel-tracking run done: .*contact law version \d+", log, re.M) is not None)
    # ... and EN 12697-22's WTS and PRD of the middle station's readings, as
    # tools/standard_results.py computes them from the run's own table and slab
    cyc, rut = asphalt_io.middle_readings({k: s[k] for k in ("passes", "mid_passes", "rut_mid")})
    (_, _), (ylo, yhi), _ = asphalt_io.data_box(slab)
    wts, prd = asphalt_io.standard_results(cyc, rut, yhi - ylo, asphalt_io.WTS_MIN_READINGS_3D)
    m = re.search(r"^3D wheel-tracking run done: .*EN 12697-22 WTS (\S+) mm per 1000 cycles PRD (\S+) %", log, re.M)
    c.true("the end line gives WTS and PRD", m is not None)
    c.true(f"... a reading or more to give them from ({len(rut)})", len(rut) >= 2)
    if m:
        for name, got, want in (("WTS", m.group(1), wts), ("PRD", m.group(2), prd)):
            c.true(f"... {name} {got} is the readings' {want:.6g}",
                   got == "n/a" if math.isnan(want) else abs(float(got) - want) <= 1e-5 * abs(want) + 1e-12)
    zmid, A, f = 0.5 * D, 0.5 * TRAVEL, CPM / 60.0
    n = len(s["step"])
    c.true(f"rows written ({n})", n >= 20)
    worst_z = worst_v = worst_w = 0.0
    crossings = 0
    prev = None
    for i in range(n):
        t = s["t"][i]
        if t <= t_full:
            zf, vf = zmid - A, 0.0
        else:
            ph = 2 * math.pi * f * (t - t_full)
            zf, vf = zmid - A * math.cos(ph), A * 2 * math.pi * f * math.sin(ph)
        worst_z = max(worst_z, abs(s["wheel_z"][i] - zf))
        worst_v = max(worst_v, abs(s["wheel_vz"][i] - vf))
        worst_w = max(worst_w, abs(s["wheel_omega"][i] - s["wheel_vz"][i] / RADIUS))
    # (the loading time is printed to 15 digits; the event's to 6)
    c.true(f"the stroke: wheel_z = z_mid - A cos(2 pi f (t - t_full)) ({worst_z:.2e} m)", worst_z < 1e-6 * A / 1e-3)
    c.true(f"its velocity ({worst_v:.2e} m/s)", worst_v < 2e-3 * A * 2 * math.pi * f)
    c.true(f"rolling without slip: omega = v_z / R ({worst_w:.2e} rad/s)", worst_w <= 1e-12 * max(
        abs(w) for w in s["wheel_omega"]))
    c.close("passes over the middle station = the stroke's crossings", s["mid_passes"][-1],
            math.floor((s["t"][-1] - t_full) * 2 * f + 0.5), atol=0)
    c.close("passes = 2 f (t - t_full)", s["passes"][-1], 2 * f * (s["t"][-1] - t_full), rtol=1e-5)
    late = [i for i in range(n) if s["t"][i] > t_full + 0.02]
    pr = [s["patch_pressure"][i] for i in late]
    mean = sum(pr) / len(pr)
    # (the patch grows by a whole sphere's extent when one comes under the rolling wheel:
    # the pressure dips until the servo has taken it up, within a row or two; measured
    # with LAMMPS 2025, one row at 9.4 kPa)
    c.close("the wheel carries the mean pressure on its patch, on average", mean, PRESSURE, rtol=0.03)
    near = sum(abs(p - PRESSURE) < 0.15 * PRESSURE for p in pr)
    c.true(f"... within 15 % in 90 % of the rows ({near} of {len(pr)}; {min(pr):.0f}-{max(pr):.0f} Pa)",
           near >= 0.9 * len(pr))
    c.true("... and never below half of it", min(pr) > 0.5 * PRESSURE)
    c.true("force = pressure x patch area (to the printed digits)",
           all(abs(s["wheel_force"][i] - s["patch_pressure"][i] * s["patch_area"][i]) <= 1e-5 * s["wheel_force"][i]
               for i in late))
    c.true(f"the patch is within the wheel's width ({max(s['patch_area']):.3g} m^2)",
           0 < max(s["patch_area"]) <= WIDTH * D)
    c.true("the rut grows", s["rut_contact"][-1] > 0)
    c.true("confined: the side walls push back", s["wall_left"][-1] < 0 < s["wall_right"][-1])
    c.true("the end walls hold the slab", s["end_lo"][-1] < 0 < s["end_hi"][-1])
    c.true(f"bonds ({s['intact'][0]:.0f} at first, {s['broken'][-1]:.0f} broken)", s["intact"][0] > 1000)
    # 2 ranks: the same history.  The ranks sum the forces in another order: the rows agree
    # to every printed digit over the first 1000 steps, then the round-off is amplified as
    # contacts switch under the rolling wheel (measured: 6e-8 relative at 1200 steps, 1e-5
    # at 2400)
    p, _ = run_demo(args, work, 2, slab, "np2")
    c.true(f"2 ranks: the same rows ({len(p['step'])})", p["step"] == s["step"])
    early = [i for i in range(n) if s["step"][i] < 1000]
    for col in ("rut_contact", "wheel_force", "patch_area", "wheel_z"):
        c.true(f"2 ranks: {col} identical over the first 1000 steps",
               all(s[col][i] == p[col][i] for i in early) and len(early) >= 5)
    for col, tol in (("rut_contact", 1e-4), ("wheel_force", 1e-4), ("wheel_z", 1e-12), ("mid_passes", 0)):
        scale = max(abs(x) for x in s[col]) or 1.0
        worst = max(abs(a - b) for a, b in zip(s[col], p[col]))
        c.true(f"2 ranks: {col} ({worst:.3g} of {scale:.3g}, tolerance {tol:g} relative)", worst <= tol * scale)
    c.true("2 ranks: the same bond counts", s["intact"] == p["intact"] and s["broken"] == p["broken"])
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def unconfined(args, c):
    """The unconfined deck: no side walls, the end walls hold the slab, the wheel rolls."""
    work = tempfile.mkdtemp(prefix="asphalt-wheel3d-unc-")
    slab = make_slab(args, work)
    s, log = run_demo(args, work, 1, slab, "unc", scene="unconfined_3d")
    c.true("3D unconfined rig reported", "fix wheel/track: 3D unconfined rig" in log)
    c.true("no side-wall forces", max(map(abs, s["wall_left"] + s["wall_right"])) == 0.0)
    c.true("the end walls hold the slab", s["end_lo"][-1] < 0 < s["end_hi"][-1])
    c.true("the wheel rolls over the middle", s["mid_passes"][-1] >= 2)
    c.true("the rut grows", s["rut_contact"][-1] > 0)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def gauges(args, c):
    """The lateral gauges of the 3D rig (unconfined; computed as in 2D, over every z):
    gauge_left/right of rut3d.dat against the outline recomputed here from the atoms dump
    by the rig's rule (lmptest.outline_edges: the runs of chords in the gauge band, y_g
    half-way between the plate and the slab's top at set-up, band 2 mm), since the
    full-load step S.  The same run made
    twice: the first finds S, the second dumps every S steps so that a frame holds the
    reference."""
    work = tempfile.mkdtemp(prefix="asphalt-wheel3d-gauges-")
    slab = make_slab(args, work)
    _, log = run_demo(args, work, 1, slab, "probe", scene="unconfined_3d", time="0.02")
    m = re.search(r"full load: .* at step (\d+) ", log)
    c.true("the probe run reports its full-load step", m is not None)
    S = int(m.group(1))
    s, _ = run_demo(args, work, 1, slab, "g", scene="unconfined_3d", time="0.1", every=str(S),
                    extra=("-var", "dump", str(S)))
    frames = {f.step: f for f in asphalt_io.read_dump(os.path.join(work, "g.atoms.dump"))}
    rig = asphalt_io.read_rig(os.path.join(work, "g.rig3d.dat"), three=True)
    f0 = frames[0]
    cx, cy, cr = (f0.columns.index(k) for k in ("x", "y", "radius"))
    plate = rig[min(rig)]["plate_y"]
    gy = plate + 0.5 * (max(r[cy] + r[cr] for r in f0.rows) - plate)

    xc = 0.5 * (min(r[cx] - r[cr] for r in f0.rows) + max(r[cx] + r[cr] for r in f0.rows))

    def edges(frame):    # the rig's rule (lmptest.outline_edges), the band only in 3D
        return lmptest.outline_edges(frame, [(gy, gy, 0.002)], xc)[0]

    ref = edges(frames[S])
    worst, compared, moved = 0.0, 0, 0.0
    for k, step in enumerate(s["step"]):
        if int(step) <= S or int(step) not in frames:
            continue
        lo, hi = edges(frames[int(step)])
        want = (ref[0] - lo, hi - ref[1])
        got = (s["lateral_left"][k], s["lateral_right"][k])
        worst = max(worst, abs(got[0] - want[0]), abs(got[1] - want[1]))
        moved = max(moved, abs(want[0]), abs(want[1]))
        compared += 1
    c.true(f"3D gauges equal the dump's outline in the band (largest difference {worst:.2g} m over {compared} "
           f"rows; the dump prints 10 digits)", compared >= 5 and worst < 1e-9)
    c.true(f"the sides move ({1e6 * moved:.2f} um > 0.1 um)", moved > 1e-7)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def vtp_piece(path):
    """The Piece of a text VTK PolyData file of tools/dump2vtk.py and its points."""
    import xml.etree.ElementTree as ET
    piece = ET.parse(path).getroot().find("PolyData/Piece")
    pts = [float(v) for v in piece.find("Points/DataArray").text.split()]
    return piece, [pts[k:k + 3] for k in range(0, len(pts), 3)]


def vtp_arrays(path):
    """Points, named cell arrays and polygons (connectivity, offsets) of a rig file."""
    piece, pts = vtp_piece(path)
    cells = {d.get("Name"): [float(v) for v in d.text.split()] for d in piece.find("CellData")}
    conn = [int(v) for v in piece.find("Polys/DataArray[@Name='connectivity']").text.split()]
    offs = [int(v) for v in piece.find("Polys/DataArray[@Name='offsets']").text.split()]
    return pts, cells, conn, offs


def legacy_mesh(path):
    """Points, triangles and integer cell scalars of a legacy ASCII VTK POLYDATA file
    (tools/dump2vtk.py --ovito), read by the format's own rules: a header of four lines,
    POINTS n, POLYGONS n size, CELL_DATA n, SCALARS name int 1 + LOOKUP_TABLE."""
    words = open(path).read().split("\n")
    assert words[0].startswith("# vtk DataFile Version") and words[2] == "ASCII" and words[3] == "DATASET POLYDATA"
    tok = " ".join(words[4:]).split()
    k = 0
    assert tok[k] == "POINTS"
    n = int(tok[k + 1])
    k += 3
    pts = [[float(v) for v in tok[k + 3 * i:k + 3 * i + 3]] for i in range(n)]
    k += 3 * n
    assert tok[k] == "POLYGONS"
    nt, size = int(tok[k + 1]), int(tok[k + 2])
    k += 3
    tris = []
    for _ in range(nt):
        assert tok[k] == "3"
        tris.append(tuple(int(v) for v in tok[k + 1:k + 4]))
        k += 4
    assert size == 4 * nt and tok[k] == "CELL_DATA" and int(tok[k + 1]) == nt
    k += 2
    cells = {}
    while k < len(tok):
        assert tok[k] == "SCALARS" and tok[k + 2] == "int" and tok[k + 4] == "LOOKUP_TABLE"
        cells[tok[k + 1]] = [int(v) for v in tok[k + 6:k + 6 + nt]]
        k += 6 + nt
    return pts, tris, cells


def viewers(args, c):
    """tools/dump2vtk.py on a 3D run: the spheres in 3D, the wheel as a cylinder of radius
    R about its axis at the rig file's height and z, its stripes turned by the wheel's angle,
    which rolling without slip is (z - z_start) / R."""
    work = tempfile.mkdtemp(prefix="asphalt-wheel3d-vtk-")
    slab = make_slab(args, work)
    run_demo(args, work, 1, slab, "v", extra=("-var", "dump", "500"))
    prefix = os.path.join(work, "v")
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "dump2vtk.py"), prefix, "--ovito"],
                       capture_output=True, text=True)
    c.true(f"dump2vtk.py exits 0 ({r.stdout.strip()[-200:]}{r.stderr.strip()[-300:]})", r.returncode == 0)
    rig = asphalt_io.read_rig(prefix + ".rig3d.dat", three=True)
    frames = sorted(rig)
    c.true(f"frames ({len(frames)})", len(frames) >= 4)
    turns = []
    for step in frames:
        pts, cells, conn, offs = vtp_arrays(os.path.join(prefix + "_vtk", f"rig_{step:010d}.vtp"))
        row = rig[step]
        R, yc, zc = row["wheel_radius"], row["wheel_y"] + row["wheel_radius"], row["wheel_z"]
        wheel = [k for k, sf in enumerate(cells["surface"]) if sf == 3]
        starts = [0] + offs[:-1]
        corners = [pts[conn[j]] for k in wheel for j in range(starts[k], offs[k])]
        worst = max(abs(math.hypot(p[1] - yc, p[2] - zc) - R) for p in corners)
        c.true(f"step {step}: the wheel's points on its cylinder ({worst:.2e} m)", worst < 1e-9 * R / 1e-3)
        c.true(f"step {step}: the wheel's width", min(p[0] for p in corners) == row["wheel_xlo"] and
               max(p[0] for p in corners) == row["wheel_xhi"])
        ang = row["wheel_angle"]
        z0 = rig[frames[0]]["wheel_z"]    # (the first frame: the stroke's start)
        c.true(f"step {step}: rolling, the angle is (z - z_start) / R ({ang:.6g} rad)",
               abs(ang - (zc - z0) / R) <= 1e-9 * max(1.0, abs(ang)))
        k0 = next(k for k in wheel if cells["stripe"][k] == 0)   # the first facet's first corner: at the angle
        p0 = pts[conn[starts[k0]]]
        turns.append(math.atan2(p0[2] - zc, yc - p0[1]) % (2 * math.pi))
        # (turned by +ang about x, Omega x (p - c) moves the bottom to -z: the first corner,
        # at the bottom at the start, is at -ang from the bottom)
        c.true(f"step {step}: the first facet at the wheel's angle",
               abs((turns[-1] + ang % (2 * math.pi) + math.pi) % (2 * math.pi) - math.pi) < 1e-6)
        # --ovito: the same surfaces as a legacy VTK triangle mesh, each polygon as a fan of
        # triangles that carries its surface and stripe
        lpts, tris, lcells = legacy_mesh(os.path.join(prefix + "_vtk", f"rig_{step:010d}.vtk"))
        c.true(f"step {step}: the OVITO mesh has the rig's points", lpts == pts)
        want = [(conn[starts[k]], conn[j], conn[j + 1], k) for k in range(len(offs)) for j in range(starts[k] + 1, offs[k] - 1)]
        c.true(f"step {step}: the OVITO mesh's {len(tris)} triangles are the polygons' fans",
               tris == [w[:3] for w in want])
        c.true(f"step {step}: the OVITO mesh's cell scalars are the polygons'",
               all(lcells[n] == [int(cells[n][w[3]]) for w in want] for n in ("surface", "stripe")))
    _, parts = vtp_piece(os.path.join(prefix + "_vtk", f"particles_{frames[-1]:010d}.vtp"))
    c.true(f"the spheres are in 3D ({len(parts)} points spread in z)",
           max(p[2] for p in parts) - min(p[2] for p in parts) > 0.5 * D)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def resume(args, c):
    """A run stopped and resumed from its restart file (-var resume yes) continues the same
    run: the same rows, none missing or twice, the same values (the wheel's stroke, its
    passes over the middle and the servo's state come back from the rig's restart record,
    the wall contacts' history from its per-atom store, the bonds' from the pair's)."""
    work = tempfile.mkdtemp(prefix="asphalt-wheel3d-resume-")
    slab = make_slab(args, work)
    a, _ = run_demo(args, work, 1, slab, "whole", time="0.06")
    run_demo(args, work, 1, slab, "parts", time="0.035", extra=("-var", "restart", "500"))
    b, log = run_demo(args, work, 1, slab, "parts", time="0.06",
                      extra=("-var", "restart", "500", "-var", "resume", "yes"))
    c.true(f"the same steps, none missing or twice ({len(b['step'])} rows)", b["step"] == a["step"])
    for col in ("wheel_z", "wheel_vz", "rut_contact", "wheel_force", "patch_area", "mid_passes", "intact"):
        c.true(f"the same {col} in every row", a[col] == b[col])
    c.true("the resumed run said where it went on from", "kept" in log)
    # a resumed run to a loading time before its restart file's is refused with a message
    # (fix halt would end it at once, and the run would say it is done)
    try:
        run_demo(args, work, 1, slab, "parts", time="0.01", extra=("-var", "resume", "yes"))
        refused = ""
    except SystemExit:
        refused = open(os.path.join(work, "parts.log")).read()
    c.true("a resumed run to a time before its restart file's is refused",
           "ERROR: -var time 0.01 is before the loading time of the restart file" in refused)
    # tools/run_deck.py on the 3D deck: killed after a restart file, the same command goes
    # on and finishes (the deck keeps its own PREFIX.log, so the resumed part's end line is
    # there), with the uninterrupted run's rows
    import signal
    import time as clock
    rd = os.path.join(work, "rd")
    cmd = [sys.executable, os.path.join(ROOT, "tools", "run_deck.py"), "--lmp", lmptest.shlex.split(args.lmp)[0],
           "--scene", "confined_3d", "--sample", slab, "--prefix", rd, "--restart", "500", "-var", "time", "0.06",
           "-var", "travel", str(TRAVEL), "-var", "width", str(WIDTH), "-var", "cpm", str(CPM), "-var", "every", "100"]
    job = subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = clock.time() + 300
    while clock.time() < deadline and job.poll() is None and len(asphalt_io.restart_files(rd)) < 2:
        clock.sleep(0.05)
    killed = job.poll() is None
    if killed:
        os.killpg(job.pid, signal.SIGKILL)
    job.wait()
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    c.true(f"run_deck.py on the 3D deck: killed after a restart file ({killed}), the same command finishes "
           f"({r.stderr.strip()[-200:]})", killed and r.returncode == 0 and asphalt_io.run_done(rd))
    d = asphalt_io.read_table(rd + ".rut3d.dat", arrays=False)
    c.true("its rows are the uninterrupted run's steps", d["step"] == a["step"])
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    c.true(f"and a third call says it is finished ({r.stderr.strip()[-160:]})",
           r.returncode == 0 and "finished already" in r.stderr)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def free(args, c):
    """The free wheel (-var spin free): I (w_n - w_n-1) = dt T_n every step, the torque
    driving the spin towards rolling (T of the sign of the tread's slip v_z - w R where
    the wheel slides), and a wheel too light for the time step refused."""
    work = tempfile.mkdtemp(prefix="asphalt-wheel3d-free-")
    slab = make_slab(args, work)
    inertia = 0.01
    s, log = run_demo(args, work, 1, slab, "free", time="0.05",
                      extra=("-var", "spin", "free", "-var", "inertia", str(inertia)), every="1")
    m = re.search(r"^time step: .* = (\S+) s", log, re.M)
    dt = float(m.group(1)) if m else float("nan")
    n = len(s["step"])
    c.true(f"a row per step ({n})", n > 500 and all(b - a == 1 for a, b in zip(s["step"], s["step"][1:])))
    w, T, vz = s["wheel_omega"], s["wheel_torque"], s["wheel_vz"]
    scale = max(abs(dt * t / inertia) for t in T)
    worst = max(abs((w[i] - w[i - 1]) - dt * T[i] / inertia) for i in range(1, n))
    # (omega printed to 13 digits, the torque to 11: their rounding, and 1e-8 of a step's change)
    tol = 1e-8 * scale + 2e-12 * max(abs(x) for x in w)
    c.true(f"I dw = dt T each step ({worst:.3g} rad/s of steps up to {scale:.3g})", scale > 0 and worst <= tol)
    slip = [vz[i] - w[i] * RADIUS for i in range(n)]
    big = max(abs(x) for x in slip)
    sliding = [i for i in range(n) if abs(slip[i]) > 0.1 * big]
    agree = sum(1 for i in sliding if T[i] * slip[i] > 0)
    c.true(f"the torque turns the wheel towards rolling where it slides ({agree} of {len(sliding)} rows)",
           len(sliding) > 100 and agree >= 0.9 * len(sliding))
    c.true("the wheel spins up", max(abs(x) for x in w) > 0.0)
    # far too light: dt^2 K / I > 1 at the first contact
    cmd = [*lmptest.shlex.split(args.lmp), "-in", "in.confined_3d", "-var", "sample", slab, "-var", "time", "0.05",
           "-var", "travel", str(TRAVEL), "-var", "width", str(WIDTH), "-var", "spin", "free", "-var", "inertia",
           "1e-15", "-var", "prefix", os.path.join(work, "light"), "-log", os.path.join(work, "light.log"),
           "-screen", "none", "-nocite"]
    r = subprocess.run(cmd, cwd=os.path.join(ROOT, "examples", "confined_3d"), capture_output=True, text=True,
                       timeout=300)
    with open(os.path.join(work, "light.log")) as f:
        out = f.read()
    c.true("a free wheel too light for the time step is refused",
           r.returncode != 0 and "ERROR: Fix wheel/track: the free wheel (wheel/inertia 1e-15 kg m^2) is too light "
           "for the time step" in out)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def restart_omega(args, work, prefix):
    """The spheres' angular velocities in a run's last restart file (read_restart and
    write_dump: lmp's -restart2dump reads the file before this project's styles are
    registered)."""
    last = asphalt_io.restart_files(os.path.join(work, prefix))[-1]
    out = os.path.join(work, prefix + ".omega.dump")
    deck = os.path.join(work, prefix + ".omega.in")
    with open(deck, "w") as f:
        f.write(f"read_restart {last}\nwrite_dump all custom {out} id omegax omegay omegaz\n")
    r = subprocess.run([*lmptest.shlex.split(args.lmp), "-in", deck, "-log", "none", "-screen", "none", "-nocite"],
                       cwd=work, capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        raise SystemExit(f"FAILED: {deck}: {r.stdout[-1000:]}{r.stderr[-1000:]}")
    _, _, cols, rows = asphalt_io.last_frame(out)
    return rows[:, cols.index("omegax"):cols.index("omegaz") + 1]


def locked(args, c):
    """-var rotate no (fix nve): the spheres do not rotate, the bound on what a rolling
    resistance could change (docs/sample-generation.md); the default lets them rotate."""
    import numpy as np
    work = tempfile.mkdtemp(prefix="asphalt-wheel3d-locked-")
    slab = make_slab(args, work)
    free_, _ = run_demo(args, work, 1, slab, "turning", time="0.03", extra=("-var", "restart", "500"))
    lock, _ = run_demo(args, work, 1, slab, "locked", time="0.03", extra=("-var", "restart", "500", "-var", "rotate", "no"))
    with open(os.path.join(work, "locked.manifest.json")) as f:
        c.true("the manifest records rotate no", json.load(f)["numerics"].get("rotate") == "no")
    w_free, w_lock = restart_omega(args, work, "turning"), restart_omega(args, work, "locked")
    c.true(f"by default the spheres rotate (largest |omega| {np.abs(w_free).max():.3g} rad/s)",
           np.abs(w_free).max() > 1e-3)
    c.true(f"rotate no: no sphere rotates (largest |omega| {np.abs(w_lock).max():.3g})", np.abs(w_lock).max() == 0.0)
    c.true(f"both runs loaded the slab ({free_['rut_contact'][-1]:.3e}, {lock['rut_contact'][-1]:.3e} m)",
           free_["rut_contact"][-1] > 0 and lock["rut_contact"][-1] > 0)
    c.true("... and differ", free_["rut_contact"][-1] != lock["rut_contact"][-1])
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def fused(args, c):
    """-var fused yes (the damping fix integrates and weighs the spheres in one walk) is the
    separate fixes' run (fix nve/sphere, fix gravity, the damping) to the bit, confined and
    unconfined: every column of PREFIX.rut3d.dat but the cpu clock."""
    work = tempfile.mkdtemp(prefix="asphalt-wheel3d-fused-")
    slab = make_slab(args, work)
    for scene in ("confined_3d", "unconfined_3d"):
        a, _ = run_demo(args, work, 1, slab, f"{scene}_apart", scene=scene, time="0.05",
                        extra=("-var", "fused", "no"))
        b, log = run_demo(args, work, 1, slab, f"{scene}_fused", scene=scene, time="0.05")
        differ = sorted(k for k in a.names if k != "cpu" and a[k] != b[k])
        c.true(f"{scene}: fused = apart to the bit ({len(a['step'])} rows; differ: {differ})",
               not differ and len(a["step"]) > 10)
        c.true(f"{scene}: the fused run has no fix nve/sphere or gravity of its own",
               re.search(r"^fix +integ ", log, re.M) is None and "integrate sphere gravity" in log)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


CASES = {"fused": fused, "rolls": rolls, "unconfined": unconfined, "viewers": viewers, "resume": resume, "free": free, "gauges": gauges,
         "locked": locked}

if __name__ == "__main__":
    args = lmptest.parse_args()
    c = lmptest.Checker(f"wheel3d.{args.case}")
    CASES[args.case](args, c)
    c.finish()
