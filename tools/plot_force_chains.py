#!/usr/bin/env python3
"""Contact-force network of a wheel-tracking run (seed Figs. 12 and 18): every contact
drawn as a segment between the two disk centres, its width proportional to the normal
force, red for compression and blue for tension, over the disks (grey: aggregate, light:
mastic).  Reads one frame of the atoms dump and the same frame of the contacts dump of
examples/common/wheel_tracking.in (-var dump N or -var frames F):
  plot_force_chains.py PREFIX [--frame -1] [--png FILE] [--title TEXT]
(PREFIX.atoms.dump with id, type, radius, x, y; PREFIX.bonds.dump with compute
vepd/local's id_i id_j category bonded fn fs D_ve D_ep; fn > 0 is compression.)  Prints
the frame's step, the contacts drawn, the largest compressive and tensile force, and the
share of the total normal force that the strongest 10 % of the contacts carry."""

import argparse
import os
import sys

import numpy as np

import asphalt_io


def network(atoms, contacts):
    """Segments (x0, y0, x1, y1) and normal forces of the contacts whose two disks are in
    the atoms frame."""
    pos = {int(i): (x, y) for i, x, y in zip(atoms["id"], atoms["x"], atoms["y"])}
    seg, fn = [], []
    for row in contacts:
        i, j = int(row[0]), int(row[1])
        if i in pos and j in pos:
            seg.append((*pos[i], *pos[j]))
            fn.append(row[4])
    return np.array(seg).reshape(-1, 4), np.array(fn)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("prefix")
    p.add_argument("--frame", type=int, default=-1)
    p.add_argument("--png", default=None, help="default: PREFIX.chains.png")
    p.add_argument("--title", default="")
    a = p.parse_args(argv)
    if a.png:
        asphalt_io.output_path(a.png, "--png")
    adump, bdump = a.prefix + ".atoms.dump", a.prefix + ".bonds.dump"
    for f in (adump, bdump):
        if not os.path.exists(f):
            sys.exit(f"plot_force_chains.py: {f} not found (run the deck with -var dump N or -var frames F)")
    af, bf = list(asphalt_io.read_dump(adump)), list(asphalt_io.read_dump(bdump))
    try:
        astep, atoms = af[a.frame].step, af[a.frame].by_name()
        bstep, rows = bf[a.frame].step, bf[a.frame].rows
    except IndexError:
        sys.exit(f"plot_force_chains.py: frame {a.frame} out of range ({len(af)} atom frames, {len(bf)} contact frames)")
    if astep != bstep:
        sys.exit(f"plot_force_chains.py: frame {a.frame} is step {astep} in {adump} but step {bstep} in {bdump}")
    seg, fn = network(atoms, np.asarray(rows, float).reshape(-1, 8) if len(rows) else np.zeros((0, 8)))
    comp, tens = fn > 0, fn < 0
    mag = np.abs(fn)
    top = np.sort(mag)[::-1][: max(1, len(mag) // 10)] if len(mag) else np.zeros(1)
    share = float(top.sum() / mag.sum()) if mag.sum() > 0 else 0.0
    print(f"force network at step {astep}: {len(fn)} contacts, {int(comp.sum())} in compression, "
          f"{int(tens.sum())} in tension")
    print(f"largest compression {fn.max() if comp.any() else 0.0:.4g} N/m, largest tension "
          f"{-fn.min() if tens.any() else 0.0:.4g} N/m; the strongest 10 % of the contacts carry "
          f"{100 * share:.3g} % of the normal force")

    plt = asphalt_io.pyplot()
    from matplotlib.collections import LineCollection, PatchCollection
    from matplotlib.patches import Circle

    fig, ax = plt.subplots(figsize=(10, 3.6))
    r = atoms.get("radius", np.full(len(atoms["x"]), 0.001))
    typ = atoms.get("type", np.ones(len(atoms["x"])))
    disks = PatchCollection([Circle((x, y), ri) for x, y, ri in zip(atoms["x"], atoms["y"], r)],
                            facecolor=np.where(typ == 1, "0.75", "0.9"), edgecolor="none")
    ax.add_collection(disks)
    fmax = mag.max() if len(mag) and mag.max() > 0 else 1.0
    for mask, col, lab in ((comp, "tab:red", "compression"), (tens, "tab:blue", "tension")):
        if mask.any():
            lines = [((s[0], s[1]), (s[2], s[3])) for s in seg[mask]]
            ax.add_collection(LineCollection(lines, linewidths=0.2 + 3.0 * mag[mask] / fmax, colors=col, label=lab))
    ax.set_xlim(np.min(atoms["x"] - r), np.max(atoms["x"] + r))
    ax.set_ylim(np.min(atoms["y"] - r), np.max(atoms["y"] + r))
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(loc="upper right", fontsize=7)
    # the frame's time in the title: the loading time from PREFIX.rut.dat, else the dump's
    tf = asphalt_io.frame_time(astep, af[a.frame].time, a.prefix + ".rut.dat")
    when = f"{tf[0]:.4g} {tf[1]}" if tf else f"step {astep}"
    ax.set_title((a.title + ": " if a.title else "") + f"contact forces at {when} (width ~ |f_n|, "
                 f"largest {fmax:.3g} N/m)", fontsize=9)
    png = asphalt_io.save_figure(fig, a.png or a.prefix + ".chains.png", dpi=130)
    print(f"wrote {png}")


if __name__ == "__main__":
    asphalt_io.main(main)
