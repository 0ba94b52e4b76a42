#!/usr/bin/python3
"""Convert the dumps of a wheel-tracking run to VTK XML PolyData for ParaView.

  dump2vtk.py PREFIX [--out DIR] [--binary] [--every K] [--dt DT] [--rig-thickness M]
                     [--atoms FILE] [--bonds FILE | --no-bonds] [--rig FILE | --no-rig] [--ovito]

Reads PREFIX.atoms.dump (dump custom: id type radius x y [z] [vx vy [vz]] and any other
columns), PREFIX.bonds.dump (dump local of compute vepd/local, optional) and PREFIX.rig.dat
(the deck's fix print of the rig, optional), as written by examples/common/wheel_tracking.in
with -var dump N.  Writes into DIR (default PREFIX_vtk/), per frame:
  particles_<step>.vtp  one point (and vertex) per disk; point arrays id, type, radius,
                        velocity, displacement (from the first frame, matched by id),
                        bonds_intact, bonds_broken, damage_ve, damage_ep, ...
  bonds_<step>.vtp      the same points; one line per contact (two point ids) with cell
                        arrays id_i, id_j, category, bonded, normal_force, shear_force,
                        damage_ve, damage_ep (, plastic_normal, plastic_shear)
  rig_<step>.vtp        the plate, the lateral walls (confined) and the wheel as
                        rectangles, cell arrays surface and force; 3D (PREFIX.rig3d.dat
                        of examples/common/wheel_tracking_3d.in): the plate and the side
                        walls as rectangles under and beside the slab, the wheel as a
                        cylinder of 48 facets whose alternate stripes turn with it (cell
                        array stripe), turned by the wheel_angle column (or z / R)
and the time series particles.pvd, bonds.pvd, rig.pvd (open these in ParaView).  With
--ovito, also rig_<step>.vtk: the same surfaces as a legacy VTK triangle mesh (cell
scalars surface, stripe), which OVITO loads beside the atoms dump (File > Load File,
rig_*.vtk, "Add to scene"; docs/viewers.md).
Arrays are text by default (every double as Python's repr: exact), base64-encoded binary
with --binary (exact too; larger for these dumps, faster to parse).
Units (units si): m, m/s, s; forces per unit thickness (N/m).  docs/viewers.md."""

import argparse
import base64
import os

import numpy as np

from asphalt_io import InputError, main as run_main, read_dump, read_rig

# dump column -> array name (the deck's names, and the raw compute columns of older dumps)
ATOM_NAMES = {
    "v_bonds_intact": "bonds_intact", "v_bonds_broken": "bonds_broken",
    "v_damage_ve": "damage_ve", "v_damage_ep": "damage_ep",
    "c_va[1]": "bonds_intact", "c_va[2]": "bonds_broken", "c_va[3]": "damage_ve", "c_va[4]": "damage_ep",
}
INT_ARRAYS = {"id", "type", "bonds_intact", "bonds_broken", "id_i", "id_j", "category", "bonded", "surface", "stripe"}
# compute vepd/local columns, in order
BOND_NAMES = ["id_i", "id_j", "category", "bonded", "normal_force", "shear_force",
              "damage_ve", "damage_ep", "plastic_normal", "plastic_shear"]
SURFACES = ("plate", "wall_left", "wall_right", "wheel")


# ---- reading -------------------------------------------------------------------------

def particle_arrays(cols, rows, path, step):
    """Points and named point arrays of one atoms frame."""
    where = {c: k for k, c in enumerate(cols)}
    for c in ("id", "type", "radius", "x", "y"):
        if c not in where:
            raise InputError(f"{path}: step {step}: no column '{c}' (columns: {' '.join(cols)})")
    col = lambda c: rows[:, where[c]] if c in where else np.zeros(len(rows))  # noqa: E731
    points = np.column_stack([col("x"), col("y"), col("z")])
    arrays = {"id": col("id"), "type": col("type"), "radius": col("radius")}
    if "vx" in where and "vy" in where:
        arrays["velocity"] = np.column_stack([col("vx"), col("vy"), col("vz")])
    done = {"id", "type", "radius", "x", "y", "z", "vx", "vy", "vz"}
    for c in cols:
        if c not in done:
            name = ATOM_NAMES.get(c, c.replace("[", "_").replace("]", ""))
            arrays[name] = col(c)
    ids = arrays["id"].astype(np.int64)
    if len(np.unique(ids)) != len(ids):
        raise InputError(f"{path}: step {step}: an atom id appears twice")
    return points, arrays


