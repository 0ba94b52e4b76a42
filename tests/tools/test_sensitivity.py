"""tools/sensitivity.py on a synthetic study folder whose runs have known quantities: the
paired effects over the structures, their Student-t intervals, a censored run marked as a
bound, --plan's count of the runs to do, and bad input refused."""

import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

from checks import Checks

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(os.path.dirname(os.path.dirname(HERE)), "tools", "sensitivity.py")
check = Checks("sensitivity")
study = tempfile.mkdtemp(prefix="asphalt-sens-")
out = os.path.join(study, "sensitivity")
os.makedirs(out)
with open(os.path.join(study, "settings.txt"), "w") as f:
    f.write("load=700 mscale=1e4 time=600\n")
for seed in (1, 2, 3):
    open(os.path.join(study, f"sample_203_s{seed}.data"), "w").close()


def run(prefix, t20=None, rut_end=None, done=True):
    """A finished unconfined run reaching 20 mm at t20 (None: not by 600 s), or a confined
    one ending at rut_end mm."""
    t = np.arange(0.0, 600.01, 1.0)
    if rut_end is not None:
        rut = rut_end * 1e-3 * t / 600.0
    else:
        rut = 0.02 * t / t20 if t20 else 0.015 * t / 600.0
        if t20:
            t, rut = t[t <= t20], rut[t <= t20]
    np.savetxt(prefix + ".rut.dat", np.column_stack([t, rut]), header="t rut_contact", comments="# ")
    with open(prefix + ".log", "w") as f:
        f.write("wheel-tracking run done\n" if done else "")
    with open(prefix + ".wall", "w") as f:
        f.write("600\n")


base_t = {1: 200.0, 2: 220.0, 3: 180.0}
base_r = {1: 5.0, 2: 5.5, 3: 6.0}
for seed in (1, 2, 3):
    run(os.path.join(study, f"unconfined_203_s{seed}_static"), t20=base_t[seed])
    run(os.path.join(study, f"confined_203_s{seed}_static"), rut_end=base_r[seed])
    # strength 0.8: 10, 20, 30 s earlier; 1.2: 20 mm not reached on seed 3 (censored)
    run(os.path.join(out, f"unconfined_203_s{seed}_strength_0.8"), t20=base_t[seed] - 10.0 * seed)
    run(os.path.join(out, f"unconfined_203_s{seed}_strength_1.2"), t20=None if seed == 3 else base_t[seed] + 50)
    run(os.path.join(out, f"confined_203_s{seed}_strength_0.8"), rut_end=base_r[seed] * 1.1)
    run(os.path.join(out, f"confined_203_s{seed}_strength_1.2"), rut_end=base_r[seed] * 0.9)

args = ["--study", study, "--params", "strength", "--seeds", "1 2 3"]
r = subprocess.run([sys.executable, TOOL, *args, "--params", "strength,load", "--plan"], capture_output=True,
                   text=True)
check(f"--plan counts the runs to do: the load's 12 ({r.stdout.strip()[:160]})",
      r.returncode == 0 and "24 runs" in r.stdout and "12 to do" in r.stdout and "CPU hours" in r.stdout)
r = subprocess.run([sys.executable, TOOL, *args, "--post-only"], capture_output=True, text=True)
print(r.stdout + r.stderr)
check("the tool runs on finished runs", r.returncode == 0)
res = json.load(open(os.path.join(out, "sensitivity.json")))
row = {(x["scene"], x["level"]): x for x in res["rows"]}
u = row[("unconfined", 0.8)]
mean_base = 200.0
check(f"paired effect: mean -20 s = {100 * -20 / mean_base:.1f} % of the base mean ({u['rel']:.3f})",
      abs(u["rel"] + 10.0) < 1e-9)
# differences -10, -20, -30: sd 10, t(0.975, 2) = 4.303
want = 4.3027 * 10.0 / np.sqrt(3) / mean_base * 100
check(f"its 95 % interval, Student t with 2 dof: ±{want:.2f} % ({u['rel_half']:.3f})", abs(u["rel_half"] - want) < 0.01)
check("a level's run that does not reach 20 mm makes the effect a lower bound, without an interval",
      row[("unconfined", 1.2)]["censored"] == ">" and row[("unconfined", 1.2)]["rel_half"] is None
      and not u["censored"])
c = row[("confined", 1.2)]
check(f"confined: rut at the end x 0.9 on every structure is -10 % ({c['rel']:.3f})", abs(c["rel"] + 10.0) < 1e-9)
check("the table and the tornado plot are written",
      os.path.getsize(os.path.join(out, "sensitivity.md")) > 0 and os.path.getsize(os.path.join(out, "tornado.png")) > 0)
check("the scaled parameter files are kept",
      "x 0.8" in open(os.path.join(out, "params", "strength_0.8.vepd")).read())
# a censored base run: the effect is an upper bound ('<'); both censored: unknown
study2 = tempfile.mkdtemp(prefix="asphalt-sens2-")
out2 = os.path.join(study2, "sensitivity")
os.makedirs(out2)
with open(os.path.join(study2, "settings.txt"), "w") as f:
    f.write("load=700 mscale=1e4 time=600\n")
