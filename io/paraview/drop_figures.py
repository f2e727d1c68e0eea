"""The paper's snapshot figures from a run folder, in ParaView: the fluid particles coloured by
horizontal velocity (Fig. 2) and by pressure (Fig. 3) at several T, walls in grey.

Batch (what scripts/figures runs; scripts/pvbatch = pvbatch offscreen under Xvfb, docs/paraview.md):
    scripts/pvbatch io/paraview/drop_figures.py RUN_DIR [options]
  writes RUN_DIR/velocity_x.png, RUN_DIR/pressure.png and RUN_DIR/drop_figures.pvsm (a ParaView
  state of the same two views, one layout tab each: File > Load State in the GUI).
GUI: SPH_RUN_DIR=RUN_DIR [SPH_FIGURE=pressure] paraview --script=io/paraview/drop_figures.py
  (or View > Python Shell > Run Script with SPH_RUN_DIR set) draws one figure (default
  velocity_x) into the active view and writes nothing.

T = t / case.reference_time (t from the release, as in timeseries.csv and the reference data);
each panel shows the frame nearest to the requested T and is labelled with that frame's own T.
One colour scale per figure, shared by its panels: the 1st to 99th percentile (--clip-percent)
over the fluid particles of all panels, symmetric about zero for the horizontal velocity.
"""
import argparse
import math
import os
import sys
import tomllib
import xml.etree.ElementTree

import numpy
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy

import paraview.simple
from paraview.simple import (CreateView, ColorBy, ForceTime, GetColorTransferFunction, GetScalarBar,
                             PVDReader, Render, SaveScreenshot, SaveState, Show, Text, Threshold,
                             Transform, a3DText, Calculator, CreateLayout, AssignViewToLayout,
                             GetActiveViewOrCreate)

FIGURES = {
    # name: (array, component, title, unit, preset, symmetric)
    "velocity_x": ("velocity", 0, "horizontal velocity u", "m/s", "Turbo", True),
    "pressure": ("pressure", -1, "pressure p", "Pa", "Turbo", False),
}
KIND_FLUID, KIND_WALL, KIND_DUMMY = 0, 1, 2  # engine/particle_store.hpp, Kind
BACKGROUND = [1.0, 1.0, 1.0]
WALL_GREY = [0.62, 0.62, 0.62]


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="drop_figures.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", nargs="?", default=os.environ.get("SPH_RUN_DIR"),
                    help="run folder holding case.toml and <name>.pvd (default: $SPH_RUN_DIR)")
    ap.add_argument("--times", default="1.5,2,3,4,6", help="T of the panels, comma separated")
    ap.add_argument("--figures", default=",".join(FIGURES), help="which of " + ", ".join(FIGURES))
    ap.add_argument("--width", type=int, default=1200, help="PNG width in pixels")
    ap.add_argument("--height", type=int, default=0, help="PNG height in pixels (0: from the layout)")
    ap.add_argument("--columns", type=int, default=3, help="panels per row")
    ap.add_argument("--clip-percent", type=float, default=1.0,
                    help="colour range from this percentile to 100 minus it, over all panels' fluid")
    ap.add_argument("--radius", type=float, default=0.7,
                    help="disc radius over dx (0.5: discs touch on the lattice; a little more hides "
                         "the gaps between disordered particles)")
    ap.add_argument("--points", action="store_true",
                    help="draw particles as Points instead of Point Gaussian discs")
    ap.add_argument("--out", default=None, help="folder for the PNGs and state (default: RUN_DIR)")
    ap.add_argument("--no-files", action="store_true", help="build the views only (what the GUI does)")
    ap.add_argument("--gui", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--fluid-kind", type=int, default=KIND_FLUID,
                    help="kind code drawn as fluid (tests use a missing one to prove the blank check)")
    ap.add_argument("--allow-empty", action="store_true",
                    help="render even if a panel has no fluid particles (only for that test)")
    args = ap.parse_args(argv)
    if not args.run_dir:
        ap.error("no run folder: pass RUN_DIR or set SPH_RUN_DIR")
    return args


def fail(message):
    sys.stderr.write(f"drop_figures: {message}\n")
    sys.exit(2)


