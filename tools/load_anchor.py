#!/usr/bin/env python3
"""Anchor the wheel load on the seed's three times (issue 20, item 2): a load sweep of the
203.3 mm unconfined scene (with confined twins over the first 100 s) read against what
the seed says of its unconfined test, section 4.2:

  t_div    "similar to the confined test ... up to 50 s": the last time at which the
           unconfined rut depth is within --div (10 %) of the confined one at the same
           load, after which it stays more than that above it (target 50 s);
  t_flow   "until 200 s ... the movement is dominant in the vertical direction", later
           "the horizontal movement becomes significant": our proxy is the onset of the
           tertiary stage, the flow number of the rut depth (minimum smoothed rate,
           tools/flow_number.py; target 200 s);
  t_crack  "cracks clearly seen" at 480 s (Fig. 11): our proxy is the time at which
           --crack (5 %) of the bonds made have broken (target 480 s).

The proxies and the thresholds are ours; the seed gives the times only (its lab curves,
Fig. 8, are a picture).  For each proxy the load that meets its target is interpolated
in log(load)-log(time) between the swept loads; the study's load is the median of the
three (a proxy not reached in the sweep gives a bound, which orders by its value), and
their range is the anchor's spread.

  load_anchor.py DIR [--json OUT.json] [--png OUT.png] [--div 0.1] [--crack 0.05]
  (--png also writes OUT_curves.png: the sweep's rut depths against time)

DIR holds unconfined_203_s1_L<load>.rut.dat (the unconfined runs, to 600 s or 20 mm) and
confined_203_s1_L<load>.rut.dat (100 s), as tools/reproduce_study.sh --anchor writes."""

import argparse
import glob
import json
import math
import os
import re
import sys

import numpy as np

import asphalt_io
import flow_number

TARGETS = {"t_div": 50.0, "t_flow": 200.0, "t_crack": 480.0}
SKIP = 1.0    # s: the take-up of the load, before the curves mean anything


def skip(t):
    """The take-up to leave out: SKIP, or a tenth of a short run."""
    return min(SKIP, 0.1 * float(t[-1])) if len(t) else SKIP


def divergence_time(unc, conf, div):
    """(t_div, horizon): the last time at which unc <= (1 + div) conf, over the times both
    runs cover; t_div None if the unconfined rut depth never leaves the band there (then
    t_div > horizon, the end of the comparison)."""
    t = conf["t"]
    keep = (t > skip(t)) & (t <= unc["t"][-1])
    t, c = t[keep], conf["rut_contact"][keep]
    if len(t) == 0:
        return None, None
    u = np.interp(t, unc["t"], unc["rut_contact"])
    inside = u <= (1.0 + div) * c
    if inside.all():
        return None, float(t[-1])
    if not inside.any():
        return float(t[0]), float(t[-1])
    return float(t[np.nonzero(inside)[0][-1]]), float(t[-1])


def crack_time(unc, crack):
    made = unc["intact"][0] + unc["broken"][0]
    hit = np.nonzero(unc["broken"] >= crack * made)[0]
    return (float(unc["t"][hit[0]]) if len(hit) else None), int(made)


def measure(d, name, load, div, crack):
    unc = asphalt_io.read_table(os.path.join(d, f"unconfined_{name}_L{load:g}.rut.dat"))
    keep = unc["t"] > skip(unc["t"])
    t, rut = unc["t"][keep], 1e3 * unc["rut_contact"][keep]
    if len(t) < 20:
        return None
    fn = flow_number.flow_numbers(t, rut)["rate"]
    row = {"load": load, "t_end": float(unc["t"][-1]), "rut_end_mm": float(1e3 * unc["rut_contact"][-1]),
           "t_flow": None if fn["at_edge"] else float(fn["flow_number"])}
    # where a proxy is not reached, the time it is known to exceed
    row["t_flow_above"] = row["t_end"] if row["t_flow"] is None else None
    row["t_crack"], row["bonds_made"] = crack_time(unc, crack)
    row["t_crack_above"] = row["t_end"] if row["t_crack"] is None else None
    row["broken_end"] = int(unc["broken"][-1])
    hit20 = np.nonzero(unc["rut_contact"] >= 0.02)[0]
    row["t_20mm"] = float(unc["t"][hit20[0]]) if len(hit20) else None
    cpath = os.path.join(d, f"confined_{name}_L{load:g}.rut.dat")
    if os.path.exists(cpath):
        row["t_div"], within = divergence_time(unc, asphalt_io.read_table(cpath), div)
    else:
        row["t_div"], within = None, None
    row["t_div_above"] = within if row["t_div"] is None else None
    return row


