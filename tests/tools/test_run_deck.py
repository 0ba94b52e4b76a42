"""tools/run_deck.py on the small regression sample: a run killed (SIGKILL, as a machine
going down) after its third restart file goes on from the latest one when the same command
is given again, and ends with the uninterrupted run's record (every column but the cpu
clock, to 1e-8: a sum over the outline's chords follows the atoms' order); PREFIX.wall counts the killed part up to its last restart
file; a finished run is not run again, but a later -var time extends it (to the record of
a run made to that time at once; refused with another load); stop_rut stops a run only
from stop_after on; only the last restart file is kept; bad options are refused."""

import argparse
import glob
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np

import asphalt_io
from checks import Checks

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TOOL = os.path.join(ROOT, "tools", "run_deck.py")
SAMPLE = os.path.join(ROOT, "tests", "lammps", "regression", "sample_60x25_s1.data")

ap = argparse.ArgumentParser()
ap.add_argument("--lmp", required=True)
lmp = ap.parse_args().lmp
check = Checks("run_deck")
work = tempfile.mkdtemp(prefix="asphalt-run-deck-")


def cmd(prefix, *extra):
    return [sys.executable, TOOL, "--lmp", lmp, "--scene", "unconfined", "--sample", SAMPLE,
            "--prefix", os.path.join(work, prefix), "--restart", "20000", "-var", "time", "12",
            "-var", "every", "2000", *extra]


full = subprocess.run(cmd("full"), capture_output=True, text=True)
check(f"the uninterrupted run finishes ({full.stderr.strip()[-200:]})",
      full.returncode == 0 and asphalt_io.run_done(os.path.join(work, "full")))

# the run to kill: its own process group, so the kill takes lmp with it
job = subprocess.Popen(cmd("cut"), start_new_session=True)
deadline = time.time() + 120
while time.time() < deadline and job.poll() is None:
    if len(asphalt_io.restart_files(os.path.join(work, "cut"))) >= 3:
        break
    time.sleep(0.05)
killed_early = job.poll() is None
if killed_early:
    os.killpg(job.pid, signal.SIGKILL)
job.wait()
cut = os.path.join(work, "cut")
check("the run was killed while running, after its third restart file", killed_early and not asphalt_io.run_done(cut))
n_before = len(asphalt_io.read_table(cut + ".rut.dat")["step"])
again = subprocess.run(cmd("cut"), capture_output=True, text=True)
check(f"the same command goes on and finishes ({again.stderr.strip()[-200:]})",
      again.returncode == 0 and asphalt_io.run_done(cut))
check("it went on from a restart file (resume), not from zero", "resume" in open(cut + ".log").read() and
      os.path.exists(cut + ".trim.in"))
a = asphalt_io.read_table(os.path.join(work, "full") + ".rut.dat")
b = asphalt_io.read_table(cut + ".rut.dat")
check(f"the record has the same rows ({len(b['step'])} against {len(a['step'])}; {n_before} before the kill)",
      np.array_equal(a["step"], b["step"]) and n_before < len(a["step"]))
# the trajectory is the same to the bit (rut depths, forces, counts); a mean over the
# outline's chords sums them in the atoms' order, which a restart file may change, so
# those may differ in the last printed digit
differ = {k: float(np.max(np.abs(a[k] - b[k]) / np.maximum(np.abs(a[k]), 1e-300)))
          for k in a if k != "cpu" and not np.array_equal(a[k], b[k])}
check(f"every column but the cpu clock is the uninterrupted run's, to 1e-8 (differ: {differ})",
      all(v < 1e-8 for v in differ.values()))
check("the rut depths and the wheel force are the same to the printed digits",
      not {"rut_full", "rut_contact", "wheel_force"} & set(differ) and "rut_contact" in a)
seg = json.load(open(cut + ".segments.json"))
check(f"two parts recorded, the first interrupted ({seg})",
      len(seg) == 2 and seg[0].get("interrupted") and seg[1]["resumed"] and not seg[1].get("interrupted"))
wall = float(open(cut + ".wall").read())
parts = sum(s["end"] - s["start"] for s in seg)
check(f"PREFIX.wall is the parts' sum ({wall} s, {parts:.2f} s)", abs(wall - parts) <= 0.5 + 1e-9)
cpu = float(open(cut + ".cpu").read())
check(f"PREFIX.cpu: lmp's CPU seconds, the finished part's own ({cpu} s, wall {wall} s)",
      0 < cpu <= wall + 1 and abs(cpu - sum(s.get("cpu", s["end"] - s["start"]) for s in seg)) <= 0.5 + 1e-9)
check("only the last restart file is kept", len(asphalt_io.restart_files(cut)) == 1)