# ---- writing -------------------------------------------------------------------------

def data_array(name, values, ascii_, ncomp=1):
    a = np.asarray(values)
    if name in INT_ARRAYS or a.dtype.kind in "iu":
        a, vtype = np.ascontiguousarray(a, dtype="<i8"), "Int64"
    else:
        a, vtype = np.ascontiguousarray(a, dtype="<f8"), "Float64"
    attrs = f'type="{vtype}" Name="{name}" NumberOfComponents="{ncomp}"'
    if ascii_:
        text = " ".join(repr(v) for v in a.ravel().tolist())
        return f'<DataArray {attrs} format="ascii">{text}</DataArray>'
    raw = a.tobytes()
    text = base64.b64encode(np.uint64(len(raw)).astype("<u8").tobytes() + raw).decode()
    return f'<DataArray {attrs} format="binary">{text}</DataArray>'


def block(tag, arrays, ascii_):
    out = [f"<{tag}>"]
    for name, a in arrays.items():
        a = np.asarray(a)
        out.append(data_array(name, a, ascii_, a.shape[1] if a.ndim == 2 else 1))
    out.append(f"</{tag}>")
    return "\n".join(out)


def cells(tag, conn, offsets, ascii_):
    return block(tag, {"connectivity": np.asarray(conn, dtype=np.int64),
                       "offsets": np.asarray(offsets, dtype=np.int64)}, ascii_)


def write_polydata(path, points, ascii_, point_data=None, cell_data=None, field_data=None,
                   verts=None, lines=None, polys=None):
    """One VTK XML PolyData file; verts/lines/polys are (connectivity, offsets)."""
    counts = {k: (0 if v is None else len(v[1])) for k, v in (("Verts", verts), ("Lines", lines), ("Polys", polys))}
    parts = ['<?xml version="1.0"?>',
             '<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" header_type="UInt64">',
             "<PolyData>"]
    if field_data:
        parts.append(block("FieldData", field_data, ascii_).replace("<DataArray ", '<DataArray NumberOfTuples="1" '))
    parts.append(f'<Piece NumberOfPoints="{len(points)}" NumberOfVerts="{counts["Verts"]}" '
                 f'NumberOfLines="{counts["Lines"]}" NumberOfStrips="0" NumberOfPolys="{counts["Polys"]}">')
    parts.append(block("Points", {"Points": np.asarray(points, dtype=float).reshape(-1, 3)}, ascii_))
    parts.append(block("PointData", point_data or {}, ascii_))
    parts.append(block("CellData", cell_data or {}, ascii_))
    for tag, c in (("Verts", verts), ("Lines", lines), ("Polys", polys)):
        if c is not None:
            parts.append(cells(tag, c[0], c[1], ascii_))
    parts += ["</Piece>", "</PolyData>", "</VTKFile>", ""]
    with open(path, "w") as f:
        f.write("\n".join(parts))


