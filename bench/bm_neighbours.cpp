// BM_CellListBuild and BM_NeighbourSum: the neighbour search's own cost. NeighbourSum visits every
// pair of every fluid particle and only adds r, so it times the cell scan (what every neighbour
// pass pays before it does any physics). Baselines in the same run: the same sum by brute force
// (O(N^2), at small N), and with the fluid in random instead of cell order.
#include <benchmark/benchmark.h>

#include "bench/baselines.hpp"
#include "bench/bench_args.hpp"
#include "bench/bench_scenes.hpp"

using namespace sph;
using namespace sph::bench;

namespace {

template <int D>
void BM_CellListBuild(benchmark::State& state) {
  useThreads(state);
  PassScene<D>& sc = passScene<D>(state.range(0));
  for (auto _ : state) {
    sc.cells->build(sc.store);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * sc.store.size());
  state.counters["particles"] = static_cast<double>(sc.store.size());
}

/// The per-step neighbour list (neighbour_list.hpp) collected from the cell list.
template <int D>
void BM_NeighbourListBuild(benchmark::State& state) {
  useThreads(state);
  PassScene<D>& sc = passScene<D>(state.range(0));
  for (auto _ : state) {
    sc.neighbours.build(sc.store, *sc.cells);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * sc.store.nFluid);
  state.counters["pairs_per_second"] = perSecond(static_cast<double>(sc.fluidPairs), state);
  state.counters["bytes_per_fluid_particle"] =
      static_cast<double>(sc.neighbours.bytesAllocated()) / static_cast<double>(sc.store.nFluid);
}

template <int D>
double neighbourSum(const PassScene<D>& sc) {
  const Eigen::Index n = sc.store.nFluid;
  double total = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : total)
  for (Eigen::Index i = 0; i < n; ++i) {
    double sum = 0.0;
    sc.cells->forEachNeighbor(sc.store, i, [&](Eigen::Index, const std::array<double, D>&, double r) { sum += r; });
    total += sum;
  }
  return total;
}

template <int D>
void neighbourCounters(benchmark::State& state, const PassScene<D>& sc) {
  state.SetItemsProcessed(state.iterations() * sc.store.nFluid);
  state.counters["pairs_per_second"] = perSecond(static_cast<double>(sc.fluidPairs), state);
  state.counters["pairs_per_particle"] = static_cast<double>(sc.fluidPairs) / static_cast<double>(sc.store.nFluid);
  state.counters["candidates_per_pair"] = static_cast<double>(sc.fluidCandidates) / static_cast<double>(sc.fluidPairs);
}

template <int D>
void BM_NeighbourSum(benchmark::State& state) {
  useThreads(state);
  const PassScene<D>& sc = passScene<D>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(neighbourSum(sc));
  neighbourCounters(state, sc);
}

/// The same sum with the fluid particles in random order (the cell list still finds the pairs;
/// only memory locality is lost). Ratio to BM_NeighbourSum = what reordering by cell buys.
template <int D>
void BM_NeighbourSum_Shuffled(benchmark::State& state) {
  useThreads(state);
  const PassScene<D>& sc = passScene<D>(state.range(0), true);
  for (auto _ : state) benchmark::DoNotOptimize(neighbourSum(sc));
  neighbourCounters(state, sc);
}

/// Brute force: every fluid particle tests all N particles.
template <int D>
void BM_NeighbourSum_BruteForce(benchmark::State& state) {
  useThreads(state);
  const PassScene<D>& sc = passScene<D>(state.range(0));
  const Eigen::Index n = sc.store.nFluid;
  const double cutoff = sc.cells->cutoff();
  for (auto _ : state) {
    double total = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : total)
    for (Eigen::Index i = 0; i < n; ++i) {
      double sum = 0.0;
      bruteForceNeighbours(sc.store, cutoff, i, [&](Eigen::Index, double r) { sum += r; });
      total += sum;
    }
    benchmark::DoNotOptimize(total);
  }
  neighbourCounters(state, sc);
}

}  // namespace

BENCHMARK(BM_CellListBuild<2>)->Name("BM_CellListBuild/2d")->Apply([](auto* b) { sizesAndThreads(b); });
BENCHMARK(BM_CellListBuild<3>)->Name("BM_CellListBuild/3d")->Apply([](auto* b) { sizesAndThreads(b); });
BENCHMARK(BM_NeighbourListBuild<2>)->Name("BM_NeighbourListBuild/2d")->Apply([](auto* b) { sizesAndThreads(b); });
BENCHMARK(BM_NeighbourListBuild<3>)->Name("BM_NeighbourListBuild/3d")->Apply([](auto* b) { sizesAndThreads(b); });
BENCHMARK(BM_NeighbourSum<2>)->Name("BM_NeighbourSum/2d")->Apply([](auto* b) { sizesAndThreads(b); });
BENCHMARK(BM_NeighbourSum<3>)->Name("BM_NeighbourSum/3d")->Apply([](auto* b) { sizesAndThreads(b); });
BENCHMARK(BM_NeighbourSum_Shuffled<2>)->Name("BM_NeighbourSum_Shuffled/2d")->Apply([](auto* b) { sizesAndThreads(b); });
BENCHMARK(BM_NeighbourSum_Shuffled<3>)->Name("BM_NeighbourSum_Shuffled/3d")->Apply([](auto* b) { sizesAndThreads(b); });
// O(N^2): 1e4 takes ~0.1 s, 1e5 ~10 s per sweep; one iteration is enough at that size.
BENCHMARK(BM_NeighbourSum_BruteForce<2>)->Name("BM_NeighbourSum_BruteForce/2d")->Apply([](auto* b) { sizesAndThreads(b, {10000, 100000}); });
BENCHMARK(BM_NeighbourSum_BruteForce<3>)->Name("BM_NeighbourSum_BruteForce/3d")->Apply([](auto* b) { sizesAndThreads(b, {10000}); });
