#!/usr/bin/env python3
"""Error against run time of a wheel-tracking scene (issue 7).  Runs a deck of examples/
at a ladder of numerical settings -- density (mass) scaling factor and time step -- and
reports, for each, the wall time and the error against the most accurate run (the first
of the ladder): the rut-depth history (largest and RMS difference over time, relative to
the reference's final rut depth; the largest also after the first 10 % of the loading,
once the load is taken up), intact bonds at the end, the wall forces (confined) or the
lateral deformation (unconfined) at the end.  Writes a markdown table, a JSON file (read
by tools/expected_error.py, which the decks call at their end) and a log-log PNG of
error against run time.

  accuracy_study.py --sample FILE [--scene confined] [--time 20]
                    [--ladder 1:0.5c,100:0.5c,1e4:0.5c,1e4:0.9c] [--out study]
                    [--var NAME VALUE ...]

The 3D scenes (--scene confined_3d, unconfined_3d: the rolling wheel) read PREFIX.rut3d.dat
and compare, besides the rut-depth history, the device's reading: the rut depth at the
middle station after each of the wheel's crossings (its per-pass rut depth).  --var passes
further deck variables (the 3D demo slab's travel, width).

A ladder entry is mscale:dt, dt in seconds or as a fraction of the critical estimate
("0.5c"): the packing's guaranteed-stable time step that pair gran/vepd prints at
set-up, at that density scaling (it grows with sqrt(mscale))."""

import argparse
import json
import os
import re
import subprocess
import sys
import time

import numpy as np

import asphalt_io

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def rolling(scene):
    """The 3D decks of the rolling wheel (confined_3d, unconfined_3d): PREFIX.rut3d.dat;
    the others, the 2D ones and the slice (slice_3d, the 2D deck on spheres): PREFIX.rut.dat."""
    return scene in ("confined_3d", "unconfined_3d")


def table_path(scene, prefix):
    return prefix + (".rut3d.dat" if rolling(scene) else ".rut.dat")


DECK_VARS = []    # --var NAME VALUE pairs, for every run


def confined(scene):
    """A confined scene (the slice: its -var mode, confined by default)."""
    if scene.startswith("slice"):
        return dict(DECK_VARS).get("mode", "confined") == "confined"
    return scene.startswith("confined")


def deck_cmd(lmp, scene, sample, t_load, mscale, dt, prefix, every, loading="static"):
    return [*lmp.split(), "-in", f"in.{scene}", "-var", "sample", os.path.abspath(sample),
            "-var", "loading", loading, *[w for nv in DECK_VARS for w in ("-var", *nv)],
            "-var", "time", repr(t_load), "-var", "mscale", repr(mscale), "-var", "dt", repr(dt),
            "-var", "every", str(every), "-var", "prefix", os.path.abspath(prefix),
            "-log", os.path.abspath(prefix) + ".log", "-screen", "none", "-nocite"]


def critical(lmp, examples, scene, sample, mscale, work):
    """The packing's guaranteed-stable time step at this density scaling (0-step run)."""
    prefix = os.path.join(work, f"probe_{mscale:g}")
    subprocess.run(deck_cmd(lmp, scene, sample, 0.0, mscale, 1e-9, prefix, 1),
                   cwd=os.path.join(examples, scene), check=True)
    with open(prefix + ".log") as f:
        m = re.search(r"the packing is stable below (\S+)", f.read())
    if not m:
        sys.exit("accuracy_study.py: pair gran/vepd printed no stability bound")
    return float(m.group(1))


def run(lmp, examples, scene, sample, t_load, mscale, dt, prefix, reuse, rows=400, loading="static"):
    """Wall time and rut.dat of one run.  reuse: a complete PREFIX.rut.dat of an earlier
    study is taken as it is, with its last CPU time as the wall time."""
    path = table_path(scene, prefix)
    every = max(1, int(round(t_load / dt / rows)))
    if reuse and os.path.exists(path):
        d = asphalt_io.read_table(path)
        if len(d["t"]) and d["t"][-1] >= t_load - (every + 2) * dt:    # the last row of a full run
            return float(d["cpu"][-1]), d
    t0 = time.time()
    subprocess.run(deck_cmd(lmp, scene, sample, t_load, mscale, dt, prefix, every, loading),
                   cwd=os.path.join(examples, scene), check=True)
    return time.time() - t0, asphalt_io.read_table(path)


