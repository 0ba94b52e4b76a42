"""Deck tests of fix wheel/track against closed forms (docs/commands/fix_wheel_track.md)."""

import math
import os
import re
import tempfile

import lmptest

# Table 1, particle-wall (typed here independently of potentials/AC10.vepd)
E_WALL, K_RATIO, MU_WALL = 0.4e6, 2.4, 0.2
T_PASS, PASSES_PER_MIN = 0.0837, 53.0


def kn_wall(E, R, t=1.0):
    """Deformability method, seed Eqs. 21-22, particle-wall: kn = E/L A_c, L = R, A_c = 2 R t."""
    return E / R * (2.0 * R * t)


# --- one disk under the wheel --------------------------------------------------------

def single_static(args, c, thickness=1.0):
    R, P, ramp, dt = 0.0015, 70.0, 0.01, 4.0e-6
    extra = "full/tol 0.01" if thickness == 1.0 else f"thickness {thickness}"
    r = lmptest.Run(args, "in.wheel_single", variables={"extra": extra}).require_ok()
    d = r.table("single.dat").rows()
    kn = kn_wall(E_WALL, R, thickness)
    # `load` is per unit thickness: the wheel carries P t on the slab of thickness t,
    # whose contacts have kn = 2 E t; reported forces are per unit thickness
    delta = P * thickness / kn
    end = d[-1]
    # static overlaps: wheel-disk and disk-plate, each load / kn (plate at y = 0)
    c.close("disk-plate overlap R - y = P/kn", R - end["y1"], delta, rtol=1e-6)
    c.close("wheel-disk overlap y + R - y_wheel = P/kn", end["y1"] + R - end["wheel_y"], delta, rtol=1e-6)
    c.close("wheel force = load", end["fwheel"], P, rtol=1e-6)
    c.close("plate reaction = wheel force (force balance)", end["fplate"], end["fwheel"], rtol=1e-6)
    c.true(f"one wheel contact and one plate contact ({end['nwheel']:g}, {end['nplate']:g})",
           end["nwheel"] == 1 and end["nplate"] == 1)
    c.true(f"wheel at rest: |v| = {abs(end['wheel_v']):.3g} m/s < 1e-9", abs(end["wheel_v"]) < 1e-9)
    c.true(f"disk at rest: |vy| = {abs(end['vy1']):.3g} m/s < 1e-9", abs(end["vy1"]) < 1e-9)
    c.close("no net force on the disk", end["fy1"], 0.0, atol=1e-6 * P)
    # the loading clock is a step count: exactly (step - first contact step) * dt
    n0 = {round(row["t"] / dt) - round(row["tload"] / dt) for row in d if row["phase"] > 0}
    c.true(f"one first-contact step ({n0})", len(n0) == 1)
    n0 = n0.pop()
    for row in d:
        if row["phase"] > 0:
            c.close(f"loading time at t={row['t']:.6g} = (step - n0) dt exactly", row["tload"],
                    (round(row["t"] / dt) - n0) * dt)
        c.close(f"laboratory test time at t={row['t']:.6g} = N 60/53 s", row["test_time"],
                row["passes"] * 60.0 / PASSES_PER_MIN, rtol=1e-12)
    # the schedule: a linear ramp from the first contact, then constant
    for row in d:
        want = P * min(1.0, row["tload"] / ramp) if row["phase"] > 0 else 0.0
        c.close(f"applied load at t={row['t']:.6g}", row["pnow"], want, rtol=1e-9, atol=1e-9)
        c.close(f"equivalent passes at t={row['t']:.6g}", row["passes"], row["tload"] / T_PASS, rtol=1e-12)
        c.close(f"cycles = passes/2 at t={row['t']:.6g}", row["cycles"], row["passes"] / 2, rtol=1e-12)
    # settles without oscillation: the force never exceeds the load by more than 1 %,
    # the wheel never goes below its final position by more than 1 % of its travel
    travel = 2.0 * delta
    fmax = max(row["fwheel"] for row in d)
    ymin = min(row["wheel_y"] for row in d)
    c.true(f"force overshoot {fmax / P - 1:.3g} below 1 %", fmax <= 1.01 * P)
    c.true(f"position overshoot {(end['wheel_y'] - ymin) / travel:.3g} of the travel below 1 %",
           end["wheel_y"] - ymin <= 0.01 * travel)
    late = [row for row in d if row["t"] >= 2 * ramp]
    c.true("settled within 2 ramp times: |F - P| < 1e-3 P",
           late and all(abs(row["fwheel"] - P) < 1e-3 * P for row in late))
    # rut depths: since the first contact and since the full load
    first = next(row for row in d if row["phase"] > 0)
    c.true("the first contact is within the first steps", first["t"] <= 20 * dt)
    # the wheel starts touching (bottom = top of the disk, no overlap), stays a step
    # (v = 0), then descends at vmax = 0.05 m/s: the first contact is at 2R - vmax dt
    c.close("rut depth since the first contact at the end", end["rut_contact"],
            2 * R - 0.05 * dt - end["wheel_y"], atol=1e-15)
    full = [row for row in d if row["phase"] == 2]
    c.true("the wheel carries the full load", len(full) > 0)
    # the event: the end of the ramp (the program's full load), whatever the wheel carries
    c.true(f"full-load event at the end of the ramp ({full[0]['tload'] if full else None})",
           full and ramp - 1e-6 * dt <= full[0]["tload"] < ramp + (d[1]["t"] - d[0]["t"]) + 0.5 * dt)
    c.true("the wheel carries (1 - full/tol) of it then or later, without a warning",
           any(row["fwheel"] >= 0.99 * P for row in full) and "WARNING: Fix wheel/track" not in r.stdout)
    yfull = [row["rut_full"] + row["wheel_y"] for row in full]
    c.true("rut depth since full load = y_full - y_wheel (y_full fixed)",
           max(yfull) - min(yfull) < 1e-15)
    c.true("rut depth since full load is 0 before it",
           all(row["rut_full"] == 0.0 for row in d if row["phase"] < 2))
    r.cleanup()


