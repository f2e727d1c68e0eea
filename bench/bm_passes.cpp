// One benchmark per pass: BM_EquationOfState, BM_WallPressure, BM_VelocityGradient,
// BM_Continuity, BM_Momentum, BM_Energy, BM_ParticleShifting; and BM_Hydro, the fused sweep the
// engine runs.
//
// The engine computes continuity, momentum and energy in one neighbour sweep (hydro.hpp) because
// finding the pairs costs more than any one sum. BM_Continuity / BM_Momentum / BM_Energy time that
// sweep compiled with only that term (HydroTerms' compile-time flags); energy needs the full pair
// force, so BM_Energy includes its cost. BM_Hydro against their sum is what the fusion saves.
// Baselines and variants side by side: the naive array-of-structs momentum loop, the engine's
// momentum on shuffled (not cell-sorted) particles, the fused sweep with dynamic scheduling, and
// the two fluid sweeps scanning the cell list instead of the step's neighbour list (_CellScan).
// The fluid sweeps otherwise run over the neighbour list, as in the engine (whose cost per step,
// BM_NeighbourListBuild, is shared by the velocity-gradient and hydro sweeps).
#include <benchmark/benchmark.h>

#include <numeric>

#include "bench/baselines.hpp"
#include "bench/bench_args.hpp"
#include "bench/bench_scenes.hpp"
#include "engine/passes/hydro.hpp"
#include "engine/passes/particle_shifting.hpp"

using namespace sph;
using namespace sph::bench;

