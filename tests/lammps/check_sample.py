"""Tests of the 2D sample generator tools/make_sample.py (docs/sample-generation.md).

Each case runs the generator on a small 60 x 30 mm sample (about 265 disks, ~2 s) with
our lmp for the packing step and checks the data file itself (recomputed here, not
taken from the report) and the report:
  properties   gradation within 0.5 %-points per sieve, porosity 0.12 +- 0.005
               (nominal and without the overlap lenses), aggregate-aggregate and wall
               overlaps < 2 % of the radius, every overlap < 20 % of the smaller radius,
               types by the size rule, box = mould, report = recomputation
  masses       read_data of the file by our lmp gives mass = rho pi r^2 per metre
  determinism  the same seed gives a byte-identical file, another seed another one
  error_*      each rejected input exits non-zero with its message
  3d_*         the same for a 3D slab of spheres (--dim 3), 20 x 15 x 20 mm at porosity
               0.35 (about 430 spheres, ~5 s; a mould this small is dominated by its walls,
               so it packs less densely than the 3D default 0.31 allows in the demo slab)
"""

import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

import asphalt_io
import lmptest

ROOT = os.path.abspath(os.path.join(lmptest.HERE, "..", ".."))
TOOL = os.path.join(ROOT, "tools", "make_sample.py")
PY = sys.executable
W, H = 0.06, 0.03
RHO = 2650.0
GRAD = [(13.2, 100.0), (9.5, 95.0), (6.7, 80.0), (4.75, 66.0), (2.36, 47.0)]
TOL_GRADATION = 0.5         # %-points per sieve
TOL_POROSITY = 0.005
MAX_LOCKED = 0.02           # aggregate-aggregate and wall overlap / radius
MAX_ALL = 0.20              # any overlap / smaller radius


def generate(args, work, name, *extra, check=True):
    out = os.path.join(work, name)
    cmd = [PY, TOOL, "--width", str(W), "--height", str(H), "--out", out, "--quiet",
           "--lmp", args.lmp] + [str(e) for e in extra]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if check and r.returncode != 0:
        sys.stdout.write(r.stdout[-3000:])
        sys.stderr.write(r.stderr[-3000:])
        raise SystemExit(f"FAILED: {' '.join(cmd)} exited {r.returncode}")
    return out, r


def read_data(path):
    """Box and atoms (id, type, diameter, density, x, y, z) of a sample (atom_style sphere)."""
    data = asphalt_io.read_data(path)
    if data.style != "sphere":
        raise SystemExit(f"FAILED: {path}: 'Atoms # sphere' expected, found style {data.style}")
    return data.box, [(int(a[0]), int(a[1]), *a[2:7]) for a in data.atoms]


def overlaps(rows):
    """Pairs (i, j, overlap / smaller radius, types) and wall overlaps / radius."""
    out = []
    n = len(rows)
    for a in range(n):
        _, ta, da, _, xa, ya, _ = rows[a]
        for b in range(a + 1, n):
            _, tb, db, _, xb, yb, _ = rows[b]
            s = 0.5 * (da + db)
            dx, dy = xb - xa, yb - ya
            if abs(dx) < s and abs(dy) < s:
                o = s - math.hypot(dx, dy)
                if o > 0:
                    out.append((a, b, o / (0.5 * min(da, db)), (min(ta, tb), max(ta, tb))))
    walls = []
    for _, t, d, _, x, y, _ in rows:
        r = 0.5 * d
        walls.append(max(r - x, x + r - W, r - y, y + r - H) / r)
    return out, walls