def cyclic_run(args, c, tp, ppm, dt, extra):
    """in.wheel_single under cyclic loading, 3000 steps of dt: passes of tp s, ppm a
    minute; the run and its rows from the first contact on."""
    r = lmptest.Run(args, "in.wheel_single", variables={
        "loading": "cyclic", "extra": f"pass {tp} passes/min {ppm} {extra}", "dt": dt,
        "steps": 3000, "every": 1}).require_ok()
    loaded = [row for row in r.table("single.dat").rows() if row["phase"] > 0]
    c.true("loading started", len(loaded) > 2900)
    return r, loaded


def cyclic(args, c):
    """Cyclic loading: pass 2 ms every 10 ms (6000 passes a minute) at dt = 1e-5 s."""
    P, tp, ppm, dt = 70.0, 0.002, 6000.0, 1.0e-5
    period = 60.0 / ppm
    r, loaded = cyclic_run(args, c, tp, ppm, dt, "servo 0.05 1.0")
    t0 = loaded[0]["t"]
    for row in loaded:
        c.close(f"loading time at t={row['t']:.6g}", row["tload"], row["t"] - t0, atol=1e-9 * dt)
        n = round(row["tload"] / dt)    # steps since the first contact
        k, m = divmod(n, round(period / dt))
        on = m < round(tp / dt)
        c.close(f"applied load at step {n} of the loading", row["pnow"], P if on else 0.0)
        c.close(f"passes at step {n}", row["passes"], k + min(m * dt, tp) / tp, rtol=1e-9, atol=1e-12)
        c.close(f"laboratory test time at step {n}", row["test_time"], row["passes"] * 60.0 / ppm,
                rtol=1e-12, atol=1e-15)
    # on for exactly the pass time at the period: runs of "on" rows
    runs, cur, start = [], None, 0
    for i, row in enumerate(loaded):
        on = row["pnow"] > 0
        if on != cur:
            if cur is not None:
                runs.append((cur, i - start, loaded[start]["tload"]))
            cur, start = on, i
    runs.append((cur, len(loaded) - start, loaded[start]["tload"]))
    on_runs = [x for x in runs if x[0]]
    c.true(f"three passes ({len(on_runs)})", len(on_runs) == 3)
    for _, length, tstart in on_runs:
        c.close(f"pass starting at {tstart:.6g} s lasts pass/dt steps", length, round(tp / dt))
    for k, (_, _, tstart) in enumerate(on_runs):
        c.close(f"pass {k} starts at k * 60/passes_per_min", tstart, k * period, atol=1e-9)
    off_full = [x for x in runs[1:-1] if not x[0]]
    for _, length, _ in off_full:
        c.close("off for the rest of the period", length, round((period - tp) / dt))
    # the wheel follows: carries the load at the end of each pass, releases it after
    by_n = {round(row["tload"] / dt): row for row in loaded}
    for k in range(3):
        end_on = by_n[k * round(period / dt) + round(tp / dt) - 1]
        c.true(f"pass {k}: the wheel carries the load at its end ({end_on['fwheel']:.4g} N/m)",
               abs(end_on["fwheel"] - P) < 0.02 * P)
        if k < 2:
            end_off = by_n[(k + 1) * round(period / dt) - 1]
            c.true(f"pass {k}: released before the next ({end_off['fwheel']:.3g} N/m)",
                   end_off["fwheel"] < 0.01 * P)
    r.cleanup()


def haversine(args, c):
    """Cyclic loading with haversine pulses: within each pass P sin^2(pi tm / pass), else
    0; the full-load reference is taken at the first pass's peak; the wheel follows the
    pulse and releases the disk between passes."""
    P, tp, ppm, dt = 70.0, 0.004, 6000.0, 1.0e-5
    period = 60.0 / ppm
    r, loaded = cyclic_run(args, c, tp, ppm, dt, "pulse haversine servo 0.3 1.0")
    worst = 0.0
    for row in loaded:
        n = round(row["tload"] / dt)
        k, m = divmod(n, round(period / dt))
        want = P * math.sin(math.pi * m * dt / tp) ** 2 if m < round(tp / dt) else 0.0
        worst = max(worst, abs(row["pnow"] - want))
    c.true(f"applied load = P sin^2(pi tm / pass) in a pass, 0 after (worst {worst:.3g} N/m)", worst < 1e-9 * P)
    by_n = {round(row["tload"] / dt): row for row in loaded}
    npp, ntp = round(period / dt), round(tp / dt)
    for k in range(3):
        peak = max(by_n[k * npp + m]["fwheel"] for m in range(ntp))
        c.true(f"pass {k}: the wheel's force peaks near the load ({peak:.4g} of {P} N/m)", abs(peak - P) < 0.05 * P)
        if k < 2:
            end_off = by_n[(k + 1) * npp - 1]
            c.true(f"pass {k}: released before the next ({end_off['fwheel']:.3g} N/m)", end_off["fwheel"] < 0.01 * P)
    with open(r.path("log.lammps")) as f:
        log = f.read()
    c.true("the log names the pulse shape", "cyclic (haversine pulses) loading" in log)
    m = re.search(r"full load: .*loading time (\S+) s\)", log)
    c.true("the full-load reference is taken at the first pass's peak, without a warning",
           m is not None and abs(float(m.group(1)) - 0.5 * tp) <= 1.01 * dt and "WARNING: Fix wheel/track" not in log)
    r.cleanup()


