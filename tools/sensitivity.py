#!/usr/bin/env python3
"""One-at-a-time sensitivity of the study's two headline numbers (issue 20, item 5): the
unconfined time to 20 mm and the confined rut depth at the end (600 s), to factors on
groups of contact parameters and on the load, on the same random structures at every
level, so that each effect comes with an interval over the structures.

  sensitivity.py --study DIR [--seeds "1 2 3"] [--params strength,softening,E0,maxwell,T,B,plate_friction,load]
                 [--levels 0.8,1.2] [--scenes unconfined,confined] [--jobs 2] [--plan] [--post-only]
                 [--extremes [--top 3]] [--lmp PATH] [--out DIR/sensitivity]

DIR is a study folder of tools/reproduce_study.sh (its samples, its settings.txt: the
load, density scaling and time; its runs of the structures, SCENE_203_sSEED_static, are
the base level).  Each other level is one run per scene and structure,
DIR/sensitivity/SCENE_203_sSEED_PARAM_LEVEL, with the parameter file scaled
(asphalt_io.PARAM_GROUPS: strength = C0 and sigma0t, softening = u_c, E0 = E_f^0,
maxwell = E_km, friction = the plate's, walls' and wheel's mu) or the load times the
level.  A finished run is kept, and an interrupted one goes on from its latest restart file
(asphalt_io.run_deck): the same command goes on after an interruption.
--plan prints the runs still to do and their CPU time estimated from the base runs' wall
times.

The effect of a level on a structure is its quantity minus the base's on the same
structure (paired); the effect's mean over the structures and its 95 % interval (Student
t, n - 1 degrees of freedom) are reported in % of the base's mean.  The unconfined runs
go on past the study's time to 20 mm, up to its until (settings.txt; tools/reproduce_study.sh
--until), as the study's own; one that does not reach 20 mm by then is censored: its time to 20 mm is at
least the run's end: an effect is then a bound, '>' (the level's run censored: at least)
or '<' (the base's: at most), without an interval, or unknown (both).  Writes
OUT/sensitivity.json, OUT/sensitivity.md (the table) and OUT/tornado.png.

--extremes: then the --top most influential parameters (the largest effect of either
level in either scene, from the table above: so after its runs) also run at the two ends
of their plausible ranges (PLAUSIBLE: factors on the study's values, our estimates) on
the same structures, paired as above: OUT/extremes.md, and "extremes" in the JSON."""

import argparse
import concurrent.futures
import json
import math
import os
import shutil
import sys

import numpy as np

import asphalt_io

ROOT = asphalt_io.ROOT
PARAMS = ("strength", "softening", "E0", "maxwell", "T", "B", "plate_friction", "load")
LABELS = {"strength": "C0, σ0ᵗ", "softening": "u_c", "E0": "E_f⁰", "maxwell": "E_km", "T": "T", "B": "B",
          "friction": "plate, wall and wheel μ", "plate_friction": "plate μ", "load": "load"}
# factors on a deck variable, not on the parameter file: the load, the plate's friction
# (-var plate_mu = the level x the file's wall mu; the walls and the wheel keep theirs)
DECK_PARAMS = ("load", "plate_friction")
# --extremes: the ends of a plausible range of each parameter, as factors on the study's
# value (our estimates, docs/calibration.md "Sensitivity"): the load from the anchor's
# spread (t_flow's 487 N/m to the decks' estimate 700 N/m, on 556 N/m); the mastic's
# moduli, strengths and softening a factor 2 either way (a few degrees Celsius of
# temperature or a binder grade); the damage law's T a factor 2, its exponent B 1.2-1.8
# (on 1.5); the plate's friction mu 0.1-0.5 (on 0.2)
PLAUSIBLE = {"load": (487.0 / 556.0, 700.0 / 556.0), "strength": (0.5, 2.0), "softening": (0.5, 2.0),
             "E0": (0.5, 2.0), "maxwell": (0.5, 2.0), "viscosity": (0.5, 2.0), "threshold": (0.5, 2.0),
             "T": (0.5, 2.0), "B": (0.8, 1.2), "plate_friction": (0.5, 2.5), "friction": (0.5, 2.5)}


