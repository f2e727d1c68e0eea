"""Analytic solutions and reference data the validation cases are measured against.

Reference tables live in cases/reference/ (copied with their provenance headers).
`python3 analytic.py` runs `self_check` (the Oldroyd-B start-up series against its published values,
its Newtonian limits and a finite-difference solution) and exits 1 if a check fails.
"""
import csv
import math
import sys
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


# --- Start-up plane Poiseuille flow of an Oldroyd-B fluid (Waters & King 1970) -------------------
# Plates at y = -h and y = +h, rest at t = 0, body force K along x from t = 0. Per unit density:
#   u_t = K + nu_s u_yy + s_y,   s + lam s_t = nu_p u_y   (s = tau_xy,p / rho),
#   T + lam (T_t - 2 u_y s) = 0  (T = tau_xx,p / rho = N1 / rho, tau_yy,p = 0),
# exact for this unidirectional flow (T does not feed back into u). The check case's constants
# (E = lam nu_0 / h^2 = 5.5, beta = nu_s / nu_0 = 1/11) and its published centreline speeds.
OLDROYD_HALF_WIDTH_M = 1.0
OLDROYD_FORCE_MS2 = 5.0
OLDROYD_NU_S_M2S = 0.1
OLDROYD_NU_P_M2S = 1.0
OLDROYD_RELAXATION_S = 5.0
OLDROYD_SERIES_TERMS = 1000
OLDROYD_CENTRELINE_CHECK = ((1.0, "4.840"), (2.0, "7.317"), (5.0, "2.006"), (10.0, "2.686"), (math.inf, "2.2727"))
OLDROYD_PEAK_CHECK = ("2.2", "7.38")  # (t, u) of the centreline overshoot, "about ... near ..."


def _oldroyd_b_modes(t, h, K, nu_s, nu_p, lam, terms):
    """Mode n = 1..terms of the series: k_n, the t = 0 amplitudes A_n (velocity, of cos k y) and
    B_n (shear stress, of sin k y), their time factors a_n(t), b_n(t), and (g, e) the k -> inf limits of
    a_n and b_n (subtracted from the series and added back in closed form, so it converges fast)."""
    nu0 = nu_s + nu_p
    alpha = (2.0 * np.arange(1, terms + 1) - 1.0) * math.pi / 2.0
    k = alpha / h
    A = 2.0 * (-1.0) ** np.arange(terms) * K * h * h / (nu0 * alpha**3)
    B = -nu_p * k * A
    # lam a'' + (1 + lam nu_s k^2) a' + nu_0 k^2 a = 0, a(0) = 1, a'(0) = -nu_0 k^2; roots -p +- q.
    p = (1.0 + lam * nu_s * k * k) / (2.0 * lam)
    q2 = p * p - nu0 * k * k / lam
    over = q2 >= 0.0
    q = np.sqrt(np.where(over, q2, 0.0))
    w = np.sqrt(np.where(over, 0.0, -q2))
    slow = (nu0 * k * k / lam) / (p + q)  # p - q without the cancellation
    qs, ws = np.where(q > 0.0, q, 1.0), np.where(w > 0.0, w, 1.0)
    # ec = e^{-pt} cosh(qt), es = e^{-pt} sinh(qt) / q (cos, sin / w when q^2 < 0)
    ec = np.where(over, 0.5 * (np.exp(-slow * t) + np.exp(-(p + q) * t)), np.exp(-p * t) * np.cos(w * t))
    es = np.where(over, np.where(q > 0.0, np.exp(-slow * t) * -np.expm1(-2.0 * qs * t) / (2.0 * qs), t * np.exp(-p * t)),
                  np.exp(-p * t) * np.sin(ws * t) / ws)
    a = ec + (p - nu0 * k * k) * es
    b = ec + p * es  # b + lam b' = a
    if nu_s > 0.0:
        e = math.exp(-nu0 * t / (lam * nu_s))
        g = -nu_p / nu_s * e
    else:  # upper-convected Maxwell: no limit to subtract, the plain series (slow for the stress)
        e = g = 0.0
    return k, A, B, a, b, g, e


