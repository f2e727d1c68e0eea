#!/usr/bin/python3
"""Errors of one validation run against its analytic solution or reference data.

usage: /usr/bin/python3 scripts/accuracy/measure.py CASE RUN_DIR [--check METRIC<=TOL|METRIC>=TOL ...] [--json]

CASE is one of: hydrostatic, poiseuille, couette, oldroyd_b_poiseuille, poiseuille_slip, taylor_green, elliptical_drop, dam_break,
laplace_disc, square_to_circle, oscillating_drop, sessile_drop, drop_impact, gravity_current. Prints `metric = value` lines (or one JSON object with --json). Each --check
fails the command (exit 1) when the metric is above (<=) or below (>=) its bound or not finite.
"""
import argparse
import json
import math
import sys
import tomllib
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import analytic  # noqa: E402
import lubrication  # noqa: E402
from frames import frames, timeseries  # noqa: E402


def run_case(run_dir):
    """The resolved case the run wrote beside its frames."""
    with open(Path(run_dir) / "case.toml", "rb") as f:
        return tomllib.load(f)


def nearest_frame(all_frames, t):
    return min(all_frames, key=lambda f: abs(f.time - t))


def l2_relative(value, exact):
    return float(math.sqrt(np.sum((value - exact) ** 2) / np.sum(exact**2)))


# --- one function per case: run folder -> {metric: value} ----------------------------------------
def hydrostatic(run_dir):
    case = run_case(run_dir)
    dx = case["numerics"]["spacing"]
    rho0 = case["physics"]["density"]
    g = -case["physics"]["gravity"][1]
    block = case["fluid"][0]
    surface = block["max"][1]  # the top face of the block: the cells end there
    all_frames = frames(run_dir)
    last = all_frames[-1]
    fluid = last.fluid()
    y = last.x[fluid, 1]
    p = last.arrays["pressure"][fluid]
    depth = surface - y
    below = depth > 2.0 * dx  # below the top two particle layers
    exact = rho0 * g * depth[below]
    err = p[below] - exact
    ts = timeseries(run_dir)
    ke = ts["kinetic_energy"]
    tank = case["wall"][0]
    crossed = 0
    for f in all_frames:
        yy, xx = f.x[f.fluid(), 1], f.x[f.fluid(), 0]
        crossed = max(crossed, int(np.sum((yy < tank["min"][1]) | (xx < tank["min"][0]) | (xx > tank["max"][0]))))
    return {
        "pressure_l2": float(math.sqrt(np.sum(err**2) / np.sum(exact**2))),
        "pressure_linf": float(np.max(np.abs(err)) / (rho0 * g * np.max(depth))),
        "kinetic_energy_final_over_max": float(ke[-1] / max(np.max(ke), 1e-300)),
        "particles_crossing_wall": crossed,
        "t_end": last.time,
    }


def startup(run_dir, case_name):
    fn = analytic.poiseuille if case_name == "poiseuille" else analytic.couette
    case = run_case(run_dir)
    all_frames = frames(run_dir)
    out = {"series_vs_table": analytic.check_series_against_table(case_name)}
    worst = 0.0
    for t in sorted(analytic.startup_table(case_name)):
        f = all_frames[-1] if math.isinf(t) else nearest_frame(all_frames, t)
        if not math.isinf(t) and abs(f.time - t) > 0.05 * t:
            raise RuntimeError(f"{run_dir}: no frame near t = {t} s (nearest {f.time} s)")
        fluid = f.fluid()
        # Evaluated at the frame's own time: frames land on the first step past each interval.
        exact = fn(f.x[fluid, 1], t if math.isinf(t) else f.time)
        e = l2_relative(f.arrays["velocity"][fluid, 0], exact)
        out[f"l2_t{'inf' if math.isinf(t) else t}"] = e
        worst = max(worst, e)
    out["l2_worst"] = worst
    out["t_end"] = all_frames[-1].time
    del case
    return out


def oldroyd_b_poiseuille(run_dir):
    """Every frame after the start against the Waters & King series (plates at y = 0 and 2h): the
    L2 error of v_x (the profile) and of the polymer shear stress tau_xy, the worst over the
    frames, and the centre speed at the issue's check times."""
    case = run_case(run_dir)
    ph = case["physics"]
    rho = ph["density"]
    params = dict(h=0.5 * case["case"]["reference_length"], K=ph["gravity"][0], nu_s=ph["viscosity"] / rho,
                  nu_p=ph["polymer_viscosity"] / rho, lam=ph["relaxation_time"])
    out = {}
    worst_v = worst_tau = 0.0
    all_frames = frames(run_dir)
    for f in all_frames:
        if f.time <= 0.0:
            continue
        fluid = f.fluid()
        y = f.x[fluid, 1] - params["h"]
        e = l2_relative(f.arrays["velocity"][fluid, 0], analytic.oldroyd_b_poiseuille(y, f.time, **params))
        # VTK's symmetric tensor order is xx, yy, zz, xy, yz, xz: xy is component 3.
        tau_exact = rho * analytic.oldroyd_b_poiseuille_shear_stress(y, f.time, **params)
        et = l2_relative(f.arrays["polymer_stress"][fluid, 3], tau_exact)
        out[f"l2_t{f.time:g}"] = e
        out[f"tau_l2_t{f.time:g}"] = et
        worst_v, worst_tau = max(worst_v, e), max(worst_tau, et)
        centre = np.abs(y) < 0.51 * case["numerics"]["spacing"]
        if np.any(centre):
            out[f"centre_speed_t{f.time:g}"] = float(np.mean(f.arrays["velocity"][fluid, 0][centre]))
    out["l2_worst"] = worst_v
    out["tau_l2_worst"] = worst_tau
    # The check times (the published centre speeds, analytic.OLDROYD_CENTRELINE_CHECK, and
    # the overshoot's peak): the worst profile error over them, where a frame lies within 0.05 s.
    checked = [t for t, _ in analytic.OLDROYD_CENTRELINE_CHECK if math.isfinite(t)] + [float(analytic.OLDROYD_PEAK_CHECK[0])]
    near = [f.time for f in all_frames for t in checked if f.time > 0 and abs(f.time - t) <= 0.05]
    if near:
        out["l2_worst_check_times"] = max(out[f"l2_t{t:g}"] for t in near)
        out["tau_l2_worst_check_times"] = max(out[f"tau_l2_t{t:g}"] for t in near)
    return out


