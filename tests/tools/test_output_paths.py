"""Every tool checks its output path before its work (issue 15, item 9): an output into
a missing folder ends at once with a message that names the option and the folder, not
with a traceback after the work (tools/make_sample.py used to pack the whole sample
first)."""

import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = os.path.join(HERE, "..", "..", "tools")
from checks import Checks

check = Checks("output_paths")

with tempfile.TemporaryDirectory() as d:
    missing = os.path.join(d, "no-such-folder")
    dump = os.path.join(d, "x.dump")    # inputs that are never read: the check comes first
    open(dump, "w").close()
    cases = {
        "make_sample.py": (["--width", "0.06", "--height", "0.025", "--out", f"{missing}/s.data",
                            "--lmp", "/nonexistent/lmp"], "--out"),
        "plot_contacts.py": ([dump, "--png", f"{missing}/f.png"], "--png"),
        "plot_displacement.py": ([dump, "--png", f"{missing}/f.png"], "--png"),
        "plot_force_chains.py": ([os.path.join(d, "x"), "--png", f"{missing}/f.png"], "--png"),
        "expected_error.py": (["--scene", "confined", "--mscale", "1000", "--dt", "1e-6", "--critical", "1e-5",
                               "--out", f"{missing}/e.in"], "--out"),
        "accuracy_study.py": (["--sample", dump, "--lmp", "/nonexistent/lmp", "--out", f"{missing}/study"], "--out"),
        "write_manifest.py": (["--out", f"{missing}/m.json", "--params", dump, "--sample", dump,
                               "--lammps-version", "20210929"], "write_manifest: the output folder"),
    }
    for tool, (args, option) in cases.items():
        t0 = time.time()
        r = subprocess.run([sys.executable, os.path.join(TOOLS, tool)] + args, capture_output=True, text=True)
        took = time.time() - t0
        err = r.stderr.strip().splitlines()
        check(f"{tool}: fails (exit {r.returncode})", r.returncode != 0)
        check(f"{tool}: no traceback ({err[-1] if err else ''})", "Traceback" not in r.stderr)
        check(f"{tool}: names the option and the missing folder ({err[-1] if err else ''})",
              (option + " ") in r.stderr and missing in r.stderr and "does not exist" in r.stderr)
        check(f"{tool}: before any work ({took:.1f} s)", took < 20)
        check(f"{tool}: wrote nothing", not os.path.exists(missing))
    # a folder that exists is fine (make_sample.py then goes on, and fails for the lmp)
    r = subprocess.run([sys.executable, os.path.join(TOOLS, "expected_error.py"), "--scene", "confined",
                        "--mscale", "1000", "--dt", "1e-6", "--critical", "1e-5", "--out", f"{d}/e.in"],
                       capture_output=True, text=True)
    check("expected_error.py: an existing folder is fine", r.returncode == 0 and os.path.isfile(f"{d}/e.in"))

check.finish()
