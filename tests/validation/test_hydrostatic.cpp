// A water column at rest in an open tank (physics notes section 7) must settle to
// p = rho0 g depth, with no particle crossing a wall.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/diagnostics.hpp"
#include "engine/scene_builder.hpp"
#include "engine/simulation.hpp"
#include "kernels/tait.hpp"

using namespace sph;

TEST(Hydrostatic, ColumnSettlesToRhoGDepth) {
  const double H = 0.1, L = 0.2, dx = H / 20, g = 9.81;
  Settings st;
  st.dimension = 2;
  st.physics.density_kgm3 = 1000.0;
  st.physics.soundSpeed_ms = 10.0 * std::sqrt(g * H);
  st.physics.viscosity_Pas = 2.0;  // damps the start-up sloshing (nu = 2e-3, Re ~ 1 on the column)
  st.physics.avAlpha = 0.1;
  st.physics.gravity_ms2 = {0.0, -g, 0.0};
  st.numerics.spacing_m = dx;
  st.domain.min = {-0.05, -0.05, 0.0};
  st.domain.max = {L + 0.05, 2 * H, 0.0};
  // Fluid lattice one spacing from the wall particles, like the wall rows themselves.
  FluidBlock water;
  water.min = {0.5 * dx, 0.5 * dx, 0.0};
  water.max = {L - 0.5 * dx, H + 0.5 * dx, 0.0};
  st.fluids.push_back(water);
  WallSpec tank;
  tank.shape = WallSpec::Shape::Box;
  tank.min = {0.0, 0.0, 0.0};
  tank.max = {L, 1.5 * H, 0.0};
  tank.openFaces = 1u << 3;  // open top
  st.walls.push_back(tank);

  ParticleStore<2> scene = buildScene<2>(st);
  // Start from the hydrostatic density: from rho = rho0 the column falls, compresses and rings
  // for seconds (a 40% pressure overshoot at t = 1 s), which tests the damping, not the wall.
  const kernels::Tait eos(st.physics.density_kgm3, st.physics.soundSpeed_ms, st.physics.gamma);
  for (Eigen::Index i = 0; i < scene.nFluid; ++i)
    scene.rho()[i] = scene.rhoPred()[i] = eos.density(st.physics.density_kgm3 * g * (H + 0.5 * dx - scene.x()[1][i]));
  Simulation<2> sim(st, std::move(scene));
  const auto& s = sim.store();
  ASSERT_EQ(s.nFluid, 39 * 20);
  // Run for ~10 gravity-wave periods sqrt(H/g) = 0.1 s: the wall pass must hold the column.
  while (sim.time() < 1.0) {
    sim.advance(sim.nextStep());
    for (Eigen::Index i = 0; i < s.nFluid; ++i) {
      ASSERT_GT(s.x()[1][i], 0.0) << "particle " << s.id[i] << " crossed the bottom";
      ASSERT_GT(s.x()[0][i], 0.0) << "particle " << s.id[i] << " crossed the left wall";
      ASSERT_LT(s.x()[0][i], L) << "particle " << s.id[i] << " crossed the right wall";
    }
  }
  double top = -1e9;
  for (Eigen::Index i = 0; i < s.nFluid; ++i) top = std::max(top, s.x()[1][i]);
  const double surface = top + 0.5 * dx;  // the top particle stands for half a spacing above it
  // Compare below the top two layers, where the kernel is not truncated by the free surface.
  double err2 = 0, ref2 = 0;
  for (Eigen::Index i = 0; i < s.nFluid; ++i) {
    const double depth = surface - s.x()[1][i];
    if (depth < 2.5 * dx) continue;
    const double expected = st.physics.density_kgm3 * g * depth;
    err2 += (s.p()[i] - expected) * (s.p()[i] - expected);
    ref2 += expected * expected;
  }
  const double l2 = std::sqrt(err2 / ref2);
  std::printf("hydrostatic: pressure L2 relative error %.4f below the top two layers\n", l2);
  // Measured 2.2%. The floor is 5%: weakly compressible noise plus the wall extrapolation at 20
  // particles a column. (The fluid pressure alone hardly notices the wall pass's gravity term:
  // without it this error is 3.0%, so the wall pressure is checked on its own below.)
  EXPECT_LT(l2, 0.05);
  // The bottom wall particles carry the column's weight: measured 1% high; 3% is the tolerance.
  // (The fluid next to the wall re-compresses to balance whatever the wall gives, so even
  // without the pass's gravity term this lands only 2% low: tests/unit/test_wall_pressure.cpp
  // checks that term exactly.)
  double pWall = 0;
  int nWall = 0;
  for (Eigen::Index w = s.wallBegin(); w < s.wallEnd(); ++w)
    if (s.x()[1][w] == 0.0 && s.x()[0][w] > 0.25 * L && s.x()[0][w] < 0.75 * L) {
      pWall += s.p()[w];
      ++nWall;
    }
  ASSERT_GT(nWall, 0);
  const double pBottom = st.physics.density_kgm3 * g * surface;
  std::printf("hydrostatic: bottom wall pressure %.1f Pa, rho0 g H = %.1f Pa\n", pWall / nWall, pBottom);
  EXPECT_NEAR(pWall / nWall, pBottom, 0.03 * pBottom);
  const FluidStats stats = measureFluid(s, st);
  // Settled: speeds small against the free-fall speed sqrt(g H) ~ 1 m/s.
  EXPECT_LT(stats.maxSpeed_ms, 0.02);
}