def poiseuille_slip(run_dir):
    """The steady profile of the last frame against F / (2 nu) (y (L - y) + lambda L), the plates
    at y = 0 and y = L (the case's reference_length) with the case's Navier slip length lambda; and
    against the no-slip parabola, to show the slip is there."""
    case = run_case(run_dir)
    L = case["case"]["reference_length"]
    F = case["physics"]["gravity"][0]
    nu = case["physics"]["viscosity"] / case["physics"]["density"]
    lam = case.get("boundary", {}).get("slip_length", 0.0)
    last = frames(run_dir)[-1]
    fluid = last.fluid()
    y, u = last.x[fluid, 1], last.arrays["velocity"][fluid, 0]
    return {
        "l2_steady": l2_relative(u, F / (2.0 * nu) * (y * (L - y) + lam * L)),
        "l2_against_no_slip": l2_relative(u, F / (2.0 * nu) * y * (L - y)),
        "slip_length": lam,
        "t_end": last.time,
    }


def taylor_green(run_dir):
    case = run_case(run_dir)
    block = case["fluid"][0]
    U = block["taylor_green_amplitude"]
    L = block["max"][0] - block["min"][0]
    nu = case["physics"]["viscosity"] / case["physics"]["density"]
    re = U * L / nu
    all_frames = frames(run_dir)
    out = {"reynolds": re}
    for t in (0.5, 1.0):
        f = nearest_frame(all_frames, t)
        if abs(f.time - t) > 0.02:
            raise RuntimeError(f"{run_dir}: no frame near t = {t} s")
        fl = f.fluid()
        v = f.arrays["velocity"][fl, :2]
        u_e, v_e = analytic.taylor_green_velocity(f.x[fl, 0] - block["min"][0], f.x[fl, 1] - block["min"][1], f.time, U, L, nu)
        speed = np.sqrt(np.sum(v**2, axis=1))
        exact_max = U * math.exp(-8 * math.pi**2 * f.time / re)
        out[f"max_speed_decay_error_t{t}"] = float(abs(np.max(speed) - exact_max) / exact_max)
        out[f"l1_velocity_t{t}"] = float(np.sum(np.abs(v[:, 0] - u_e) + np.abs(v[:, 1] - v_e)) / np.sum(np.abs(u_e) + np.abs(v_e)))
    return out


def elliptical_drop(run_dir):
    all_frames = frames(run_dir)
    first, last = all_frames[0], all_frames[-1]

    def moments(f):
        fl = f.fluid()
        x, y = f.x[fl, 0], f.x[fl, 1]
        vol = f.arrays["mass"][fl] / f.arrays["density"][fl]
        return np.sum(vol * x * x) / np.sum(vol), np.sum(vol * y * y) / np.sum(vol), np.sum(vol)

    x0, y0, area0 = moments(first)
    x1, y1, area1 = moments(last)
    a, b = analytic.ellipse_semi_axes(last.time)
    # A uniform ellipse has <x^2> = a^2 / 4: semi-axes from the second moments, scaled by the
    # initial disc's (which removes the lattice's own discreteness).
    a_sph, b_sph = math.sqrt(x1 / x0), math.sqrt(y1 / y0)
    fl = last.fluid()
    return {
        "t": last.time,
        "a_error": abs(a_sph - a) / a,
        "b_error": abs(b_sph - b) / b,
        "a_extent_error": abs(0.5 * np.ptp(last.x[fl, 0]) - a) / a,  # outermost centres, for comparison
        "b_extent_error": abs(0.5 * np.ptp(last.x[fl, 1]) - b) / b,
        "area_change": abs(area1 - area0) / area0,
    }


def _drop_centre_and_radius(f, dim):
    """A free drop's fluid positions, volumes, centroid and the radius of a disc (sphere) of its volume."""
    fl = f.fluid()
    x = f.x[fl, :dim]
    vol = f.arrays["mass"][fl] / f.arrays["density"][fl]
    centre = np.sum(vol[:, None] * x, axis=0) / np.sum(vol)
    R = math.sqrt(np.sum(vol) / math.pi) if dim == 2 else (3.0 * np.sum(vol) / (4.0 * math.pi)) ** (1.0 / 3.0)
    return fl, x, centre, R


def _cubic_grad_factor(r, h, dim):
    """W'(r) / r of the cubic spline (kernels/cubic_spline.hpp), support 2h."""
    q = r / h
    s = 10.0 / (7.0 * math.pi * h * h) if dim == 2 else 1.0 / (math.pi * h**3)
    dw = np.where(q < 1, -3.0 * q + 2.25 * q * q, np.where(q < 2, -0.75 * (2 - q) ** 2, 0.0))
    return s * dw / (h * r)


def _cohesion(case):
    """(s, p_c): the cohesion force's strength (N per pair) and mean-field bulk virial (Pa), as
    kernels/cohesion.hpp derives them: h_c = 2h, n = 1/dx^D."""
    dim = case["case"]["dimension"]
    dx = case["numerics"]["spacing"]
    hc = 2.0 * case["numerics"].get("smoothing_ratio", 1.3) * dx
    U = 1.5 * math.pi
    moment = {2: -U * U + 2.0, 3: -U**3 + 6.0 * U + 6.0, 4: -U**4 + 12.0 * U * U - 24.0}
    force_moment = {k: v / U ** (k + 1) for k, v in moment.items()}
    c = -force_moment[3] / 3.0 if dim == 2 else -math.pi / 8.0 * force_moment[4]
    n = dx ** -dim
    s = case["physics"]["surface_tension"] / (c * n * n * hc ** (dim + 2))
    virial = (math.pi / 2.0 * force_moment[2] if dim == 2 else 2.0 * math.pi / 3.0 * force_moment[3]) * s * n * n * hc ** (dim + 1)
    return s, virial


