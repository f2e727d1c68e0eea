// A neighbour list with a skin (numerics.neighbour_skin) is rebuilt only every few steps, and its
// pairs are in j order with exact zeros beyond the support: so the skin, and with it when the list
// is rebuilt, changes no result at all; against no skin (the cell list's pair order) the result
// differs at round-off only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/scene_builder.hpp"
#include "engine/simulation.hpp"
#include "tests/support/scenes.hpp"

using namespace sph;

namespace {

struct SkinRun {
  ParticleStore<2> store;
  long builds, steps;
};

/// The coarse drop lowered onto the wall (wall pairs, impact), with shifting and density
/// diffusion on so that every sweep over the list runs; 120 steps (two cell-order permutations).
SkinRun dropOnWall(double skin_dx) {
  Settings st = scenes::dropImpact(1e-3);
  st.numerics.neighbourSkin_dx = skin_dx;
  st.numerics.particleShifting = 4.0;
  st.physics.densityDiffusion = 0.1;
  ParticleStore<2> s = buildScene<2>(st);
  for (Eigen::Index i = 0; i < s.nFluid; ++i) s.x()[1][i] -= 0.0285;
  Simulation<2> sim(st, std::move(s));
  const double dt = sim.nextStep();
  const long before = sim.neighbourBuilds();
  for (int k = 0; k < 120; ++k) sim.advance(dt);
  return {sim.store(), sim.neighbourBuilds() - before, sim.steps()};
}

void expectSameState(const ParticleStore<2>& a, const ParticleStore<2>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (int d = 0; d < 2; ++d) {
    EXPECT_TRUE((a.x()[d] == b.x()[d]).all());
    EXPECT_TRUE((a.v()[d] == b.v()[d]).all());
  }
  EXPECT_TRUE((a.rho() == b.rho()).all());
  EXPECT_TRUE((a.e() == b.e()).all());
  EXPECT_EQ(a.id, b.id);
}

}  // namespace

TEST(NeighbourSkin, TheSkinChangesHowOftenTheListIsBuiltNotTheResult) {
  const SkinRun none = dropOnWall(0.0), thin = dropOnWall(0.2), thick = dropOnWall(0.8);
  EXPECT_EQ(none.builds, none.steps);
  std::printf("builds %ld %ld %ld of %ld\n", none.builds, thin.builds, thick.builds, thin.steps);
  EXPECT_LT(thick.builds, thin.builds);
  EXPECT_LT(thin.builds, thin.steps);
  expectSameState(thin.store, thick.store);
  // Against the cell list's pair order: round-off (positions ~1e-2 m, velocities ~1 m/s).
  ASSERT_EQ(none.store.size(), thin.store.size());
  double dx = 0.0, dv = 0.0;
  for (int d = 0; d < 2; ++d) {
    dx = std::max(dx, (none.store.x()[d] - thin.store.x()[d]).abs().maxCoeff());
    dv = std::max(dv, (none.store.v()[d] - thin.store.v()[d]).abs().maxCoeff());
  }
  EXPECT_GT(dv, 0.0);  // the pairs are added in another order
  EXPECT_LT(dx, 1e-12);
  EXPECT_LT(dv, 1e-9);
}

TEST(NeighbourSkin, RebuiltWhenParticlesLeave) {
  // A viscous block (stress: the sweeps run over the list) moving out of the box, dropped
  // particle by particle: the list must be rebuilt on each removal, whatever the skin.
  auto run = [](double skin_dx) {
    Settings st = scenes::freeBlock2d(0.01, 0.5, 0.1);
    st.numerics.neighbourSkin_dx = skin_dx;
    st.domain.max = {0.25, 1.0, 0.0};  // the block spans x in [0, 0.2]
    st.domain.onExit = ExitPolicy::Drop;
    ParticleStore<2> s = buildScene<2>(st);
    s.v()[0].setConstant(1.0);
    s.vPred()[0].setConstant(1.0);
    Simulation<2> sim(st, std::move(s));
    EXPECT_TRUE(sim.scheme().stress);
    while (sim.time() < 0.1) sim.advance(sim.nextStep());
    EXPECT_LT(sim.store().nFluid, 400);
    EXPECT_GT(sim.store().nFluid, 0);
    return sim.store();
  };
  expectSameState(run(0.3), run(1.0));
}
