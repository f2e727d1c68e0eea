#!/usr/bin/python3
"""Stability sweep of the drop scene (issue 6): one command, `bench/stability`.

Grid: impact speed U in {0.5, 1, 2, 5, 10} m/s, viscosity eta in {4, 0.4, 0.04, 0.001} Pa s,
fixed dt in {0.5, 0.9, 1.0, 1.5} x the engine's stability limit (of the initial state, as
`sph info` reports it; time.allow_unstable = true lets 1.5 run), spacing dx in {1, 2} mm, and five
option sets: artificial viscosity (av_alpha = 0.05) off/on x density diffusion (delta = 0.1) off/on,
and both on with particle shifting (numerics.particle_shifting = 4).

The scene is the paper's disc (D = 2 cm) starting one spacing above the wall (so the impact starts
at once) with gravity, run to T = t U / D = 1 (the impact and early spreading, where the
pressure peak is). The sound speed is c0 = 20 m/s x max(1, U / 1 m/s): the paper's ratio
c0 / U = 20 keeps the flow weakly compressible (Mach 0.05) at every speed; a fixed c0 = 20 m/s
would fail every 5 and 10 m/s run on density alone and say nothing about the scheme.

Per run: finished or not and why (the health monitor's reason), max |rho/rho0 - 1|, min pair
distance / dx, most particles inside the wall in any sample, energy drift (kinetic + potential +
internal, change over the run / initial kinetic energy), wall time. The health monitor runs with
its defaults (every 20 steps; density deviation above 10% fails).

Writes bench/results/stability.csv, stability.md and stability.png (one panel per option set).
Runs 2 at a time with 1 thread each.  usage: bench/stability [--jobs N] [--quick] [--missing-sets-only]
(--missing-sets-only keeps the rows of option sets already in stability.csv and runs the others.)
"""
import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SPH = os.path.join(ROOT, "build", "sph")
RESULTS = os.path.join(HERE, "results")

SPEEDS = [0.5, 1.0, 2.0, 5.0, 10.0]
VISCOSITIES = [4.0, 0.4, 0.04, 0.001]
DT_FACTORS = [0.5, 0.9, 1.0, 1.5]
SPACINGS = [0.002, 0.001]
# (av_alpha, delta, particle_shifting)
OPTION_SETS = [(0.0, 0.0, 0.0), (0.05, 0.0, 0.0), (0.0, 0.1, 0.0), (0.05, 0.1, 0.0), (0.05, 0.1, 4.0)]
D, R = 0.02, 0.01
# Soundness bounds (the long-run criteria) for the "sound" verdict of a finished run.
MAX_DEV, MIN_PAIR = 0.03, 0.5


def case_text(U, eta, dx, alpha, delta, dt, shift=0.0):
    c0 = 20.0 * max(1.0, U)
    end = D / U
    return f"""[case]
name = "drop"
dimension = 2
reference_time = {D / U!r}
reference_length = {D!r}
[physics]
density = 1000.0
sound_speed = {c0!r}
viscosity = {eta!r}
gravity = [0.0, -9.81]
av_alpha = {alpha!r}
density_diffusion = {delta!r}
[numerics]
spacing = {dx!r}
smoothing_ratio = 1.5
particle_shifting = {shift!r}
[time]
end = {end!r}
dt = {dt if isinstance(dt, str) else repr(dt)}
allow_unstable = true
[domain]
min = [-0.05, -0.002]
max = [0.05, 0.06]
[output]
interval = {end!r}
sample_interval = {end / 50!r}
[[fluid]]
shape = "disc"
centre = [0.0, {R + dx!r}]
radius = {R!r}
velocity = [0.0, {-U!r}]
[[wall]]
shape = "segment"
from = [-0.04, 0.0]
to = [0.04, 0.0]
normal = [0.0, 1.0]
"""