def _oldroyd_b_at(y, t, steady, params, series):
    """A start-up quantity at time t: `steady` at t = inf, 0 (rest) at t <= 0, otherwise
    series(k, A, B, a, b, g, e) of the modes at t (params: h, K, nu_s, nu_p, lam, terms)."""
    if math.isinf(t):
        return steady
    if t <= 0.0:
        return np.zeros_like(y)
    return series(*_oldroyd_b_modes(t, *params))


def oldroyd_b_poiseuille(y, t, h=OLDROYD_HALF_WIDTH_M, K=OLDROYD_FORCE_MS2, nu_s=OLDROYD_NU_S_M2S,
                         nu_p=OLDROYD_NU_P_M2S, lam=OLDROYD_RELAXATION_S, terms=OLDROYD_SERIES_TERMS):
    """v_x(y, t) of the Oldroyd-B start-up, plates at y = -h and +h; t = inf gives K (h^2 - y^2) / (2 nu_0).

    v = v_s - sum_n A_n a_n(t) cos(k_n y), k_n = (2n - 1) pi / (2h), A_n = 2 (-1)^(n+1) K h^2 / (nu_0 alpha_n^3),
    a_n = e^{-p t} [cosh(q t) + (p - nu_0 k^2) sinh(q t) / q], p = (1 + lam nu_s k^2) / (2 lam),
    q^2 = p^2 - nu_0 k^2 / lam (q imaginary: cos and sin, the underdamped modes). Summed as
    (1 - g) v_s - sum_n A_n (a_n - g) cos(k_n y), g = a_inf = -(nu_p / nu_s) e^{-nu_0 t / (lam nu_s)}, so the
    terms fall as n^-5 (1000 terms: truncation below 1e-12 of the peak for t >= 0.01). t <= 0 gives rest."""
    y = np.asarray(y, dtype=float)
    steady = K / (2.0 * (nu_s + nu_p)) * (h * h - y * y)
    return _oldroyd_b_at(y, t, steady, (h, K, nu_s, nu_p, lam, terms), lambda k, A, B, a, b, g, e:
                         (1.0 - g) * steady - np.cos(np.multiply.outer(y, k)) @ (A * (a - g)))


def oldroyd_b_poiseuille_shear_rate(y, t, h=OLDROYD_HALF_WIDTH_M, K=OLDROYD_FORCE_MS2, nu_s=OLDROYD_NU_S_M2S,
                                    nu_p=OLDROYD_NU_P_M2S, lam=OLDROYD_RELAXATION_S, terms=OLDROYD_SERIES_TERMS):
    """d v_x / dy (y, t), the derivative of the series of `oldroyd_b_poiseuille`."""
    y = np.asarray(y, dtype=float)
    steady = -K * y / (nu_s + nu_p)
    return _oldroyd_b_at(y, t, steady, (h, K, nu_s, nu_p, lam, terms), lambda k, A, B, a, b, g, e:
                         (1.0 - g) * steady + np.sin(np.multiply.outer(y, k)) @ (A * k * (a - g)))


def oldroyd_b_poiseuille_shear_stress(y, t, h=OLDROYD_HALF_WIDTH_M, K=OLDROYD_FORCE_MS2, nu_s=OLDROYD_NU_S_M2S,
                                      nu_p=OLDROYD_NU_P_M2S, lam=OLDROYD_RELAXATION_S, terms=OLDROYD_SERIES_TERMS):
    """tau_xy,p / rho (y, t), the polymer shear stress per unit density (m^2/s^2 with K in m/s^2; times rho
    for Pa); the solvent's is nu_s dv_x/dy. t = inf gives -nu_p K y / nu_0.

    tau / rho = s_s - sum_n B_n b_n(t) sin(k_n y), B_n = -nu_p k_n A_n, b_n = e^{-p t} [cosh(q t) + p sinh(q t) / q],
    summed with b_inf = e^{-nu_0 t / (lam nu_s)} taken out as for the velocity (terms fall as n^-4)."""
    y = np.asarray(y, dtype=float)
    steady = -nu_p * K * y / (nu_s + nu_p)
    return _oldroyd_b_at(y, t, steady, (h, K, nu_s, nu_p, lam, terms), lambda k, A, B, a, b, g, e:
                         (1.0 - e) * steady - np.sin(np.multiply.outer(y, k)) @ (B * (b - e)))


