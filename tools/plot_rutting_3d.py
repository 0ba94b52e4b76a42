#!/usr/bin/env python3
"""Summary and figures of a 3D wheel-tracking run (examples/confined_3d,
examples/unconfined_3d): reads PREFIX.rut3d.dat (examples/common/wheel_tracking_3d.in)
and writes PNGs:
  PREFIX.rut3d.png    rut depth against passes: since the first contact (the wheel,
                      wherever it is) and at the middle station (the device's reading)
  PREFIX.wheel3d.png  the wheel's stroke along the travel, and its force and mean
                      pressure on the measured contact patch
The device's standard results (EN 12697-22), from the middle station's readings, one per
pass over it (asphalt_io.middle_readings, standard_results; tools/standard_results.py):
  WTS  wheel-tracking slope, mm per 1000 cycles: here the least-squares slope over the
       second half of the readings' cycles (the standard takes 5000 to 10000 cycles)
  PRD  proportional rut depth: the last rut depth at the middle over the slab's height, %
  plot_rutting_3d.py PREFIX [--height H] [--title TEXT]
--height: the slab's height for PRD (m); by default that of the run's slab, named in
PREFIX.manifest.json (its data file's ylo..yhi), when both are there."""

import argparse
import json
import os

import asphalt_io

NEED = ("t", "passes", "mid_passes", "wheel_z", "rut_contact", "rut_mid", "wheel_force", "patch_area",
        "patch_pressure", "intact", "broken")


def main(argv=None):
    p = argparse.ArgumentParser()
    p.add_argument("prefix")
    p.add_argument("--height", type=float, default=0.0, help="the slab's height (m), for PRD")
    p.add_argument("--title", default="")
    a = p.parse_args(argv)
    if not a.height > 0:
        try:
            with open(a.prefix + ".manifest.json") as f:
                slab = json.load(f)["sample"]["path"]
            (_, _), (ylo, yhi), _ = asphalt_io.data_box(slab)
            a.height = yhi - ylo
        except (OSError, KeyError, TypeError, ValueError, asphalt_io.InputError):
            pass    # no manifest or no slab here: PRD asks for --height
    d = asphalt_io.read_run_table(a.prefix + ".rut3d.dat", NEED, "plot_rutting_3d.py")
    plt = asphalt_io.pyplot()
    title = a.title or os.path.basename(a.prefix)
    out = []

    fig, ax = plt.subplots(figsize=(6, 3.8))
    ax.plot(d["passes"], 1e3 * d["rut_contact"], label="since first contact (at the wheel)")
    ax.plot(d["passes"], 1e3 * d["rut_mid"], "o-", ms=3, label="at the middle station")
    ax.set_xlabel("passes")
    ax.set_ylabel("rut depth (mm)")
    ax.legend()
    ax.grid(alpha=0.3)
    ax.set_title(f"{title}: rut depth")
    out.append(asphalt_io.save_figure(fig, a.prefix + ".rut3d.png"))

    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    ax[0].plot(d["t"], 1e3 * d["wheel_z"])
    ax[0].set_xlabel("loading time (s)")
    ax[0].set_ylabel("wheel axis along the travel, z (mm)")
    ax[1].plot(d["t"], d["wheel_force"], label="wheel force (N)")
    ax[1].set_xlabel("loading time (s)")
    ax[1].set_ylabel("force (N)")
    ax2 = ax[1].twinx()
    ax2.plot(d["t"], 1e-3 * d["patch_pressure"], "C1", label="mean pressure on the patch (kPa)")
    ax2.set_ylabel("mean pressure on the patch (kPa)")
    for x in ax:
        x.grid(alpha=0.3)
    fig.suptitle(f"{title}: the wheel")
    out.append(asphalt_io.save_figure(fig, a.prefix + ".wheel3d.png"))

    last = {k: v[-1] for k, v in d.items()}
    wts, prd = asphalt_io.standard_results(*asphalt_io.middle_readings(d), a.height, asphalt_io.WTS_MIN_READINGS_3D)
    print(f"\n{title}: {last['t']:.4g} s of loading, {last['passes']:.3g} passes "
          f"({int(last['mid_passes'])} over the middle station)")
    print(f"  rut depth          {1e3 * last['rut_contact']:.4f} mm since first contact, "
          f"{1e3 * last['rut_mid']:.4f} mm at the middle station")
    print(f"  wheel              {last['wheel_force']:.3g} N on a {1e6 * last['patch_area']:.1f} mm^2 patch "
          f"({1e-3 * last['patch_pressure']:.2f} kPa)")
    print(f"  bonds              {int(last['intact'])} intact, {int(last['broken'])} broken")
    print(f"  EN 12697-22        WTS {wts:.4g} mm per 1000 cycles (second half of the readings), "
          f"PRD {prd:.4g} %" + ("" if a.height > 0 else " (give --height)"))
    if "cpu" in d:
        print(f"  wall time          {last['cpu']:.1f} s")
    print("  plots              " + ", ".join(out))


if __name__ == "__main__":
    asphalt_io.main(main)