def properties(args, c):
    work = tempfile.mkdtemp(prefix="asphalt-sample-")
    out, _ = generate(args, work, "s1.data", "--seed", 1)
    box, rows = read_data(out)
    with open(out[:-5] + ".report.json") as f:
        rep = json.load(f)
    c.close("box x", box["x"][1], W, atol=1e-15)
    c.close("box y", box["y"][1], H, atol=1e-15)
    c.true("box starts at 0", box["x"][0] == 0 and box["y"][0] == 0)
    c.true("all z = 0", all(r[6] == 0 for r in rows))
    c.true(f"ids 1..N ({len(rows)})", [r[0] for r in rows] == list(range(1, len(rows) + 1)))
    c.true(f"a few hundred disks ({len(rows)})", 150 < len(rows) < 400)
    # types by the size rule: 1 aggregate d >= 2.2 mm, 2 mastic 2.0 <= d < 2.2 mm
    bad = [r for r in rows if not ((r[1] == 1 and r[2] >= 0.0022) or (r[1] == 2 and 0.002 <= r[2] < 0.0022))]
    c.true(f"types by size (1: d >= 2.2 mm, 2: 2.0 <= d < 2.2 mm): {len(bad)} wrong", not bad)
    c.true("no disk below 2 mm", min(r[2] for r in rows) >= 0.002)
    c.true("no disk above the top sieve 13.2 mm", max(r[2] for r in rows) < 0.0132)
    # gradation: % of the solid area (= mass in 2D) passing each sieve
    area = [math.pi * r[2] ** 2 / 4 for r in rows]
    total = sum(area)
    for s, p in GRAD:
        got = 100.0 * sum(a for a, r in zip(area, rows) if r[2] < s * 1e-3) / total
        c.close(f"% passing {s} mm", got, p, atol=TOL_GRADATION)
        rs = next(g for g in rep["gradation"] if g["sieve_mm"] == s)
        c.close(f"report % passing {s} mm", rs["achieved_pct"], got, atol=1e-6)
    # porosity
    por = 1.0 - total / (W * H)
    c.close("porosity (nominal)", por, 0.12, atol=TOL_POROSITY)
    c.true(f"porosity without the overlap lenses {rep['porosity_exact']:.4f} in [0.12, 0.13]",
           0.12 <= rep["porosity_exact"] <= 0.13)
    c.close("report porosity", rep["porosity"], por, atol=1e-9)
    # overlaps
    ov, walls = overlaps(rows)
    aa = max([o for _, _, o, t in ov if t == (1, 1)] + [0.0])
    c.true(f"aggregate-aggregate overlap {aa:.4%} < {MAX_LOCKED:.0%}", aa < MAX_LOCKED)
    c.true(f"wall overlap {max(walls):.4%} < {MAX_LOCKED:.0%}", max(walls) < MAX_LOCKED)
    mx = max(o for _, _, o, _ in ov)
    c.true(f"largest overlap {mx:.4%} < {MAX_ALL:.0%}", mx < MAX_ALL)
    c.close("report largest overlap", rep["max_overlap_rel"], mx, rtol=1e-6)
    c.close("report aggregate-aggregate overlap",
            rep["overlap_by_category"]["aggregate-aggregate"]["max_overlap_rel"], aa, rtol=1e-6, atol=1e-12)
    # connected, at rest: mean coordination, counts
    z = 2.0 * len(ov) / len(rows)
    c.close("report mean coordination", rep["mean_coordination"], z, rtol=1e-9)
    c.true(f"mean coordination {z:.3f} >= 3.5 (a jammed packing)", z >= 3.5)
    c.true("report counts", rep["counts"] == {"aggregate": sum(r[1] == 1 for r in rows),
                                              "mastic": sum(r[1] == 2 for r in rows)})
    c.true(f"report: at rest (final KE {rep['final_ke']:.3e} J/m < 1e-12)", rep["final_ke"] < 1e-12)
    with open(out[:-5] + ".report.txt") as f:
        txt = f.read()
    c.true("text report has the gradation table and the overlaps",
           "gradation" in txt and "overlap" in txt and "coordination" in txt)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def lmp_masses(args, c, work, out, dim):
    """Rows (id, type, mass, radius) of the data file as our lmp reads it (None on failure)."""
    r = lmptest.run_text(args, work, "in.mass",
                         f"units si\ndimension {dim}\natom_style sphere\natom_modify map array\n"
                         f"boundary f f {'p' if dim == 2 else 'f'}\n"
                         f"read_data {out}\ncompute p all property/atom mass radius\n"
                         f"write_dump all custom mass.dump id type mass radius modify sort id format float %.17g\n",
                         timeout=120)
    c.true(f"lmp read_data (dimension {dim}) exits 0 ({r.stderr[-300:]})", r.returncode == 0)
    if r.returncode != 0:
        return None
    return asphalt_io.last_frame(os.path.join(work, "mass.dump"), arrays=False).rows


