"""tools/expected_error.py on a synthetic study: which studied run bounds which settings."""

import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "..", "..", "tools", "expected_error.py")
from checks import Checks

check = Checks("expected_error")
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools"))
import expected_error    # noqa: E402
STUDY_SHA = expected_error.file_sha256(os.path.join(HERE, "..", "..", "potentials", "AC10.vepd"))


def row(ms, frac, err):
    return {"mscale": ms, "dt": 1e-6, "dt_fraction": frac, "wall": 1.0, "rut_max": err, "rut_max_late": err / 2,
            "rut_rms": err / 4, "rut_end": err / 8, "intact": 0, "side": 0.0}


study = {"scene": "confined", "sample": "s.data", "time": 20.0, "final_rut_reference": 5e-4,
         "runs": [row(1, 0.5, 0.0), row(100, 0.5, 0.01), row(1e4, 0.5, 0.03), row(1e4, 0.9, 0.05)]}
with tempfile.TemporaryDirectory() as d:
    path = os.path.join(d, "confined.json")
    with open(path, "w") as f:
        json.dump(study, f)

    def run(ms, dt, crit=1.0, time=None, out=None):
        cmd = [sys.executable, TOOL, "--scene", "confined", "--study", path, "--mscale", str(ms), "--dt", str(dt),
               "--critical", str(crit)]
        if time is not None:
            cmd += ["--time", str(time)]
        if out:
            cmd += ["--out", out]
        r = subprocess.run(cmd, capture_output=True, text=True)
        check(f"exit 0 ({r.stderr.strip()})", r.returncode == 0)
        return r.stdout

    o = run(1e4, 0.5)
    check("a studied setting: its error", "rut depth since first contact within 3 %" in o and "(studied;" in o)
    o = run(1e4, 0.7)
    check("a smaller time step than a studied one: bounded by it", "within 5 %" in o and "dt = 0.9 x critical" in o)
    o = run(1e3, 0.5)
    check("between two scalings: the larger bounds it", "within 3 %" in o and "density scaling 10000" in o)
    o = run(1e5, 0.5)
    check("above the largest scaling: outside", "outside the studied range" in o and "above the largest" in o)
    o = run(1e4, 1.2)
    check("a larger time step than studied: outside", "outside the studied range" in o and "largest studied fraction 0.9" in o)
    o = run(100, 0.7)
    check("a fraction studied only at a larger scaling: bounded by that run",
          "within 5 %" in o and "density scaling 10000, dt = 0.9 x critical" in o)
    o = run(0, 0.5)
    check("a scaling of 0: outside", "outside the studied range" in o)
    o = run(1, 0.3)
    check("the reference settings", "reference settings" in o)
    o = run(100, 0.5, time=600)
    check("a longer run than studied: extrapolated", "extrapolated" in o)
    o = run(100, 2.0e-6, crit=4e-6)
    check("dt as a fraction of the critical estimate", "= 0.5 x the critical estimate" in o and "within 1 %" in o)
    out = os.path.join(d, "e.txt")
    o = run(1e4, 0.5)
    o_out = run(1e4, 0.5, out=out)
    check("--out writes the line as a LAMMPS print", open(out).read().strip() == f'print "{o.strip()}"')
    # (issue 15: the deck includes the file; a line of the tool's own on stdout reached
    # the screen out of order with LAMMPS's buffered output, and twice)
    check("--out: nothing on stdout", o_out == "")
    o = run(1e4, 0.5, crit=0)
    check("no critical estimate: says so", "no estimate" in o)
    # the physics must be the study's: the contact law's version and gravity
    lawed = dict(study, law_version=2, gravity=9.81)
    lpath = os.path.join(d, "lawed.json")
    with open(lpath, "w") as f:
        json.dump(lawed, f)

    def run_law(law, gravity, path=lpath):
        r = subprocess.run([sys.executable, TOOL, "--scene", "confined", "--study", path, "--mscale", "1e4",
                            "--dt", "0.5", "--critical", "1", "--law", str(law), "--gravity", str(gravity)],
                           capture_output=True, text=True)
        check(f"law/gravity: exit 0 ({r.stderr.strip()})", r.returncode == 0)
        return r.stdout
    o = run_law(2, 9.81)
    check("the study's law and gravity: studied", "(studied;" in o)
    o = run_law(3, 9.81)
    check("another law version: no estimate applies, says which",
          "no estimate applies: the study was made with contact-law version 2, this run uses version 3" in o
          and "within" not in o)
    o = run_law(2, 0)
    check("another gravity: no estimate applies", "no estimate applies: the study was made with gravity 9.81" in o)
    o = run_law(2, 0, path=path)
    check("a study without the keys is law 1: a law-2 run gets no estimate",
          "contact-law version 1, this run uses version 2" in o)
    # the parameter file must be the study's (issue 15, item 2): by SHA-256; a study without
    # the key was made with potentials/AC10.vepd
    ac10 = os.path.join(HERE, "..", "..", "potentials", "AC10.vepd")
    stiff = os.path.join(HERE, "..", "lammps", "param_files", "AC10_moduli_x1000.vepd")

    def run_params(params, path=path):
        r = subprocess.run([sys.executable, TOOL, "--scene", "confined", "--study", path, "--mscale", "1e4",
                            "--dt", "0.5", "--critical", "1", "--params", params], capture_output=True, text=True)
        check(f"params: exit 0 ({r.stderr.strip()})", r.returncode == 0)
        return r.stdout
    o = run_params(ac10)
    check("a study without params_sha256, the run with potentials/AC10.vepd: studied", "(studied;" in o)
    o = run_params(stiff)
    check(f"another parameter file: no estimate applies ({o.strip()[-150:]})",
          "no estimate applies: the parameter file differs from the study's" in o and "within" not in o)
    hpath = os.path.join(d, "hashed.json")
    with open(hpath, "w") as f:
        json.dump(dict(study, params_sha256="0" * 64), f)
    o = run_params(ac10, path=hpath)
    check("the study's params_sha256 decides", "the parameter file differs from the study's" in o)
    o = run_params(os.path.join(d, "no_such.vepd"))
    check("an unreadable parameter file: no estimate, says why", "no estimate applies" in o and "cannot be read" in o)
    for name in ("confined", "unconfined", "unconfined_cyclic", "confined_3d"):
        with open(os.path.join(HERE, "..", "..", "tools", "accuracy", name + ".json")) as f:
            key = json.load(f).get("params_sha256")
        check(f"tools/accuracy/{name}.json: made with potentials/AC10.vepd", key == STUDY_SHA)
    # cyclic loading: the per-pass peak error of a cyclic study
    cyc = dict(study, runs=[dict(row(1, 0.5, 0.0), peak_max=0.0, peak_passes=5),
                            dict(row(10, 0.5, 0.7), peak_max=0.003, peak_passes=5), row(100, 0.5, 0.9)])
    cpath = os.path.join(d, "confined_cyclic.json")
    with open(cpath, "w") as f:
        json.dump(cyc, f)

    def run_cyclic(ms, study_path):
        r = subprocess.run([sys.executable, TOOL, "--scene", "confined", "--loading", "cyclic", "--study", study_path,
                            "--mscale", str(ms), "--dt", "0.5", "--critical", "1"], capture_output=True, text=True)
        check(f"cyclic: exit 0 ({r.stderr.strip()})", r.returncode == 0)
        return r.stdout
    o = run_cyclic(10, cpath)
    check(f"cyclic: the per-pass peak error, not the static one ({o.strip()[-160:]})",
          "under the passes' peak load within 0.3 % of the reference run over 5 passes" in o and "within 70" not in o)
    o = run_cyclic(100, cpath)
    check("cyclic: a studied run without a per-pass error: no estimate", "no estimate" in o)
    o = run_cyclic(10, os.path.join(d, "missing_cyclic.json"))
    check("cyclic: no cyclic study: says so", "no study for scene confined with cyclic loading" in o)
    # 3D (the rolling wheel): the study of <scene>_3d.json, with the middle station's per-crossing error;
    # the slice (section yes) without a study says so
    s3 = dict(study, scene="confined_3d", runs=[dict(row(10, 0.5, 0.0), mid_max=0.0, mid_passes=2),
                                                dict(row(1000, 0.5, 0.02), mid_max=0.004, mid_passes=2)])
    with open(os.path.join(d, "confined_3d.json"), "w") as f:
        json.dump(s3, f)

    def run_geometry(geometry, study_path=None):
        cmd = [sys.executable, TOOL, "--scene", "confined", "--geometry", geometry, "--mscale", "1000", "--dt", "0.5",
               "--critical", "1"] + (["--study", study_path] if study_path else [])
        r = subprocess.run(cmd, capture_output=True, text=True)
        check(f"{geometry}: exit 0 ({r.stderr.strip()})", r.returncode == 0)
        return r.stdout
    o = run_geometry("3d", os.path.join(d, "confined_3d.json"))
    check(f"3D: the rut error and the middle station's ({o.strip()[-140:]})",
          "within 2 %" in o and "middle station within 0.4 % over 2 reading(s)" in o)
    o = run_geometry("slice", os.path.join(d, "missing_slice.json"))
    check("the slice without a study: says so", "no study for scene confined (3D slice)" in o and "no estimate" in o)
    # the geometry picks the study file: tools/accuracy/<scene>_slice.json, <scene>_3d.json
    o = run_geometry("slice")
    check(f"--geometry slice looks for tools/accuracy/confined_slice.json ({o.strip()[-90:]})",
          os.path.join("accuracy", "confined_slice.json") in o or "study: confined_slice" in o)
    o = run_geometry("3d")
    check(f"--geometry 3d reads tools/accuracy/confined_3d.json ({o.strip()[-90:]})",
          "study: confined_3d" in o or os.path.join("accuracy", "confined_3d.json") in o)
check.finish()
