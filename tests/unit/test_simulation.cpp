// Whole-step properties: momentum conserved to round-off on a free body, energy budget, results
// independent of the thread count, scene construction, particles leaving the domain.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "engine/diagnostics.hpp"
#include "engine/scene_builder.hpp"
#include "engine/simulation.hpp"
#include "tests/support/scenes.hpp"

using namespace sph;

namespace {

/// Random velocities of 0.3 m/s scale so every term (pressure, stress, Pi_ij) is exercised.
ParticleStore<2> jiggledBlock(const Settings& st, unsigned seed) {
  ParticleStore<2> s = buildScene<2>(st);
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 0.3);
  for (Eigen::Index i = 0; i < s.nFluid; ++i)
    for (int d = 0; d < 2; ++d) s.v()[d][i] = s.vPred()[d][i] = n(rng);
  return s;
}

}  // namespace

TEST(Scene, DropHasThePaperParticleCount) {
  const ParticleStore<2> s = buildScene<2>(scenes::dropImpact(2e-4));
  EXPECT_EQ(s.nFluid, 7957);  // physics notes section 1: r <= R + dx/4 on a centred lattice
  EXPECT_EQ(s.nWall, 401);    // 8 cm at 0.2 mm, both ends included
  EXPECT_EQ(s.nDummy, 3 * (401 + 6));  // 3 layers (support 2.6 dx), 3 extra each end
  for (std::size_t k = 0; k < s.nearestWall.size(); ++k) {
    const Eigen::Index d = s.dummyBegin() + static_cast<Eigen::Index>(k);
    const Eigen::Index w = s.wallBegin() + s.nearestWall[k];
    EXPECT_LT(s.x()[1][d], 0.0);
    EXPECT_EQ(s.x()[1][w], 0.0);
    // Directly above, or the wall's end particle for the dummies beyond the ends.
    EXPECT_LE(std::abs(s.x()[0][d] - s.x()[0][w]), 3 * 2e-4 + 1e-12);
  }
}


// The default cut (R + dx/4) over-fills the disc by an amount of first order in dx; radius_margin = 0
// keeps r <= R, whose lattice area N dx^2 is the disc's to within the Gauss-circle remainder
// (measured <= 0.4% here). The windows fail if the cut moves by a tenth of a spacing either way.
TEST(Scene, DiscAreaFollowsTheRadiusMargin) {
  const double R = 0.01;
  const double discArea = M_PI * R * R;
  const double spacings[] = {8e-4, 4e-4, 2e-4, 1e-4};
  const double overfill[] = {0.0369, 0.0232, 0.0131, 0.0056};  // default cut, N dx^2 / (pi R^2) - 1
  for (int k = 0; k < 4; ++k) {
    const double dx = spacings[k];
    Settings st = scenes::dropImpact(dx);
    const double quarter = buildScene<2>(st).nFluid * dx * dx / discArea - 1.0;
    EXPECT_NEAR(quarter, overfill[k], 0.0005) << "dx = " << dx;
    st.fluids[0].radiusMargin = 0.0;
    const double exact = buildScene<2>(st).nFluid * dx * dx / discArea - 1.0;
    EXPECT_LT(std::abs(exact), 0.004) << "dx = " << dx;
  }
}
TEST(Scene, OpenTopBoxHasNoWallOnTop) {
  Settings st = scenes::freeBlock2d(0.01, 0.0, 0.0);
  WallSpec box;
  box.shape = WallSpec::Shape::Box;
  box.min = {-0.1, -0.1, 0.0};
  box.max = {0.3, 0.3, 0.0};
  box.openFaces = 1u << 3;  // ymax
  st.walls.push_back(box);
  const ParticleStore<2> s = buildScene<2>(st);
  // Walls: bottom 41 + two sides of 40 above the bottom row (their top nodes stay: corners).
  EXPECT_EQ(s.nWall, 41 + 2 * 40);
  for (Eigen::Index i = s.wallBegin(); i < s.size(); ++i) EXPECT_LE(s.x()[1][i], 0.3 + 1e-12);
}

TEST(Simulation, FreeBlockConservesLinearMomentumToRoundOff) {
  const Settings st = scenes::freeBlock2d(0.01, 0.5, 0.1);
  Simulation<2> sim(st, jiggledBlock(st, 1));
  const FluidStats before = measureFluid(sim.store(), st);
  double scale = 0;  // sum of |m v|: round-off is relative to it
  for (Eigen::Index i = 0; i < sim.store().nFluid; ++i)
    scale += sim.store().m()[i] * std::hypot(sim.store().v()[0][i], sim.store().v()[1][i]);
  for (int k = 0; k < 200; ++k) sim.advance(0.5 * sim.limits().min());
  const FluidStats after = measureFluid(sim.store(), st);
  // Pair terms are antisymmetric, so only round-off (1e-16 per operation, ~1e3 operations per
  // particle per step) can change the total; 1e-11 of the scale is far below any real leak.
  EXPECT_NEAR(after.momentum[0], before.momentum[0], 1e-11 * scale);
  EXPECT_NEAR(after.momentum[1], before.momentum[1], 1e-11 * scale);
}