def _virial_pressures(f, case, inner_mask):
    """The mechanical pressure of the inner fluid, p = sum_i sum_j x_ij . F_ij / (2 D sum_i V_i) over
    its particles i (j: every fluid neighbour), with F_ij the pair forces of the step at rest: the
    symmetric pressure term m_i m_j (p_i/rho_i^2 + p_j/rho_j^2) (-grad_i W_ij) and the cohesion.
    Returns (total, cohesion's part, pressure term's part), each in Pa."""
    from scipy.spatial import cKDTree

    if case["numerics"].get("kernel", "cubic_spline") != "cubic_spline":
        raise RuntimeError("the mechanical pressure is written for the cubic spline only")
    dim = case["case"]["dimension"]
    h = case["numerics"].get("smoothing_ratio", 1.3) * case["numerics"]["spacing"]
    s, _ = _cohesion(case)
    fl = f.fluid()
    x = f.x[fl, :dim]
    m, rho, p = f.arrays["mass"][fl], f.arrays["density"][fl], f.arrays["pressure"][fl]
    pairs = cKDTree(x).query_pairs(2.0 * h, output_type="ndarray")
    i, j = pairs[:, 0], pairs[:, 1]
    r = np.linalg.norm(x[i] - x[j], axis=1)
    w_pressure = -m[i] * m[j] * (p[i] / rho[i] ** 2 + p[j] / rho[j] ** 2) * _cubic_grad_factor(r, h, dim) * r * r
    w_cohesion = s * np.cos(1.5 * math.pi * r / (2.0 * h)) * r
    idx = np.nonzero(inner_mask)[0]
    volume = np.sum(m[idx] / rho[idx])

    def over_inner(w):  # each pair's x_ij . F_ij counted at i and at j
        per = np.bincount(i, w, len(x)) + np.bincount(j, w, len(x))
        return float(np.sum(per[idx]) / (2.0 * dim * volume))

    vp, vc = over_inner(w_pressure), over_inner(w_cohesion)
    return vp + vc, vc, vp


def laplace_disc(run_dir, settled_fraction=0.25):
    """The static drop's inside pressure against the Laplace pressure (analytic.laplace_pressure):
    in each frame of the last quarter of the run, the mean pressure of the fluid particles within
    half the radius of the drop's centroid, averaged over those frames. R is the drop's own radius
    in each frame, sqrt(sum m/rho / pi) (2D) or cbrt(3 sum m/rho / (4 pi)), not the case's (they differ
    by the compression, a few 0.1%). p_outside = 0: the Tait pressure of the free surface."""
    case = run_case(run_dir)
    dim = case["case"]["dimension"]
    sigma = case["physics"]["surface_tension"]
    cohesion = case["physics"].get("surface_tension_model", "csf") == "cohesion"
    all_frames = frames(run_dir)
    t_end = all_frames[-1].time
    late = [f for f in all_frames if f.time >= (1.0 - settled_fraction) * t_end]
    inner, exact, kappa_surface, mechanical = [], [], [], []
    for f in late:
        fl, x, centre, R = _drop_centre_and_radius(f, dim)
        r = np.linalg.norm(x - centre, axis=1)
        p = f.arrays["pressure"][fl]
        inner.append(float(np.mean(p[r < 0.5 * R])))
        exact.append(analytic.laplace_pressure(sigma, R, dim))
        if cohesion:
            mechanical.append(_virial_pressures(f, case, r < 0.5 * R))
        else:
            flag = f.arrays["surface_flag"][fl] > 0.5
            kappa_surface.append(float(np.mean(f.arrays["curvature"][fl][flag]) * R / (dim - 1)))
    p_mean, p_exact = float(np.mean(inner)), float(np.mean(exact))
    out = {
        "t_end": t_end,
        "frames_averaged": len(late),
        "pressure_inner": p_mean,
        "pressure_exact": p_exact,
        "laplace_error": abs(p_mean - p_exact) / p_exact,
        "laplace_signed_error": (p_mean - p_exact) / p_exact,
        # How settled: the spread of the inner pressure over the averaged frames.
        "pressure_spread": (max(inner) - min(inner)) / p_exact,
    }
    if cohesion:
        # The EOS pressure holds the cohesion's bulk tension as well (kernels/cohesion.hpp): compare the
        # mechanical pressure, the virial of every pair force, with the Laplace pressure instead.
        p_mech, virial_cohesion, virial_pressure = (float(np.mean(m)) for m in zip(*mechanical))
        out["pressure_mechanical_inner"] = p_mech
        out["laplace_mechanical_signed_error"] = (p_mech - p_exact) / p_exact
        out["laplace_mechanical_error"] = abs(p_mech - p_exact) / p_exact
        # The same with the EOS pressure taken for the pressure forces' virial.
        out["laplace_eos_plus_virial_signed_error"] = (p_mean + virial_cohesion - p_exact) / p_exact
        out["cohesion_virial_over_exact"] = virial_cohesion / p_exact
        out["pressure_virial_over_eos"] = virial_pressure / p_mean
        out["cohesion_virial_mean_field_over_exact"] = _cohesion(case)[1] / p_exact
    else:
        # The surface particles' mean curvature over the exact one (1/R in 2D, 2/R in 3D: as printed, / (D-1)).
        out["surface_curvature_over_exact"] = float(np.mean(kappa_surface))
    # Clustering: the closest pair over the run (issue 19: users report clumps with pairwise forces).
    out["min_pair_over_dx"] = float(np.nanmin(timeseries(run_dir)["min_pair_distance_over_dx"]))
    if "radius" in case["fluid"][0]:
        nominal = analytic.laplace_pressure(sigma, case["fluid"][0]["radius"], dim)
        out["laplace_error_nominal_radius"] = abs(p_mean - nominal) / nominal
    return out


def _surface_flag(f, case):
    """The engine's free-surface flag (passes/surface_normal.hpp) for a run whose model does not
    write it: div r = -sum_j V_j x_ij . grad_i W_ij below 0.75 D, over the fluid."""
    from scipy.spatial import cKDTree

    dim = case["case"]["dimension"]
    h = case["numerics"].get("smoothing_ratio", 1.3) * case["numerics"]["spacing"]
    fl = f.fluid()
    x = f.x[fl, :dim]
    vol = f.arrays["mass"][fl] / f.arrays["density"][fl]
    pairs = cKDTree(x).query_pairs(2.0 * h, output_type="ndarray")
    i, j = pairs[:, 0], pairs[:, 1]
    r = np.linalg.norm(x[i] - x[j], axis=1)
    g = -_cubic_grad_factor(r, h, dim) * r * r
    div_r = np.bincount(i, g * vol[j], len(x)) + np.bincount(j, g * vol[i], len(x))
    return div_r < 0.75 * dim


