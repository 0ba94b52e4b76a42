#!/usr/bin/env python3
"""How far the sample's two sides have lifted off the bottom plate: from a dump with
x, y and radius (or diameter) per disk, the lowest disk edge min(y - R) above the plate
among the disks whose centre lies within --band of the sample's left (right) side.
Unconfined samples without self-weight rotate their halves up off the plate (issue 17).

  side_lift.py DUMP [...] --plate-y=Y --xlo=XLO --xhi=XHI [--band 0.02]

(with "=": a negative value such as --plate-y=-1.2e-05 is then not taken for an option)

--plate-y, --xlo, --xhi: the plate's top and the sample's sides at the start (the rig's
set-up line in the log: 'fix wheel/track: ... sample x [XLO, XHI] ... plate y Y').
Prints the lift of each side (mm; negative: the disks press into the plate)."""

import argparse

import asphalt_io


def lift(frame, plate_y, xlo, xhi, band):
    d = frame.by_name()
    r = d["radius"] if "radius" in d else [0.5 * v for v in d["diameter"]]
    left = [y - R for x, y, R in zip(d["x"], d["y"], r) if x < xlo + band]
    right = [y - R for x, y, R in zip(d["x"], d["y"], r) if x > xhi - band]
    if not left or not right:
        raise asphalt_io.InputError(f"no disk within {band} m of a side (x in [{xlo}, {xhi}])")
    return min(left) - plate_y, min(right) - plate_y


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dumps", nargs="+")
    p.add_argument("--plate-y", type=float, required=True)
    p.add_argument("--xlo", type=float, required=True)
    p.add_argument("--xhi", type=float, required=True)
    p.add_argument("--band", type=float, default=0.02, help="width of each side's strip (m)")
    a = p.parse_args(argv)
    for path in a.dumps:
        lo, hi = lift(asphalt_io.last_frame(path, arrays=False), a.plate_y, a.xlo, a.xhi, a.band)
        print(f"{path}: lift left {1000 * lo:.3f} mm, right {1000 * hi:.3f} mm")


if __name__ == "__main__":
    asphalt_io.main(main)
