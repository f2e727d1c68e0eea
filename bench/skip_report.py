#!/usr/bin/python3
"""bench/results/skip.md from sph_bench's BM_Step JSON (medians of the repetitions).

For each thread count: the step time of the full drop scheme and of each variant with a term
switched off; what switching it off saved; the measured cost of the passes it removes (in the
full run); the saving as a share of that cost; and the sum of the per-pass times (which should
add up to the step time: nothing outside the passes costs anything).
usage: /usr/bin/python3 bench/skip_report.py RESULTS.json > bench/results/skip.md
"""
import json
import sys


def passes(b):
    """The step table's passes of one benchmark, in step order: bm_step.cpp gives each a counter s_<name>."""
    return [k for k in b if k.startswith("s_")]


# variant -> (what is off, the passes that disappear with it; None = a term inside a pass)
VARIANTS = {
    "BM_Step_Drop_NoEnergy": ("energy term (physics.energy = false), inside the hydro sweep", None),
    "BM_Step_Drop_NoViscosity": ("Newtonian stress (viscosity = 0): velocity-gradient and wall-stress passes, tau terms",
                                 ["s_velocity_gradient", "s_wall_stress"]),
    "BM_Step_Drop_NoArtificialViscosity": ("artificial viscosity term (av_alpha = 0), inside the hydro sweep", None),
    "BM_Step_Drop_NoGravity": ("gravity term (gravity = 0), inside the hydro sweep", None),
    "BM_Step_Drop_NoWalls": ("walls: no wall/dummy particles, no wall passes, no wall pairs in any loop (a free-falling drop)", None),
    "BM_Step_EllipticalDrop": ("the elliptical drop's scheme: no walls, gravity, viscosity, AV or energy", None),
}


def fluid_rate(b):
    """Fluid particle-steps/s in millions (the BM_Step counter; absent from results before it)."""
    return f"{b['fluid_particle_steps_per_second'] / 1e6:.2f}" if "fluid_particle_steps_per_second" in b else "-"


def main():
    data = json.load(open(sys.argv[1]))
    ctx = data["context"]
    rows = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        name, threads = b["run_name"].split("/")[0], int(b["run_name"].split("threads:")[1].split("/")[0])
        rows[(name, threads)] = b
    threads_list = sorted({t for _, t in rows})
    print("# Skipping what a scene does not need: measured\n")
    print(f"`bash bench/skip.sh` on {ctx.get('host_name', '?')}, {ctx['num_cpus']} CPUs at "
          f"{ctx['mhz_per_cpu']} MHz, {ctx['date']}. Google Benchmark `BM_Step_*` in `build/sph_bench`: "
          "one whole time step of the paper's drop (dx = 0.2 mm, h = 1.3 dx, 7957 fluid + 401 wall + 1221 "
          "dummy particles, lowered onto the wall so every pass has work); each row the median of 5 "
          "repetitions of at least 1 s each, randomly interleaved across variants, `OMP_WAIT_POLICY=passive`. Pass times are wall-clock "
          "seconds inside each pass, per step, from the engine's own timers.\n")
    for t in threads_list:
        full = rows[("BM_Step_Drop", t)]
        full_ms = full["real_time"]
        pass_sum = sum(full[p] for p in passes(full)) * 1e3
        print(f"## {t} thread{'s' if t > 1 else ''}\n")
        print(f"Full scheme: **{full_ms:.3f} ms/step**, {full['items_per_second'] / 1e6:.2f} M particle-steps/s "
              f"({fluid_rate(full)} M fluid); sum of its pass times {pass_sum:.3f} ms.\n")
        print("| switched off | step (ms) | saved (ms) | cost of the removed passes in the full run (ms) | saved / cost | sum of pass times (ms) | M particle-steps/s | M fluid particle-steps/s | vs full |")
        print("|---|---|---|---|---|---|---|---|---|")
        for name, (what, removed) in VARIANTS.items():
            b = rows.get((name, t))
            if not b:
                continue
            ms = b["real_time"]
            saved = full_ms - ms
            if removed:
                cost = sum(full[p] for p in removed) * 1e3
                cost_s, share = f"{cost:.3f}", f"{100 * saved / cost:.0f}%" if cost > 0 else "-"
            else:
                cost_s, share = "(terms inside other passes)", "-"
            psum = sum(b[p] for p in passes(b)) * 1e3
            speed = b["items_per_second"] / full["items_per_second"]
            print(f"| {what} | {ms:.3f} | {saved:+.3f} | {cost_s} | {share} | {psum:.3f} | "
                  f"{b['items_per_second'] / 1e6:.2f} | {fluid_rate(b)} | {speed:.2f}x |")
        print()
        print("Per-pass times of the full scheme (ms/step): " +
              ", ".join(f"{p[2:]} {full[p] * 1e3:.3f}" for p in passes(full)) + "\n")


if __name__ == "__main__":
    main()
