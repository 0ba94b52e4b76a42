"""Unit tests of tools/asphalt_io.py, the readers of the tools and the tests, on small
files written here: tables (headers with and without '#', fix ave/time's two comment
lines, comments and a title again between the rows, no rows, empty files, missing and
doubled columns, bad rows), the rig file by step, dumps (frames with and without ITEM:
TIME, dump local, empty frames, the last frame, malformed frames), thermo rows, data
files, a tool's main() ending with a message instead of a traceback, and the figure
helpers."""

import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

import asphalt_io
from asphalt_io import InputError
from checks import Checks

check = Checks("asphalt_io")
work = tempfile.mkdtemp(prefix="asphalt-io-")


def write(name, text):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def error(what, call, *words):
    """call() raises an InputError whose message has every word."""
    try:
        call()
    except InputError as e:
        msg = str(e)
        check(f"{what}: the message says so ({msg!r})", all(w in msg for w in words))
        return
    except Exception as e:    # noqa: BLE001  (any other exception is a failure here)
        check(f"{what}: an InputError, not {type(e).__name__}: {e}", False)
        return
    check(f"{what}: an InputError", False)


# ---- tables ----------------------------------------------------------------------------

p = write("rut.dat", "# step t rut_contact\n0 0 0\n\n100 0.1 1.5e-05\n# step t rut_contact\n200 0.2 0.1\n")
d = asphalt_io.read_table(p)
check(f"columns by the header's names ({d.names})", d.names == ["step", "t", "rut_contact"])
check("numpy arrays by default", isinstance(d["t"], np.ndarray) and d["t"].dtype == float)
check(f"blank and comment lines between the rows skipped (a title again after a resume): {d['step']}",
      d["step"].tolist() == [0.0, 100.0, 200.0])
check("values exact (as float())", d["rut_contact"].tolist() == [0.0, float("1.5e-05"), 0.1])
lists = asphalt_io.read_table(p, arrays=False)
check("arrays=False: lists of floats", lists["t"] == [0.0, 0.1, 0.2] and isinstance(lists["t"], list))
check("the rows as dicts", lists.rows()[1] == {"step": 100.0, "t": 0.1, "rut_contact": 1.5e-05})
check("need: present columns accepted", asphalt_io.read_table(p, need=("t", "step")).names == d.names)
error("need: a missing column", lambda: asphalt_io.read_table(p, need=("t", "wall_left", "plate")),
      "rut.dat line 1", "no column wall_left plate", "columns: step t rut_contact")
error("a missing column asked for later", lambda: d["wall_left"], "rut.dat", "'wall_left'", "step t rut_contact")
check("'in' and get() do not raise", "cpu" not in d and d.get("cpu") is None)

d = asphalt_io.read_table(write("title.dat", "t x m\n0.0 1.0 2.0\n0.5 3.0 2.0\n"))
check(f"a title without '#' (fix print title \"t x m\"): {d.names}", d.names == ["t", "x", "m"]
      and d["x"].tolist() == [1.0, 3.0])
d = asphalt_io.read_table(write("ave.dat", "# Time-averaged data for fix series\n# TimeStep v_t c_ke\n"
                                "100 0.002 1e-3\n200 0.004 2e-3\n"))
check(f"fix ave/time: the last comment line before the rows names them ({d.names})",
      d.names == ["TimeStep", "v_t", "c_ke"] and d["c_ke"].tolist() == [1e-3, 2e-3])
d = asphalt_io.read_table(write("hash.dat", "#step t\n1 2\n"))
check(f"'#name' without a space ({d.names})", d.names == ["step", "t"])
d = asphalt_io.read_table(write("head_only.dat", "# step t\n"))
check("a header and no rows: empty columns", d.names == ["step", "t"] and len(d["t"]) == 0)
check("no rows, as lists", asphalt_io.read_table(os.path.join(work, "head_only.dat"), arrays=False)["t"] == [])
error("an empty file", lambda: asphalt_io.read_table(write("empty.dat", "")), "empty.dat", "no column names")
error("only blank lines", lambda: asphalt_io.read_table(write("blank.dat", "\n  \n")), "blank.dat", "no column names")
error("a missing file", lambda: asphalt_io.read_table(os.path.join(work, "none.dat")), "none.dat", "no such file")
error("rows without a header", lambda: asphalt_io.read_table(write("nohead.dat", "1 2\n3 4\n")),
      "nohead.dat line 1", "before any column names")
error("a row with too few values", lambda: asphalt_io.read_table(write("short.dat", "# a b c\n1 2 3\n4 5\n")),
      "short.dat line 3", "2 values for the 3 columns of line 1")