# --- the wheel is a rectangle ----------------------------------------------------------

def corner(args, c, thickness=1.0):
    """Forces of the held wheel on four held disks (in.wheel_corner): corners push along
    corner -> centre with the overlap with the corner point; faces along their normals;
    friction grows by kt |vt| dt a step up to mu Fn; torque -R Fs.  With thickness t the
    atoms get the slab's forces (kn = 2 E t) and the fix reports them per unit thickness."""
    R, yw, dt = 0.002, 0.01, 1.0e-5
    E, kr, mu = 1.0e5, 2.4, 0.5                  # param_files/linear_only.vepd, wall grain
    kn = kn_wall(E, R, thickness)
    kt = kn / kr
    pfile = os.path.join(lmptest.HERE, "param_files", "linear_only.vepd")
    r = lmptest.Run(args, "in.wheel_corner", variables={"pfile": pfile, "thick": thickness}).require_ok()
    d = r.table("corner.dat").rows()
    c.true(f"rows ({len(d)})", len(d) == 41)
    # corner points and the disks' centres (as in the deck)
    cr, cl = (0.025, yw), (-0.025, yw)
    p1 = (0.025 + 0.0015 * math.cos(math.pi / 6), yw - 0.0015 * math.sin(math.pi / 6))
    p2 = (-0.025 - 0.001 * math.cos(math.pi / 4), yw - 0.001 * math.sin(math.pi / 4))
    fcorner = []
    for p, q in ((p1, cr), (p2, cl)):
        dx, dy = p[0] - q[0], p[1] - q[1]
        dist = math.hypot(dx, dy)
        fn = kn * (R - dist)
        fcorner.append((fn * dx / dist, fn * dy / dist))
    # what an infinite bottom face (a line) would give atom 1: the fix's force is not that
    line_fy = -kn * (R - (yw - p1[1]))
    c.true(f"atom 1's force ({d[0]['fy1']:.4g}) differs from an infinite face's ({line_fy:.4g})",
           abs(d[0]["fy1"] - line_fy) > 0.5 * abs(line_fy))
    f3 = kn * (R - 0.0012)                       # right face, normal +x
    f4 = kn * (R - 0.0018)                       # bottom face, normal -y
    for row in d:
        s = int(row["step"])
        c.close(f"step {s}: atom 1 fx (corner)", row["fx1"], fcorner[0][0], rtol=1e-9)
        c.close(f"step {s}: atom 1 fy (corner)", row["fy1"], fcorner[0][1], rtol=1e-9)
        c.close(f"step {s}: atom 2 fx (corner)", row["fx2"], fcorner[1][0], rtol=1e-9)
        c.close(f"step {s}: atom 2 fy (corner)", row["fy2"], fcorner[1][1], rtol=1e-9)
        # atom 3: right face, spinning at omega = 100/s: vt = -R omega along t = (0, 1)
        fs3 = min(kt * s * R * 100.0 * dt, mu * f3)
        c.close(f"step {s}: atom 3 fx (face)", row["fx3"], f3, rtol=1e-9)
        c.close(f"step {s}: atom 3 fy (friction)", row["fy3"], fs3, rtol=1e-9, atol=1e-12)
        c.close(f"step {s}: atom 3 torque", row["tz3"], -R * fs3, rtol=1e-9, atol=1e-15)
        # atom 4: bottom face, sliding at vx = 1 m/s: t = (1, 0), Fs = -kt vx dt s, |Fs| <= mu Fn
        fs4 = -min(kt * s * 1.0 * dt, mu * f4)
        c.close(f"step {s}: atom 4 fy (face)", row["fy4"], -f4, rtol=1e-9)
        c.close(f"step {s}: atom 4 fx (friction)", row["fx4"], fs4, rtol=1e-9, atol=1e-12)
        c.close(f"step {s}: atom 4 torque", row["tz4"], -R * fs4, rtol=1e-9, atol=1e-15)
        c.close(f"step {s}: four wheel contacts", row["nwheel"], 4)
        c.close(f"step {s}: wheel force = -sum of the disks' fy / t",
                row["fwheel"], -(row["fy1"] + row["fy2"] + row["fy3"] + row["fy4"]) / thickness, rtol=1e-12)
        c.close(f"step {s}: wheel horizontal force = -sum of the disks' fx / t",
                row["fwheel_x"], -(row["fx1"] + row["fx2"] + row["fx3"] + row["fx4"]) / thickness, rtol=1e-12)
    c.true("atom 4 slides by the end", abs(d[-1]["fx4"]) == mu * f4 or
           abs(abs(d[-1]["fx4"]) - mu * f4) < 1e-9 * f4)
    c.true("atom 4 sticks at first", abs(d[5]["fx4"]) < mu * f4)
    r.cleanup()


