"""Deck tests of fix damping/cundall (seed Eqs. 1-2) against closed forms."""

import math
import os
import asphalt_io
import lmptest

F = (1.0e-3, -2.0e-3)   # in.damping_force: fix addforce
DT = 1.0e-4


def v_exact(t, m, f, gamma):
    # Velocity Verlet: the first half step sees v = 0 (no damping), every later force
    # evaluation sees v along F, so the force is (1 - gamma) F:
    #   v(t) = (1 - gamma) F t / m + gamma F dt / (2 m)
    return (1.0 - gamma) * f * t / m + gamma * f * DT / (2.0 * m)


def v_exact_host(t, m, f, gamma):
    # LAMMPS 2023+'s own fix damping/cundall damps when f.v >= 0, so also the first half
    # step at v = 0 (ours follows seed Eq. 1 literally: sign(0) = 0, no damping at rest):
    #   v(t) = (1 - gamma) F t / m
    return (1.0 - gamma) * f * t / m


def constant_force(args, c, style="damping/cundall", exact=v_exact):
    gamma = 0.05
    r = lmptest.Run(args, "in.damping_force", variables={"gamma": gamma, "tscale": 0.5,
                                                          "dampstyle": style}).require_ok()
    d = r.table("force.dat")
    c.true("force.dat has rows", len(d["t"]) == 11)
    for t, m, v1x, v1y, v2x, v3x in zip(d["t"], d["m"], d["v1x"], d["v1y"], d["v2x"], d["v3x"]):
        if t == 0.0:
            continue
        c.close(f"{style}: type 1 vx at t={t}", v1x, exact(t, m, F[0], gamma), rtol=1e-12)
        c.close(f"{style}: type 1 vy at t={t}", v1y, exact(t, m, F[1], gamma), rtol=1e-12)
        c.close(f"{style}: type 2 (scale 0.5) vx at t={t}", v2x, exact(t, m, F[0], 0.5 * gamma), rtol=1e-12)
        c.close(f"{style}: type 3 (scale 1) vx at t={t}", v3x, exact(t, m, F[0], gamma), rtol=1e-12)
        # the damping must act: undamped velocity is F t / m, 5 % more
        c.true(f"damped slower than undamped at t={t}", v1x < 0.96 * F[0] * t / m)
    r.cleanup()


def atom_variable_scale(args, c):
    gamma = 0.05
    r = lmptest.Run(args, "in.damping_force", variables={"gamma": gamma, "use_var": 1}).require_ok()
    d = r.table("force.dat")
    for t, m, v1x, v2x, v3x in zip(d["t"], d["m"], d["v1x"], d["v2x"], d["v3x"]):
        if t == 0.0:
            continue
        c.close(f"type 1 (v_ scale 0) vx at t={t}", v1x, F[0] * t / m, rtol=1e-12)
        c.close(f"type 2 (v_ scale 0) vx at t={t}", v2x, F[0] * t / m, rtol=1e-12)
        c.close(f"type 3 (v_ scale 2) vx at t={t}", v3x, v_exact(t, m, F[0], 2 * gamma), rtol=1e-12)
    r.cleanup()


def extrema(t, x):
    """Times and values of the local extrema of |x| (parabola through 3 samples)."""
    out = []
    for i in range(1, len(x) - 1):
        a, b, cc = abs(x[i - 1]), abs(x[i]), abs(x[i + 1])
        if b >= a and b > cc:
            h = t[i] - t[i - 1]
            den = a - 2 * b + cc
            s = 0.5 * (a - cc) / den if den != 0 else 0.0
            out.append((t[i] + s * h, b - 0.25 * (a - cc) * s))
    return out