def oldroyd_b_poiseuille_normal_stress(y, t, h=OLDROYD_HALF_WIDTH_M, K=OLDROYD_FORCE_MS2, nu_s=OLDROYD_NU_S_M2S,
                                       nu_p=OLDROYD_NU_P_M2S, lam=OLDROYD_RELAXATION_S, terms=OLDROYD_SERIES_TERMS,
                                       rtol=1e-10):
    """(tau_xx,p - tau_yy,p) / rho (y, t), the first normal stress difference per unit density: tau_yy,p = 0
    and dT/dt = 2 v_x,y tau_xy / rho - T / lam from T = 0, integrated in t (solve_ivp, all y at once) with
    the series for v_x,y and tau_xy. t = inf gives 2 lam nu_p (K y / nu_0)^2."""
    from scipy.integrate import solve_ivp
    y = np.asarray(y, dtype=float)
    args = (h, K, nu_s, nu_p, lam, terms)
    if math.isinf(t):
        return 2.0 * lam * nu_p * (K * y / (nu_s + nu_p)) ** 2
    if t <= 0.0:
        return np.zeros_like(y)
    yf = y.ravel()

    def rate(tt, T):
        return 2.0 * oldroyd_b_poiseuille_shear_rate(yf, tt, *args) * oldroyd_b_poiseuille_shear_stress(yf, tt, *args) - T / lam

    scale = 2.0 * lam * nu_p * (K * h / (nu_s + nu_p)) ** 2
    sol = solve_ivp(rate, (0.0, t), np.zeros_like(yf), method="DOP853", rtol=rtol, atol=rtol * scale)
    if not sol.success:
        raise RuntimeError(f"normal stress integration failed: {sol.message}")
    return sol.y[:, -1].reshape(y.shape)


def oldroyd_b_poiseuille_fd(times, cells=400, h=OLDROYD_HALF_WIDTH_M, K=OLDROYD_FORCE_MS2, nu_s=OLDROYD_NU_S_M2S,
                            nu_p=OLDROYD_NU_P_M2S, lam=OLDROYD_RELAXATION_S, rtol=1e-10):
    """The same start-up by finite differences, independently of the series: v at the cells + 1 nodes across
    [-h, h] (v = 0 on the plates), tau_xy / rho and N1 / rho at the cell midpoints, second order in y, BDF in t.
    Returns (y nodes, y midpoints, [(v, tau_xy / rho, N1 / rho) at each of the times])."""
    from scipy.integrate import solve_ivp
    from scipy.sparse import bmat, diags, hstack
    dy = 2.0 * h / cells
    yn = np.linspace(-h, h, cells + 1)
    ym = 0.5 * (yn[1:] + yn[:-1])
    n = cells - 1  # interior nodes
    lap = diags([1.0, -2.0, 1.0], [-1, 0, 1], shape=(n, n)) * (nu_s / dy**2)
    div = diags([-1.0, 1.0], [0, 1], shape=(n, cells)) / dy  # (s_{i+1/2} - s_{i-1/2}) / dy at node i
    grad = diags([1.0, -1.0], [0, -1], shape=(cells, n)) / dy  # (v_{i+1} - v_i) / dy at midpoint i
    linear = bmat([[lap, div], [grad * (nu_p / lam), diags(np.full(cells, -1.0 / lam))]]).tocsr()
    force = np.concatenate([np.full(n, K), np.zeros(cells)])

    def rate(_t, z):
        vs = z[:n + cells]
        s, T = vs[n:], z[n + cells:]
        return np.concatenate([linear @ vs + force, 2.0 * (grad @ vs[:n]) * s - T / lam])

    coupled = hstack([abs(grad), diags(np.ones(cells))])  # T's rate sees v (its gradient) and s
    sparsity = bmat([[linear != 0, None], [coupled, diags(np.ones(cells))]])
    sol = solve_ivp(rate, (0.0, max(times)), np.zeros(n + 2 * cells), method="BDF", t_eval=sorted(times),
                    rtol=rtol, atol=rtol * K * h * h / (nu_s + nu_p), jac_sparsity=sparsity)
    if not sol.success:
        raise RuntimeError(f"finite-difference integration failed: {sol.message}")
    out = {tt: (np.concatenate([[0.0], z[:n], [0.0]]), z[n:n + cells], z[n + cells:]) for tt, z in zip(sorted(times), sol.y.T)}
    return yn, ym, [out[tt] for tt in times]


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


