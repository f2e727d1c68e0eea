"""Checks that the SPH kernels the contour figures interpolate with are the engine's own: for every
line "NAME DIM H R W SUPPORT" of kernel_table's output, ParaView's VTK kernel (the one
io/paraview/sph_section.py picks for NAME) with SpatialStep = H and Dimension = DIM must give the
weight V W(R) for a particle of volume V = mass / density at distance R, and have the same support.

usage: scripts/pvbatch tests/paraview/kernel_match.py TABLE
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "io", "paraview"))
from sph_section import VTK_KERNELS  # noqa: E402

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkStaticPointLocator  # noqa: E402
import vtkmodules.vtkFiltersPoints as points  # noqa: E402

MASS_KG, DENSITY = 2.0e-6, 1000.0  # V = 2e-9 m^3: the weight must carry the particle's volume
RELATIVE_TOLERANCE = 1e-12


def vtk_kernel(name, dim, h_m):
    one = vtkPolyData()
    p = vtkPoints()
    p.InsertNextPoint(0.0, 0.0, 0.0)
    one.SetPoints(p)
    arrays = {}
    for array, value in (("mass", MASS_KG), ("density", DENSITY)):
        a = vtkDoubleArray()
        a.SetName(array)
        a.InsertNextValue(value)
        one.GetPointData().AddArray(a)
        arrays[array] = a
    locator = vtkStaticPointLocator()
    locator.SetDataSet(one)
    locator.BuildLocator()
    kernel = getattr(points, VTK_KERNELS[name][1])()
    kernel.SetSpatialStep(h_m)
    kernel.SetDimension(dim)
    kernel.SetMassArray(arrays["mass"])
    kernel.SetDensityArray(arrays["density"])
    kernel.Initialize(locator, one, one.GetPointData())
    return kernel


def main(table):
    worst, lines, failures = 0.0, 0, []
    kernels = {}
    with open(table) as f:
        for line in f:
            name, dim, h_m, r_m, w_engine, support_m = line.split()
            dim, h_m, r_m, w_engine, support_m = int(dim), float(h_m), float(r_m), float(w_engine), float(support_m)
            key = (name, dim, h_m)
            if key not in kernels:
                kernels[key] = vtk_kernel(name, dim, h_m)
                k = kernels[key]
                if abs(k.GetCutoffFactor() * h_m - support_m) > 1e-15 * support_m:
                    failures.append(f"{name} {dim}D h = {h_m:g}: VTK support {k.GetCutoffFactor()} h, "
                                    f"engine {support_m / h_m:g} h")
            ids = vtkIdList()
            ids.InsertNextId(0)
            weights = vtkDoubleArray()
            kernels[key].ComputeWeights([r_m, 0.0, 0.0], ids, weights)
            w_vtk = weights.GetValue(0) / (MASS_KG / DENSITY)
            scale = max(abs(w_engine), 1e-300)
            err = abs(w_vtk - w_engine) / scale if w_engine != 0.0 else abs(w_vtk)
            worst = max(worst, err if w_engine != 0.0 else 0.0)
            if (w_engine == 0.0 and w_vtk != 0.0) or (w_engine != 0.0 and err > RELATIVE_TOLERANCE):
                failures.append(f"{name} {dim}D h = {h_m:g} r/h = {r_m / h_m:.2f}: "
                                f"engine W = {w_engine:.17g}, {VTK_KERNELS[name][1]} W = {w_vtk:.17g}")
            lines += 1
    if lines == 0:
        sys.exit(f"kernel_match: {table} holds no kernel values")
    for message in failures[:20]:
        print(f"kernel_match: MISMATCH {message}")
    print(f"kernel_match: {lines} values of {len(kernels)} kernels (name, dimension, h), "
          f"largest relative difference {worst:.2e}")
    sys.exit(1 if failures else 0)


main(sys.argv[1])
