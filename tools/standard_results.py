#!/usr/bin/python3
"""EN 12697-22's standard results of a 3D wheel-tracking run, for the deck's end-of-run
line (examples/common/wheel_tracking_3d.in calls it) and for a user:

  standard_results.py PREFIX.rut3d.dat --sample SLAB.data [--out FILE.in]

From the middle station's readings, one per pass over it (rut_mid at each new mid_passes),
against the equivalent cycles (passes / 2) (asphalt_io.middle_readings, standard_results):
  WTS  wheel-tracking slope, mm per 1000 cycles: the least-squares slope over the second
       half of the record's cycles (the standard reads it over 5000 to 10 000 cycles;
       our runs are shorter, so this is the standard's formula on a shorter test)
  PRD  proportional rut depth, %: the last middle-station reading over the slab's height
       (its mould's, the data file's ylo..yhi)
Prints them; with --out, writes them instead as LAMMPS variables (en_wts, en_prd: numbers, or
"n/a" where the record is too short: PRD before the first reading, WTS with fewer than
asphalt_io.WTS_MIN_READINGS_3D = 5 readings in the second half of the cycles: the slope
of two or three readings is the scatter of the passes)."""

import argparse
import math

import asphalt_io
from asphalt_io import InputError


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("table", help="a 3D run's PREFIX.rut3d.dat")
    p.add_argument("--sample", required=True, help="the run's slab (its data file: the height for PRD)")
    p.add_argument("--out", help="LAMMPS variables for the deck (variable en_wts string ..., en_prd)")
    a = p.parse_args(argv)
    if a.out:
        asphalt_io.output_path(a.out)
    d = asphalt_io.read_run_table(a.table, ("passes", "mid_passes", "rut_mid"), "standard_results.py")
    (_, _), (ylo, yhi), _ = asphalt_io.data_box(a.sample)
    if not yhi > ylo:
        raise InputError(f"{a.sample}: its height yhi - ylo = {yhi - ylo!r} is not positive")
    cycles, rut = asphalt_io.middle_readings(d)
    wts, prd = asphalt_io.standard_results(cycles, rut, yhi - ylo, asphalt_io.WTS_MIN_READINGS_3D)
    fmt = lambda v, f: f.format(v) if math.isfinite(v) else "n/a"    # noqa: E731
    if not a.out:
        print(f"EN 12697-22: WTS {fmt(wts, '{:.4g}')} mm per 1000 cycles (the second half of {len(rut)} "
              f"readings over {0.5 * d['passes'][-1]:.3g} cycles), PRD {fmt(prd, '{:.4g}')} % of the slab's "
              f"{1e3 * (yhi - ylo):.4g} mm")
    if a.out:
        with open(a.out, "w") as f:
            f.write(f"variable en_wts string {fmt(wts, '{:.6g}')}\nvariable en_prd string {fmt(prd, '{:.6g}')}\n")
    return 0


if __name__ == "__main__":
    asphalt_io.main(main)