def square_to_circle(run_dir):
    """A square patch relaxed by surface tension: how round it ends (the surface particles' distance
    from the centroid, (max - min) / mean and std / mean, in the first and the last frame; a lattice
    square starts at 0.39 and a lattice disc has about 2 dx / R) and its inner pressure as laplace_disc."""
    case = run_case(run_dir)
    dim = case["case"]["dimension"]
    all_frames = frames(run_dir)
    out = {}
    for label, f in (("start", all_frames[0]), ("end", all_frames[-1])):
        fl, x, centre, _ = _drop_centre_and_radius(f, dim)
        flag = f.arrays["surface_flag"][fl] > 0.5 if "surface_flag" in f.arrays else _surface_flag(f, case)
        r = np.linalg.norm(x[flag] - centre, axis=1)
        out[f"radius_spread_{label}"] = float(np.ptp(r) / np.mean(r))
        out[f"radius_std_{label}"] = float(np.std(r) / np.mean(r))
    out.update(laplace_disc(run_dir))
    return out


def _damped_sine_fit(t, y, omega_guess, rate_guess):
    """(omega, rate, residual rms, C, D) of y = exp(-rate t) (A sin omega t + B cos omega t) + C + D t, least
    squares: A, B, C, D solved linearly for each (omega, rate) on a grid that is refined about its best point.
    The drifting offset C + D t takes up a slow change of the shape the drop oscillates about."""
    def residual(omega, rate, coefficients=False):
        e = np.exp(-rate * t)
        basis = np.column_stack([e * np.sin(omega * t), e * np.cos(omega * t), np.ones_like(t), t])
        coef = np.linalg.lstsq(basis, y, rcond=None)[0]
        return coef if coefficients else float(np.sqrt(np.mean((basis @ coef - y) ** 2)))

    omega, rate = omega_guess, rate_guess
    d_omega, d_rate = 0.5 * omega_guess, 0.2 * omega_guess  # +-50% in omega, +-0.2 omega in the rate
    for _ in range(8):  # each round a 41 x 41 grid over two cells of the last; 8 rounds: 1e-9 of the range
        omegas = omega + d_omega * np.linspace(-1.0, 1.0, 41)
        rates = rate + d_rate * np.linspace(-1.0, 1.0, 41)
        err, omega, rate = min((residual(w, r), w, r) for w in omegas for r in rates)
        d_omega, d_rate = 2.0 * d_omega / 40.0, 2.0 * d_rate / 40.0
    coef = residual(omega, rate, coefficients=True)
    return omega, rate, err, float(coef[2]), float(coef[3])


def oscillating_drop(run_dir, mode=2):
    """The mode-2 oscillation of a free drop against Lamb: eps(t) = <x^2 - y^2> / R^2 over the fluid (area
    m / rho weighted, about the centroid; r = R (1 + eps cos 2 theta) has exactly this to first order), R
    the radius of the drop's area in each frame. A damped sine fitted to eps over the whole run gives the
    period and the amplitude's decay rate, against 2 pi / omega (analytic.drop_oscillation_frequency) and
    1 / tau (analytic.drop_oscillation_decay_rate), with an offset drifting linearly in time (reported as
    offset_end). The period is also given from the zero crossings about that offset, as a check of the fit."""
    case = run_case(run_dir)
    dim = case["case"]["dimension"]
    ph = case["physics"]
    rho, sigma, nu = ph["density"], ph["surface_tension"], ph["viscosity"] / ph["density"]
    t, eps, radius = [], [], []
    for f in frames(run_dir):
        fl, x, centre, R = _drop_centre_and_radius(f, dim)
        vol = f.arrays["mass"][fl] / f.arrays["density"][fl]
        d = x - centre
        # 3D: the axisymmetric mode about z, <z^2 - (x^2 + y^2) / 2>; r = R (1 + eps P2) has 3/5 R^2 eps of it.
        anis = d[:, 0] ** 2 - d[:, 1] ** 2 if dim == 2 else (d[:, 2] ** 2 - 0.5 * (d[:, 0] ** 2 + d[:, 1] ** 2)) / 0.6
        t.append(f.time)
        eps.append(float(np.sum(vol * anis) / np.sum(vol)) / R**2)
        radius.append(R)
    t, eps = np.array(t), np.array(eps)
    R = float(np.mean(radius))
    omega0 = analytic.drop_oscillation_frequency(mode, sigma, rho, R, dim)
    rate0 = analytic.drop_oscillation_decay_rate(mode, nu, R, dim)
    omega, rate, rms, offset, drift = _damped_sine_fit(t, eps, omega0, rate0)
    # Zero crossings of eps about the fitted offset, linearly interpolated; half a period apart.
    y = eps - (offset + drift * t)
    k = np.nonzero(np.sign(y[1:]) * np.sign(y[:-1]) < 0)[0]
    crossings = t[k] - y[k] * (t[k + 1] - t[k]) / (y[k + 1] - y[k])
    period_crossings = float(2.0 * np.polyfit(np.arange(len(crossings)), crossings, 1)[0]) if len(crossings) >= 3 else float("nan")
    period, period0 = 2.0 * math.pi / omega, 2.0 * math.pi / omega0
    return {
        "t_end": float(t[-1]),
        "periods_run": float(t[-1] / period0),
        "amplitude_max": float(np.max(np.abs(eps))),
        "period": period,
        "period_theory": period0,
        "period_error": abs(period - period0) / period0,
        "period_signed_error": (period - period0) / period0,
        "period_zero_crossings": period_crossings,
        "decay_rate": rate,
        "decay_rate_theory": rate0,
        "decay_error": abs(rate - rate0) / rate0,
        "decay_signed_error": (rate - rate0) / rate0,
        # Against what the Laplacian viscous form gives (half the physical rate), when the case uses it.
        "decay_over_laplacian_form": rate / analytic.drop_oscillation_decay_rate_laplacian_form(mode, nu, R, dim),
        # The fit's residual over the peak amplitude: how well a single damped mode describes eps.
        "fit_residual": rms / float(np.max(np.abs(eps))),
        # The fitted offset at the end, over the peak amplitude: how far the shape it oscillates about has
        # drifted from the disc (0 in the theory).
        "offset_end": (offset + drift * float(t[-1])) / float(np.max(np.abs(eps))),
        "radius": R,
    }


