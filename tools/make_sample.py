#!/usr/bin/python3
"""Asphalt-concrete sample generator (seed section 3.2, "Numerical sample creation").

Builds a dense, random, isotropic packing of disks in a W x H mould (2D) or of spheres
in a W x H x D slab (3D, --dim 3: x across the wheel's travel and y up, as in the 2D
section; z along the travel) from a
gradation table: aggregate particles (d >= threshold, type 1) whose sizes follow the
gradation by sieve band with a Rosin-Rammler curve inside each band, and mastic
particles (d_min <= d < threshold, type 2) that fill the rest of the solid area (2D) or
volume (3D) until the target porosity.  The packing step (radius growth with
relaxation) runs in LAMMPS (examples/sample/in.sample).  Writes a LAMMPS data file
(atom_style sphere) and a report (text and JSON).  Algorithm and choices:
docs/sample-generation.md.

  tools/make_sample.py --width 0.2033 --height 0.05 --seed 1 --out sample_203_s1.data
  tools/make_sample.py --dim 3 --width 0.04 --height 0.025 --depth 0.06 --seed 1 --out slab_40x25x60_s1.data
  tools/make_sample.py --dim 3 --periodic-z --width 0.2033 --height 0.05 --depth 0.03 --out slice_203x50x30_s1.data

Lengths on the command line are in metres (units si); the gradation file is in mm and
percent passing by mass.
"""

import argparse
import itertools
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

# the porosity accepted before trying, per dimension (docs/sample-generation.md).
# 2D: the hexagonal packing of equal disks has porosity 1 - pi/sqrt(12) = 0.0931; a
# polydisperse packing in a walled mould cannot be much denser without large overlaps;
# above 0.20 the disks of a packing without gravity would not touch.
# 3D: the densest packing of equal spheres has 1 - pi/sqrt(18) = 0.2595, random close
# packing of equal spheres about 0.36; this gradation's spheres first touch near 0.37
# (measured, 30 x 30 x 20 mm), so the range is 0.22-0.40.
POROSITY_RANGE = {2: (0.08, 0.20), 3: (0.22, 0.40)}
# the default target: the seed's 2D value 0.12; in 3D ours, 0.31: the overlaps of the
# 3D slab are then those of the 2D samples at 0.12 (docs/sample-generation.md)
POROSITY_DEFAULT = {2: 0.12, 3: 0.31}
# the wheel-tracking decks' neighbour skin (m): a periodic slice must be longer than twice a
# contact's reach, the largest diameter + the skin (pair gran/vepd refuses a shorter one)
PAIR_SKIN = 0.0005
# below this mean coordination (walls included) the particles hardly touch: a loose
# packing, not a jammed one (a frictionless jammed packing has about 4 in 2D, 6 in 3D)
MIN_COORDINATION = {2: 3.0, 3: 4.5}


class SampleError(Exception):
    pass


def extent(args):
    """The mould's lengths along the axes: (W, H) in 2D, (W, H, D) in 3D (y up, z along the travel)."""
    return (args.width, args.height) if args.dim == 2 else (args.width, args.height, args.depth)


def mould_measure(args):
    """The mould's area (2D) or volume (3D)."""
    return args.width * args.height if args.dim == 2 else args.width * args.depth * args.height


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


def band_sampler(rr, lo, hi, dim=2, ngrid=801):
    """Inverse CDF by count of the Rosin-Rammler mass distribution restricted to [lo, hi):
    number density ~ f(d) / d^dim (mass ~ area ~ d^2 in 2D, ~ volume ~ d^3 in 3D)."""
    d = np.linspace(lo, hi, ngrid)
    pdf = rr.f(d) / d ** dim
    cdf = np.concatenate([[0.0], np.cumsum(0.5 * (pdf[1:] + pdf[:-1]) * np.diff(d))])
    cdf /= cdf[-1]
    return lambda u: float(np.interp(u, cdf, d))


def measure(d, dim=2):
    """The area (2D) or volume (3D) of a particle of diameter d: its mass / density."""
    return math.pi * d * d / 4.0 if dim == 2 else math.pi * d * d * d / 6.0


