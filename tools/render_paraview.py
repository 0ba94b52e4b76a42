"""Render one frame of a converted run (tools/dump2vtk.py) with ParaView to a PNG: the
disks at their true size coloured by one of their arrays, the contacts as lines, the
rig (plate, walls, wheel) in grey, a colour bar with the quantity and its unit, and a
title with the time and the rut depth.  Runs under pvpython; Debian's ParaView needs an
X server, so without a display use xvfb-run, with -noreset (a server that resets between
connections makes ParaView abort now and then: docs/viewers.md, X connections):

  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython tools/render_paraview.py DIR
      [--color damage_ve] [--frame -1] [--png DIR/<color>.png] [--title TEXT] [--no-bonds]
      [--size 1600 800] [--range MIN MAX]

DIR is dump2vtk.py's output folder (particles.pvd, bonds.pvd, rig.pvd).  --color: any
point array of particles_*.vtp; those below get a label and a unit (docs/viewers.md).
A 3D run (the particles spread in z) is drawn in perspective from above the slab's
corner: the spheres shaded, the plate, the side walls and the wheel in grey, the wheel's
stripes (which turn with it) in two greys."""

import argparse
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np

# point array -> (colour-bar title, factor from the file's SI value, component)
LABELS = {
    "damage_ve": ("viscoelastic damage: largest D_ve of the disk's bonds (-)", 1.0, None),
    "damage_ep": ("elastoplastic damage: largest D_ep of the disk's bonds (-)", 1.0, None),
    "displacement": ("displacement since the first frame (mm)", 1000.0, "Magnitude"),
    "velocity": ("speed (mm/s)", 1000.0, "Magnitude"),
    "radius": ("radius (mm)", 1000.0, None),
    "bonds_intact": ("intact bonds of the disk (count)", 1.0, None),
    "bonds_broken": ("broken bonds of the disk (count)", 1.0, None),
    "type": ("atom type (1 aggregate, 2 mastic)", 1.0, None),
}