# a finished run is not run again
stamp = os.path.getmtime(cut + ".log")
rc = subprocess.run(cmd("cut"), capture_output=True, text=True).returncode
check("a finished run is not run again", rc == 0 and os.path.getmtime(cut + ".log") == stamp)

r = subprocess.run(cmd("cut"), capture_output=True, text=True)
check(f"and says so ({r.stderr.strip()[-160:]})", "finished already" in r.stderr)

# a later -var time extends a finished run from its last restart file, to the record of
# a run made to that time at once; with other physics it is refused
def cmd_to(prefix, t, *extra):
    c = cmd(prefix, *extra)
    c[c.index("time") + 1] = t
    return c


long_ = subprocess.run(cmd_to("long", "16"), capture_output=True, text=True)
ext = subprocess.run(cmd_to("cut", "16"), capture_output=True, text=True)
check(f"a later -var time extends the finished run ({ext.stdout.strip()[-200:]} {ext.stderr.strip()[-200:]})",
      ext.returncode == 0 and "going on from" in ext.stdout and asphalt_io.run_done(cut))
a = asphalt_io.read_table(os.path.join(work, "long") + ".rut.dat")
b = asphalt_io.read_table(cut + ".rut.dat")
differ = {k: float(np.max(np.abs(a[k] - b[k]) / np.maximum(np.abs(a[k]), 1e-300)))
          for k in a if k != "cpu" and len(a[k]) == len(b[k]) and not np.array_equal(a[k], b[k])}
check(f"the extended record is that of a run to 16 s at once ({len(b['step'])} rows, {len(a['step'])}; "
      f"differ {differ})", np.array_equal(a["step"], b["step"]) and all(v < 1e-8 for v in differ.values()))
seg = json.load(open(cut + ".segments.json"))
check(f"three parts, the last a resumed one ({len(seg)})", len(seg) == 3 and seg[2]["resumed"])
r = subprocess.run(cmd_to("cut", "16"), capture_output=True, text=True)
check(f"extended once: the same command again does nothing ({r.stderr.strip()[-120:]})",
      r.returncode == 0 and "finished already" in r.stderr)
r = subprocess.run(cmd_to("cut", "20", "-var", "load", "900"), capture_output=True, text=True)
check(f"an extension with another load is refused ({r.stderr.strip()[-200:]})",
      r.returncode == 1 and "made with load = 700" in r.stderr and "Traceback" not in r.stderr)
# stop_rut acts from stop_after on: a run stopped there is finished for any later time
r = subprocess.run(cmd_to("stop", "12", "-var", "stop_rut", "1e-5", "-var", "stop_after", "3"),
                   capture_output=True, text=True)
d = asphalt_io.read_table(os.path.join(work, "stop") + ".rut.dat")
first = d["t"][np.argmax(d["rut_contact"] > 1e-5)]
check(f"stop_rut does not stop the run before stop_after (past 1e-5 m at {first:.3g} s, ended at "
      f"{d['t'][-1]:.3g} s)", r.returncode == 0 and first < 2.5 and 3 <= d["t"][-1] < 3.3)
r = subprocess.run(cmd_to("stop", "16", "-var", "stop_rut", "1e-5", "-var", "stop_after", "3"),
                   capture_output=True, text=True)
check(f"... and is not extended: it stopped at its stop_rut ({r.stderr.strip()[-120:]})",
      r.returncode == 0 and "finished already" in r.stderr)

# a relative --prefix is taken from the caller's folder (lmp runs in examples/SCENE)
rel = subprocess.run([sys.executable, TOOL, "--lmp", lmp, "--scene", "unconfined", "--sample", SAMPLE, "--prefix",
                      "relrun", "-var", "time", "1", "-var", "every", "2000"], capture_output=True, text=True, cwd=work)
check(f"a relative --prefix writes in the caller's folder ({rel.stderr.strip()[-160:]})",
      rel.returncode == 0 and asphalt_io.run_done(os.path.join(work, "relrun")) and
      os.path.exists(os.path.join(work, "relrun.rut.dat")))
r = subprocess.run(cmd("nofolder/x"), capture_output=True, text=True)
check(f"a --prefix in a folder that does not exist is refused ({r.stderr.strip()[-160:]})",
      r.returncode == 1 and "does not exist" in r.stderr and "Traceback" not in r.stderr)

for bad, msg in ((["-var", "resume", "yes"], "-var resume: set by run_deck.py itself"),
                 (["--restart", "0"], "--restart 0: the steps between restart files must be 1 or more"),
                 (["--scene", "nowhere"], "--scene nowhere: not a wheel-tracking deck")):
    r = subprocess.run(cmd("bad", *bad), capture_output=True, text=True)
    check(f"refused: {' '.join(bad)} ({r.stderr.strip()[-160:]})", r.returncode == 1 and msg in r.stderr)
sys.exit(check.finish())
