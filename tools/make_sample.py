#!/usr/bin/python3
"""2D asphalt-concrete sample generator (seed section 3.2, "Numerical sample creation").

Builds a dense, random, isotropic packing of disks in a W x H mould from a gradation
table: aggregate disks (d >= threshold, type 1) whose sizes follow the gradation by
sieve band with a Rosin-Rammler curve inside each band, and mastic disks (d_min <= d <
threshold, type 2) that fill the rest of the solid area until the target porosity.
The packing step (radius growth with relaxation) runs in LAMMPS
(examples/sample/in.sample).  Writes a LAMMPS data file (atom_style sphere) and a
report (text and JSON).  Algorithm and choices: docs/sample-generation.md.

  tools/make_sample.py --width 0.2033 --height 0.05 --seed 1 --out sample_203_s1.data

Lengths on the command line are in metres (units si); the gradation file is in mm and
percent passing by mass.
"""

import argparse
import json
import math
import os
import random
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

import asphalt_io

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DECK = os.path.join(ROOT, "examples", "sample", "in.sample")
VERSION = 1
# variables of examples/sample/in.sample that the command line may override
PACK_KEYS = ("ngrow", "nanneal", "nfinal", "vth", "kn", "stiff", "ghot", "gcold", "gv", "dt")

# lowest porosity accepted before trying: the hexagonal packing of equal disks has
# porosity 1 - pi/sqrt(12) = 0.0931; a polydisperse packing in a walled mould cannot
# be much denser without large overlaps (docs/sample-generation.md)
POROSITY_MIN = 0.08
# highest: above it the disks of a packing without gravity would not touch
POROSITY_MAX = 0.20


class SampleError(Exception):
    pass