def drop_width_oldroyd_b():
    """(T, W/D) of the planar Oldroyd-B drop's VOF reference (Wi = 1, beta = 0.1), finest level."""
    rows = read_table("drop_width_2d_oldroydB_Wi1_vof.csv")
    return np.array([float(r["T"]) for r in rows]), np.array([float(r["W_over_D_L9"]) for r in rows])


def drop_diameter_3d_oldroyd_b():
    """(T, spread diameter / D) of Figueiredo et al. 2016's axisymmetric Oldroyd-B drop (Wi = 1)."""
    rows = read_table("figueiredo2016_axisym_oldroydB_drop_diameter.csv")
    return np.array([float(r["t_nd"]) for r in rows]), np.array([float(r["Dspread_nd"]) for r in rows])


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


# --- Laplace pressure ---------------------------------------------------------------------------------------
def laplace_pressure(sigma, R, dimension):
    """p_inside - p_outside of a static drop of radius R held by surface tension sigma (Young-Laplace):
    sigma / R for a disc (2D), 2 sigma / R for a sphere (3D)."""
    return (1.0 if dimension == 2 else 2.0) * sigma / R


# --- Oscillating drop ----------------------------------------------------------------------------------
def drop_oscillation_frequency(n, sigma, rho, R, dimension):
    """Angular frequency (rad/s) of the inviscid mode-n oscillation of a free drop of radius R (Rayleigh 1879;
    Lamb, Hydrodynamics, 6th ed. 1932, ch. IX): omega^2 = n (n^2 - 1) sigma / (rho R^3) for a disc (2D),
    n (n - 1) (n + 2) sigma / (rho R^3) for a sphere (3D)."""
    shape = n * (n * n - 1) if dimension == 2 else n * (n - 1) * (n + 2)
    return math.sqrt(shape * sigma / (rho * R**3))


def drop_oscillation_decay_rate(n, nu, R, dimension):
    """Decay rate 1/tau (1/s) of the mode-n amplitude of a weakly viscous drop (small Oh): the energy of the
    potential flow phi = A r^n cos(n theta) (2D) or A r^n P_n(cos theta) (3D) over its viscous dissipation
    D = 2 mu int e_ij e_ij dV (Lamb, Hydrodynamics, 1932, art. 355, for the sphere: 1/tau = (n - 1)(2n + 1) nu / R^2).
    2D, derived the same way: for a harmonic u, e_ij e_ij = laplacian(|u|^2) / 2, so D = mu oint d|u|^2/dr ds
    = 4 pi mu n^2 (n - 1) A^2 R^(2n-2); the kinetic energy is rho pi n A^2 R^(2n) / 2. Over a period the
    mean dissipation is half the peak and the total energy is the peak kinetic energy, so the energy
    decays at 4 n (n - 1) nu / R^2 and the amplitude at half that: 1/tau = 2 n (n - 1) nu / R^2 (n = 2:
    4 nu / R^2). The same steps on the sphere's n = 2 flow (-A x, -A y, 2 A z) give Lamb's 5 nu / R^2."""
    return (2 * n * (n - 1) if dimension == 2 else (n - 1) * (2 * n + 1)) * nu / R**2


