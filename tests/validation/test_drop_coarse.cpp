// The drop-impact case at coarse spacing (1 mm, 333 particles): it runs to T = 3, stays
// left-right symmetric, keeps its width until contact and spreads after it.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/diagnostics.hpp"
#include "engine/scene_builder.hpp"
#include "engine/simulation.hpp"
#include "tests/support/scenes.hpp"

using namespace sph;

TEST(DropCoarse, RunsStaysSymmetricAndSpreads) {
  const double dx = 1e-3, D = 0.02, tRef = 0.02;
  const Settings st = scenes::dropImpact(dx);
  Simulation<2> sim(st, buildScene<2>(st));
  const double w0 = measureFluid(sim.store(), st).width_m;
  double widthAtT1 = 0, widthAtT3 = 0;
  const double firstStep = sim.nextStep();
  while (sim.time() < 3 * tRef) {
    const double dt = sim.nextStep();
    sim.advance(dt);
    if (widthAtT1 == 0 && sim.time() >= tRef) widthAtT1 = measureFluid(sim.store(), st).width_m;
    ASSERT_FALSE(checkHealth(sim.store(), st, dt, firstStep).has_value()) << "blew up at t = " << sim.time();
  }
  const auto& s = sim.store();
  widthAtT3 = measureFluid(s, st).width_m;
  // Before contact (T = 1.33 in free fall) the disc only translates.
  EXPECT_NEAR(widthAtT1, w0, 1e-3 * dx);
  // After it, the drop spreads: the reference has W/D = 1.83 at T = 3; at this coarse spacing
  // anything above 1.5 shows spreading happened, and below 3 that it did not fly apart.
  EXPECT_GT(widthAtT3 / D, 1.5);
  EXPECT_LT(widthAtT3 / D, 3.0);
  // Symmetry: the set-up is mirror-symmetric about x = 0, so only round-off (summation order
  // differs between mirror particles) can break it; 1% of a spacing is far above that.
  double xmin = 1, xmax = -1, xsum = 0;
  for (Eigen::Index i = 0; i < s.nFluid; ++i) {
    xmin = std::min(xmin, s.x()[0][i]);
    xmax = std::max(xmax, s.x()[0][i]);
    xsum += s.x()[0][i];
  }
  EXPECT_NEAR(xmax, -xmin, 0.01 * dx);
  EXPECT_NEAR(xsum / s.nFluid, 0.0, 0.01 * dx);
}

TEST(DropCoarse, EnergyBudgetClosesThroughTheImpact) {
  // Kinetic + potential + internal energy of the drop is conserved through the impact: the
  // fixed wall does no work, and what the pair terms take from the motion (viscous and artificial
  // dissipation, compression) goes into e. Measured drift to T = 3 at this spacing: 7e-5 of the
  // initial kinetic energy; 1% bounds the leapfrog's O(dt^2) error, while giving the fluid only
  // half of each fluid-wall pair's work (the wall particles keep no energy) loses 16% (measured).
  const double dx = 1e-3, tRef = 0.02;
  const Settings st = scenes::dropImpact(dx);
  Simulation<2> sim(st, buildScene<2>(st));
  const FluidStats s0 = measureFluid(sim.store(), st);
  while (sim.time() < 3 * tRef) sim.advance(sim.nextStep());
  const FluidStats s1 = measureFluid(sim.store(), st);
  EXPECT_LT(s1.kineticEnergy_J, 0.2 * s0.kineticEnergy_J);  // the impact really dissipated it
  const auto total = [](const FluidStats& f) { return f.kineticEnergy_J + f.potentialEnergy_J + f.internalEnergy_J; };
  EXPECT_NEAR(total(s1), total(s0), 1e-2 * s0.kineticEnergy_J);
}
