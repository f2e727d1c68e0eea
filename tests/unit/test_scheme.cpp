// Skipping a term must change nothing but the cost: a scene with a term switched off gives the
// same state, bit for bit, as the full scheme running that term with a zero coefficient.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/scene_builder.hpp"
#include "engine/simulation.hpp"
#include "tests/support/scenes.hpp"

using namespace sph;

namespace {

/// The coarse drop lowered onto the wall, so wall pairs and the wall pass are exercised.
ParticleStore<2> dropOnWall(const Settings& st) {
  ParticleStore<2> s = buildScene<2>(st);
  for (Eigen::Index i = 0; i < s.nFluid; ++i) s.x()[1][i] -= 0.0285;
  return s;
}

ParticleStore<2> run(const Settings& st, const Scheme& scheme, int steps = 60) {
  Simulation<2> sim(st, dropOnWall(st), scheme);
  const double dt = sim.nextStep();
  for (int k = 0; k < steps; ++k) sim.advance(dt);
  return sim.store();
}

void expectSameMotion(const ParticleStore<2>& a, const ParticleStore<2>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (int d = 0; d < 2; ++d) {
    EXPECT_TRUE((a.x()[d] == b.x()[d]).all());
    EXPECT_TRUE((a.v()[d] == b.v()[d]).all());
  }
  EXPECT_TRUE((a.rho() == b.rho()).all());
  EXPECT_TRUE((a.p() == b.p()).all());
}

/// The passes a simulation of the coarse drop with this scheme runs each step, as `sph info` lists them.
std::vector<std::string> passLabels(const Settings& st, const Scheme& scheme) {
  const Simulation<2> sim(st, buildScene<2>(st), scheme);
  std::vector<std::string> labels;
  for (const StepPass& p : sim.step()) labels.push_back(p.label());
  return labels;
}

}  // namespace

TEST(Scheme, ResolvedFromTheCase) {
  Settings st = scenes::dropImpact(1e-3);
  Scheme full = resolveScheme(st, true);
  EXPECT_TRUE(full.walls && full.stress && full.artificialViscosity && full.gravity && full.energy);
  EXPECT_FALSE(full.laplacianViscosity);
  EXPECT_EQ(passLabels(st, full),
            (std::vector<std::string>{"kick_drift", "cell_list", "neighbour_list", "wall_activity", "equation_of_state", "wall_pressure",
                                      "velocity_gradient", "wall_stress",
                                      "hydro(continuity+pressure+stress+artificial_viscosity+gravity+energy)", "kick"}));
  st.physics.viscosity_Pas = 0.0;
  st.physics.avAlpha = 0.0;
  st.physics.gravity_ms2 = {0, 0, 0};
  st.physics.computeEnergy = false;
  const Scheme bare = resolveScheme(st, false);
  EXPECT_FALSE(bare.walls || bare.stress || bare.artificialViscosity || bare.gravity || bare.energy);
  EXPECT_EQ(passLabels(st, bare), (std::vector<std::string>{"kick_drift", "cell_list", "equation_of_state",
                                                            "hydro(continuity+pressure)", "kick"}));
  // Unused fields are not allocated.
  Simulation<2> sim(st, buildScene<2>(st));
  EXPECT_EQ(sim.store().e().size(), 0);
  EXPECT_EQ(sim.store().tau()[0].size(), 0);
  EXPECT_EQ(sim.store().vNoSlip()[0].size(), 0);
}

TEST(Scheme, NoEnergyPassSameMotion) {
  const Settings st = scenes::dropImpact(1e-3);
  Scheme on = resolveScheme(st, true), off = on;
  off.energy = false;
  expectSameMotion(run(st, on), run(st, off));  // e never feeds back into the motion
}

TEST(Scheme, NoArtificialViscosityEqualsAlphaZero) {
  Settings st = scenes::dropImpact(1e-3);
  st.physics.avAlpha = 0.0;
  Scheme forcedOn = resolveScheme(st, true);
  forcedOn.artificialViscosity = true;  // Monaghan term with alpha = beta = 0
  const Scheme off = resolveScheme(st, true);
  ASSERT_FALSE(off.artificialViscosity);
  expectSameMotion(run(st, forcedOn), run(st, off));
}

TEST(Scheme, NoStressEqualsZeroViscosity) {
  Settings st = scenes::dropImpact(1e-3);
  st.physics.viscosity_Pas = 0.0;
  st.physics.avAlpha = 0.5;  // something must keep an inviscid impact tame
  // With stress the sweeps run over the neighbour list, without over the cell list; with a skin
  // the list holds the pairs in j order, not the cell list's, and the sums differ at round-off.
  // Without a skin both are in the cell list's order, so only the term itself can differ.
  st.numerics.neighbourSkin_dx = 0.0;
  Scheme forcedOn = resolveScheme(st, true);
  forcedOn.stress = true;  // velocity gradient, wall stress and the tau pair terms, all with eta = 0
  const Scheme off = resolveScheme(st, true);
  ASSERT_FALSE(off.stress);
  expectSameMotion(run(st, forcedOn), run(st, off));
  Scheme laplacian = off;
  laplacian.laplacianViscosity = true;  // the Morris term with eta = 0
  expectSameMotion(run(st, laplacian), run(st, off));
}

TEST(Scheme, NoGravityTermEqualsZeroGravity) {
  Settings st = scenes::dropImpact(1e-3);
  st.physics.gravity_ms2 = {0.0, 0.0, 0.0};
  Scheme forcedOn = resolveScheme(st, true);
  forcedOn.gravity = true;  // adds g = 0
  expectSameMotion(run(st, forcedOn), run(st, resolveScheme(st, true)));
}