def read_case(run_dir):
    """reference_time (s), reference_length (m), spacing (m), the .pvd path and the case name."""
    case_path = os.path.join(run_dir, "case.toml")
    try:
        with open(case_path, "rb") as f:
            case = tomllib.load(f)
    except OSError as e:
        fail(f"cannot read {case_path}: {e.strerror} (is {run_dir} a run folder written by `sph run`?)")
    name = case["case"]["name"]
    pvd = os.path.join(run_dir, f"{name}.pvd")
    if not os.path.isfile(pvd):
        fail(f"{pvd} does not exist (case.name = '{name}' in {case_path})")
    # The engine's defaults when the keys are absent (io/case_file.hpp): T = t / 1 s, widths over 1 m.
    t_ref = float(case["case"].get("reference_time", 1.0))
    l_ref = float(case["case"].get("reference_length", 1.0))
    spacing = float(case["numerics"]["spacing"])
    return name, pvd, t_ref, l_ref, spacing


def nearest_frames(frame_times_s, wanted_T, t_ref):
    """For each wanted T, the frame time (s) nearest to T * t_ref."""
    if not frame_times_s:
        fail("the .pvd lists no frames")
    picked = []
    for T in wanted_T:
        t = min(frame_times_s, key=lambda ft: abs(ft - T * t_ref))
        picked.append(t)
    return picked


def frame_files(pvd):
    """{time (s): frame file} from the .pvd, only to name a frame in error messages."""
    try:
        root = xml.etree.ElementTree.parse(pvd).getroot()
    except (OSError, xml.etree.ElementTree.ParseError) as e:
        fail(f"{pvd}: {e}")
    return {float(d.get("timestep")): os.path.join(os.path.dirname(pvd), d.get("file"))
            for d in root.iter("DataSet")}


def nearest_file(files, time_s):
    if not files:
        return "the frame"
    return files[min(files, key=lambda t: abs(t - time_s))]


def bounds_of(proxy):
    return proxy.GetDataInformation().GetBounds()


def count_points(proxy):
    return proxy.GetDataInformation().GetNumberOfPoints()


def between(source, array, lo, hi):
    """Points whose `array` lies in [lo, hi]. The bounds are set after the filter exists: given
    as keywords, ParaView resets them to the array's range once the input has been updated."""
    f = Threshold(Input=source)
    f.Scalars = ["POINTS", array]
    f.ThresholdMethod = "Between"
    f.LowerThreshold = lo
    f.UpperThreshold = hi
    f.UpdatePipeline()
    return f


def kind_range(frame, lo, hi):
    return between(frame, "kind", lo, hi)


class Panel:
    """One frame: its fluid and (clipped) wall particles, shifted to a grid cell of the figure."""

    def __init__(self, reader, time_s, T, file_name, fluid_kind, allow_empty):
        self.time_s, self.T = time_s, T
        frame = ForceTime(Input=reader, ForcedTime=time_s, IgnorePipelineTime=1)
        frame.UpdatePipeline()
        if count_points(frame) == 0:
            fail(f"{file_name} (t = {time_s:.6g} s) read back no particles: unreadable or empty")
        self.fluid = kind_range(frame, fluid_kind, fluid_kind)
        self.fluid.UpdatePipeline()
        if count_points(self.fluid) == 0 and not allow_empty:
            fail(f"the frame at t = {time_s:.6g} s (T = {T:.3g}) has no particles of kind {fluid_kind}")
        self.walls = kind_range(frame, KIND_WALL, KIND_DUMMY)
        self.walls.UpdatePipeline()
        self.frame = frame

    def fluid_box(self):
        b = bounds_of(self.fluid)
        return None if b[0] > b[1] else b

    def place(self, centre_x, shift, half_width):
        """Shift the panel by `shift` (m); walls only within half_width of the drop's centre."""
        x = Calculator(Input=self.walls, ResultArrayName="x_m", Function="coordsX")
        near = between(x, "x_m", centre_x - half_width, centre_x + half_width)
        self.fluid_placed = Transform(Input=self.fluid)
        self.fluid_placed.Transform.Translate = [shift[0], shift[1], 0.0]
        self.walls_placed = Transform(Input=near)
        self.walls_placed.Transform.Translate = [shift[0], shift[1], 0.0]


def fluid_range(panels, array, component, clip_percent):
    """The colour range shared by a figure's panels: the clip_percent and 100 - clip_percent
    percentiles of the array over the fluid particles of all panels together, so that a few
    particles at the impact's pressure peak do not squeeze every other panel into one colour
    (they take the end colours)."""
    values = []
    for p in panels:
        if count_points(p.fluid) == 0:
            continue  # only with --allow-empty
        if p.fluid.PointData[array] is None:
            fail(f"the frames have no point array '{array}'")
        data = vtk_to_numpy(servermanager.Fetch(p.fluid).GetPointData().GetArray(array))
        values.append(data[:, component] if data.ndim == 2 else data)
    if not values:
        return 0.0, 1.0  # only with --allow-empty: nothing to scale
    pooled = numpy.concatenate(values)
    lo, hi = numpy.percentile(pooled, [clip_percent, 100.0 - clip_percent])
    return float(lo), float(hi)