def gauge(args, c):
    """Lateral deformation (in.wheel_gauge): the outermost disk edge within the gauge band,
    relative to its position when the wheel first carries the full load (the step at which
    the phase becomes 2); the absolute outline (outputs 22, 23)."""
    v, R, band, yg = 0.01, 0.0015, 0.0005, 0.005
    r = lmptest.Run(args, "in.wheel_gauge").require_ok()
    d = r.table("gauge.dat").rows()
    c.true(f"every step printed ({len(d)})", len(d) == 6001)
    full = [row for row in d if row["phase"] == 2]
    before = [row for row in d if row["phase"] < 2]
    c.true("the wheel carries the full load", len(full) > 10 and len(before) > 2)
    c.true("0 before the full load", all(row["gauge_left"] == 0 and row["gauge_right"] == 0 for row in before))
    tf = full[0]["t"]    # the step of the full-load event: the gauges' reference
    c.true(f"full load reached after the ramp (t = {tf:.5g})", tf >= 0.01)
    c.close("the first full-load row is the reference (0)", full[0]["gauge_left"], 0.0, atol=1e-15)
    for row in full:
        c.close(f"left gauge at t={row['t']:.5g}", row["gauge_left"], v * (row["t"] - tf), rtol=1e-9, atol=1e-14)
        c.close(f"right gauge at t={row['t']:.5g}", row["gauge_right"], v * (row["t"] - tf), rtol=1e-9, atol=1e-14)
    # the outline: atom 2 centred on the gauge line (edge x2 - R); atom 3's centre 0.5 R above
    # the band (chord sqrt(R^2 - (R/2)^2)); atom 4 (further out, above the band) ignored
    chord = math.sqrt(R * R - (0.5 * R) ** 2)
    for row in d:
        c.close(f"left outline at t={row['t']:.5g}", row["outline_left"], row["x2"] - R, rtol=1e-12)
        c.close(f"right outline at t={row['t']:.5g}", row["outline_right"], row["x3"] + chord, rtol=1e-12)
        c.close(f"atom 2 at t={row['t']:.5g}", row["x2"], -0.027 - v * row["t"], rtol=1e-9)
    after = [l.split()[1:] for l in r.stdout.splitlines() if l.startswith("AFTER ")]
    c.true("printed after displace_atoms + run 0", len(after) == 1)
    if after:
        g8, o23, x3 = map(float, after[0])
        c.close("right gauge after displace_atoms 1 mm + run 0 (not the cached value)", g8,
                d[-1]["gauge_right"] + 0.001, rtol=1e-9)
        c.close("right outline after displace_atoms + run 0", o23, x3 + chord, rtol=1e-12)
    r.cleanup()



def start(args, c):
    """The wheel's default start height clears every particle, corners and sides included
    (in.wheel_start): the lowest bottom over the disks reaching into its x range."""
    r = lmptest.Run(args, "in.wheel_start").require_ok()
    line = [l.split()[1:] for l in r.stdout.splitlines() if l.startswith("START ")]
    c.true("printed", len(line) == 1)
    wy, nw, fw, phase, fx2, fy2, fx3, fy3 = map(float, line[0])
    clear = max(0.003, 0.0025 + math.sqrt(0.0015**2 - 0.0005**2), 0.002 + math.sqrt(0.002**2 - 0.0015**2))
    c.close("start height = y2 + sqrt(R2^2 - dx2^2) (atom 2 beside the corner)", wy,
            0.0025 + math.sqrt(0.0015**2 - 0.0005**2), rtol=1e-12)
    c.close("start height = max over the disks", wy, clear, rtol=1e-12)
    c.true(f"no wheel contact at the start ({nw:g}, {fw:g} N/m, phase {phase:g})",
           nw == 0 and fw == 0 and phase == 0)
    c.true(f"no force on the disks beside the wheel ({fx2:g} {fy2:g} {fx3:g} {fy3:g})",
           fx2 == fy2 == fx3 == fy3 == 0.0)
    r.cleanup()
    # the geometry outputs 24-32: plate at the lowest disk bottom, 3 x the 80 mm sample,
    # centred; walls at the sample's sides (confined only); the 50 mm wheel centred, 50 mm high
    for mode, walls in (("unconfined", (0.0, 0.0)), ("confined", (-0.04, 0.04))):
        r = lmptest.Run(args, "in.wheel_start", variables={"mode": mode}).require_ok()
        g = [list(map(float, l.split()[1:])) for l in r.stdout.splitlines() if l.startswith("GEOMETRY ")]
        c.true(f"{mode}: geometry printed", len(g) == 1)
        want = [0.0, -0.12, 0.12, *walls, -0.025, 0.025, 0.05, 1.0 if mode == "confined" else 0.0]
        c.true(f"{mode}: geometry outputs 24-32 {g[0] if g else None} = {want}",
               len(g) == 1 and all(abs(a - b) <= 1e-15 for a, b in zip(g[0], want)))
        r.cleanup()