def write_legacy_mesh(path, points, conn, offsets, cell_data):
    """One legacy ASCII VTK POLYDATA file of triangles (each polygon of conn/offsets split
    into a fan from its first corner), with integer cell scalars: for OVITO's triangle-mesh
    import, which reads legacy VTK files."""
    tris, owner, start = [], [], 0
    for k, end in enumerate(offsets):
        corners = conn[start:end]
        tris += [(corners[0], corners[j], corners[j + 1]) for j in range(1, len(corners) - 1)]
        owner += [k] * (len(corners) - 2)
        start = end
    lines = ["# vtk DataFile Version 3.0", "asphalt-dem rig (tools/dump2vtk.py --ovito)", "ASCII",
             "DATASET POLYDATA", f"POINTS {len(points)} double"]
    lines += [f"{float(x)!r} {float(y)!r} {float(z)!r}" for x, y, z in np.asarray(points, dtype=float)]
    lines.append(f"POLYGONS {len(tris)} {4 * len(tris)}")
    lines += [f"3 {a} {b} {c}" for a, b, c in tris]
    lines.append(f"CELL_DATA {len(tris)}")
    for name, values in cell_data.items():
        lines += [f"SCALARS {name} int 1", "LOOKUP_TABLE default"]
        lines += [str(int(values[k])) for k in owner]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_pvd(path, entries):
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">\n'
                "<Collection>\n")
        for t, name in entries:
            f.write(f'<DataSet timestep="{t!r}" part="0" file="{name}"/>\n')
        f.write("</Collection>\n</VTKFile>\n")


WHEEL_FACETS = 48


def rig3d_geometry(row, box):
    """3D: the plate (a rectangle at plate_y under the slab), the side walls (confined:
    rectangles at their x beside the slab) and the wheel (a cylinder along x, 48 side
    facets and two caps); box = the slab's (xlo, xhi, zlo, zhi, top) from the frame."""
    xlo, xhi, zlo, zhi, top = box
    py = row["plate_y"]
    pts, polys, surf, force, stripe = [], [], [], [], []

    def poly(corners, s, f, st=0):
        polys.append(list(range(len(pts), len(pts) + len(corners))))
        pts.extend(corners)
        surf.append(s), force.append(f), stripe.append(st)
    poly([(xlo, py, zlo), (xhi, py, zlo), (xhi, py, zhi), (xlo, py, zhi)], 0, 0.0)
    if row["confined"] == 1:
        for s, x in ((1, row["wall_left_x"]), (2, row["wall_right_x"])):
            poly([(x, py, zlo), (x, py, zhi), (x, top, zhi), (x, top, zlo)], s, 0.0)
    R, cy, cz = row["wheel_radius"], row["wheel_y"] + row["wheel_radius"], row["wheel_z"]
    x0, x1 = row["wheel_xlo"], row["wheel_xhi"]
    # the angle the wheel has turned (a free wheel's own; files before it: z / R, rolling)
    turn = row["wheel_angle"] if "wheel_angle" in row else cz / R
    # (a point at angle a from the bottom sits at z = cz + R sin a; the wheel turning by
    # +turn about x carries its bottom towards -z: the material's angles are a - turn)
    ang = [-turn + 2 * np.pi * k / WHEEL_FACETS for k in range(WHEEL_FACETS + 1)]
    ring = [(cy - R * np.cos(a), cz + R * np.sin(a)) for a in ang]
    for k in range(WHEEL_FACETS):
        (y0, z0), (y1, z1) = ring[k], ring[k + 1]
        poly([(x0, y0, z0), (x1, y0, z0), (x1, y1, z1), (x0, y1, z1)], 3, row["wheel_force"], k % 2)
    for x in (x0, x1):
        poly([(x, y, z) for y, z in ring[:-1]], 3, row["wheel_force"])
    offsets = np.cumsum([len(p) for p in polys])
    return (np.array(pts), np.concatenate([np.array(p) for p in polys]), offsets, np.array(surf),
            np.array(force), np.array(stripe))


def rig_geometry(row, top, thick):
    """Rectangles (x0, x1, y0, y1) of the plate, the walls (confined) and the wheel, with
    their surface number and the fix's force (N/m)."""
    py = row["plate_y"]
    rects = [((row["plate_xlo"], row["plate_xhi"], py - thick, py), 0, row["plate"])]
    if row["confined"] == 1:
        rects.append(((row["wall_left_x"] - thick, row["wall_left_x"], py - thick, top), 1, row["wall_left"]))
        rects.append(((row["wall_right_x"], row["wall_right_x"] + thick, py - thick, top), 2, row["wall_right"]))
    wy = row["wheel_y"]
    rects.append(((row["wheel_xlo"], row["wheel_xhi"], wy, wy + row["wheel_height"]), 3, row["wheel_force"]))
    pts = [(x, y, 0.0) for (x0, x1, y0, y1), _, _ in rects for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1))]
    return (np.array(pts), np.arange(len(pts)), 4 * np.arange(1, len(rects) + 1),
            np.array([s for _, s, _ in rects]), np.array([f for _, _, f in rects]))


