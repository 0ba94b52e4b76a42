"""The one reader of what the decks write, shared by the tools and the tests.

  read_table(path, need=(), arrays=True)   a column table (`fix print ... title`, `fix
                                           ave/time`, np.savetxt): columns BY NAME
  read_csv(path, need=())                  a CSV table (comment lines '#', then a header line of
                                           names): columns BY NAME, numpy arrays (targets)
  read_rig(path)                           PREFIX.rig.dat: its rows by step, by name
  read_dump(path, arrays=True)             the frames of a LAMMPS text dump (custom or local):
                                           Frame(step, time, columns, rows)
  last_frame(path, arrays=True)            its last frame (the only one of write_dump)
  thermo_rows(text)                        the thermo rows of a LAMMPS log or screen output
  read_data(path)                          a LAMMPS data file's box and Atoms rows (samples)
  RUT_COLUMNS, RIG_COLUMNS, RIG3D_COLUMNS  the columns of PREFIX.rut.dat, PREFIX.rig.dat, PREFIX.rig3d.dat
                                           (examples/common/wheel_tracking.in)
  InputError                               a file that is missing or not what it should
                                           be; the message names the file and the place
  main(function)                           runs a tool's main(): an InputError ends it with
                                           'tool.py: message' and exit status 1
  output_path(path, option)                an output file's path, checked before the work:
                                           its folder exists and is writable (InputError)
  path_arg(value)                          a path option's value, or env:NAME[suffix]: the
                                           path in the environment (how the decks pass paths
                                           that may hold spaces: `shell putenv`)
  pyplot()                                 matplotlib's pyplot, drawing to files only
  save_figure(fig, path, dpi=110)          lay out, write and close a figure
  scaled_params(factors, path=AC10)        a parameter file (potentials/) with values multiplied
                                           (the stability suite, tools/calibrate.py)
  standard_results(cycles, rut, height)    EN 12697-22's WTS and PRD of a rut-depth record
                                           (tools/plot_rutting_3d.py, tools/study_tables.py,
                                           tools/standard_results.py)
  data_box(path)                           the box of a LAMMPS data file (a sample's mould)
  first_crossing(t, y, level)              the first time y reaches level (interpolated)
  middle_readings(table)                   a 3D run's middle-station readings, one per pass
                                           over it: (cycles, rut depth)
  frame_time(step, dump_time, rut_path)    a dump frame's time in seconds for a title: the
                                           loading time from PREFIX.rut.dat, else the dump's
                                           own (simulated) time
  PARAM_GROUPS, group_factors(point)       the named groups of keys one factor scales
  wall_mu(path=AC10)                       the wall laws' one friction coefficient (the plate's default)
  run_done(prefix), deck_command(...)      a run finished (its log); a deck's command line
  run_deck(lmp, scene, sample, prefix, v)  one run that goes on from its latest restart file
                                           after an interruption; PREFIX.wall: its cost
  extension(prefix, v)                     why a finished run would be extended to v's time
                                           (None: it is not)

A table's column names are those of its header: the last comment line ('# name name
...') before the first row, or, in a file without comment lines there, a first line of
names (`fix print ... title "t x m"`).  Comment lines and blank lines elsewhere are
skipped (a run resumed in append mode writes its title again).  Every row has one
number per name.  Scripts in this folder import this module directly (Python puts a
script's folder on its path); the tests find it through PYTHONPATH (set by CTest).
Standard library only, numpy when arrays are asked for."""

import argparse
import math
import os
import sys
from collections import namedtuple

# examples/common/wheel_tracking.in: its `fix print` titles
RUT_COLUMNS = ("step t passes cycles rut_full rut_contact wheel_force wheel_contacts wall_left wall_right "
               "lateral_left lateral_right plate intact broken damaged_ve damaged_ep mm_intact mm_broken "
               "am_intact am_broken nonconverged cpu disks aa_touching touching mean_dve mean_dep bulge_left bulge_right bulge_mean_left "
               "bulge_mean_right").split()
RIG_COLUMNS = ("step time wheel_y wheel_xlo wheel_xhi wheel_height plate_y plate_xlo plate_xhi wall_left_x "
               "wall_right_x confined wheel_force wall_left wall_right plate rut_full rut_contact").split()
