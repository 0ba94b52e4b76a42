#!/usr/bin/env python3
"""The slab's surface profile of a 3D wheel-tracking run (issue 19), from its atoms dump
(examples/common/wheel_tracking_3d.in with -var dump N): the height of the top surface
along the wheel's path (over z, at the path's centre line x = --x) and across it (over x,
at the middle station z = --z), per frame, and the rut profile: the drop since the first
frame.  The top surface at a point is the highest sphere top over it, max(y + sqrt(R^2 -
d^2)) over the spheres within R of it (d: the horizontal distance); --band averages the
profile over a strip of that half-width (m) perpendicular to it.

  surface_profile.py PREFIX --x X --z Z [--step 0.001] [--band 0.002] [--frame -1]
                     [--csv OUT.csv] [--plot OUT.png]

Prints the largest rut depth of each profile in the chosen frame."""

import argparse

import numpy as np

import asphalt_io


def top_height(P, R, x, z):
    """The top surface's height over the point (x, z): the highest sphere top there, or
    nan if no sphere is over it."""
    d2 = (P[:, 0] - x) ** 2 + (P[:, 2] - z) ** 2
    over = d2 < R * R
    if not np.any(over):
        return float("nan")
    return float(np.max(P[over, 1] + np.sqrt(R[over] ** 2 - d2[over])))


def profile(P, R, points, band, across):
    """Heights at the (x, z) points, each the mean over a strip of half-width band
    perpendicular to the profile (5 samples)."""
    out = []
    for x, z in points:
        offs = np.linspace(-band, band, 5) if band > 0 else [0.0]
        h = [top_height(P, R, x, z + o) if across else top_height(P, R, x + o, z) for o in offs]
        out.append(np.nanmean(h) if np.any(np.isfinite(h)) else float("nan"))
    return np.array(out)


def frames_of(path):
    out = []
    for f in asphalt_io.read_dump(path):
        c = f.by_name()
        out.append((f.step, np.column_stack([c["x"], c["y"], c["z"]]), np.asarray(c["radius"])))
    if not out:
        raise asphalt_io.InputError(f"{path}: no frames")
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("prefix")
    p.add_argument("--x", type=float, required=True, help="the path's centre line across (m)")
    p.add_argument("--z", type=float, required=True, help="the middle station along the travel (m)")
    p.add_argument("--step", type=float, default=0.001, help="spacing of the profile points (m)")
    p.add_argument("--band", type=float, default=0.002, help="half-width of the averaging strip (m)")
    p.add_argument("--frame", type=int, default=-1)
    p.add_argument("--csv")
    p.add_argument("--plot")
    a = p.parse_args(argv)
    frames = frames_of(a.prefix + ".atoms.dump")
    step0, P0, R0 = frames[0]
    step, P, R = frames[a.frame]
    lo, hi = (P0 - R0[:, None]).min(axis=0), (P0 + R0[:, None]).max(axis=0)
    zs = np.arange(lo[2] + a.step, hi[2] - a.step / 2, a.step)
    xs = np.arange(lo[0] + a.step, hi[0] - a.step / 2, a.step)
    along = [(a.x, z) for z in zs]
    across = [(x, a.z) for x in xs]
    h_along0, h_along = profile(P0, R0, along, a.band, False), profile(P, R, along, a.band, False)
    h_across0, h_across = profile(P0, R0, across, a.band, True), profile(P, R, across, a.band, True)
    rut_along, rut_across = h_along0 - h_along, h_across0 - h_across
    print(f"surface_profile.py: step {step} against step {step0}: along the path (x = {a.x:g} m) the largest "
          f"rut depth {1e3 * np.nanmax(rut_along):.4f} mm at z = {zs[np.nanargmax(rut_along)]:.4g} m; across it "
          f"(z = {a.z:g} m) {1e3 * np.nanmax(rut_across):.4f} mm at x = {xs[np.nanargmax(rut_across)]:.4g} m")
    if a.csv:
        with open(asphalt_io.output_path(a.csv, "--csv"), "w") as f:
            f.write("# profile position_m height_first_m height_m rut_m\n")
            for name, pos, h0, h in (("along", zs, h_along0, h_along), ("across", xs, h_across0, h_across)):
                for k in range(len(pos)):
                    f.write(f"{name} {pos[k]!r} {h0[k]!r} {h[k]!r} {h0[k] - h[k]!r}\n")
    if a.plot:
        plt = asphalt_io.pyplot()
        fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
        ax[0].plot(1e3 * zs, 1e3 * rut_along)
        ax[0].set_xlabel("z along the travel (mm)")
        ax[0].set_title(f"along the path (x = {1e3 * a.x:g} mm)")
        ax[1].plot(1e3 * xs, 1e3 * rut_across)
        ax[1].set_xlabel("x across the path (mm)")
        ax[1].set_title(f"across it (z = {1e3 * a.z:g} mm)")
        for x in ax:
            x.set_ylabel("rut depth since the first frame (mm)")
            x.grid(alpha=0.3)
        asphalt_io.save_figure(fig, a.plot)


if __name__ == "__main__":
    asphalt_io.main(main)