def step_limit(work, U, eta, dx, alpha, delta):
    path = os.path.join(work, f"info_{U}_{eta}_{dx}_{alpha}_{delta}.toml")
    with open(path, "w") as f:
        f.write(case_text(U, eta, dx, alpha, delta, '"auto"'))
    out = subprocess.run([SPH, "info", path], capture_output=True, text=True, check=True).stdout
    m = re.search(r"dt = (\S+) s \(automatic", out)
    return float(m.group(1)), int(re.search(r"= (\d+) particles", out).group(1))


def run_sweep(jobs, run_one, workers, prefix):
    """run_one(sph, work, job) for every job, `workers` at a time, on a private copy of build/sph in a
    temporary folder (removed after): a rebuild during the sweep must not pull the binary from under
    the runs. Returns the rows in the jobs' order and the sweep's wall time (s). Used by the map's
    other axes (stability_weissenberg.py, stability_weber.py)."""
    sph_built = os.path.join(ROOT, "build", "sph")
    if not os.access(sph_built, os.X_OK):
        sys.exit(f"{sph_built} not found: build first (bash scripts/setup.sh)")
    work = tempfile.mkdtemp(prefix=prefix)
    sph = os.path.join(work, "sph")
    shutil.copy2(sph_built, sph)
    t0 = time.time()
    try:
        with ThreadPoolExecutor(max_workers=workers) as pool:
            rows = list(pool.map(lambda j: run_one(sph, work, j), jobs))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return rows, time.time() - t0


def write_csv(rows, path, fields):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)


def classify(stderr):
    if "non-finite" in stderr:
        return "NaN/Inf"
    if "outside the domain" in stderr:
        return "left domain"
    if "through a wall" in stderr:
        return "wall penetration"
    if "density more than" in stderr:
        return "density deviation"
    if "collapsed" in stderr:
        return "dt collapse"
    if "(particle clustering)" in stderr:  # with surface tension only (bench/stability_weber.py)
        return "clustering"
    return "other: " + stderr.strip().splitlines()[-1][:80] if stderr.strip() else "other"


def run_one(work, job):
    U, eta, f, dx, alpha, delta, shift, limit = job
    name = f"U{U}_eta{eta}_f{f}_dx{dx}_a{alpha}_d{delta}_s{shift}"
    path = os.path.join(work, name + ".toml")
    out = os.path.join(work, name)
    with open(path, "w") as fh:
        fh.write(case_text(U, eta, dx, alpha, delta, f * limit, shift))
    t0 = time.time()
    try:
        p = subprocess.run([SPH, "run", path, "--out", out, "--quiet", "--threads", "1"], capture_output=True,
                           text=True, timeout=300, env=dict(os.environ, OMP_WAIT_POLICY="passive"))
        rc, stderr, stdout = p.returncode, p.stderr, p.stdout
    except subprocess.TimeoutExpired:
        rc, stderr, stdout = -1, "timeout after 300 s", ""
    wall = time.time() - t0
    row = dict(speed_ms=U, viscosity_Pas=eta, dt_factor=f, spacing_m=dx, av_alpha=alpha, density_diffusion=delta,
               particle_shifting=shift, dt_s=f * limit, exit_code=rc, wall_s=round(wall, 3))
    if rc == 0:
        row["outcome"], row["reason"] = "finished", ""
    elif rc == 3:
        row["outcome"], row["reason"] = "failed", classify(stderr)
    else:
        row["outcome"], row["reason"] = "error", (stderr.strip().splitlines() or ["?"])[0][:100]
    series = os.path.join(out, "timeseries.csv")
    if os.path.exists(series):
        with open(series) as fh:
            rows = list(csv.DictReader(fh))
        g = lambda r, k: float(r[k])
        e = lambda r: g(r, "kinetic_energy") + g(r, "potential_energy") + g(r, "internal_energy")
        row["T_reached"] = round(g(rows[-1], "T"), 4)
        row["max_density_deviation"] = max(g(r, "max_density_deviation") for r in rows)
        row["min_pair_over_dx"] = min(g(r, "min_pair_distance_over_dx") for r in rows)
        row["max_inside_wall"] = max(int(r["inside_walls"]) for r in rows)
        row["energy_drift"] = (e(rows[-1]) - e(rows[0])) / g(rows[0], "kinetic_energy")
    m = re.search(r"after (\d+) steps", stdout)
    row["steps"] = int(m.group(1)) if m else ""
    if row["outcome"] == "finished":
        sound = (row["max_density_deviation"] < MAX_DEV and row["min_pair_over_dx"] > MIN_PAIR
                 and row["max_inside_wall"] == 0)
        row["outcome"] = "sound" if sound else "finished, unsound"
        if not sound:
            why = []
            if row["max_density_deviation"] >= MAX_DEV:
                why.append("density dev >= 3%")
            if row["min_pair_over_dx"] <= MIN_PAIR:
                why.append("pair < 0.5 dx")
            if row["max_inside_wall"] > 0:
                why.append("inside wall")
            row["reason"] = ", ".join(why)
    shutil.rmtree(out, ignore_errors=True)
    return row


