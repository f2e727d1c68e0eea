#!/usr/bin/python3
"""bench/results/performance.md (and the PNG plots beside it) from bench/performance.sh's outputs.

usage: /usr/bin/python3 bench/performance_report.py bench/results/performance > bench/results/performance.md
Reads passes.json, brute.json, step.json (sph_bench, medians of repetitions), run_time.txt and
peers.txt from that folder; writes scaling.png and speedup.png there.
"""
import json
import platform
import re
import subprocess
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

folder = Path(sys.argv[1])
root = Path(__file__).resolve().parent.parent


def load(name):
    data = json.load(open(folder / name))
    rows = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        parts = b["run_name"].split("/")
        key = {"family": parts[0], "dim": None, "N": None, "threads": 1}
        for p in parts[1:]:
            if p in ("2d", "3d"):
                key["dim"] = p
            elif p.startswith("N:"):
                key["N"] = int(p[2:])
            elif p.startswith("threads:"):
                key["threads"] = int(p[8:])
        unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
        b["seconds"] = b["real_time"] * unit
        b["cpu_seconds"] = b["cpu_time"] * unit  # the main thread's CPU time
        rows[(key["family"], key["dim"], key["N"], key["threads"])] = b
    return data["context"], rows


ctx, passes = load("passes.json")
_, brute = load("brute.json")
_, step = load("step.json")
run_time = (folder / "run_time.txt").read_text()
peers = (folder / "peers.txt").read_text()


def get(rows, family, dim, n, threads):
    return rows.get((family, dim, n, threads))


def fmt_rate(x):
    return f"{x / 1e6:.3g} M" if x >= 1e5 else f"{x / 1e3:.3g} k"


def cmake_cache(key):
    for line in open(root / "build" / "CMakeCache.txt"):
        if line.startswith(key + ":"):
            return line.split("=", 1)[1].strip()
    return "?"


out = []
w = out.append
cpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
model = re.search(r"Model name:\s*(.*)", cpu).group(1)
compiler = subprocess.run([cmake_cache("CMAKE_CXX_COMPILER"), "--version"], capture_output=True, text=True).stdout.splitlines()[0]
native = cmake_cache("SPH_NATIVE")
w("# Performance: Google Benchmarks, scaling, whole runs, a peer")
w("")
w("Regenerate with `bash bench/performance.sh` (about 5 minutes). Every figure is the median of 3")
w("repetitions (5 for the whole steps, BM_Step) in one `sph_bench` run (random interleaving), wall-clock time (`UseRealTime`),")
w("`OMP_WAIT_POLICY=passive`. The machine is shared (2 cores, several agents): ratios measured in")
w("the same run are more trustworthy than absolute rates; the load average at the start is given.")
w("Under load the wall time of a 1-thread benchmark includes time the process waited for a core;")
w("its CPU time (given beside it as \"CPU ms\") is what the code itself took. For 2 threads the")
w("CPU column is the main thread's CPU time only (its half of the work).")
w("")
w(f"- machine: {model}, {ctx['num_cpus']} cores at {ctx['mhz_per_cpu']} MHz, caches "
  + ", ".join(f"L{c['level']} {c['type'][0].lower()} {c['size'] // 1024} KiB" for c in ctx["caches"]))
w(f"- load average at the start of the pass benchmarks: {', '.join(f'{x:.2f}' for x in ctx['load_avg'])}")
w(f"- compiler: {compiler}; flags `{cmake_cache('CMAKE_CXX_FLAGS_RELEASE')} -Wall -Wextra -ffp-contract=off -fno-math-errno"
  + (" -march=native" if native == "ON" else "") + "`, OpenMP; Google Benchmark "
  + f"(the library reports a {ctx.get('library_build_type', '?')} build; it only times)")
w(f"- date: {ctx['date']}")
w("")

