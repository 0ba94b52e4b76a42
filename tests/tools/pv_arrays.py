"""Under pvpython: read .pvd time series and their .vtp files with ParaView's own readers
(PVDReader for the time values, XMLPolyDataReader for every file) and write what they
hold to a JSON file: per .pvd its TimestepValues, per data set its points, its cells
(verts, lines, polys as lists of point indices) and every point, cell and field array.
  pvpython pv_arrays.py OUT.json A.pvd [B.pvd ...]"""

import json
import os
import sys
import xml.etree.ElementTree as ET

from paraview import servermanager as sm
from paraview import simple as pv
from vtkmodules.util.numpy_support import vtk_to_numpy


def cell_lists(cells):
    if cells is None or cells.GetNumberOfCells() == 0:
        return []
    offsets = vtk_to_numpy(cells.GetOffsetsArray()).tolist()
    conn = vtk_to_numpy(cells.GetConnectivityArray()).tolist()
    return [conn[a:b] for a, b in zip(offsets, offsets[1:])]


def arrays(data):
    return {data.GetArrayName(k): vtk_to_numpy(data.GetAbstractArray(k)).tolist()
            for k in range(data.GetNumberOfArrays())}


def read(path):
    reader = pv.XMLPolyDataReader(FileName=[path])
    reader.UpdatePipeline()
    d = sm.Fetch(reader)
    pts = d.GetPoints()
    out = {"points": vtk_to_numpy(pts.GetData()).tolist() if pts is not None else [],
           "verts": cell_lists(d.GetVerts()), "lines": cell_lists(d.GetLines()),
           "polys": cell_lists(d.GetPolys()),
           "point": arrays(d.GetPointData()), "cell": arrays(d.GetCellData()),
           "field": arrays(d.GetFieldData())}
    pv.Delete(reader)
    return out


def main():
    out = {}
    for pvd in sys.argv[2:]:
        series = pv.PVDReader(FileName=pvd)
        files = [os.path.join(os.path.dirname(pvd), e.get("file")) for e in ET.parse(pvd).getroot().iter("DataSet")]
        times = series.TimestepValues  # a number when there is one time step
        out[os.path.basename(pvd)] = {"times": list(times) if hasattr(times, "__len__") else [times],
                                       "files": [os.path.basename(f) for f in files],
                                       "data": [read(f) for f in files]}
    with open(sys.argv[1], "w") as f:
        json.dump(out, f)


if __name__ == "__main__":
    main()