def cpu_time(prefix):
    """The CPU time of a run's time-stepping loops, from its log: LAMMPS's loop time
    times its CPU use (the wall time of a run that shares the machine overstates its
    cost; the set-up, a second or so, is not in it)."""
    with open(prefix + ".log") as f:
        text = f.read()
    loops = re.findall(r"Loop time of (\S+) on \d+ procs for (\d+) steps", text)
    use = re.findall(r"^(\S+)% CPU use with", text, re.M)
    if not loops or len(use) != len(loops):
        return None
    return sum(float(t) * float(u) / 100.0 for (t, _), u in zip(loops, use))


def errors(ref, d, scene, loading="static"):
    t = ref["t"]
    rut = np.interp(t, d["t"], d["rut_contact"])
    scale = abs(ref["rut_contact"][-1]) or 1.0
    e = (rut - ref["rut_contact"]) / scale
    late = t >= 0.1 * t[-1]
    out = {"rut_max": float(np.max(np.abs(e))), "rut_rms": float(np.sqrt(np.mean(e * e))),
           "rut_max_late": float(np.max(np.abs(e[late]))), "rut_end": float(e[-1]),
           "intact": int(d["intact"][-1] - ref["intact"][-1])}
    if confined(scene):
        a, b = ref["wall_left"][-1] - ref["wall_right"][-1], d["wall_left"][-1] - d["wall_right"][-1]
    elif "lateral_left" in ref:
        a, b = ref["lateral_left"][-1] + ref["lateral_right"][-1], d["lateral_left"][-1] + d["lateral_right"][-1]
    else:    # (the 3D table has no lateral gauges)
        a = b = 0.0
    out["side"] = float((b - a) / a) if a else 0.0
    if "mid_passes" in ref:
        # 3D: the device's reading, the rut depth at the middle station after each crossing
        # (the first crossing is the reading's zero: the readings are from the second on)
        r_ref, r_run = mid_station(ref), mid_station(d)
        n = min(len(r_ref), len(r_run))
        if n >= 2 and r_ref[n - 1]:
            out["mid_max"] = float(max(abs(r_run[k] - r_ref[k]) for k in range(1, n)) / abs(r_ref[n - 1]))
            out["mid_passes"] = n - 1
    if loading == "cyclic":
        # cyclic: the rut depth under each pass's peak load (tools/study_tables.py), per pass
        import study_tables
        p_ref = {n: pk for n, pk, _ in study_tables.cyclic_passes(ref)}
        p_run = {n: pk for n, pk, _ in study_tables.cyclic_passes(d)}
        common = sorted(set(p_ref) & set(p_run))
        if common:
            s = abs(p_ref[common[-1]]) or 1.0
            out["peak_max"] = float(max(abs(p_run[n] - p_ref[n]) for n in common) / s)
            out["peak_passes"] = len(common)
    return out


def mid_station(d):
    """The rut depth at the middle station after the 1st, 2nd, ... crossing (3D tables):
    rut_mid on the first row that counts that many crossings."""
    out = []
    for k, r in zip(d["mid_passes"], d["rut_mid"]):
        while len(out) < int(k):
            out.append(float(r))
    return out


def parse_ladder(text):
    out = []
    for item in text.split(","):
        ms, dt = item.split(":")
        out.append((float(ms), dt))
    return out