# ---------------------------------------------------------------------------- input
def read_gradation(path):
    """Rows (sieve_mm, passing_pct) from a CSV/whitespace file; '#' comments; an optional
    header line.  Returns the rows sorted by decreasing sieve size, after checks."""
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        raise SampleError(f"cannot read the gradation file {path}: {e.strerror}")
    rows = []
    for lineno, line in enumerate(text.splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        parts = [p for p in line.replace(",", " ").replace(";", " ").split() if p]
        try:
            vals = [float(p) for p in parts]
        except ValueError:
            if not rows and all(not _isnum(p) for p in parts):
                continue            # header line
            raise SampleError(f"{path}:{lineno}: expected 'sieve_mm, passing_pct', got '{line}'")
        if len(vals) != 2:
            raise SampleError(f"{path}:{lineno}: expected 2 numbers (sieve mm, % passing), got {len(vals)}")
        s, p = vals
        if not (math.isfinite(s) and math.isfinite(p)) or s <= 0:
            raise SampleError(f"{path}:{lineno}: sieve size {parts[0]} mm must be a positive number")
        if not 0 <= p <= 100:
            raise SampleError(f"{path}:{lineno}: passing {parts[1]} % must be in [0, 100]")
        rows.append((s, p, lineno))
    if len(rows) < 2:
        raise SampleError(f"{path}: a gradation needs at least 2 sieves, got {len(rows)}")
    rows.sort(key=lambda r: -r[0])
    for (s1, p1, l1), (s2, p2, l2) in zip(rows, rows[1:]):
        if s1 == s2:
            raise SampleError(f"{path}: sieve {s1:g} mm is listed twice (lines {l1}, {l2})")
        if p2 > p1:
            raise SampleError(
                f"{path}: the gradation is not monotone: {p2:g} % passes the {s2:g} mm sieve "
                f"(line {l2}) but only {p1:g} % the larger {s1:g} mm sieve (line {l1})")
    if rows[0][1] != 100:
        raise SampleError(f"{path}: the largest sieve ({rows[0][0]:g} mm) must pass 100 %, got {rows[0][1]:g} %")
    return [(s, p) for s, p, _ in rows]


def _isnum(s):
    try:
        float(s)
        return True
    except ValueError:
        return False


# ------------------------------------------------------------------------ sizes
class RosinRammler:
    """F(d) = 1 - exp(-(d/d0)^n): cumulative mass fraction passing d."""

    def __init__(self, d0, n):
        self.d0, self.n = d0, n

    def F(self, d):
        return 1.0 - np.exp(-(np.asarray(d) / self.d0) ** self.n)

    def f(self, d):
        d = np.asarray(d)
        x = (d / self.d0) ** self.n
        return self.n / d * x * np.exp(-x)

    @staticmethod
    def fit(points):
        """Least squares of ln(-ln(1-P)) = n ln d - n ln d0 over points (d, P) with 0<P<1."""
        x = np.log([d for d, _ in points])
        y = np.log(-np.log(1.0 - np.array([p for _, p in points])))
        if len(points) == 1:
            n = 2.0                 # one point: a fixed shape (documented)
            return RosinRammler(math.exp(x[0] - y[0] / n), n)
        n, c = np.polyfit(x, y, 1)
        if n <= 0:
            raise SampleError("the Rosin-Rammler fit of the gradation has a non-positive exponent")
        return RosinRammler(math.exp(-c / n), n)


def band_sampler(rr, lo, hi, ngrid=801):
    """Inverse CDF by count of the Rosin-Rammler mass distribution restricted to [lo, hi):
    number density ~ f(d) / d^2 (area ~ d^2, area = mass in 2D)."""
    d = np.linspace(lo, hi, ngrid)
    pdf = rr.f(d) / d ** 2
    cdf = np.concatenate([[0.0], np.cumsum(0.5 * (pdf[1:] + pdf[:-1]) * np.diff(d))])
    cdf /= cdf[-1]
    return lambda u: float(np.interp(u, cdf, d))


def disk_area(d):
    return math.pi * d * d / 4.0


def fill_band(sample, lo, hi, target, rng):
    """Diameters in [lo, hi) drawn from sample(u) until their total area reaches target
    (m^2); the remainder is made exact by enlarging the smallest disks up to hi (or by
    one more disk).  Returns (diameters, area left unfilled (>0) or overfilled (<0))."""
    hi_eff = hi * (1.0 - 1e-9)          # stays below the upper sieve
    ds, total = [], 0.0
    while True:
        d = min(sample(rng.random()), hi_eff)
        a = disk_area(d)
        if total + a > target:
            break
        ds.append(d)
        total += a
    rest = target - total
    if rest >= disk_area(lo):
        ds.append(math.sqrt(4.0 * rest / math.pi))     # < d <= hi_eff
        rest = 0.0
    else:
        for i in sorted(range(len(ds)), key=lambda k: ds[k]):
            if rest <= 0:
                break
            room = disk_area(hi_eff) - disk_area(ds[i])
            add = min(room, rest)
            ds[i] = math.sqrt(4.0 * (disk_area(ds[i]) + add) / math.pi)
            rest -= add
        if rest > 0.5 * disk_area(lo):                 # no room: one more (smallest) disk
            ds.append(lo)
            rest -= disk_area(lo)
    return ds, rest


def make_sizes(grad, args, rng):
    """Bands, Rosin-Rammler curve and the list of (diameter m, band index)."""
    thr_mm, dmin_mm = args.threshold * 1e3, args.dmin * 1e3
    sieves = [(s, p / 100.0) for s, p in grad if s >= thr_mm * (1 - 1e-12)]
    replaced = [(s, p) for s, p in grad if s < thr_mm * (1 - 1e-12)]
    if not sieves:
        raise SampleError(f"no sieve of the gradation is at or above the aggregate/mastic threshold "
                          f"{thr_mm:g} mm: sizes below the minimum")
    fit_pts = [(s, p) for s, p in sieves if 0 < p < 1]
    if fit_pts:
        rr = RosinRammler.fit(fit_pts)
    else:                                   # a single band: any smooth curve; RR with d0 = top
        rr = RosinRammler(sieves[0][0], 2.0)
    solid = (1.0 - args.porosity) * args.width * args.height
    bands = []
    for (s1, p1), (s2, p2) in zip(sieves, sieves[1:]):
        bands.append({"lo_mm": s2, "hi_mm": s1, "fraction": p1 - p2, "type": 1})
    bands.append({"lo_mm": dmin_mm, "hi_mm": thr_mm, "fraction": sieves[-1][1], "type": 2,
                  "note": f"mastic fill: the {100 * sieves[-1][1]:g} % passing the "
                          f"{sieves[-1][0]:g} mm sieve"})
    disks, carry = [], 0.0
    for ib, b in enumerate(bands):
        lo, hi = b["lo_mm"] * 1e-3, b["hi_mm"] * 1e-3
        target = b["fraction"] * solid + carry
        if target <= 0:
            b["count"], carry = 0, target
            continue
        ds, carry = fill_band(band_sampler(rr, lo, hi), lo, hi, target, rng)
        b["count"] = len(ds)
        disks += [(d, ib) for d in ds]
    return bands, rr, disks, replaced


# ------------------------------------------------------------------- placement
def random_placement(diams, W, H, lam, rng, attempts=2000):
    """Random sequential addition, largest first, of disks of diameter lam*d without
    overlap inside the mould.  Returns positions or None if a disk found no place."""
    order = sorted(range(len(diams)), key=lambda i: -diams[i])
    r = [0.5 * lam * d for d in diams]
    cell = 2.0 * min(r) * 1.5
    nx, ny = max(1, int(W / cell)), max(1, int(H / cell))
    cx, cy = W / nx, H / ny
    grid = {}
    pos = [None] * len(diams)
    for i in order:
        ri = r[i]
        if 2 * ri > W or 2 * ri > H:
            return None
        for _ in range(attempts):
            x = ri + (W - 2 * ri) * rng.random()
            y = ri + (H - 2 * ri) * rng.random()
            i0, i1 = max(0, int((x - ri) / cx) - 1), min(nx - 1, int((x + ri) / cx) + 1)
            j0, j1 = max(0, int((y - ri) / cy) - 1), min(ny - 1, int((y + ri) / cy) + 1)
            ok = True
            seen = set()
            for a in range(i0, i1 + 1):
                for b in range(j0, j1 + 1):
                    for k in grid.get((a, b), ()):
                        if k in seen:
                            continue
                        seen.add(k)
                        dx, dy = x - pos[k][0], y - pos[k][1]
                        if dx * dx + dy * dy < (ri + r[k]) ** 2:
                            ok = False
                            break
                    if not ok:
                        break
                if not ok:
                    break
            if ok:
                pos[i] = (x, y)
                for a in range(max(0, int((x - ri) / cx)), min(nx - 1, int((x + ri) / cx)) + 1):
                    for b in range(max(0, int((y - ri) / cy)), min(ny - 1, int((y + ri) / cy)) + 1):
                        grid.setdefault((a, b), []).append(i)
                break
        else:
            return None
    return pos


# ------------------------------------------------------------------ analysis
def contacts(x, y, r, W, H, gap=0.0):
    """Pairs (i, j, overlap) with r_i + r_j - dist > -gap * min(r) and wall overlaps."""
    n = len(r)
    rmax = r.max()
    cell = 2 * rmax
    order = np.argsort(x)
    xs = x[order]
    pairs = []
    # sweep in x with a window of 2 rmax (cheap enough for 10^4 disks)
    j0 = 0
    for a in range(n):
        i = order[a]
        while xs[j0] < x[i] - 2 * rmax:
            j0 += 1
        b = np.arange(j0, n)
        b = b[xs[j0:] <= x[i] + 2 * rmax]
        js = order[b]
        js = js[js > i]
        if len(js) == 0:
            continue
        d = np.hypot(x[js] - x[i], y[js] - y[i])
        ov = r[i] + r[js] - d
        m = ov > -gap * np.minimum(r[i], r[js])
        for j, o in zip(js[m], ov[m]):
            pairs.append((i, int(j), float(o)))
    walls = np.stack([r - x, x + r - W, r - y, y + r - H])      # left right bottom top
    return pairs, walls


def analyse(ids, types, x, y, d, args, bands, grad, rr, replaced, t_pack):
    r = 0.5 * d
    W, H = args.width, args.height
    pairs, walls = contacts(x, y, r, W, H, gap=0.05)
    n = len(r)
    z = np.zeros(n, int)
    max_rel, max_abs, worst = 0.0, 0.0, None
    nc = 0
    nbond = 0
    for i, j, o in pairs:
        rm = min(r[i], r[j])
        if o > -0.05 * rm:
            nbond += 1 if (types[i] == 2 or types[j] == 2) else 0
        if o > 0:
            nc += 1
            z[i] += 1
            z[j] += 1
            if o / rm > max_rel:
                max_rel, max_abs, worst = o / rm, o, (int(ids[i]), int(ids[j]))
    cat = {"aggregate-aggregate": [], "aggregate-mastic": [], "mastic-mastic": []}
    names = {(1, 1): "aggregate-aggregate", (1, 2): "aggregate-mastic", (2, 1): "aggregate-mastic",
             (2, 2): "mastic-mastic"}
    for i, j, o in pairs:
        if o > 0:
            cat[names[(int(types[i]), int(types[j]))]].append(o / min(r[i], r[j]))
    by_cat = {k: {"contacts": len(v), "max_overlap_rel": float(max(v)) if v else 0.0,
                  "mean_overlap_rel": float(np.mean(v)) if v else 0.0} for k, v in cat.items()}
    wall_ov = walls.max(axis=0)
    wall_rel = float((wall_ov / r).max())
    nwall = int((walls > 0).sum())
    ov = np.array([o / min(r[i], r[j]) for i, j, o in pairs if o > 0]) if nc else np.zeros(1)
    area = float(np.sum(math.pi * r * r))
    box = W * H
    # overlap lenses counted twice in the nominal area: subtract them (and what sticks out)
    lens = 0.0
    for i, j, o in pairs:
        if o > 0:
            lens += lens_area(r[i], r[j], r[i] + r[j] - o)
    solid = area
    res = {}
    res["porosity"] = 1.0 - area / box
    res["porosity_exact"] = 1.0 - (area - lens) / box
    # gradation achieved: % by area (= mass) passing each sieve
    sieve_rows = []
    for s, p in grad:
        if s * 1e-3 < args.threshold * (1 - 1e-12):
            continue
        passing = 100.0 * float(np.sum((math.pi * r * r)[d < s * 1e-3])) / solid
        sieve_rows.append({"sieve_mm": s, "target_pct": p, "achieved_pct": passing,
                           "error_pct": passing - p})
    counts = {"aggregate": int(np.sum(types == 1)), "mastic": int(np.sum(types == 2))}
    res.update({
        "version": VERSION,
        "command": "tools/make_sample.py " + " ".join(shlex.quote(a) for a in sys.argv[1:]),
        "seed": args.seed,
        "width_m": W, "height_m": H,
        "target_porosity": args.porosity,
        "porosity_note": "1 - sum(pi r^2)/(W H); porosity_exact subtracts the overlap lenses",
        "density_kg_m3": args.density,
        "dmin_m": args.dmin, "threshold_m": args.threshold,
        "natoms": n, "counts": counts,
        "types": {"1": f"aggregate, d >= {args.threshold * 1e3:g} mm",
                  "2": f"mastic, {args.dmin * 1e3:g} <= d < {args.threshold * 1e3:g} mm"},
        "diameter_range_m": {"aggregate": [float(d[types == 1].min()), float(d[types == 1].max())]
                             if counts["aggregate"] else None,
                             "mastic": [float(d[types == 2].min()), float(d[types == 2].max())]
                             if counts["mastic"] else None},
        "gradation": sieve_rows,
        "sieves_replaced_by_mastic": [{"sieve_mm": s, "target_pct": p} for s, p in replaced],
        "rosin_rammler": {"d0_mm": rr.d0, "n": rr.n},
        "bands": [{k: v for k, v in b.items()} for b in bands],
        "contacts": nc,
        "wall_contacts": nwall,
        "mean_coordination": 2.0 * nc / n,
        "mean_coordination_with_walls": (2.0 * nc + nwall) / n,
        "rattlers": int(np.sum(z == 0)),
        "bonded_pairs_gap_0.05": nbond,
        "max_overlap_rel": max_rel,
        "max_overlap_m": max_abs,
        "max_overlap_pair": worst,
        "mean_overlap_rel": float(ov.mean()),
        "p99_overlap_rel": float(np.percentile(ov, 99)),
        "max_wall_overlap_rel": wall_rel,
        "overlap_by_category": by_cat,
        "fabric_anisotropy": fabric(x, y, pairs),
        "mass_2mm_disk_kg_per_m": args.density * math.pi * 0.001 ** 2,
        "pack_seconds": t_pack,
    })
    return res


def lens_area(r1, r2, dist):
    if dist >= r1 + r2:
        return 0.0
    if dist <= abs(r1 - r2):
        return math.pi * min(r1, r2) ** 2
    a1 = math.acos(max(-1.0, min(1.0, (dist * dist + r1 * r1 - r2 * r2) / (2 * dist * r1))))
    a2 = math.acos(max(-1.0, min(1.0, (dist * dist + r2 * r2 - r1 * r1) / (2 * dist * r2))))
    return r1 * r1 * (a1 - math.sin(2 * a1) / 2) + r2 * r2 * (a2 - math.sin(2 * a2) / 2)


def fabric(x, y, pairs):
    """Contact fabric anisotropy: 2 * (largest eigenvalue - 1/2) of <n n> over the
    contacts (0 = isotropic, 1 = all contacts in one direction)."""
    nn = np.zeros((2, 2))
    c = 0
    for i, j, o in pairs:
        if o <= 0:
            continue
        v = np.array([x[j] - x[i], y[j] - y[i]])
        v /= np.linalg.norm(v)
        nn += np.outer(v, v)
        c += 1
    if c == 0:
        return 0.0
    nn /= c
    return float(2 * (np.linalg.eigvalsh(nn).max() - 0.5))


# ------------------------------------------------------------------------ LAMMPS
def find_lmp(arg):
    if arg:
        return arg
    if os.environ.get("LMP"):
        return os.environ["LMP"]
    for p in (os.path.join(ROOT, "build", "lmp"),):
        if os.access(p, os.X_OK):
            return p
    p = shutil.which("lmp")
    if p:
        return p
    raise SampleError("no LAMMPS found: build the project (build/lmp), or give --lmp or $LMP")


def write_init(path, diams, pos, lam, types, W, H):
    with open(path, "w") as f:
        f.write("make_sample.py packing start (reduced diameters)\n\n")
        f.write(f"{len(diams)} atoms\n2 atom types\n\n")
        f.write(f"0 {W!r} xlo xhi\n0 {H!r} ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n")
        for k, (d, (x, y), t) in enumerate(zip(diams, pos, types), 1):
            f.write(f"{k} {t} {lam * d!r} 1000 {x!r} {y!r} 0\n")


def run_packing(lmp, workdir, args, lam0):
    cmd = shlex.split(lmp) + ["-in", DECK, "-log", "log.lammps", "-screen", "none", "-nocite",
                              "-var", "init", "init.data", "-var", "dump", "final.dump",
                              "-var", "width", repr(args.width), "-var", "height", repr(args.height),
                              "-var", "rho", repr(args.density), "-var", "lam0", repr(lam0)]
    cmd += ["-var", "seed", str(1 + args.seed % 900000000)]
    for k in PACK_KEYS + ("model",):
        v = getattr(args, k)
        if v is not None:
            cmd += ["-var", k, str(v)]
    r = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True)
    if r.returncode != 0:
        log = ""
        try:
            with open(os.path.join(workdir, "log.lammps")) as f:
                log = "".join(f.readlines()[-15:])
        except OSError:
            pass
        raise SampleError(f"the packing step failed: {' '.join(cmd)} exited {r.returncode} in {workdir}\n"
                          f"{log}{r.stdout[-2000:]}{r.stderr[-2000:]}")
    ke = float("nan")
    with open(os.path.join(workdir, "log.lammps")) as f:
        for l in f:
            if l.startswith("SAMPLE_KE"):
                ke = float(l.split()[1])
    try:
        packed = asphalt_io.last_frame(os.path.join(workdir, "final.dump")).by_name()
    except asphalt_io.InputError as e:
        raise SampleError(f"the packing step wrote no usable dump: {e}") from None
    return packed, ke  # columns id type x y radius; kinetic energy at the end (J per m)


