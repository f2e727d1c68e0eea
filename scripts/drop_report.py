#!/usr/bin/python3
"""Width of the drop against the VOF reference, from a run folder's timeseries.csv.

usage: /usr/bin/python3 scripts/drop_report.py RUN_DIR [RUN_DIR ...] [--png FILE] [--label L ...]

Prints a Markdown table of W/D at T = 1, 1.5, 2, 3, 4, 5, 6 for each run beside the reference
(finest column of cases/reference/drop_width_2d_newtonian_vof.csv; for a 3D run, case.dimension
= 3 in the first run's case.toml, of drop_diameter_axisym_newtonian_vof.csv), the relative error at each T,
and the RMS relative error over T in [1, 6] (on the reference's 0.05 grid, run interpolated).
With --png, also plots W/D against T for every run and the reference. Without --label, each
run is labelled with its spacing from its case.toml (the folder name if there is none).
"""
import argparse
import csv
import math
import os
import sys
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCES = {  # case.dimension: (reference file, plot title)
    2: ("drop_width_2d_newtonian_vof.csv", "2D viscous drop on a wall (Re = 5, Fr = 2.26)"),
    3: ("drop_diameter_axisym_newtonian_vof.csv", "3D (sphere) viscous drop on a wall (Re = 5, Fr = 2.26)"),
}
TABLE_T = [1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0]


def read_reference(path):
    T, W = [], []
    with open(path) as f:
        rows = [line for line in f if not line.startswith("#")]
    for row in csv.DictReader(rows):
        w = float(row["W_over_D_finest"])
        if math.isnan(w):
            w = float(row["W_over_D_coarser"])
        T.append(float(row["T"]))
        W.append(w)
    return T, W


def read_run(run_dir):
    path = os.path.join(run_dir, "timeseries.csv")
    T, W = [], []
    with open(path) as f:
        for row in csv.DictReader(f):
            T.append(float(row["T"]))
            W.append(float(row["width_over_length"]))
    if not T:
        sys.exit(f"drop_report: {path} has no rows")
    return T, W


def dimension(run_dir):
    try:
        with open(os.path.join(run_dir, "case.toml"), "rb") as f:
            return int(tomllib.load(f)["case"]["dimension"])
    except (OSError, KeyError, ValueError, tomllib.TOMLDecodeError):
        return 2


def default_label(run_dir):
    try:
        with open(os.path.join(run_dir, "case.toml"), "rb") as f:
            return f"dx={1e3 * float(tomllib.load(f)['numerics']['spacing']):g}mm"
    except (OSError, KeyError, ValueError, tomllib.TOMLDecodeError):
        return os.path.basename(os.path.normpath(run_dir))


def interp(ts, ws, t):
    if t < ts[0] or t > ts[-1] + 1e-9:
        return float("nan")
    lo, hi = 0, len(ts) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if ts[mid] <= t:
            lo = mid
        else:
            hi = mid
    if ts[hi] == ts[lo]:
        return ws[lo]
    a = (t - ts[lo]) / (ts[hi] - ts[lo])
    return ws[lo] + a * (ws[hi] - ws[lo])


def rms_error(run, ref):
    errs = []
    for t, w in zip(*ref):
        if 1.0 - 1e-9 <= t <= 6.0 + 1e-9:
            v = interp(run[0], run[1], t)
            if not math.isnan(v):
                errs.append((v - w) / w)
    return math.sqrt(sum(e * e for e in errs) / len(errs)) if errs else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--label", nargs="*", default=None)
    ap.add_argument("--png", default=None)
    args = ap.parse_args()
    labels = args.label if args.label else [default_label(r) for r in args.runs]
    if len(labels) != len(args.runs):
        sys.exit(f"drop_report: {len(args.runs)} runs but {len(labels)} labels")
    dim = dimension(args.runs[0])
    if dim not in REFERENCES:
        sys.exit(f"drop_report: {args.runs[0]}: case.dimension = {dim}, no reference for it")
    reference_file, plot_title = REFERENCES[dim]
    ref = read_reference(os.path.join(HERE, "..", "cases", "reference", reference_file))
    runs = [read_run(r) for r in args.runs]

    head = "| T | reference W/D |" + "".join(f" {l} W/D | error |" for l in labels)
    print(head)
    print("|" + "---|" * (2 + 2 * len(runs)))
    for t in TABLE_T:
        w_ref = interp(ref[0], ref[1], t)
        cells = [f"{t:g}", f"{w_ref:.3f}"]
        for run in runs:
            v = interp(run[0], run[1], t)
            cells += [f"{v:.3f}", f"{100 * (v - w_ref) / w_ref:+.1f}%"]
        print("| " + " | ".join(cells) + " |")
    for label, run in zip(labels, runs):
        print(f"\n{label}: RMS relative error of W/D over T in [1, 6]: {100 * rms_error(run, ref):.2f}%")

    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=110)
        ax.plot(ref[0], ref[1], "k-", lw=2, label="VOF reference (Basilisk, D/128)")
        for label, run in zip(labels, runs):
            ax.plot(run[0], run[1], "--", lw=1.5, label=f"sph {label}")
        ax.set_xlim(0, max(6.0, max(r[0][-1] for r in runs)))
        ax.set_xlabel("T = t V / D")
        ax.set_ylabel("W / D")
        ax.set_title(plot_title)
        ax.grid(alpha=0.3)
        ax.legend(loc="lower right", fontsize=8)
        fig.tight_layout()
        fig.savefig(args.png)
        print(f"\nwrote {args.png}")


if __name__ == "__main__":
    main()