def plot(table, scene, t_load, png):
    plt = asphalt_io.pyplot()
    fig, ax = plt.subplots(figsize=(9.0, 4.4))
    marks = (("rut_max", "o", "C0", "largest, over the whole loading"),
             ("rut_max_late", "^", "C2", "largest after the first 10 % (load taken up)"),
             ("rut_rms", "s", "C1", "RMS"))
    if any("peak_max" in row for row in table):    # cyclic: the error that the study quotes
        marks += (("peak_max", "D", "C3", "under each pass's peak, largest over the passes"),)
    for k, row in enumerate(table[1:]):
        for key, mk, col, lab in marks:
            if key in row:
                ax.loglog(row.get("cpu") or row["wall"], max(row[key], 1e-5), mk, color=col, label=lab if k == 0 else None)
        ax.annotate(f"x{row['mscale']:g}, {row['dt_fraction'] or 0:g}c",
                    (row.get("cpu") or row["wall"], max(row["rut_max"], 1e-5)),
                    fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax.axvline(table[0].get("cpu") or table[0]["wall"], color="grey", lw=0.8, ls="--",
               label="the reference run's CPU time")
    ax.axhline(0.01, color="grey", lw=0.6, ls=":", label="1 %")
    ax.set_xlabel("CPU time (s, one core; wall time where the log has none)")
    ax.set_ylabel("rut-depth error (relative to the final rut depth)")
    ax.set_title(f"{scene}: error against run time ({t_load:g} s of loading)\n"
                 f"labels: density scaling, dt as a fraction of the critical estimate", fontsize=9)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.grid(True, which="both", alpha=0.3)
    asphalt_io.save_figure(fig, png)


def physics_of(prefix, law_given=None):
    """(contact-law version, gravity, the parameter file's SHA-256) of a run: from the
    deck's last line in its log (or law_given, for runs of a deck that did not print it)
    and its manifest (tools/expected_error.py quotes a study only for runs of the same)."""
    with open(prefix + ".log") as f:
        m = re.search(r"^(?:3D )?wheel-tracking run done: .*contact law version (\d+)", f.read(), re.M)
    with open(prefix + ".manifest.json") as f:
        manifest = json.load(f)
    gravity, params_sha = manifest["numerics"]["gravity"], manifest["parameter_file"]["sha256"]
    if m is None and law_given is None:
        raise asphalt_io.InputError(f"{prefix}.log: no 'contact law version' in the deck's last line "
                                    f"(a run of an older deck: give --law-version)")
    return int(m.group(1)) if m else law_given, float(gravity), params_sha


def main(argv=None):
    p = argparse.ArgumentParser()
    p.add_argument("--sample", required=True)
    p.add_argument("--scene", default="confined")
    p.add_argument("--time", type=float, default=20.0, help="loading time of each run (s)")
    p.add_argument("--loading", default="static", choices=("static", "cyclic"),
                   help="the deck's load schedule (cyclic: --time is the test time, load on and off)")
    p.add_argument("--ladder", default="1:0.5c,100:0.5c,1e3:0.5c,1e4:0.5c,1e4:0.9c,1e5:0.5c,1e6:0.5c",
                   help="mscale:dt entries (dt in s, or a fraction of the critical estimate: 0.5c); "
                        "the first is the reference")
    p.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"))
    p.add_argument("--out", default="study")
    p.add_argument("--examples", default=os.path.join(ROOT, "examples"),
                   help="the examples folder to run (a copy keeps a long study safe from edits: "
                        "LAMMPS reads a deck as it goes)")
    p.add_argument("--rows", type=int, default=400, help="rows of each run's rut.dat (output interval)")
    p.add_argument("--reuse", action="store_true", help="keep complete runs of an earlier study with the same --out")
    p.add_argument("--law-version", type=int, default=None,
                   help="the contact law of reused runs whose deck did not print it (compute pair gran/vepd [3])")
    p.add_argument("--replot", default=None, help="only redraw the PNG of a study's JSON file (to --out.png)")
    p.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                   help="a further deck variable for every run (repeatable)")
    a = p.parse_args(argv)
    DECK_VARS[:] = a.var
    asphalt_io.output_path(a.out + ".json", "--out")    # before hours of runs
    if a.replot:
        with open(a.replot) as f:
            st = json.load(f)
        plot(st["runs"], st["scene"], st["time"], a.out + ".png")
        return
    work = os.path.dirname(os.path.abspath(a.out)) or "."
    ladder = []
    for ms, dt in parse_ladder(a.ladder):
        if dt.endswith("c"):
            crit = critical(a.lmp, a.examples, a.scene, a.sample, ms, work)
            ladder.append((ms, float(dt[:-1]) * crit, float(dt[:-1])))
        else:
            ladder.append((ms, float(dt), None))
    results = []
    for k, (ms, dt, frac) in enumerate(ladder):
        wall, d = run(a.lmp, a.examples, a.scene, a.sample, a.time, ms, dt, f"{a.out}_{k}", a.reuse,
                      rows=a.rows, loading=a.loading)
        results.append((ms, dt, frac, wall, d))
        print(f"run {k}: mscale {ms:g}, dt {dt:.4g} s: {wall:.1f} s", file=sys.stderr)
    ref = results[0][4]
    side = "wall-force difference" if confined(a.scene) else "lateral deformation"
    lines = [f"| density scaling | dt (s) | dt / critical | wall time (s) | loop CPU time (s) | speed-up (loop CPU) | "
             f"rut error max | max after 10 % | RMS | at the end | intact bonds (diff) | {side} at the end (rel. diff) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    table = []
    for ms, dt, frac, wall, d in results:
        e = errors(ref, d, a.scene, a.loading)
        table.append({"mscale": ms, "dt": dt, "dt_fraction": frac, "wall": wall, "cpu": cpu_time(f"{a.out}_{len(table)}"),
                      **e})
    cost = [r["cpu"] if r["cpu"] else r["wall"] for r in table]    # CPU time where the log has it
    for r, c in zip(table, cost):
        fr = f"{r['dt_fraction']:g}" if r["dt_fraction"] is not None else "–"
        cpu = f"{r['cpu']:.1f}" if r["cpu"] else "–"
        lines.append(f"| {r['mscale']:g} | {r['dt']:.3g} | {fr} | {r['wall']:.1f} | {cpu} | {cost[0] / c:.1f} | "
                     f"{100 * r['rut_max']:.2f} % | {100 * r['rut_max_late']:.2f} % | {100 * r['rut_rms']:.2f} % | "
                     f"{100 * r['rut_end']:+.2f} % | {r['intact']:+d} | {100 * r['side']:+.2f} % |")
    if any("mid_max" in r for r in table):
        lines += ["", "3D: the rut depth at the middle station after each crossing from the second on (the "
                  "device's readings) against the reference's, largest difference (relative to the reference's "
                  "last)", "",
                  "| density scaling | readings compared | middle-station rut error max |", "|---|---|---|"]
        lines += [f"| {r['mscale']:g} | {r.get('mid_passes', 0)} | {100 * r['mid_max']:.2f} % |" if "mid_max" in r
                  else f"| {r['mscale']:g} | 0 | – |" for r in table]
    if any("peak_max" in r for r in table):
        lines += ["", "Cyclic: the rut depth under each pass's peak load against the reference's, largest "
                  "difference over the passes (relative to the reference's last peak)", "",
                  "| density scaling | passes compared | peak rut error max |", "|---|---|---|"]
        lines += [f"| {r['mscale']:g} | {r.get('peak_passes', 0)} | "
                  f"{100 * r['peak_max']:.2f} % |" if "peak_max" in r else f"| {r['mscale']:g} | 0 | – |" for r in table]
    text = "\n".join(lines)
    print(text)
    with open(a.out + ".md", "w") as f:
        f.write(text + "\n")
    # every run of the ladder must be of one physics (a reused run may be older)
    physics = {physics_of(f"{a.out}_{k}", a.law_version) for k in range(len(results))}
    if len(physics) != 1:
        raise asphalt_io.InputError(f"the runs of {a.out} mix contact laws, gravities or parameter files "
                                    f"{sorted(physics)}: delete the older runs' files and run the study again")
    law, gravity, params_sha = physics.pop()
    with open(a.out + ".json", "w") as f:
        json.dump({"scene": a.scene, "loading": a.loading, "sample": os.path.basename(a.sample), "time": a.time,
                   "law_version": law, "gravity": gravity, "params_sha256": params_sha,
                   "final_rut_reference": float(ref["rut_contact"][-1]), "runs": table}, f, indent=1)
    plot(table, a.scene, a.time, a.out + ".png")
    print(f"table: {a.out}.md, {a.out}.json, plot: {a.out}.png", file=sys.stderr)


if __name__ == "__main__":
    asphalt_io.main(main)