def _circle_fit(x, y):
    """Least-squares circle through points (Kasa: x^2 + y^2 + a x + b y + c = 0): centre, radius, rms distance."""
    A = np.column_stack([x, y, np.ones_like(x)])
    a, b, c = np.linalg.lstsq(A, -(x**2 + y**2), rcond=None)[0]
    xc, yc = -a / 2.0, -b / 2.0
    R = math.sqrt(xc**2 + yc**2 - c)
    return xc, yc, R, float(np.sqrt(np.mean((np.hypot(x - xc, y - yc) - R) ** 2)))


def _cap_angles(f, wall_y, dx, band):
    """One frame of a 2D drop on the wall y = wall_y: the contact angle (degrees) from its height and base
    (tan(theta/2) = 2 H / base) and from a circle fitted to its surface particles more than `band` above
    the wall (cos theta = (wall_y - y_centre) / R). The interface lies half a spacing beyond the outermost
    particle centres, as a lattice block's cells end dx/2 beyond its outer rows: H = max y + dx/2, the base
    the first row's (y < dx) extent + dx, the fitted radius + dx/2."""
    fl = f.fluid()
    x, y = f.x[fl, 0], f.x[fl, 1] - wall_y
    height = float(np.max(y)) + 0.5 * dx
    first_row = y < dx
    base = float(np.ptp(x[first_row])) + dx
    flag = (f.arrays["surface_flag"][fl] > 0.5) & (y > band)
    _, yc, R, rms = _circle_fit(x[flag], y[flag])
    R += 0.5 * dx
    fit = math.degrees(math.acos(max(-1.0, min(1.0, -yc / R))))
    return math.degrees(analytic.cap_angle_from_height_base(height, base)), fit, height, base, R, rms


def sessile_drop(run_dir, settled_fraction=0.25):
    """A drop on a flat wall (a [[wall]] segment with normal +y) against the circular cap of its
    boundary.contact_angle (analytic.circular_cap): the angle from the cap's height and base and from a
    circle fit (_cap_angles), each the mean over the frames of the last quarter of the run; their drift
    (last frame minus the first averaged one) says whether it has settled. The circle fit leaves out the
    band 2h above the wall where the contact-angle pass turns the normal (passes/contact_angle.hpp)."""
    case = run_case(run_dir)
    theta = case.get("boundary", {}).get("contact_angle", 90.0)
    dx = case["numerics"]["spacing"]
    band = 2.0 * case["numerics"]["smoothing_ratio"] * dx
    wall_y = case["wall"][0]["from"][1]
    all_frames = frames(run_dir)
    t_end = all_frames[-1].time
    late = [f for f in all_frames if f.time >= (1.0 - settled_fraction) * t_end]
    rows = np.array([_cap_angles(f, wall_y, dx, band) for f in late])
    last = late[-1]
    fl = last.fluid()
    area = float(np.sum(last.arrays["mass"][fl] / last.arrays["density"][fl]))
    R_cap, half_base_cap, height_cap = analytic.circular_cap(area, math.radians(theta))
    hb, fit = float(np.mean(rows[:, 0])), float(np.mean(rows[:, 1]))
    return {
        "t_end": t_end,
        "frames_averaged": len(late),
        "contact_angle_set": float(theta),
        "angle_start": _cap_angles(all_frames[0], wall_y, dx, band)[0],
        "angle_height_base": hb,
        "angle_circle_fit": fit,
        "angle_error": abs(hb - theta),
        "angle_fit_error": abs(fit - theta),
        "angle_drift": float(rows[-1, 0] - rows[0, 0]),
        "height_over_cap": float(np.mean(rows[:, 2])) / height_cap,
        "base_over_cap": float(np.mean(rows[:, 3])) / (2.0 * half_base_cap),
        "fit_radius_over_cap": float(np.mean(rows[:, 4])) / R_cap,
        "fit_rms_over_radius": float(np.mean(rows[:, 5] / rows[:, 4])),
    }


def dam_break(run_dir):
    case = run_case(run_dir)
    block = case["fluid"][0]
    a = block["max"][0] - block["min"][0]
    g = -case["physics"]["gravity"][1]
    dx = case["numerics"]["spacing"]
    ts = sorted((f.time, float(np.max(f.x[f.fluid(), 0]))) for f in frames(run_dir))
    t = np.array([s for s, _ in ts])
    # Front: the liquid's edge, half a spacing past the last particle centre, from the far wall.
    Z = (np.array([x for _, x in ts]) + 0.5 * dx - block["min"][0]) / a
    T = t * math.sqrt(2 * g / a)
    out = {}
    for name, prefix in (("martin_moyce", "martin_moyce_a=2.25in"), ("koshizuka_oka", "koshizuka_oka")):
        ref = [(Tr, Zr) for Tr, Zr in analytic.surge_front(prefix) if 0.5 <= Tr <= T[-1]]
        rel = [(np.interp(Tr, T, Z) - Zr) / Zr for Tr, Zr in ref]
        out[f"front_rms_{name}"] = float(math.sqrt(np.mean(np.square(rel)))) if rel else float("nan")
    out["T_end"] = float(T[-1])
    return out


def drop_impact(run_dir):
    ts = timeseries(run_dir)
    all_frames = frames(run_dir)
    # width_over_length is already the liquid's extent (particle-centre span plus one spacing),
    # the quantity the reference gives.
    T, W = ts["T"], ts["width_over_length"]
    Tr, Wr = analytic.drop_width()
    sel = (Tr >= 1.0) & (Tr <= min(6.0, T[-1]) + 1e-9)
    rel = (np.interp(Tr[sel], T, W) - Wr[sel]) / Wr[sel]
    k = int(np.argmax(Wr[sel]))
    return {
        "width_rms": float(math.sqrt(np.mean(rel**2))),
        "width_error_at_max_spread": float(abs(rel[k])),
        "T_max_spread": float(Tr[sel][k]),
        "T_end": float(T[-1]),
        "packing_ratio_t_end": packing_ratio(all_frames[0], all_frames[-1], run_case(run_dir)),
    }


# The visco-elastic drop's peak is sought before, its recoil minimum after, the time half-way
# between the reference's (2.25 and 4.20).
OLDROYD_B_DROP_SPLIT_T = 3.2


