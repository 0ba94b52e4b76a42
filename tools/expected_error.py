#!/usr/bin/env python3
"""The expected error of a wheel-tracking run's numerical settings, from the
error-against-run-time study (docs/accuracy.md; tables in tools/accuracy/<scene>.json,
written by tools/accuracy_study.py).  examples/common/wheel_tracking.in calls it at the
end of every run:

  expected_error.py --scene confined --mscale 1e4 --dt 1.8e-4 --critical 3.7e-4 [--time 600]
                    [--loading cyclic] [--law 2] [--gravity 9.81] [--geometry slice]

--critical is the packing's guaranteed-stable time step at the run's density scaling
(pair gran/vepd, compute pair gran/vepd [1]).  The settings match a studied run when the
density scaling is the same and the time step, as a fraction of the critical estimate,
is at most the studied one; between two studied scalings the larger one bounds the
error.  Anything else is outside the studied range, and the tool says so.  A study made
with another contact-law version (compute pair gran/vepd value 3) or another gravity
applies to no run: then no estimate is given, as for a geometry without a study
(--geometry: 2d, the default; slice, the 3D slice of examples/slice_3d; 3d, the rolling
wheel of examples/confined_3d and unconfined_3d: tools/accuracy/<scene>_slice.json,
<scene>_3d.json); likewise a run whose parameter file
(--params, the deck's ${params}) is not the study's (the study's params_sha256; a study
without the key was made with potentials/AC10.vepd as of issue 15: STUDY_PARAMS_SHA256)."""

import argparse
import json
import os
import sys

import asphalt_io
from write_manifest import sha256 as file_sha256    # the manifest's hash of the parameter file

HERE = os.path.dirname(os.path.abspath(__file__))
# the parameter file of a study without params_sha256: potentials/AC10.vepd as the committed
# studies (tools/accuracy/*.json) were made with
STUDY_PARAMS_SHA256 = "7b122c4e90d329cf99932e69701f9b56c85bf947ccd8b45175a40f387ab59ae0"


# the study file's suffix and the words for each geometry
GEOMETRY = {"2d": ("", ""), "slice": ("_slice", " (3D slice)"), "3d": ("_3d", " (3D, rolling wheel)")}


def estimate(study, mscale, frac):
    """(row, how) of the study that bounds these settings, or (None, reason).  The error
    is taken to grow with the density scaling and with the time-step fraction (as the
    study shows): the bounding run is the one of the smallest studied scaling >= mscale
    that has a fraction >= frac, and of that scaling the smallest such fraction."""
    runs = [r for r in study["runs"] if r.get("dt_fraction") is not None]
    if not runs:
        return None, "the study has no runs with a time step relative to the critical estimate"
    if not (mscale > 0 and frac > 0):
        return None, f"density scaling {mscale:g} and dt fraction {frac:g} must be > 0"
    scalings = sorted({r["mscale"] for r in runs})
    if mscale > scalings[-1] * (1 + 1e-6):
        return None, f"density scaling {mscale:g} is above the largest studied ({scalings[-1]:g})"
    for m in (x for x in scalings if x >= mscale * (1 - 1e-6)):
        ok = [r for r in runs if abs(r["mscale"] - m) <= 1e-6 * m and r["dt_fraction"] >= frac * (1 - 1e-3)]
        if ok:
            row = min(ok, key=lambda r: r["dt_fraction"])
            exact = abs(m - mscale) <= 1e-6 * m and abs(row["dt_fraction"] - frac) <= 1e-3 * frac
            return row, "studied" if exact else \
                f"bounded by the studied run at density scaling {m:g}, dt = {row['dt_fraction']:g} x critical"
    fmax = max(r["dt_fraction"] for r in runs if r["mscale"] >= mscale * (1 - 1e-6))
    return None, f"dt = {frac:.3g} x the critical estimate is above the largest studied fraction {fmax:g} at density " \
                 f"scalings >= {mscale:g}"