# PREFIX.rig3d.dat of the 3D decks (examples/common/wheel_tracking_3d.in)
RIG3D_COLUMNS = ("step time wheel_xlo wheel_xhi wheel_y wheel_z wheel_radius wheel_omega plate_y confined "
                 "wall_left_x wall_right_x wheel_force").split()


class InputError(ValueError):
    """A file that is missing or not what it should be (the message says where)."""


def _numbers(words):
    try:
        return [float(w) for w in words]
    except ValueError:
        return None


def _open_lines(path):
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    with open(path) as f:
        return f.read().splitlines()


class Table(dict):
    """Columns by name (dict name -> numpy array or list), in the file's order; .names,
    .path; a missing name is an InputError that lists the columns."""

    def __init__(self, path, names, columns):
        super().__init__(zip(names, columns))
        self.path, self.names = path, list(names)

    def __missing__(self, name):
        raise InputError(f"{self.path}: no column {name!r} (columns: {' '.join(self.names)})")

    def rows(self):
        """The rows as dicts name -> value."""
        return [dict(zip(self.names, vals)) for vals in zip(*(self[n] for n in self.names))]


def read_run_table(path, need, tool):
    """A deck's table (PREFIX.rut.dat, PREFIX.rut3d.dat) for a plotting tool: exits with
    '<tool>: ... not found (run the deck first)' or '... has no rows yet'."""
    if not os.path.exists(path):
        sys.exit(f"{tool}: {path} not found (run the deck first)")
    d = read_table(path, need=need)
    if not len(d["t"]):
        sys.exit(f"{tool}: {path} has no rows yet")
    return d


def read_table(path, need=(), arrays=True):
    """The columns of a whitespace table by the names of its header line.  need: names
    that must be there; arrays: numpy float arrays (else lists of floats)."""
    lines = _open_lines(path)
    names, head_no, rows = None, 0, []
    for k, line in enumerate(lines, start=1):
        words = line.split()
        if not words:
            continue
        if words[0].startswith("#"):
            if not rows:
                names, head_no = " ".join(words).lstrip("#").split(), k
            continue
        vals = _numbers(words)
        if vals is None:
            if names is None and not rows:    # a title without '#'
                names, head_no = words, k
                continue
            bad = next(w for w in words if _numbers([w]) is None)
            raise InputError(f"{path} line {k}: {bad!r} is not a number")
        if names is None:
            raise InputError(f"{path} line {k}: a row before any column names (expected a header "
                             "line '# name name ...')")
        if len(vals) != len(names):
            raise InputError(f"{path} line {k}: {len(vals)} values for the {len(names)} columns of "
                             f"line {head_no} ({' '.join(names)})")
        rows.append(vals)
    if names is None:
        raise InputError(f"{path}: no column names (an empty file, or no header line '# name name ...')")
    if len(set(names)) != len(names):
        twice = sorted({n for n in names if names.count(n) > 1})
        raise InputError(f"{path} line {head_no}: column {' '.join(twice)} named twice")
    missing = [n for n in need if n not in names]
    if missing:
        raise InputError(f"{path} line {head_no}: no column {' '.join(missing)} (columns: {' '.join(names)})")
    columns = [list(c) for c in zip(*rows)] if rows else [[] for _ in names]
    if arrays:
        import numpy as np
        columns = [np.array(c, dtype=float) for c in columns]
    return Table(path, names, columns)


def read_csv(path, need=()):
    """The columns of a CSV file by the names of its header, the first line that is not a
    comment ('#...') or blank; every later row numbers (a spreadsheet's export)."""
    import csv
    import numpy as np
    lines = [(k, line) for k, line in enumerate(_open_lines(path), start=1)
             if line.strip() and not line.lstrip().startswith("#")]
    if not lines:
        raise InputError(f"{path}: no header line of column names (e.g. 't,rut')")
    rows = list(csv.reader([line for _, line in lines]))
    names = [w.strip() for w in rows[0]]
    if _numbers(names) is not None:
        raise InputError(f"{path} line {lines[0][0]}: the first line is numbers; it must name the columns "
                         f"(e.g. 't,rut')")
    if len(set(names)) != len(names):
        raise InputError(f"{path} line {lines[0][0]}: a column named twice")
    data = []
    for (k, _), row in zip(lines[1:], rows[1:]):
        vals = _numbers([w.strip() for w in row])
        if vals is None or len(vals) != len(names):
            raise InputError(f"{path} line {k}: expected {len(names)} numbers ({','.join(names)})")
        data.append(vals)
    missing = [n for n in need if n not in names]
    if missing:
        raise InputError(f"{path}: no column {' '.join(missing)} (columns: {' '.join(names)})")
    cols = [np.array(c, dtype=float) for c in zip(*data)] if data else [np.array([]) for _ in names]
    return Table(path, names, cols)