def drop_impact_oldroydb(run_dir):
    """W/D of the planar Oldroyd-B drop against its VOF reference: the RMS over T in [1, 6] (as the
    Newtonian drop's), the peak (its value and time) and the recoil minimum, each as an error."""
    return _visco_elastic_drop(run_dir, analytic.drop_width_oldroyd_b(), OLDROYD_B_DROP_SPLIT_T, 6.0)


# The sphere's (Figueiredo et al. 2016): peak 1.71 near T = 2.1, recoil 1.45 near T = 3.3; the
# reference ends at T = 4.94.
OLDROYD_B_SPHERE_SPLIT_T = 2.7
OLDROYD_B_SPHERE_END_T = 4.9


def drop_impact_3d_oldroydb(run_dir):
    """The sphere's spread diameter against Figueiredo et al.'s axisymmetric Oldroyd-B drop: as
    drop_impact_oldroydb, over T in [1, 4.9]."""
    return _visco_elastic_drop(run_dir, analytic.drop_diameter_3d_oldroyd_b(), OLDROYD_B_SPHERE_SPLIT_T,
                               OLDROYD_B_SPHERE_END_T)


def main_body(x, support_m):
    """The drop's main body among positions x: the largest set connected through the kernel (pairs
    closer than its support), so that a few particles thrown clear of the drop (they no longer
    interact with it) do not count. A boolean mask over x."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree
    pairs = cKDTree(x).query_pairs(support_m, output_type="ndarray")
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(x), len(x)))
    _, label = connected_components(graph, directed=False)
    return label == np.bincount(label).argmax()


def body_width(frame, support_m):
    """The x-extent of the drop's main body (main_body; the caller adds one spacing)."""
    x = frame.x[frame.fluid()]
    return float(np.ptp(x[main_body(x, support_m), 0]))


def drop_spreading(run_dir):
    """beta_max = D_max / D0 of a drop spreading on a wall (cases/drop_spreading_3d.toml) against the
    Laan et al. 2014 fit and Scheller & Bousfield 1995 (analytic.laan_beta_max, scheller_bousfield_beta_max).
    D in each frame: the mean of the main body's x and y extents (body_width: particles thrown clear do
    not count) plus one spacing; D_max its largest over the frames, and the T where it is reached.
    Re and We from the case's own keys (U the initial speed, D0 the case's reference length)."""
    case = run_case(run_dir)
    dx = case["numerics"]["spacing"]
    support = 2.0 * case["numerics"]["smoothing_ratio"] * dx
    ph = case["physics"]
    D0 = case["case"]["reference_length"]
    U = float(np.linalg.norm(case["fluid"][0]["velocity"]))
    Re = ph["density"] * U * D0 / ph["viscosity"]
    We = ph["density"] * U**2 * D0 / ph["surface_tension"]
    series = []
    for f in frames(run_dir):
        x = f.x[f.fluid()]
        if len(x) == 0:
            continue
        body = x[main_body(x, support)]
        d = 0.5 * (np.ptp(body[:, 0]) + np.ptp(body[:, 1])) + dx
        series.append((f.time / case["case"]["reference_time"], d / D0))
    T, beta = np.array(series).T
    k = int(np.argmax(beta))
    laan = analytic.laan_beta_max(Re, We)
    sb = analytic.scheller_bousfield_beta_max(Re, We)
    return {"Re": Re, "We": We, "P": We * Re**-0.4, "beta_max": float(beta[k]), "T_of_beta_max": float(T[k]),
            "T_end": float(T[-1]), "beta_laan": laan, "laan_error": float(beta[k] / laan - 1.0),
            "beta_scheller_bousfield": sb, "scheller_bousfield_error": float(beta[k] / sb - 1.0),
            # Still spreading at the end: beta_max is then a lower bound.
            "spreading_at_end": float(beta[-1] >= beta[k] - 1e-12)}


def _visco_elastic_drop(run_dir, reference, split_T, end_T):
    """W/D against a reference curve (Tr, Wr): the RMS over T in [1, end_T], the peak over
    [1, split_T] and the recoil minimum over [split_T, end_T]. The same for the main body's width
    (body_width, from the frames) under body_*: the reference has no particles thrown clear."""
    out = _width_against(timeseries(run_dir), reference, split_T, end_T)
    case = run_case(run_dir)
    dx = case["numerics"]["spacing"]
    support = 2.0 * case["numerics"]["smoothing_ratio"] * dx  # both kernels' support is 2h
    D = case["case"]["reference_length"]
    body = [(f.time / case["case"]["reference_time"], (body_width(f, support) + dx) / D) for f in frames(run_dir)]
    out.update({f"body_{k}": v for k, v in _width_against({"T": np.array([t for t, _ in body]),
                                                            "width_over_length": np.array([w for _, w in body])},
                                                           reference, split_T, end_T).items()})
    return out


def _width_against(ts, reference, split_T, end_T):
    T, W = ts["T"], ts["width_over_length"]
    Tr, Wr = reference
    end = min(end_T, T[-1])
    sel = (Tr >= 1.0) & (Tr <= end + 1e-9)
    rel = (np.interp(Tr[sel], T, W) - Wr[sel]) / Wr[sel]
    out = {"width_rms": float(math.sqrt(np.mean(rel**2))), "T_end": float(T[-1])}

    def extreme(lo, hi, pick):
        """(T, W) of the maximum (pick = argmax) or minimum of a curve over [lo, hi]."""
        def at(t, w):
            m = (t >= lo) & (t <= hi + 1e-9)
            k = int(pick(w[m]))
            return t[m][k], w[m][k]
        return at(T, W), at(Tr, Wr)

    if end >= split_T:
        (tp, wp), (tpr, wpr) = extreme(1.0, split_T, np.argmax)
        out.update(peak=float(wp), T_peak=float(tp), peak_error=float(abs(wp - wpr) / wpr),
                   T_peak_error=float(abs(tp - tpr)))
    if end >= end_T - 1e-9:
        (tm, wm), (tmr, wmr) = extreme(split_T, end_T, np.argmin)
        out.update(recoil=float(wm), T_recoil=float(tm), recoil_error=float(abs(wm - wmr) / wmr))
        if "peak" in out:
            # How far the drop draws back from its peak: 0 for a Newtonian drop (its W/D only grows),
            # 0.28 for the planar reference, 0.15 for the sphere's.
            out["recoil_depth"] = float((out["peak"] - wm) / out["peak"])
    for t in (1.8, 2.25, 3.0, 4.2, 6.0, 10.0):
        if t <= T[-1] + 1e-9:
            out[f"W_T{t:g}"] = float(np.interp(t, T, W))
    return out