error("a value that is not a number", lambda: asphalt_io.read_table(write("nan.dat", "# a b\n1 2\n3 x4\n")),
      "nan.dat line 3", "'x4' is not a number")
error("a column named twice", lambda: asphalt_io.read_table(write("twice.dat", "# a b a\n1 2 3\n")),
      "twice.dat line 1", "column a named twice")
check("an InputError is a ValueError (callers that catch ValueError keep working)", issubclass(InputError, ValueError))
d = asphalt_io.read_table(write("inf.dat", "# a b\nnan inf\n"))
check("nan and inf are numbers", np.isnan(d["a"][0]) and np.isinf(d["b"][0]))

# the rig file by step; the columns of rut.dat and rig.dat as the deck's titles name them
deck = open(os.path.join(os.path.dirname(os.path.abspath(asphalt_io.__file__)), "..", "examples", "common",
                         "wheel_tracking.in")).read()
check("RUT_COLUMNS = the deck's rut.dat title", "title \"# " + " ".join(asphalt_io.RUT_COLUMNS) + "\"" in deck)
check("RIG_COLUMNS = the deck's rig.dat title", "title '# " + " ".join(asphalt_io.RIG_COLUMNS) + "'" in deck)
head = "# " + " ".join(asphalt_io.RIG_COLUMNS) + "\n"
row = lambda step, y: " ".join(str(v) for v in [step, step * 1e-6, y] + [0.5] * (len(asphalt_io.RIG_COLUMNS) - 3))
rig = asphalt_io.read_rig(write("run.rig.dat", head + row(0, 0.03) + "\n" + row(1000, 0.029) + "\n"))
check(f"rig rows by step ({sorted(rig)})", sorted(rig) == [0, 1000] and rig[1000]["wheel_y"] == 0.029
      and rig[1000]["time"] == 1e-3)
error("a rig file without a column", lambda: asphalt_io.read_rig(write("bad.rig.dat", "# step time wheel_y\n0 0 1\n")),
      "bad.rig.dat line 1", "no column wheel_xlo")

# ---- dumps -------------------------------------------------------------------------------


def frame(step, cols, rows, item="ATOMS", time=None):
    n = "ATOMS" if item == "ATOMS" else "ENTRIES"
    return ((f"ITEM: TIME\n{time!r}\n" if time is not None else "") +
            f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF {n}\n{len(rows)}\nITEM: BOX BOUNDS ff ff pp\n0 1\n0 1\n-0.5 0.5\n"
            f"ITEM: {item} {' '.join(cols)}\n" + "".join(" ".join(map(str, r)) + "\n" for r in rows))


A = [(1, 1, 0.1, 0.2), (2, 2, 0.30000000000000004, 1e-17)]
p = write("a.dump", frame(0, ["id", "type", "x", "y"], A, time=0.0) + "\n" +
          frame(100, ["id", "type", "x", "y"], A[::-1], time=1e-4))
fr = list(asphalt_io.read_dump(p))
check(f"two frames, steps and times ({[(f.step, f.time) for f in fr]})",
      [(f.step, f.time) for f in fr] == [(0, 0.0), (100, 1e-4)])
check("columns and rows (numpy, n x columns)", fr[0].columns == ["id", "type", "x", "y"] and fr[1].rows.shape == (2, 4))
check("values exact", fr[0].rows[1].tolist() == [2.0, 2.0, 0.30000000000000004, 1e-17])
check("a column by name", fr[1].column("id").tolist() == [2.0, 1.0] and fr[1].by_name()["x"].tolist() == [0.30000000000000004, 0.1])
error("a column that is not there", lambda: fr[0].column("radius"), "step 0", "'radius'", "id type x y")
last = asphalt_io.last_frame(p, arrays=False)
check("the last frame, as lists", last.step == 100 and last.rows == [[2.0, 2.0, 0.30000000000000004, 1e-17],
                                                                   [1.0, 1.0, 0.1, 0.2]] and last.column("x") == [0.30000000000000004, 0.1])
check("unpacks as (step, time, columns, rows)", tuple(last)[:3] == (100, 1e-4, ["id", "type", "x", "y"]))
L = [(1, 2, 1, 1, 5.0, 0.5, 0.1, 0.0)]
cols = [f"c_vl[{k}]" for k in range(1, 9)]
fr = list(asphalt_io.read_dump(write("b.dump", frame(0, cols, []) + frame(10, cols, L, item="ENTRIES"))))
check("dump local; a frame of no rows", [f.step for f in fr] == [0, 10] and fr[0].rows.shape == (0, 8)
      and fr[1].column("c_vl[5]").tolist() == [5.0] and fr[1].time is None)