def read_rig(path, three=False):
    """The rows of PREFIX.rig.dat (3D: PREFIX.rig3d.dat; dicts name -> value) by step."""
    need = RIG3D_COLUMNS if three else RIG_COLUMNS
    return {int(r["step"]): r for r in read_table(path, need=need, arrays=False).rows()}


class Frame(namedtuple("Frame", "step time columns rows")):
    """One frame of a dump: step, time (ITEM: TIME) or None, column names, rows (a numpy
    array of n rows x columns, or a list of lists)."""

    def column(self, name):
        if name not in self.columns:
            raise InputError(f"step {self.step}: no column {name!r} (columns: {' '.join(self.columns)})")
        j = self.columns.index(name)
        if isinstance(self.rows, list):
            return [r[j] for r in self.rows]
        return self.rows[:, j]

    def by_name(self):
        """dict column name -> its values."""
        return {c: self.column(c) for c in self.columns}


def read_dump(path, arrays=True):
    """The frames of a LAMMPS text dump (custom or local), one at a time, in the file's
    order: `for frame in read_dump(path)`, or list(read_dump(path)).  arrays: rows as a
    numpy array (else a list of lists of floats)."""
    return DumpReader(path, arrays)


def last_frame(path, arrays=True):
    """The last frame of a dump (the only one of a write_dump file)."""
    frame = None
    for frame in read_dump(path, arrays):
        pass
    if frame is None:
        raise InputError(f"{path}: no frames")
    return frame


class DumpReader:
    """read_dump's iterator (the file is read as the frames are asked for)."""

    def __init__(self, path, arrays=True):
        if not os.path.isfile(path):
            raise InputError(f"{path}: no such file")
        self.path, self.arrays, self.line_no, self.pending = path, arrays, 0, None
        self.f = open(path)

    def _line(self):
        if self.pending is not None:
            line, self.pending = self.pending, None
            return line
        line = self.f.readline()
        if line:
            self.line_no += 1
        return line

    def _fail(self, what):
        raise InputError(f"{self.path} line {self.line_no}: {what}")

    def _item(self, name):
        line = self._line()
        if not line.startswith("ITEM: " + name):
            self._fail(f"expected 'ITEM: {name}', found {line.strip()[:60]!r}"
                       + (" (end of file)" if not line else ""))
        return line

    def _number(self, conv):
        line = self._line()
        try:
            return conv(line.split()[0])
        except (ValueError, IndexError):
            self._fail(f"expected a number, found {line.strip()[:60]!r}")

    def __iter__(self):
        return self

    def __next__(self):
        line = self._line()
        while line and not line.strip():
            line = self._line()
        if not line:
            self.f.close()
            raise StopIteration
        time = None
        if line.startswith("ITEM: TIME") and not line.startswith("ITEM: TIMESTEP"):
            time = self._number(float)
            line = self._line()
        self.pending = line
        self._item("TIMESTEP")
        step = self._number(int)
        self._item("NUMBER OF")
        n = self._number(int)
        self._item("BOX BOUNDS")
        for _ in range(3):
            self._line()
        cols = self._item("").split()[2:]
        if not cols:
            self._fail("no column names")
        first = self.line_no + 1
        text = [self._line() for _ in range(n)]
        where = f"{self.path}: the frame of step {step} (lines {first}-{first + n - 1})"
        if n and not text[-1]:
            raise InputError(f"{self.path}: the frame of step {step} (from line {first}) is cut short: "
                             f"{n} rows announced, the file ends first")
        words = " ".join(text).split()
        try:
            if self.arrays:
                import numpy as np
                values = np.array(words, dtype=float)
            else:
                values = [float(w) for w in words]
        except ValueError:
            raise InputError(f"{where} has a value that is not a number") from None
        if len(values) != n * len(cols):
            raise InputError(f"{where} has {len(values)} values, not {n} rows of {len(cols)} columns")
        if self.arrays:
            rows = values.reshape(n, len(cols))
        else:
            rows = [values[i:i + len(cols)] for i in range(0, len(values), len(cols))]
        return Frame(step, time, cols, rows)


