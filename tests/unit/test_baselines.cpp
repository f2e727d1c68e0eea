// The benchmark baselines (bench/baselines.hpp) compute what the engine computes, so the speed
// ratios sph_bench reports compare like with like:
//  - brute force finds exactly the cell list's pairs (and distances) on the benchmark scenes;
//  - the naive array-of-structs momentum loop gives the engine's accelerations to round-off.
#include <gtest/gtest.h>

#include <numeric>
#include <set>
#include <tuple>

#include "bench/baselines.hpp"
#include "bench/bench_scenes.hpp"
#include "engine/passes/hydro.hpp"

using namespace sph;
using namespace sph::bench;

namespace {

template <int D>
void expectBruteForceFindsTheCellListPairs(long fluidParticles) {
  const PassScene<D>& sc = passScene<D>(fluidParticles);
  const double cutoff = sc.cells->cutoff();
  std::set<std::tuple<long, long, double>> brute, cell;
  for (Eigen::Index i = 0; i < sc.store.nFluid; ++i) {
    bruteForceNeighbours(sc.store, cutoff, i, [&](Eigen::Index j, double r) { brute.insert({i, j, r}); });
    sc.cells->forEachNeighbor(sc.store, i, [&](Eigen::Index j, const std::array<double, D>&, double r) { cell.insert({i, j, r}); });
  }
  EXPECT_EQ(static_cast<long>(cell.size()), sc.fluidPairs);
  EXPECT_GT(sc.fluidPairs, 15 * sc.store.nFluid);  // a real neighbourhood, not an empty scene
  EXPECT_EQ(brute, cell);  // same pairs, bit-identical r (same arithmetic on the same x)
}

template <int D>
void expectNaiveMomentumMatches(long fluidParticles) {
  PassScene<D>& sc = passScene<D>(fluidParticles);
  hydroPass<D, HydroTerms<true, true, false, false, true>>(sc.store, *sc.cells, sc.kernel, sc.av,
                                                          kernels::NoLaplacianViscosity{}, sc.settings.physics.gravity_ms2);
  std::vector<Eigen::Index> order(static_cast<std::size_t>(sc.store.size()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::shuffle(order.begin(), order.end(), std::mt19937(5));
  std::array<double, D> g;
  for (int d = 0; d < D; ++d) g[d] = sc.settings.physics.gravity_ms2[d];
  NaiveMomentum<D, kernels::CubicSpline<D>> naive(NaiveMomentum<D, kernels::CubicSpline<D>>::fromStore(sc.store, order),
                                                 sc.kernel, sc.av, g);
  naive.run();
  // The pair sums differ in order and in arithmetic (W'(r)/r vs gradFactor, divisions written
  // out), so agreement is to round-off of the sum: a few hundred ulps of the largest |a| (each
  // of ~20-70 terms is at most that size; 1e-12 relative is ~5000 ulps and far below any physics).
  double maxA = 0.0, maxDiff = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Eigen::Index i = order[k];
    if (i >= sc.store.nFluid) continue;
    for (int d = 0; d < D; ++d) {
      maxA = std::max(maxA, std::abs(sc.store.dvdt()[d][i]));
      maxDiff = std::max(maxDiff, std::abs(naive.particles()[k].a[d] - sc.store.dvdt()[d][i]));
    }
  }
  EXPECT_GT(maxA, 1.0);  // pressure, stress and gravity really act
  EXPECT_LE(maxDiff, 1e-12 * maxA) << "max |a| = " << maxA;
}

}  // namespace

TEST(Baselines, BruteForceFindsTheCellListPairs2D) { expectBruteForceFindsTheCellListPairs<2>(3000); }
TEST(Baselines, BruteForceFindsTheCellListPairs3D) { expectBruteForceFindsTheCellListPairs<3>(3000); }
TEST(Baselines, NaiveMomentumMatchesTheEngine2D) { expectNaiveMomentumMatches<2>(3000); }
TEST(Baselines, NaiveMomentumMatchesTheEngine3D) { expectNaiveMomentumMatches<3>(3000); }