def inside(args, c):
    """Centres inside the wheel, the plate or a wall (in.wheel_inside): the particles have
    passed through, the nearest face may be the far one, so the run stops at once and
    names the deepest one (atom 2, 0.4 mm inside the wheel's side: overlap (R + 0.4 mm)/R
    = 1.2 radii; the others 1.15, 1.1, 1.125)."""
    pfile = os.path.join(lmptest.HERE, "param_files", "linear_only.vepd")
    r = lmptest.Run(args, "in.wheel_inside", variables={"pfile": pfile})
    out = r.stdout + r.stderr
    c.true("the run stops", r.returncode != 0)
    c.true("the message names the particle, the surface, the depth and the step",
           "ERROR: Fix wheel/track: particle 2 has passed through the wheel (its centre is inside it, "
           "overlap 1.2 radii) at step 0" in out)
    r.cleanup()


def kratio(args, c):
    """K_c bounds the vertical stiffness of a sticking side contact with kt > kn (wall
    k_ratio 0.1): the force approaches the load monotonically, without overshoot, and
    settles (in.wheel_kratio, alpha 0.3)."""
    P = 70.0
    w = tempfile.mkdtemp(prefix="asphalt-wheel-kratio-")
    with open(os.path.join(w, "kratio.vepd"), "w") as f:
        f.write("asphalt-dem-parameters 1\nunits si\nmaterial grain\nend\n"
                "linear grain grain\n  E 1.0e5\n  k_ratio 2.4\n  mu 0.5\nend\n"
                "wall grain\n  E 1.0e5\n  k_ratio 0.1\n  mu 0.9\nend\n")
    r = lmptest.Run(args, "in.wheel_kratio", workdir=w).require_ok()
    d = r.table("kratio.dat").rows()
    c.true(f"one wheel contact throughout", all(row["nwheel"] == 1 for row in d[1:]))
    fmax = max(row["fwheel"] for row in d)
    c.true(f"no force overshoot: max F - P = {fmax - P:.3g} N/m <= 1e-9 P", fmax <= P * (1 + 1e-9))
    up = all(b["fwheel"] >= a["fwheel"] - 1e-9 * P for a, b in zip(d, d[1:]))
    c.true("the force rises monotonically", up)
    c.close("settled at the load", d[-1]["fwheel"], P, rtol=1e-9)
    c.true(f"wheel at rest ({d[-1]['wheel_v']:.3g} m/s)", abs(d[-1]["wheel_v"]) < 1e-12)
    r.cleanup()


def pair(args, c):
    """With pair gran/vepd: the fix takes the pair's thickness (kn = 2 E t on the atoms,
    forces reported per unit thickness) and wall laws; its own file, if given, must agree:
    a copy of the same file does, another material does not (an error)."""
    E, R, ov = E_WALL, 0.0015, 0.0001
    for nofile in (0, 1):
        r = lmptest.Run(args, "in.wheel_pair", variables={"tpair": 0.5, "nofile": nofile}).require_ok()
        line = [l.split()[1:] for l in r.stdout.splitlines() if l.startswith("PAIR ")]
        c.true(f"printed (nofile {nofile})", len(line) == 1)
        fy, fplate, nplate = map(float, line[0])
        c.close(f"the atom gets kn(t = 0.5) * overlap (the pair's thickness; nofile {nofile})", fy,
                kn_wall(E, R, 0.5) * ov, rtol=1e-9)
        c.close(f"plate reaction per unit thickness = fy / t (nofile {nofile})", fplate, fy / 0.5, rtol=1e-12)
        c.true(f"one plate contact (nofile {nofile})", nplate == 1)
        c.true(f"no warning (nofile {nofile}: {lammps_warnings(r.stdout)})", not lammps_warnings(r.stdout))
        r.cleanup()
    # the same file under another name agrees (the same wall laws and materials)
    w = tempfile.mkdtemp(prefix="asphalt-wheel-pair-")
    src = os.path.join(lmptest.HERE, "..", "..", "potentials", "AC10.vepd")
    with open(src) as f, open(os.path.join(w, "copy.vepd"), "w") as g:
        g.write(f.read())
    r = lmptest.Run(args, "in.wheel_pair", workdir=w, variables={"pfile": "copy.vepd"}).require_ok()
    c.true(f"a copy of the pair's file agrees: no warning ({lammps_warnings(r.stdout)})", not lammps_warnings(r.stdout))
    r.cleanup()
    r = lmptest.Run(args, "in.wheel_pair", variables={"fmat": "mastic"})
    c.true("another material: an error",
           "ERROR: Fix wheel/track: atom type 1 is material 'mastic'" in r.stdout + r.stderr
           and "in pair_coeff of gran/vepd" in r.stdout + r.stderr)
    r.cleanup()