check("no frames: an empty list", list(asphalt_io.read_dump(write("none.dump", ""))) == [])
error("the last frame of an empty dump", lambda: asphalt_io.last_frame(os.path.join(work, "none.dump")),
      "none.dump", "no frames")
error("a missing dump", lambda: asphalt_io.read_dump(os.path.join(work, "missing.dump")), "missing.dump", "no such file")
good = frame(0, ["id", "x"], [(1, 0.5), (2, 0.25)])
lines = good.splitlines(True)
error("a frame cut short", lambda: list(asphalt_io.read_dump(write("cut.dump", good + "".join(lines[:-1])))),
      "cut.dump", "step 0", "from line 21", "cut short", "2 rows announced")
error("a value that is not a number",
      lambda: list(asphalt_io.read_dump(write("word.dump", good.replace("0.25", "0.2x5")))),
      "word.dump", "step 0", "lines 10-11", "not a number")
error("rows of the wrong width", lambda: list(asphalt_io.read_dump(write("wide.dump", good.replace("0.25", "0.25 7")))),
      "wide.dump", "5 values, not 2 rows of 2 columns")
error("a bad number of atoms", lambda: list(asphalt_io.read_dump(write("head.dump", good.replace("\n2\n", "\ntwo\n", 1)))),
      "head.dump line 4", "expected a number", "'two'")
error("not a dump", lambda: list(asphalt_io.read_dump(write("text.dump", "hello\n"))),
      "text.dump line 1", "expected 'ITEM: TIMESTEP'", "'hello'")
error("no column names", lambda: list(asphalt_io.read_dump(write("nocols.dump", good.replace("ITEM: ATOMS id x", "ITEM: ATOMS")))),
      "nocols.dump line 9", "no column names")

# ---- thermo rows ---------------------------------------------------------------------------

log = ("LAMMPS (29 Sep 2021)\nStep Temp E_pair\n       0    0   -1.5 \n     100  0.5   -1.25\n"
       "WARNING: something (src/x.cpp:1)\n     200  0.75  -1.0\nLoop time of 0.1 on 1 procs for 200 steps\n"
       "print 1 2 3\n   Step Temp E_pair\n     300  1e-3  0\nLoop time of 0.1 on 1 procs\n4 5 6\n")
rows = asphalt_io.thermo_rows(log)
check(f"thermo rows of every run, warnings skipped, nothing outside the runs ({rows})",
      rows == [[0.0, 0.0, -1.5], [100.0, 0.5, -1.25], [200.0, 0.75, -1.0], [300.0, 1e-3, 0.0]])
check("no thermo: no rows", asphalt_io.thermo_rows("ERROR: nothing ran\n") == [])

# ---- data files -----------------------------------------------------------------------------

p = write("s.data", "LAMMPS data file: 2 atoms 4 xlo xhi\n\n2 atoms\n2 atom types\n\n0 6e-02 xlo xhi\n"
                    "0 2.5e-02 ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n1 1 9.5e-03 4.18e+05 0.03 0.01 0\n"
                    "2 2 2.0e-03 1.9e+06 0.05 0.02 0 0 0 0\n\nVelocities\n\n1 0 5 0 0 0 0\n2 0 0 0 0 0 0\n")
data = asphalt_io.read_data(p)
check(f"data file: the box ({data.box})", data.box == {"x": (0.0, 0.06), "y": (0.0, 0.025), "z": (-0.5, 0.5)})
check(f"data file: the Atoms style and rows, not the Velocities ({data.style}, {len(data.atoms)})",
      data.style == "sphere" and data.atoms == [[1.0, 1.0, 9.5e-3, 4.18e5, 0.03, 0.01, 0.0],
                                                [2.0, 2.0, 2e-3, 1.9e6, 0.05, 0.02, 0.0, 0.0, 0.0, 0.0]])
error("a data file without atoms", lambda: asphalt_io.read_data(write("no.data", "title\n\n0 atoms\n")),
      "no.data", "no Atoms section")
error("a data file with a bad row", lambda: asphalt_io.read_data(write("bad.data", "t\nAtoms # sphere\n\n1 1 x 2 3 4 5\n")),
      "bad.data line 4", "not numbers")
error("a missing data file", lambda: asphalt_io.read_data(os.path.join(work, "none.data")), "none.data", "no such file")

# ---- a tool's main() and pyplot() --------------------------------------------------------