# ---------------------------------------------------------------- floors
drop = {t: get(step, "BM_Step_Drop", None, None, t) for t in (1, 2)}
drop3d = {t: get(step, "BM_Step_Drop3D", None, None, t) for t in (1, 2)}
dam = {(n, t): get(step, "BM_Step_DamBreak2D", None, n, t) for n in (10000, 100000, 1000000) for t in (1, 2)}
ratio_match = re.search(r"ratio sph / PySPH: ([0-9.]+)", peers)
peer_ratio = float(ratio_match.group(1)) if ratio_match else None
ns1e5 = get(brute, "BM_NeighbourSum", "2d", 100000, 2)
bf1e5 = get(brute, "BM_NeighbourSum_BruteForce", "2d", 100000, 2)
mem = {m.group(1): int(m.group(2)) for m in re.finditer(r"^(2D|3D) .*marginal (\d+) B/particle", run_time, re.M)}
peak = {m.group(1): int(m.group(2)) for m in re.finditer(r"^(2D|3D) .*; \d+ particles \d+ kB \((\d+) B/particle\); marginal", run_time, re.M)}


def step_share(b, counter):
    return b[counter] / b["seconds"]


def wall_share(b):  # the wall passes and the activity pass that picks their particles
    return sum(b.get(c, 0.0) for c in ("s_wall_activity", "s_wall_pressure", "s_wall_slip", "s_wall_stress")) / b["seconds"]


def tps(b):  # seconds per particle-step
    return 1.0 / b["items_per_second"]


floors = []
if drop[2]:
    r = drop[2]["items_per_second"]
    floors.append(("BM_Step drop (h/dx = 1.3), 2 threads", ">= 5 M particle-steps/s", f"{r / 1e6:.2f} M", r >= 5e6))
if drop[2]:
    est = drop[2]["particles"] / drop[2]["cpu_seconds"]
    floors.append(("  (estimate: the same from the main thread's CPU time, i.e. without waiting for a core)",
                   ">= 5 M particle-steps/s", f"{est / 1e6:.2f} M", est >= 5e6))
if peer_ratio:
    floors.append(("sph / PySPH, same drop, 2 threads (bench/peers)", ">= 4x", f"{peer_ratio:.2f}x", peer_ratio >= 4))
if drop3d[2]:
    s = wall_share(drop3d[2])
    floors.append(("wall passes' share of a step (3D drop, 2 threads)", "<= 10%", f"{100 * s:.1f}%", s <= 0.10))
if drop[2]:
    s = step_share(drop[2], "s_cell_list")
    floors.append(("cell-list build share of a step (drop, 2 threads)", "<= 10%", f"{100 * s:.1f}%", s <= 0.10))
if dam[(1000000, 2)]:
    s = step_share(dam[(1000000, 2)], "s_cell_list")
    floors.append(("cell-list build share of a step (dam break 1e6, 2 threads)", "<= 10%", f"{100 * s:.1f}%", s <= 0.10))
if ns1e5 and bf1e5:
    x = bf1e5["seconds"] / ns1e5["seconds"]
    floors.append(("cell list vs brute force, N = 1e5 (2D, 2 threads)", ">= 50x", f"{x:.0f}x", x >= 50))
for t in (1, 2):
    if dam[(10000, t)] and dam[(1000000, t)]:
        g = tps(dam[(1000000, t)]) / tps(dam[(10000, t)])
        floors.append((f"time per particle-step, 1e6 / 1e4 (2D dam break, {t} thread{'s' if t > 1 else ''})", "<= 1.3x", f"{g:.2f}x", g <= 1.3))
for n in (100000, 1000000):
    if dam[(n, 1)] and dam[(n, 2)]:
        s = dam[(n, 1)]["seconds"] / dam[(n, 2)]["seconds"]
        floors.append((f"speedup 1 -> 2 threads, BM_Step dam break N = {n:.0e}", ">= 1.8x", f"{s:.2f}x", s >= 1.8))
for dim, limit in (("2D", 400), ("3D", 600)):
    if dim in mem:
        floors.append((f"memory per particle, {dim} (~1e6 particles: marginal RSS; peak RSS / N)", f"<= {limit} B",
                       f"{mem[dim]} B; {peak.get(dim, '?')} B", max(mem[dim], peak.get(dim, 0)) <= limit))
# The hand-written notes (bench/results/performance_notes.md) go above the generated tables.
w(open(root / "bench" / "results" / "performance_notes.md").read().rstrip())
w("")
w("## Floors")
w("")
if ctx["load_avg"][0] > 1.5:  # above ~1 right after a benchmark of this script's own (2 threads) is normal
    w(f"**This run was on a loaded machine** (load average {ctx['load_avg'][0]:.2f} at the start, on "
      f"{ctx['num_cpus']} cores): other processes held cores, so the 2-thread wall times and the speedups "
      "below measure the waiting as much as the code; the CPU-time columns and the 1-thread figures are "
      "what the code itself took.")
    w("")