def full_fallback(args, c):
    """An unconfined packing creeps under the wheel so fast that the proportional servo never
    reaches (1 - full/tol) of the load: the full-load event (the reference) still comes at
    the end of the ramp, and full/wait later a warning says that the wheel lags; a run that
    ends before that says so."""
    ramp, wait, dt = 0.01, 0.01, 1.0e-5
    r = lmptest.Run(args, "in.wheel_pack", variables={"mode": "unconfined", "steps": 2500, "every": 10}).require_ok()
    d = r.table("pack.dat").rows()
    full = [row for row in d if row["phase"] == 2]
    c.true("the full-load event", len(full) > 0)
    c.true("a warning that says the wheel lags",
           "WARNING: Fix wheel/track: the wheel carries" in r.stdout and "after full/wait = 0.01 s" in r.stdout
           and "the wheel lags the load" in r.stdout)
    c.true(f"... below (1 - full/tol) of the load at the event ({full[0]['fwheel']:.5g} N/m)",
           full and full[0]["fwheel"] < 0.99 * 700.0)
    t0 = d[0]["t"]
    # the first contact is at the first step; the event at the end of the ramp (rows every 10 steps)
    tl = [row["t"] - t0 for row in full]
    c.true(f"the event at the end of the ramp ({tl[0] if tl else None})",
           full and ramp - dt <= tl[0] <= ramp + 11 * dt and
           all(row["phase"] < 2 for row in d if row["t"] - t0 < ramp - 2 * dt))
    m = re.search(r"WARNING: Fix wheel/track: the wheel carries .* at step \d+ \(loading time (\S+) s\)", r.stdout)
    c.true(f"the warning at ramp + full/wait ({m and m.group(1)})",
           m and abs(float(m.group(1)) - (ramp + wait)) <= 2 * dt)
    yfull = [row["rut_full"] + row["wheel_y"] for row in full]
    c.true("rut depth since full load = y_full - y_wheel (y_full fixed)", max(yfull) - min(yfull) < 1e-15)
    c.true("the gauges move from their reference", abs(full[-1]["gauge_left"]) > 0 and abs(full[-1]["gauge_right"]) > 0)
    r.cleanup()
    r = lmptest.Run(args, "in.wheel_pack", variables={"mode": "unconfined", "steps": 1500, "every": 100}).require_ok()
    c.true("a run that ends after the ramp with the wheel lagging says so at its end",
           "WARNING: Fix wheel/track: at the end of the run the wheel carries" in r.stdout)
    r.cleanup()


# --- a packing ------------------------------------------------------------------------

def confined(args, c):
    """Hexagonal packing squeezed by the wheel between the two walls (in.wheel_pack): the
    walls are pushed apart with equal and opposite forces, and wheel force = plate
    reaction + wall friction (no gravity)."""
    P = 700.0
    r = lmptest.Run(args, "in.wheel_pack", variables={"steps": 6000}).require_ok()
    d = r.table("pack.dat").rows()
    end = d[-1]
    c.close("wheel force = load", end["fwheel"], P, rtol=1e-4)
    c.close("force balance: wheel = plate + walls (vertical)", end["fplate"] + end["fwalls_y"],
            end["fwheel"], rtol=1e-4)
    c.true(f"the walls carry vertical friction ({end['fwalls_y']:.4g} N/m)", abs(end["fwalls_y"]) > 1e-3 * P)
    c.true(f"left wall pushed outward (-x): {end['fleft']:.4g} N/m", end["fleft"] < -0.01 * P)
    c.true(f"right wall pushed outward (+x): {end['fright']:.4g} N/m", end["fright"] > 0.01 * P)
    c.close("wall forces equal and opposite", end["fleft"], -end["fright"], rtol=1e-6)
    c.true(f"wall contacts ({end['nwalls']:g}): the ends of the two bottom A rows", end["nwalls"] == 4)
    c.true(f"wheel contacts ({end['nwheel']:g})", 10 <= end["nwheel"] <= 12)
    c.true(f"at rest: wheel |v| = {abs(end['wheel_v']):.3g} < 1e-4 m/s", abs(end["wheel_v"]) < 1e-4)
    c.true("full load carried", end["phase"] == 2)
    # every row: the same balance within the kinetic residue while the packing settles
    for row in d:
        if row["t"] >= 0.03:
            c.close(f"balance at t={row['t']:.4g}", row["fplate"] + row["fwalls_y"], row["fwheel"], rtol=2e-3)
            c.close(f"walls at t={row['t']:.4g}", row["fleft"], -row["fright"], rtol=1e-6)
    r.cleanup()