def diameter_of(m, dim=2):
    """The inverse of measure()."""
    return math.sqrt(4.0 * m / math.pi) if dim == 2 else (6.0 * m / math.pi) ** (1.0 / 3.0)


def fill_band(sample, lo, hi, target, rng, dim=2):
    """Diameters in [lo, hi) drawn from sample(u) until their total area (2D, m^2) or
    volume (3D, m^3) reaches target; the remainder is made exact by enlarging the smallest
    particles up to hi (or by one more particle).  Returns (diameters, measure left
    unfilled (>0) or overfilled (<0))."""
    hi_eff = hi * (1.0 - 1e-9)          # stays below the upper sieve
    ds, total = [], 0.0
    while True:
        d = min(sample(rng.random()), hi_eff)
        a = measure(d, dim)
        if total + a > target:
            break
        ds.append(d)
        total += a
    rest = target - total
    if rest >= measure(lo, dim):
        ds.append(diameter_of(rest, dim))     # < d <= hi_eff
        rest = 0.0
    else:
        for i in sorted(range(len(ds)), key=lambda k: ds[k]):
            if rest <= 0:
                break
            room = measure(hi_eff, dim) - measure(ds[i], dim)
            add = min(room, rest)
            ds[i] = diameter_of(measure(ds[i], dim) + add, dim)
            rest -= add
        if rest > 0.5 * measure(lo, dim):                 # no room: one more (smallest) particle
            ds.append(lo)
            rest -= measure(lo, dim)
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
    solid = (1.0 - args.porosity) * mould_measure(args)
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
        ds, carry = fill_band(band_sampler(rr, lo, hi, args.dim), lo, hi, target, rng, args.dim)
        b["count"] = len(ds)
        disks += [(d, ib) for d in ds]
    return bands, rr, disks, replaced


# ------------------------------------------------------------------- placement
def random_placement(diams, extent, lam, rng, attempts=2000, periodic=None):
    """Random sequential addition, largest first, of particles of diameter lam*d without
    overlap inside the mould [0, extent[k]] (2D: W, H; 3D: W, H, D).  periodic: an axis
    along which the mould repeats (3D slice: 2, z), measured by the nearest image.
    Returns positions (tuples) or None if a particle found no place."""
    dim = len(extent)
    order = sorted(range(len(diams)), key=lambda i: -diams[i])
    r = [0.5 * lam * d for d in diams]
    cell = 2.0 * min(r) * 1.5
    nc = [max(1, int(L / cell)) for L in extent]
    cs = [L / n for L, n in zip(extent, nc)]
    grid = {}
    pos = [None] * len(diams)

    def span(p, ri, pad, k):
        a, b = math.floor((p[k] - ri) / cs[k]) - pad, math.floor((p[k] + ri) / cs[k]) + pad
        if k == periodic:
            return sorted({c % nc[k] for c in range(a, b + 1)})
        return range(max(0, a), min(nc[k] - 1, b) + 1)

    def cells(p, ri, pad):
        return itertools.product(*[span(p, ri, pad, k) for k in range(dim)])

    def draw(ri):
        # (one draw per axis; along the periodic one anywhere, else clear of the walls)
        return tuple((L * rng.random()) if k == periodic else (ri + (L - 2 * ri) * rng.random())
                     for k, L in enumerate(extent))
    for i in order:
        ri = r[i]
        if any(2 * ri > L for L in extent):
            return None
        for _ in range(attempts):
            p = draw(ri)
            ok = True
            seen = set()
            for key in cells(p, ri, 1):
                for k in grid.get(key, ()):
                    if k in seen:
                        continue
                    seen.add(k)
                    q = pos[k]
                    d2 = 0.0
                    for a in range(dim):
                        da = p[a] - q[a]
                        if a == periodic:
                            da -= extent[a] * round(da / extent[a])
                        d2 += da * da
                    if d2 < (ri + r[k]) ** 2:
                        ok = False
                        break
                if not ok:
                    break
            if ok:
                pos[i] = p
                for key in cells(p, ri, 0):
                    grid.setdefault(key, []).append(i)
                break
        else:
            return None
    return pos


# ------------------------------------------------------------------ analysis
def _nearest(v, periodic_len):
    """Differences along z to their nearest image (periodic_len: the slice's length)."""
    if periodic_len:
        v = v.copy()
        v[..., 2] -= periodic_len * np.round(v[..., 2] / periodic_len)
    return v


