#!/usr/bin/python3
"""The Weber axis of the stability map (issue 19): `bench/stability --weber`.

The paper's drop (cases/drop_impact.toml: D = 2 cm at U = 1 m/s, rho = 1000 kg/m^3) at Re = rho U D / eta
= 100 (eta = 0.2 Pa s, not the case file's Re = 5) with surface tension for We = rho U^2 D / sigma in
{10, 30, 100, 300, 1000} (sigma = 2 ... 0.02 N/m) and without it (We = inf, the reference: what fails
there is not surface tension's), on a wall 10 D long (the case file's is 4 D) in a box 11 D either
side of the centre. For the case file's numerics (no particle shifting) and with particle
shifting (A = 4), at --spacing values (default 0.8 and 0.4 mm), to T = t U / D = 4 (--end), 1 thread a
run, the health monitor at its defaults (with surface tension on it also fails a fluid pair below 0.3 dx).

Per run: finished or the health monitor's first failing reason (bench/stability.py's classes) and
the T it stopped at; finished runs are "sound" when the smallest pair distance stays above 0.5 dx and no particle is inside the wall in any sample (bench/stability.py's criteria); the
binding time-step limit at the start (`sph run`'s printed limits), the largest W/D, the smallest pair
distance over dx in the samples, and the wall time.
Writes bench/results/stability_weber.csv and .md.
usage: bench/stability --weber [--jobs N] [--spacing DX ...] [--end T]
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "scripts", "accuracy"))
import measure  # noqa: E402
from stability import MIN_PAIR, classify, run_sweep, write_csv  # noqa: E402

CASE = os.path.join(ROOT, "cases", "drop_impact.toml")
RHO, U, D = 1000.0, 1.0, 0.02  # the case file's density (kg/m^3), impact speed (m/s) and diameter (m)
REYNOLDS = 100.0
WEBER = [math.inf, 10.0, 30.0, 100.0, 300.0, 1000.0]
CURES = {"none": [], "shifting 4": ["numerics.particle_shifting=4"]}
# The wall 10 D long and the box beyond it: at Re = 100 the drop spreads past the case file's 4 D
# wall and leaves its box, which says nothing of stability.
WIDE = ["wall.0.from=[-0.1,0.0]", "wall.0.to=[0.1,0.0]", "domain.min=[-0.11,-0.002]", "domain.max=[0.11,0.06]"]
FIELDS = ["cure", "spacing_m", "We", "sigma_Nm", "outcome", "reason", "cause", "T_reached", "binding_limit",
          "min_pair_over_dx", "T_pair_below_0.3dx", "inside_walls", "peak_width_over_D", "wall_s"]
CLUSTERED_DX = 0.3  # the health monitor's clustering bound (engine/diagnostics.hpp), for the runs without sigma


def run_one(sph, work, job):
    cure, dx, we, end_T = job
    sigma = 0.0 if math.isinf(we) else float(f"{RHO * U * U * D / we:.6g}")  # readable in the messages
    name = f"{cure.replace(' ', '_')}_{dx}_{we}"
    out = os.path.join(work, name)
    sets = [f"physics.viscosity={RHO * U * D / REYNOLDS!r}", f"physics.surface_tension={sigma!r}",
            f"numerics.spacing={dx!r}", f"time.end={end_T * D / U!r}", f"output.interval={end_T * D / U / 4!r}"]
    sets += WIDE + CURES[cure]
    cmd = [sph, "run", CASE, "--threads", "1", "--out", out] + [a for s in sets for a in ("--set", s)]
    t0 = time.time()
    proc = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, OMP_WAIT_POLICY="passive"))
    row = {"cure": cure, "spacing_m": dx, "We": we, "sigma_Nm": sigma, "wall_s": round(time.time() - t0, 1)}
    # 3: stopped by the health monitor (its timeseries is kept); anything else is an input error,
    # which the sweep must not hide.
    if proc.returncode not in (0, 3) or not os.path.exists(os.path.join(out, "timeseries.csv")):
        sys.exit(f"{' '.join(cmd)}: exit {proc.returncode}\n{proc.stderr}")
    m = re.search(r"\(binding: (\w+)\)", proc.stdout)
    row["binding_limit"] = m.group(1) if m else ""
    ts = measure.timeseries(out)
    row["T_reached"] = round(float(ts["T"][-1]), 3)
    row["min_pair_over_dx"] = round(float(min(ts["min_pair_distance_over_dx"])), 3)
    row["inside_walls"] = int(max(ts["inside_walls"]))
    # When the samples first hold a pair that close: with no sigma nothing stops the run there.
    below = [T for T, r in zip(ts["T"], ts["min_pair_distance_over_dx"]) if r < CLUSTERED_DX]
    row["T_pair_below_0.3dx"] = round(float(below[0]), 3) if below else ""
    row["peak_width_over_D"] = round(float(max(ts["width_over_length"])), 3)
    if proc.returncode == 0:
        sound = row["min_pair_over_dx"] > MIN_PAIR and row["inside_walls"] == 0
        row["outcome"], row["reason"], row["cause"] = ("sound" if sound else "unsound"), "", ""
    else:
        row["outcome"] = "failed"
        row["reason"] = classify(proc.stderr)
        m = re.search(r"likely cause: (.*)\.\n", proc.stderr)
        row["cause"] = m.group(1) if m else ""
    shutil.rmtree(out, ignore_errors=True)
    return row


def we_label(we):
    return "no sigma" if math.isinf(we) else f"We = {we:g}"


def write_md(rows, path, wall_s, jobs, end_T):
    wes = [w for w in WEBER if any(r["We"] == w for r in rows)]
    lines = ["# Stability map: the Weber axis (the drop at Re = 100 with surface tension)", "",
             f"Reproduce: `bench/stability --weber` (bench/stability_weber.py; grid and criteria in its docstring). "
             f"{len(rows)} runs to T = {end_T:g}, {wall_s:.0f} s wall on {jobs} parallel runs x 1 thread (the project's "
             "2-core VM, shared).", "",
             "Outcome: **sound** = reached T_end with the smallest pair distance > 0.5 dx and no particle in the "
             "wall; **unsound** = reached it without that; **failed** = stopped by the health monitor (its first "
             "reason, the T it stopped at). Each cell: outcome, the largest W/D, the smallest pair distance in the "
             "samples (dx; and from which T a sample held one below 0.3 dx, where the monitor did not stop the run "
             "for it), the binding dt limit at the start, wall time.", "",
             "| cure | dx (mm) | " + " | ".join(we_label(w) for w in wes) + " |",
             "|---|---|" + "---|" * len(wes)]
    keys = sorted({(r["cure"], r["spacing_m"]) for r in rows}, key=lambda k: (k[0], -k[1]))
    for cure, dx in keys:
        cells = []
        for we in wes:
            sel = [r for r in rows if (r["cure"], r["spacing_m"], r["We"]) == (cure, dx, we)]
            if not sel:
                cells.append("")
                continue
            r = sel[0]
            head = (f"failed: {r['reason']} at T = {r['T_reached']}" if r["outcome"] == "failed" else r["outcome"])
            first = r["T_pair_below_0.3dx"]
            cells.append(f"{head} (W/D {r['peak_width_over_D']}, min pair {r['min_pair_over_dx']} dx"
                         + (f" from T = {first}" if first != "" and r["reason"] != "clustering" else "")
                         + f", {r['binding_limit']}, {r['wall_s']:g} s)")
        lines.append(f"| {cure} | {dx * 1e3:g} | " + " | ".join(cells) + " |")
    lines += ["", "The likely cause the monitor printed, per failed run:", ""]
    for r in sorted(rows, key=lambda r: (r["cure"], -r["spacing_m"], r["We"])):
        if r["outcome"] == "failed":
            lines.append(f"- {r['cure']}, {r['spacing_m'] * 1e3:g} mm, {we_label(r['We'])}: {r['cause']}")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--weber", action="store_true", help="(the mode bench/stability dispatches on)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--spacing", type=float, nargs="+", default=[8e-4, 4e-4])
    ap.add_argument("--end", type=float, default=4.0, help="T = t U / D to run to")
    a = ap.parse_args()
    # The slow runs (finest spacing, surface tension on) first, so the pool ends together.
    jobs = [(cure, dx, we, a.end) for dx in sorted(a.spacing) for cure in CURES for we in WEBER]
    rows, wall_s = run_sweep(jobs, run_one, a.jobs, "sph_stability_we_")
    results = os.path.join(HERE, "results")
    write_csv(rows, os.path.join(results, "stability_weber.csv"), FIELDS)
    write_md(rows, os.path.join(results, "stability_weber.md"), wall_s, a.jobs, a.end)
    print(open(os.path.join(results, "stability_weber.md")).read())


if __name__ == "__main__":
    main()