def masses(args, c):
    work = tempfile.mkdtemp(prefix="asphalt-sample-")
    out, _ = generate(args, work, "s1.data", "--seed", 1)
    _, rows = read_data(out)
    got = lmp_masses(args, c, work, out, 2)
    if got is not None:
        worst = max(abs(m - RHO * math.pi * rad * rad) / (RHO * math.pi * rad * rad) for _, _, m, rad in got)
        c.true(f"every mass = rho pi r^2 (worst relative error {worst:.2e} < 1e-9)", worst < 1e-9)
        c.true("radius = diameter / 2", all(abs(g[3] - 0.5 * row[2]) < 1e-15 for g, row in zip(got, rows)))
        d2 = [g for g in got if g[3] < 0.00101]
        c.true("a disk close to 2 mm exists", bool(d2))
    # the 2 mm disk of the report
    with open(out[:-5] + ".report.json") as f:
        rep = json.load(f)
    c.close("report: mass of a 2 mm disk", rep["mass_2mm_disk_kg_per_m"], RHO * math.pi * 1e-6, rtol=1e-12)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def determinism(args, c):
    work = tempfile.mkdtemp(prefix="asphalt-sample-")
    a, _ = generate(args, work, "a.data", "--seed", 7)
    b, _ = generate(args, work, "b.data", "--seed", 7)
    d, _ = generate(args, work, "d.data", "--seed", 8)
    with open(a, "rb") as f1, open(b, "rb") as f2, open(d, "rb") as f3:
        ta, tb, td = f1.read(), f2.read(), f3.read()
    c.true("same seed: byte-identical data files", ta == tb)
    c.true("different seed: different data files", ta != td)
    _, ra = read_data(a)
    _, rd = read_data(d)
    same = sum(1 for p, q in zip(ra, rd) if abs(p[4] - q[4]) < 1e-4 and abs(p[5] - q[5]) < 1e-4)
    c.true(f"different seed: different positions ({same} of {len(ra)} disks within 0.1 mm)",
           same < 0.05 * len(ra))
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


SMALL_GRAD = "sieve_mm,passing_pct\n4.75,100\n3.35,70\n2.36,40\n"    # (tests/lammps/check_slice.py's)