def frames(pvd):
    """(time, file) of a .pvd collection."""
    if not os.path.isfile(pvd):
        sys.exit(f"render_paraview.py: {pvd}: no such file (run tools/dump2vtk.py first)")
    root = ET.parse(pvd).getroot()
    return [(float(d.get("timestep")), os.path.join(os.path.dirname(pvd), d.get("file")))
            for d in root.iter("DataSet")]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("dir", help="dump2vtk.py's output folder")
    p.add_argument("--color", default="damage_ve", help="point array to colour the disks by")
    p.add_argument("--frame", type=int, default=-1, help="frame index (default: the last)")
    p.add_argument("--png", help="output PNG (default DIR/<color>.png)")
    p.add_argument("--title", default="", help="first title line (the time and rut depth follow)")
    p.add_argument("--no-bonds", action="store_true", help="do not draw the contacts")
    p.add_argument("--size", type=int, nargs=2, default=[1600, 800], metavar=("W", "H"))
    p.add_argument("--range", type=float, nargs=2, metavar=("MIN", "MAX"),
                   help="colour range (in the colour bar's unit; default: the frame's range)")
    a = p.parse_args()
    if a.png and not os.path.isdir(os.path.dirname(os.path.abspath(a.png))):
        sys.exit(f"render_paraview.py: --png {a.png}: the output folder {os.path.dirname(os.path.abspath(a.png))} "
                 "does not exist")

    parts = {k: frames(os.path.join(a.dir, k + ".pvd")) if k == "particles" or
             os.path.isfile(os.path.join(a.dir, k + ".pvd")) else [] for k in ("particles", "bonds", "rig")}
    try:
        time, pfile = parts["particles"][a.frame]
    except IndexError:
        sys.exit(f"render_paraview.py: frame {a.frame}: {a.dir}/particles.pvd has {len(parts['particles'])}")
    index = parts["particles"].index((time, pfile))
    other = {k: v[index][1] for k, v in parts.items() if k != "particles" and len(v) == len(parts["particles"])}

    from paraview import simple as pv  # noqa: E402  (pvpython only)
    from paraview import servermanager as sm

    disks = pv.XMLPolyDataReader(FileName=[pfile])
    disks.UpdatePipeline()
    data = sm.Fetch(disks)
    arr = data.GetPointData().GetArray(a.color)
    if arr is None:
        names = [data.GetPointData().GetArrayName(k) for k in range(data.GetPointData().GetNumberOfArrays())]
        sys.exit(f"render_paraview.py: no point array '{a.color}' in {pfile} (arrays: {' '.join(names)})")
    label, factor, comp = LABELS.get(a.color, (a.color, 1.0, None))
    view = pv.CreateView("RenderView")  # the X server is needed from here on
    view.ViewSize = a.size
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    source, name = disks, a.color
    if factor != 1.0 or (comp is None and arr.GetNumberOfComponents() > 1):
        expr = f"mag({a.color})" if arr.GetNumberOfComponents() > 1 else a.color
        name = a.color + "_shown"
        source = pv.Calculator(Input=disks, AttributeType="Point Data", ResultArrayName=name,
                               Function=f"{factor!r}*{expr}")
    from vtkmodules.util.numpy_support import vtk_to_numpy
    xyz = vtk_to_numpy(data.GetPoints().GetData())
    three = float(xyz[:, 2].max() - xyz[:, 2].min()) > 0.0
    rep = pv.Show(source, view)
    rep.SetRepresentationType("Point Gaussian")
    rep.ShaderPreset = "Sphere" if three else "Plain circle"
    rep.ScaleByArray = 1
    rep.SetScaleArray = ["POINTS", "radius"]
    rep.UseScaleFunction = 0
    rep.GaussianRadius = 1.0
    pv.ColorBy(rep, ("POINTS", name))
    lut = pv.GetColorTransferFunction(name)
    lut.ApplyPreset("Viridis (matplotlib)", True)
    if not a.range:  # the frame's range, from 0 for the quantities that are >= 0
        source.UpdatePipeline()
        lo, hi = source.PointData[name].GetRange(-1 if arr.GetNumberOfComponents() > 1 else 0)
        a.range = (min(lo, 0.0), hi if hi > min(lo, 0.0) else min(lo, 0.0) + 1.0)
    lut.RescaleTransferFunction(*a.range)
    bar = pv.GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle = label, ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    font = max(8, round(a.size[1] / 32))  # text in proportion to the picture
    bar.TitleFontSize, bar.LabelFontSize = font, round(0.9 * font)
    bar.ScalarBarThickness = font
    bar.Orientation = "Horizontal"
    bar.WindowLocation = "Lower Center"
    bar.ScalarBarLength = 0.5
    bar.RangeLabelFormat = "%-#6.3g"
    rep.SetScalarBarVisibility(view, True)

    if "bonds" in other and not a.no_bonds:
        lines = pv.XMLPolyDataReader(FileName=[other["bonds"]])
        lrep = pv.Show(lines, view)
        lrep.ColorArrayName = ["POINTS", ""]
        lrep.AmbientColor = lrep.DiffuseColor = [0.25, 0.25, 0.25]
        lrep.LineWidth = 1.0
    rut = None
    if "rig" in other:
        rig = pv.XMLPolyDataReader(FileName=[other["rig"]])
        rig.UpdatePipeline()
        rrep = pv.Show(rig, view)
        rrep.ColorArrayName = ["POINTS", ""]
        rrep.AmbientColor = rrep.DiffuseColor = [0.6, 0.6, 0.6]
        if three and sm.Fetch(rig).GetCellData().GetArray("stripe") is not None:
            pv.ColorBy(rrep, ("CELLS", "stripe"))
            slut = pv.GetColorTransferFunction("stripe")
            slut.RGBPoints = [0.0, 0.55, 0.55, 0.55, 1.0, 0.8, 0.8, 0.8]
            rrep.SetScalarBarVisibility(view, False)
            rrep.Opacity = 0.45
        field = sm.Fetch(rig).GetFieldData().GetArray("rut_contact")
        rut = field.GetValue(0) if field is not None else None

    text = pv.Text(Text="\n".join(t for t in (a.title, f"t = {time:.4g} s" + (
        f", rut depth since the first contact {1000 * rut:.3f} mm" if rut is not None else "")) if t))
    trep = pv.Show(text, view)
    trep.Color, trep.FontSize, trep.WindowLocation = [0, 0, 0], round(1.1 * font), "Upper Center"

    r = vtk_to_numpy(data.GetPointData().GetArray("radius"))
    if three:  # perspective, from above the slab's corner (x across, y up, z along the travel)
        lo, hi = (xyz - r[:, None]).min(axis=0), (xyz + r[:, None]).max(axis=0)
        centre = 0.5 * (lo + hi)
        size = float(np.linalg.norm(hi - lo))
        pv.Render(view)
        view.CameraParallelProjection = 0
        view.CameraFocalPoint = list(centre)
        view.CameraPosition = list(centre + size * np.array([1.6, 1.2, 1.3]))
        view.CameraViewUp = [0, 1, 0]
        view.CameraViewAngle = 30
        png = a.png or os.path.join(a.dir, a.color + ".png")
        pv.SaveScreenshot(png, view, ImageResolution=a.size, TransparentBackground=0)
        print(f"render_paraview.py: {png} ({a.color}, t = {time:.6g} s, 3D)")
        return
    # frame the sample (the rig is much larger: a plate 3 sample widths wide, a 50 mm wheel)
    xy = xyz[:, :2]
    pad = 0.003  # m: the walls and the plate (2 mm thick by default) stay in the picture
    x0, x1 = (xy[:, 0] - r).min() - pad, (xy[:, 0] + r).max() + pad
    y0, y1 = (xy[:, 1] - r).min() - pad, (xy[:, 1] + r).max() + pad
    w, h = x1 - x0, y1 - y0
    # visible height: the sample, 14 % above it for the title, 20 % below for the colour bar
    height = max(h / (1.0 - 0.34), 1.1 * w * a.size[1] / a.size[0])
    centre = [0.5 * (x0 + x1), 0.5 * (y0 + y1) - 0.03 * height, 0.0]
    pv.Render(view)  # the first render resets the camera: set it after that
    view.CameraParallelProjection = 1
    view.CameraPosition = centre[:2] + [1.0]
    view.CameraFocalPoint = centre
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelScale = 0.5 * height
    png = a.png or os.path.join(a.dir, a.color + ".png")
    pv.SaveScreenshot(png, view, ImageResolution=a.size, TransparentBackground=0)
    print(f"render_paraview.py: {png} ({a.color}, t = {time:.6g} s)")


if __name__ == "__main__":
    main()