def contacts(P, r, extent, gap=0.0, periodic_len=None):
    """Pairs (i, j, overlap) with r_i + r_j - dist > -gap * min(r), and the wall overlaps
    (rows: the lower and the upper wall of each axis in turn).  P: positions (n x dim)."""
    n = len(r)
    dim = P.shape[1]
    x = P[:, 0]
    rmax = r.max()
    order = np.argsort(x)
    xs = x[order]
    pairs = []
    # sweep in x with a window of 2 rmax (cheap enough for 10^5 particles)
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
        if dim == 2:
            d = np.hypot(P[js, 0] - P[i, 0], P[js, 1] - P[i, 1])
        else:
            d = np.sqrt(np.sum(_nearest(P[js] - P[i], periodic_len) ** 2, axis=1))
        ov = r[i] + r[js] - d
        m = ov > -gap * np.minimum(r[i], r[js])
        for j, o in zip(js[m], ov[m]):
            pairs.append((i, int(j), float(o)))
    # (no walls along a periodic z)
    axes = range(2) if periodic_len else range(dim)
    walls = np.stack([w for k in axes for w in (r - P[:, k], P[:, k] + r - extent[k])])
    return pairs, walls


def analyse(ids, types, P, d, args, bands, grad, rr, replaced, t_pack):
    r = 0.5 * d
    W, H = args.width, args.height
    dim = args.dim
    Lp = args.depth if getattr(args, "periodic_z", False) else None
    pairs, walls = contacts(P, r, extent(args), gap=0.05, periodic_len=Lp)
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
    meas = math.pi * r * r if dim == 2 else math.pi * 4.0 / 3.0 * r ** 3   # area or volume of each
    area = float(np.sum(meas))
    box = mould_measure(args)
    # overlap lenses counted twice in the nominal area (volume): subtract them
    lens = 0.0
    lens_fn = lens_area if dim == 2 else lens_volume
    for i, j, o in pairs:
        if o > 0:
            lens += lens_fn(r[i], r[j], r[i] + r[j] - o)
    solid = area
    res = {}
    res["porosity"] = 1.0 - area / box
    res["porosity_exact"] = 1.0 - (area - lens) / box
    # gradation achieved: % by area (= mass) passing each sieve
    sieve_rows = []
    for s, p in grad:
        if s * 1e-3 < args.threshold * (1 - 1e-12):
            continue
        passing = 100.0 * float(np.sum(meas[d < s * 1e-3])) / solid
        sieve_rows.append({"sieve_mm": s, "target_pct": p, "achieved_pct": passing,
                           "error_pct": passing - p})
    counts = {"aggregate": int(np.sum(types == 1)), "mastic": int(np.sum(types == 2))}
    res.update({
        "version": VERSION,
        "command": "tools/make_sample.py " + " ".join(shlex.quote(a) for a in sys.argv[1:]),
        "seed": args.seed,
        "dim": dim,
        "width_m": W, "height_m": H,
        "target_porosity": args.porosity,
        "porosity_note": ("1 - sum(pi r^2)/(W H); porosity_exact subtracts the overlap lenses" if dim == 2 else
                          "1 - sum(4/3 pi r^3)/(W D H); porosity_exact subtracts the overlap lenses"),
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
        "fabric_anisotropy": fabric(P, pairs, Lp),
        "pack_seconds": t_pack,
    })
    if dim == 2:
        res["mass_2mm_disk_kg_per_m"] = args.density * math.pi * 0.001 ** 2
    else:
        res["depth_m"] = args.depth
        if Lp:
            res["periodic_z"] = True
        res["mass_2mm_sphere_kg"] = args.density * 4.0 / 3.0 * math.pi * 0.001 ** 3
    return res


def lens_area(r1, r2, dist):
    if dist >= r1 + r2:
        return 0.0
    if dist <= abs(r1 - r2):
        return math.pi * min(r1, r2) ** 2
    a1 = math.acos(max(-1.0, min(1.0, (dist * dist + r1 * r1 - r2 * r2) / (2 * dist * r1))))
    a2 = math.acos(max(-1.0, min(1.0, (dist * dist + r2 * r2 - r1 * r1) / (2 * dist * r2))))
    return r1 * r1 * (a1 - math.sin(2 * a1) / 2) + r2 * r2 * (a2 - math.sin(2 * a2) / 2)


