#!/usr/bin/env python3
"""Tables and comparison figures of the seed's study (issues 8, 20; docs/results.md) from
the runs of tools/reproduce_study.sh in one folder (PREFIX = SCENE_WIDTH_sSEED_LOADING,
e.g. unconfined_203_s1_static, with PREFIX.rut.dat and PREFIX.wall).

  study_tables.py DIR [--mscale 1e4] [--height 0.05] [--figures DIR/figures]

Writes DIR/study.json (every number below), DIR/runs.md (one row per run: loading time
reached, rut depth, bonds, wall forces or lateral deformation, flow numbers in seconds
and in passes, the bonds broken at the flow number, EN 12697-22's WTS and PRD, wall time;
the lateral flow numbers of the unconfined runs from the gauges and from the outline
over the height, against the vertical one; the diagnostics at the end), DIR/comparison.md
(per scene, over the random structures: n, mean, sample standard deviation and the 95 %
confidence interval of the mean; 203.3 against 254 mm as the difference of the means with
Welch's 95 % interval) and the figures of the seed that compare runs (Figs. 8, 15-16,
21-27), the diagnostics (aggregate-aggregate contacts, mean damages) and the maps of the
broken bonds, as PNGs in --figures, every structure of a scene in each:
  fig08_rut_203, fig15_bonds_unconfined, fig21_bonds_confined, fig24_walls_203,
  fig16_22_damage       the mean D_ve and D_ep of the intact bonds (newer tables) above the
                        counts of intact bonds with D > 0
  fig23_lateral         a panel per structure; the flow numbers' lines in the legend
  fig25_width_rut       unconfined (seed Fig. 25) and confined (seed Fig. 27) rut depths
  fig26_width_lateral, fig27_width_walls
  diag_touching_SCENE_WIDTH   aggregate-aggregate pairs in touch and all touching pairs that
                              are not bonds, one line per structure (newer tables)
  diag_damage_SCENE_WIDTH     the mean D_ve and D_ep of the intact bonds, one line per structure
  bonds_broken_PREFIX   the bonds intact in the first frame of PREFIX.bonds.dump and not in
                        its last, at the midpoints of their disks (PREFIX.atoms.dump)
  cyclic_SCENE_WIDTH_sSEED    a cyclic run against its static twin
The y range of Figs. 23 and 26 is that of the rut depths and of the gauges' running median
over 20 s: a gauge that catches a wrong disk for a few seconds does not set it (the title
says how many points fall outside).

Intervals: Student's t, two-sided 95 % (scipy.stats.t.ppf(0.975, dof)), n - 1 degrees of
freedom for a scene's mean; Welch-Satterthwaite's for a difference of two means.  With
n = 1 there is no interval ('–').  A quantity a run cannot have (an old run's table
without the columns it needs; a flow number the curve does not show) is left out of the
statistics, and n says how many runs it has.

EN 12697-22 (asphalt_io.standard_results): WTS, the least-squares slope of the rut depth
over the second half of the cycles (the rut.dat column cycles: the equivalent cycles,
passes / 2), mm per 1000 cycles, and PRD, the last rut depth over the sample's height
(--height, 50 mm; a width name WxH, as the quick study's 60x25, gives its own), in %.
The standard takes 5000 to 10000 cycles; the 600 s runs are about 3600 equivalent
cycles, so these are the standard's formulas on a shorter test.

A static run's "end" is 600 s (t_ref) or its end if sooner; an unconfined run that goes on
past 600 s to 20 mm (tools/reproduce_study.sh --until) gives its time to 20 mm (the first
crossing, interpolated between rows) and its flow numbers (on its record up to 20 mm)
from the rest; an older unconfined run that stopped at 20 mm before 600 s has no rut
depth at 600 s (the tables say at which time they read it instead)."""

import argparse
import glob
import json
import math
import os
import re
import sys

import numpy as np
from scipy.stats import t as student_t

import asphalt_io
import flow_number

NAME = re.compile(r"^(confined|unconfined)_(\w+?)_s(\d+)_(static|cyclic)$")
WIDTH_LABEL = {"203": "203.3 mm", "254": "254 mm"}
T_PASS = 0.0837    # s: a pass of the seed's wheel (Fig. 7)


def width_label(width):
    return WIDTH_LABEL.get(width, f"{width} mm")


def flow(t, y):
    """Flow numbers (in the units of t) by the minimum smoothed rate and the Francken
    inflection; None where the record has none."""
    try:
        r = flow_number.flow_numbers(t, y)
    except ValueError:
        return {"rate": None, "francken": None}
    rate = None if r["rate"]["at_edge"] else r["rate"]["flow_number"]
    fr = r["francken"]["flow_number"]
    # (an inflection past the record, or at its very start, where a fit to a stray jump
    # puts it, is not the onset of a tertiary stage)
    fr = None if (fr is None or not math.isfinite(fr) or fr > t[-1] or fr < 0.01 * t[-1]) else fr
    return {"rate": rate, "francken": fr}


def at(t, y, x):
    return None if x is None else float(np.interp(x, t, y))


def ratio(a, b):
    return None if a is None or b is None or b == 0 else a / b


def t975(dof):
    """The two-sided 95 % quantile of Student's t with dof degrees of freedom."""
    return float(student_t.ppf(0.975, dof))


def scene_stats(values, seeds):
    """Statistics of one quantity over a scene's structures: n, mean, sample standard
    deviation (n - 1), the 95 % confidence interval of the mean (Student t, n - 1 degrees
    of freedom; None for n = 1), range / mean, and the values with their seeds.  None
    and non-finite values are left out; None when nothing is left."""
    kept = [(s, float(v)) for s, v in zip(seeds, values) if v is not None and math.isfinite(v)]
    if not kept:
        return None
    v = np.array([x for _, x in kept])
    n, m = len(v), float(np.mean(v))
    out = {"n": n, "mean": m, "sd": None, "t975": None, "ci95": None,
           "range_rel": float(np.ptp(v) / abs(m)) if n > 1 and m else None,
           "values": v.tolist(), "seeds": [s for s, _ in kept]}
    if n > 1:
        sd = float(np.std(v, ddof=1))
        q = t975(n - 1)
        half = q * sd / math.sqrt(n)
        out.update(sd=sd, t975=q, ci95=[m - half, m + half])
    return out


def welch(a, b):
    """b's mean minus a's (scene_stats of each) with Welch's 95 % interval (the degrees of
    freedom of Welch-Satterthwaite); 'inside_spread' when the interval contains 0.  No
    interval (None) unless both have n >= 2."""
    diff = b["mean"] - a["mean"]
    out = {"diff": diff, "ci95": None, "dof": None, "t975": None, "inside_spread": None}
    if a["n"] < 2 or b["n"] < 2:
        return out
    va, vb = a["sd"] ** 2 / a["n"], b["sd"] ** 2 / b["n"]
    se = math.sqrt(va + vb)
    if se == 0:    # no spread at all: the interval is the difference itself
        out["ci95"] = [diff, diff]
    else:
        dof = (va + vb) ** 2 / (va ** 2 / (a["n"] - 1) + vb ** 2 / (b["n"] - 1))
        q = t975(dof)
        out.update(dof=dof, t975=q, ci95=[diff - q * se, diff + q * se])
    out["inside_spread"] = bool(out["ci95"][0] <= 0.0 <= out["ci95"][1])
    return out


