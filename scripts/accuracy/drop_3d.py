"""The sphere drop's accuracy report: W/D and H/D against the axisymmetric VOF, one row per run.

Used by bench/accuracy (its drop_impact_3d rows) and by bench/accuracy_3d (run folders written
by `sph run`, e.g. a long series run by hand, each with its log beside it).
"""
import json
import math

import numpy as np

import analytic

TIMES = (2.0, 3.0, 4.0, 6.0)


def row_cells(m):
    """W/D and H/D at TIMES ("-" past the run's end) from a measure.drop_impact_3d result."""
    ws = " / ".join(f"{m[f'W_T{t:g}']:.3f}" if f"W_T{t:g}" in m else "-" for t in TIMES)
    hs = " / ".join(f"{m[f'H_T{t:g}']:.3f}" if f"H_T{t:g}" in m else "-" for t in TIMES)
    return ws, hs


def table_lines(entries, orders):
    """entries: dicts with option, spacing_m, particles, steps, wall_s, threads, metrics (a
    measure.drop_impact_3d result with peak_rss_mib where known). orders(series) -> (steps, slope)."""
    Tr, Wr, Hr = analytic.drop_width_3d()
    ref = " / ".join(f"{float(np.interp(t, Tr, Wr)):.3f}" for t in TIMES)
    ref_h = " / ".join(f"{float(np.interp(t, Tr, Hr)):.3f}" for t in TIMES)
    out = [f"| option | D/dx | particles | steps | threads | wall (s) | peak memory (MiB) | W/D at T = 2/3/4/6 "
           f"(VOF {ref}) | H/D at T = 2/3/4/6 (VOF {ref_h}) | W/D RMS | H/D RMS | min pair / dx |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for option in dict.fromkeys(e["option"] for e in entries):
        series = sorted((e for e in entries if e["option"] == option), key=lambda e: -e["spacing_m"])
        for e in series:
            m = json.loads(e["metrics"]) if isinstance(e["metrics"], str) else e["metrics"]
            ws, hs = row_cells(m)
            mem = f"{m['peak_rss_mib']:.0f}" if m.get("peak_rss_mib") else "-"
            out.append(f"| {option} | {0.02 / e['spacing_m']:.0f} | {e['particles']} | {e['steps']} | "
                       f"{e.get('threads', '')} | {e['wall_s']:.0f} | {mem} | {ws} | {hs} | "
                       f"{100 * m['width_rms']:.2f}% | {100 * m['height_rms']:.2f}% | {m['min_pair_over_dx']:.3f} |")
        if len(series) >= 2:
            steps, slope = orders([{"spacing_m": e["spacing_m"], "error": (json.loads(e["metrics"]) if isinstance(
                e["metrics"], str) else e["metrics"])["width_rms"]} for e in series])
            fit = "" if math.isnan(slope) else f" (fit {slope:.2f})"
            out.append(f"| {option}: observed order of the W/D RMS between spacings | | | | | | | "
                       f"{', '.join(f'{x:.2f}' for x in steps)}{fit} | | | | |")
    return out


def plot(curves, path):
    """curves: [(series name, D/dx label, T, W/D, H/D)]; one row of panels (W, H) per series."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    Tr, Wr, Hr = analytic.drop_width_3d()
    series = list(dict.fromkeys(c[0] for c in curves))
    fig, axes = plt.subplots(len(series), 2, figsize=(12, 3.6 * len(series)), squeeze=False)
    for (ax_w, ax_h), name in zip(axes, series):
        ax_w.plot(Tr, Wr, "k-", lw=2, label="axisymmetric VOF (finest)")
        ax_h.plot(Tr, Hr, "k-", lw=2, label="axisymmetric VOF (finest)")
        for s, label, T, W, H in curves:
            if s == name:
                ax_w.plot(T, W, "-", label=label)
                ax_h.plot(T, H, "-", label=label)
        for ax, what in ((ax_w, "W / D"), (ax_h, "H / D")):
            ax.set_title(f"{name}: {what}", fontsize=10)
            ax.set_xlim(0, 6.5)
            ax.set_xlabel("T = t U / D")
            ax.set_ylabel(what)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