def lens_volume(r1, r2, dist):
    """The volume of the intersection of two spheres at distance dist."""
    if dist >= r1 + r2:
        return 0.0
    if dist <= abs(r1 - r2):
        return 4.0 / 3.0 * math.pi * min(r1, r2) ** 3
    return (math.pi * (r1 + r2 - dist) ** 2 *
            (dist * dist + 2 * dist * (r1 + r2) - 3 * (r1 - r2) ** 2) / (12.0 * dist))


def fabric(P, pairs, periodic_len=None):
    """Contact fabric anisotropy: the largest minus the smallest eigenvalue of <n n> over
    the contacts (0 = isotropic, 1 = all contacts in one direction); in 2D that is
    2 * (largest eigenvalue - 1/2)."""
    dim = P.shape[1]
    nn = np.zeros((dim, dim))
    c = 0
    for i, j, o in pairs:
        if o <= 0:
            continue
        v = _nearest(P[j] - P[i], periodic_len)
        v = v / np.linalg.norm(v)
        nn += np.outer(v, v)
        c += 1
    if c == 0:
        return 0.0
    nn /= c
    ev = np.linalg.eigvalsh(nn)
    if dim == 2:
        return float(2 * (ev.max() - 0.5))
    return float(ev.max() - ev.min())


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


def write_init(path, diams, pos, lam, types, ext):
    with open(path, "w") as f:
        f.write("make_sample.py packing start (reduced diameters)\n\n")
        f.write(f"{len(diams)} atoms\n2 atom types\n\n")
        if len(ext) == 2:
            f.write(f"0 {ext[0]!r} xlo xhi\n0 {ext[1]!r} ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n")
        else:
            f.write(f"0 {ext[0]!r} xlo xhi\n0 {ext[1]!r} ylo yhi\n0 {ext[2]!r} zlo zhi\n\nAtoms # sphere\n\n")
        for k, (d, p, t) in enumerate(zip(diams, pos, types), 1):
            z = p[2] if len(p) == 3 else 0
            f.write(f"{k} {t} {lam * d!r} 1000 {p[0]!r} {p[1]!r} {z!r}\n")


def run_packing(lmp, workdir, args, lam0):
    cmd = shlex.split(lmp) + ["-in", DECK, "-log", "log.lammps", "-screen", "none", "-nocite",
                              "-var", "init", "init.data", "-var", "dump", "final.dump",
                              "-var", "width", repr(args.width), "-var", "height", repr(args.height),
                              "-var", "rho", repr(args.density), "-var", "lam0", repr(lam0)]
    if args.dim == 3:
        cmd += ["-var", "dim", "3", "-var", "depth", repr(args.depth)]
        if args.periodic_z:
            cmd += ["-var", "zbc", "p"]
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
    return packed, ke  # columns id type x y z radius; kinetic energy at the end (2D: J per m; 3D: J)


# ------------------------------------------------------------------------ output
def fmt(v):
    return f"{v:.12e}"


def tile_along_z(types, d, P, L, K):
    """K copies, end to end along z, of a tile of length L periodic along z (a packing's
    spheres, z wrapped into [0, L)).  Inside, where two copies meet, the spheres touch as
    across the tile's periodic boundary; at the two ends of the slab (z = 0 and K L) those
    that would cross the end walls are left out, and the tile is cut where that is least.
    Returns ids (1..N), types, diameters,
    positions and what was done (for the report)."""
    P = P.copy()
    n = len(d)
    # where to cut the periodic structure: both ends cut it at the same phase (the slab is
    # K periods long), so the cut is placed where the plane z = const crosses the least
    # solid (of 256 candidate planes; the spheres it crosses are those left out)
    r0 = 0.5 * d
    vol = r0 ** 3
    best, cut = None, 0.0
    for c in np.linspace(0.0, L, 256, endpoint=False):
        dz = np.abs(np.mod(P[:, 2] - c + 0.5 * L, L) - 0.5 * L)
        v = float(vol[dz < r0].sum())
        if best is None or v < best:
            best, cut = v, float(c)
    P[:, 2] = np.mod(P[:, 2] - cut, L)
    Pk = np.concatenate([P + np.array([0.0, 0.0, k * L]) for k in range(K)])
    dk, tk = np.tile(d, K), np.tile(types, K)
    z, r = Pk[:, 2], 0.5 * dk
    keep = (z - r >= 0.0) & (z + r <= K * L)
    # (as printed in the data file: a sphere kept must not reach past an end wall by rounding)
    Pk = np.array([[float(fmt(v)) for v in row] for row in Pk[keep]])
    out = {"copies": K, "tile_depth_m": L, "spheres_per_tile": n, "left_out_at_the_ends": int(n * K - keep.sum()),
           "cut_z_m": cut}
    return np.arange(1, int(keep.sum()) + 1), tk[keep], dk[keep], Pk, out