def main(argv=None):
    p = argparse.ArgumentParser()
    p.add_argument("--scene", required=True, help="confined or unconfined")
    p.add_argument("--mscale", type=float, required=True)
    p.add_argument("--dt", type=float, required=True)
    p.add_argument("--critical", type=float, required=True)
    p.add_argument("--time", type=float, default=None, help="the run's loading time (s)")
    p.add_argument("--loading", default="static", choices=("static", "cyclic"))
    p.add_argument("--geometry", default="2d", choices=tuple(GEOMETRY),
                   help="2d (disks), slice (the 2D rig on a periodic slice of spheres), 3d (the rolling wheel)")
    p.add_argument("--law", type=float, default=None, help="the run's contact-law version (vepd::kLawVersion)")
    p.add_argument("--gravity", type=float, default=None, help="the run's gravity (m/s^2 on the real masses)")
    p.add_argument("--params", default=None, type=asphalt_io.path_arg,
                   help="the run's parameter file (compared with the study's by SHA-256)")
    p.add_argument("--study", default=None, type=asphalt_io.path_arg,
                   help="default: tools/accuracy/<scene>.json, cyclic: tools/accuracy/<scene>_cyclic.json")
    p.add_argument("--out", default=None, type=asphalt_io.path_arg,
                   help="write the line to this file as a LAMMPS print command instead of to stdout (the deck "
                        "includes it: LAMMPS prints it to the screen and the log, in order with its own "
                        "buffered output)")
    a = p.parse_args(argv)
    if a.out and not os.path.isdir(os.path.dirname(os.path.abspath(a.out))):
        sys.exit(f"expected_error.py: --out {a.out}: the output folder {os.path.dirname(os.path.abspath(a.out))} "
                 f"does not exist")
    line = report(a)
    if not a.out:
        print(line)
    else:
        with open(a.out, "w") as f:
            # LAMMPS 2025 parses a printed line again: no quote of either kind inside
            f.write('print "' + line.replace('"', "`").replace("'", "`").replace("$", "") + '"\n')
    return 0


def physics_mismatch(study, a, cyclic):
    """Why the study does not apply to this run's physics, or "".  A study without the
    keys predates them: contact law 1, and gravity only with cyclic loading (the decks'
    defaults then)."""
    law = int(study.get("law_version", 1))
    gravity = float(study.get("gravity", 9.81 if cyclic else 0.0))
    if a.law is not None and int(round(a.law)) != law:
        return f"the study was made with contact-law version {law}, this run uses version {int(round(a.law))}"
    if a.gravity is not None and abs(a.gravity - gravity) > 1e-9 * max(1.0, gravity):
        return f"the study was made with gravity {gravity:g} m/s^2, this run uses {a.gravity:g}"
    if a.params is not None:
        want = study.get("params_sha256", STUDY_PARAMS_SHA256)
        try:
            have = file_sha256(a.params)
        except OSError as e:
            return f"the run's parameter file {a.params} cannot be read ({e.strerror})"
        if have != want:
            return (f"the parameter file differs from the study's ({a.params}: SHA-256 {have[:12]}..., "
                    f"the study's {want[:12]}...)")
    return ""


def report(a):
    cyclic = a.loading == "cyclic"
    suffix, words = GEOMETRY[a.geometry]
    path = a.study or os.path.join(HERE, "accuracy", f"{a.scene}{suffix}{'_cyclic' if cyclic else ''}.json")
    head = f"expected error (docs/accuracy.md): density scaling {a.mscale:g}, dt {a.dt:.4g} s"
    if not (a.critical > 0):
        return f"{head}: no critical estimate from pair gran/vepd (dt/check none?): no estimate"
    frac = a.dt / a.critical
    head += f" = {frac:.3g} x the critical estimate {a.critical:.4g} s"
    if not os.path.exists(path):
        return (f"{head}: no study for scene {a.scene}{words}{' with cyclic loading' if cyclic else ''} ({path}): "
                f"no estimate")
    with open(path) as f:
        study = json.load(f)
    where = f"{study['scene']}, {study['sample']}, {study['time']:g} s of loading"
    mismatch = physics_mismatch(study, a, cyclic)
    if mismatch:
        return f"{head}: no estimate applies: {mismatch} (study: {where}; docs/accuracy.md)"
    row, how = estimate(study, a.mscale, frac)
    if row is None:
        return f"{head}: outside the studied range ({how}; study: {where})"
    if row is study["runs"][0]:
        return (f"{head}: the reference settings of the study ({where}); its error is that of the model, "
                f"not of these numerics")
    if cyclic:
        if "peak_max" not in row:
            return f"{head}: the cyclic study has no per-pass error for these settings ({where}): no estimate"
        return (f"{head}: rut depth under the passes' peak load within {100 * row['peak_max']:.2g} % of the "
                f"reference run over {row.get('peak_passes', 0)} passes ({how}; study: {where}, cyclic)")
    line = (f"{head}: rut depth since first contact within {100 * row['rut_max']:.2g} % of the reference run over "
            f"the loading "
            f"({100 * row['rut_max_late']:.2g} % after the first 10 %, {100 * row['rut_rms']:.2g} % RMS, "
            f"{100 * row['rut_end']:+.2g} % at the end), intact bonds {row['intact']:+d} "
            f"({how}; study: {where})")
    if "mid_max" in row:
        line += (f"; rut depth at the middle station within {100 * row['mid_max']:.2g} % over "
                 f"{row['mid_passes']} reading(s) (crossings after the first)")
    if a.time is not None and a.time > 1.5 * study["time"]:
        line += f"; this run loaded for {a.time:g} s, the study for {study['time']:g} s: extrapolated"
    return line


if __name__ == "__main__":
    sys.exit(main())