w("| floor | target | measured | |")
w("|---|---|---|---|")
for name, target, got, ok in floors:
    w(f"| {name} | {target} | {got} | {'met' if ok else '**missed**'} |")
w("")
w("Where the memory goes (measured once, not rerun by this script: `valgrind --tool=massif` of")
w("`sph run bench/cases/block_3d.toml --threads 1 --max-steps 1` with a generic x86-64 build; peak")
w("heap 670 MB for 1.09 M particles, 613 B each, while the first frame is written, before the 3D")
w("list was encoded): neighbour list 279 B (75.5 pairs a fluid particle x 4-byte index, plus 12 B")
w("of per-particle start and count), particle store 209 B (25 doubles: x, v, vPred, dvdt, rho,")
w("rhoPred, drho/dt, p, m, e, de/dt, 6 stress components; kind, 8-byte id), the health monitor's")
w("copy of the last good frame 89 B (x, v, p, rho, m, e, kind, id), cell list ~15 B, the VTU")
w("writer's cell arrays 8 B (every other array is written in place). In 2D the same parts are")
w("~92 + 153 + 73 + ~12 + 8 B. Since then the 3D list holds each neighbour as a 16-bit difference")
w("from the one before (engine/neighbour_list.hpp; the particles are sorted by cell, so nearly all")
w("fit): BM_NeighbourListBuild/3d at 1e5 reports 165 B a fluid particle against 315 B with 4-byte")
w("indices, which is what brought 3D under 600 B. It costs the 3D sweeps 3-7% (a pinned 1-thread")
w("A/B of the two builds); 2D keeps 4-byte indices (no cost, and 2D memory is not short).")
w("")