def load_for(rows, key):
    """(load, kind): the load at which the proxy meets its target, by log-log interpolation
    between the two swept loads that bracket it (times fall as the load rises).  kind
    'exact'; 'above' when the bracket's time at the lower load is only a bound (the proxy
    not reached in that run: the load is at least the value given), or when every swept
    load's time is above the target (the load is above the highest swept one, given);
    'below' when every time is below it; (None, None) without a usable sweep."""
    target = TARGETS[key]
    pts = []
    for r in rows:
        if r[key] is not None:
            pts.append((r["load"], r[key], False))
        elif r.get(key + "_above") is not None:
            pts.append((r["load"], r[key + "_above"], True))    # t > that
    known = [(L, t, b) for L, t, b in pts if not b or t >= target]   # a bound below the target says nothing
    for (l0, t0, b0), (l1, t1, b1) in zip(known, known[1:]):
        if t0 >= target >= t1 and t0 != t1 and not b1:
            w = math.log(target / t0) / math.log(t1 / t0)
            return math.exp(math.log(l0) + w * math.log(l1 / l0)), "above" if b0 else "exact"
    if known and all(t >= target for _, t, _ in known):
        return known[-1][0], "above"
    if known and all(t < target for _, t, _ in known):
        return known[0][0], "below"
    return None, None


