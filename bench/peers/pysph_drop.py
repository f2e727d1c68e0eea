#!/usr/bin/python3
"""The drop-impact case in PySPH (Debian's python3-pysph), for bench/peers/compare.sh.

Takes its particles from the first frame our engine wrote for the same case (a .vtu: position,
velocity, mass, density, kind), so both engines start from the very same particles: fluid
(kind 0) becomes PySPH's 'fluid' array, wall and dummy (kinds 1, 2) its 'solid' array.
Scheme: AdamiHuAdamsScheme (Tait EOS, continuity, Adami wall pressure with gravity, Monaghan
artificial viscosity, laminar viscosity nu = eta / rho0), cubic spline kernel, h = ratio x dx,
c0, fixed dt, PECIntegrator (one force evaluation per step, like our kick-drift-kick).
Differences that remain (not matched): PySPH's viscosity is the Morris-type laminar term, not our
stress tensor; its wall no-slip term is not in this scheme's equations for fluid-solid viscosity.
Times the solve loop only (solver.solve(); setup and the Cython compilation are outside it) and
prints one line: "pysph: P particles, S steps, W s, R particle-steps/s, T threads". With --widths it
also records the drop's width as our engine's timeseries does (bench/peers/time_to_solution.sh).
usage: OMP_NUM_THREADS=2 /usr/bin/python3 pysph_drop.py FRAME.vtu --dx 2e-4 --hdx 1.3 --c0 20 \
         --dt 2e-6 --steps 200 --eta 4 --alpha 0.05
"""
import argparse
import os
import sys
import tempfile
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader


def read_frame(path):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    pd = grid.GetPointData()
    arr = lambda name: vtk_to_numpy(pd.GetArray(name))
    return dict(x=vtk_to_numpy(grid.GetPoints().GetData()), v=arr("velocity"), m=arr("mass"),
                rho=arr("density"), kind=arr("kind"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("frame")
    ap.add_argument("--dx", type=float, required=True)
    ap.add_argument("--hdx", type=float, required=True)
    ap.add_argument("--c0", type=float, required=True)
    ap.add_argument("--dt", type=float, required=True)
    ap.add_argument("--steps", type=int, required=True)
    ap.add_argument("--eta", type=float, default=4.0)
    ap.add_argument("--rho0", type=float, default=1000.0)
    ap.add_argument("--alpha", type=float, default=0.05)
    ap.add_argument("--gy", type=float, default=-9.81)
    ap.add_argument("--widths", help="write the drop's width W/D every --sample-interval s to this CSV "
                                     "(T, width_over_length: the fluid's x-extent plus one dx, over --length)")
    ap.add_argument("--length", type=float, default=0.02, help="D and, at 1 m/s, the reference time D/U")
    ap.add_argument("--sample-interval", type=float, default=2e-4)
    args = ap.parse_args()

    from pysph.base.kernels import CubicSpline
    from pysph.base.utils import get_particle_array
    from pysph.solver.application import Application
    from pysph.sph.scheme import AdamiHuAdamsScheme

    frame = read_frame(args.frame)
    h = args.hdx * args.dx

    class Drop(Application):
        def create_particles(self):
            arrays = []
            for name, sel in (("fluid", frame["kind"] == 0), ("solid", frame["kind"] != 0)):
                x = frame["x"][sel]
                v = frame["v"][sel]
                pa = get_particle_array(name=name, x=x[:, 0].copy(), y=x[:, 1].copy(),
                                        u=v[:, 0].copy(), v=v[:, 1].copy(), m=frame["m"][sel].copy(),
                                        rho=frame["rho"][sel].copy(), h=np.full(sel.sum(), h))
                arrays.append(pa)
            self.scheme.setup_properties(arrays)
            return arrays

        def create_scheme(self):
            return AdamiHuAdamsScheme(["fluid"], ["solid"], dim=2, rho0=args.rho0, c0=args.c0,
                                      nu=args.eta / args.rho0, h0=h, gy=args.gy, alpha=args.alpha)

        def post_step(self, solver):
            # As our engine's timeseries: T = t U / D (U = 1 m/s), W = extent of the centres + dx.
            if args.widths and solver.t >= self.next_sample - 1e-12:
                fl = self.particles[0]
                self.widths.append((solver.t / args.length, (fl.x.max() - fl.x.min() + args.dx) / args.length))
                self.next_sample += args.sample_interval

        def configure_scheme(self):
            self.scheme.configure_solver(kernel=CubicSpline(dim=2), dt=args.dt,
                                         tf=args.steps * args.dt * (1 + 1e-9), pfreq=10**9)

    out = tempfile.mkdtemp(prefix="pysph_drop_")
    app = Drop(fname="drop", output_dir=out)
    app.widths, app.next_sample = [], args.sample_interval
    app.setup(["--openmp", "--disable-output", "-q", "--max-steps", str(args.steps), "-d", out])
    n = sum(pa.get_number_of_particles() for pa in app.particles)
    start = time.perf_counter()
    app.solver.solve(False)
    wall = time.perf_counter() - start
    steps = app.solver.count
    threads = os.environ.get("OMP_NUM_THREADS", "?")
    print(f"pysph: {n} particles, {steps} steps, {wall:.3f} s, {n * steps / wall:.4g} particle-steps/s, {threads} threads")
    if args.widths:
        with open(args.widths, "w") as f:
            f.write("T,width_over_length\n")
            f.writelines(f"{T:.6f},{W:.8f}\n" for T, W in app.widths)
    fl = app.particles[0]
    if not np.all(np.isfinite(fl.x)) or not np.all(np.isfinite(fl.y)):
        print("pysph: the run blew up (non-finite positions)", file=sys.stderr)
        sys.exit(3)


if __name__ == "__main__":
    main()