def sample_height(width, default):
    """The sample's height (m): H of a width name WxH (mm; the quick study's 60x25), else
    the default (--height)."""
    m = re.match(r"^\d+(?:\.\d+)?x(\d+(?:\.\d+)?)$", width)
    return 1e-3 * float(m.group(1)) if m else default


def has(d, *names):
    """The table has every one of these columns (an old run's table lacks the newer)."""
    return all(n in d.names for n in names)


def lateral_flow(t, d, rec, d_end=None):
    """The unconfined run's lateral flow numbers: from the gauges (their sum: a sideways
    drift of the whole sample cancels), each gauge's larger, and, when the table has the
    outline over the height (bulge_*), from the two sides' largest bulges and their mean
    bulges (each as the sum of the two sides); with the ratio lateral / vertical of each.
    The bulges at the end are d_end's (default d's) last row."""
    d_end = d if d_end is None else d_end
    ll, lr = d["lateral_left"], d["lateral_right"]
    rec["fn_lateral"] = flow(t, ll + lr)
    rec["fn_gauge_max"] = flow(t, np.maximum(ll, lr))
    rec["fn_lateral_bulge"] = rec["fn_lateral_bulge_mean"] = None
    if has(d, "bulge_left", "bulge_right", "bulge_mean_left", "bulge_mean_right"):
        for side in ("left", "right"):
            rec[f"bulge_{side}_mm"] = 1e3 * float(d_end[f"bulge_{side}"][-1])
            rec[f"bulge_mean_{side}_mm"] = 1e3 * float(d_end[f"bulge_mean_{side}"][-1])
        rec["bulge_widening_mm"] = rec["bulge_left_mm"] + rec["bulge_right_mm"]
        rec["fn_lateral_bulge"] = flow(t, d["bulge_left"] + d["bulge_right"])
        rec["fn_lateral_bulge_mean"] = flow(t, d["bulge_mean_left"] + d["bulge_mean_right"])
    v = rec["fn_vertical"]
    rec["fn_ratio_lateral_vertical"] = {
        src: None if rec[key] is None else {e: ratio(rec[key][e], v[e]) for e in ("rate", "francken")}
        for src, key in (("gauges", "fn_lateral"), ("bulge", "fn_lateral_bulge"), ("bulge_mean", "fn_lateral_bulge_mean"))}


def cost(r):
    """A run's CPU minutes (PREFIX.cpu), else its wall minutes marked so."""
    if r.get("cpu_s") is not None:
        return f"{r['cpu_s'] / 60:.1f}"
    return "—" if r["wall_s"] is None else f"{r['wall_s'] / 60:.1f} (wall)"


def until(d, t_cut):
    """The rows of a table up to t_cut and the first row at or past it (so that t_cut can
    be interpolated); all of them when it ends before."""
    past = np.flatnonzero(d["t"] >= t_cut - 1e-9 * max(1.0, t_cut))
    keep = slice(0, int(past[0]) + 1) if len(past) else slice(None)
    return asphalt_io.Table(d.path, d.names, [d[n][keep] for n in d.names])


def run_record(prefix, stop_rut, height=0.05, t_ref=600.0):
    full = asphalt_io.read_table(prefix + ".rut.dat")
    name = os.path.basename(prefix)
    scene, width, seed, loading = NAME.match(name).groups()
    wall = cpu = None
    if os.path.exists(prefix + ".wall"):
        with open(prefix + ".wall") as f:
            wall = float(f.read().split()[0])
    if os.path.exists(prefix + ".cpu"):    # (tools/run_deck.py; not inflated by a paused run)
        with open(prefix + ".cpu") as f:
            cpu = float(f.read().split()[0])
    with open(prefix + ".log") as f:
        log = f.read()
    done = asphalt_io.run_done(prefix)
    # a static run's record to t_ref (600 s): its "end"; an unconfined run goes on past it
    # to 20 mm (tools/reproduce_study.sh --until), which only its time to 20 mm and its flow
    # numbers (on the record up to 20 mm) read
    t20 = asphalt_io.first_crossing(full["t"], full["rut_contact"], stop_rut) if stop_rut else None
    d = until(full, t_ref) if loading == "static" else full
    d_fn = until(full, t20) if t20 is not None else full
    t, rut = d["t"], d["rut_contact"]
    rec = {"name": name, "scene": scene, "width": width, "seed": int(seed), "loading": loading,
           "done": done, "wall_s": wall, "cpu_s": cpu, "t_end": float(t[-1]), "passes_end": float(d["passes"][-1]),
           "t_run": float(full["t"][-1]),
           "rut_mm": 1e3 * float(rut[-1]), "intact": int(d["intact"][-1]), "broken": int(d["broken"][-1]),
           "damaged_ve": int(d["damaged_ve"][-1]), "damaged_ep": int(d["damaged_ep"][-1]),
           "disks_lost": int(d["disks"][0] - d["disks"][-1]),
           "stopped_at_rut": bool(stop_rut and scene == "unconfined" and rut[-1] >= stop_rut
                                  and float(full["t"][-1]) < t_ref - 1e-6)}
    # (stopped_at_rut: the run ended at 20 mm before t_ref, by the older rule)
    for tt in (50.0, 100.0, 200.0, 300.0, 600.0):
        if t[-1] >= tt - 1e-6:
            rec[f"rut_mm_{tt:g}"] = 1e3 * at(t, rut, tt)
            rec[f"broken_{tt:g}"] = int(round(at(t, d["broken"], tt)))
    # the diagnostics at the end (newer tables): aggregate-aggregate pairs in touch, touching
    # pairs that are not intact bonds, the mean damages of the intact bonds
    for key in ("aa_touching", "touching", "mean_dve", "mean_dep"):
        rec[key] = float(d[key][-1]) if has(d, key) else None
    if loading == "static":
        # the rut depth at 600 s (t_ref); a shorter run's at its end (rut_at_600_t says where)
        rec["rut_at_600_t"] = min(t_ref, float(t[-1]))
        rec["rut_mm_at_600"] = 1e3 * at(t, rut, rec["rut_at_600_t"])
        rec["height_m"] = height
        wts, prd = asphalt_io.standard_results(d["cycles"], rut, height)
        rec["wts_mm_per_1000_cycles"] = wts if math.isfinite(wts) else None
        rec["prd_percent"] = prd if math.isfinite(prd) else None
    if scene == "confined":
        # outward reactions (fix wheel/track gives x components: the left one < 0 when pushed)
        rec["wall_left"], rec["wall_right"] = -float(d["wall_left"][-1]), float(d["wall_right"][-1])
        rec["wall_mean"] = 0.5 * (rec["wall_left"] + rec["wall_right"])
        # the wall reactions fluctuate: their mean over the second half of the loading too
        late = t >= 0.5 * t[-1]
        rec["wall_mean_late"] = float(np.mean(0.5 * (d["wall_right"][late] - d["wall_left"][late])))
        # the first jump: the largest wall force in the first 10 s of loading
        early = t <= 10.0
        rec["wall_jump"] = float(max((-d["wall_left"][early]).max(), d["wall_right"][early].max()))
    else:
        ll, lr = d["lateral_left"], d["lateral_right"]
        rec["lateral_left_mm"], rec["lateral_right_mm"] = 1e3 * float(ll[-1]), 1e3 * float(lr[-1])
        rec["spread_mm"] = 1e3 * float(ll[-1] + lr[-1])
        rec["t_20mm"] = t20 if loading == "static" else None
        # flow numbers, on the record up to 20 mm: vertical (rut depth), in seconds of
        # loading and (the Francken model fitted in passes) in passes; lateral (lateral_flow)
        tf, rutf = d_fn["t"], d_fn["rut_contact"]
        rec["fn_vertical"] = flow(tf, rutf)
        rec["fn_vertical_passes"] = flow(d_fn["passes"], rutf)
        lateral_flow(tf, d_fn, rec, d)
        fn = rec["fn_vertical"]["rate"]
        rec["broken_at_fn"] = None if fn is None else int(round(at(tf, d_fn["broken"], fn)))
        fnf = rec["fn_vertical"]["francken"]
        rec["broken_at_fn_francken"] = None if fnf is None else int(round(at(tf, d_fn["broken"], fnf)))
    if loading == "cyclic":
        # the rut depth of a cyclic run: under each pass's peak load (between passes the wheel
        # is lifted); its flow number from that series against the equivalent loading time
        rows = cyclic_passes(d)
        if rows:
            n = np.array([x[0] for x in rows], float)
            peak = np.array([x[1] for x in rows])
            rec["rut_mm"] = float(peak[-1])
            if scene == "confined":    # the wall reactions under the last pass's peak load
                idx = cyclic_pass_rows(d)[-1][1]
                i = int(idx[np.argmax(d["rut_contact"][idx])])
                rec["wall_left"], rec["wall_right"] = -float(d["wall_left"][i]), float(d["wall_right"][i])
                rec["wall_mean"] = 0.5 * (rec["wall_left"] + rec["wall_right"])
            rec["fn_vertical"] = flow(n * T_PASS, peak)
            rec["fn_vertical_passes"] = flow(n, peak)
            rec["fn_lateral"] = {"rate": None, "francken": None}
            rec["fn_lateral_bulge"] = rec["fn_lateral_bulge_mean"] = None
            rec["fn_ratio_lateral_vertical"] = {"gauges": None, "bulge": None, "bulge_mean": None}
            fn = rec["fn_vertical"]["rate"]
            rec["broken_at_fn"] = None if fn is None else int(round(at(d["t"], d["broken"], fn / T_PASS * 60 / 53)))
    return rec, d