def plot(rows, png):
    plt = asphalt_io.pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for k, (key, label) in enumerate((("t_div", "unconfined leaves the confined (+10 %)"),
                                      ("t_flow", "flow number (vertical, min rate)"),
                                      ("t_crack", "5 % of the bonds broken"))):
        pts = [(r["load"], r[key]) for r in rows if r[key] is not None]
        if pts:
            ax.plot(*zip(*pts), "o-", color=f"C{k}", label=label)
        up = [(r["load"], r[key + "_above"]) for r in rows if r[key] is None and r.get(key + "_above")]
        if up:
            ax.plot(*zip(*up), "^", color=f"C{k}", mfc="none", label=f"{label}: not by then (later)")
        ax.axhline(TARGETS[key], color=f"C{k}", ls=":", lw=1)
        ax.text(rows[-1]["load"], TARGETS[key], f" seed: {TARGETS[key]:g} s", color=f"C{k}", va="bottom",
                ha="right", fontsize=8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    from matplotlib.ticker import NullFormatter, ScalarFormatter
    ax.set_xticks([r["load"] for r in rows])
    ax.xaxis.set_major_formatter(ScalarFormatter())
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.yaxis.set_major_formatter(ScalarFormatter())
    ax.set_xlabel("wheel load (N/m)")
    ax.set_ylabel("time (s of loading)")
    ax.set_title("203.3 mm unconfined, seed 1: the seed's three times against the load", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    asphalt_io.save_figure(fig, png)


def plot_curves(d, name, rows, png):
    """The sweep's rut depths against the loading time: unconfined solid, confined dashed."""
    plt = asphalt_io.pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for k, r in enumerate(rows):
        for scene, style in (("unconfined", "-"), ("confined", "--")):
            path = os.path.join(d, f"{scene}_{name}_L{r['load']:g}.rut.dat")
            if os.path.exists(path):
                t = asphalt_io.read_table(path, need=("t", "rut_contact"))
                ax.plot(t["t"], 1e3 * t["rut_contact"], style, color=f"C{k}",
                        label=f"{r['load']:g} N/m" if scene == "unconfined" else None)
    for tt in TARGETS.values():
        ax.axvline(tt, color="0.6", ls=":", lw=1)
    ax.set_xlabel("equivalent static loading time (s)")
    ax.set_ylabel("rut depth since first contact (mm)")
    ax.set_title("the load sweep: unconfined (solid) and confined to 100 s (dashed); dotted: 50, 200, 480 s",
                 fontsize=8)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    asphalt_io.save_figure(fig, png)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("dir")
    p.add_argument("--div", type=float, default=0.1, help="the band of t_div (default 0.1: 10 %%)")
    p.add_argument("--crack", type=float, default=0.05, help="the broken fraction of t_crack (default 0.05)")
    p.add_argument("--name", default="203_s1", help="the runs' sample name (default 203_s1: "
                                                    "unconfined_203_s1_L<load>.rut.dat)")
    p.add_argument("--json", help="write the table and the anchored load here")
    p.add_argument("--png", help="write the figure here")
    a = p.parse_args(argv)
    if not a.div > 0:
        raise asphalt_io.InputError(f"--div {a.div}: the band must be > 0 (0.1: 10 %)")
    if not 0 < a.crack < 1:
        raise asphalt_io.InputError(f"--crack {a.crack}: the broken fraction must be in (0, 1) (0.05: 5 %)")
    for path, opt in ((a.json, "--json"), (a.png, "--png")):
        if path:
            asphalt_io.output_path(path, opt)
    loads, left = [], []
    for f in glob.glob(os.path.join(a.dir, f"unconfined_{a.name}_L*.rut.dat")):
        m = re.search(r"_L([0-9]+(?:\.[0-9]*)?)\.rut\.dat$", f)
        if not m:
            print(f"load_anchor: {os.path.basename(f)}: not a load in N/m after _L: left out")
            continue
        L = float(m.group(1))
        done = all(asphalt_io.run_done(os.path.join(a.dir, f"{scene}_{a.name}_L{L:g}"))
                   for scene in ("unconfined", "confined")
                   if os.path.exists(os.path.join(a.dir, f"{scene}_{a.name}_L{L:g}.log")))
        (loads if done else left).append(L)
    loads.sort()
    if left:
        print(f"load_anchor: left out (a run not finished: running, or stopped): "
              f"{', '.join(f'{L:g}' for L in sorted(left))} N/m")
    if len(loads) < 2:
        raise asphalt_io.InputError(f"{a.dir}: fewer than two unconfined_{a.name}_L<load>.rut.dat (a sweep needs "
                                    f"two loads or more: tools/reproduce_study.sh --anchor)")
    rows = []
    for L in loads:
        r = measure(a.dir, a.name, L, a.div, a.crack)
        if r is None:
            print(f"load_anchor: the unconfined run at {L:g} N/m has fewer than 20 rows after the take-up: left out")
        else:
            rows.append(r)
    if len(rows) < 2:
        raise asphalt_io.InputError(f"{a.dir}: fewer than two usable loads")
    fmt = lambda v: "–" if v is None else f"{v:.0f}"
    print("| load (N/m) | t_div (s) | t_flow (s) | t_crack (s) | time to 20 mm (s) | rut at the end (mm) | "
          "broken / made |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        cell = {k: fmt(r[k]) if r[k] is not None or r.get(k + "_above") is None else f"> {r[k + '_above']:.0f}"
                for k in TARGETS}
        print(f"| {r['load']:g} | {cell['t_div']} | {cell['t_flow']} | {cell['t_crack']} | {fmt(r['t_20mm'])} | "
              f"{r['rut_end_mm']:.2f} at {r['t_end']:.0f} s | {r['broken_end']} / {r['bonds_made']} |")
    found = {k: load_for(rows, k) for k in TARGETS}
    anchored = {k: v for k, (v, _) in found.items()}
    word = {"exact": "", "above": ">= ", "below": "<= "}
    for k, (v, kind) in found.items():
        where = "no usable sweep" if v is None else f"{word[kind]}{v:.0f} N/m" + (
            " (above the highest swept load)" if kind == "above" and v == rows[-1]["load"] else
            " (below the lowest swept load)" if kind == "below" else "")
        print(f"load_anchor: {k} = {TARGETS[k]:g} s at {where}")
    # the median of the proxies' loads; a bound orders by its value, and the median is a
    # bound only when the middle one is
    known = sorted((v, kind) for v, kind in found.values() if v is not None)
    chosen = kind = None
    if known:
        chosen, kind = known[(len(known) - 1) // 2] if len(known) % 2 else (
            0.5 * (known[len(known) // 2 - 1][0] + known[len(known) // 2][0]), "exact")
        if len(known) % 2 == 0 and any(k != "exact" for _, k in known[len(known) // 2 - 1:len(known) // 2 + 1]):
            kind = "bound"
        print(f"load_anchor: the median of {len(known)} proxies' loads, {word.get(kind, '~')}{chosen:.0f} N/m "
              f"(they span {known[0][0]:.0f}-{known[-1][0]:.0f} N/m)")
    else:
        print("load_anchor: no proxy is bracketed by the swept loads: sweep a wider range")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"rows": rows, "targets": TARGETS, "div": a.div, "crack": a.crack,
                       "anchored": anchored, "anchored_kind": {k: kd for k, (_, kd) in found.items()},
                       "median": chosen, "median_kind": kind}, f, indent=1)
    if a.png:
        plot(rows, a.png)
        plot_curves(a.dir, a.name, rows, os.path.splitext(a.png)[0] + "_curves.png")
    return 0


if __name__ == "__main__":
    sys.exit(asphalt_io.main(main))