def settings_of(study):
    path = os.path.join(study, "settings.txt")
    if not os.path.exists(path):
        raise asphalt_io.InputError(f"{path}: no settings (a folder of tools/reproduce_study.sh has one)")
    with open(path) as f:
        words = dict(w.split("=", 1) for w in f.read().split() if "=" in w)
    for k in ("load", "mscale", "time"):
        if k not in words:
            raise asphalt_io.InputError(f"{path}: no {k}= (made by tools/reproduce_study.sh --anchor? use the study's)")
    # until: the unconfined runs go on past time to 20 mm, up to until s (0: they stop at
    # 20 mm or at time; a folder from before --until has none)
    return {k: float(words.get(k, 0)) for k in ("load", "mscale", "time", "until")}


def quantity(prefix, scene, time):
    """(value, censored): the unconfined time to 20 mm (s; the crossing, interpolated), the
    confined rut depth at the end (mm); None if the run is not finished."""
    if not asphalt_io.run_done(prefix):
        return None, False
    d = asphalt_io.read_table(prefix + ".rut.dat", need=("t", "rut_contact"))
    if scene == "confined":
        return 1e3 * float(d["rut_contact"][-1]), False
    t20 = asphalt_io.first_crossing(d["t"], d["rut_contact"], 0.02)
    if t20 is not None:
        return t20, False
    return float(d["t"][-1]), True


def t95(n):
    from scipy.stats import t
    return float(t.ppf(0.975, n - 1))


def command(a, st, scene, seed, param, level, prefix, pfile):
    v = {"time": st["time"], "mscale": st["mscale"], "load": st["load"] * (level if param == "load" else 1.0),
         "every": "2000"}
    if param == "plate_friction":
        v["plate_mu"] = repr(level * asphalt_io.wall_mu())
    if pfile:
        v["params"] = pfile
    if scene == "unconfined":
        v["stop_rut"] = "0.02"
        if st["until"] > 0:    # on past time to 20 mm, up to until (as the study's runs)
            v.update(time=st["until"], stop_after=st["time"])
    return os.path.join(a.study, f"sample_{a.width}_s{seed}.data"), v