def build_views(args):
    name, pvd, t_ref, l_ref, spacing = read_case(args.run_dir)
    wanted_T = [float(s) for s in args.times.split(",") if s.strip()]
    figures = [f.strip() for f in args.figures.split(",") if f.strip()]
    for f in figures:
        if f not in FIGURES:
            fail(f"--figures: unknown figure '{f}' (known: {', '.join(FIGURES)})")

    reader = PVDReader(FileName=os.path.abspath(pvd))
    steps = reader.TimestepValues  # a bare number when the series holds one frame
    frame_times = [float(steps)] if isinstance(steps, (int, float)) else list(steps or [])
    times = nearest_frames(frame_times, wanted_T, t_ref)
    files = frame_files(pvd)
    panels = [Panel(reader, t, t / t_ref, nearest_file(files, t), args.fluid_kind, args.allow_empty)
              for t in times]

    # Grid cell: wide enough for the widest drop, tall enough for the tallest, plus a margin.
    boxes = [p.fluid_box() for p in panels]
    real = [b for b in boxes if b] or [(-0.5 * l_ref, 0.5 * l_ref, 0.0, l_ref, 0.0, 0.0)]
    cell_w = max(b[1] - b[0] for b in real) + 0.35 * l_ref
    y_floor = min(min(b[2] for b in real), min((bounds_of(p.walls)[2] for p in panels
                                                if count_points(p.walls)), default=math.inf))
    y_top = max(b[3] for b in real)
    label_h = 0.12 * l_ref
    cell_h = (y_top - y_floor) + label_h + 0.25 * l_ref
    columns = max(1, min(args.columns, len(panels)))
    rows = math.ceil(len(panels) / columns)

    labels = []
    for k, (p, b) in enumerate(zip(panels, boxes)):
        row, col = divmod(k, columns)
        centre_x = 0.5 * (b[0] + b[1]) if b else 0.0
        shift = (col * cell_w - centre_x, -row * cell_h)
        p.place(centre_x, shift, 0.47 * cell_w)
        label = a3DText(Text=f"T = {p.T:.2f}")
        labels.append((label, (col * cell_w - 0.45 * cell_w, y_top + 0.05 * l_ref - row * cell_h)))

    # World rectangle of the grid; a band below it for the scalar bar, one above for the title.
    x0, x1 = -0.5 * cell_w, (columns - 0.5) * cell_w
    y1 = y_top + label_h + 0.1 * l_ref
    y0 = y_floor - (rows - 1) * cell_h - 0.05 * l_ref
    bar_band = 0.22 * (y1 - y0) if rows > 1 else 0.45 * (y1 - y0)
    title_band = 0.08 * (y1 - y0) if rows > 1 else 0.18 * (y1 - y0)
    y0 -= bar_band
    y1 += title_band
    width_px = args.width
    height_px = args.height or int(round(width_px * (y1 - y0) / (x1 - x0)))

    def font_px(at_1200):
        return max(8, round(at_1200 * width_px / 1200))

    views = {}
    for fig in figures:
        array, comp, title, unit, preset, symmetric = FIGURES[fig]
        # In the GUI, the figure goes into the active view: there, changing layouts from a script
        # run at start-up (paraview --script) can hang ParaView 5.11 (seen under Xvfb).
        view = GetActiveViewOrCreate("RenderView") if args.gui else CreateView("RenderView")
        view.ViewSize = [width_px, height_px]
        if hasattr(view, "UseColorPaletteForBackground"):
            view.UseColorPaletteForBackground = 0
        view.Background = BACKGROUND
        view.OrientationAxesVisibility = 0
        view.CameraParallelProjection = 1

        lut = GetColorTransferFunction(array)
        lut.ApplyPreset(preset, True)

        for p in panels:
            d = Show(p.fluid_placed, view)
            if args.points:
                d.SetRepresentationType("Points")
                d.PointSize = 3
            else:
                d.SetRepresentationType("Point Gaussian")
                d.ShaderPreset = "Plain circle"
                d.GaussianRadius = args.radius * spacing
            ColorBy(d, ("POINTS", array, "X") if comp == 0 else ("POINTS", array))
            d.LookupTable = lut
            d.SetScalarBarVisibility(view, False)
            w = Show(p.walls_placed, view)
            w.SetRepresentationType("Point Gaussian")
            w.ShaderPreset = "Plain circle"
            w.GaussianRadius = args.radius * spacing
            w.ColorArrayName = ["POINTS", ""]
            w.AmbientColor = WALL_GREY
            w.DiffuseColor = WALL_GREY

        for label, (lx, ly) in labels:
            placed = Transform(Input=label)
            s = 0.09 * l_ref  # glyph height of a3DText is about 1 unit
            placed.Transform.Scale = [s, s, 1.0]
            placed.Transform.Translate = [lx, ly, 0.0]
            t = Show(placed, view)
            t.ColorArrayName = ["POINTS", ""]
            t.AmbientColor = [0.0, 0.0, 0.0]
            t.DiffuseColor = [0.0, 0.0, 0.0]

        # After every Show: ColorBy rescales the table to the data of the panel it colours, and the
        # first Show resets the camera.
        if comp >= 0:
            lut.VectorMode = "Component"
            lut.VectorComponent = comp
        lo, hi = fluid_range(panels, array, max(comp, 0), args.clip_percent)
        if symmetric:
            m = max(abs(lo), abs(hi)) or 1.0
            lo, hi = -m, m
        lut.AutomaticRescaleRangeMode = "Never"
        lut.RescaleTransferFunction(lo, hi)
        cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
        view.CameraPosition = [cx, cy, 1.0]
        view.CameraFocalPoint = [cx, cy, 0.0]
        view.CameraViewUp = [0.0, 1.0, 0.0]
        view.CameraParallelScale = max(0.5 * (y1 - y0), 0.5 * (x1 - x0) * height_px / width_px)

        bar = GetScalarBar(lut, view)
        bar.Title = f"{title} ({unit})"
        bar.ComponentTitle = ""
        bar.Orientation = "Horizontal"
        bar.WindowLocation = "Any Location"
        bar.ScalarBarLength = 0.4
        bar.Position = [0.3, 0.03 if rows > 1 else 0.06]
        bar.TitleColor = [0.0, 0.0, 0.0]
        bar.LabelColor = [0.0, 0.0, 0.0]
        bar.TitleFontSize = font_px(16)
        bar.LabelFontSize = font_px(15)
        bar.ScalarBarThickness = font_px(16)
        bar.RangeLabelFormat = "%.3g"
        bar.Visibility = 1

        clipped = (f", clipped to the {args.clip_percent:g}-{100 - args.clip_percent:g} percentile of "
                   "their particles" if args.clip_percent > 0 else "")
        heading = Text(Text=f"{name}: {title}, dx = {1e3 * spacing:g} mm (walls grey)\n"
                            f"one colour scale for all panels{clipped}")
        h = Show(heading, view)
        h.WindowLocation = "Upper Center"
        h.Color = [0.0, 0.0, 0.0]
        h.FontSize = font_px(16)
        h.Justification = "Center"

        if not args.gui:
            layout = CreateLayout(fig)  # one tab per figure when the state is loaded in the GUI
            AssignViewToLayout(view=view, layout=layout, hint=0)
        views[fig] = view

    chosen = ", ".join(f"T = {p.T:.3f} (t = {p.time_s:.6g} s, {count_points(p.fluid)} fluid)" for p in panels)
    print(f"drop_figures: {name}: frames {chosen}")
    return views, (width_px, height_px)