probe = write("probe.py", "import asphalt_io\n\n\ndef main():\n    asphalt_io.read_table('nowhere.dat')\n\n\n"
                          "asphalt_io.main(main)\n")
r = subprocess.run([sys.executable, probe], capture_output=True, text=True, cwd=work,
                   env=dict(os.environ, PYTHONPATH=os.path.dirname(os.path.abspath(asphalt_io.__file__))))
check(f"main(): an InputError ends the tool with its message, exit 1, no traceback ({r.stderr.strip()!r})",
      r.returncode == 1 and r.stderr.strip() == "probe.py: nowhere.dat: no such file")
plt = asphalt_io.pyplot()
check("pyplot(): the Agg backend (files, no display)", plt.get_backend().lower() == "agg")
fig, ax = plt.subplots()
ax.plot([0, 1], [0, 1])
png = asphalt_io.save_figure(fig, os.path.join(work, "line.png"), dpi=50)
check("save_figure(): the PNG written and the figure closed", png == os.path.join(work, "line.png")
      and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n" and not plt.fignum_exists(fig.number))

# path_arg: env:NAME[suffix] (the decks pass paths that may hold spaces through the environment)
os.environ["ASPHALT_TEST_PREFIX"] = "/a dir/with  spaces/out"
check("path_arg: a plain path as it is", asphalt_io.path_arg("x y/z.dat") == "x y/z.dat")
check("path_arg: env:NAME plus a suffix",
      asphalt_io.path_arg("env:ASPHALT_TEST_PREFIX.rut.dat") == "/a dir/with  spaces/out.rut.dat")
for bad in ("env:", "env:NOT_SET_ASPHALT_X"):
    try:
        asphalt_io.path_arg(bad)
        check(f"path_arg({bad!r}) refused", False)
    except Exception as e:    # argparse.ArgumentTypeError: argparse prints it as the option's error
        check(f"path_arg({bad!r}) refused: {e}", "env" in str(e))

# read_csv: a target curve (tools/calibrate.py): comment lines, a header, numbers
c = asphalt_io.read_csv(write("t.csv", "# made by hand\nt, rut\n1,0.5\n2, 0.75\n"))
check("read_csv: names from the header, comments skipped, spaces trimmed",
      c.names == ["t", "rut"] and list(c["rut"]) == [0.5, 0.75])
for text, msg in [("1,2\n3,4\n", "the first line is numbers"), ("t,rut\n1,x\n", "line 2: expected 2 numbers"),
                  ("t,t\n1,2\n", "a column named twice"), ("# only\n", "no header line")]:
    try:
        asphalt_io.read_csv(write("bad.csv", text))
        check(f"read_csv refuses: {msg}", False)
    except asphalt_io.InputError as e:
        check(f"read_csv refuses: {e}", msg in str(e))

# scaled_params: keys multiplied by block, a missing key refused
text = asphalt_io.scaled_params({"vepd:E_km": 2.0, "wall:mu": 0.5})
rows = [ln.partition("#")[0].split() for ln in text.splitlines() if ln.split() and ln.split()[0] in ("E_km", "mu")]
check("scaled_params: E_km x 2 in the vepd blocks (160 MPa -> 320 MPa), wall mu x 0.5, linear mu kept",
      ["320000000.0", "32000000.0", "640000.0"] in [r[1:] for r in rows] and ["0.1"] in [r[1:] for r in rows]
      and ["0.5"] in [r[1:] for r in rows] and "# x 2.0: Table 2, mastic-mastic, E_km" in text)
try:
    asphalt_io.scaled_params({"vepd:nothing": 2.0})
    check("scaled_params refuses a key the file does not have", False)
except asphalt_io.InputError as e:
    check(f"scaled_params refuses a key the file does not have ({e})", "no vepd:nothing to scale" in str(e))

# the wall laws' one friction coefficient (the plate's, for tools/sensitivity.py)
check(f"wall_mu of AC10: 0.2 ({asphalt_io.wall_mu()})", asphalt_io.wall_mu() == 0.2)
two = os.path.join(work, "two_mu.vepd")
with open(two, "w") as f:
    f.write(open(asphalt_io.AC10).read().replace("mu      0.2", "mu      0.3", 1))
try:
    asphalt_io.wall_mu(two)
    check("wall_mu refuses wall laws of two friction coefficients", False)
except asphalt_io.InputError as e:
    check(f"wall_mu refuses wall laws of two friction coefficients ({e})", "the mu values [0.2, 0.3]" in str(e))
shutil.rmtree(work, ignore_errors=True)
check.finish()
