// The Oldroyd-B law (engine/laws/oldroyd_b.hpp) with the integrator that evolves its polymer
// stress (engine/integrator.hpp): the upper-convected Maxwell rate in the states where it is known
// in closed form, the start-up of simple shear against its analytic solution at second order in dt,
// the wall particles' share of the integration, the no-gradient wall value, the health monitor's
// conformation check, and which fields a scheme allocates.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/diagnostics.hpp"
#include "engine/integrator.hpp"
#include "engine/laws/oldroyd_b.hpp"
#include "engine/scene_builder.hpp"
#include "engine/simulation.hpp"
#include "tests/support/polymer.hpp"
#include "tests/support/scenes.hpp"

using namespace sph;
using namespace sph::polymer_tests;

namespace {

const OldroydBLaw kLaw{kEtaS, kEtaP, kLambda};

/// Start-up of simple shear at `rate_1s` to t_s; particle 0 is fluid, particle 1 a wall particle.
template <int D>
ParticleStore<D> integrateShear(double rate_1s, double t_s, int steps) {
  ParticleStore<D> s = twoParticles<D>(false);
  integrate<D>(s, kLaw, [&](double) { return simpleShear<D>(rate_1s); }, t_s, steps);
  return s;
}

template <class T>
class OldroydB : public ::testing::Test {};
using Dims = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(OldroydB, Dims);

}  // namespace

TYPED_TEST(OldroydB, SteadySimpleShearHasNoRateAndTheViscometricStress) {
  constexpr int D = TypeParam::value;
  ParticleStore<D> s = twoParticles<D>(false);
  const double g = 0.7;  // 1/s
  // The steady UCM state: tau_xy = eta_p g, N1 = tau_xx - tau_yy = 2 eta_p lambda g^2.
  s.tauPPred()[symIndex<D>(0, 1)][0] = kEtaP * g;
  s.tauPPred()[symIndex<D>(0, 0)][0] = 2.0 * kEtaP * kLambda * g * g;
  kLaw.apply(s, 0, simpleShear<D>(g));
  for (int k = 0; k < ParticleStore<D>::kStressComponents; ++k)
    EXPECT_NEAR(s.dtauPdt()[k][0], 0.0, 1e-15) << "component " << k;
  // The stress the momentum equation sees: solvent plus polymer.
  EXPECT_DOUBLE_EQ(s.tau()[symIndex<D>(0, 1)][0], (kEtaS + kEtaP) * g);
  EXPECT_DOUBLE_EQ(s.tau()[symIndex<D>(0, 0)][0], 2.0 * kEtaP * kLambda * g * g);
  EXPECT_EQ(s.tau()[symIndex<D>(1, 1)][0], 0.0);
}

TYPED_TEST(OldroydB, AtRestTheStressRelaxes) {
  constexpr int D = TypeParam::value;
  ParticleStore<D> s = twoParticles<D>(false);
  for (int k = 0; k < ParticleStore<D>::kStressComponents; ++k) s.tauPPred()[k][0] = 1.0 + k;
  kLaw.apply<D>(s, 0, Eigen::Matrix<double, D, D>::Zero());
  for (int k = 0; k < ParticleStore<D>::kStressComponents; ++k) {
    EXPECT_DOUBLE_EQ(s.dtauPdt()[k][0], -(1.0 + k) / kLambda);
    EXPECT_DOUBLE_EQ(s.tau()[k][0], 1.0 + k);
  }
}

TYPED_TEST(OldroydB, StartUpOfSimpleShearConvergesAtSecondOrder) {
  constexpr int D = TypeParam::value;
  const double g = 2.0, t = 1.5 * kLambda;  // Wi = lambda g = 10: tau_xx is 20x tau_xy at the end
  const auto [xyExact, xxExact] = startUpShear(g, t);
  double previous = 0.0;
  for (const int steps : {100, 200, 400}) {
    const ParticleStore<D> s = integrateShear<D>(g, t, steps);
    const double errXy = std::abs(s.tauP()[symIndex<D>(0, 1)][0] / xyExact - 1.0);
    const double errXx = std::abs(s.tauP()[symIndex<D>(0, 0)][0] / xxExact - 1.0);
    SCOPED_TRACE(::testing::Message() << steps << " steps: tau_xy error " << errXy << ", tau_xx error " << errXx);
    // dt = lambda / 67 at 100 steps (measured error 4e-5): 1e-3 holds a second-order scheme and
    // fails a first-order one, whose error is of order dt / lambda = 1.5e-2.
    EXPECT_LT(std::max(errXy, errXx), 1e-3);
    // Halving dt divides the error by about 4 (3 to 5 allows the higher-order terms at 100 steps).
    if (previous > 0.0) {
      EXPECT_GT(previous / errXx, 3.0);
      EXPECT_LT(previous / errXx, 5.0);
    }
    previous = errXx;
    // The other components stay exactly 0 (tau_yy: no L_yx to feed it).
    EXPECT_EQ(s.tauP()[symIndex<D>(1, 1)][0], 0.0);
    // The wall particle is integrated too, with the same L: the same values bit for bit.
    for (int k = 0; k < ParticleStore<D>::kStressComponents; ++k) EXPECT_EQ(s.tauP()[k][1], s.tauP()[k][0]);
    // ... and the velocity is not (walls do not move).
    EXPECT_EQ(s.v()[0][1], 0.0);
  }
}