def tiles_3d(args, c):
    """--tile-z 2: a 60 x 15 x 24 mm slab of two copies of a 12 mm tile packed periodic along
    z: the copies repeat the tile (shifted by 12 mm), every sphere lies inside the slab with
    its radius (the ones that would cross an end wall are left out and counted), the
    overlaps where the copies meet stay those of the packing, and the 3D deck runs on it."""
    work = tempfile.mkdtemp(prefix="asphalt-sample-tiles-")
    g = os.path.join(work, "small.csv")
    with open(g, "w") as f:
        f.write(SMALL_GRAD)
    W3t, H3t, D3t, L = 0.06, 0.015, 0.024, 0.012
    out = os.path.join(work, "tiled.data")
    r = subprocess.run([PY, TOOL, "--dim", "3", "--tile-z", "2", "--gradation", g, "--width", str(W3t), "--height",
                        str(H3t), "--depth", str(D3t), "--porosity", "0.35", "--seed", "2", "--out", out, "--quiet",
                        "--lmp", args.lmp], capture_output=True, text=True, timeout=300)
    c.true(f"the tiled slab is made ({r.stderr.strip()[-300:]})", r.returncode == 0)
    if r.returncode != 0:
        return
    box, rows = read_data(out)
    with open(out[:-5] + ".report.json") as f:
        rep = json.load(f)
    t = rep.get("tiles", {})
    c.true(f"the report says: 2 copies of a 12 mm tile ({t})", t.get("copies") == 2 and abs(t["tile_depth_m"] - L) < 1e-15)
    c.true(f"box z = 0..24 mm, not periodic ({box['z']})", box["z"][0] == 0 and abs(box["z"][1] - D3t) < 1e-15 and
           not rep.get("periodic_z"))
    c.true(f"spheres = 2 x the tile's - those left out ({len(rows)} = 2 x {t['spheres_per_tile']} - "
           f"{t['left_out_at_the_ends']})", len(rows) == 2 * t["spheres_per_tile"] - t["left_out_at_the_ends"] and
           0 < t["left_out_at_the_ends"] < 0.3 * t["spheres_per_tile"])
    out_of = [r_ for r_ in rows if r_[6] - 0.5 * r_[2] < 0 or r_[6] + 0.5 * r_[2] > D3t]
    c.true(f"every sphere inside the slab along z with its radius ({len(out_of)} outside)", not out_of)
    # the second copy repeats the first, 12 mm further along z (where both were kept)
    key = {(round(x, 9), round(y, 9), round(d, 12)): z for _, _, d, _, x, y, z in rows}
    first = [(x, y, z, d) for _, _, d, _, x, y, z in rows if z < L and z + L + 0.5 * d <= D3t]
    same = sum(1 for x, y, z, d in first if abs(key.get((round(x, 9), round(y, 9), round(d, 12)), -1) - (z + L)) < 1e-9)
    c.true(f"the second copy is the first shifted by 12 mm ({same} of {len(first)} found)",
           len(first) > 100 and same == len(first))
    c.true(f"overlaps where the copies meet as in the packing: max {rep['max_overlap_rel']:.3%} < {MAX_ALL:.0%}, "
           f"aggregate-aggregate {rep['overlap_by_category']['aggregate-aggregate']['max_overlap_rel']:.3%} < 2 %",
           rep["max_overlap_rel"] < MAX_ALL and rep["overlap_by_category"]["aggregate-aggregate"]["max_overlap_rel"] < 0.02)
    with open(out[:-5] + ".report.txt") as f:
        txt = f.read()
    c.true("the text report says it is tiled", "tiled: 2 copies along z of a tile 12 mm long" in txt)
    deck = os.path.join(ROOT, "examples", "confined_3d")
    r = subprocess.run([*lmptest.shlex.split(args.lmp), "-in", "in.confined_3d", "-var", "sample", out, "-var", "time",
                        "0.003", "-var", "travel", "0.008", "-var", "width", "0.01", "-var", "every", "100", "-var",
                        "prefix", os.path.join(work, "run"), "-log", "none", "-screen", "none", "-nocite"],
                       cwd=deck, capture_output=True, text=True, timeout=600)
    c.true(f"the 3D deck takes it (the rig's start checks at the end walls pass; exit {r.returncode})",
           r.returncode == 0 and os.path.exists(os.path.join(work, "run.rut3d.dat")))
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


def _error(args, c, extra, message, grad_text=None):
    work = tempfile.mkdtemp(prefix="asphalt-sample-")
    extra = list(extra)
    if grad_text is not None:
        g = os.path.join(work, "grad.csv")
        with open(g, "w") as f:
            f.write(grad_text)
        extra += ["--gradation", g]
    out, r = generate(args, work, "e.data", *extra, check=False)
    c.true(f"exit status non-zero (got {r.returncode})", r.returncode != 0)
    c.true(f"message '{message}' in stderr: {r.stderr.strip()[-400:]!r}", message in r.stderr)
    c.true("no data file written", not os.path.exists(out))
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


# ---- 3D (--dim 3): a slab of spheres, x across the travel and y up (as in 2D), z along it
W3, D3, H3, POR3 = 0.02, 0.02, 0.015, 0.35


