"""Reading a run folder back: the .pvd's frames (time and point arrays) and timeseries.csv.

Debian's python3-vtk9 only imports under /usr/bin/python3.
"""
import csv
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

FLUID = 0  # the `kind` array's code for fluid particles (io/vtu_writer)


class Frame:
    """One output frame: time (s) and point arrays by name; positions in `x` (N x 3)."""

    def __init__(self, time_s, path):
        self.time = time_s
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(str(path))
        reader.Update()
        grid = reader.GetOutput()
        self.x = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
        data = grid.GetPointData()
        self.arrays = {data.GetArrayName(k): vtk_to_numpy(data.GetArray(k)) for k in range(data.GetNumberOfArrays())}

    def fluid(self):
        """Mask of the fluid particles."""
        return self.arrays["kind"] == FLUID


def frames(run_dir):
    """Every frame of the run's single .pvd, in time order."""
    run_dir = Path(run_dir)
    pvds = sorted(run_dir.glob("*.pvd"))
    if len(pvds) != 1:
        raise RuntimeError(f"{run_dir}: expected one .pvd, found {len(pvds)}")
    root = ET.parse(pvds[0]).getroot()
    out = []
    for ds in root.find("Collection"):
        out.append((float(ds.get("timestep")), run_dir / ds.get("file")))
    return [Frame(t, p) for t, p in sorted(out)]


def timeseries(run_dir):
    """timeseries.csv as a dict of numpy columns."""
    with open(Path(run_dir) / "timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
