#!/usr/bin/env python3
"""Compare wheel-tracking runs of the same scene made with different numerics or physics
(density scaling, gravity, ...): the rut depth at given loading times, the time to a rut
depth, the flow numbers (tools/flow_number.py), the lateral deformation and the bonds.
The first run is the reference; the others are reported against it, over the loading
time all runs cover.

  compare_runs.py REF.rut.dat RUN.rut.dat [...] [--labels a,b,...] [--times 10,50,100]
                  [--rut 0.02] [--until T] [--json OUT.json] [--plot OUT.png]
                  [--columns wall_left,wall_right,broken]

Prints a markdown table; --plot draws the rut depths against loading time, each run's
time to the rut level marked.  Rut depths are the rut depth since first contact (rut_contact,
the quantity whose numerical error docs/accuracy.md bounds)."""

import argparse
import json
import math

import numpy as np

import asphalt_io
import flow_number


def time_to(t, y, level):
    """The first loading time at which y reaches level (linear between rows), or nan."""
    idx = np.nonzero(y >= level)[0]
    if len(idx) == 0:
        return float("nan")
    k = idx[0]
    if k == 0:
        return float(t[0])
    return float(t[k - 1] + (level - y[k - 1]) * (t[k] - t[k - 1]) / (y[k] - y[k - 1]))


def summary(path, times, rut_level, until=None, columns=()):
    d = asphalt_io.read_table(path, need=("t", "rut_contact") + tuple(columns))
    keep = len(d["t"]) if until is None else int(np.searchsorted(np.asarray(d["t"], float), until, side="right"))
    d = {k: v[:keep] for k, v in d.items()}
    t, rut = np.asarray(d["t"], float), np.asarray(d["rut_contact"], float)
    out = {"file": path, "t_end": float(t[-1]), "rut_end": float(rut[-1]),
           "time_to_rut": time_to(t, rut, rut_level)}
    out["rut_at"] = {f"{x:g}": (float(np.interp(x, t, rut)) if x <= t[-1] else None) for x in times}
    if "lateral_left" in d and "lateral_right" in d:
        lat = np.asarray(d["lateral_left"], float) + np.asarray(d["lateral_right"], float)
        out["lateral_at"] = {f"{x:g}": (float(np.interp(x, t, lat)) if x <= t[-1] else None) for x in times}
    if "broken" in d:
        out["broken_end"] = int(d["broken"][-1])
    # further columns at the times (linear between rows, as the rut depth)
    out["columns_at"] = {c: {f"{x:g}": (float(np.interp(x, t, np.asarray(d[c], float))) if x <= t[-1] else None)
                             for x in times} for c in columns}
    try:
        fn = flow_number.flow_numbers(t, rut)
        # a minimum of the rate at the end of the record is no flow number (not reached)
        out["flow_rate"] = None if fn["rate"]["at_edge"] else fn["rate"]["flow_number"]
        ff = fn["francken"]["flow_number"]
        out["flow_francken"] = ff if ff <= t[-1] else None    # beyond the record: not reached
    except ValueError as e:
        out["flow_error"] = str(e)
    return out


def fmt(v, scale=1.0, digits=4):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "–"
    return f"{v * scale:.{digits}g}"


def plot(path, runs, labels, rows, rut_level, until):
    plt = asphalt_io.pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for run, lab, r in zip(runs, labels, rows):
        d = asphalt_io.read_table(run, need=("t", "rut_contact"))
        t, rut = np.asarray(d["t"], float), np.asarray(d["rut_contact"], float)
        keep = t <= (until if until is not None else np.inf)
        line, = ax.plot(t[keep], 1000 * rut[keep], lw=1.2, label=lab)
        if not math.isnan(r["time_to_rut"]):
            ax.axvline(r["time_to_rut"], color=line.get_color(), ls=":", lw=0.8)
    ax.axhline(1000 * rut_level, color="0.6", lw=0.6)
    ax.set_xlabel("loading time (s)")
    ax.set_ylabel("rut depth since first contact (mm)")
    ax.legend(title=f"dotted: time to {1000 * rut_level:g} mm")
    ax.grid(alpha=0.3)
    asphalt_io.save_figure(fig, path)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs", nargs="+", help="PREFIX.rut.dat files; the first is the reference")
    p.add_argument("--labels", default=None, help="comma-separated names of the runs")
    p.add_argument("--times", default="10,50,100", help="loading times (s) to compare the rut depth at")
    p.add_argument("--rut", type=float, default=0.02, help="the rut depth whose time is compared (m)")
    p.add_argument("--until", type=float, default=None,
                   help="compare over the loading up to this time only (flow numbers depend on the record's length)")
    p.add_argument("--json", default=None)
    p.add_argument("--plot", default=None, help="PNG of the rut depths against loading time")
    p.add_argument("--columns", default="", help="further columns (by name) to compare at --times, e.g. "
                   "wall_left,wall_right,broken: a second table")
    a = p.parse_args(argv)
    columns = tuple(c for c in a.columns.split(",") if c)
    if a.json:
        asphalt_io.output_path(a.json, "--json")
    if a.plot:
        asphalt_io.output_path(a.plot, "--plot")
    labels = a.labels.split(",") if a.labels else a.runs
    if len(labels) != len(a.runs):
        raise asphalt_io.InputError(f"--labels has {len(labels)} names for {len(a.runs)} runs")
    times = [float(x) for x in a.times.split(",") if x]
    rows = [summary(r, times, a.rut, a.until, columns) for r in a.runs]
    ref = rows[0]
    head = ["run", "loading time (s)", "rut at end (mm)", f"time to {a.rut * 1000:g} mm (s)"] + \
        [f"rut at {x:g} s (mm)" for x in times] + ["flow number, min rate (s)", "flow number, Francken (s)",
                                                   "bonds broken"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for lab, r in zip(labels, rows):
        cells = [lab, fmt(r["t_end"]), fmt(r["rut_end"], 1000), fmt(r["time_to_rut"])]
        for x in times:
            v, v0 = r["rut_at"][f"{x:g}"], ref["rut_at"][f"{x:g}"]
            rel = "" if r is ref or v is None or not v0 else f" ({100 * (v - v0) / v0:+.1f} %)"
            cells.append(fmt(v, 1000) + rel)
        cells += [fmt(r.get("flow_rate")), fmt(r.get("flow_francken")), str(r.get("broken_end", "–"))]
        print("| " + " | ".join(cells) + " |")
    if columns:
        print()
        head = ["run", "column"] + [f"at {x:g} s" for x in times]
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
        for c in columns:
            for lab, r in zip(labels, rows):
                cells = [lab, c]
                for x in times:
                    v, v0 = r["columns_at"][c][f"{x:g}"], ref["columns_at"][c][f"{x:g}"]
                    rel = "" if r is ref or v is None or not v0 else f" ({100 * (v - v0) / abs(v0):+.1f} %)"
                    cells.append(fmt(v) + rel)
                print("| " + " | ".join(cells) + " |")
    if a.plot:
        plot(a.plot, a.runs, labels, rows, a.rut, a.until)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"rut_level": a.rut, "runs": dict(zip(labels, rows))}, f, indent=1)


if __name__ == "__main__":
    asphalt_io.main(main)