def effects(base, runs, scenes, seeds, params, levels, st):
    """The table's rows: the paired effect of each (parameter, level) per scene over the
    structures (levels: a list for every parameter, or {parameter: its levels})."""
    table = []
    for s in scenes:
        b = {seed: quantity(base[(s, seed)], s, st["time"]) for seed in seeds}
        for x in params:
            for lv in levels[x] if isinstance(levels, dict) else levels:
                # paired differences; a censored time to 20 mm is only a lower bound, so a
                # difference is a lower bound ('>') when the level's run is censored, an
                # upper bound ('<') when the base's is, and unknown when both are
                diffs, refs, bounds = [], [], set()
                for seed in seeds:
                    q, cens = quantity(runs[(x, lv, s, seed)], s, st["time"])
                    if q is None or b[seed][0] is None:
                        continue
                    if cens and b[seed][1]:
                        bounds.add("unknown")
                        continue
                    if cens or b[seed][1]:
                        bounds.add(">" if cens else "<")
                    diffs.append(q - b[seed][0])
                    refs.append(b[seed][0])
                bound = "unknown" if "unknown" in bounds or len(bounds) > 1 else (bounds.pop() if bounds else "")
                row = {"scene": s, "param": x, "level": lv, "n": len(diffs), "censored": bound}
                if diffs and bound != "unknown":
                    m, ref = float(np.mean(diffs)), float(np.mean(refs))
                    # (no interval for bounds: the censored differences are not samples)
                    half = t95(len(diffs)) * float(np.std(diffs, ddof=1)) / math.sqrt(len(diffs)) \
                        if len(diffs) > 1 and not bound else None
                    row.update(mean=m, half=half, base=ref, rel=100 * m / ref,
                               rel_half=None if half is None else 100 * half / ref)
                table.append(row)
    return table


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--study", required=True)
    p.add_argument("--seeds", default="1 2 3")
    p.add_argument("--width", default="203", help="the sample name's width (203: SCENE_203_sSEED_static)")
    p.add_argument("--params", default=",".join(PARAMS))
    p.add_argument("--levels", default="0.8,1.2")
    p.add_argument("--scenes", default="unconfined,confined")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--plan", action="store_true", help="print the runs to do and their estimated CPU time")
    p.add_argument("--post-only", action="store_true", help="tables and figure from the runs there are")
    p.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"))
    p.add_argument("--out", default=None, help="default: STUDY/sensitivity")
    p.add_argument("--extremes", action="store_true",
                   help="then the --top most influential parameters at the ends of their plausible ranges")
    p.add_argument("--top", type=int, default=3)
    a = p.parse_args(argv)
    a.study = os.path.abspath(a.study)
    st = settings_of(a.study)
    seeds = [int(s) for s in a.seeds.split()]
    params = [x for x in a.params.split(",") if x]
    for x in params:
        if x not in DECK_PARAMS:
            asphalt_io.group_factors({x: 1.0})     # an unknown name is refused here
    if "plate_friction" in params:
        asphalt_io.wall_mu()                        # one wall mu to scale
    levels = [float(x) for x in a.levels.split(",")]
    scenes = [x for x in a.scenes.split(",") if x]
    for s in scenes:
        if s not in ("unconfined", "confined"):
            raise asphalt_io.InputError(f"--scenes {s}: unconfined or confined")
    out = os.path.abspath(a.out or os.path.join(a.study, "sensitivity"))
    os.makedirs(os.path.join(out, "params"), exist_ok=True)
    for seed in seeds:
        if not os.path.exists(os.path.join(a.study, f"sample_{a.width}_s{seed}.data")):
            raise asphalt_io.InputError(f"{a.study}: no sample_{a.width}_s{seed}.data (run tools/reproduce_study.sh "
                                        f"--seeds-203 with seed {seed} first)")

    base = {(s, seed): os.path.join(a.study, f"{s}_{a.width}_s{seed}_static") for s in scenes for seed in seeds}
    todo, cost = [], {}
    for (s, seed), prefix in base.items():
        spent = next((prefix + e for e in (".cpu", ".wall") if os.path.exists(prefix + e)), None)
        if spent and asphalt_io.run_done(prefix):     # CPU seconds (tools/run_deck.py), else wall
            with open(spent) as f:
                cost.setdefault(s, []).append(float(f.read().split()[0]))
    runs = {}

    def plan(pairs):
        """The runs of (parameter, level) pairs on every scene and structure; those to do."""
        todo = []
        for x, lv in pairs:
            pfile = None
            if x not in DECK_PARAMS:
                pfile = os.path.join(out, "params", f"{x}_{lv:g}.vepd")
                with open(pfile, "w") as f:
                    f.write(asphalt_io.scaled_params(asphalt_io.group_factors({x: lv})))
            for s in scenes:
                for seed in seeds:
                    prefix = os.path.join(out, f"{s}_{a.width}_s{seed}_{x}_{lv:g}")
                    runs[(x, lv, s, seed)] = prefix
                    job = command(a, st, s, seed, x, lv, prefix, pfile)
                    # (a finished run made before the study's --until is extended to it)
                    if not asphalt_io.run_done(prefix) or asphalt_io.extension(prefix, job[1]) is not None:
                        todo.append((job, s, prefix))
        return todo

    def run_all(todo):
        def one(job):
            (sample, v), scene, prefix = job
            try:
                rc = asphalt_io.run_deck(a.lmp, scene, sample, prefix, v, root=ROOT)
            except asphalt_io.InputError as e:    # (one run's refusal does not stop the others)
                print(f"sensitivity: {os.path.basename(prefix)} not run: {e}", flush=True)
                return
            if rc != 0:
                print(f"sensitivity: {os.path.basename(prefix)} failed (exit {rc}; {prefix}.log)", flush=True)
            else:
                print(f"sensitivity: {os.path.basename(prefix)} done", flush=True)
        with concurrent.futures.ThreadPoolExecutor(max(1, a.jobs)) as pool:
            list(pool.map(one, todo))

    todo = plan([(x, lv) for x in params for lv in levels])
    missing_base = [os.path.basename(v) for v in base.values() if not asphalt_io.run_done(v)]
    est = sum(np.mean(cost[s]) if s in cost else float("nan") for _, s, _ in todo)
    print(f"sensitivity: {len(runs)} runs ({len(params)} parameters x {len(levels)} levels x {len(scenes)} scenes "
          f"x {len(seeds)} structures), {len(todo)} to do, about {est / 3600:.1f} CPU hours from the base runs' "
          f"CPU (or wall) times" + (f"; base runs not finished: {', '.join(missing_base)}" if missing_base else "") +
          (f"; --extremes: then {a.top} parameters x 2 ends x {len(scenes)} scenes x {len(seeds)} structures more"
           if a.extremes else ""))
    if a.plan:
        return 0
    if todo and not a.post_only:
        run_all(todo)

    table = effects(base, runs, scenes, seeds, params, levels, st)
    with open(os.path.join(out, "sensitivity.json"), "w") as f:
        json.dump({"settings": st, "seeds": seeds, "levels": levels, "rows": table}, f, indent=1)
    what = {"unconfined": "time to 20 mm", "confined": f"rut at {st['time']:g} s"}
    write_table(table, what, "factor", "{:g}", os.path.join(out, "sensitivity.md"))
    tornado(table, scenes, params, levels, what, os.path.join(out, "tornado.png"))
    if a.extremes:
        extremes(a, table, params, plan, run_all, base, runs, scenes, seeds, st, what, out)
    return 0


