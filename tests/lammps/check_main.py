"""The README's main job, tools/run-main.sh, as a user runs it, only shorter and in a scratch
folder (MAIN_OUT, MAIN_TIME; MAIN_SETUP=no: the test command has just set up and built):
  main     the 2D demo: a 60 x 25 mm sample generated, the confined deck, the summary and
           the four plots
  main_3d  the 3D demo (--3d): a 40 x 25 x 60 mm slab generated, the confined 3D deck on
           2 ranks with the rolling wheel, the summary (with EN 12697-22's WTS and PRD)
           and its plot
Each checks that the run reaches the loading time asked for, that the summary reports
that run (its time, its rut depth, its bonds: the record's last row), and that every
plot the script names exists and is a PNG."""

import os
import re
import shutil
import subprocess
import tempfile

import asphalt_io
import lmptest

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def run_main(args, c, flag, seconds):
    work = tempfile.mkdtemp(prefix="asphalt-main-")
    env = dict(os.environ, MAIN_OUT=work, MAIN_TIME=repr(seconds), MAIN_SETUP="no",
               BUILD_DIR=os.path.dirname(os.path.abspath(args.lmp.split()[0])))
    r = subprocess.run(["bash", os.path.join(ROOT, "tools", "run-main.sh")] + flag, env=env, cwd=ROOT,
                       capture_output=True, text=True, timeout=900)
    text = r.stdout + r.stderr
    c.true(f"run-main.sh {' '.join(flag)} exits 0 ({text.strip()[-600:]})", r.returncode == 0)
    c.true("it says what it ran and how long it took", re.search(r"^main: .*ran in \d+ s", text, re.M) is not None)
    pngs = [p.strip() for line in re.findall(r"^\s*plots\s+(.*)$", text, re.M) for p in line.split(",")]
    pngs += re.findall(r"^(?:wrote|plot:) (\S+\.png)$", text, re.M)
    c.true(f"it names its plots ({len(pngs)})", len(pngs) >= (1 if flag else 4))
    for p in pngs:
        ok = os.path.isfile(p) and open(p, "rb").read(8) == b"\x89PNG\r\n\x1a\n"
        c.true(f"{p} is a PNG", ok)
    return work, text


def reached(d, t_end):
    """The record ends within one row of t_end (the rows come every -var every steps; the
    run's last steps after its last row write none)."""
    t = d["t"]
    return len(t) > 2 and t_end - (t[-1] - t[-2]) - 1e-9 <= t[-1] <= t_end + 1e-9


def main2d(args, c):
    work, text = run_main(args, c, [], 0.2)
    d = asphalt_io.read_table(os.path.join(work, "demo.rut.dat"))
    last = {k: v[-1] for k, v in d.items()}
    c.true(f"the run reaches 0.2 s of loading, to its last row ({last['t']:.4g} s)", reached(d, 0.2))
    m = re.search(r"rut depth\s+(\S+) mm since first contact", text)
    c.true("the summary gives the rut depth", m is not None)
    if m:
        c.close("the summary's rut depth is the record's last (mm)", float(m.group(1)), 1e3 * last["rut_contact"],
                atol=1e-4)
    c.true("the rut depth is positive (the wheel pressed the sample)", last["rut_contact"] > 0)
    c.true("the summary counts the record's bonds",
           f"{int(last['intact'])} intact, {int(last['broken'])} broken" in text)
    c.true("the sample was generated", os.path.isfile(os.path.join(work, "sample_60x25_s1.data")))
    shutil.rmtree(work, ignore_errors=True)


def main3d(args, c):
    work, text = run_main(args, c, ["--3d"], 0.3)
    d = asphalt_io.read_table(os.path.join(work, "demo3d.rut3d.dat"))
    last = {k: v[-1] for k, v in d.items()}
    c.true(f"the run reaches 0.3 s of loading, to its last row ({last['t']:.4g} s)", reached(d, 0.3))
    c.true(f"the wheel rolled along the travel ({last['passes']:.3g} passes)", last["passes"] > 0.1)
    c.true("on 2 ranks", "on 2 rank(s)" in text)
    m = re.search(r"rut depth\s+(\S+) mm since first contact", text)
    c.true("the summary gives the rut depth", m is not None)
    if m:
        c.close("the summary's rut depth is the record's last (mm)", float(m.group(1)), 1e3 * last["rut_contact"],
                atol=1e-4)
    c.true("the summary gives EN 12697-22's WTS and PRD", re.search(r"WTS \S+ mm per 1000 cycles.*PRD \S+ %", text)
           is not None)
    c.true("the summary counts the record's bonds",
           f"{int(last['intact'])} intact, {int(last['broken'])} broken" in text)
    c.true("the dump for the viewers was written", os.path.isfile(os.path.join(work, "demo3d.atoms.dump")))
    shutil.rmtree(work, ignore_errors=True)


CASES = {"main": main2d, "main_3d": main3d}


def main():
    args = lmptest.parser(list(CASES)).parse_args()
    c = lmptest.Checker(f"demo.{args.case}")
    CASES[args.case](args, c)
    c.finish()


if __name__ == "__main__":
    main()
