// BM_Step: one whole time step, on the drop-impact scene with each term switched off in turn
// (issue: skip what a scene doesn't need) and as an Oldroyd-B fluid, on the elliptical drop (no
// walls, no gravity, no viscosity) at the same particle count, on a 2D dam break of 1e4, 1e5 and
// 1e6 fluid particles (the same scheme as the drop; bench_scenes.hpp) for the scaling with N, and
// on the 3D drop (cases/drop_impact_3d.toml). Items = particles advanced (fluid, wall and dummy);
// the counter fluid_particle_steps_per_second counts the fluid alone, which a large plate does not
// inflate.
// Per-pass seconds per step are reported as counters so the table can set "term off" savings
// against the term's own cost.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <functional>
#include <string>

#include "engine/scene_builder.hpp"
#include "bench/bench_args.hpp"
#include "bench/bench_scenes.hpp"
#include "engine/simulation.hpp"
#include "io/case_file.hpp"
#include "tests/support/scenes.hpp"

using namespace sph;

namespace {

/// The paper's drop (dx = 0.2 mm, 7957 fluid particles, h = 1.3 dx) lowered onto the wall, so
/// that every pass has work to do: the wall pass sees fluid, the wall pairs are in the loops.
Settings dropScene() {
  Settings st = scenes::dropImpact(2e-4);
  st.fluids[0].centre[1] = 0.0103;  // bottom particle 1.5 dx above the wall row
  return st;
}

constexpr int kWarmUpSteps = 2;

/// Run steps of the scene `st` on `threads` threads.
template <int D = 2>
void runSteps(benchmark::State& state, const Settings& st, int threads) {
  omp_set_num_threads(threads);
  Simulation<D> sim(st, buildScene<D>(st));
  const double dt = sim.nextStep();
  // Two untimed steps first: at N = 1e6 a repetition is a single step, and the first steps of a
  // new simulation also pay for first-touching the neighbour list's blocks and the work arrays,
  // which a run of thousands of steps pays once.
  for (int warm = 0; warm < kWarmUpSteps; ++warm) sim.advance(dt);
  std::vector<double> before;
  for (const StepPass& p : sim.step()) before.push_back(p.seconds);
  const long buildsBefore = sim.neighbourBuilds();
  for (auto _ : state) sim.advance(dt);
  const auto steps = static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations() * sim.store().size());
  state.counters["particles"] = static_cast<double>(sim.store().size());
  state.counters["fluid"] = static_cast<double>(sim.store().nFluid);
  state.counters["fluid_particle_steps_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations() * sim.store().nFluid), benchmark::Counter::kIsRate);
  // Seconds per step of each pass the scheme runs, by its name in the step table.
  for (std::size_t k = 0; k < sim.step().size(); ++k)
    state.counters["s_" + sim.step()[k].name] = benchmark::Counter((sim.step()[k].seconds - before[k]) / steps);
  state.counters["list_builds_per_step"] = static_cast<double>(sim.neighbourBuilds() - buildsBefore) / steps;
  state.counters["bytes_per_particle"] =
      static_cast<double>(sim.bytesAllocated()) / static_cast<double>(sim.store().size());
}

/// The drop; `edit` switches terms off in the settings before the scheme is chosen.
void runSteps(benchmark::State& state, const std::function<void(Settings&)>& edit) {
  Settings st = dropScene();
  edit(st);
  runSteps(state, st, static_cast<int>(state.range(0)));
}

/// The 2D dam break of N = range(0) fluid particles, threads = range(1).
void BM_Step_DamBreak2D(benchmark::State& state) {
  runSteps(state, bench::scalingScene(2, state.range(0)), static_cast<int>(state.range(1)));
}

void BM_Step_Drop(benchmark::State& s) { runSteps(s, [](Settings&) {}); }
/// The same drop as an Oldroyd-B fluid of the same total viscosity (cases/drop_impact_oldroydb.toml:
/// eta_s = 0.4, eta_p = 3.6 Pa s, lambda = 0.02 s): the polymer stress's cost beside BM_Step_Drop.
void BM_Step_DropOldroydB(benchmark::State& s) {
  runSteps(s, [](Settings& st) {
    st.physics.viscosity_Pas = 0.4;
    st.physics.polymerViscosity_Pas = 3.6;
    st.physics.relaxationTime_s = 0.02;
  });
}
/// The 3D drop (cases/drop_impact_3d.toml, D/25: 8217 fluid, 4096 wall, 14700 dummy particles)
/// lowered as the 2D one is, its lowest particles 1.5 dx above the wall.
void BM_Step_Drop3D(benchmark::State& s) {
  const io::CaseFile c = io::loadCase(SPH_SOURCE_DIR "/cases/drop_impact_3d.toml");
  Settings st = c.settings;
  // A lattice node sits at the centre: the lowest particle is floor(R/dx) dx below it.
  const double dx = st.numerics.spacing_m;
  st.fluids.at(0).centre[2] = (std::floor(st.fluids[0].radius_m / dx) + 1.5) * dx;
  runSteps<3>(s, st, static_cast<int>(s.range(0)));
}
/// The drop with the neighbour list's skin at range(0) / 10 spacings (0: rebuilt every step).
void BM_Step_Drop_Skin(benchmark::State& s) {
  Settings st = dropScene();
  st.numerics.neighbourSkin_dx = static_cast<double>(s.range(0)) / 10.0;
  runSteps(s, st, static_cast<int>(s.range(1)));
}
void BM_Step_Drop_NoEnergy(benchmark::State& s) {
  runSteps(s, [](Settings& st) { st.physics.computeEnergy = false; });
}
void BM_Step_Drop_NoArtificialViscosity(benchmark::State& s) {
  runSteps(s, [](Settings& st) { st.physics.avAlpha = 0.0; });
}
void BM_Step_Drop_NoViscosity(benchmark::State& s) {
  runSteps(s, [](Settings& st) { st.physics.viscosity_Pas = 0.0; });
}
void BM_Step_Drop_NoGravity(benchmark::State& s) {
  runSteps(s, [](Settings& st) { st.physics.gravity_ms2 = {0.0, 0.0, 0.0}; });
}
/// The drop with the wall removed: the same fluid particles, no wall/dummy particles or pass.
void BM_Step_Drop_NoWalls(benchmark::State& s) {
  runSteps(s, [](Settings& st) {
    st.walls.clear();
    st.domain.min[1] = -0.05;  // room to fall through where the wall was
  });
}
/// The elliptical drop's scheme (no walls, gravity, viscosity, energy or artificial viscosity)
/// on the same 7957-particle disc, started with u = -100 x, v = 100 y scaled to this size.
void BM_Step_EllipticalDrop(benchmark::State& s) {
  runSteps(s, [](Settings& st) {
    st.walls.clear();
    st.domain.min[1] = -0.05;  // the disc stretches along y
    st.physics.viscosity_Pas = 0.0;
    st.physics.avAlpha = 0.0;
    st.physics.gravity_ms2 = {0.0, 0.0, 0.0};
    st.physics.computeEnergy = false;
    st.fluids[0].velocity_ms = {0.0, 0.0, 0.0};
    st.fluids[0].velocityGradient_1s = {Vec3{-100.0, 0.0, 0.0}, Vec3{0.0, 100.0, 0.0}, Vec3{}};
  });
}

void threads(benchmark::internal::Benchmark* b) {
  b->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);
}

}  // namespace

BENCHMARK(BM_Step_Drop)->Apply(threads);
BENCHMARK(BM_Step_DropOldroydB)->Apply(threads);
BENCHMARK(BM_Step_Drop3D)->Apply(threads);
BENCHMARK(BM_Step_Drop_Skin)
    ->ArgNames({"skin_tenths_dx", "threads"})
    ->ArgsProduct({{0, 1, 2, 3, 5}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK(BM_Step_Drop_NoEnergy)->Apply(threads);
BENCHMARK(BM_Step_Drop_NoArtificialViscosity)->Apply(threads);
BENCHMARK(BM_Step_Drop_NoViscosity)->Apply(threads);
BENCHMARK(BM_Step_Drop_NoGravity)->Apply(threads);
BENCHMARK(BM_Step_Drop_NoWalls)->Apply(threads);
BENCHMARK(BM_Step_EllipticalDrop)->Apply(threads);
BENCHMARK(BM_Step_DamBreak2D)->Apply([](auto* b) { bench::sizesAndThreads(b); });