def generate3d(args, work, name, *extra):
    out = os.path.join(work, name)
    cmd = [PY, TOOL, "--dim", "3", "--width", str(W3), "--height", str(H3), "--depth", str(D3),
           "--porosity", str(POR3), "--out", out, "--quiet", "--lmp", args.lmp] + [str(e) for e in extra]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        sys.stdout.write(r.stdout[-3000:])
        sys.stderr.write(r.stderr[-3000:])
        raise SystemExit(f"FAILED: {' '.join(cmd)} exited {r.returncode}")
    return out


def overlaps3d(rows):
    """Pairs (overlap / smaller radius, types) and wall overlaps / radius of spheres."""
    out = []
    for a in range(len(rows)):
        _, ta, da, _, xa, ya, za = rows[a]
        for b in range(a + 1, len(rows)):
            _, tb, db, _, xb, yb, zb = rows[b]
            s = 0.5 * (da + db)
            dx, dy, dz = xb - xa, yb - ya, zb - za
            if abs(dx) < s and abs(dy) < s and abs(dz) < s:
                o = s - math.sqrt(dx * dx + dy * dy + dz * dz)
                if o > 0:
                    out.append((o / (0.5 * min(da, db)), (min(ta, tb), max(ta, tb)), (xb - xa, yb - ya, zb - za)))
    walls = [max(0.5 * d - x, x + 0.5 * d - W3, 0.5 * d - y, y + 0.5 * d - H3, 0.5 * d - z, z + 0.5 * d - D3)
             / (0.5 * d) for _, _, d, _, x, y, z in rows]
    return out, walls


