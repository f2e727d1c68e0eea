"""Analytic solutions and reference data the validation cases are measured against.

Reference tables live in cases/reference/ (copied with their provenance headers).
"""
import csv
import math
from pathlib import Path

import numpy as np

REFERENCE = Path(__file__).resolve().parent.parent.parent / "cases" / "reference"


def read_table(name):
    """A reference CSV (comment lines start with #) as a list of dicts of strings."""
    with open(REFERENCE / name) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


# --- Start-up flows between plates (Morris, Fox & Zhu 1997, eqs. 21-22) ------------------------
PLATE_GAP_M = 1.0e-3
NU_M2S = 1.0e-6
FORCE_MS2 = 2.0e-4
PLATE_SPEED_MS = 2.5e-5
SERIES_TERMS = 200


def poiseuille(y, t, L=PLATE_GAP_M, nu=NU_M2S, F=FORCE_MS2):
    """v_x(y, t) from rest, plates at y = 0 and L, body force F; t = inf gives the steady state."""
    y = np.asarray(y, dtype=float)
    v = F / (2 * nu) * y * (L - y)
    if math.isinf(t):
        return v
    for n in range(SERIES_TERMS):
        m = 2 * n + 1
        v -= 4 * F * L**2 / (nu * math.pi**3 * m**3) * np.sin(math.pi * y * m / L) * math.exp(-(m * math.pi) ** 2 * nu * t / L**2)
    return v


def couette(y, t, L=PLATE_GAP_M, nu=NU_M2S, V0=PLATE_SPEED_MS):
    """v_x(y, t) from rest, bottom plate fixed, top plate at V0 from t = 0."""
    y = np.asarray(y, dtype=float)
    v = V0 * y / L
    if math.isinf(t):
        return v
    for n in range(1, SERIES_TERMS):
        v += 2 * V0 / (n * math.pi) * (-1) ** n * np.sin(n * math.pi * y / L) * math.exp(-nu * (n * math.pi) ** 2 * t / L**2)
    return v


def startup_table(case):
    """{t: (y/L array, v array)} of the tabulated series solution for 'poiseuille' or 'couette'."""
    out = {}
    for row in read_table("poiseuille_couette_startup_analytic_morris1997.csv"):
        if row["case"] != case:
            continue
        t = float(row["t_s"])
        out.setdefault(t, ([], []))
        out[t][0].append(float(row["y_over_L"]))
        out[t][1].append(float(row["vx_m_per_s"]))
    return {t: (np.array(a), np.array(b)) for t, (a, b) in out.items()}


def check_series_against_table(case):
    """Largest difference between our series and the tabulated one, over the table's largest speed."""
    fn = poiseuille if case == "poiseuille" else couette
    worst, vmax = 0.0, 0.0
    for t, (yl, v) in startup_table(case).items():
        worst = max(worst, float(np.max(np.abs(fn(yl * PLATE_GAP_M, t) - v))))
        vmax = max(vmax, float(np.max(np.abs(v))))
    return worst / vmax


# --- Taylor-Green vortex --------------------------------------------------------------------------
def taylor_green_velocity(x, y, t, U, L, nu):
    """(u, v) of the decaying vortex with period L, x and y measured from the box's corner."""
    k = 2 * math.pi / L
    decay = math.exp(-2 * nu * k * k * t)
    return (-U * decay * np.cos(k * x) * np.sin(k * y), U * decay * np.sin(k * x) * np.cos(k * y))


# --- Elliptical drop ----------------------------------------------------------------------------------
def ellipse_semi_axes(t):
    """(a, b) from Monaghan's ODE, interpolated in the tabulated RK4 solution."""
    rows = read_table("elliptical_drop_monaghan1994_ode.csv")
    ts = np.array([float(r["t_s"]) for r in rows])
    a = np.array([float(r["a_x_semiaxis"]) for r in rows])
    b = np.array([float(r["b_y_semiaxis"]) for r in rows])
    return float(np.interp(t, ts, a)), float(np.interp(t, ts, b))


# --- Dam break ------------------------------------------------------------------------------------------
def surge_front(dataset_prefix="martin_moyce"):
    """[(T, Z)] of the experiments whose dataset name starts with the prefix."""
    return [(float(r["T"]), float(r["Z"])) for r in read_table("dambreak_surge_front_experiments.csv")
            if r["dataset"].startswith(dataset_prefix)]


# --- Drop impact -------------------------------------------------------------------------------------------
def drop_width():
    """(T, W/D) of the VOF reference: the finest column, the coarser one where the finest is nan."""
    T, W = [], []
    for row in read_table("drop_width_2d_newtonian_vof.csv"):
        w = float(row["W_over_D_finest"])
        if math.isnan(w):
            w = float(row["W_over_D_coarser"])
        T.append(float(row["T"]))
        W.append(w)
    return np.array(T), np.array(W)


def drop_width_3d():
    """(T, W/D, H/D) of the axisymmetric (sphere) VOF reference, finest grid level."""
    rows = read_table("drop_diameter_axisym_newtonian_vof.csv")
    T = np.array([float(r["T"]) for r in rows])
    W = np.array([float(r["W_over_D_finest"]) for r in rows])
    H = np.array([float(r["H_over_D_finest"]) for r in rows])
    return T, W, H


def drop_width_levels():
    """(T, W/D at D/64, W/D at D/128) of the VOF reference where both grid levels are given: its own
    change over its last halving of the grid, to set beside the SPH's."""
    T, coarse, fine = [], [], []
    for row in read_table("drop_width_2d_newtonian_vof.csv"):
        w = float(row["W_over_D_finest"])
        if not math.isnan(w):
            T.append(float(row["T"]))
            coarse.append(float(row["W_over_D_coarser"]))
            fine.append(w)
    return np.array(T), np.array(coarse), np.array(fine)