def thermo_rows(text):
    """The rows (lists of floats) of every thermo block of a LAMMPS log or screen output:
    the lines of numbers between a 'Step ...' header and its 'Loop time' line."""
    rows, on = [], False
    for line in text.splitlines():
        if line.lstrip().startswith("Step "):
            on = True
        elif line.startswith("Loop time"):
            on = False
        elif on:
            vals = _numbers(line.split())
            if vals:
                rows.append(vals)
    return rows


Data = namedtuple("Data", "box style atoms")
Data.__doc__ = """A data file: box {'x': (lo, hi), ...}, the Atoms section's style comment
('sphere' of 'Atoms # sphere', or None) and its rows (lists of floats)."""


def read_data(path):
    """The box and the Atoms rows of a LAMMPS data file (tools/make_sample.py's samples)."""
    lines = _open_lines(path)
    box, style, atoms, section = {}, None, None, None
    for k, line in enumerate(lines[1:], start=2):    # line 1: the file's title
        body, _, comment = line.partition("#")
        words = body.split()
        if not words:
            continue
        if len(words) == 4 and words[2].endswith("lo") and words[3].endswith("hi") and section is None:
            lo_hi = _numbers(words[:2])
            if lo_hi is None:
                raise InputError(f"{path} line {k}: the box bounds are not numbers")
            box[words[2][0]] = tuple(lo_hi)
        elif words[0][0].isalpha():    # a section title: Atoms, Velocities, Masses, ...
            section = words[0]
            if section == "Atoms":
                style, atoms = (comment.split() or [None])[0], []
        elif section == "Atoms":
            vals = _numbers(words)
            if vals is None:
                raise InputError(f"{path} line {k}: an Atoms row that is not numbers")
            atoms.append(vals)
    if atoms is None:
        raise InputError(f"{path}: no Atoms section (not a LAMMPS data file?)")
    return Data(box, style, atoms)


def main(function):
    """Run a tool's main(); an InputError ends the program with 'tool.py: message' (no
    traceback) and exit status 1."""
    try:
        return function()
    except InputError as e:
        sys.exit(f"{os.path.basename(sys.argv[0])}: {e}")


def output_path(path, option="--out"):
    """path, once its folder is known to exist and to be writable: a tool checks every
    output path before its work (a sample packed for minutes, then lost to a missing
    folder, is the case this is for).  InputError names the option and the folder."""
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise InputError(f"{option} {path}: the output folder {folder} does not exist (create it first: "
                         f"mkdir -p '{folder}')")
    if not os.access(folder, os.W_OK):
        raise InputError(f"{option} {path}: the output folder {folder} is not writable")
    if os.path.isdir(path):
        raise InputError(f"{option} {path} is a folder, not a file name")
    return path


def path_arg(value):
    """A path option's value: the path as given, or env:NAME followed by an optional
    suffix (env:ASPHALT_PREFIX.rut.dat): the value of the environment variable NAME plus
    the suffix.  LAMMPS's `shell` joins its words and hands the line to a shell, which
    splits a path with spaces again; the decks set such paths with `shell putenv` (one
    quoted word) and pass their names.  For argparse: type=asphalt_io.path_arg."""
    if not value.startswith("env:"):
        return value
    name = value[4:]
    k = 0
    while k < len(name) and (name[k] == "_" or name[k].isalnum()):
        k += 1
    if k == 0 or name[0].isdigit():
        raise argparse.ArgumentTypeError(f"{value!r}: env: needs an environment variable name")
    if name[:k] not in os.environ:
        raise argparse.ArgumentTypeError(f"{value!r}: the environment variable {name[:k]} is not set")
    return os.environ[name[:k]] + name[k:]


ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
AC10 = os.path.join(ROOT, "potentials", "AC10.vepd")