def properties_3d(args, c):
    work = tempfile.mkdtemp(prefix="asphalt-sample3d-")
    out = generate3d(args, work, "s1.data", "--seed", 1)
    box, rows = read_data(out)
    with open(out[:-5] + ".report.json") as f:
        rep = json.load(f)
    for k, L in (("x", W3), ("y", H3), ("z", D3)):
        c.true(f"box {k} = 0..{L}", box[k][0] == 0 and abs(box[k][1] - L) < 1e-15)
    c.true("every sphere inside the slab in z (not a 2D file)",
           all(0 < r[6] < D3 for r in rows) and len({round(r[6], 6) for r in rows}) > 50)
    c.true(f"ids 1..N ({len(rows)})", [r[0] for r in rows] == list(range(1, len(rows) + 1)))
    c.true(f"a few hundred spheres ({len(rows)})", 300 < len(rows) < 600)
    bad = [r for r in rows if not ((r[1] == 1 and r[2] >= 0.0022) or (r[1] == 2 and 0.002 <= r[2] < 0.0022))]
    c.true(f"types by size (1: d >= 2.2 mm, 2: 2.0 <= d < 2.2 mm): {len(bad)} wrong", not bad)
    c.true("density column = the real density (mass rho 4/3 pi r^3)", all(r[3] == RHO for r in rows))
    # gradation by volume (= mass); the 9.5-13.2 mm band cannot hold one sphere in this slab
    # (its 5 % is carried to the band below), so the sieves from 6.7 mm down are exact
    vol = [math.pi * r[2] ** 3 / 6 for r in rows]
    total = sum(vol)
    for s, p in GRAD:
        got = 100.0 * sum(v for v, r in zip(vol, rows) if r[2] < s * 1e-3) / total
        rs = next(g for g in rep["gradation"] if g["sieve_mm"] == s)
        c.close(f"report % passing {s} mm", rs["achieved_pct"], got, atol=1e-6)
        if s <= 6.7:
            c.close(f"% passing {s} mm (by volume)", got, p, atol=TOL_GRADATION)
    por = 1.0 - total / (W3 * D3 * H3)
    c.close("porosity by volume (nominal)", por, POR3, atol=TOL_POROSITY)
    c.close("report porosity", rep["porosity"], por, atol=1e-9)
    c.true(f"porosity without the overlap lenses {rep['porosity_exact']:.4f} a little above the nominal",
           por <= rep["porosity_exact"] <= por + 0.02)
    ov, walls = overlaps3d(rows)
    aa = max([o for o, t, _ in ov if t == (1, 1)] + [0.0])
    c.true(f"aggregate-aggregate overlap {aa:.4%} < {MAX_LOCKED:.0%}", aa < MAX_LOCKED)
    c.true(f"wall overlap {max(walls):.4%} < {MAX_LOCKED:.0%}", max(walls) < MAX_LOCKED)
    mx = max(o for o, _, _ in ov)
    c.true(f"largest overlap {mx:.4%} < {MAX_ALL:.0%}", mx < MAX_ALL)
    c.close("report largest overlap", rep["max_overlap_rel"], mx, rtol=1e-6)
    z = 2.0 * len(ov) / len(rows)
    c.close("report mean coordination", rep["mean_coordination"], z, rtol=1e-9)
    c.true(f"mean coordination {z:.3f} >= 4.5 (a jammed 3D packing)", z >= 4.5)
    # isotropic: the contact directions' second moment near I/3 (no preferred axis)
    m = [[sum(v[i] * v[j] / (v[0] ** 2 + v[1] ** 2 + v[2] ** 2) for _, _, v in ov) / len(ov) for j in range(3)]
         for i in range(3)]
    c.true(f"isotropic contact fabric: <n_k n_k> = {[round(m[k][k], 3) for k in range(3)]} within 0.1 of 1/3",
           all(abs(m[k][k] - 1.0 / 3.0) < 0.1 for k in range(3)))
    c.true(f"report fabric anisotropy {rep['fabric_anisotropy']:.3f} < 0.2", rep["fabric_anisotropy"] < 0.2)
    c.true(f"report: at rest (final KE {rep['final_ke']:.3e} J < 1e-12)", rep["final_ke"] < 1e-12)
    c.close("report: mass of a 2 mm sphere", rep["mass_2mm_sphere_kg"], RHO * 4 / 3 * math.pi * 1e-9, rtol=1e-12)
    with open(out[:-5] + ".report.txt") as f:
        txt = f.read()
    c.true("text report says 3D slab and spheres", "3D slab" in txt and "spheres:" in txt)
    # masses as LAMMPS reads them, and the same seed byte-identical
    got = lmp_masses(args, c, work, out, 3)
    if got is not None:
        worst = max(abs(mm - RHO * 4 / 3 * math.pi * rad ** 3) / (RHO * 4 / 3 * math.pi * rad ** 3)
                    for _, _, mm, rad in got)
        c.true(f"every mass = rho 4/3 pi r^3 (worst relative error {worst:.2e} < 1e-9)", worst < 1e-9)
    # the bonds gran/vepd makes in 3D at its first run = the report's count
    r = lmptest.run_text(args, work, "in.bonds",
                         f"units si\ndimension 3\natom_style sphere\natom_modify map array\nboundary f f f\n"
                         f"comm_modify vel yes\nnewton off\nread_data {out}\nneighbor 0.0005 bin\n"
                         f"pair_style gran/vepd\npair_coeff * * {os.path.join(ROOT, 'potentials', 'AC10.vepd')} "
                         f"aggregate mastic\ncompute bonds all vepd/bonds\nfix integ all nve/sphere\ntimestep 1e-7\n"
                         f"thermo_style custom step c_bonds[16]\nrun 0\nprint \"BONDS $(c_bonds[16])\"\n",
                         timeout=120)
    made = [l.split()[1] for l in r.stdout.splitlines() if l.startswith("BONDS ")]
    c.true(f"gran/vepd bonds the 3D slab ({r.stderr[-300:]})", r.returncode == 0 and bool(made))
    if made:
        c.close("bonds gran/vepd makes = the report's count", float(made[0]), rep["bonded_pairs_gap_0.05"], atol=0)
    again = generate3d(args, work, "s1b.data", "--seed", 1)
    with open(out, "rb") as f1, open(again, "rb") as f2:
        c.true("same seed: byte-identical 3D data files", f1.read() == f2.read())
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)


