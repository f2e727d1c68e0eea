"""SPH interpolation of the fluid particles onto a plane grid, in ParaView, with the engine's own
kernel and h (what drop_figures.py --contours draws; docs/paraview.md, "Contour figures").

  value(x) = sum_j V_j f_j W(|x - x_j|, h) / S(x),   S(x) = sum_j V_j W(|x - x_j|, h),   V_j = m_j / rho_j

over the fluid particles j only (walls and dummies carry extrapolated values, not fluid). The sum
is ParaView's "SPH Plane Interpolator" (vtkSPHInterpolator) with the `mass` and `density` arrays
for V_j; S is its Shepard sum. Dividing by S (Shepard normalisation, which the 5.11 proxy does
not expose) keeps the values right where the kernel is cut by the free surface or the wall; grid
points with S below the mask threshold (about 1 inside the fluid, 1/2 at its surface, 0 outside)
are dropped, so the plot is blank outside the fluid.
"""
from paraview.simple import Calculator, SPHPlaneInterpolator, Threshold

# The engine's kernel names (case key numerics.kernel) and the VTK kernels with the same W(r):
# both have support 2h and the same normalisation in 2D and 3D (tests/paraview/kernel_match.py).
#   cubic_spline (M4 B-spline, kernels/cubic_spline.hpp) = vtkSPHCubicKernel
#   wendland_c2 (kernels/wendland_c2.hpp)                 = vtkWendlandQuinticKernel (Price 2012, eq. 49;
#                                                          "quintic" for its degree-5 polynomial)
VTK_KERNELS = {
    "cubic_spline": ("SPHCubicKernel", "vtkSPHCubicKernel"),
    "wendland_c2": ("SPHWendlandQuinticKernel", "vtkWendlandQuinticKernel"),
}
SHEPARD_SUM = "shepard_sum"

# The interpolated fields: name of the normalised array, source array, component (-1: scalar).
FIELDS = {
    "velocity_x": ("velocity", 0),
    "pressure": ("pressure", -1),
}


def smoothing(case):
    """(kernel name, h in m, dimension) of a case as run (its case.toml as a dict). The defaults
    are the engine's when the keys are absent (io/case_schema.cpp)."""
    numerics = case["numerics"]
    kernel = numerics.get("kernel", "cubic_spline")
    if kernel not in VTK_KERNELS:
        raise ValueError(f"numerics.kernel = '{kernel}': no VTK kernel matches it (known: "
                         f"{', '.join(VTK_KERNELS)})")
    h_m = float(numerics.get("smoothing_ratio", 1.3)) * float(numerics["spacing"])
    return kernel, h_m, int(case["case"]["dimension"])


def interpolated_name(field):
    return field + "_sph"


def section(fluid, kernel, h_m, dimension, bounds, cell_m, mask_shepard):
    """The fluid interpolated onto the plane z = 0 over bounds = (x0, x1, y0, y1) (m), grid step
    cell_m; returns the masked grid with the arrays velocity_x_sph, pressure_sph and shepard_sum."""
    x0, x1, y0, y1 = bounds
    f = SPHPlaneInterpolator(Input=fluid, Source="Bounded Plane")
    f.Source.Center = [0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0]
    f.Source.Normal = [0.0, 0.0, 1.0]
    f.Source.BoundingBox = [x0, x1, y0, y1, -0.5 * cell_m, 0.5 * cell_m]
    f.Source.RefinementMode = "Use cell-size"
    f.Source.CellSize = cell_m
    f.Kernel = VTK_KERNELS[kernel][0]
    f.Kernel.SpatialStep = h_m
    f.Kernel.Dimension = dimension
    f.MassArray = "mass"
    f.DensityArray = "density"
    f.ComputeShepardSum = 1
    f.ShepardSumArrayName = SHEPARD_SUM
    f.NullPointsStrategy = "Null Value"
    f.NullValue = 0.0
    f.ExcludedArrays = ["id", "kind", "mass", "density", "energy", "health_flag"]
    out = f
    for field, (array, component) in FIELDS.items():
        value = f"{array}_{'XYZ'[component]}" if component >= 0 else array
        # S > 0 wherever the mask keeps a point; max() only keeps the division finite elsewhere.
        out = Calculator(Input=out, ResultArrayName=interpolated_name(field),
                         Function=f"{value} / max({SHEPARD_SUM}, 1e-12)")
    masked = Threshold(Input=out)
    masked.Scalars = ["POINTS", SHEPARD_SUM]
    masked.ThresholdMethod = "Above Upper Threshold"
    masked.UpperThreshold = mask_shepard
    masked.AllScalars = 1  # a cell stays only if all its corners are inside the fluid
    masked.UpdatePipeline()
    return masked