# The 3D drop is compared from T = 1.5: the VOF drop touches the wall at T = 1.34 and the SPH
# height is the drop's extent (not its top above the wall) before contact.
DROP_3D_FROM_T = 1.5


def drop_impact_3d(run_dir):
    """W/D and H/D of the sphere drop against the axisymmetric VOF reference over T in [1.5, 6]."""
    ts = timeseries(run_dir)
    T, W, H = ts["T"], ts["width_over_length"], ts["height"] / run_case(run_dir)["case"]["reference_length"]
    Tr, Wr, Hr = analytic.drop_width_3d()
    sel = (Tr >= DROP_3D_FROM_T - 1e-9) & (Tr <= min(6.0, T[-1]) + 1e-9)
    rel_w = (np.interp(Tr[sel], T, W) - Wr[sel]) / Wr[sel]
    rel_h = (np.interp(Tr[sel], T, H) - Hr[sel]) / Hr[sel]
    out = {"width_rms": float(math.sqrt(np.mean(rel_w**2))),
           "height_rms": float(math.sqrt(np.mean(rel_h**2))),
           "T_end": float(T[-1]),
           "min_pair_over_dx": float(np.min(ts["min_pair_distance_over_dx"]))}
    for t in (2.0, 3.0, 4.0, 6.0):
        if t <= T[-1] + 1e-9:
            out[f"W_T{t:g}"] = float(np.interp(t, T, W))
            out[f"H_T{t:g}"] = float(np.interp(t, T, H))
    return out


GRAVITY_CURRENT_TIMES_S = (0.5, 1.0, 1.5, 2.0)  # aspect ratio h(0)/x_N 0.20 .. 0.12 (the case file)


def gravity_current(run_dir):
    """Front x_N and RMS half-width sigma of the spreading block against the lubrication PDE solved
    from the same block (scripts/accuracy/lubrication.py), and against the similarity law.
    x_N = half the liquid's width (the timeseries' width: span of fluid centres plus one spacing,
    the drop's W). sigma^2 = sum V x^2 / sum V about the centre of area, V = m / rho (frames).
    Signed relative errors (+ = the SPH current is ahead); the *_worst metrics are the largest |error|
    over the comparison times. *_mobility_ratio: the slope of x_N^5 (sigma^5) against t, the SPH's
    over the PDE's, over the last half of the times: the effective g / (3 nu) over the true one,
    whatever the start did (both grow linearly once similar); the front's is dominated by the
    particles' thin tongue at the contact line, sigma's is the bulk's. flux_ratio_t*: see
    current_flux_ratio. packing_ratio_t_end: see packing_ratio."""
    case = run_case(run_dir)
    block = case["fluid"][0]
    g = -case["physics"]["gravity"][1]
    nu = case["physics"]["viscosity"] / case["physics"]["density"]
    beta = g / (3.0 * nu)
    half_width = 0.5 * (block["max"][0] - block["min"][0])
    height = block["max"][1] - block["min"][1]
    q = half_width * height  # the area on one side of the symmetry plane
    ts = timeseries(run_dir)
    all_frames = frames(run_dir)
    times = [t for t in GRAVITY_CURRENT_TIMES_S if t <= ts["time"][-1] + 1e-9]
    if not times:
        raise RuntimeError(f"{run_dir}: the run ends at {ts['time'][-1]} s, before {GRAVITY_CURRENT_TIMES_S[0]} s")
    chosen = [nearest_frame(all_frames, t) for t in times]
    frame_times = [f.time for f in chosen]
    all_times = sorted(set(times) | set(frame_times))
    fronts, sigmas = lubrication.block_current(half_width, height, beta, all_times, cells_per_half_width=100)
    lub_front = dict(zip(all_times, fronts))
    lub_sigma = dict(zip(all_times, sigmas))
    out = {"q_m2": q, "eta_N": lubrication.ETA_N}
    sph_front = {t: 0.5 * float(np.interp(t, ts["time"], ts["width"])) for t in times}
    sph_sigma = {}
    for t, f in zip(times, chosen):
        fl = f.fluid()
        x = f.x[fl, 0]
        vol = f.arrays["mass"][fl] / f.arrays["density"][fl]
        xc = np.sum(vol * x) / np.sum(vol)
        sigma = math.sqrt(np.sum(vol * (x - xc) ** 2) / np.sum(vol))
        sph_sigma[f.time] = sigma
        out[f"front_error_t{t:g}"] = sph_front[t] / lub_front[t] - 1.0
        out[f"front_error_similarity_t{t:g}"] = sph_front[t] / float(lubrication.similarity_front(t, q, beta)) - 1.0
        out[f"sigma_error_t{f.time:.3g}"] = sigma / lub_sigma[f.time] - 1.0
        out[f"lubrication_front_over_similarity_t{t:g}"] = lub_front[t] / float(lubrication.similarity_front(t, q, beta))
        out[f"flux_ratio_t{t:g}"] = current_flux_ratio(f, beta, case["numerics"]["spacing"])
    out["front_error_worst"] = max(abs(out[f"front_error_t{t:g}"]) for t in times)
    out["sigma_error_worst"] = max(abs(v) for k, v in out.items() if k.startswith("sigma_error_t"))
    late = list(zip(times, chosen))[len(times) // 2:]
    if len(late) >= 2:
        sph_rate = np.polyfit([t for t, _ in late], [sph_front[t] ** 5 for t, _ in late], 1)[0]
        lub_rate = np.polyfit([t for t, _ in late], [lub_front[t] ** 5 for t, _ in late], 1)[0]
        out["front_mobility_ratio"] = float(sph_rate / lub_rate)
        sph_rate = np.polyfit([f.time for _, f in late], [sph_sigma[f.time] ** 5 for _, f in late], 1)[0]
        lub_rate = np.polyfit([f.time for _, f in late], [lub_sigma[f.time] ** 5 for _, f in late], 1)[0]
        out["sigma_mobility_ratio"] = float(sph_rate / lub_rate)
    out["packing_ratio_t_end"] = packing_ratio(all_frames[0], all_frames[-1], case)
    out["t_end"] = float(ts["time"][-1])
    return out


def current_flux_ratio(f, beta, dx):
    """The current's volume flux over the lubrication flux of its own profile, in the bulk: the local
    test of the wall drag. Columns 4 dx wide (both sides folded): h = sum V / width, Q = sum V u / width;
    h^3 = a + b x^2 fitted over 0.15-0.75 x_N (the similarity shape), so the lubrication flux
    beta h^3 (-h_x) = -(2/3) beta b x h. Returns sum Q / sum Q_lubrication over those columns
    (1 = lubrication's drag; < 1 = more drag than a no-slip floor under the particles' own layer)."""
    fl = f.fluid()
    ax = np.abs(f.x[fl, 0])
    u_out = f.arrays["velocity"][fl, 0] * np.sign(f.x[fl, 0])
    vol = f.arrays["mass"][fl] / f.arrays["density"][fl]
    front = float(ax.max()) + 0.5 * dx
    width = 4.0 * dx
    edges = np.arange(0.0, front + width, width)
    centres = 0.5 * (edges[1:] + edges[:-1])
    h = np.histogram(ax, edges, weights=vol)[0] / (2.0 * width)
    flux = np.histogram(ax, edges, weights=vol * u_out)[0] / (2.0 * width)
    bulk = (centres > 0.15 * front) & (centres < 0.75 * front)
    if np.count_nonzero(bulk) < 3:
        return float("nan")
    b, _a = np.polyfit(centres[bulk] ** 2, h[bulk] ** 3, 1)
    lub = -(2.0 / 3.0) * beta * b * centres[bulk] * h[bulk]
    return float(np.sum(flux[bulk]) / np.sum(lub))


def kernel_w(r, h, name):
    """W(r) in 2D of the case's kernel (kernels/*.hpp): support 2h."""
    q = np.asarray(r) / h
    if name == "cubic_spline":
        s = 10.0 / (7.0 * math.pi * h * h)
        return s * np.where(q < 1, 1 - 1.5 * q * q + 0.75 * q**3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0.0))
    s = 7.0 / (4.0 * math.pi * h * h)  # Wendland C2, support 2h
    return s * np.where(q < 2, (1 - 0.5 * q) ** 4 * (2 * q + 1), 0.0)