# ------------------------------------------------------------------------ output
def fmt(v):
    return f"{v:.12e}"


def write_data(path, ids, types, d, x, y, args, report):
    lines = [f"LAMMPS data file: 2D asphalt sample, tools/make_sample.py v{VERSION}, seed {args.seed}, "
             f"porosity {report['porosity']:.5f}, types 1 aggregate 2 mastic, mass = rho pi r^2 per m "
             f"(rho {args.density:g} kg/m^3)",
             "",
             f"{len(ids)} atoms",
             "2 atom types",
             "",
             f"0 {fmt(args.width)} xlo xhi",
             f"0 {fmt(args.height)} ylo yhi",
             "-5.000000000000e-01 5.000000000000e-01 zlo zhi",
             "",
             "Atoms # sphere",
             "",
             ]
    # read_data (LAMMPS 29Sep2021) sets mass = 4/3 pi r^3 * density also in 2D: the
    # density column is 3 rho / (4 r) so that the mass is rho pi r^2 (per metre)
    for i in range(len(ids)):
        r = 0.5 * d[i]
        lines.append(f"{ids[i]} {types[i]} {fmt(d[i])} {fmt(3.0 * args.density / (4.0 * r))} "
                     f"{fmt(x[i])} {fmt(y[i])} 0")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_report(base, rep):
    with open(base + ".json", "w") as f:
        json.dump(rep, f, indent=1, sort_keys=True)
        f.write("\n")
    L = []
    L.append(f"sample {rep['width_m'] * 1e3:g} x {rep['height_m'] * 1e3:g} mm, seed {rep['seed']}")
    L.append(f"command: {rep['command']}")
    L.append(f"disks: {rep['natoms']} (type 1 aggregate {rep['counts']['aggregate']}, "
             f"type 2 mastic {rep['counts']['mastic']})")
    L.append(f"porosity: {rep['porosity']:.5f} (target {rep['target_porosity']:g}); "
             f"without the overlap lenses {rep['porosity_exact']:.5f}")
    L.append("gradation (% passing by area = mass of the solid):")
    L.append("   sieve mm   target   achieved   error")
    for s in rep["gradation"]:
        L.append(f"   {s['sieve_mm']:8g} {s['target_pct']:8.2f} {s['achieved_pct']:10.3f} {s['error_pct']:+7.3f}")
    for s in rep["sieves_replaced_by_mastic"]:
        L.append(f"   {s['sieve_mm']:8g} {s['target_pct']:8.2f}   (below the threshold: mastic fill)")
    L.append(f"Rosin-Rammler inside the bands: d0 = {rep['rosin_rammler']['d0_mm']:.4f} mm, "
             f"n = {rep['rosin_rammler']['n']:.4f}")
    L.append(f"contacts: {rep['contacts']} disk-disk, {rep['wall_contacts']} disk-wall; mean coordination "
             f"{rep['mean_coordination']:.3f} ({rep['mean_coordination_with_walls']:.3f} with walls); "
             f"rattlers {rep['rattlers']}")
    L.append(f"pairs a gran/vepd deck bonds (gap 0.05 R_min, with mastic): {rep['bonded_pairs_gap_0.05']}")
    L.append(f"overlap / smaller radius: max {rep['max_overlap_rel']:.4%} (pair {rep['max_overlap_pair']}, "
             f"{rep['max_overlap_m']:.3e} m), 99th percentile {rep['p99_overlap_rel']:.4%}, "
             f"mean {rep['mean_overlap_rel']:.4%}; walls max {rep['max_wall_overlap_rel']:.4%}")
    for k, v in rep["overlap_by_category"].items():
        L.append(f"   {k:20s} {v['contacts']:6d} contacts, overlap / smaller radius max "
                 f"{v['max_overlap_rel']:.4%}, mean {v['mean_overlap_rel']:.4%}")
    L.append(f"contact fabric anisotropy: {rep['fabric_anisotropy']:.4f} (0 = isotropic)")
    L.append(f"mass of a 2 mm disk: {rep['mass_2mm_disk_kg_per_m']:.6e} kg per m of thickness")
    L.append(f"kinetic energy at the end of the packing: {rep['final_ke']:.3e} J per m")
    L.append(f"packing run time: {rep['pack_seconds']:.1f} s (total {rep['total_seconds']:.1f} s)")
    with open(base + ".txt", "w") as f:
        f.write("\n".join(L) + "\n")
    return "\n".join(L)