def mpi(args, c):
    """Serial and mpirun -np 2 give the same history; mid-run the rank boundary moves
    (balance) so that disks carrying rig histories migrate."""
    v = {"n1": 1500, "steps": 1500, "every": 10}
    s = lmptest.Run(args, "in.wheel_pack", variables=v).require_ok()
    p = lmptest.Run(args, "in.wheel_pack", np=2, variables=dict(v, procs="1 2 1", split=0.2756)).require_ok()
    nlocal = [l for l in p.stdout.splitlines() if l.startswith("Nlocal:")]
    c.true(f"the rank boundary moved between the runs: {nlocal}", len(nlocal) == 2 and nlocal[0] != nlocal[1])
    a, b = s.table("pack.dat").rows(), p.table("pack.dat").rows()
    c.true(f"same rows ({len(a)}, {len(b)}): 151 per run", len(a) == len(b) == 302)
    for ra, rb in zip(a, b):
        c.close(f"rut depth at t={ra['t']:.4g}", rb["rut_contact"], ra["rut_contact"], atol=1e-13)
        c.close(f"wheel y at t={ra['t']:.4g}", rb["wheel_y"], ra["wheel_y"], atol=1e-13)
        for k in ("fwheel", "fplate", "fleft", "fright", "fwalls_y"):
            c.close(f"{k} at t={ra['t']:.4g}", rb[k], ra[k], atol=1e-9 * 700.0)
        c.close(f"wheel contacts at t={ra['t']:.4g}", rb["nwheel"], ra["nwheel"])
    c.true("the wheel moved (rut depth > 0.1 mm)", a[-1]["rut_contact"] > 1e-4)
    s.cleanup()
    p.cleanup()
    # unconfined, load 150: the collective paths of the full-load event (here at full/wait,
    # t = 0.02 s) and the gauges; the collapsing packing amplifies round-off beyond ~0.023 s
    v = {"mode": "unconfined", "extra": "load 150", "steps": 2250, "every": 10}
    s = lmptest.Run(args, "in.wheel_pack", variables=v).require_ok()
    p = lmptest.Run(args, "in.wheel_pack", np=2, variables=dict(v, procs="1 2 1")).require_ok()
    a, b = s.table("pack.dat").rows(), p.table("pack.dat").rows()
    c.true(f"unconfined: same rows ({len(a)}, {len(b)})", len(a) == len(b) == 226)
    for ra, rb in zip(a, b):
        c.close(f"unconfined: phase at t={ra['t']:.4g}", rb["phase"], ra["phase"])
        for k in ("rut_full", "rut_contact", "wheel_y", "gauge_left", "gauge_right"):
            c.close(f"unconfined: {k} at t={ra['t']:.4g}", rb[k], ra[k], atol=1e-12)
        c.close(f"unconfined: fwheel at t={ra['t']:.4g}", rb["fwheel"], ra["fwheel"], atol=1e-9 * 150.0)
    c.true("unconfined: full load carried", a[-1]["phase"] == 2)
    c.true(f"unconfined: the gauges moved ({a[-1]['gauge_left']:.3g}, {a[-1]['gauge_right']:.3g} m)",
           abs(a[-1]["gauge_left"]) > 1e-7 and abs(a[-1]["gauge_right"]) > 1e-7)
    s.cleanup()
    p.cleanup()