def packing_ratio(first, last, case):
    """Kernel-summed density sum_j m_j W_ij (all particles) over the particle's own (continuity)
    density, averaged over the fluid of the middle strip (|x - x_mean| below a quarter of the first
    frame's fluid span) at least a kernel support from the strip's lowest and highest fluid
    particle, at the last frame over the same at the first (the lattice's own sum). 1 when the
    particles fill the space their mass says; above 1 when they sit closer than their density says
    (the fluid has lost geometric volume: particle shifting moves particles, not density)."""
    from scipy.spatial import cKDTree

    dx = case["numerics"]["spacing"]
    h = case["numerics"].get("smoothing_ratio", 1.3) * dx
    name = case["numerics"].get("kernel", "cubic_spline")
    half_strip = 0.25 * float(np.ptp(first.x[first.fluid(), 0]))

    def ratio(fr):
        x = fr.x[:, :2]
        fl = np.nonzero(fr.fluid())[0]
        mid = fl[np.abs(x[fl, 0] - np.mean(x[fl, 0])) < half_strip]
        low, top = float(np.min(x[mid, 1])), float(np.max(x[mid, 1]))
        inner = mid[(x[mid, 1] > low + 2.0 * h) & (x[mid, 1] < top - 2.0 * h)]
        if len(inner) == 0:
            return float("nan")
        tree = cKDTree(x)
        sums = [np.sum(fr.arrays["mass"][nb] * kernel_w(np.linalg.norm(x[nb] - x[i], axis=1), h, name))
                for i in inner for nb in [tree.query_ball_point(x[i], 2.0 * h)]]
        return float(np.mean(np.array(sums) / fr.arrays["density"][inner]))

    return ratio(last) / ratio(first)


CASES = {
    "hydrostatic": hydrostatic,
    "poiseuille": lambda d: startup(d, "poiseuille"),
    "couette": lambda d: startup(d, "couette"),
    "oldroyd_b_poiseuille": oldroyd_b_poiseuille,
    "poiseuille_slip": poiseuille_slip,
    "taylor_green": taylor_green,
    "elliptical_drop": elliptical_drop,
    "dam_break": dam_break,
    "laplace_disc": laplace_disc,
    "laplace_sphere": laplace_disc,  # the same measure in 3D (2 sigma / R)
    "square_to_circle": square_to_circle,
    "oscillating_drop": oscillating_drop,
    "oscillating_drop_3d": oscillating_drop,  # the same measure on the sphere (Lamb's 3D frequency and decay)
    "sessile_drop": sessile_drop,
    "drop_impact": drop_impact,
    "drop_impact_3d": drop_impact_3d,
    "drop_impact_oldroydb": drop_impact_oldroydb,
    "drop_impact_3d_oldroydb": drop_impact_3d_oldroydb,
    "gravity_current": gravity_current,
    "drop_spreading": drop_spreading,
}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", choices=sorted(CASES))
    ap.add_argument("run_dir")
    ap.add_argument("--check", action="append", default=[], metavar="METRIC<=TOL")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    metrics = CASES[args.case](args.run_dir)
    if args.json:
        print(json.dumps(metrics))
    else:
        for k, v in metrics.items():
            print(f"{args.case}: {k} = {v:.6g}" if isinstance(v, float) else f"{args.case}: {k} = {v}")
    failed = False
    for check in args.check:
        op = "<=" if "<=" in check else ">="
        if op not in check:
            sys.exit(f"measure.py: --check {check!r}: expected METRIC<=TOL or METRIC>=TOL")
        metric, tol = check.split(op)
        value = metrics.get(metric)
        ok = value is not None and math.isfinite(value) and (value <= float(tol) if op == "<=" else value >= float(tol))
        print(f"check {metric} = {value} {op} {tol}: {'ok' if ok else 'FAIL'}")
        failed = failed or not ok
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
