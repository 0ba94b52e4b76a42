#!/usr/bin/env python3
"""Particle displacement field of a wheel-tracking run (seed Figs. 11, 17) from its
per-atom dump (PREFIX.atoms.dump of examples/common/wheel_tracking.in with -var dump N,
or any `dump custom` with columns id, x, y and radius):
  plot_displacement.py PREFIX.atoms.dump [--ref-frame 0] [--frame -1] [--png FILE] [--arrows 400]
The displacement of every disk is its position in --frame minus its position in
--ref-frame (matched by id; default: the first and the last frame of the file).  Prints
a summary (largest displacement and its disk, mean horizontal and vertical displacement,
the vertical displacement below the wheel's footprint, the share of disks moving up) and
writes a PNG: disks at their current positions coloured by |u| in mm, with arrows (a
subsample of --arrows disks, enlarged by the factor in the legend)."""

import argparse
import os
import sys

import numpy as np

import asphalt_io


def displacement(ref, cur):
    """Current positions, radii, ids and displacements of the disks in both frames."""
    for need in ("id", "x", "y"):
        if need not in ref or need not in cur:
            raise SystemExit(f"plot_displacement.py: the dump has no '{need}' column")
    pos = {int(i): (x, y) for i, x, y in zip(ref["id"], ref["x"], ref["y"])}
    keep = np.array([int(i) in pos for i in cur["id"]])
    ids = cur["id"][keep].astype(int)
    x, y = cur["x"][keep], cur["y"][keep]
    x0 = np.array([pos[i][0] for i in ids])
    y0 = np.array([pos[i][1] for i in ids])
    r = cur["radius"][keep] if "radius" in cur else np.full(len(ids), np.nan)
    return ids, x, y, r, x - x0, y - y0, x0


def summary(ids, x0, ux, uy, footprint):
    u = np.hypot(ux, uy)
    k = int(np.argmax(u))
    lo, hi = footprint
    below = (x0 >= lo) & (x0 <= hi)
    return {"disks": int(len(ids)), "max_u": float(u[k]), "max_id": int(ids[k]),
            "mean_ux": float(np.mean(ux)), "mean_uy": float(np.mean(uy)),
            "mean_uy_below_wheel": float(np.mean(uy[below])) if below.any() else float("nan"),
            "up_share": float(np.mean(uy > 0.0))}


def main(argv=None):
    p = argparse.ArgumentParser()
    p.add_argument("dump")
    p.add_argument("--ref-frame", type=int, default=0, help="reference frame index (default: the first)")
    p.add_argument("--frame", type=int, default=-1, help="frame index (default: the last)")
    p.add_argument("--wheel", type=float, default=0.05,
                   help="wheel width (m), centred on the sample, for the 'below the wheel' mean")
    p.add_argument("--arrows", type=int, default=400, help="number of arrows drawn (0 = none)")
    p.add_argument("--png", default=None, help="default: the dump's name with .displacement.png")
    p.add_argument("--title", default="")
    a = p.parse_args(argv)
    if a.png:
        asphalt_io.output_path(a.png, "--png")
    if not os.path.exists(a.dump):
        sys.exit(f"plot_displacement.py: {a.dump} not found (run the deck with -var dump N)")
    frames = list(asphalt_io.read_dump(a.dump))
    fr = [(f.step, f.by_name()) for f in frames]
    if len(fr) < 2:
        sys.exit(f"plot_displacement.py: {a.dump} has {len(fr)} frame(s); two are needed")
    try:
        (s0, ref), (s1, cur) = fr[a.ref_frame], fr[a.frame]
    except IndexError:
        sys.exit(f"plot_displacement.py: frame index out of range (the file has {len(fr)} frames)")
    ids, x, y, r, ux, uy, x0 = displacement(ref, cur)
    xc = 0.5 * (np.min(ref["x"]) + np.max(ref["x"]))
    s = summary(ids, x0, ux, uy, (xc - 0.5 * a.wheel, xc + 0.5 * a.wheel))
    print(f"displacement from step {s0} to step {s1}: {s['disks']} disks")
    print(f"largest |u| {1e3 * s['max_u']:.6g} mm (disk {s['max_id']})")
    print(f"mean u_x {1e3 * s['mean_ux']:.6g} mm, mean u_y {1e3 * s['mean_uy']:.6g} mm, "
          f"below the wheel ({1e3 * a.wheel:g} mm) u_y {1e3 * s['mean_uy_below_wheel']:.6g} mm, "
          f"moving up {100 * s['up_share']:.4g} %")

    plt = asphalt_io.pyplot()
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle

    u_mm = 1e3 * np.hypot(ux, uy)
    fig, ax = plt.subplots(figsize=(10, 3.6))
    rr = np.where(np.isfinite(r), r, 0.001)
    pc = PatchCollection([Circle((xi, yi), ri) for xi, yi, ri in zip(x, y, rr)], cmap="viridis", linewidth=0)
    pc.set_array(u_mm)
    ax.add_collection(pc)
    if a.arrows > 0 and s["max_u"] > 0.0:
        pick = np.linspace(0, len(ids) - 1, min(a.arrows, len(ids))).astype(int)
        scale = 0.05 * (np.max(x) - np.min(x)) / s["max_u"]    # the largest arrow: 5 % of the width
        ax.quiver(x[pick], y[pick], scale * ux[pick], scale * uy[pick], angles="xy", scale_units="xy",
                  scale=1.0, width=0.0015, color="black")
        ax.text(1.0, 1.01, f"arrows: displacement x {scale:.3g}", transform=ax.transAxes, fontsize=8,
                ha="right", va="bottom")
    fig.colorbar(pc, ax=ax, label="|displacement| (mm)")
    ax.set_xlim(np.min(x - rr), np.max(x + rr))
    ax.set_ylim(np.min(y - rr), np.max(y + rr))
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    # the frames' times in the title: the loading time from PREFIX.rut.dat, else the dump's
    rut = a.dump[: -len(".atoms.dump")] + ".rut.dat" if a.dump.endswith(".atoms.dump") else None
    t0, t1 = (asphalt_io.frame_time(f.step, f.time, rut) for f in (frames[a.ref_frame], frames[a.frame]))
    span = f" ({t0[0]:.4g} to {t1[0]:.4g} {t1[1]})" if t0 and t1 else ""
    ax.set_title((a.title or f"{os.path.basename(a.dump)}: displacement, step {s0} to {s1}") + span, loc="left")
    png = asphalt_io.save_figure(fig, a.png or (a.dump[:-5] if a.dump.endswith(".dump") else a.dump)
                                 + ".displacement.png", dpi=130)
    print(f"wrote {png}")


if __name__ == "__main__":
    asphalt_io.main(main)
