// Results do not depend on the thread count, bit for bit, also where every loop runs threaded:
// above kMinParallelStreaming (1e5 particles) the streaming loops (EOS, integration) and the
// cell-list sort split too, not only the neighbour loops (test_simulation.cpp covers the small
// drop across a reorder). Every force loop is a gather writing only its own particle's row, with
// no atomics and no cross-thread reduction, so this must hold exactly.
#include <gtest/gtest.h>
#include <omp.h>

#include "bench/bench_scenes.hpp"
#include "engine/parallel.hpp"
#include "engine/simulation.hpp"

using namespace sph;

TEST(Threads, OneAndTwoThreadsBitwiseIdenticalAboveTheStreamingThreshold) {
  const Settings st = bench::scalingScene(2, 120000);  // dam break, stress + AV + gravity + energy
  auto runWith = [&](int threads) {
    omp_set_num_threads(threads);
    Simulation<2> sim(st, buildScene<2>(st));
    for (int k = 0; k < 4; ++k) sim.advance(sim.nextStep());
    return sim.store();
  };
  const ParticleStore<2> a = runWith(1), b = runWith(2);
  ASSERT_GE(a.nFluid, kMinParallelStreaming);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_GT(a.v()[0].head(a.nFluid).abs().maxCoeff(), 0.0);
  for (int d = 0; d < 2; ++d) {
    EXPECT_TRUE((a.x()[d] == b.x()[d]).all());
    EXPECT_TRUE((a.v()[d] == b.v()[d]).all());
    EXPECT_TRUE((a.dvdt()[d] == b.dvdt()[d]).all());
  }
  EXPECT_TRUE((a.rho() == b.rho()).all());
  EXPECT_TRUE((a.p() == b.p()).all());
  EXPECT_TRUE((a.e() == b.e()).all());
  for (int c = 0; c < 3; ++c) EXPECT_TRUE((a.tau()[c] == b.tau()[c]).all());
}