# Groups of parameter-file keys that one factor scales (tools/calibrate.py,
# tools/sensitivity.py; the seed's Tables 1-2), and the blocks a BLOCK:KEY may name
PARAM_GROUPS = {
    "maxwell": ("vepd:E_km",),                        # the Maxwell moduli
    "viscosity": ("vepd:E_cm",),                      # the Maxwell dashpots
    "strength": ("vepd:C0", "vepd:sigma0t"),          # cohesion and tensile strength
    "softening": ("vepd:uc_n", "vepd:uc_s"),          # the softening parameters u_c
    "threshold": ("vepd:sigma_max_n", "vepd:sigma_max_s"),    # the VE-damage thresholds
    "E0": ("vepd:E0",),                               # E_f^0
    "T": ("vepd:T",),                                 # VE damage
    "B": ("vepd:B",),
    "friction": ("wall:mu",),                         # the plate's, walls' and wheel's friction
}
PARAM_BLOCKS = ("linear", "vepd", "wall")


def run_done(prefix):
    """Whether the wheel-tracking run PREFIX finished: its log PREFIX.log has the decks'
    last line ('wheel-tracking run done: ...'; not a run that is going on, stopped or
    failed) after the last part that read a restart file (a run extended to a later time
    has the first part's line before it)."""
    try:
        with open(prefix + ".log", errors="replace") as f:
            log = f.read()
    except OSError:
        return False
    return log.rfind("wheel-tracking run done") > log.rfind("Reading restart file")


def extension(prefix, variables):
    """Why a finished run PREFIX would go on with these deck variables (-var time later
    than where it ended, and not stopped by the stop_rut it asks for at or after its
    stop_after), or None: the end of its PREFIX.rut.dat (or .rut3d.dat) against them."""
    if "time" not in variables:
        return None
    table = prefix + ".rut.dat" if os.path.exists(prefix + ".rut.dat") else prefix + ".rut3d.dat"
    try:
        d = read_table(table, need=("t", "rut_contact"), arrays=False)
    except (InputError, OSError):
        return None
    t_end, rut_end = d["t"][-1], d["rut_contact"][-1]
    want = float(variables["time"])
    stop_rut, stop_after = float(variables.get("stop_rut", 0)), float(variables.get("stop_after", 0))
    if stop_rut > 0 and rut_end >= stop_rut and t_end >= stop_after:
        return None
    # (a finished run's last row is within one output interval of its -var time)
    step = d["t"][-1] - d["t"][-2] if len(d["t"]) > 1 else 0.0
    if want <= t_end + step + 1e-9 * max(1.0, want):
        return None
    return f"it ended at {t_end:.6g} s of loading (rut depth {1e3 * rut_end:.4g} mm), -var time asks for {want:g} s"


def deck_command(lmp, scene, sample, prefix, variables, log=True):
    """The command line of one run of examples/SCENE/in.SCENE (run it in that folder): the
    sample, the prefix and its log, and -var NAME VALUE for each of variables (a dict).
    log=False: -log none (a resumed run: the deck appends to PREFIX.log itself, and -log
    would empty it first)."""
    cmd = [*lmp.split(), "-in", f"in.{scene}", "-var", "sample", os.path.abspath(sample)]
    for name, value in variables.items():
        cmd += ["-var", name, value if isinstance(value, str) else repr(value)]
    return cmd + ["-var", "prefix", prefix, "-log", prefix + ".log" if log else "none", "-screen", "none", "-nocite"]


def restart_files(prefix):
    """PREFIX.restart.STEP files, by step (the decks' -var restart)."""
    import glob
    files = []
    for f in glob.glob(glob.escape(prefix) + ".restart.*"):
        step = f.rsplit(".", 1)[1]
        if step.isdigit():
            files.append((int(step), f))
    return [f for _, f in sorted(files)]