def restart(args, c):
    """run 2N == run N + write_restart + (new lmp) read_restart + run N, with N in the
    load ramp and N after the full load (no velocity-dependent pair damping, so that the
    re-evaluated forces at the start of a run are exactly those of the step before).
    Not bitwise: read_restart's run sorts the atoms at its start, so sums run in another
    order; the tolerances are round-off (a lost history or wheel velocity is 1e-6 m)."""
    v = {"gn": 0, "gt": 0, "every": 10}
    ref = lmptest.Run(args, "in.wheel_pack", variables=dict(v, steps=3000)).require_ok()
    a = {row["t"]: row for row in ref.table("pack.dat").rows()}
    for n in (600, 1500):
        w = tempfile.mkdtemp(prefix="asphalt-wheel-restart-")
        lmptest.Run(args, "in.wheel_pack", workdir=w, variables=dict(v, steps=n, phase="write")).require_ok()
        extra = "full/tol 0.01 wheel/width 0.04" if n == 1500 else "full/tol 0.01"
        r = lmptest.Run(args, "in.wheel_pack", workdir=w,
                        variables=dict(v, steps=3000 - n, phase="read", extra=extra)).require_ok()
        if n == 1500:
            c.true("a wheel/width given after read_restart is ignored, with a warning",
                   "WARNING: Fix wheel/track: the rig's geometry and the wheel's state come from the restart"
                   in r.stdout and "the wheel is 0.05 m wide" in r.stdout)
        c.true(f"N={n}: the fix's state was read", "Resetting global fix info from restart file" in r.stdout
               and "Resetting peratom fix info from restart file" in r.stdout)
        b = r.table("pack.dat").rows()
        c.true(f"N={n}: rows after the restart ({len(b)})", len(b) == (3000 - n) // 10 + 1)
        for rb in b:
            ra = a[rb["t"]]
            for k in ("pnow", "phase", "nwheel"):
                c.close(f"N={n}: {k} at t={rb['t']:.4g}", rb[k], ra[k])
            for k in ("rut_full", "rut_contact", "wheel_y"):
                c.close(f"N={n}: {k} at t={rb['t']:.4g}", rb[k], ra[k], atol=1e-14)
            c.close(f"N={n}: wheel_v at t={rb['t']:.4g}", rb["wheel_v"], ra["wheel_v"], rtol=1e-9, atol=1e-12)
            for k in ("fwheel", "fplate", "fleft", "fwalls_y", "gauge_left"):
                c.close(f"N={n}: {k} at t={rb['t']:.4g}", rb[k], ra[k], rtol=1e-9, atol=1e-12)
        c.true(f"N={n}: the ramp continues", n >= 1000 or any(0 < rb["pnow"] < 700 for rb in b))
        r.cleanup()
    ref.cleanup()


def plate_mu(args, c):
    """Keyword plate/mu (in.plate_mu): a disk sliding on the plate has its friction capped
    at plate/mu Fn, one sliding under the wheel at the wall law's mu Fn; plate/mu 0: no
    friction on the plate at all."""
    R, dt, E, kr, mu = 0.002, 1.0e-5, 1.0e5, 2.4, 0.5
    kn = kn_wall(E, R)
    kt = kn / kr
    fn = kn * 0.0002
    pfile = os.path.join(lmptest.HERE, "param_files", "linear_only.vepd")
    for pmu in (0.1, 0.0):
        r = lmptest.Run(args, "in.plate_mu", variables={"pfile": pfile, "pmu": pmu}).require_ok()
        d = r.table("plate_mu.dat").rows()
        c.true(f"plate/mu {pmu}: rows ({len(d)})", len(d) == 61)
        for row in d:
            s = int(row["step"])
            c.close(f"plate/mu {pmu}, step {s}: the plate's normal force", row["fy1"], fn, rtol=1e-9)
            c.close(f"plate/mu {pmu}, step {s}: the plate's friction, capped at plate/mu Fn", row["fx1"],
                    -min(kt * s * dt, pmu * fn), rtol=1e-9, atol=1e-12)
            c.close(f"plate/mu {pmu}, step {s}: the wheel's friction, capped at the wall law's mu Fn", row["fx2"],
                    -min(kt * s * dt, mu * fn), rtol=1e-9, atol=1e-12)
        c.true(f"plate/mu {pmu}: both slide by the end, at their own caps",
               abs(abs(d[-1]["fx1"]) - pmu * fn) <= 1e-9 * fn and abs(abs(d[-1]["fx2"]) - mu * fn) <= 1e-9 * fn)
        r.cleanup()


def lammps_warnings(stdout):
    """The WARNING lines of a run, but LAMMPS 2025's own about a deck without time
    integration (in.wheel_pair has none on purpose)."""
    return [l for l in stdout.splitlines() if "WARNING" in l and "No fixes with time integration" not in l]


def dump_frames(path):
    """Frames of a dump file: step -> its atom lines, as written (%.17g)."""
    frames, lines, i = {}, open(path).read().split("\n"), 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            n = int(lines[i + 3])
            frames[int(lines[i + 1])] = lines[i + 9:i + 9 + n]
            i += 9 + n
        else:
            i += 1
    return frames


def slide_restart(args, c):
    """Sliding contacts (the plate's, the wall's and a pair gran/vepd linear contact, their
    histories rescaled to |kt h| = mu F_n) across a run's set-up and a restart file: the
    set-up re-evaluates exactly the forces of the step before, so `run 1` + `run 0` prints
    the same forces twice and a run continued from a restart file is the uninterrupted
    run, bit for bit.  (A Coulomb-capped force F_s mu F_n/|F_s| is not -kt h of the
    rescaled h in the last bits: the set-up recomputed it differently, and a confined
    scene's resumed run drifted from its uninterrupted one.)"""
    r = lmptest.Run(args, "in.slide_restart", variables={"phase": "rerun", "steps": 60}).require_ok()
    step = {l.split()[1]: l.split()[2:] for l in r.stdout.splitlines() if l.startswith("STEP ")}
    setup = {l.split()[1]: l.split()[2:] for l in r.stdout.splitlines() if l.startswith("SETUP ")}
    bad = [k for k in step if setup.get(k) != step[k]]
    c.true(f"run 1 + run 0, 60 times: the set-up's forces are the step's ({len(step)} steps; differ at "
           f"steps {bad[:5]})", len(step) == 60 and not bad)
    c.true("disk 3 slides down the wall (its friction is mu F_n = 1 N against the 4 N pull)",
           abs(float(step["60"][7]) + 3.0) < 1e-9)
    r.cleanup()
    w = tempfile.mkdtemp(prefix="asphalt-wheel-slide-")
    lmptest.Run(args, "in.slide_restart", workdir=w, variables={"steps": 40, "every": 1}).require_ok()
    ref = dump_frames(os.path.join(w, "state.dump"))
    os.rename(os.path.join(w, "state.dump"), os.path.join(w, "ref.dump"))
    bad = []
    for n in range(10, 35):
        lmptest.Run(args, "in.slide_restart", workdir=w,
                    variables={"steps": 40, "phase": "read", "file": f"slide.restart.{n}"}).require_ok()
        got = dump_frames(os.path.join(w, "state.dump"))
        diff = [s for s in sorted(got) if s >= n and got[s] != ref.get(s)]
        if diff or max(got) != 40:
            bad.append((n, diff[:1]))
    c.true(f"continued from the restart file of each of steps 10-34: the uninterrupted run, bit for bit "
           f"(differ: restart step, first step {bad[:5]})", not bad)


CASES = {
    "single_static": single_static,
    "thickness": lambda a, c: single_static(a, c, thickness=0.5),
    "cyclic": cyclic,
    "haversine": haversine,
    "corner": corner,
    "corner_thickness": lambda a, c: corner(a, c, thickness=0.5),
    "gauge": gauge,
    "start": start,
    "inside": inside,
    "kratio": kratio,
    "pair": pair,
    "full_fallback": full_fallback,
    "confined": confined,
    "mpi": mpi,
    "restart": restart,
    "slide_restart": slide_restart,
    "plate_mu": plate_mu,
}

if __name__ == "__main__":
    args = lmptest.parse_args()
    c = lmptest.Checker(f"wheel.{args.case}")
    CASES[args.case](args, c)
    c.finish()