TEST(Simulation, FreeBlockEnergyBudgetCloses) {
  // Kinetic + internal energy of a free body is conserved by the pair terms; the leapfrog
  // conserves it to O(dt^2). At dt = 0.25 x the limit, 0.5% over 400 steps bounds that error
  // while a missing factor (e.g. dropping the 1/2 or the viscous heating) changes it by > 10%.
  Settings st = scenes::freeBlock2d(0.01, 0.5, 0.1);
  Simulation<2> sim(st, jiggledBlock(st, 2));
  const FluidStats s0 = measureFluid(sim.store(), st);
  const double dt = 0.25 * sim.limits().min();
  for (int k = 0; k < 400; ++k) sim.advance(dt);
  const FluidStats s1 = measureFluid(sim.store(), st);
  EXPECT_LT(s1.kineticEnergy_J, 0.8 * s0.kineticEnergy_J);  // the viscosity really dissipated
  const double total0 = s0.kineticEnergy_J + s0.internalEnergy_J;
  const double total1 = s1.kineticEnergy_J + s1.internalEnergy_J;
  EXPECT_NEAR(total1, total0, 5e-3 * total0);
}

TEST(Simulation, OneAndTwoThreadsGiveBitwiseIdenticalResults) {
  const Settings st = scenes::dropImpact(1e-3);
  auto runWith = [&](int threads) {
    omp_set_num_threads(threads);
    ParticleStore<2> s = buildScene<2>(st);
    for (Eigen::Index i = 0; i < s.nFluid; ++i) s.x()[1][i] -= 0.0285;  // start touching the wall
    Simulation<2> sim(st, std::move(s));
    for (int k = 0; k < 120; ++k) sim.advance(sim.nextStep());  // crosses a reorder (every 50)
    return sim.store();
  };
  const ParticleStore<2> a = runWith(1), b = runWith(2);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_GT(a.p().head(a.nFluid).maxCoeff(), 100.0);  // the wall was really hit
  for (int d = 0; d < 2; ++d) {
    EXPECT_TRUE((a.x()[d] == b.x()[d]).all());
    EXPECT_TRUE((a.v()[d] == b.v()[d]).all());
  }
  EXPECT_TRUE((a.rho() == b.rho()).all());
  EXPECT_TRUE((a.p() == b.p()).all());
  EXPECT_TRUE((a.e() == b.e()).all());
  EXPECT_EQ(a.id, b.id);
}

TEST(Simulation, ParticlesLeavingTheDomainAreDroppedOrStopTheRun) {
  Settings st = scenes::freeBlock2d(0.01, 0.0, 0.0);
  st.domain.max = {0.25, 1.0, 0.0};  // the block spans x in [0, 0.2]
  auto store = [&]() {
    ParticleStore<2> s = buildScene<2>(st);
    s.v()[0].setConstant(1.0);  // the whole block moves toward x_max
    s.vPred()[0].setConstant(1.0);
    return s;
  };
  st.domain.onExit = ExitPolicy::Drop;
  Simulation<2> drop(st, store());
  std::vector<std::int64_t> gone;
  while (drop.time() < 0.1) {
    const auto ids = drop.advance(drop.nextStep());
    gone.insert(gone.end(), ids.begin(), ids.end());
  }
  EXPECT_GT(gone.size(), 0u);
  EXPECT_EQ(drop.store().nFluid + static_cast<Eigen::Index>(gone.size()), 400);
  for (std::int64_t id : gone)
    EXPECT_EQ(std::count(drop.store().id.begin(), drop.store().id.end(), id), 0);

  st.domain.onExit = ExitPolicy::Error;
  Simulation<2> stop(st, store());
  bool thrown = false;
  try {
    while (stop.time() < 0.1) stop.advance(stop.nextStep());
  } catch (const DomainExitError& e) {
    thrown = true;
    EXPECT_FALSE(e.ids().empty());
    EXPECT_NE(std::string(e.what()).find("left the domain"), std::string::npos);
  }
  EXPECT_TRUE(thrown);
}

TEST(Simulation, FreeCubeIn3DConservesLinearMomentum) {
  Settings st;
  st.dimension = 3;
  st.physics.density_kgm3 = 1000.0;
  st.physics.soundSpeed_ms = 10.0;
  st.physics.viscosity_Pas = 0.5;
  st.physics.avAlpha = 0.1;
  st.numerics.spacing_m = 0.01;
  st.numerics.kernel = KernelType::WendlandC2;
  st.domain.min = {-1.0, -1.0, -1.0};
  st.domain.max = {1.0, 1.0, 1.0};
  FluidBlock b;
  b.max = {0.08, 0.08, 0.08};
  st.fluids.push_back(b);
  ParticleStore<3> s = buildScene<3>(st);
  ASSERT_EQ(s.nFluid, 512);
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 0.3);
  for (Eigen::Index i = 0; i < s.nFluid; ++i)
    for (int d = 0; d < 3; ++d) s.v()[d][i] = s.vPred()[d][i] = n(rng);
  Simulation<3> sim(st, std::move(s));
  const FluidStats before = measureFluid(sim.store(), st);
  double scale = 0;
  for (Eigen::Index i = 0; i < sim.store().nFluid; ++i)
    scale += sim.store().m()[i] * std::sqrt(sim.store().v()[0][i] * sim.store().v()[0][i] +
                                          sim.store().v()[1][i] * sim.store().v()[1][i] +
                                          sim.store().v()[2][i] * sim.store().v()[2][i]);
  for (int k = 0; k < 50; ++k) sim.advance(0.5 * sim.limits().min());
  const FluidStats after = measureFluid(sim.store(), st);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(after.momentum[d], before.momentum[d], 1e-11 * scale);
}
