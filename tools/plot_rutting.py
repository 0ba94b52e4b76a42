#!/usr/bin/env python3
"""Summary and figures of a wheel-tracking run (examples/confined, examples/unconfined):
reads PREFIX.rut.dat (written by examples/common/wheel_tracking.in) and writes PNGs:
  PREFIX.rut.png     rut depth against loading time and against cycles (seed Figs. 7-8)
  PREFIX.walls.png   horizontal wall reactions (confined, Figs. 24, 27) or lateral
                     deformation against rut depth (unconfined, Fig. 23)
  PREFIX.bonds.png   intact and broken bonds, damaged bonds (Figs. 15-16, 21-22)
  plot_rutting.py PREFIX [--title TEXT]"""

import argparse
import os

import numpy as np

import asphalt_io

NEED = ("t", "cycles", "rut_full", "rut_contact", "wheel_force", "wheel_contacts", "wall_left",
        "wall_right", "lateral_left", "lateral_right", "plate", "intact", "broken", "damaged_ep", "damaged_ve")


def main(argv=None):
    p = argparse.ArgumentParser()
    p.add_argument("prefix")
    p.add_argument("--title", default="")
    a = p.parse_args(argv)
    d = asphalt_io.read_run_table(a.prefix + ".rut.dat", NEED, "plot_rutting.py")
    plt = asphalt_io.pyplot()

    t, rut = d["t"], 1e3 * d["rut_contact"]
    title = a.title or os.path.basename(a.prefix)
    out = []

    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    ax[0].plot(t, rut, label="since first contact")
    ax[0].plot(t, 1e3 * d["rut_full"], "--", label="since full load")
    ax[0].set_xlabel("equivalent static loading time (s)")
    ax[0].set_ylabel("rut depth (mm)")
    ax[0].legend()
    ax[1].plot(d["cycles"], rut)
    ax[1].set_xlabel("equivalent cycles (2 passes, 0.0837 s each)")
    ax[1].set_ylabel("rut depth (mm)")
    for x in ax:
        x.grid(alpha=0.3)
    fig.suptitle(f"{title}: rut depth")
    out.append(asphalt_io.save_figure(fig, a.prefix + ".rut.png"))

    fig, ax = plt.subplots(figsize=(6, 3.8))
    confined = np.any(d["wall_left"] != 0) or np.any(d["wall_right"] != 0)
    if confined:
        ax.plot(t, -d["wall_left"], label="left wall (pushed outward)")
        ax.plot(t, d["wall_right"], label="right wall")
        ax.set_xlabel("equivalent static loading time (s)")
        ax.set_ylabel("horizontal reaction (N per m thickness)")
        ax.set_title(f"{title}: lateral wall reactions")
    else:
        ax.plot(rut, 1e3 * d["lateral_left"], label="left gauge")
        ax.plot(rut, 1e3 * d["lateral_right"], label="right gauge")
        ax.set_xlabel("rut depth (mm)")
        ax.set_ylabel("lateral deformation (mm)")
        ax.set_title(f"{title}: lateral against vertical deformation")
    ax.legend()
    ax.grid(alpha=0.3)
    out.append(asphalt_io.save_figure(fig, a.prefix + ".walls.png"))

    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    ax[0].plot(t, d["intact"], label="intact")
    ax[0].plot(t, d["broken"], label="broken")
    ax[0].set_ylabel("bonds")
    ax[1].plot(t, d["damaged_ep"], label="D_ep > 0 (plastic damage)")
    ax[1].plot(t, d["damaged_ve"], label="D_ve > 0 (viscoelastic damage)")
    ax[1].set_ylabel("damaged intact bonds")
    for x in ax:
        x.set_xlabel("equivalent static loading time (s)")
        x.legend()
        x.grid(alpha=0.3)
    fig.suptitle(f"{title}: bonds")
    out.append(asphalt_io.save_figure(fig, a.prefix + ".bonds.png"))

    last = {k: v[-1] for k, v in d.items()}
    print(f"\n{title}: {last['t']:.4g} s of loading ({last['cycles']:.3g} equivalent cycles)")
    print(f"  rut depth          {1e3 * last['rut_contact']:.4f} mm since first contact, "
          f"{1e3 * last['rut_full']:.4f} mm since the full load")
    print(f"  wheel force        {last['wheel_force']:.1f} N/m on {int(last['wheel_contacts'])} contacts; "
          f"plate reaction {last['plate']:.1f} N/m")
    if confined:
        print(f"  wall reactions     left {-last['wall_left']:.2f} N/m, right {last['wall_right']:.2f} N/m")
    else:
        print(f"  lateral gauges     left {1e3 * last['lateral_left']:.4f} mm, right {1e3 * last['lateral_right']:.4f} mm")
    print(f"  bonds              {int(last['intact'])} intact, {int(last['broken'])} broken; "
          f"{int(last['damaged_ep'])} with plastic damage, {int(last['damaged_ve'])} with viscoelastic damage")
    if "cpu" in d:
        print(f"  wall time          {last['cpu']:.1f} s")
    print("  plots              " + ", ".join(out))


if __name__ == "__main__":
    asphalt_io.main(main)