def main(argv):
    args = parse_args(argv)
    # paraview.simple resets a view's camera on its first Render; ours is set by build_views.
    paraview.simple._DisableFirstRenderCameraReset()
    views, size = build_views(args)
    if args.no_files:
        for v in views.values():
            Render(v)
        return
    out = args.out or args.run_dir
    os.makedirs(out, exist_ok=True)
    for fig, view in views.items():
        Render(view)
        png = os.path.join(out, f"{fig}.png")
        SaveScreenshot(png, view, ImageResolution=list(size), TransparentBackground=0)
        print(f"drop_figures: wrote {png} ({size[0]}x{size[1]})")
    state = os.path.join(out, "drop_figures.pvsm")
    SaveState(state)
    print(f"drop_figures: wrote {state} (ParaView: File > Load State)")


# pvbatch passes the script's arguments in sys.argv; the GUI (paraview --script, Python Shell >
# Run Script) passes none: then the run folder comes from $SPH_RUN_DIR, the figure from
# $SPH_FIGURE (default velocity_x), it is drawn in the active view and nothing is written.
if len(sys.argv) <= 1 or not sys.argv[0]:
    main(["--gui", "--no-files", "--figures", os.environ.get("SPH_FIGURE", "velocity_x")])
else:
    main(sys.argv[1:])