def run_deck(lmp, scene, sample, prefix, variables, restart=200000, keep_restarts=False, root=None):
    """Run examples/SCENE/in.SCENE to its end, going on from where an interrupted run of
    PREFIX stopped: restart files every `restart` steps (-var restart), and a run that has
    some but no finished log is resumed from the latest (-var resume yes; the deck drops
    what was written after it).  A finished run is not run again.  PREFIX.wall gets the
    run's cost in wall seconds without the work done twice: the finished parts, and of an
    interrupted one its time up to its last restart file (PREFIX.segments.json keeps the
    parts); PREFIX.cpu the same in lmp's CPU seconds (a part's own, which a paused run
    (SIGSTOP) does not inflate; an interrupted part counts its wall time up to its last
    restart file, the best known).  At the end only the last restart file is kept (keep_restarts: all).
    A finished run whose -var time is later than where it ended, and which did not stop at
    its stop_rut at or after its stop_after, is extended from that last restart file
    (extension; the same load, density scaling and parameter file: _same_settings).
    Returns the exit status (0 for a finished run)."""
    import json
    import subprocess
    import time
    prefix = os.path.abspath(prefix)    # (lmp runs in examples/SCENE)
    if not os.path.isdir(os.path.dirname(prefix)):
        raise InputError(f"{prefix}: the output folder {os.path.dirname(prefix)} does not exist (create it first)")
    restarts = restart_files(prefix)
    if run_done(prefix):
        why = extension(prefix, variables)
        if why is None:
            return 0
        if not restarts:
            raise InputError(f"{prefix}: the run is finished and {why}, but it has no restart file to go on "
                             f"from: run it again under another prefix")
        _same_settings(prefix, variables, scene, root)
        print(f"run_deck: {os.path.basename(prefix)}: {why}: going on from {os.path.basename(restarts[-1])}",
              flush=True)
    seg_path = prefix + ".segments.json"
    segments = []
    if os.path.exists(seg_path) and restarts:
        with open(seg_path) as f:
            segments = json.load(f)
    for s in segments:          # an interrupted part counts up to its last restart file
        if s.get("end") is None:
            s["end"] = max(s["start"], os.path.getmtime(restarts[-1]))
            s["interrupted"] = True
    resume = bool(restarts) and os.path.exists(prefix + ".log")
    v = dict(variables)
    v["restart"] = str(int(restart))
    if resume:
        v["resume"] = "yes"
    cmd = deck_command(lmp, scene, sample, prefix, v, log=not resume)
    segments.append({"start": time.time(), "end": None, "resumed": resume})
    with open(seg_path, "w") as f:
        json.dump(segments, f)
    cwd = os.path.join(root or os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "examples", scene)
    with open(prefix + ".out", "a" if resume else "w") as out:
        job = subprocess.Popen(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(job.pid, 0)
        job.returncode = rc = os.waitstatus_to_exitcode(status)
    segments[-1]["end"] = time.time()
    segments[-1]["cpu"] = usage.ru_utime + usage.ru_stime
    with open(seg_path, "w") as f:
        json.dump(segments, f)
    with open(prefix + ".wall", "w") as f:
        f.write(f"{round(sum(s['end'] - s['start'] for s in segments))}\n")
    with open(prefix + ".cpu", "w") as f:
        f.write(f"{round(sum(s.get('cpu', s['end'] - s['start']) for s in segments))}\n")
    if rc == 0 and run_done(prefix) and not keep_restarts:
        for old in restart_files(prefix)[:-1]:
            os.remove(old)
    return rc


def deck_defaults(scene, root=None):
    """{name: value} of the `variable NAME index VALUE` lines of a scene's shared deck
    (examples/common/wheel_tracking.in, or wheel_tracking_3d.in for the 3D scenes)."""
    import re
    root = root or os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    name = "wheel_tracking_3d.in" if scene.endswith("_3d") else "wheel_tracking.in"
    out = {}
    with open(os.path.join(root, "examples", "common", name)) as f:
        for line in f:
            m = re.match(r"^variable\s+(\w+)\s+index\s+(\S+)", line)
            if m:
                out[m.group(1)] = m.group(2)
    return out


def _same_settings(prefix, variables, scene, root=None):
    """Refuse to extend a run with other physics: the request's load, density scaling,
    loading, damping, gravity, plate friction (the deck's default where the request
    names none) and parameter file against the run's manifest (PREFIX.manifest.json)."""
    import json
    try:
        with open(prefix + ".manifest.json") as f:
            m = json.load(f)
    except (OSError, ValueError):
        raise InputError(f"{prefix}: no readable manifest ({prefix}.manifest.json) to check the settings of an "
                         f"extension against")
    num = m.get("numerics", {})
    default = deck_defaults(scene, root)
    for key in ("load", "mscale", "loading", "alpha", "gravity", "plate_mu", "pressure"):
        want = variables.get(key, default.get(key))
        if want is None or key not in num:
            continue
        try:
            same = math.isclose(float(want), float(num[key]), rel_tol=1e-12)
        except (TypeError, ValueError):
            same = str(want) == str(num[key])
        if not same:
            given = "the request has" if key in variables else "the deck's default (not given) is"
            raise InputError(f"{prefix}: the run was made with {key} = {num[key]}, {given} {want}: an extension goes "
                             f"on with the same settings (give -var {key} {num[key]}, or use another prefix)")
    if "params" in variables:
        from write_manifest import sha256
        path = variables["params"]
        if not os.path.isabs(path):    # (the deck reads it from examples/SCENE)
            path = os.path.join(root or os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "examples",
                                scene, path)
        try:
            digest = sha256(path)
        except OSError as e:
            raise InputError(f"-var params {variables['params']}: cannot read it ({e.strerror})")
        if digest != m.get("parameter_file", {}).get("sha256"):
            raise InputError(f"{prefix}: the run was made with another parameter file than {variables['params']}: "
                             f"an extension goes on with the same settings (use another prefix)")


def group_factors(point):
    """{BLOCK:KEY: factor} of a point {group or BLOCK:KEY: factor} ('load' is not a key)."""
    factors = {}
    for name, v in point.items():
        if name == "load":
            continue
        if name not in PARAM_GROUPS and (":" not in name or name.split(":", 1)[0] not in PARAM_BLOCKS):
            raise InputError(f"{name}: not a parameter (load, {', '.join(PARAM_GROUPS)}, or BLOCK:KEY with BLOCK "
                             f"one of {', '.join(PARAM_BLOCKS)})")
        for key in PARAM_GROUPS.get(name, (name,)):
            factors[key] = factors.get(key, 1.0) * v
    return factors


def _param_lines(path):
    """(line, block, words) of each line of a parameter file: the block that the line is in
    (material, linear, vepd, wall; '' outside), the words before any comment."""
    try:
        lines = open(path).readlines()
    except OSError as e:
        raise InputError(f"{path}: cannot read the parameter file ({e.strerror})")
    block, rows = "", []
    for line in lines:
        tok = line.partition("#")[0].split()
        if tok and tok[0] in ("material", "linear", "vepd", "wall"):
            block = tok[0]
        rows.append((line, block, tok))
    return rows


def wall_mu(path=AC10):
    """The one friction coefficient of a parameter file's wall laws (the plate's by default,
    the decks' -var plate_mu); InputError if its wall blocks differ or there is none."""
    mus = set()
    for _, block, tok in _param_lines(path):
        if block == "wall" and tok and tok[0] == "mu":
            mus.update(_numbers(tok[1:]))
    if len(mus) != 1:
        raise InputError(f"{path}: its wall laws have {'no mu' if not mus else 'the mu values ' + str(sorted(mus))}, "
                         f"not one (a factor on the plate's friction needs one)")
    return mus.pop()


def scaled_params(factors, path=AC10):
    """The text of a parameter file (potentials/README.md) with keys multiplied: factors =
    {key: factor} (every value of the key in every block) or {"block:key": factor} (only
    in blocks of that kind: vepd:E_km, wall:mu).  A key that the file does not have is an
    InputError (a misspelt group would otherwise fit nothing)."""
    out, used = [], set()
    for line, block, tok in _param_lines(path):
        key = None
        if tok:
            key = tok[0] if tok[0] in factors else f"{block}:{tok[0]}"
        if key in factors:
            used.add(key)
            values = _numbers(tok[1:])
            if not values:
                raise InputError(f"{path}: '{tok[0]}' has no numbers to scale")
            line = ("  " + tok[0] + " " + " ".join(repr(v * factors[key]) for v in values) +
                    f"  # x {factors[key]!r}: {line.partition('#')[2].strip()}\n")
        out.append(line)
    missing = sorted(set(factors) - used)
    if missing:
        raise InputError(f"{path}: no {', '.join(missing)} to scale (keys are KEY or BLOCK:KEY, "
                         f"BLOCK one of linear, vepd, wall)")
    return "".join(out)


# a 3D run's WTS needs this many middle-station readings in the second half of its
# cycles: the slope of two or three readings, one per pass, is the passes' scatter
# (the 3D demo's 3 passes gave -53 mm per 1000 cycles)
WTS_MIN_READINGS_3D = 5


def standard_results(cycles, rut, height, min_rows=2):
    """The wheel-tracking device's standard results (EN 12697-22) of a rut-depth record
    (rut in m against cycles; here the equivalent cycles, passes / 2): (WTS, PRD).
      WTS  wheel-tracking slope, mm per 1000 cycles: the least-squares slope of the rut
           depth over the second half of the record's cycles;
      PRD  proportional rut depth, %: the last rut depth over the sample's height (m).
    NaN where the record is too short (fewer than min_rows rows in its second half) or
    the height is not positive.  The standard reads WTS over 5000 to 10000 cycles; the 2D
    study's 600 s of equivalent static loading are about 3600 equivalent cycles (600 s /
    0.0837 s a pass / 2), the 3D demo's records far fewer, so both are the standard's
    formulas on a shorter test."""
    import numpy as np
    cycles, rut = np.asarray(cycles, float), np.asarray(rut, float)
    wts = float("nan")
    if len(cycles):
        keep = cycles >= 0.5 * cycles[-1]
        if np.count_nonzero(keep) >= max(2, min_rows) and np.ptp(cycles[keep]) > 0:
            wts = 1e3 * 1e3 * float(np.polyfit(cycles[keep], rut[keep], 1)[0])
    prd = 100.0 * float(rut[-1]) / height if height > 0 and len(rut) else float("nan")
    return wts, prd


def first_crossing(t, y, level):
    """The first time a record y(t) reaches level, interpolated between the two rows around
    it (the time to 20 mm of tools/study_tables.py and tools/sensitivity.py); None if it
    does not."""
    import numpy as np
    t, y = np.asarray(t, float), np.asarray(y, float)
    hit = np.flatnonzero(y >= level)
    if not len(hit):
        return None
    k = int(hit[0])
    if k == 0 or y[k] == y[k - 1]:
        return float(t[k])
    return float(t[k - 1] + (level - y[k - 1]) * (t[k] - t[k - 1]) / (y[k] - y[k - 1]))


def middle_readings(d):
    """The device's readings of a 3D run's table (PREFIX.rut3d.dat read by read_table):
    the rut depth at the middle station (rut_mid) and the equivalent cycles (passes / 2)
    at each pass over it, i.e. the first row of each new mid_passes count (between passes
    the table repeats the last reading).  (cycles, rut) as numpy arrays, empty before the
    first pass."""
    import numpy as np
    m = np.asarray(d["mid_passes"], float)
    new = np.flatnonzero((m > 0) & (m != np.concatenate(([0.0], m[:-1]))))
    return 0.5 * np.asarray(d["passes"], float)[new], np.asarray(d["rut_mid"], float)[new]


def data_box(path):
    """((xlo, xhi), (ylo, yhi), (zlo, zhi)) of a LAMMPS data file's header; for a sample of
    tools/make_sample.py, its mould (y: the height).  InputError if a bound is missing."""
    box = {}
    try:
        with open(path) as f:
            for line in f:
                w = line.partition("#")[0].split()
                if len(w) == 4 and w[2:] in (["xlo", "xhi"], ["ylo", "yhi"], ["zlo", "zhi"]):
                    box[w[2][0]] = (float(w[0]), float(w[1]))
                elif w and w[0] in ("Atoms", "Masses", "Velocities"):
                    break
    except OSError as e:
        raise InputError(f"{path}: cannot read the data file ({e.strerror})")
    except ValueError:
        raise InputError(f"{path}: a box line of the data file is not two numbers and its names")
    for k in "xyz":
        if k not in box:
            raise InputError(f"{path}: the data file's header has no '{k}lo {k}hi' line")
    return box["x"], box["y"], box["z"]


def frame_time(step, dump_time=None, rut_path=None):
    """A dump frame's time for a title: (seconds, "s of loading") from the run's
    PREFIX.rut.dat (its t column, the loading time since the first contact, interpolated
    at the frame's step) when the table is there with rows; else (dump_time, "s simulated")
    from the dump's ITEM: TIME; else None."""
    if rut_path and os.path.isfile(rut_path):
        try:
            d = read_table(rut_path, need=("step", "t"))
        except InputError:
            d = None
        if d is not None and len(d["t"]):
            import numpy as np
            return float(np.interp(step, d["step"], d["t"])), "s of loading"
    if dump_time is not None:
        return float(dump_time), "s simulated"
    return None


def pyplot():
    """matplotlib.pyplot with the Agg backend: PNG files, no display needed."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save_figure(fig, path, dpi=110):
    """Lay the figure out tightly, write it to path (PNG by its name) and close it; path."""
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    pyplot().close(fig)
    return path