# ---- conversion ----------------------------------------------------------------------

class BondFrames:
    """The frames of the bonds dump, taken in step order as the atoms frames ask for them."""

    def __init__(self, path):
        self.path, self.frames, self.frame = path, read_dump(path), None

    def at(self, step):
        while self.frame is None or self.frame[0] < step:
            self.frame = next(self.frames, None)
            if self.frame is None:
                raise InputError(f"{self.path}: no frame at step {step} (the atoms dump has one)")
        if self.frame[0] != step:
            raise InputError(f"{self.path}: no frame at step {step} (next: step {self.frame[0]})")
        cols, rows = self.frame[2], self.frame[3]
        if len(cols) < 6:
            raise InputError(f"{self.path}: step {step}: {len(cols)} columns, expected those of compute "
                             "vepd/local (id_i id_j category bonded normal_force shear_force ...)")
        return rows


def bond_lines(rows, ids, where, step):
    """Point-index pairs of the contacts (rows of the bonds dump) and their cell arrays."""
    index = {i: j for j, i in enumerate(ids.tolist())}
    pair_ids = rows[:, :2].astype(np.int64).ravel().tolist()
    unknown = [i for i in pair_ids if i not in index]
    if unknown:
        raise InputError(f"{where}: step {step}: atom id {unknown[0]} is not in the atoms dump")
    conn = np.array([index[i] for i in pair_ids], dtype=np.int64)
    cell = {BOND_NAMES[c] if c < len(BOND_NAMES) else f"column_{c + 1}": rows[:, c] for c in range(rows.shape[1])}
    return conn, cell


def frame_time(time, step, rig, a):
    """The frame's time: the dump's ITEM: TIME, else the rig file's, else --dt x step, else the step."""
    if time is not None:
        return time, None
    if rig and step in rig:
        return rig[step]["time"], None
    if a.dt:
        return step * a.dt, None
    return float(step), "no time in the dump or rig file: the .pvd times are step numbers (--dt)"