def write_data(path, ids, types, d, P, args, report):
    if args.dim == 2:
        head = (f"LAMMPS data file: 2D asphalt sample, tools/make_sample.py v{VERSION}, seed {args.seed}, "
                f"porosity {report['porosity']:.5f}, types 1 aggregate 2 mastic, mass = rho pi r^2 per m "
                f"(rho {args.density:g} kg/m^3)")
        box = [f"0 {fmt(args.width)} xlo xhi", f"0 {fmt(args.height)} ylo yhi",
               "-5.000000000000e-01 5.000000000000e-01 zlo zhi"]
    else:
        head = (f"LAMMPS data file: 3D asphalt slab, tools/make_sample.py v{VERSION}, seed {args.seed}, "
                f"porosity {report['porosity']:.5f}, types 1 aggregate 2 mastic, x across y up z travel"
                f"{' (periodic)' if args.periodic_z else ''}, "
                f"mass = rho 4/3 pi r^3 (rho {args.density:g} kg/m^3)")
        box = [f"0 {fmt(args.width)} xlo xhi", f"0 {fmt(args.height)} ylo yhi", f"0 {fmt(args.depth)} zlo zhi"]
    lines = [head, "", f"{len(ids)} atoms", "2 atom types", ""] + box + ["", "Atoms # sphere", ""]
    for i in range(len(ids)):
        r = 0.5 * d[i]
        if args.dim == 2:
            # read_data (LAMMPS 29Sep2021) sets mass = 4/3 pi r^3 * density also in 2D: the
            # density column is 3 rho / (4 r) so that the mass is rho pi r^2 (per metre)
            lines.append(f"{ids[i]} {types[i]} {fmt(d[i])} {fmt(3.0 * args.density / (4.0 * r))} "
                         f"{fmt(P[i, 0])} {fmt(P[i, 1])} 0")
        else:
            lines.append(f"{ids[i]} {types[i]} {fmt(d[i])} {fmt(args.density)} "
                         f"{fmt(P[i, 0])} {fmt(P[i, 1])} {fmt(P[i, 2])}")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_report(base, rep):
    with open(base + ".json", "w") as f:
        json.dump(rep, f, indent=1, sort_keys=True)
        f.write("\n")
    L = []
    three = rep.get("dim", 2) == 3
    what = "spheres" if three else "disks"
    if three:
        L.append(f"3D slab {rep['width_m'] * 1e3:g} x {rep['height_m'] * 1e3:g} x {rep['depth_m'] * 1e3:g} mm "
                 f"(x across, y up, z along the travel{', periodic' if rep.get('periodic_z') else ''}), "
                 f"seed {rep['seed']}")
    else:
        L.append(f"sample {rep['width_m'] * 1e3:g} x {rep['height_m'] * 1e3:g} mm, seed {rep['seed']}")
    L.append(f"command: {rep['command']}")
    if rep.get("tiles"):
        t = rep["tiles"]
        L.append(f"tiled: {t['copies']} copies along z of a tile {t['tile_depth_m'] * 1e3:g} mm long, packed periodic "
                 f"along z ({t['spheres_per_tile']} spheres each): the structure repeats every "
                 f"{t['tile_depth_m'] * 1e3:g} mm along the travel; {t['left_out_at_the_ends']} spheres left out "
                 f"where they would cross the end walls")
    L.append(f"{what}: {rep['natoms']} (type 1 aggregate {rep['counts']['aggregate']}, "
             f"type 2 mastic {rep['counts']['mastic']})")
    L.append(f"porosity: {rep['porosity']:.5f} (target {rep['target_porosity']:g}); "
             f"without the overlap lenses {rep['porosity_exact']:.5f}")
    L.append("gradation (% passing by " + ("volume" if three else "area") + " = mass of the solid):")
    L.append("   sieve mm   target   achieved   error")
    for s in rep["gradation"]:
        L.append(f"   {s['sieve_mm']:8g} {s['target_pct']:8.2f} {s['achieved_pct']:10.3f} {s['error_pct']:+7.3f}")
    for s in rep["sieves_replaced_by_mastic"]:
        L.append(f"   {s['sieve_mm']:8g} {s['target_pct']:8.2f}   (below the threshold: mastic fill)")
    L.append(f"Rosin-Rammler inside the bands: d0 = {rep['rosin_rammler']['d0_mm']:.4f} mm, "
             f"n = {rep['rosin_rammler']['n']:.4f}")
    one = what[:-1]
    L.append(f"contacts: {rep['contacts']} {one}-{one}, {rep['wall_contacts']} {one}-wall; mean coordination "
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
    if three:
        L.append(f"mass of a 2 mm sphere: {rep['mass_2mm_sphere_kg']:.6e} kg")
        L.append(f"kinetic energy at the end of the packing: {rep['final_ke']:.3e} J")
    else:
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
        description="asphalt-concrete sample: gradation -> dense random packing of disks (2D) or spheres (3D) "
                    "-> LAMMPS data file",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("--gradation", default=os.path.join(HERE, "gradations", "AC10.csv"),
                   help="gradation table: sieve size (mm), %% passing by mass")
    p.add_argument("--dim", type=int, default=2, choices=(2, 3),
                   help="2: disks in the W x H mould; 3: spheres in the W x H x D slab (x across the wheel's "
                        "travel and y up, as in 2D; z along the travel)")
    p.add_argument("--width", type=float, default=0.2033, help="mould width W (m), across the wheel's path (2D: the section's width)")
    p.add_argument("--height", type=float, default=0.05, help="mould height H (m)")
    p.add_argument("--depth", type=float, default=None, help="3D: the slab's length D along the wheel's travel, in z (m)")
    p.add_argument("--periodic-z", action="store_true",
                   help="3D: a slice that repeats along z (no end walls; fix wheel/track section yes): "
                        "the packing is periodic along z, and the data file is for boundary f f p")
    p.add_argument("--tile-z", type=int, default=1, metavar="K",
                   help="3D: pack a tile of length D/K periodic along z and lay K copies end to end (a large "
                        "slab K times sooner; its structure repeats every D/K along the travel); the spheres "
                        "that would cross the two end walls are left out")
    p.add_argument("--porosity", type=float, default=None,
                   help="target porosity (default: 0.12 in 2D, the seed's area porosity; 0.31 in 3D, ours: "
                        "docs/sample-generation.md)")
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
    need(a.dim == 3 or a.depth is None, "--depth is for --dim 3 (a 2D mould is W x H)")
    need(a.dim == 2 or a.depth is not None, "--dim 3 needs --depth D (the slab's length along the travel, m)")
    need(a.dim == 3 or not a.periodic_z, "--periodic-z is for --dim 3 (a slice of spheres that repeats along z)")
    need(a.tile_z >= 1, f"--tile-z = {a.tile_z} must be a whole number >= 1")
    need(a.dim == 3 or a.tile_z == 1, "--tile-z is for --dim 3 (copies of a periodic tile along the travel)")
    need(not (a.periodic_z and a.tile_z > 1),
         "--tile-z with --periodic-z: a periodic slice needs no tiles (make it with --depth D alone)")
    for k in ("width", "height", "dmin", "threshold", "density", "max_overlap", "max_overlap_all", "lam0") + \
            (("depth",) if a.dim == 3 else ()):
        v = getattr(a, k)
        need(math.isfinite(v) and v > 0, f"--{k.replace('_', '-')} = {v:g} must be a positive number")
    if a.porosity is None:
        a.porosity = POROSITY_DEFAULT[a.dim]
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
    ext = extent(args)
    if dmax > min(ext):
        raise SampleError(f"the mould {' x '.join(f'{L * 1e3:g}' for L in ext)} mm is too small for the "
                          f"largest particle ({grad[0][0]:g} mm, the top sieve of {args.gradation})")
    pmin, pmax = POROSITY_RANGE[args.dim]
    if not pmin <= args.porosity <= pmax:
        what = "disks" if args.dim == 2 else "spheres"
        raise SampleError(f"porosity {args.porosity:g} is unreachable: a dense random packing of {what} at rest "
                          f"with small overlaps needs {pmin:g} <= porosity <= {pmax:g} in {args.dim}D "
                          f"(docs/sample-generation.md)")
    lmp = find_lmp(args.lmp)
    rng = random.Random(args.seed)
    depth = args.depth
    if args.tile_z > 1:    # the packing makes one tile, periodic along z; copies of it below
        args.depth, args.periodic_z = depth / args.tile_z, True
        ext = extent(args)
        if args.depth <= 2.0 * (dmax + PAIR_SKIN):
            raise SampleError(f"--depth {depth * 1e3:g} mm / --tile-z {args.tile_z} = {args.depth * 1e3:g} mm is too "
                              f"short for a periodic tile: it must exceed twice a contact's reach, 2 x "
                              f"({grad[0][0]:g} mm, the largest particle, + {PAIR_SKIN * 1e3:g} mm skin) = "
                              f"{2e3 * (dmax + PAIR_SKIN):g} mm (use fewer tiles)")
    if args.periodic_z and args.depth <= 2.0 * (dmax + PAIR_SKIN):
        raise SampleError(f"--depth {args.depth * 1e3:g} mm is too short for a periodic slice: pair gran/vepd needs "
                          f"a periodic length above twice a contact's reach, 2 x ({grad[0][0]:g} mm, the largest "
                          f"particle, + {PAIR_SKIN * 1e3:g} mm skin) = {2e3 * (dmax + PAIR_SKIN):g} mm, so that no "
                          f"sphere touches two images of another")
    bands, rr, disks, replaced = make_sizes(grad, args, rng)
    diams = [d for d, _ in disks]
    types = [bands[ib]["type"] for _, ib in disks]
    # ---- random start at reduced size
    lam = args.lam0
    pos = None
    for _ in range(8):
        pos = random_placement(diams, ext, lam, rng, periodic=2 if args.periodic_z else None)
        if pos is not None:
            break
        lam *= 0.95
    if pos is None:
        raise SampleError("the random placement found no room for the disks even at reduced size")
    # ids: sorted by position (x then y on a 1 mm raster) so that neighbours have near ids
    work = tempfile.mkdtemp(prefix="make-sample-")
    try:
        write_init(os.path.join(work, "init.data"), diams, pos, lam, types, ext)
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
    axes = ("x", "y") if args.dim == 2 else ("x", "y", "z")
    P = np.array([[float(fmt(v)) for v in a[k]] for k in axes]).T
    d = np.array([float(fmt(v)) for v in d])
    tiles = None
    if args.tile_z > 1:
        ids, ty, d, P, tiles = tile_along_z(ty, d, P, args.depth, args.tile_z)
        args.depth, args.periodic_z = depth, False
    rep = analyse(ids, ty, P, d, args, bands, grad, rr, replaced, t_pack)
    if tiles:
        rep["tiles"] = tiles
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
    zmin = MIN_COORDINATION[args.dim]
    if rep["mean_coordination_with_walls"] < zmin:
        raise SampleError(
            f"porosity {args.porosity:g} is unreachable as a packing at rest: the "
            f"{'disks' if args.dim == 2 else 'spheres'} hardly touch (mean "
            f"coordination {rep['mean_coordination_with_walls']:.2f} < {zmin:g}; report: {base}.report.txt; "
            f"no data file written)")
    write_data(args.out, ids, ty, d, P, args, rep)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except SampleError as e:
        print(f"make_sample.py: error: {e}", file=sys.stderr)
        sys.exit(1)