open(os.path.join(study2, "sample_203_s1.data"), "w").close()
run(os.path.join(study2, "unconfined_203_s1_static"), t20=None)             # not reached by 600 s
run(os.path.join(out2, "unconfined_203_s1_softening_0.8"), t20=300.0)      # reached: earlier than the base
run(os.path.join(out2, "unconfined_203_s1_softening_1.2"), t20=None)       # neither reached
r = subprocess.run([sys.executable, TOOL, "--study", study2, "--params", "softening", "--seeds", "1",
                    "--scenes", "unconfined", "--post-only"], capture_output=True, text=True)
rows2 = {x["level"]: x for x in json.load(open(os.path.join(out2, "sensitivity.json")))["rows"]}
check(f"a censored base makes the effect an upper bound ({rows2[0.8].get('censored')}, {rows2[0.8].get('rel')})",
      r.returncode == 0 and rows2[0.8]["censored"] == "<" and rows2[0.8]["rel"] < 0 and rows2[0.8]["rel_half"] is None)
check("both censored: no effect given", rows2[1.2]["censored"] == "unknown" and "rel" not in rows2[1.2])
r = subprocess.run([sys.executable, TOOL, *args, "--params", "stiffness", "--plan"], capture_output=True, text=True)
check(f"an unknown parameter is refused ({r.stderr.strip()[:120]})",
      r.returncode == 1 and "stiffness: not a parameter" in r.stderr and "Traceback" not in r.stderr)
# the plate's friction: a deck variable, the level times the parameter file's wall mu
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "tools"))
import sensitivity  # noqa: E402
sample, v = sensitivity.command(argparse.Namespace(study=study, width="203"),
                                {"time": 600.0, "mscale": 1e4, "load": 556.0, "until": 0.0},
                                "confined", 1, "plate_friction", 0.8, "p", None)
check(f"plate_friction 0.8: -var plate_mu 0.8 x the wall laws' 0.2, the parameter file untouched ({v})",
      abs(float(v["plate_mu"]) - 0.16) < 1e-12 and "params" not in v and v["load"] == 556.0)
# --extremes: the most influential parameter (here the only one) at the ends of its
# plausible range, paired as the +-20 % levels
for seed in (1, 2, 3):
    run(os.path.join(out, f"unconfined_203_s{seed}_strength_0.5"), t20=base_t[seed] * 0.5)
    run(os.path.join(out, f"unconfined_203_s{seed}_strength_2"), t20=None)
    run(os.path.join(out, f"confined_203_s{seed}_strength_0.5"), rut_end=base_r[seed] * 1.5)
    run(os.path.join(out, f"confined_203_s{seed}_strength_2"), rut_end=base_r[seed] * 0.7)
r = subprocess.run([sys.executable, TOOL, *args, "--post-only", "--extremes", "--top", "1"], capture_output=True,
                   text=True)
ex = json.load(open(os.path.join(out, "sensitivity.json"))).get("extremes", {})
erow = {(x["scene"], x["level"]): x for x in ex.get("rows", [])}
check(f"--extremes: the top parameter at its plausible range's ends, 0.5 and 2 ({r.stdout.strip()[-300:]})",
      r.returncode == 0 and ex.get("params") == ["strength"] and ex["ranges"]["strength"] == [0.5, 2.0])
check(f"... its effects paired: -50 % on the time to 20 mm (a lower bound at 2: not reached), +50 % and -30 % on the rut ({erow})",
      abs(erow[("unconfined", 0.5)]["rel"] + 50.0) < 1e-9 and abs(erow[("confined", 0.5)]["rel"] - 50.0) < 1e-9
      and abs(erow[("confined", 2.0)]["rel"] + 30.0) < 1e-9 and erow[("unconfined", 2.0)]["censored"] == ">")
check("... in its own table", "end of its plausible range" in open(os.path.join(out, "extremes.md")).read())
import sensitivity as sens_mod  # noqa: E402
ranked, _ = sens_mod.influence([{"param": "a", "rel": 5.0}, {"param": "b", "rel": -30.0}, {"param": "c"}],
                               ["a", "b", "c"])
check(f"influence: by the largest |effect|, a parameter without one left out ({ranked})", ranked == ["b", "a"])

# the unconfined runs as the study's (settings.txt until=): on past its time to 20 mm
st = {"time": 600.0, "mscale": 1e4, "load": 556.0, "until": 1800.0}
_, v = sensitivity.command(argparse.Namespace(study=study, width="203"), st, "unconfined", 1, "load", 1.2, "p", None)
check(f"unconfined with until: -var time 1800 -var stop_after 600 -var stop_rut 0.02 ({v})",
      v["time"] == 1800.0 and v["stop_after"] == 600.0 and v["stop_rut"] == "0.02" and abs(v["load"] - 667.2) < 1e-9)
_, v = sensitivity.command(argparse.Namespace(study=study, width="203"), dict(st, until=0.0), "unconfined", 1, "load",
                           1.2, "p", None)
check(f"a study from before --until: to 600 s or 20 mm ({v})", v["time"] == 600.0 and "stop_after" not in v)
_, v = sensitivity.command(argparse.Namespace(study=study, width="203"), st, "confined", 1, "load", 1.2, "p", None)
check(f"confined: to 600 s, no stopping rule ({v})", v["time"] == 600.0 and "stop_rut" not in v)
check("settings without until= read as 0", sensitivity.settings_of(study)["until"] == 0.0)
sys.exit(check.finish())
