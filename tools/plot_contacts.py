#!/usr/bin/env python3
"""Contact-force statistics of a wheel-tracking run from its `dump local` file
(PREFIX.bonds.dump, columns of compute vepd/local: id_i id_j category bonded fn fs D_ve
D_ep): the seed's Figs. 13-14 and 19-20 as numbers and a PNG.
  plot_contacts.py PREFIX.bonds.dump [--frame -1] [--categories aggregate-aggregate,aggregate-mastic,mastic-mastic]
Per contact category: contacts, bonded, tension/compression counts, mean and largest
normal and shear force, the mean D_ve and D_ep of the bonded ones; a histogram of |normal force| per category and tension vs
compression.  The category names default to the order of pair_coeff * * AC10.vepd
aggregate mastic (the log of pair gran/vepd names them)."""

import argparse
import os
import sys

import numpy as np

import asphalt_io

DEFAULT_CATS = "aggregate-aggregate,aggregate-mastic,mastic-mastic"


def statistics(rows, names):
    stats = []
    for c in range(1, len(names) + 1):
        r = rows[rows[:, 2] == c] if len(rows) else rows
        fn, fs = (r[:, 4], r[:, 5]) if len(r) else (np.zeros(0), np.zeros(0))
        stats.append({
            "category": names[c - 1], "contacts": int(len(r)), "bonded": int(np.sum(r[:, 3] == 1)) if len(r) else 0,
            "compression": int(np.sum(fn > 0)), "tension": int(np.sum(fn < 0)),
            "mean_abs_fn": float(np.mean(np.abs(fn))) if len(r) else 0.0,
            "max_abs_fn": float(np.max(np.abs(fn))) if len(r) else 0.0,
            "mean_fs": float(np.mean(fs)) if len(r) else 0.0,
            "max_fs": float(np.max(fs)) if len(r) else 0.0})
        # damage of the bonded contacts (Figs. 16, 22: how much each mechanism damages)
        b = r[r[:, 3] == 1] if len(r) and r.shape[1] >= 8 else np.zeros((0, 8))
        stats[-1]["mean_dve"] = float(np.mean(b[:, 6])) if len(b) else 0.0
        stats[-1]["mean_dep"] = float(np.mean(b[:, 7])) if len(b) else 0.0
    return stats


def main(argv=None):
    p = argparse.ArgumentParser()
    p.add_argument("dump")
    p.add_argument("--frame", type=int, default=-1, help="frame index (default: the last)")
    p.add_argument("--categories", default=DEFAULT_CATS)
    p.add_argument("--png", default=None)
    a = p.parse_args(argv)
    if a.png:
        asphalt_io.output_path(a.png, "--png")
    if not os.path.exists(a.dump):
        sys.exit(f"plot_contacts.py: {a.dump} not found (run the deck with -var dump N)")
    fr = list(asphalt_io.read_dump(a.dump))
    if not fr:
        sys.exit(f"plot_contacts.py: {a.dump} has no frames")
    try:
        step, rows = fr[a.frame].step, fr[a.frame].rows
    except IndexError:
        sys.exit(f"plot_contacts.py: frame {a.frame} out of range ({a.dump} has {len(fr)} frames)")
    if rows.shape[1] < 6:
        sys.exit(f"plot_contacts.py: {a.dump}: expected the columns of compute vepd/local")
    names = a.categories.split(",")
    st = statistics(rows, names)
    print(f"contacts at step {step} ({a.dump}):")
    print(f"{'category':>22} {'contacts':>8} {'bonded':>7} {'compr.':>7} {'tension':>7} "
          f"{'mean|Fn| N/m':>13} {'max|Fn| N/m':>12} {'mean Fs N/m':>12} {'max Fs N/m':>11} "
          f"{'mean D_ve':>10} {'mean D_ep':>10}")
    for s in st:
        print(f"{s['category']:>22} {s['contacts']:8d} {s['bonded']:7d} {s['compression']:7d} {s['tension']:7d} "
              f"{s['mean_abs_fn']:13.4g} {s['max_abs_fn']:12.4g} {s['mean_fs']:12.4g} {s['max_fs']:11.4g} "
              f"{s['mean_dve']:10.4g} {s['mean_dep']:10.4g}")
    plt = asphalt_io.pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    fmax = max(1e-12, float(np.max(np.abs(rows[:, 4])))) if len(rows) else 1.0
    bins = np.linspace(0, fmax, 30)
    for c, s in enumerate(st, start=1):
        r = rows[rows[:, 2] == c]
        if len(r):
            ax[0].hist(np.abs(r[:, 4]), bins=bins, histtype="step", label=s["category"])
    ax[0].set_xlabel("|normal force| (N per m thickness)")
    ax[0].set_ylabel("contacts")
    ax[0].set_yscale("log")
    ax[0].legend()
    x = np.arange(len(st))
    ax[1].bar(x - 0.2, [s["compression"] for s in st], 0.4, label="compression")
    ax[1].bar(x + 0.2, [s["tension"] for s in st], 0.4, label="tension")
    ax[1].set_xticks(x)
    ax[1].set_xticklabels([s["category"] for s in st], fontsize=8)
    ax[1].set_ylabel("contacts")
    ax[1].legend()
    fig.suptitle(f"contact forces at step {step} (seed Figs. 13-14, 19-20)")
    png = asphalt_io.save_figure(fig, a.png or os.path.splitext(a.dump)[0] + ".forces.png")
    print(f"plot: {png}")


if __name__ == "__main__":
    asphalt_io.main(main)
