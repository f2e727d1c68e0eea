#!/usr/bin/python3
"""Read back every frame of a run folder the way ParaView would, and check it is usable.

Usage: /usr/bin/python3 tests/validation/read_frames.py RUN_FOLDER [--expect-energy]

The folder must hold exactly one *.pvd. Its timesteps must strictly increase, and every listed
.vtu must read with VTK's XML reader, have points, the expected point-data arrays and no
NaN/inf.
Prints one line per frame and "read_frames: OK N frames"; exits 1 on the first failure.
(Debian's python3-vtk9 only imports under /usr/bin/python3, not a pyenv python3.)
"""
import argparse
import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path


class CheckError(Exception):
    pass


def fail(message):
    print(f"read_frames: FAIL: {message}", file=sys.stderr)
    sys.exit(1)


try:
    import numpy as np
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.util.vtkConstants import VTK_STRING
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
except ImportError as e:
    fail(f"cannot import VTK/numpy ({e}); run with /usr/bin/python3 (Debian python3-vtk9)")

# name -> number of components
REQUIRED_ARRAYS = {"velocity": 3, "pressure": 1, "density": 1, "mass": 1, "kind": 1, "id": 1}


def find_pvd(folder):
    if not folder.is_dir():
        raise CheckError(f"{folder}: not a folder")
    pvds = sorted(folder.glob("*.pvd"))
    if len(pvds) != 1:
        names = ", ".join(p.name for p in pvds) or "none"
        raise CheckError(f"{folder}: expected exactly one *.pvd, found {len(pvds)} ({names})")
    return pvds[0]


def parse_pvd(pvd):
    try:
        root = ET.parse(pvd).getroot()
    except ET.ParseError as e:
        raise CheckError(f"{pvd}: not valid XML: {e}")
    if root.tag != "VTKFile" or root.get("type") != "Collection":
        raise CheckError(f"{pvd}: root is <{root.tag} type={root.get('type')!r}>, "
                         "expected <VTKFile type='Collection'>")
    collection = root.find("Collection")
    if collection is None:
        raise CheckError(f"{pvd}: no <Collection> element")
    frames = []
    for k, ds in enumerate(collection.findall("DataSet")):
        step, file = ds.get("timestep"), ds.get("file")
        if step is None or file is None:
            raise CheckError(f"{pvd}: DataSet {k} lacks a timestep or file attribute")
        try:
            t = float(step)
        except ValueError:
            raise CheckError(f"{pvd}: DataSet {k} ({file}): timestep {step!r} is not a number")
        if not math.isfinite(t):
            raise CheckError(f"{pvd}: DataSet {k} ({file}): timestep {step!r} is not finite")
        if frames and not t > frames[-1][0]:
            raise CheckError(f"{pvd}: DataSet {k} ({file}): timestep {step} does not increase "
                             f"(previous {frames[-1][0]!r})")
        frames.append((t, file))
    if not frames:
        raise CheckError(f"{pvd}: the collection lists no frames")
    return frames


def read_vtu(path):
    """Reads one .vtu; VTK reports problems through ErrorEvent rather than exceptions."""
    if not path.is_file():
        raise CheckError(f"{path}: listed in the .pvd but does not exist")
    errors = []

    @calldata_type(VTK_STRING)
    def on_error(obj, event, message):
        # Drop VTK's "ERROR: In <source>, line N\n<Class> (0x...): " prefix.
        text = str(message)
        errors.append(text.split("): ", 1)[-1].strip().splitlines()[0] if text.strip() else "?")

    reader = vtkXMLUnstructuredGridReader()
    reader.AddObserver("ErrorEvent", on_error)
    reader.GetExecutive().AddObserver("ErrorEvent", on_error)
    if not reader.CanReadFile(str(path)):
        raise CheckError(f"{path}: not a VTK XML unstructured grid")
    reader.SetFileName(str(path))
    reader.Update()
    if errors or reader.GetErrorCode() != 0:
        detail = "; ".join(errors) if errors else f"error code {reader.GetErrorCode()}"
        raise CheckError(f"{path}: VTK could not read it: {detail}")
    return reader.GetOutput()


def check_frame(path, grid, t, expect_energy):
    n = grid.GetNumberOfPoints()
    if n <= 0:
        raise CheckError(f"{path}: has no points")
    points = vtk_to_numpy(grid.GetPoints().GetData())
    if not np.isfinite(points).all():
        raise CheckError(f"{path}: positions contain NaN or inf")

    required = dict(REQUIRED_ARRAYS)
    if expect_energy:
        required["energy"] = 1
    pd = grid.GetPointData()
    values = {}
    for name, comps in required.items():
        arr = pd.GetArray(name)
        if arr is None:
            present = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]
            raise CheckError(f"{path}: point-data array {name!r} missing (has {present})")
        if arr.GetNumberOfComponents() != comps:
            raise CheckError(f"{path}: {name!r} has {arr.GetNumberOfComponents()} components, "
                             f"expected {comps}")
        if arr.GetNumberOfTuples() != n:
            raise CheckError(f"{path}: {name!r} has {arr.GetNumberOfTuples()} values for {n} points")
        a = vtk_to_numpy(arr)
        if np.issubdtype(a.dtype, np.floating) and not np.isfinite(a).all():
            bad = int(np.flatnonzero(~np.isfinite(a).reshape(n, -1).all(axis=1))[0])
            raise CheckError(f"{path}: {name!r} has NaN or inf (first at point {bad})")
        values[name] = a

    kinds = np.unique(values["kind"])
    if not set(kinds.tolist()) <= {0, 1, 2}:
        raise CheckError(f"{path}: 'kind' holds {kinds.tolist()}, expected 0 fluid, 1 wall, 2 dummy")

    # The frame's own time, if it carries one, must be the one the .pvd lists.
    time_array = grid.GetFieldData().GetArray("TimeValue")
    if time_array is not None and not math.isclose(time_array.GetValue(0), t, rel_tol=1e-12):
        raise CheckError(f"{path}: TimeValue {time_array.GetValue(0)!r} differs from the .pvd "
                         f"timestep {t!r}")

    speed = np.linalg.norm(values["velocity"], axis=1)
    counts = [int((values["kind"] == k).sum()) for k in range(3)]
    return (f"points={n} fluid/wall/dummy={counts[0]}/{counts[1]}/{counts[2]} "
            f"|v|max={speed.max():.4g} "
            f"p=[{values['pressure'].min():.4g}, {values['pressure'].max():.4g}] "
            f"rho=[{values['density'].min():.6g}, {values['density'].max():.6g}]")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_folder", type=Path, help="folder holding the run's .pvd")
    parser.add_argument("--expect-energy", action="store_true",
                        help="also require the 'energy' point-data array")
    args = parser.parse_args()

    try:
        pvd = find_pvd(args.run_folder)
        frames = parse_pvd(pvd)
        for k, (t, file) in enumerate(frames):
            path = pvd.parent / file
            summary = check_frame(path, read_vtu(path), t, args.expect_energy)
            print(f"frame {k + 1}/{len(frames)} t={t!r} {file}: {summary}")
    except CheckError as e:
        fail(str(e))
    print(f"read_frames: OK {len(frames)} frames")


if __name__ == "__main__":
    main()