def convert(a):
    if not os.path.isfile(a.atoms):
        raise InputError(f"{a.atoms}: no such file (run the deck with -var dump N)")
    atoms = read_dump(a.atoms)
    bonds = BondFrames(a.bonds) if a.bonds else None
    rig = read_rig(a.rig, a.three) if a.rig else None
    top = max(r["wheel_y"] + r["wheel_height"] for r in rig.values()) if rig and not a.three else None
    os.makedirs(a.out, exist_ok=True)
    series = {"particles": [], "bonds": [], "rig": []}
    ref, note = None, None

    def write(kind, step, time, points, **data):
        name = f"{kind}_{step:010d}.vtp"
        write_polydata(os.path.join(a.out, name), points, a.ascii, **data)
        series[kind].append((time, name))

    for k, (step, time, cols, rows) in enumerate(atoms):
        points, arrays = particle_arrays(cols, rows, a.atoms, step)
        ids = arrays["id"].astype(np.int64)
        if ref is None:
            ref = dict(zip(ids.tolist(), points))
        if k % a.every:
            continue
        time, note = frame_time(time, step, rig, a)
        arrays["displacement"] = np.array([p - ref[i] if i in ref else (np.nan,) * 3
                                           for i, p in zip(ids.tolist(), points)])
        field = {"TimeValue": [time], "step": np.array([step], dtype=np.int64)}
        n = len(points)
        write("particles", step, time, points, point_data=arrays, field_data=field,
              verts=(np.arange(n), np.arange(1, n + 1)))
        if bonds:
            conn, cell = bond_lines(bonds.at(step), ids, a.bonds, step)
            write("bonds", step, time, points, point_data={"id": ids}, cell_data=cell, field_data=field,
                  lines=(conn, 2 * np.arange(1, len(conn) // 2 + 1)))
        if rig:
            if step not in rig:
                raise InputError(f"{a.rig}: no row for step {step} (the atoms dump has a frame there)")
            row = rig[step]
            if a.three:
                r = arrays["radius"]
                box = ((points[:, 0] - r).min(), (points[:, 0] + r).max(), (points[:, 2] - r).min(),
                       (points[:, 2] + r).max(), (points[:, 1] + r).max())
                pts, conn, offs, surf, force, stripe = rig3d_geometry(row, box)
                write("rig", step, time, pts, cell_data={"surface": surf, "force": force, "stripe": stripe},
                      field_data=dict(field, wheel_z=[row["wheel_z"]]), polys=(conn, offs))
                if a.ovito:
                    write_legacy_mesh(os.path.join(a.out, f"rig_{step:010d}.vtk"), pts, conn, offs,
                                      {"surface": surf, "stripe": stripe})
                continue
            pts, conn, offs, surf, force = rig_geometry(row, top, a.rig_thickness)
            extra = {k: [row[k]] for k in ("rut_full", "rut_contact") if k in row}
            write("rig", step, time, pts, cell_data={"surface": surf, "force": force},
                  field_data=dict(field, **extra), polys=(conn, offs))
            if a.ovito:
                write_legacy_mesh(os.path.join(a.out, f"rig_{step:010d}.vtk"), pts, conn, offs, {"surface": surf})
    if not series["particles"]:
        raise InputError(f"{a.atoms}: no frames")
    for kind, entries in series.items():
        if entries:
            write_pvd(os.path.join(a.out, kind + ".pvd"), entries)
    return series, note


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("prefix", help="the run's prefix (-var prefix): reads PREFIX.atoms.dump, ...")
    p.add_argument("--atoms", help="atoms dump (default PREFIX.atoms.dump)")
    p.add_argument("--bonds", help="bonds dump (default PREFIX.bonds.dump if it exists)")
    p.add_argument("--rig", help="rig file (default PREFIX.rig.dat, or the 3D decks' PREFIX.rig3d.dat, if it exists)")
    p.add_argument("--no-bonds", action="store_true", help="do not convert the bonds")
    p.add_argument("--no-rig", action="store_true", help="do not draw the rig")
    p.add_argument("--out", help="output folder (default PREFIX_vtk)")
    p.add_argument("--binary", action="store_true", help="base64-encoded binary arrays instead of text")
    p.add_argument("--every", type=int, default=1, help="convert every K-th frame (default 1)")
    p.add_argument("--dt", type=float, help="time step, if neither the dump nor the rig file has the time")
    p.add_argument("--rig-thickness", type=float, default=0.002,
                   help="drawn thickness of the plate and the walls (m, default 0.002)")
    p.add_argument("--ovito", action="store_true",
                   help="also write the rig as legacy VTK triangle meshes rig_<step>.vtk, for OVITO")
    a = p.parse_args(argv)
    if a.every < 1:
        p.error("--every must be >= 1")
    a.atoms = a.atoms or a.prefix + ".atoms.dump"
    if a.no_bonds:
        a.bonds = None
    elif a.bonds is None and os.path.isfile(a.prefix + ".bonds.dump"):
        a.bonds = a.prefix + ".bonds.dump"
    if a.no_rig:
        a.rig = None
    elif a.rig is None and os.path.isfile(a.prefix + ".rig.dat"):
        a.rig = a.prefix + ".rig.dat"
    elif a.rig is None and os.path.isfile(a.prefix + ".rig3d.dat"):
        a.rig = a.prefix + ".rig3d.dat"
    a.three = bool(a.rig) and a.rig.endswith(".rig3d.dat")
    a.ascii = not a.binary
    a.out = a.out or a.prefix + "_vtk"
    series, note = convert(a)
    n = len(series["particles"])
    print(f"dump2vtk.py: {n} frames -> {a.out}/ "
          + ", ".join(f"{k}.pvd" for k, v in series.items() if v)
          + ("" if a.bonds else " (no bonds dump)") + ("" if a.rig else " (no rig file)"))
    if note:
        print(f"dump2vtk.py: {note}")


if __name__ == "__main__":
    run_main(main)