TYPED_TEST(OldroydB, AWallWithoutGradientCarriesNoStress) {
  constexpr int D = TypeParam::value;
  ParticleStore<D> s = twoParticles<D>(false);
  for (int k = 0; k < ParticleStore<D>::kStressComponents; ++k) {
    s.tauP()[k][1] = s.tauPPred()[k][1] = s.dtauPdt()[k][1] = s.tau()[k][1] = 3.0;
  }
  kLaw.applyWithoutGradient(s, 1);
  for (int k = 0; k < ParticleStore<D>::kStressComponents; ++k) {
    EXPECT_EQ(s.tauP()[k][1], 0.0);
    EXPECT_EQ(s.tauPPred()[k][1], 0.0);
    EXPECT_EQ(s.dtauPdt()[k][1], 0.0);
    EXPECT_EQ(s.tau()[k][1], 0.0);
  }
  // And it keeps none: the integrator kicks it with a zero rate.
  LeapfrogIntegrator<D> integrator;
  integrator.kickDrift(s, 0.1);
  integrator.kick(s, 0.1);
  for (int k = 0; k < ParticleStore<D>::kStressComponents; ++k) EXPECT_EQ(s.tauP()[k][1], 0.0);
}

TEST(OldroydBHealth, ANonPositiveConformationStopsTheRun) {
  Settings st = scenes::dropImpact(1e-3);
  st.physics.polymerViscosity_Pas = kEtaP;
  st.physics.relaxationTime_s = kLambda;
  Simulation<2> sim(st, buildScene<2>(st));
  ASSERT_TRUE(sim.store().isActive(Field::PolymerStress));
  EXPECT_FALSE(checkHealth(sim.store(), st, 1e-5, 1e-5).has_value());
  ParticleStore<2> s = sim.store();
  // c_xx = 1 + (lambda / eta_p) tau_xx = -0.5 at particle 9; c_yy stays 1: an eigenvalue -0.5.
  s.tauP()[symIndex<2>(0, 0)][9] = -1.5 * kEtaP / kLambda;
  const auto pb = checkHealth(s, st, 1e-5, 1e-5);
  ASSERT_TRUE(pb.has_value());
  EXPECT_EQ(pb->failure, HealthFailure::ConformationLost);
  EXPECT_EQ(pb->ids, std::vector<std::int64_t>{s.id[9]});
  EXPECT_NE(pb->what.find("-0.5"), std::string::npos) << pb->what;
  EXPECT_NE(likelyCause(*pb, st, sim.limits(), 1e-5, 0.0).find("Weissenberg"), std::string::npos);
  // A conformation that is positive definite but far from I passes (a stretched polymer is fine).
  s.tauP()[symIndex<2>(0, 0)][9] = 1e3;
  s.tauP()[symIndex<2>(0, 1)][9] = 0.5 * std::sqrt(1e3 * kLambda / kEtaP + 1.0) * kEtaP / kLambda;
  EXPECT_FALSE(checkHealth(s, st, 1e-5, 1e-5).has_value());
}

TEST(OldroydBScheme, ThePolymerFieldsExistOnlyWithAPolymer) {
  Settings st = scenes::dropImpact(1e-3);
  {
    Simulation<2> newtonian(st, buildScene<2>(st));
    for (Field f : {Field::PolymerStress, Field::PolymerStressPred, Field::PolymerStressRate})
      EXPECT_FALSE(newtonian.store().isActive(f)) << fieldInfo(f).name;
    EXPECT_FALSE(std::isfinite(newtonian.limits().elastic_s));
  }
  st.physics.polymerViscosity_Pas = kEtaP;
  st.physics.relaxationTime_s = kLambda;
  Simulation<2> polymer(st, buildScene<2>(st));
  for (Field f : {Field::PolymerStress, Field::PolymerStressPred, Field::PolymerStressRate})
    EXPECT_TRUE(polymer.store().isActive(f)) << fieldInfo(f).name;
  // c_e = sqrt(eta_p / (rho0 lambda)); the limits 0.25 h / c_e and lambda / 2.
  const double h = st.numerics.smoothingRatio * st.numerics.spacing_m;
  EXPECT_DOUBLE_EQ(polymer.limits().elastic_s, 0.25 * h / std::sqrt(kEtaP / (st.physics.density_kgm3 * kLambda)));
  EXPECT_DOUBLE_EQ(polymer.limits().relaxation_s, 0.5 * kLambda);
}