def influence(table, params):
    """Parameters by influence: the largest |effect| (% of the base mean) of any level in
    any scene; a bound counts by its value; a parameter without one is last."""
    size = {x: max([abs(r["rel"]) for r in table if r["param"] == x and "rel" in r] or [-1.0]) for x in params}
    return sorted((x for x in params if size[x] >= 0), key=lambda x: -size[x]), size


def extremes(a, table, params, plan, run_all, base, runs, scenes, seeds, st, what, out):
    """--extremes: the --top parameters at the ends of their plausible ranges (PLAUSIBLE)."""
    ranked, size = influence(table, params)
    top = [x for x in ranked if x in PLAUSIBLE][:a.top]
    if not top:
        print("sensitivity: --extremes: no parameter has an effect yet (its runs are not done)")
        return
    ends = {x: list(PLAUSIBLE[x]) for x in top}
    todo = plan([(x, lv) for x in top for lv in ends[x]])
    print(f"sensitivity: --extremes: the {len(top)} most influential: " +
          ", ".join(f"{x} ({size[x]:.1f} %: factors {ends[x][0]:.3g} and {ends[x][1]:.3g})" for x in top) +
          f"; {len(todo)} runs to do")
    if todo and not a.post_only:
        run_all(todo)
    rows = effects(base, runs, scenes, seeds, top, ends, st)
    with open(os.path.join(out, "sensitivity.json")) as f:
        j = json.load(f)
    j["extremes"] = {"params": top, "ranges": ends, "rows": rows}
    with open(os.path.join(out, "sensitivity.json"), "w") as f:
        json.dump(j, f, indent=1)
    write_table(rows, what, "end of its plausible range (factor)", "{:.3g}", os.path.join(out, "extremes.md"))


def write_table(rows, what, level_head, level_fmt, path):
    """The markdown table of effect rows (printed too): scene, parameter, level, n, the
    effect in % of the base mean (a bound marked '>' or '<'), its 95 % interval."""
    lines = [f"| scene (quantity) | parameter | {level_head} | structures | effect (% of the base mean) | "
             "95 % interval |", "|---|---|---|---|---|---|"]
    for r in rows:
        eff = "–" if "rel" not in r else f"{r['censored']}{r['rel']:+.1f}"
        ci = "–" if r.get("rel_half") is None else f"±{r['rel_half']:.1f}"
        lines.append(f"| {r['scene']} ({what[r['scene']]}) | {LABELS.get(r['param'], r['param'])} | "
                     f"{level_fmt.format(r['level'])} | {r['n']} | {eff} | {ci} |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


def tornado(table, scenes, params, levels, what, png):
    plt = asphalt_io.pyplot()
    fig, axes = plt.subplots(1, len(scenes), figsize=(5.2 * len(scenes), 0.45 * len(params) + 1.6), squeeze=False)
    for ax, s in zip(axes[0], scenes):
        rows = [r for r in table if r["scene"] == s and "rel" in r]
        size = {x: max([abs(r["rel"]) for r in rows if r["param"] == x] or [0.0]) for x in params}
        order = sorted(params, key=lambda x: size[x])
        for k, x in enumerate(order):
            for j, lv in enumerate(levels):
                r = next((r for r in rows if r["param"] == x and r["level"] == lv), None)
                if r is None:
                    continue
                ax.barh(k, r["rel"], color="C0" if lv < 1 else "C3", alpha=0.7,
                        label=f"factor {lv:g}" if k == 0 else None, hatch="//" if r["censored"] else None)
                if r.get("rel_half") is not None:
                    ax.errorbar(r["rel"], k, xerr=r["rel_half"], color="k", capsize=3, lw=1)
        ax.set_yticks(range(len(order)))
        ax.set_yticklabels([LABELS.get(x, x) for x in order])
        ax.axvline(0, color="k", lw=0.8)
        ax.set_xlabel(f"effect on the {what[s]} (% of the base mean)")
        ax.set_title(f"{s}: one at a time, 95 % intervals over the structures", fontsize=9)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3, axis="x")
    asphalt_io.save_figure(fig, png)


if __name__ == "__main__":
    sys.exit(asphalt_io.main(main))