# ------------------------------------------------------------------------ main
def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="make_sample.py",
        description="2D asphalt-concrete sample: gradation -> dense random disk packing -> LAMMPS data file",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("--gradation", default=os.path.join(HERE, "gradations", "AC10.csv"),
                   help="gradation table: sieve size (mm), %% passing by mass")
    p.add_argument("--width", type=float, default=0.2033, help="mould width W (m)")
    p.add_argument("--height", type=float, default=0.05, help="mould height H (m)")
    p.add_argument("--porosity", type=float, default=0.12, help="target porosity (2D)")
    p.add_argument("--dmin", type=float, default=0.002, help="smallest disk diameter (m)")
    p.add_argument("--threshold", type=float, default=0.0022,
                   help="aggregate/mastic threshold diameter (m): d >= threshold is aggregate")
    p.add_argument("--density", type=float, default=2650.0, help="particle density (kg/m^3), estimate")
    p.add_argument("--seed", type=int, default=1, help="random seed (integer >= 0)")
    p.add_argument("--out", required=True, help="output data file")
    p.add_argument("--report", default=None, help="report base name (default: --out without .data): "
                   "writes BASE.report.txt and BASE.report.json")
    p.add_argument("--max-overlap", type=float, default=0.02,
                   help="error if an aggregate-aggregate or disk-wall overlap exceeds this fraction of the "
                        "(smaller) radius: contacts of the linear law, where an overlap is a locked-in force")
    p.add_argument("--max-overlap-all", type=float, default=0.20,
                   help="error if any overlap exceeds this fraction of the smaller radius (the mastic "
                        "contacts are bonded stress-free at the first run of gran/vepd)")
    p.add_argument("--lmp", default=None, help="LAMMPS command (default $LMP, build/lmp, lmp on PATH)")
    p.add_argument("--keep", action="store_true", help="keep the packing's scratch folder")
    p.add_argument("--quiet", action="store_true")
    g = p.add_argument_group("packing step (advanced; defaults: examples/sample/in.sample)")
    for k in PACK_KEYS:
        g.add_argument("--" + k, type=int if k.startswith("n") else float, default=None,
                       help="deck variable " + k)
    g.add_argument("--model", default=None, help="deck variable model (hooke or hertz)")
    g.add_argument("--lam0", type=float, default=0.75, help="initial diameter factor of the random placement")
    a = p.parse_args(argv)

    def need(cond, msg):
        if not cond:
            p.error(msg)
    for k in ("width", "height", "dmin", "threshold", "density", "max_overlap", "max_overlap_all", "lam0"):
        v = getattr(a, k)
        need(math.isfinite(v) and v > 0, f"--{k.replace('_', '-')} = {v:g} must be a positive number")
    need(math.isfinite(a.porosity) and 0 < a.porosity < 1, f"--porosity = {a.porosity:g} must be in (0, 1)")
    need(a.seed >= 0, f"--seed = {a.seed} must be >= 0")
    need(a.lam0 < 1, f"--lam0 = {a.lam0:g} must be < 1")
    for k in ("ngrow", "nanneal", "nfinal"):
        v = getattr(a, k)
        need(v is None or v > 0, f"--{k} must be > 0")
    return a


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    t0 = time.time()
    # ---- checks before any work: the outputs' folders, then the inputs
    try:
        asphalt_io.output_path(args.out, "--out")
        asphalt_io.output_path((args.report or (args.out[:-5] if args.out.endswith(".data") else args.out))
                               + ".report.txt", "--report" if args.report else "--out")
    except asphalt_io.InputError as e:
        raise SampleError(str(e)) from None
    if args.threshold <= args.dmin:
        raise SampleError(f"sizes below the minimum: the aggregate/mastic threshold {args.threshold * 1e3:g} mm "
                          f"must be above the minimum size --dmin {args.dmin * 1e3:g} mm "
                          f"(mastic disks are {args.dmin * 1e3:g} mm <= d < threshold)")
    grad = read_gradation(args.gradation)
    if grad[-1][0] * 1e-3 < args.dmin * (1 - 1e-12):
        below = [s for s, _ in grad if s * 1e-3 < args.dmin]
        note = (f" (sieves {', '.join(f'{s:g}' for s in below)} mm are below --dmin "
                f"{args.dmin * 1e3:g} mm; they are replaced by the mastic fill)")
    else:
        note = ""
    dmax = grad[0][0] * 1e-3
    if dmax > min(args.width, args.height):
        raise SampleError(f"the mould {args.width * 1e3:g} x {args.height * 1e3:g} mm is too small for the "
                          f"largest particle ({grad[0][0]:g} mm, the top sieve of {args.gradation})")
    if not POROSITY_MIN <= args.porosity <= POROSITY_MAX:
        raise SampleError(f"porosity {args.porosity:g} is unreachable: a dense random packing of disks at rest "
                          f"with small overlaps needs {POROSITY_MIN:g} <= porosity <= {POROSITY_MAX:g} "
                          f"(docs/sample-generation.md)")
    lmp = find_lmp(args.lmp)
    rng = random.Random(args.seed)
    bands, rr, disks, replaced = make_sizes(grad, args, rng)
    diams = [d for d, _ in disks]
    types = [bands[ib]["type"] for _, ib in disks]
    # ---- random start at reduced size
    lam = args.lam0
    pos = None
    for _ in range(8):
        pos = random_placement(diams, args.width, args.height, lam, rng)
        if pos is not None:
            break
        lam *= 0.95
    if pos is None:
        raise SampleError("the random placement found no room for the disks even at reduced size")
    # ids: sorted by position (x then y on a 1 mm raster) so that neighbours have near ids
    work = tempfile.mkdtemp(prefix="make-sample-")
    try:
        write_init(os.path.join(work, "init.data"), diams, pos, lam, types, args.width, args.height)
        t1 = time.time()
        a, ke = run_packing(lmp, work, args, lam)
        t_pack = time.time() - t1
    finally:
        if args.keep:
            print(f"scratch folder kept: {work}", file=sys.stderr)
        else:
            shutil.rmtree(work, ignore_errors=True)
    ids = a["id"].astype(int)
    ty = a["type"].astype(int)
    # the final diameters are the generator's (exact), not LAMMPS's radius column
    d = np.array(diams)[ids - 1]
    x = np.array([float(fmt(v)) for v in a["x"]])
    y = np.array([float(fmt(v)) for v in a["y"]])
    d = np.array([float(fmt(v)) for v in d])
    rep = analyse(ids, ty, x, y, d, args, bands, grad, rr, replaced, t_pack)
    rep["final_ke"] = ke
    rep["total_seconds"] = time.time() - t0
    rep["note"] = note
    base = args.report or (args.out[:-5] if args.out.endswith(".data") else args.out)
    text = write_report(base + ".report", rep)
    if not args.quiet:
        print(text)
    locked = max(rep["overlap_by_category"]["aggregate-aggregate"]["max_overlap_rel"],
                 rep["max_wall_overlap_rel"])
    if locked > args.max_overlap:
        raise SampleError(
            f"porosity {args.porosity:g} is unreachable with small overlaps: the largest aggregate-aggregate or "
            f"wall overlap is {locked:.3%} of the radius, above --max-overlap {args.max_overlap:g} "
            f"(report: {base}.report.txt; no data file written)")
    if rep["max_overlap_rel"] > args.max_overlap_all:
        raise SampleError(
            f"porosity {args.porosity:g} is unreachable with small overlaps: the largest overlap is "
            f"{rep['max_overlap_rel']:.3%} of the smaller radius, above --max-overlap-all "
            f"{args.max_overlap_all:g} (report: {base}.report.txt; no data file written)")
    if rep["mean_coordination_with_walls"] < 3.0:
        raise SampleError(
            f"porosity {args.porosity:g} is unreachable as a packing at rest: the disks hardly touch (mean "
            f"coordination {rep['mean_coordination_with_walls']:.2f} < 3; report: {base}.report.txt; "
            f"no data file written)")
    write_data(args.out, ids, ty, d, x, y, args, rep)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except SampleError as e:
        print(f"make_sample.py: error: {e}", file=sys.stderr)
        sys.exit(1)