# ---------------------------------------------------------------- whole steps
w("## Whole steps (BM_Step)")
w("")
w("Items = all particles (fluid, wall, dummy) advanced one step; fluid particle-steps/s counts the fluid")
w("alone, which a large plate does not inflate. Pass columns: share of the step.")
w("")
w("| scene | N (all) | threads | ms/step | CPU ms/step | particle-steps/s | fluid particle-steps/s | ns per particle-step | cell list | neighbour list | velocity gradient | hydro | wall passes | integrate |")
w("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
rows = [("drop, dx = 0.2 mm, h/dx = 1.3", drop[t], t) for t in (1, 2)]
rows += [("drop 3D, dx = 0.8 mm (D/25), h/dx = 1.5", drop3d[t], t) for t in (1, 2)]
rows += [(f"dam break 2D, {n:.0e} fluid", dam[(n, t)], t) for n in (10000, 100000, 1000000) for t in (1, 2)]
for name, b, t in rows:
    if not b:
        continue
    share = lambda c: f"{100 * b.get(c, 0.0) / b['seconds']:.0f}%"
    walls = wall_share(b)
    integrate = (b.get("s_kick_drift", 0.0) + b.get("s_kick", 0.0)) / b["seconds"]
    w(f"| {name} | {b['particles']:.0f} | {t} | {1e3 * b['seconds']:.3g} | {1e3 * b['cpu_seconds']:.3g} | {fmt_rate(b['items_per_second'])} | "
      f"{fmt_rate(b['fluid_particle_steps_per_second'])} | {1e9 * tps(b):.0f} | {share('s_cell_list')} | {share('s_neighbour_list')} | {share('s_velocity_gradient')} | {share('s_hydro')} | "
      f"{100 * walls:.0f}% | {100 * integrate:.0f}% |")
w("")

# ---------------------------------------------------------------- passes
w("## Passes (2D dam break / 3D block on a floor; bench/bench_scenes.hpp)")
w("")
w("Items = fluid particles (wall particles for BM_WallPressure). Pairs = neighbour pairs (i fluid, r < 2h).")
w("Continuity, momentum and energy run fused in one sweep in the engine (BM_Hydro); their own")
w("benchmarks time that sweep compiled with only the one term (energy needs the full pair force).")
w("")
families = ["BM_CellListBuild", "BM_NeighbourListBuild", "BM_NeighbourSum", "BM_EquationOfState", "BM_WallPressure", "BM_VelocityGradient",
            "BM_Continuity", "BM_Momentum", "BM_Energy", "BM_Hydro"]
for dim in ("2d", "3d"):
    w(f"### {dim.upper()}")
    w("")
    w("| benchmark | N | ms (1 thread) | CPU ms (1 thr) | ms (2 threads) | speedup | items/s (2 thr) | pairs/s (2 thr) | pairs/s (1 thr, CPU) |")
    w("|---|---|---|---|---|---|---|---|---|")
    for f in families:
        for n in (10000, 100000, 1000000):
            a, b = get(passes, f, dim, n, 1), get(passes, f, dim, n, 2)
            if not a or not b:
                continue
            pairs = fmt_rate(b["pairs_per_second"]) if "pairs_per_second" in b else ""
            cpu_pairs = ""
            if "pairs_per_second" in a:
                cpu_pairs = fmt_rate(a["pairs_per_second"] * a["seconds"] / a["cpu_seconds"])
            w(f"| {f} | {n:.0e} | {1e3 * a['seconds']:.3g} | {1e3 * a['cpu_seconds']:.3g} | {1e3 * b['seconds']:.3g} | {a['seconds'] / b['seconds']:.2f} | "
              f"{fmt_rate(b['items_per_second'])} | {pairs} | {cpu_pairs} |")
    w("")
    ns = get(passes, "BM_NeighbourSum", dim, 100000, 1)
    if ns:
        w(f"Neighbours per fluid particle {ns['pairs_per_particle']:.1f}; the cell scan looks at "
          f"{ns['candidates_per_pair']:.2f} candidates per neighbour found.")
        w("")

# ---------------------------------------------------------------- baselines and locality
w("## Baselines and variants, same run (ratio = baseline time / engine time)")
w("")
w("| comparison | dim | N | threads | engine ms | baseline ms | ratio | ratio of CPU times |")
w("|---|---|---|---|---|---|---|---|")


def ratio_row(label, rows, fam_engine, fam_base, dim, n, t):
    a, b = get(rows, fam_engine, dim, n, t), get(rows, fam_base, dim, n, t)
    if a and b:
        w(f"| {label} | {dim} | {n:.0e} | {t} | {1e3 * a['seconds']:.3g} | {1e3 * b['seconds']:.3g} | {b['seconds'] / a['seconds']:.2f} | "
          f"{b['cpu_seconds'] / a['cpu_seconds']:.2f} |")


for n, t in ((10000, 1), (10000, 2), (100000, 2)):
    ratio_row("cell list vs brute-force O(N^2) neighbour sum", brute, "BM_NeighbourSum", "BM_NeighbourSum_BruteForce", "2d", n, t)
for dim in ("2d", "3d"):
    for n in (10000, 100000, 1000000):
        for t in (1, 2):
            ratio_row("momentum: SoA cell-sorted vs naive AoS unsorted", passes, "BM_Momentum", "BM_Momentum_NaiveAoS", dim, n, t)
for dim in ("2d", "3d"):
    for n in (10000, 100000, 1000000):
        for t in (1, 2):
            ratio_row("momentum: cell-sorted vs shuffled particles", passes, "BM_Momentum", "BM_Momentum_Shuffled", dim, n, t)
            ratio_row("neighbour sum: cell-sorted vs shuffled", passes, "BM_NeighbourSum", "BM_NeighbourSum_Shuffled", dim, n, t)
for dim in ("2d", "3d"):
    for n in (10000, 100000, 1000000):
        for t in (1, 2):
            ratio_row("hydro sweep: neighbour list vs cell scan", passes, "BM_Hydro", "BM_Hydro_CellScan", dim, n, t)
            ratio_row("velocity gradient: neighbour list vs cell scan", passes, "BM_VelocityGradient", "BM_VelocityGradient_CellScan", dim, n, t)
w("")
w("The list is built once a step (BM_NeighbourListBuild) and then used by both sweeps: per step it")
w("saves (cell-scan sweeps) - (list sweeps) - (list build); see the table below.")
w("")
w("| dim | N | threads | two sweeps by cell scan (ms) | list build + two sweeps over it (ms) | ratio |")
w("|---|---|---|---|---|---|")
for dim in ("2d", "3d"):
    for n in (10000, 100000, 1000000):
        for t in (1, 2):
            cs = [get(passes, f, dim, n, t) for f in ("BM_VelocityGradient_CellScan", "BM_Hydro_CellScan")]
            nl = [get(passes, f, dim, n, t) for f in ("BM_NeighbourListBuild", "BM_VelocityGradient", "BM_Hydro")]
            if all(cs) and all(nl):
                a = sum(b["seconds"] for b in cs)
                b_ = sum(b["seconds"] for b in nl)
                w(f"| {dim} | {n:.0e} | {t} | {1e3 * a:.3g} | {1e3 * b_:.3g} | {a / b_:.2f} |")
w("")
w("| comparison | dim | N | threads | engine ms | baseline ms | ratio | ratio of CPU times |")
w("|---|---|---|---|---|---|---|---|")
for dim in ("2d", "3d"):
    for n in (100000, 1000000):
        ratio_row("hydro sweep: static vs dynamic(64) scheduling", passes, "BM_Hydro", "BM_Hydro_Dynamic", dim, n, 2)
w("")
w("Fusion: the three terms timed separately against the fused sweep (2 threads):")
w("")
w("| dim | N | continuity + momentum + energy (ms) | fused (ms) | saved |")
w("|---|---|---|---|---|")
for dim in ("2d", "3d"):
    for n in (10000, 100000, 1000000):
        parts = [get(passes, f, dim, n, 2) for f in ("BM_Continuity", "BM_Momentum", "BM_Energy")]
        fused = get(passes, "BM_Hydro", dim, n, 2)
        if all(parts) and fused:
            s = sum(p["seconds"] for p in parts)
            w(f"| {dim} | {n:.0e} | {1e3 * s:.3g} | {1e3 * fused['seconds']:.3g} | {100 * (1 - fused['seconds'] / s):.0f}% |")
w("")
w("Work split between the threads: wall-clock speedup 1 -> 2 threads beside the ratio of the")
w("1-thread run's CPU time to the 2-thread run's main-thread CPU time. A CPU ratio of 2 means the")
w("main thread did half the work at its 1-thread speed per item (no slowdown from sharing caches or")
w("memory bandwidth; the other thread's half is not seen by this timer, but the static split gives")
w("it the same amount). A wall speedup far below it is time spent waiting for a core that the")
w("machine's other processes held (load average above): it does not measure the code.")
w("")
w("| benchmark | N | wall speedup | CPU-time ratio |")
w("|---|---|---|---|")
for f, dim in (("BM_NeighbourListBuild", "2d"), ("BM_VelocityGradient", "2d"), ("BM_Hydro", "2d"), ("BM_Hydro", "3d"), ("BM_CellListBuild", "2d")):
    for n in (100000, 1000000):
        a, b = get(passes, f, dim, n, 1), get(passes, f, dim, n, 2)
        if a and b:
            w(f"| {f} {dim} | {n:.0e} | {a['seconds'] / b['seconds']:.2f} | {a['cpu_seconds'] / b['cpu_seconds']:.2f} |")
for n in (10000, 100000, 1000000):
    a, b = dam[(n, 1)], dam[(n, 2)]
    if a and b:
        w(f"| BM_Step dam break 2D | {n:.0e} | {a['seconds'] / b['seconds']:.2f} | {a['cpu_seconds'] / b['cpu_seconds']:.2f} |")
w("")
w("Threading: every force loop is a gather (particle i sums over its neighbours and writes only")
w("row i), so there are no atomics and no reductions across threads; `schedule(static)` hands")
w("each thread one contiguous block of particles, so two threads write the same cache line only")
w("at the one block boundary (no false sharing). The cell list's counting sort uses per-thread")
w("histograms. Results are bitwise identical for 1 and 2 threads: ctest")
w("`Simulation.OneAndTwoThreadsGiveBitwiseIdenticalResults` (120 steps of the drop across a")
w("reorder) and `CellList.SameOrderForAnyThreadCount`.")
w("")

# ---------------------------------------------------------------- plots
fig, ax = plt.subplots(figsize=(6.4, 4.2))
ns_ = [10000, 100000, 1000000]
for t, style in ((1, "o-"), (2, "s-")):
    xs = [dam[(n, t)]["fluid"] for n in ns_ if dam[(n, t)]]
    ys = [1e9 * tps(dam[(n, t)]) for n in ns_ if dam[(n, t)]]
    ax.plot(xs, ys, style, label=f"BM_Step dam break 2D, {t} thread{'s' if t > 1 else ''}")
for f, style in (("BM_Hydro", "^--"), ("BM_VelocityGradient", "v--"), ("BM_CellListBuild", "x--")):
    xs = [n for n in ns_ if get(passes, f, "2d", n, 2)]
    ys = [1e9 / get(passes, f, "2d", n, 2)["items_per_second"] for n in xs]
    ax.plot(xs, ys, style, label=f"{f} 2D, 2 threads")
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_xlabel("fluid particles N")
ax.set_ylabel("ns per particle (per step / per pass)")
ax.set_title("Time per particle-step against N (flat = linear cost)")
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(folder / "scaling.png", dpi=120)

fig, ax = plt.subplots(figsize=(7.5, 4.2))
labels, values = [], []
for f in families + ["BM_Step_DamBreak2D"]:
    for dim in (("2d", "3d") if f != "BM_Step_DamBreak2D" else (None,)):
        for n in (100000, 1000000):
            rows_ = step if f == "BM_Step_DamBreak2D" else passes
            a, b = get(rows_, f, dim, n, 1), get(rows_, f, dim, n, 2)
            if a and b:
                labels.append(f"{f[3:]} {dim or '2d'} {n:.0e}")
                values.append(a["seconds"] / b["seconds"])
ax.barh(range(len(values)), values)
ax.set_yticks(range(len(values)), labels, fontsize=6)
ax.axvline(1.8, color="r", ls="--", label="floor 1.8x")
ax.axvline(2.0, color="k", ls=":", label="ideal 2x")
ax.set_xlabel("speedup 1 -> 2 threads (median wall times)")
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(folder / "speedup.png", dpi=120)
w("## Scaling plots")
w("")
w("![time per particle-step against N](performance/scaling.png)")
w("")
w("![speedup from 1 to 2 threads](performance/speedup.png)")
w("")

# ---------------------------------------------------------------- roofline
mom = get(passes, "BM_Hydro", "2d", 100000, 2)
mom1 = get(passes, "BM_Hydro", "2d", 100000, 1)
ghz = ctx["mhz_per_cpu"] / 1000.0
cores = ctx["num_cpus"]
# Per neighbour pair of the 2D fused hydro sweep over the neighbour list (pressure + stress +
# Monaghan AV + gravity + continuity + energy), counted in the compiled loop (objdump -d of
# hydroPass<2, HydroTerms<true,true,true,true,true>, NeighbourList<2>> when it was scalar; the
# SIMD blocks do the same arithmetic per pair): ~25 multiplies, ~17 adds or subtracts, 2-3
# divisions and 1 square root per pair, i.e. ~45 flops (a division or square root counted as one).
FLOPS_PER_PAIR = 45
# Bytes per pair from cache: the 4-byte index j, then j's x (2), vPred (2), rhoPred, p, m, tau (3):
# 10 doubles. From memory (each particle's data read once per sweep while its neighbours' rows
# are in cache): ~12 doubles read or written per particle, plus its list entries (4 B a pair).
BYTES_PER_PAIR_CACHE = 84
BYTES_PER_PARTICLE_DRAM = 12 * 8
w("## Roofline-style estimate (the fused hydro sweep: momentum + continuity + energy, 2D)")
w("")
if mom and mom1:
    pps = mom["pairs_per_second"]
    pairs_per_particle = get(passes, "BM_NeighbourSum", "2d", 100000, 1)["pairs_per_particle"]
    gflops = pps * FLOPS_PER_PAIR / 1e9
    scalar_peak = 2 * ghz * cores  # two scalar double FP ops a cycle a core (ports 0 and 1)
    vector_peak = 16 * ghz * cores  # one 512-bit FMA a cycle: 8 lanes x 2 flops
    dram_bw = (pps / pairs_per_particle * BYTES_PER_PARTICLE_DRAM + 4 * pps) / 1e9
    w(f"- work per neighbour pair (counted in the compiled loop; divisions and square roots as one flop each): "
      f"about {FLOPS_PER_PAIR} flops, {BYTES_PER_PAIR_CACHE} bytes loaded from cache, and from memory about "
      f"{BYTES_PER_PARTICLE_DRAM} bytes per particle plus the 4-byte list entry, i.e. {BYTES_PER_PARTICLE_DRAM / pairs_per_particle + 4:.1f} bytes per pair "
      f"({pairs_per_particle:.1f} pairs per particle): arithmetic intensity ~{FLOPS_PER_PAIR / (BYTES_PER_PARTICLE_DRAM / pairs_per_particle + 4):.0f} flop/byte against memory, "
      f"so the loop is bound by the core, not by memory bandwidth.")
    w(f"- measured (BM_Hydro 2D, N = 1e5, 2 threads, wall time on the shared machine): {pps / 1e6:.0f} M pairs/s = {gflops:.1f} GFlop/s, "
      f"{1e9 * cores * ghz / pps:.0f} cycles per pair per core; memory traffic ~{dram_bw:.2f} GB/s.")
    pps1 = mom1["pairs_per_second"] * mom1["seconds"] / mom1["cpu_seconds"]
    w(f"- the code's own speed, from the 1-thread run's CPU time (no waiting for a core): {pps1 / 1e6:.0f} M pairs/s "
      f"on one core = {pps1 * FLOPS_PER_PAIR / 1e9:.1f} GFlop/s, {1e9 * ghz / pps1:.0f} cycles per pair; "
      f"{100 * pps1 * FLOPS_PER_PAIR / 1e9 / (2 * ghz):.0f}% of one core's scalar peak, "
      f"{100 * pps1 * FLOPS_PER_PAIR / 1e9 / (8 * ghz):.0f}% of its 256-bit (4-lane, no FMA) peak, "
      f"{100 * pps1 * FLOPS_PER_PAIR / 1e9 / (16 * ghz):.1f}% of its vector peak.")
    w(f"- peak at {ghz:.1f} GHz x {cores} cores: {scalar_peak:.1f} GFlop/s scalar (2 double ops a cycle a core), "
      f"{vector_peak:.0f} GFlop/s with 512-bit FMA (16 flops a cycle a core). The loop reaches "
      f"{100 * gflops / scalar_peak:.0f}% of the scalar peak, {100 * gflops / (4 * scalar_peak):.0f}% of the 256-bit no-FMA peak "
      f"({4 * scalar_peak:.0f} GFlop/s) and {100 * gflops / vector_peak:.1f}% of the vector peak.")
    w("- how it runs: the sweep takes each particle's neighbours in blocks of up to 32")
    w("  (NeighbourList::pairBlock: j, x_ij, r), computes the block's pair terms in SIMD lanes (GCC")
    w("  vectorises the loop with 4-wide 256-bit gathers and arithmetic, its default width on this CPU;")
    w("  no fused multiply-add, -ffp-contract=off), then adds them to the particle's sums one pair")
    w("  after the other, so the sums are bit for bit those of the scalar visitor. Its ceiling is")
    w("  therefore 8 double ops a cycle a core (2 ports x 4 lanes), half the 512-bit FMA peak above.")
    w("- what limits it now (estimate): the ~10 gathered doubles a pair (j's x, v, rho, p, m, tau),")
    w("  the 2-3 divisions and the square root in 4-wide units, and the in-order adds of the sums")
    w("  (the energy sum takes two dependent adds a pair, ~8 cycles of latency a pair on one chain;")
    w("  these overlap with the next block's lanes only partly). Before the SIMD blocks the loop was")
    w("  scalar at ~23 cycles a pair (~2 scalar FP ops a cycle, the two ports' scalar limit). Going")
    w("  further needs a wider or reassociated sum (a different rounding: not done, results are kept")
    w("  bitwise), or fewer gathers (e.g. packing each particle's fields into one record).")
w("")
w("## Whole runs: bench/run_time.sh")
w("")
w("```")
w(run_time.strip())
w("```")
w("")
w("## The peer: bench/peers/compare.sh (PySPH)")
w("")
w("```")
w(peers.strip())
w("```")
print("\n".join(out))