CASES = {
    "3d_properties": properties_3d,
    "3d_error_depth": lambda a, c: _error(a, c, ["--dim", "3"], "--dim 3 needs --depth D"),
    "3d_error_depth_2d": lambda a, c: _error(a, c, ["--depth", "0.02"], "--depth is for --dim 3"),
    "3d_error_porosity": lambda a, c: _error(a, c, ["--dim", "3", "--depth", "0.03", "--porosity", "0.12"],
                                             "porosity 0.12 is unreachable: a dense random packing of spheres at "
                                             "rest with small overlaps needs 0.22 <= porosity <= 0.4 in 3D"),
    "3d_error_box": lambda a, c: _error(a, c, ["--dim", "3", "--depth", "0.01"],
                                        "the mould 60 x 30 x 10 mm is too small for the largest particle"),
    "3d_error_periodic": lambda a, c: _error(a, c, ["--dim", "3", "--depth", "0.02", "--periodic-z"],
                                             "--depth 20 mm is too short for a periodic slice: pair gran/vepd "
                                             "needs a periodic length above twice a contact's reach, 2 x (13.2 mm"),
    "3d_error_periodic_2d": lambda a, c: _error(a, c, ["--periodic-z"], "--periodic-z is for --dim 3"),
    "3d_tiles": tiles_3d,
    "3d_error_tiles": lambda a, c: _error(a, c, ["--dim", "3", "--depth", "0.04", "--tile-z", "2"],
                                          "--depth 40 mm / --tile-z 2 = 20 mm is too short for a periodic tile"),
    "3d_error_tiles_periodic": lambda a, c: _error(a, c, ["--dim", "3", "--depth", "0.06", "--tile-z", "2",
                                                          "--periodic-z"], "--tile-z with --periodic-z"),
    "3d_error_tiles_2d": lambda a, c: _error(a, c, ["--tile-z", "2"], "--tile-z is for --dim 3"),

    "properties": properties,
    "masses": masses,
    "determinism": determinism,
    "error_monotone": lambda a, c: _error(a, c, [], "the gradation is not monotone: 70 % passes the 4.75 mm sieve",
                                          "13.2,100\n9.5,95\n6.7,65\n4.75,70\n2.36,47\n"),
    "error_duplicate": lambda a, c: _error(a, c, [], "sieve 6.7 mm is listed twice",
                                           "13.2,100\n6.7,80\n6.7,70\n2.36,47\n"),
    "error_top": lambda a, c: _error(a, c, [], "the largest sieve (13.2 mm) must pass 100 %",
                                     "13.2,98\n6.7,80\n2.36,47\n"),
    "error_dmin": lambda a, c: _error(a, c, ["--dmin", "0.0025"],
                                      "sizes below the minimum: the aggregate/mastic threshold 2.2 mm must be above"),
    "error_below_threshold": lambda a, c: _error(a, c, [], "sizes below the minimum",
                                                 "2.0,100\n1.18,60\n0.6,40\n"),
    "error_porosity": lambda a, c: _error(a, c, ["--porosity", "0.04"], "porosity 0.04 is unreachable"),
    "error_porosity_packing": lambda a, c: _error(a, c, ["--porosity", "0.09"],
                                                  "porosity 0.09 is unreachable with small overlaps"),
    "error_porosity_loose": lambda a, c: _error(a, c, ["--porosity", "0.18"],
                                                "porosity 0.18 is unreachable as a packing at rest"),
    "error_box": lambda a, c: _error(a, c, ["--height", "0.012"],
                                     "the mould 60 x 12 mm is too small for the largest particle (13.2 mm"),
    "error_args": lambda a, c: _error(a, c, ["--width", "-1"], "--width = -1 must be a positive number"),
    "error_gradation_file": lambda a, c: _error(a, c, [], "expected 2 numbers", "13.2,100\n9.5,95,3\n"),
}

if __name__ == "__main__":
    args = lmptest.parse_args()
    c = lmptest.Checker(f"sample.{args.case}")
    CASES[args.case](args, c)
    c.finish()