def legend(ax, **kw):
    if ax.get_legend_handles_labels()[0]:
        ax.legend(**kw)


def decorate(ax, ylabel, title, xlabel="equivalent static loading time (s)", title_size=None, legend_size=None):
    """Axis labels, title, legend (if anything is labelled) and grid of a study figure."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, **({"fontsize": title_size} if title_size else {}))
    legend(ax, **({"fontsize": legend_size} if legend_size else {}))
    ax.grid(alpha=0.3)


def cyclic_pass_rows(d):
    """Per complete pass of a cyclic run (a row past the pass's end): its number (1-based)
    and the indices of its loaded rows with the wheel in contact."""
    k_of = np.floor(d["passes"] - 1e-9).astype(int)
    loaded = d["passes"] - np.floor(d["passes"] - 1e-9) < 1.0 - 1e-9    # rows inside a pass
    out = []
    for k in range(int(k_of.max()) + 1):
        m = (k_of == k) & loaded & (d["wheel_contacts"] > 0)
        if m.sum() < 3 or not np.any((k_of == k) & ~loaded):    # not ended yet
            continue
        out.append((k + 1, np.nonzero(m)[0]))
    return out


def cyclic_passes(d, t_pass=T_PASS):
    """Per pass of a cyclic run: the rut depth under the pulse's peak load (the largest in
    the pass) and the unloaded surface at the pass's start (the smallest in it), in mm.
    Only complete passes."""
    return [(n, 1e3 * float(d["rut_contact"][i].max()), 1e3 * float(d["rut_contact"][i].min()))
            for n, i in cyclic_pass_rows(d)]


def cyclic_record(cyc, stat, t_pass=T_PASS):
    """A cyclic run against the static run of the same scene and sample: rut depths at the
    same equivalent static loading time (passes * pass)."""
    rows = cyclic_passes(cyc[1], t_pass)
    if not rows or stat is None:
        return None
    n, peak, perm = (np.array(x) for x in zip(*rows))
    st_t, st_r = stat[1]["t"], 1e3 * stat[1]["rut_contact"]
    ok = n * t_pass <= st_t[-1] + 1e-9
    static = np.interp(n * t_pass, st_t, st_r)
    # a haversine pass carries half the impulse of a pass at the full load: the static rut
    # after the same impulse, at half the equivalent loading time
    half = np.interp(0.5 * n * t_pass, st_t, st_r)
    last = int(np.nonzero(ok)[0][-1]) if ok.any() else None
    tail = slice(len(n) // 2, None)
    return {"passes": n.tolist(), "peak_mm": peak.tolist(), "unloaded_mm": perm.tolist(),
            "static_mm": [float(x) if o else None for x, o in zip(static, ok)],
            "static_same_impulse_mm": half.tolist(),
            "peak_over_static_same_impulse": None if last is None or half[last] <= 0 else float(peak[last] / half[last]),
            "static_same_impulse_growth_per_pass_mm": float(np.polyfit(n[tail], half[tail], 1)[0]) if len(n) >= 6 else None,
            "last_compared_pass": None if last is None else int(n[last]),
            "peak_over_static": None if last is None or static[last] <= 0 else float(peak[last] / static[last]),
            "peak_growth_per_pass_mm": float(np.polyfit(n[len(n) // 2:], peak[len(n) // 2:], 1)[0]) if len(n) >= 6 else None,
            "static_growth_per_pass_mm": float(np.polyfit(n[len(n) // 2:], static[len(n) // 2:], 1)[0])
            if len(n) >= 6 and ok.all() else None}


def fmt(x, f="{:.3g}"):
    return "–" if x is None else f.format(x)


def value(rec, key):
    """A run record's value by a dotted key (fn_vertical.rate), None where it has none."""
    for part in key.split("."):
        rec = rec.get(part) if isinstance(rec, dict) else None
    return rec


def pair(x, key, f="{:.0f}"):
    """'rate / Francken' of a flow-number dict (or ratios), '–' for what is missing."""
    return f"{fmt(value(x, key + '.rate'), f)} / {fmt(value(x, key + '.francken'), f)}"