TEST(Scheme, NoWallsEqualsAWallOutOfReach) {
  // Without walls there are no wall/dummy particles and no wall pass. A wall far below the
  // drop changes the cell grid (so the neighbour order, so the round-off) but no force.
  Settings st = scenes::freeBlock2d(0.01, 0.5, 0.1);
  st.fluids[0].velocityGradient_1s = {Vec3{-1.0, 0.5, 0.0}, Vec3{0.0, 1.0, 0.0}, Vec3{}};
  Settings withWall = st;
  WallSpec far;
  far.from = {-0.5, -0.5, 0.0};
  far.to = {0.5, -0.5, 0.0};
  far.normal = {0.0, 1.0, 0.0};
  withWall.walls.push_back(far);
  Simulation<2> a(st, buildScene<2>(st)), b(withWall, buildScene<2>(withWall));
  ASSERT_EQ(a.store().nWall, 0);
  ASSERT_GT(b.store().nWall, 0);
  for (int k = 0; k < 60; ++k) {
    a.advance(1e-4);
    b.advance(1e-4);
  }
  for (Eigen::Index i = 0; i < a.store().nFluid; ++i)
    for (int d = 0; d < 2; ++d) {
      EXPECT_NEAR(a.store().x()[d][i], b.store().x()[d][i], 1e-14);
      EXPECT_NEAR(a.store().v()[d][i], b.store().v()[d][i], 1e-12);
    }
}

TEST(Scheme, NoDensityDiffusionEqualsDeltaZero) {
  Settings st = scenes::dropImpact(1e-3);
  const Scheme off = resolveScheme(st, true);
  ASSERT_FALSE(off.densityDiffusion);
  Scheme forcedOn = off;
  forcedOn.densityDiffusion = true;  // the delta-SPH term with delta = 0
  expectSameMotion(run(st, forcedOn), run(st, off));
  // With delta = 0.1 it is in the pass list and changes the densities.
  st.physics.densityDiffusion = 0.1;
  const Scheme on = resolveScheme(st, true);
  const auto passes = passLabels(st, on);
  EXPECT_NE(std::find(passes.begin(), passes.end(), "hydro(continuity+density_diffusion+pressure+stress+"
                                                    "artificial_viscosity+gravity+energy)"), passes.end());
  EXPECT_FALSE((run(st, on).rho() == run(st, off).rho()).all());
}

TEST(Scheme, NoShiftingEqualsCoefficientZero) {
  Settings st = scenes::dropImpact(1e-3);
  const Scheme off = resolveScheme(st, true);
  ASSERT_FALSE(off.particleShifting);
  Scheme forcedOn = off;
  forcedOn.particleShifting = true;  // the shifting pass with A = 0
  expectSameMotion(run(st, forcedOn), run(st, off));
  // With A = 4 it runs first in each step and moves the particles.
  st.numerics.particleShifting = 4.0;
  const Scheme on = resolveScheme(st, true);
  EXPECT_EQ(passLabels(st, on).front(), "particle_shifting");
  EXPECT_FALSE((run(st, on).x()[1] == run(st, off).x()[1]).all());
}

TEST(Scheme, TransportVelocityPassesAndFieldsOnlyWhenOn) {
  Settings st = scenes::dropImpact(1e-3);
  const Scheme off = resolveScheme(st, true);
  ASSERT_FALSE(off.transportVelocity);
  for (const auto& f : Simulation<2>(st, buildScene<2>(st), off).store().fieldNames())
    EXPECT_EQ(f.find("transport"), std::string::npos) << f;
  for (const auto& p : passLabels(st, off)) EXPECT_EQ(p.find("transport"), std::string::npos) << p;
  const Simulation<2> plain(st, buildScene<2>(st));
  EXPECT_FALSE(plain.store().isActive(Field::TransportAcceleration));
  EXPECT_EQ(plain.store().aTransport()[0].size(), 0);  // nothing allocated
  st.numerics.transportVelocity = true;
  const Scheme on = resolveScheme(st, true);
  const auto passes = passLabels(st, on);
  EXPECT_NE(std::find(passes.begin(), passes.end(), "transport_acceleration"), passes.end());
  EXPECT_NE(std::find(passes.begin(), passes.end(), "transport_stress"), passes.end());
  const Simulation<2> tv(st, buildScene<2>(st));
  EXPECT_TRUE(tv.store().isActive(Field::TransportShift));
  EXPECT_EQ(tv.store().vShift()[0].size(), tv.store().size());
  // Default p_b = rho0 c0^2.
  EXPECT_DOUBLE_EQ(transportBackgroundPressure(st), st.physics.density_kgm3 * st.physics.soundSpeed_ms *
                                                         st.physics.soundSpeed_ms);
}

// A slip length of zero must be the no-slip wall exactly: the pass run with lambda = 0 gives the
// same motion as the scheme without it. And the pass is listed only when a slip length is set.
TEST(Scheme, NoSlipPassEqualsSlipLengthZero) {
  Settings st = scenes::dropImpact(1e-3);
  const Scheme off = resolveScheme(st, true);
  EXPECT_FALSE(off.wallSlip);
  Scheme on = off;
  on.wallSlip = true;  // slip length still 0
  expectSameMotion(run(st, on), run(st, off));
  st.physics.slipLength_m = 1e-4;
  const Scheme slip = resolveScheme(st, true);
  EXPECT_TRUE(slip.wallSlip);
  const auto passes = passLabels(st, slip);
  EXPECT_NE(std::find(passes.begin(), passes.end(), "wall_slip"), passes.end());

  {
    const ParticleStore<2> slipping = run(st, slip), sticking = run(scenes::dropImpact(1e-3), off);
    EXPECT_FALSE((slipping.v()[0] == sticking.v()[0]).all());  // the slip does reach the fluid
  }
}