def spring(args, c):
    gamma = 0.05
    r = lmptest.Run(args, "in.damping_spring", variables={"gamma": gamma}).require_ok()
    d = r.table("spring.dat")
    k, m = 1.11, d["m"][0]
    ext = extrema(d["t"], d["x"])
    c.true(f"at least 8 half cycles (found {len(ext)} extrema)", len(ext) >= 8)
    # amplitude after each half cycle: accelerating towards the tether the force is
    # (1-gamma) k x, braking it is (1+gamma) k x; energy balance over the two quarters
    # gives A_{j+1} = A_j sqrt((1-gamma)/(1+gamma)).
    ratio = math.sqrt((1 - gamma) / (1 + gamma))
    amps = [abs(d["x"][0])] + [a for _, a in ext]
    for j in range(len(amps) - 1):
        c.close(f"amplitude ratio of half cycle {j}", amps[j + 1] / amps[j], ratio, rtol=2e-4)
    c.close("amplitude after all half cycles", amps[-1], amps[0] * ratio ** (len(amps) - 1), rtol=1e-3)
    # half period: one quarter with stiffness (1-gamma)k, one with (1+gamma)k
    half = 0.5 * math.pi * (math.sqrt(m / ((1 - gamma) * k)) + math.sqrt(m / ((1 + gamma) * k)))
    times = [tt for tt, _ in ext]
    for j in range(1, len(times)):
        c.close(f"half period {j}", times[j] - times[j - 1], half, rtol=1e-3)
    # without damping the amplitude must stay (the test can tell the difference)
    r0 = lmptest.Run(args, "in.damping_spring", variables={"gamma": 0.0}).require_ok()
    d0 = r0.table("spring.dat")
    ext0 = extrema(d0["t"], d0["x"])
    c.close("undamped amplitude kept", ext0[-1][1], abs(d0["x"][0]), rtol=1e-4)
    r.cleanup()
    r0.cleanup()


def mpi(args, c):
    serial = lmptest.Run(args, "in.damping_mpi", np=1).require_ok()
    par = lmptest.Run(args, "in.damping_mpi", np=2).require_ok()
    c.true("mpirun -np 2 ran on 2 ranks", "2 by 1 by 1 MPI processor grid" in par.stdout
           or "1 by 2 by 1 MPI processor grid" in par.stdout)
    a, b = (asphalt_io.last_frame(r.path("final.dump"), arrays=False).rows for r in (serial, par))
    c.true("same atom count", len(a) == len(b) == 400)
    diff = sum(1 for ra, rb in zip(a, b) if ra != rb)
    c.true(f"serial and 2 ranks write the same final state ({diff} of {len(a)} rows differ)", diff == 0)
    moved = max(abs(r[4]) for r in a)
    c.true("particles moved", moved > 0.0)
    serial.cleanup()
    par.cleanup()


def host_damping_kept(args, c):
    """The plugin in a LAMMPS that has its own fix damping/cundall (plugin_host with
    ASPHALT_HOST_DAMPING=1): the host's is kept -- the plain name reaches it --, and
    ours works as damping/cundall/asphalt."""
    os.environ["ASPHALT_HOST_DAMPING"] = "1"
    r = lmptest.Run(args, "in.damping_force", variables={"gamma": 0.05, "tscale": 0.5})
    out = r.stdout + r.stderr
    c.true("the plugin says it keeps the host's fix",
           "this LAMMPS has its own fix damping/cundall; it is kept, and asphalt-dem's is fix "
           "damping/cundall/asphalt" in out)
    c.true("the plain name is the host's", r.returncode != 0 and "HOST_DAMPING_CALLED" in out)
    r.cleanup()
    constant_force(args, c, "damping/cundall/asphalt")


def host_builtin_same(args, c):
    """The plugin in a LAMMPS that has its own fix damping/cundall (LAMMPS 2025's lmp with
    the plugin loaded): the host's fix is kept under the plain name and ours is
    damping/cundall/asphalt; each matches its closed form, the two differ only by the
    first half step of a particle at rest (the host damps at v = 0, ours does not: seed
    Eq. 1, sign(0) = 0), and on a particle moving from the start they are the same."""
    r = lmptest.Run(args, "in.damping_force", variables={"gamma": 0.05}).require_ok()
    c.true("the plugin says it keeps the host's fix",
           "this LAMMPS has its own fix damping/cundall; it is kept, and asphalt-dem's is fix "
           "damping/cundall/asphalt" in r.stdout)
    r.cleanup()
    constant_force(args, c, "damping/cundall", exact=v_exact_host)
    constant_force(args, c, "damping/cundall/asphalt")
    # moving from the start (v0 along F): the same damping to round-off, and the closed
    # form v(t) = v0 + (1 - gamma) F t / m
    v0, gamma, tables = 0.5, 0.05, []
    for style in ("damping/cundall", "damping/cundall/asphalt"):
        run = lmptest.Run(args, "in.damping_force", variables={"gamma": gamma, "tscale": 0.5, "v0": v0,
                                                                "dampstyle": style}).require_ok()
        tables.append(run.table("force.dat"))
        run.cleanup()
    host, ours = tables
    for k, v0k, fk, g in (("v1x", v0, F[0], gamma), ("v1y", -2 * v0, F[1], gamma), ("v2x", v0, F[0], 0.5 * gamma),
                          ("v3x", v0, F[0], gamma)):
        for t, m, vh, vo in zip(ours["t"], ours["m"], host[k], ours[k]):
            c.close(f"moving {k} at t={t}: the host's fix and ours", vo, vh, rtol=1e-14)
            c.close(f"moving {k} at t={t}: closed form", vo, v0k + (1.0 - g) * fk * t / m, rtol=1e-12)