namespace {

template <int D>
std::array<double, 3> gravity(const PassScene<D>& sc) { return sc.settings.physics.gravity_ms2; }

template <int D>
void pairCounters(benchmark::State& state, const PassScene<D>& sc) {
  state.SetItemsProcessed(state.iterations() * sc.store.nFluid);
  state.counters["pairs_per_second"] = perSecond(static_cast<double>(sc.fluidPairs), state);
}

template <int D>
void BM_EquationOfState(benchmark::State& state) {
  useThreads(state);
  PassScene<D>& sc = passScene<D>(state.range(0));
  for (auto _ : state) {
    equationOfStatePass(sc.store, sc.eos);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * sc.store.nFluid);
}

template <int D>
void BM_WallPressure(benchmark::State& state) {
  useThreads(state);
  PassScene<D>& sc = passScene<D>(state.range(0));
  for (auto _ : state) {
    wallPressurePass(sc.store, *sc.cells, sc.wallActivity, sc.kernel, sc.eos, gravity(sc), false);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * sc.store.nWall);
  state.counters["pairs_per_second"] = perSecond(static_cast<double>(sc.wallPairs), state);
  state.counters["wall_particles"] = static_cast<double>(sc.store.nWall);
  state.counters["visited_walls"] = static_cast<double>(sc.wallActivity.walls().size());
}

template <int D, bool kCellScan>
void velocityGradientBench(benchmark::State& state) {
  useThreads(state);
  PassScene<D>& sc = passScene<D>(state.range(0));
  for (auto _ : state) {
    if constexpr (kCellScan)
      velocityGradientPass(sc.store, *sc.cells, sc.kernel, NewtonianLaw{sc.settings.physics.viscosity_Pas});
    else
      velocityGradientPass(sc.store, sc.neighbours, sc.kernel, NewtonianLaw{sc.settings.physics.viscosity_Pas});
    benchmark::ClobberMemory();
  }
  pairCounters(state, sc);
}
template <int D> void BM_VelocityGradient(benchmark::State& s) { velocityGradientBench<D, false>(s); }
template <int D> void BM_VelocityGradient_CellScan(benchmark::State& s) { velocityGradientBench<D, true>(s); }

/// The hydro sweep with the given compile-time terms, on the cell-sorted or shuffled scene.
template <int D, class Terms, bool kArtificialViscosity, bool kCellScan = false>
void hydroBench(benchmark::State& state, bool shuffled) {
  useThreads(state);
  PassScene<D>& sc = passScene<D>(state.range(0), shuffled);
  const kernels::NoLaplacianViscosity lap;
  auto run = [&](const auto& neighbours) {
    if constexpr (kArtificialViscosity)
      hydroPass<D, Terms>(sc.store, neighbours, sc.kernel, sc.av, lap, gravity(sc));
    else
      hydroPass<D, Terms>(sc.store, neighbours, sc.kernel, kernels::NoArtificialViscosity{}, lap, gravity(sc));
  };
  for (auto _ : state) {
    if constexpr (kCellScan) run(*sc.cells);
    else run(sc.neighbours);
    benchmark::ClobberMemory();
  }
  pairCounters(state, sc);
}

// HydroTerms<stress, gravity, energy, continuity, momentum>
using ContinuityOnly = HydroTerms<false, false, false, true, false>;
using MomentumOnly = HydroTerms<true, true, false, false, true>;
using EnergyOnly = HydroTerms<true, false, true, false, false>;
using Fused = HydroTerms<true, true, true, true, true>;

template <int D> void BM_Continuity(benchmark::State& s) { hydroBench<D, ContinuityOnly, false>(s, false); }
template <int D> void BM_Momentum(benchmark::State& s) { hydroBench<D, MomentumOnly, true>(s, false); }
template <int D> void BM_Energy(benchmark::State& s) { hydroBench<D, EnergyOnly, true>(s, false); }
template <int D> void BM_Hydro(benchmark::State& s) { hydroBench<D, Fused, true>(s, false); }
template <int D> void BM_Hydro_CellScan(benchmark::State& s) { hydroBench<D, Fused, true, true>(s, false); }
/// Momentum with the fluid in random order: what keeping particles in cell order buys.
template <int D> void BM_Momentum_Shuffled(benchmark::State& s) { hydroBench<D, MomentumOnly, true>(s, true); }

/// The fused sweep with dynamic scheduling (chunks of 64) instead of static.
template <int D>
void BM_Hydro_Dynamic(benchmark::State& state) {
  useThreads(state);
  PassScene<D>& sc = passScene<D>(state.range(0));
  const kernels::NoLaplacianViscosity lap;
  const Vec3 g = gravity(sc);
  const Eigen::Index n = sc.store.nFluid;
  for (auto _ : state) {
#pragma omp parallel for schedule(dynamic, 64)
    for (Eigen::Index i = 0; i < n; ++i)
      hydroParticle<D, Fused>(sc.store, sc.neighbours, sc.kernel, sc.av, lap, g, i);
    benchmark::ClobberMemory();
  }
  pairCounters(state, sc);
}

/// The naive momentum loop (baselines.hpp): array of structs, fluid and boundary particles in
/// random order, std::vector buckets, textbook pair term. Same result as BM_Momentum.
template <int D>
void BM_Momentum_NaiveAoS(benchmark::State& state) {
  useThreads(state);
  const PassScene<D>& sc = passScene<D>(state.range(0));
  std::vector<Eigen::Index> order(static_cast<std::size_t>(sc.store.size()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::shuffle(order.begin(), order.end(), std::mt19937(777));
  std::array<double, D> g;
  for (int d = 0; d < D; ++d) g[d] = sc.settings.physics.gravity_ms2[d];
  NaiveMomentum<D, kernels::CubicSpline<D>> naive(NaiveMomentum<D, kernels::CubicSpline<D>>::fromStore(sc.store, order),
                                                 sc.kernel, sc.av, g);
  for (auto _ : state) {
    naive.run();
    benchmark::ClobberMemory();
  }
  pairCounters(state, sc);
}

/// Particle shifting (numerics.particle_shifting, off in the paper's method) on a copy of the scene
/// moving at 0.1 m/s, with a step so small (1e-12 s) that the particles stay where the neighbour
/// list was built. kCellScan: over the cell list's visitor, as a case without the stress pass does.
template <int D, bool kCellScan>
void shiftingBench(benchmark::State& state) {
  useThreads(state);
  PassScene<D>& sc = passScene<D>(state.range(0));
  ParticleStore<D> s = sc.store;
  for (Eigen::Index i = 0; i < s.nFluid; ++i) s.v()[0][i] = 0.1;
  ParticleShifting<D> shifting(4.0, sc.settings.numerics.spacing_m);
  for (auto _ : state) {
    if constexpr (kCellScan)
      shifting.apply(s, *sc.cells, sc.kernel, 1e-12);
    else
      shifting.apply(s, sc.neighbours, sc.kernel, 1e-12);
    benchmark::ClobberMemory();
  }
  pairCounters(state, sc);
}
template <int D> void BM_ParticleShifting(benchmark::State& s) { shiftingBench<D, false>(s); }
template <int D> void BM_ParticleShifting_CellScan(benchmark::State& s) { shiftingBench<D, true>(s); }

void all(benchmark::internal::Benchmark* b) { sizesAndThreads(b); }

}  // namespace

BENCHMARK(BM_EquationOfState<2>)->Name("BM_EquationOfState/2d")->Apply(all);
BENCHMARK(BM_EquationOfState<3>)->Name("BM_EquationOfState/3d")->Apply(all);
BENCHMARK(BM_WallPressure<2>)->Name("BM_WallPressure/2d")->Apply(all);
BENCHMARK(BM_WallPressure<3>)->Name("BM_WallPressure/3d")->Apply(all);
BENCHMARK(BM_VelocityGradient<2>)->Name("BM_VelocityGradient/2d")->Apply(all);
BENCHMARK(BM_VelocityGradient<3>)->Name("BM_VelocityGradient/3d")->Apply(all);
BENCHMARK(BM_VelocityGradient_CellScan<2>)->Name("BM_VelocityGradient_CellScan/2d")->Apply(all);
BENCHMARK(BM_VelocityGradient_CellScan<3>)->Name("BM_VelocityGradient_CellScan/3d")->Apply(all);
BENCHMARK(BM_Continuity<2>)->Name("BM_Continuity/2d")->Apply(all);
BENCHMARK(BM_Continuity<3>)->Name("BM_Continuity/3d")->Apply(all);
BENCHMARK(BM_Momentum<2>)->Name("BM_Momentum/2d")->Apply(all);
BENCHMARK(BM_Momentum<3>)->Name("BM_Momentum/3d")->Apply(all);
BENCHMARK(BM_Energy<2>)->Name("BM_Energy/2d")->Apply(all);
BENCHMARK(BM_Energy<3>)->Name("BM_Energy/3d")->Apply(all);
BENCHMARK(BM_Hydro<2>)->Name("BM_Hydro/2d")->Apply(all);
BENCHMARK(BM_Hydro<3>)->Name("BM_Hydro/3d")->Apply(all);
BENCHMARK(BM_Hydro_CellScan<2>)->Name("BM_Hydro_CellScan/2d")->Apply(all);
BENCHMARK(BM_Hydro_CellScan<3>)->Name("BM_Hydro_CellScan/3d")->Apply(all);
BENCHMARK(BM_Hydro_Dynamic<2>)->Name("BM_Hydro_Dynamic/2d")->Apply(all);
BENCHMARK(BM_Hydro_Dynamic<3>)->Name("BM_Hydro_Dynamic/3d")->Apply(all);
BENCHMARK(BM_Momentum_Shuffled<2>)->Name("BM_Momentum_Shuffled/2d")->Apply(all);
BENCHMARK(BM_Momentum_Shuffled<3>)->Name("BM_Momentum_Shuffled/3d")->Apply(all);
BENCHMARK(BM_Momentum_NaiveAoS<2>)->Name("BM_Momentum_NaiveAoS/2d")->Apply(all);
BENCHMARK(BM_Momentum_NaiveAoS<3>)->Name("BM_Momentum_NaiveAoS/3d")->Apply(all);
BENCHMARK(BM_ParticleShifting<2>)->Name("BM_ParticleShifting/2d")->Apply(all);
BENCHMARK(BM_ParticleShifting<3>)->Name("BM_ParticleShifting/3d")->Apply(all);
BENCHMARK(BM_ParticleShifting_CellScan<2>)->Name("BM_ParticleShifting_CellScan/2d")->Apply(all);
BENCHMARK(BM_ParticleShifting_CellScan<3>)->Name("BM_ParticleShifting_CellScan/3d")->Apply(all);