FIELDS = ["av_alpha", "density_diffusion", "particle_shifting", "spacing_m", "speed_ms", "viscosity_Pas", "dt_factor", "dt_s",
          "outcome", "reason", "exit_code", "T_reached", "steps", "max_density_deviation", "min_pair_over_dx",
          "max_inside_wall", "energy_drift", "wall_s"]


def option_set(r):
    """(av_alpha, delta, particle_shifting) of a row; rows from before shifting existed have none."""
    sh = r.get("particle_shifting", 0.0)
    return (r["av_alpha"], r["density_diffusion"], sh if isinstance(sh, float) else 0.0)


def median(rows, key, scale):
    vals = sorted(float(r[key]) * scale for r in rows
                  if r["outcome"] != "failed" and isinstance(r.get(key), float) and math.isfinite(r[key]))
    return f"{vals[len(vals) // 2]:.3g}" if vals else "-"


def write_md(rows, path, total_wall, jobs):
    sets = OPTION_SETS
    with open(path, "w") as f:
        f.write("# Stability sweep of the drop scene\n\n")
        f.write("Reproduce: `bench/stability` (bench/stability.py; grid, scene and criteria in its docstring). "
                f"{len(rows)} runs, {total_wall:.0f} s wall on {jobs} parallel runs x 1 thread "
                "(2-core machine shared with other jobs).\n\n")
        f.write("Outcomes: **sound** = finished with max density deviation < 3%, min pair distance > 0.5 dx and no "
                "particle inside the wall in any sample; **unsound** = finished but one of those violated; "
                "**failed** = stopped by the health monitor (reason given).\n\n")
        f.write("## Counts per option set\n\nMedians over the runs that finished.\n\n"
                "| av_alpha | delta | shifting A | sound | finished, unsound | failed | failure reasons | median min pair/dx | "
                "median max dev (%) | median energy drift (% KE0) |\n"
                "|---|---|---|---|---|---|---|---|---|---|\n")
        for a, d, sh in sets:
            sub = [r for r in rows if option_set(r) == (a, d, sh)]
            reasons = {}
            for r in sub:
                if r["outcome"] == "failed":
                    reasons[r["reason"]] = reasons.get(r["reason"], 0) + 1
            f.write(f"| {a} | {d} | {sh} | {sum(r['outcome'] == 'sound' for r in sub)} | "
                    f"{sum(r['outcome'] == 'finished, unsound' for r in sub)} | "
                    f"{sum(r['outcome'] == 'failed' for r in sub)} | "
                    + ", ".join(f"{k} {v}" for k, v in sorted(reasons.items())) + " | "
                    + " | ".join(median(sub, key, scale) for key, scale in
                                 [("min_pair_over_dx", 1), ("max_density_deviation", 100), ("energy_drift", 100)])
                    + " |\n")
        f.write("\n## Counts per dt factor (all option sets)\n\n| dt / limit | sound | unsound | failed |\n|---|---|---|---|\n")
        for fac in DT_FACTORS:
            sub = [r for r in rows if r["dt_factor"] == fac]
            f.write(f"| {fac} | {sum(r['outcome'] == 'sound' for r in sub)} | "
                    f"{sum(r['outcome'] == 'finished, unsound' for r in sub)} | "
                    f"{sum(r['outcome'] == 'failed' for r in sub)} |\n")
        f.write("\n## Every run\n\n| alpha | delta | shifting | dx (mm) | U (m/s) | eta (Pa s) | dt/limit | outcome | reason | T reached | "
                "max dev (%) | min pair/dx | in wall | energy drift (% KE0) | wall (s) |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        fmt = lambda v, s: (s.format(v) if isinstance(v, float) and math.isfinite(v) else str(v))
        for r in rows:
            f.write(f"| {r['av_alpha']} | {r['density_diffusion']} | {option_set(r)[2]:g} | {r['spacing_m'] * 1e3:g} | {r['speed_ms']:g} | "
                    f"{r['viscosity_Pas']:g} | {r['dt_factor']:g} | {r['outcome']} | {r['reason']} | "
                    f"{r.get('T_reached', '')} | {fmt(100 * r.get('max_density_deviation', float('nan')), '{:.2f}')} | "
                    f"{fmt(r.get('min_pair_over_dx', float('nan')), '{:.3f}')} | {r.get('max_inside_wall', '')} | "
                    f"{fmt(100 * r.get('energy_drift', float('nan')), '{:.2f}')} | {r['wall_s']:.2f} |\n")


def write_png(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap
    code = {"sound": 0, "finished, unsound": 1, "failed": 2, "error": 3}
    cmap = ListedColormap(["#2ca02c", "#ffbf00", "#d62728", "#7f7f7f"])
    fig, axes = plt.subplots(1, len(OPTION_SETS), figsize=(27, 9), sharey=True)
    ylabels = [f"U={U:g} eta={eta:g}" for U in SPEEDS for eta in VISCOSITIES]
    xlabels = [f"{dx * 1e3:g}mm x{fac:g}" for dx in SPACINGS for fac in DT_FACTORS]
    for ax, (a, d, sh) in zip(axes, OPTION_SETS):
        grid = [[math.nan] * len(xlabels) for _ in ylabels]
        text = [[""] * len(xlabels) for _ in ylabels]
        for r in rows:
            if option_set(r) != (a, d, sh):
                continue
            y = SPEEDS.index(r["speed_ms"]) * len(VISCOSITIES) + VISCOSITIES.index(r["viscosity_Pas"])
            x = SPACINGS.index(r["spacing_m"]) * len(DT_FACTORS) + DT_FACTORS.index(r["dt_factor"])
            grid[y][x] = code[r["outcome"]]
            dev, pair = r.get("max_density_deviation"), r.get("min_pair_over_dx")
            ok = lambda v: isinstance(v, float) and math.isfinite(v)
            text[y][x] = (f"{100 * dev:.1f}" if ok(dev) else "") + ("\n" + f"{pair:.2f}" if ok(pair) else "")
        ax.imshow(grid, cmap=cmap, vmin=0, vmax=3, aspect="auto")
        for y, row in enumerate(text):
            for x, t in enumerate(row):
                ax.text(x, y, t, ha="center", va="center", fontsize=5, linespacing=0.9)
        ax.set_xticks(range(len(xlabels)))
        ax.set_xticklabels(xlabels, rotation=90, fontsize=7)
        ax.set_yticks(range(len(ylabels)))
        ax.set_yticklabels(ylabels, fontsize=7)
        ax.set_title(f"av_alpha = {a}, density_diffusion = {d}" + (f", shifting A = {sh:g}" if sh else ""), fontsize=9)
        ax.set_xlabel("spacing x (dt / limit)")
    handles = [plt.Rectangle((0, 0), 1, 1, color=cmap(i)) for i in range(4)]
    fig.legend(handles, ["sound", "finished, unsound", "failed (health monitor)", "error"], loc="lower center", ncol=4)
    fig.suptitle("Drop impact stability map to T = 1 (cell text: max density deviation in %, "
                 "then min pair distance / dx)")
    fig.tight_layout(rect=(0, 0.05, 1, 0.96))
    fig.savefig(path, dpi=110)


def read_rows():
    with open(os.path.join(RESULTS, "stability.csv")) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k, v in r.items():
            if k not in ("outcome", "reason"):
                try:
                    r[k] = int(v) if k in ("exit_code", "steps", "max_inside_wall") else float(v)
                except (ValueError, TypeError):
                    pass
    return rows


def main():
    global SPH
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help="only U = 1, eta = 4 (a smoke test)")
    ap.add_argument("--missing-sets-only", action="store_true",
                    help="keep the rows of the option sets already in stability.csv; run only the others")
    ap.add_argument("--report-only", action="store_true",
                    help="rewrite stability.md and .png from an existing stability.csv without running")
    a = ap.parse_args()
    if a.report_only:
        rows = read_rows()
        with open(os.path.join(RESULTS, "stability.md")) as f:
            m = re.search(r"runs, (\d+) s wall on (\d+)", f.read())
        write_md(rows, os.path.join(RESULTS, "stability.md"), float(m.group(1)), int(m.group(2)))
        write_png(rows, os.path.join(RESULTS, "stability.png"))
        return
    if not os.access(SPH, os.X_OK):
        sys.exit(f"{SPH} not found: build first (bash scripts/setup.sh)")
    speeds, viscs = ([1.0], [4.0]) if a.quick else (SPEEDS, VISCOSITIES)
    work = tempfile.mkdtemp(prefix="sph_stability_")
    # A private copy of the binary: a rebuild during the sweep must not pull it from under the runs.
    shutil.copy2(SPH, os.path.join(work, "sph"))
    SPH = os.path.join(work, "sph")
    t0 = time.time()
    kept, kept_wall = [], 0.0
    if a.missing_sets_only and os.path.exists(os.path.join(RESULTS, "stability.csv")):
        kept = read_rows()
        with open(os.path.join(RESULTS, "stability.md")) as f:
            kept_wall = float(re.search(r"runs, (\d+) s wall", f.read()).group(1))
    done = {option_set(r) for r in kept}
    try:
        jobs = []
        for alpha, delta, shift in OPTION_SETS:
            if (alpha, delta, shift) in done:
                continue
            for dx in SPACINGS:
                for U in speeds:
                    for eta in viscs:
                        limit, _ = step_limit(work, U, eta, dx, alpha, delta)
                        for f in DT_FACTORS:
                            jobs.append((U, eta, f, dx, alpha, delta, shift, limit))
        rows = []
        with ThreadPoolExecutor(max_workers=a.jobs) as pool:
            for k, row in enumerate(pool.map(lambda j: run_one(work, j), jobs)):
                rows.append(row)
                if (k + 1) % 40 == 0:
                    print(f"{k + 1}/{len(jobs)} runs, {time.time() - t0:.0f} s", flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    total = time.time() - t0 + kept_wall  # the kept rows' share: their sweep's wall time
    rows = kept + rows
    os.makedirs(RESULTS, exist_ok=True)
    suffix = "_quick" if a.quick else ""
    with open(os.path.join(RESULTS, f"stability{suffix}.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in FIELDS})
    write_md(rows, os.path.join(RESULTS, f"stability{suffix}.md"), total, a.jobs)
    write_png(rows, os.path.join(RESULTS, f"stability{suffix}.png"))
    print(f"{len(rows)} runs in {total:.0f} s: bench/results/stability{suffix}.csv, .md, .png")


if __name__ == "__main__":
    main()