def fused(args, c):
    """-var fused yes (fix damping/cundall/asphalt ... integrate disc gravity ...: one walk)
    gives the separate fixes' run (fix nve/sphere disc, fix gravity, the damping, fix
    enforce2d) to the bit: every column of PREFIX.rut.dat but the cpu clock, in both 2D
    scenes, statically and cyclically (the weight holds the sample between passes), and
    over a restart file (the signs of the damping go on)."""
    import subprocess
    import tempfile
    root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    sample = os.path.join(root, "tests", "lammps", "regression", "sample_60x25_s1.data")
    work = tempfile.mkdtemp(prefix="asphalt-fused-")

    def run(scene, prefix, extra):
        cmd = [*lmptest.shlex.split(args.lmp), "-in", f"in.{scene}", "-var", "sample", sample, "-var", "every", "50",
               "-var", "prefix", os.path.join(work, prefix), "-log", "none", "-screen", "none", "-nocite", *extra]
        r = subprocess.run(cmd, cwd=os.path.join(root, "examples", scene), capture_output=True, text=True, timeout=600)
        c.true(f"{prefix} runs ({r.stdout[-300:]}{r.stderr[-300:]})", r.returncode == 0)
        return asphalt_io.read_table(os.path.join(work, prefix + ".rut.dat"), arrays=False)

    for scene, extra in (("confined", ("-var", "time", "0.3")), ("unconfined", ("-var", "time", "0.3")),
                         ("unconfined", ("-var", "time", "1.5", "-var", "loading", "cyclic", "-var", "mscale", "100"))):
        tag = f"{scene}{'_cyclic' if 'cyclic' in extra else ''}"
        a = run(scene, tag + "_apart", (*extra, "-var", "fused", "no"))
        b = run(scene, tag + "_fused", extra)
        same = [k for k in a.names if k != "cpu" and a[k] == b[k]]
        c.true(f"{tag}: fused = apart to the bit, every column but cpu ({len(a['step'])} rows; differ: "
               f"{sorted(set(a.names) - set(same) - {'cpu'})})", set(same) == set(a.names) - {"cpu"} and len(a["step"]) > 10)
        c.true(f"{tag}: the run moved the sample (rut up to {max(a['rut_contact']):.3e} m)", max(a["rut_contact"]) > 0)
    # over a restart file: apart to 0.15 s, then on to 0.3 s fused, against fused throughout
    run("confined", "parts", ("-var", "time", "0.15", "-var", "restart", "1000", "-var", "fused", "no"))
    p = run("confined", "parts", ("-var", "time", "0.3", "-var", "resume", "yes"))
    w = run("confined", "whole", ("-var", "time", "0.3"))
    # (a restart file reorders the atoms: the outline's means, sums over chords in the atoms'
    # order, may differ in the last digits, as for any resumed run: tools.run_deck)
    differ = {k: max(abs(x - y) / max(abs(y), 1e-300) for x, y in zip(p[k], w[k]))
              for k in w.names if k != "cpu" and p[k] != w[k]}
    c.true(f"resumed fused from an apart run's restart file: the rows of fused throughout ({len(p['step'])} rows; "
           f"differ: {differ})", len(p["step"]) == len(w["step"]) and all(v < 1e-8 for v in differ.values())
           and not {"rut_contact", "wheel_force", "intact", "broken"} & set(differ))
    if not args.keep:
        import shutil
        shutil.rmtree(work, ignore_errors=True)


CASES = {"fused": fused, "host_builtin_same": host_builtin_same, "alias": lambda a, c: constant_force(a, c, "damping/cundall/asphalt"),
         "host_damping_kept": host_damping_kept, "constant_force": constant_force, "atom_variable_scale": atom_variable_scale,
         "spring": spring, "mpi": mpi}

if __name__ == "__main__":
    args = lmptest.parse_args()
    c = lmptest.Checker(f"damping.{args.case}")
    CASES[args.case](args, c)
    c.finish()