def runs_table(recs):
    lines = ["| run | loading time (s) | rut depth (mm) | bonds broken / intact | walls L / R (N/m) or "
             "lateral L / R (mm) | flow number: vertical, rate / Francken (s) | lateral (sum), rate / Francken (s) "
             "| broken at the flow number | CPU time (min; or wall) | vertical flow number in passes, rate / Francken "
             "| EN 12697-22: WTS (mm / 1000 cycles) / PRD (%) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in recs:
        side = (f"{r['wall_left']:.0f} / {r['wall_right']:.0f}" if r["scene"] == "confined"
                else f"{r['lateral_left_mm']:+.1f} / {r['lateral_right_mm']:+.1f}")
        stop = " (20 mm)" if r["stopped_at_rut"] else ("" if r["done"] else " (not finished)")
        if r.get("t_run", r["t_end"]) > r["t_end"] + 1e-6:    # gone on past 600 s to 20 mm
            t20 = r.get("t_20mm")
            stop += f"; run to {r['t_run']:.4g}" + (f", 20 mm at {t20:.4g}" if t20 is not None else ", not 20 mm")
        lines.append(f"| {r['name']} | {r['t_end']:.4g}{stop} | {r['rut_mm']:.2f} | {r['broken']} / {r['intact']} | {side} | "
                     f"{pair(r, 'fn_vertical')} | {pair(r, 'fn_lateral')} | "
                     f"{fmt(r.get('broken_at_fn'), '{:d}')} | {cost(r)} | "
                     f"{pair(r, 'fn_vertical_passes')} | "
                     f"{fmt(r.get('wts_mm_per_1000_cycles'), '{:.3g}')} / {fmt(r.get('prd_percent'), '{:.3g}')} |")
    return "\n".join(lines)


def lateral_table(recs):
    """The unconfined runs' lateral flow numbers against the vertical one; '' if none."""
    rows = [r for r in recs if r["scene"] == "unconfined" and r["loading"] == "static"]
    if not rows:
        return ""
    lines = ["| run | vertical, rate / Francken (s) | lateral: gauges (sum) | outline over the height: largest "
             "bulges (sum) | mean bulges (sum) | lateral / vertical, rate: gauges; bulges; mean bulges | "
             "lateral / vertical, Francken: gauges; bulges; mean bulges | bulges L / R at the end (mm) |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        q = r["fn_ratio_lateral_vertical"]
        rat = ["; ".join(fmt(value(q, f"{src}.{e}"), "{:.2f}") for src in ("gauges", "bulge", "bulge_mean"))
               for e in ("rate", "francken")]
        bul = (f"{r['bulge_left_mm']:+.1f} / {r['bulge_right_mm']:+.1f}" if "bulge_left_mm" in r else "–")
        lines.append(f"| {r['name']} | {pair(r, 'fn_vertical')} | {pair(r, 'fn_lateral')} | "
                     f"{pair(r, 'fn_lateral_bulge')} | {pair(r, 'fn_lateral_bulge_mean')} | {rat[0]} | {rat[1]} | {bul} |")
    return "\n".join(lines)


def diagnostics_table(recs):
    """Per run, the diagnostics at the end (newer tables) and the broken-bond map's count;
    '' if no run has them."""
    rows = [r for r in recs if r.get("aa_touching") is not None or r.get("broken_map")]
    if not rows:
        return ""
    lines = ["| run | aggregate–aggregate pairs in touch at the end | touching pairs not bonded at the end | "
             "mean D_ve / D_ep of the intact bonds at the end | bonds of the first dump frame broken by the last "
             "(map) |", "|---|---|---|---|---|"]
    for r in rows:
        m = r.get("broken_map")
        mp = f"{m['broken']} of {m['bonds_first']} ({map_span(m)})" if m else "–"
        lines.append(f"| {r['name']} | {fmt(r.get('aa_touching'), '{:.0f}')} | {fmt(r.get('touching'), '{:.0f}')} | "
                     f"{fmt(r.get('mean_dve'), '{:.3g}')} / {fmt(r.get('mean_dep'), '{:.3g}')} | {mp} |")
    return "\n".join(lines)


# The quantities of the scene statistics and the width comparison: (run record key, dotted
# into its dicts; label; the scenes or loadings that have it: the confined static runs'
# rut depth is read at 600 s, the end of most)
BOTH = ("confined", "unconfined")
QUANTITIES = (
    ("rut_mm_at_600", "rut depth at 600 s (mm)", ("confined",)),
    ("t_20mm", "loading time to 20 mm (s)", ("unconfined",)),
    # (an unconfined run stopped at 20 mm ends near 20 mm, PRD near 40 %, by the stopping
    # rule: their statistics say nothing; the cyclic runs' end is their last pass)
    ("rut_mm", "rut depth at the end (mm)", ("cyclic",)),
    ("broken", "bonds broken at the end", BOTH),
    ("wts_mm_per_1000_cycles", "EN 12697-22 WTS (mm per 1000 cycles, second half)", BOTH),
    ("prd_percent", "EN 12697-22 PRD (% of the height)", ("confined",)),
    ("wall_mean_late", "mean wall force over the second half (N/m)", ("confined",)),
    ("wall_mean", "mean wall force at the end (N/m)", ("confined",)),
    ("wall_left", "left wall force at the end (N/m)", ("confined",)),
    ("wall_right", "right wall force at the end (N/m)", ("confined",)),
    ("fn_vertical.rate", "flow number, vertical, rate (s)", ("unconfined",)),
    ("fn_vertical.francken", "flow number, vertical, Francken (s)", ("unconfined",)),
    ("fn_vertical_passes.rate", "flow number, vertical, rate (passes)", ("unconfined",)),
    ("fn_vertical_passes.francken", "flow number, vertical, Francken in passes (passes)", ("unconfined",)),
    ("fn_lateral.rate", "flow number, lateral: gauges (sum), rate (s)", ("unconfined",)),
    ("fn_lateral.francken", "flow number, lateral: gauges (sum), Francken (s)", ("unconfined",)),
    ("fn_lateral_bulge.rate", "flow number, lateral: largest bulges (sum), rate (s)", ("unconfined",)),
    ("fn_lateral_bulge.francken", "flow number, lateral: largest bulges (sum), Francken (s)", ("unconfined",)),
    ("fn_lateral_bulge_mean.rate", "flow number, lateral: mean bulges (sum), rate (s)", ("unconfined",)),
    ("fn_lateral_bulge_mean.francken", "flow number, lateral: mean bulges (sum), Francken (s)", ("unconfined",)),
    ("fn_ratio_lateral_vertical.gauges.rate", "flow number lateral / vertical: gauges, rate", ("unconfined",)),
    ("fn_ratio_lateral_vertical.gauges.francken", "flow number lateral / vertical: gauges, Francken", ("unconfined",)),
    ("fn_ratio_lateral_vertical.bulge.rate", "flow number lateral / vertical: largest bulges, rate", ("unconfined",)),
    ("fn_ratio_lateral_vertical.bulge.francken", "flow number lateral / vertical: largest bulges, Francken",
     ("unconfined",)),
    ("fn_ratio_lateral_vertical.bulge_mean.rate", "flow number lateral / vertical: mean bulges, rate", ("unconfined",)),
    ("fn_ratio_lateral_vertical.bulge_mean.francken", "flow number lateral / vertical: mean bulges, Francken",
     ("unconfined",)),
    ("aa_touching", "aggregate–aggregate pairs in touch at the end", BOTH),
    ("mean_dve", "mean D_ve of the intact bonds at the end", BOTH),
    ("mean_dep", "mean D_ep of the intact bonds at the end", BOTH),
)


def scene_groups(recs):
    """{(scene, width, loading): [records by seed]}."""
    out = {}
    for r in sorted(recs, key=lambda r: r["seed"]):
        out.setdefault((r["scene"], r["width"], r["loading"]), []).append(r)
    return out


def stat_note(key, rs, t_ref=600.0):
    """What a scene's statistic of key needs said: the runs it takes at their end."""
    if key == "rut_mm_at_600":
        short = [r["rut_at_600_t"] for r in rs if r.get("rut_at_600_t", t_ref) < t_ref - 1e-6]
        if len(short) > 1:
            return (f"{len(short)} of {len(rs)} runs shorter than {t_ref:g} s: at their end "
                    f"({min(short):.4g}–{max(short):.4g} s)")
        if short:
            return (f"1 of {len(rs)} runs" if len(rs) > 1 else "the run is") + \
                f" shorter than {t_ref:g} s: at its end ({short[0]:.4g} s)"
    if key == "t_20mm":
        missed = [r["seed"] for r in rs if r.get("t_20mm") is None]
        if missed:
            return "not reached by seed " + ", ".join(map(str, missed))
    return ""


def ci_text(ci):
    return "–" if ci is None else f"[{ci[0]:.4g}, {ci[1]:.4g}]"


def comparison(recs):
    """Scene statistics (study.json "scenes") and the width effects ("width"); their
    markdown tables."""
    groups = scene_groups(recs)
    out = {"scenes": {}, "width": {}}
    lines = ["| scene | quantity | n | mean | sd | 95 % CI of the mean | range / mean | per seed | note |",
             "|---|---|---|---|---|---|---|---|---|"]
    for (scene, width, loading), every in sorted(groups.items()):
        # a run that did not finish (running, stopped, failed) is left out of the statistics
        rs = [r for r in every if r["done"]]
        left = [r["seed"] for r in every if not r["done"]]
        entry = {"scene": scene, "width": width, "loading": loading, "seeds": [r["seed"] for r in rs],
                 "left_out_unfinished": left, "quantities": {}}
        out["scenes"][f"{scene}_{width}_{loading}"] = entry
        for key, label, scenes in QUANTITIES:
            if scene not in scenes and loading not in scenes:
                continue
            st = scene_stats([value(r, key) for r in rs], [r["seed"] for r in rs])
            if st is None:
                continue
            note = stat_note(key, rs)
            if left:
                note = "; ".join(x for x in (note, "unfinished, left out: seed " + ", ".join(map(str, left))) if x)
            st.update(label=label, note=note)
            entry["quantities"][key] = st
            per = ", ".join(f"s{s} {v:.4g}" for s, v in zip(st["seeds"], st["values"]))
            lines.append(f"| {scene} {width_label(width)}{'' if loading == 'static' else ', ' + loading} | {label} | "
                         f"{st['n']} | {st['mean']:.4g} | {fmt(st['sd'], '{:.3g}')} | {ci_text(st['ci95'])} | "
                         f"{fmt(st['range_rel'], '{:.0%}')} | {per} | {st['note']} |")
    wl = ["| scene | quantity | 203.3 mm: mean (n) | 254 mm: mean (n) | 254 / 203.3 | difference 254 − 203.3 | "
          "Welch 95 % CI of the difference | |", "|---|---|---|---|---|---|---|---|"]
    for scene in BOTH:
        a_q = out["scenes"].get(f"{scene}_203_static", {}).get("quantities", {})
        b_q = out["scenes"].get(f"{scene}_254_static", {}).get("quantities", {})
        for key, label, _ in QUANTITIES:
            if key not in a_q or key not in b_q:
                continue
            a, b = a_q[key], b_q[key]
            w = welch(a, b)
            w.update({"203": a["values"], "254": b["values"], "mean_203": a["mean"], "mean_254": b["mean"],
                      "n_203": a["n"], "n_254": b["n"], "ratio": ratio(b["mean"], a["mean"]), "label": label})
            out["width"][f"{scene}_{key}"] = w
            verdict = {None: "–", True: "inside the spread", False: "outside the spread"}[w["inside_spread"]]
            # what the scene statistics had to say (a time to 20 mm not reached is not in the mean)
            said = "; ".join(f"{wd}: {q['note']}" for wd, q in (("203.3", a), ("254", b)) if q.get("note"))
            if said:
                verdict += f" ({said})"
                w["note"] = said
            wl.append(f"| {scene} | {label} | {a['mean']:.4g} ({a['n']}) | {b['mean']:.4g} ({b['n']}) | "
                      f"{fmt(w['ratio'], '{:.3f}')} | {w['diff']:+.4g} | {ci_text(w['ci95'])} | {verdict} |")
    return out, "\n".join(lines), "\n".join(wl)


LINES = ("-", "--", ":", "-.", (0, (3, 1, 1, 1, 1, 1)), (0, (1, 1)), (0, (8, 2)), (0, (5, 1, 1, 1)))


def ls(seed):
    """The line style of a structure (seed) in the figures that colour by quantity."""
    return LINES[(seed - 1) % len(LINES)]


def running_median(t, y, window):
    """y's running median over window (in t's units; the ends padded with the end values,
    so a monotone curve keeps its whole range): what lasts less than half the window
    (a gauge that catches a wrong disk for a few seconds) is gone."""
    y = np.asarray(y, float)
    n = len(y)
    dt = float(np.median(np.diff(t))) if n > 2 else 0.0
    if dt <= 0:
        return y
    h = int(min(n, max(1, round(0.5 * window / dt)), max(1, 5e6 // (2 * n))))
    p = np.concatenate([np.full(h, y[0]), y, np.full(h, y[-1])])
    return np.median(np.lib.stride_tricks.sliding_window_view(p, 2 * h + 1), axis=1)


def robust_limits(full, spiky, window=20.0, margin=0.05):
    """y limits of a figure: the whole range of the curves in full (y arrays), and of
    each (t, y) in spiky the range of its running median over window s of loading (a
    gauge's artefact must not set the scale), with a margin; and the number of points of
    spiky outside them."""
    rng = [(np.min(y), np.max(y)) for y in full if len(y)]
    rng += [(np.min(m), np.max(m)) for m in (running_median(t, y, window) for t, y in spiky if len(y))]
    if not rng:
        return None, 0
    a, b = float(min(r[0] for r in rng)), float(max(r[1] for r in rng))
    pad = margin * (b - a) if b > a else 1.0
    a, b = a - pad, b + pad
    out = sum(int(np.count_nonzero((y < a) | (y > b))) for _, y in spiky)
    return (a, b), out


ROBUST_NOTE = "y range: the rut depths and the gauges' running median over 20 s; {} gauge point{} outside"


def bonded_pairs(frame):
    """{(i, j): category} of the intact bonds of a bonds.dump frame (compute vepd/local's
    columns id_i id_j category bonded ...)."""
    rows = np.asarray(frame.rows, float).reshape(-1, len(frame.columns))
    if rows.shape[1] < 4:
        raise asphalt_io.InputError(f"step {frame.step}: {rows.shape[1]} columns, not compute vepd/local's "
                                    "id_i id_j category bonded ...")
    b = rows[rows[:, 3] == 1]
    return {(int(min(i, j)), int(max(i, j))): int(c) for i, j, c in b[:, :3]}


def broken_bond_map(prefix):
    """The bonds intact in the first frame of PREFIX.bonds.dump and no longer intact in its
    last, at the midpoints of their two disks in PREFIX.atoms.dump's frame of the same step:
    a dict (counts, steps, loading times, the points by category; a bond of a disk that is
    lost by then is counted, not drawn) or None without the dumps."""
    adump, bdump = prefix + ".atoms.dump", prefix + ".bonds.dump"
    if not (os.path.exists(adump) and os.path.exists(bdump)):
        return None
    first = last = None
    for fr in asphalt_io.read_dump(bdump):
        if first is None:
            first = fr
        last = fr
    if first is None or first is last:
        return None
    atoms = next((f for f in asphalt_io.read_dump(adump) if f.step == last.step), None)
    if atoms is None:
        print(f"study_tables.py: {adump} has no frame of step {last.step} (the last of {bdump}): no map",
              file=sys.stderr)
        return None
    a = atoms.by_name()
    pos = {int(i): (x, y) for i, x, y in zip(a["id"], a["x"], a["y"])}
    b0, b1 = bonded_pairs(first), bonded_pairs(last)
    broken = sorted(set(b0) - set(b1))
    pts = {}
    for i, j in broken:
        if i in pos and j in pos:
            pts.setdefault(b0[(i, j)], []).append((0.5 * (pos[i][0] + pos[j][0]), 0.5 * (pos[i][1] + pos[j][1])))
    rut = prefix + ".rut.dat"
    t0 = asphalt_io.frame_time(first.step, first.time, rut)
    t1 = asphalt_io.frame_time(last.step, last.time, rut)
    return {"first_step": first.step, "last_step": last.step,
            "t_first": t0[0] if t0 else None, "t_last": t1[0] if t1 else None,
            "time_unit": (t1 or (None, "step"))[1], "bonds_first": len(b0), "broken": len(broken),
            "drawn": sum(len(v) for v in pts.values()),
            "broken_by_category": {str(c): sum(b0[k] == c for k in broken) for c in sorted({b0[k] for k in broken})},
            "points": {str(c): v for c, v in sorted(pts.items())}, "atoms": a}


def map_span(m):
    """'0 to 300 s of loading' (or simulated) of a broken-bond map, else its steps."""
    if m["t_first"] is not None and m["t_last"] is not None:
        return f"{m['t_first']:.4g} to {m['t_last']:.4g} {m['time_unit']}"
    return f"step {m['first_step']} to {m['last_step']}"


CATEGORY = {"1": ("aggregate–aggregate", "C2"), "2": ("aggregate–mastic", "C3"), "3": ("mastic–mastic", "C0")}


def draw_broken_map(plt, rec, m):
    """The broken bonds' map of a run over its disks (drawn lightly)."""
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle
    a = m["atoms"]
    r = a["radius"] if "radius" in a else np.full(len(a["x"]), 0.001)
    typ = a["type"] if "type" in a else np.ones(len(a["x"]))
    fig, ax = plt.subplots(figsize=(10, 3.6))
    ax.add_collection(PatchCollection([Circle((x, y), ri) for x, y, ri in zip(a["x"], a["y"], r)],
                                      facecolor=np.where(typ == 1, "0.82", "0.93"), edgecolor="none"))
    for c, p in m["points"].items():
        lab, col = CATEGORY.get(c, (f"category {c}", "k"))
        xy = np.array(p)
        ax.plot(xy[:, 0], xy[:, 1], "o", ms=2.5, color=col, label=f"{lab}: {len(p)}")
    ax.set_xlim(np.min(a["x"] - r), np.max(a["x"] + r))
    ax.set_ylim(np.min(a["y"] - r), np.max(a["y"] + r))
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    legend(ax, fontsize=7, loc="upper right")
    ax.set_title(f"{rec['scene']} {width_label(rec['width'])}, seed {rec['seed']}: the {m['broken']} of "
                 f"{m['bonds_first']} bonds broken from {map_span(m)} (at the midpoints of their disks)", fontsize=9)
    return fig


def figures(runs, figdir, maps=None):
    plt = asphalt_io.pyplot()
    os.makedirs(figdir, exist_ok=True)
    made = []

    def group(scene, width, loading="static"):
        """(seed, record, table) of the scene's runs, by seed."""
        return [(rec["seed"], rec, d) for rec, d in sorted(runs.values(), key=lambda x: x[0]["seed"])
                if (rec["scene"], rec["width"], rec["loading"]) == (scene, width, loading)]

    def by_width(scene):
        """(width, colour, seed, table) of the scene's static runs, 203.3 and 254 mm."""
        for width, col in (("203", "C0"), ("254", "C3")):
            for seed, _, d in group(scene, width):
                yield width, col, seed, d

    def save(fig, name):
        made.append(asphalt_io.save_figure(fig, os.path.join(figdir, name)))

    # Fig. 8: rut depth, confined and unconfined, every structure
    fig, ax = plt.subplots(figsize=(7, 4))
    for scene, col in (("confined", "C0"), ("unconfined", "C3")):
        for seed, _, d in group(scene, "203"):
            ax.plot(d["t"], 1e3 * d["rut_contact"], ls=ls(seed), color=col, label=f"{scene}, seed {seed}")
    decorate(ax, "rut depth (mm)", "203.3 mm samples: rut depth (seed Fig. 8)", legend_size=7)
    save(fig, "fig08_rut_203.png")
    # Figs. 15 and 21: broken bonds with the rut depth, flow number marked
    for scene, fname, figno in (("unconfined", "fig15_bonds_unconfined.png", "15"),
                                ("confined", "fig21_bonds_confined.png", "21")):
        fig, ax = plt.subplots(figsize=(7, 4))
        ax2 = ax.twinx()
        for seed, rec, d in group(scene, "203"):
            ax.plot(d["t"], d["broken"], ls=ls(seed), color="C1", label=f"broken bonds, seed {seed}")
            ax2.plot(d["t"], 1e3 * d["rut_contact"], ls=ls(seed), color="C0", lw=0.8, label=f"rut depth, seed {seed}")
            fn = value(rec, "fn_vertical.rate")
            if fn:
                ax.axvline(fn, color="grey", ls=ls(seed), lw=0.8, label=f"flow number (rate), seed {seed}: {fn:.0f} s")
        ax.set_xlabel("equivalent static loading time (s)")
        ax.set_ylabel("broken bonds")
        ax2.set_ylabel("rut depth (mm)")
        ax.set_title(f"{scene} 203.3 mm: broken bonds and rut depth (seed Fig. {figno})")
        h1, l1 = ax.get_legend_handles_labels()
        h2, l2 = ax2.get_legend_handles_labels()
        if h1 + h2:
            ax.legend(h1 + h2, l1 + l2, fontsize=6, loc="upper left")
        ax.grid(alpha=0.3)
        save(fig, fname)
    # Figs. 16 and 22: the mean damages of the intact bonds (newer tables), and the intact
    # bonds with D_ve > 0 and D_ep > 0 (which jump to nearly all bonds at once)
    g16 = {scene: group(scene, "203") for scene in ("unconfined", "confined")}
    means = any(has(d, "mean_dve", "mean_dep") for g in g16.values() for _, _, d in g)
    fig, axs = plt.subplots(2 if means else 1, 2, figsize=(10, 7.2 if means else 3.8), squeeze=False)
    for k, (scene, figno) in enumerate((("unconfined", "16"), ("confined", "22"))):
        for seed, _, d in g16[scene]:
            if means and has(d, "mean_dve", "mean_dep"):
                axs[0][k].plot(d["t"], d["mean_dep"], ls=ls(seed), color="C3", label=f"mean D_ep, seed {seed}")
                axs[0][k].plot(d["t"], d["mean_dve"], ls=ls(seed), color="C2", label=f"mean D_ve, seed {seed}")
            axs[-1][k].plot(d["t"], d["damaged_ep"], ls=ls(seed), color="C3", label=f"D_ep > 0, seed {seed}")
            axs[-1][k].plot(d["t"], d["damaged_ve"], ls=ls(seed), color="C2", label=f"D_ve > 0, seed {seed}")
        if means:
            decorate(axs[0][k], "mean damage of the intact bonds", f"{scene} 203.3 mm: mean damages (seed Fig. {figno})",
                     title_size=9, legend_size=7)
        decorate(axs[-1][k], "intact bonds with damage", f"{scene} 203.3 mm: bonds with damage (seed Fig. {figno})",
                 title_size=9, legend_size=7)
    save(fig, "fig16_22_damage.png")
    # Fig. 23: lateral deformation against time, with the rut depth, a panel per structure;
    # the flow numbers as vertical lines, in the legend
    g23 = group("unconfined", "203")
    if g23:
        nc = min(3, len(g23))
        nr = -(-len(g23) // nc)
        fig, axs = plt.subplots(nr, nc, figsize=(5 * nc, 3.8 * nr), sharey=True, squeeze=False)
        full, spiky = [], []
        for ax, (seed, rec, d) in zip(axs.flat, g23):
            curves = [(1e3 * d["rut_contact"], dict(color="C0", label="vertical (rut depth)")),
                      (1e3 * d["lateral_left"], dict(color="C1", lw=0.8, label="left gauge (outwards)")),
                      (1e3 * d["lateral_right"], dict(color="C2", lw=0.8, label="right gauge (outwards)")),
                      (1e3 * (d["lateral_left"] + d["lateral_right"]), dict(color="k", label="widening at the gauges (sum)"))]
            if has(d, "bulge_left", "bulge_right"):
                curves.append((1e3 * (d["bulge_left"] + d["bulge_right"]),
                               dict(color="C4", label="widening over the height (largest bulges, sum)")))
            for k, (y, kw) in enumerate(curves):
                ax.plot(d["t"], y, **kw)
                if k == 0:
                    full.append(y)
                else:
                    spiky.append((d["t"], y))
            for key, col, what in (("fn_vertical", "C0", "vertical"), ("fn_lateral", "k", "lateral, gauges"),
                                   ("fn_lateral_bulge", "C4", "lateral, bulges")):
                for est, style, how in (("rate", ":", "rate"), ("francken", "-.", "Francken")):
                    fn = value(rec, f"{key}.{est}")
                    if fn:
                        ax.axvline(fn, color=col, ls=style, lw=1, label=f"flow number, {what} ({how}): {fn:.0f} s")
            ax.set_title(f"unconfined 203.3 mm, seed {seed} (seed Fig. 23)", fontsize=9)
            ax.set_xlabel("equivalent static loading time (s)")
            ax.set_ylabel("deformation (mm)")
            legend(ax, fontsize=6)
            ax.grid(alpha=0.3)
        for ax in list(axs.flat)[len(g23):]:
            ax.set_visible(False)
        lim, cut = robust_limits(full, spiky)
        axs[0][0].set_ylim(*lim)
        if cut:
            fig.suptitle(ROBUST_NOTE.format(cut, "s" * (cut != 1)), fontsize=9)
        save(fig, "fig23_lateral.png")
    # Fig. 24: wall forces, confined 203.3 mm
    fig, ax = plt.subplots(figsize=(7, 4))
    for seed, _, d in group("confined", "203"):
        ax.plot(d["t"], -d["wall_left"], ls=ls(seed), color="C0", label=f"left wall, seed {seed}")
        ax.plot(d["t"], d["wall_right"], ls=ls(seed), color="C3", label=f"right wall, seed {seed}")
    decorate(ax, "outward horizontal reaction (N per m of thickness)", "confined 203.3 mm: wall reactions (seed Fig. 24)",
             legend_size=7)
    save(fig, "fig24_walls_203.png")
    # Figs. 25-27: 203.3 against 254 mm; the confined rut depths are the seed's Fig. 27 (with
    # the wall forces)
    fig, axs = plt.subplots(1, 2, figsize=(10, 3.8))
    for ax, scene, figno in zip(axs, ("unconfined", "confined"), ("25", "27")):
        for width, col, seed, d in by_width(scene):
            ax.plot(d["t"], 1e3 * d["rut_contact"], ls=ls(seed), color=col, label=f"{width_label(width)}, seed {seed}")
        decorate(ax, "rut depth (mm)", f"{scene}: 203.3 against 254 mm (seed Fig. {figno})", title_size=9, legend_size=7)
    save(fig, "fig25_width_rut.png")
    fig, ax = plt.subplots(figsize=(7, 4))
    full, spiky = [], []
    for width, col, seed, d in by_width("unconfined"):
        rut, wid = 1e3 * d["rut_contact"], 1e3 * (d["lateral_left"] + d["lateral_right"])
        ax.plot(d["t"], rut, ls=ls(seed), color=col, lw=0.8, label=f"vertical, {width_label(width)}, seed {seed}")
        ax.plot(d["t"], wid, ls=ls(seed), color=col, lw=2, alpha=0.5, label=f"widening, {width_label(width)}, seed {seed}")
        full.append(rut)
        spiky.append((d["t"], wid))
    lim, cut = robust_limits(full, spiky)
    if lim:
        ax.set_ylim(*lim)
    decorate(ax, "deformation (mm)", "unconfined: vertical and horizontal deformation, 203.3 and 254 mm (seed Fig. 26)"
             + ("\n" + ROBUST_NOTE.format(cut, "s" * (cut != 1)) if cut else ""), title_size=9, legend_size=6)
    save(fig, "fig26_width_lateral.png")
    fig, ax = plt.subplots(figsize=(7, 4))
    for width, col, seed, d in by_width("confined"):
        ax.plot(d["t"], 0.5 * (d["wall_right"] - d["wall_left"]), ls=ls(seed), color=col,
                label=f"{width_label(width)}, seed {seed}")
    decorate(ax, "mean outward wall reaction (N/m)", "confined: wall reactions, 203.3 and 254 mm (seed Fig. 27)",
             title_size=9, legend_size=7)
    save(fig, "fig27_width_walls.png")
    made += diagnostics_figures(plt, runs, group, figdir, maps or {})
    # cyclic against static loading on the same sample (the runs that have both)
    for name, (rec, d) in sorted(runs.items()):
        if rec["loading"] != "cyclic" or not rec.get("cyclic"):
            continue
        cy = rec["cyclic"]
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot(cy["passes"], cy["peak_mm"], "o-", ms=3, color="C3", label="cyclic: under the pulse's peak")
        ax.plot(cy["passes"], cy["unloaded_mm"], "s-", ms=3, color="C1", label="cyclic: unloaded, at the pass's start")
        st = [(n, v) for n, v in zip(cy["passes"], cy["static_mm"]) if v is not None]
        if st:
            ax.plot(*zip(*st), "-", color="C0", label="static, at the same equivalent loading time")
        ax.plot(cy["passes"], cy["static_same_impulse_mm"], "--", color="C0",
                label="static, after the same impulse (half that time)")
        ax.set_xlabel(f"passes (equivalent static loading time = passes x {T_PASS} s)")
        ax.set_ylabel("rut depth (mm)")
        ax.set_title(f"{rec['scene']} {rec['width']} mm, seed {rec['seed']}: cyclic (haversine) against static loading",
                     fontsize=9)
        legend(ax, fontsize=8)
        ax.grid(alpha=0.3)
        save(fig, f"cyclic_{rec['scene']}_{rec['width']}_s{rec['seed']}.png")
    return made


def diagnostics_figures(plt, runs, group, figdir, maps):
    """Per scene group (static runs), one line per structure: the aggregate-aggregate pairs
    in touch and all touching pairs that are not bonds (diag_touching_SCENE_WIDTH.png; the
    seed's lock-up of the confined test), the mean D_ve and D_ep of the intact bonds
    (diag_damage_SCENE_WIDTH.png); per run with both dumps, the map of the bonds broken
    between the first and the last frame (bonds_broken_PREFIX.png)."""
    made = []
    widths = sorted({rec["width"] for rec, _ in runs.values()})
    panels = (("touching", "contacts (the confined test's lock-up: aggregate–aggregate contacts that carry the load)",
               (("aa_touching", "aggregate–aggregate pairs in touch"),
                ("touching", "touching pairs that are not intact bonds"))),
              ("damage", "the mean damages of the intact bonds (seed Figs. 16, 22)",
               (("mean_dve", "mean D_ve of the intact bonds"), ("mean_dep", "mean D_ep of the intact bonds"))))
    for scene in BOTH:
        for width in widths:
            g = group(scene, width)
            for tag, what, cols in panels:
                have = [(seed, d) for seed, _, d in g if has(d, *(c for c, _ in cols))]
                if not have:
                    continue
                t_end = max(float(d["t"][-1]) for _, d in have)
                fig, axs = plt.subplots(1, 2, figsize=(10, 4))
                for ax, (col, label) in zip(axs, cols):
                    for k, (seed, d) in enumerate(have):
                        ax.plot(d["t"], d[col], color=f"C{k % 10}", lw=1, label=f"seed {seed}")
                    decorate(ax, label, label, title_size=9, legend_size=7)
                fig.suptitle(f"{scene} {width_label(width)}, 0–{t_end:.4g} s of loading: {what}", fontsize=10)
                made.append(asphalt_io.save_figure(fig, os.path.join(figdir, f"diag_{tag}_{scene}_{width}.png")))
    for name, m in sorted(maps.items()):
        fig = draw_broken_map(plt, runs[name][0], m)
        made.append(asphalt_io.save_figure(fig, os.path.join(figdir, f"bonds_broken_{name}.png")))
    return made


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dir")
    p.add_argument("--mscale", default=None, help="the runs' density scaling (recorded in study.json)")
    p.add_argument("--stop-rut", type=float, default=0.02, help="the unconfined runs' stopping rut depth (m)")
    p.add_argument("--height", type=float, default=0.05,
                   help="the samples' height (m), for PRD (a width name WxH, e.g. 60x25, gives its own)")
    p.add_argument("--figures", default=None, help="default: DIR/figures")
    a = p.parse_args(argv)
    runs, maps = {}, {}
    for f in sorted(glob.glob(os.path.join(a.dir, "*.rut.dat"))):
        prefix = f[: -len(".rut.dat")]
        m = NAME.match(os.path.basename(prefix))
        if not m:
            continue
        try:
            rec, d = run_record(prefix, a.stop_rut, sample_height(m.group(2), a.height))
        except (OSError, ValueError, KeyError, StopIteration) as e:
            print(f"study_tables.py: skipping {prefix}: {e}", file=sys.stderr)
            continue
        try:
            bm = broken_bond_map(prefix)
        except (OSError, ValueError) as e:    # a dump cut short: the run without its map
            print(f"study_tables.py: {prefix}: no map of the broken bonds: {e}", file=sys.stderr)
            bm = None
        if bm:
            maps[rec["name"]] = bm
            rec["broken_map"] = {k: v for k, v in bm.items() if k not in ("points", "atoms")}
        runs[rec["name"]] = (rec, d)
    if not runs:
        sys.exit(f"study_tables.py: no runs (SCENE_WIDTH_sSEED_LOADING.rut.dat) in {a.dir}")
    for name, (rec, d) in runs.items():
        if rec["loading"] == "cyclic":
            rec["cyclic"] = cyclic_record((rec, d), runs.get(name[: -len("cyclic")] + "static"))
    recs = [runs[k][0] for k in sorted(runs)]
    cmp, stats_md, width_md = comparison(recs)
    figs = figures(runs, a.figures or os.path.join(a.dir, "figures"), maps)
    with open(os.path.join(a.dir, "study.json"), "w") as f:
        json.dump({"mscale": a.mscale, "height_m": a.height,
                   "intervals": "95 %: Student t (scipy.stats.t.ppf(0.975, dof)), n - 1 dof for a scene's mean, "
                                "Welch-Satterthwaite dof for a difference of means",
                   "runs": recs, **cmp}, f, indent=1)
    text = runs_table(recs)
    lat = lateral_table(recs)
    if lat:
        text += ("\n\nLateral flow numbers of the unconfined runs (s of loading): from the gauges (the sum of the "
                 "two: a drift cancels) and from the outline over the height (the sums of the two sides' largest "
                 "and mean bulges, since the full load), against the vertical one\n\n" + lat)
    diag = diagnostics_table(recs)
    if diag:
        text += "\n\nDiagnostics at the end of the runs\n\n" + diag
    with open(os.path.join(a.dir, "comparison.md"), "w") as f:
        f.write("Per scene over the random structures (seeds): n, mean, sample standard deviation (sd), the 95 % "
                "confidence interval of the mean (Student t, n − 1 degrees of freedom; – for n = 1), range / mean\n\n"
                + stats_md + "\n\n203.3 against 254 mm: the difference of the means, with Welch's 95 % interval "
                "(inside the spread when it contains 0)\n\n" + width_md + "\n")
    cyc_lines = []
    for r in recs:
        cy = r.get("cyclic")
        if cy and cy["last_compared_pass"]:
            i = cy["passes"].index(cy["last_compared_pass"])
            g = lambda x: fmt(x and 1e3 * x, "{:.2f}")    # noqa: E731
            cyc_lines.append(f"| {r['name']} | {cy['last_compared_pass']} | {cy['peak_mm'][i]:.3f} | "
                             f"{cy['unloaded_mm'][i]:.3f} | {cy['static_mm'][i]:.3f} | {cy['peak_over_static']:.2f} | "
                             f"{cy['static_same_impulse_mm'][i]:.3f} | {cy['peak_over_static_same_impulse']:.2f} | "
                             f"{g(cy['peak_growth_per_pass_mm'])} / {g(cy['static_growth_per_pass_mm'])} / "
                             f"{g(cy['static_same_impulse_growth_per_pass_mm'])} |")
    if cyc_lines:
        text += ("\n\nCyclic against static loading (same sample, same equivalent loading time)\n\n"
                 "| run | passes | rut under the peak (mm) | unloaded rut (mm) | static rut, same time (mm) | peak / static | "
                 "static rut, same impulse (mm) | peak / static | growth per pass, last half: cyclic / static same "
                 "time / same impulse (µm) |\n|---|---|---|---|---|---|---|---|---|\n" + "\n".join(cyc_lines))
    with open(os.path.join(a.dir, "runs.md"), "w") as f:
        f.write(text + "\n")
    print(text)
    print()
    print(stats_md)
    print()
    print(width_md)
    print(f"study_tables.py: {len(recs)} runs; {a.dir}/study.json, runs.md, comparison.md; "
          f"{len(figs)} figures in {a.figures or os.path.join(a.dir, 'figures')}", file=sys.stderr)


if __name__ == "__main__":
    asphalt_io.main(main)