def drop_oscillation_decay_rate_laplacian_form(n, nu, R, dimension):
    """The decay rate that the Laplacian (Morris 1997) viscous force gives the same drop: half the physical one.
    Its pairwise sum changes the kinetic energy at dE/dt = sum_ij V_i V_j mu (x_ij . grad W_ij / r_ij^2) |v_ij|^2
    (over ordered pairs, mu_i = mu_j), which for the interior pairs tends to -mu int |grad u|^2 dV (the integral
    of W'(s) s_b s_c / s over the support is -delta_bc); for an irrotational u, |grad u|^2 = e_ij e_ij, so it
    dissipates half of the physical 2 mu int e_ij e_ij.
    (The two differ by a surface term: mu laplacian(u) = div(2 mu e) holds in the bulk, but the pair sum has
    no free-surface traction.) The missing pairs across the surface take a little more off, O(h / R)."""
    return 0.5 * drop_oscillation_decay_rate(n, nu, R, dimension)


def laan_beta_max(Re, We):
    """The maximum spreading ratio D_max / D0 of a drop impacting a wall, the experimental fit of
    Laan, de Bruin, Bartolo, Josserand & Bonn 2014 (Phys. Rev. Applied 2, 044018, eq. 3, with their
    fitted A = 1.24): beta_max Re^(-1/5) = P^(1/2) / (A + P^(1/2)), P = We Re^(-2/5); the Pade
    interpolation between the capillary (We^(1/2)) and the viscous (Re^(1/5)) limits."""
    P = We * Re ** -0.4
    return Re ** 0.2 * math.sqrt(P) / (1.24 + math.sqrt(P))


def scheller_bousfield_beta_max(Re, We):
    """The same from Scheller & Bousfield 1995 (AIChE J. 41, 1357): beta_max = 0.61 (Re^2 Oh)^0.166,
    Oh = We^(1/2) / Re."""
    return 0.61 * (Re**2 * math.sqrt(We) / Re) ** 0.166


# --- Sessile drop: a circular cap on a flat wall (2D) -------------------------------------------------------
def circular_cap(area, theta_rad):
    """The 2D cap of area `area` meeting its wall at theta (through the liquid): its radius
    R = sqrt(A / (theta - sin theta cos theta)), base half-width R sin theta and height R (1 - cos theta)."""
    R = math.sqrt(area / (theta_rad - math.sin(theta_rad) * math.cos(theta_rad)))
    return R, R * math.sin(theta_rad), R * (1.0 - math.cos(theta_rad))


def cap_angle_from_height_base(height, base_width):
    """A circular cap's contact angle from its height and base width: tan(theta / 2) = 2 H / base."""
    return 2.0 * math.atan2(2.0 * height, base_width)


# --- Self-check -------------------------------------------------------------------------------------------
def _half_digit(printed):
    """Half a unit of the last printed digit of a number written as a string."""
    return 0.5 * 10.0 ** -(len(printed.split(".")[1]) if "." in printed else 0)


def self_check():
    """The Oldroyd-B series against its published centreline speeds (to their printed digits), its
    Newtonian limits (against `poiseuille`, 1e-6 of the peak speed), its own truncation (1e-8) and a
    finite-difference solution of the same equations (v, tau_xy and N1; second order in y, and v
    Richardson-extrapolated); prints the numbers, returns 1 if any is off."""
    from scipy.optimize import minimize_scalar
    failed = []

    def check(name, ok):
        if not ok:
            failed.append(name)
        return "ok" if ok else "FAILED"

    h = OLDROYD_HALF_WIDTH_M
    print(f"Oldroyd-B start-up: h = {h}, K = {OLDROYD_FORCE_MS2}, nu_s = {OLDROYD_NU_S_M2S}, nu_p = {OLDROYD_NU_P_M2S}, "
          f"lambda = {OLDROYD_RELAXATION_S}, {OLDROYD_SERIES_TERMS} terms")
    for t, printed in OLDROYD_CENTRELINE_CHECK:
        u = float(oldroyd_b_poiseuille(0.0, t))
        print(f"  centreline v at t = {t:<4}: {u:.8f}, published {printed}: {check(f'v(0, {t})', abs(u - float(printed)) <= _half_digit(printed))}")
    peak = minimize_scalar(lambda t: -float(oldroyd_b_poiseuille(0.0, t)), bounds=(1.0, 4.0), method="bounded",
                           options={"xatol": 1e-10})
    t_peak, u_peak = peak.x, -peak.fun
    ok = abs(t_peak - float(OLDROYD_PEAK_CHECK[0])) <= _half_digit(OLDROYD_PEAK_CHECK[0]) and \
        abs(u_peak - float(OLDROYD_PEAK_CHECK[1])) <= _half_digit(OLDROYD_PEAK_CHECK[1])
    print(f"  centreline peak {u_peak:.8f} at t = {t_peak:.6f}, published {OLDROYD_PEAK_CHECK[1]} near {OLDROYD_PEAK_CHECK[0]}: "
          f"{check('peak', ok)}")

    y = np.linspace(-h, h, 201)
    for t in (0.1, 1.0, 2.0, 5.0, 10.0):
        du = float(np.max(np.abs(oldroyd_b_poiseuille(y, t) - oldroyd_b_poiseuille(y, t, terms=4 * OLDROYD_SERIES_TERMS))))
        ds = float(np.max(np.abs(oldroyd_b_poiseuille_shear_stress(y, t)
                                 - oldroyd_b_poiseuille_shear_stress(y, t, terms=4 * OLDROYD_SERIES_TERMS))))
        print(f"  truncation at t = {t:<4}: v {du:.1e}, tau_xy {ds:.1e} (against 4x the terms): {check(f'terms {t}', max(du, ds) <= 1e-8)}")

    nu0 = OLDROYD_NU_S_M2S + OLDROYD_NU_P_M2S
    for label, kw, nu in (("nu_p = 0", dict(nu_p=0.0), OLDROYD_NU_S_M2S), ("lambda = 1e-9", dict(lam=1e-9), nu0)):
        worst = 0.0
        for t in (0.1, 1.0, 2.0, 5.0, 10.0, math.inf):
            newtonian = poiseuille(y + h, t, L=2 * h, nu=nu, F=OLDROYD_FORCE_MS2)
            worst = max(worst, float(np.max(np.abs(oldroyd_b_poiseuille(y, t, **kw) - newtonian)) / np.max(np.abs(newtonian))))
        print(f"  Newtonian limit {label}: worst |v - poiseuille| / max v {worst:.1e}: {check(label, worst <= 1e-6)}")

    times = [1.0, 2.0, 5.0, 10.0]
    fd = {cells: oldroyd_b_poiseuille_fd(times, cells=cells) for cells in (800, 1600)}
    yn, ym, fine = fd[1600]
    picks = np.arange(25, 1600, 50)  # N1 from the series at every 50th midpoint (a time integration each)
    for t, (v, s, T), (vc, _, _) in zip(times, fine, fd[800][2]):
        exact = oldroyd_b_poiseuille(yn, t)
        dv = float(np.max(np.abs(v - exact)))
        dr = float(np.max(np.abs((4.0 * v[::2] - vc) / 3.0 - exact[::2])))  # Richardson, both grids' nodes
        tau = oldroyd_b_poiseuille_shear_stress(ym, t)
        ds = float(np.max(np.abs(s - tau)))
        n1 = oldroyd_b_poiseuille_normal_stress(ym[picks], t)
        dn = float(np.max(np.abs(T[picks] - n1)))
        # second order in y: 1e-7 to 1e-6 of each field's peak at 1600 cells, checked at 1e-5
        ok = dv <= 1e-5 * np.max(exact) and dr <= 1e-7 * np.max(exact) and ds <= 1e-5 * np.max(np.abs(tau)) \
            and dn <= 1e-5 * np.max(n1)
        print(f"  finite differences (1600 cells) at t = {t:<4}: |dv| {dv:.1e} (Richardson with 800: {dr:.1e}), "
              f"|d tau_xy| {ds:.1e}, |d N1| {dn:.1e} of max N1 {np.max(n1):.2f}: {check(f'fd {t}', ok)}")
    print("all ok" if not failed else f"FAILED: {', '.join(failed)}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(self_check())
