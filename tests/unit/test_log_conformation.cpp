// The log-conformation form of the Oldroyd-B law (engine/laws/log_conformation.hpp) with the
// integrator that evolves Psi = log c (engine/integrator.hpp): its rate against the
// upper-convected Maxwell rate of c for any c (equal eigenvalues included), relaxation at rest,
// steady and start-up simple shear, planar extension, the plain form on the same velocity
// history, the no-gradient wall value, the health monitor, and which fields a scheme allocates.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "engine/diagnostics.hpp"
#include "engine/integrator.hpp"
#include "engine/laws/log_conformation.hpp"
#include "engine/laws/oldroyd_b.hpp"
#include "engine/scene_builder.hpp"
#include "engine/simulation.hpp"
#include "tests/support/polymer.hpp"
#include "tests/support/scenes.hpp"

using namespace sph;
using namespace sph::polymer_tests;

namespace {

constexpr double kModulus = kEtaP / kLambda;                // G (Pa)
const LogConformationLaw kLaw{kEtaS, kEtaP, kLambda};
const OldroydBLaw kPlainLaw{kEtaS, kEtaP, kLambda};

template <int D>
void setPacked(std::span<Eigen::ArrayXd> columns, Eigen::Index i, const Mat<D>& m) {
  for (int a = 0; a < D; ++a)
    for (int b = a; b < D; ++b) columns[symIndex<D>(a, b)][i] = m(a, b);
}

/// log c of a symmetric positive definite c, by the iterative solver in long double (not the
/// law's closed form, and with 3 more digits for the central difference below).
template <int D>
Mat<D> logOf(const Mat<D>& c) {
  using Long = Eigen::Matrix<long double, D, D>;
  Eigen::SelfAdjointEigenSolver<Long> eig(c.template cast<long double>().eval());
  const Long log = eig.eigenvectors() * eig.eigenvalues().array().log().matrix().asDiagonal() * eig.eigenvectors().transpose();
  return log.template cast<double>();
}

/// The largest |entry|.
template <int D>
double maxAbs(const Mat<D>& m) {
  return m.cwiseAbs().maxCoeff();
}

/// tau_p of particle i, whichever form the store carries.
template <int D>
Mat<D> polymerStress(const ParticleStore<D>& s, Eigen::Index i) {
  if (s.isActive(Field::PolymerStress)) return symmetricAt<D>(s.tauP(), i);
  return polymerStressOfLogConformation<D>(symmetricAt<D>(s.psi(), i), kModulus);
}

template <class T>
class LogConformation : public ::testing::Test {};
using Dims = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(LogConformation, Dims);

}  // namespace

// The law's rate is d/dt log c for c evolving by the upper-convected Maxwell equation
// dc/dt = L c + c L^T - (c - I) / lambda, checked by a central difference of log(c + t dc/dt)
// at t = 0, at c = I (where every run starts: three equal eigenvalues), at a c with two equal
// eigenvalues, near-equal ones, and far from I (eigenvalues from 1e-2 to 1e3), for a general L.
TYPED_TEST(LogConformation, RateIsTheUpperConvectedRateOfLogC) {
  constexpr int D = TypeParam::value;
  Mat<D> L;  // no symmetry, a rotation, a shear and a stretch at once
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) L(a, b) = 0.3 * (a + 1) - 0.7 * b + 0.25 * a * b - (a == b ? 0.4 * a : 0.0);
  Mat<D> Q = Mat<D>::Identity();  // a rotation, so that no c is diagonal in the axes
  Q.template topLeftCorner<2, 2>() << std::cos(0.6), -std::sin(0.6), std::sin(0.6), std::cos(0.6);
  const auto withEigenvalues = [&](std::initializer_list<double> l) {
    Eigen::Matrix<double, D, 1> d = Eigen::Matrix<double, D, 1>::Ones();
    int k = 0;
    for (double v : l)
      if (k < D) d(k++) = v;
    return Mat<D>(Q * d.asDiagonal() * Q.transpose());
  };
  const std::pair<const char*, Mat<D>> cases[] = {
      {"c = I", Mat<D>::Identity()},
      {"two equal eigenvalues", withEigenvalues({2.5, 2.5, 0.4})},
      {"near-equal eigenvalues", withEigenvalues({2.5, 2.5 * (1 + 1e-9), 0.4})},
      {"far from I", withEigenvalues({1e2, 1e-1, 7.0})},
  };
  for (const auto& [label, c] : cases) {
    SCOPED_TRACE(label);
    ParticleStore<D> s = twoParticles<D>(true);
    setPacked<D>(s.psiPred(), 0, logOf<D>(c));
    kLaw.apply(s, 0, L);
    const Mat<D> rate = symmetricAt<D>(s.dpsidt(), 0);
    const Mat<D> dc = L * c + c * L.transpose() - (c - Mat<D>::Identity()) / kLambda;
    // The step: 1e-5 of the relative rate c^-1/2 dc c^-1/2, so the difference's truncation error
    // (t^2 / 6 of the third derivative) is about 1e-10 of the rate; its round-off, that of log c
    // (1e-19 times c's condition number, 1e3) over 2t, is as small. Measured: 4e-11 to 1.2e-9
    // (far from I), so 1e-8; taking w_kl = 0 at equal eigenvalues would be 33% off at c = I.
    Eigen::SelfAdjointEigenSolver<Mat<D>> eigC(c);
    const Mat<D> rootInverse = eigC.operatorInverseSqrt();
    const double t = 1e-5 / maxAbs<D>(rootInverse * dc * rootInverse);
    const Mat<D> expected = (logOf<D>(c + t * dc) - logOf<D>(c - t * dc)) / (2.0 * t);
    EXPECT_LT(maxAbs<D>(rate - expected), 1e-8 * maxAbs<D>(expected)) << "rate\n" << rate << "\nexpected\n" << expected;
    // ... and tau = eta_s (L + L^T) + G (c - I), to round-off (measured 5e-16).
    const Mat<D> tau = symmetricAt<D>(s.tau(), 0);
    const Mat<D> tauExpected = kEtaS * (L + L.transpose()) + kModulus * (c - Mat<D>::Identity());
    EXPECT_LT(maxAbs<D>(tau - tauExpected), 1e-12 * maxAbs<D>(tauExpected));
  }
}

TYPED_TEST(LogConformation, SteadySimpleShearHasNoRateAndTheViscometricStress) {
  constexpr int D = TypeParam::value;
  ParticleStore<D> s = twoParticles<D>(true);
  const double g = 0.7;  // 1/s: Wi = lambda g = 3.5, c_xx = 1 + 2 Wi^2 = 25.5
  // The steady UCM state: tau_xy = eta_p g, N1 = tau_xx - tau_yy = 2 eta_p lambda g^2.
  Mat<D> c = Mat<D>::Identity();
  c(0, 1) = c(1, 0) = kLambda * g;
  c(0, 0) += 2.0 * kLambda * kLambda * g * g;
  setPacked<D>(s.psiPred(), 0, logOf<D>(c));
  kLaw.apply(s, 0, simpleShear<D>(g));
  // Zero to round-off: the rate's terms are of order g |Psi| ~ 2 1/s, each rounded at 1e-16 of
  // that, and log c is itself a few ulps off.
  for (int k = 0; k < ParticleStore<D>::kStressComponents; ++k)
    EXPECT_NEAR(s.dpsidt()[k][0], 0.0, 1e-14) << "component " << k;
  // The stress the momentum equation sees: solvent plus polymer (G (c - I) with c ~ 25: a few ulps).
  EXPECT_NEAR(s.tau()[symIndex<D>(0, 1)][0], (kEtaS + kEtaP) * g, 1e-14);
  EXPECT_NEAR(s.tau()[symIndex<D>(0, 0)][0], 2.0 * kEtaP * kLambda * g * g, 1e-13);
  EXPECT_NEAR(s.tau()[symIndex<D>(1, 1)][0], 0.0, 1e-14);
}

TYPED_TEST(LogConformation, AtRestTheStressRelaxesAtOneOverLambda) {
  constexpr int D = TypeParam::value;
  ParticleStore<D> s = twoParticles<D>(true);
  Mat<D> tau0;  // a polymer stress with every component, c = I + tau0 / G positive definite
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) tau0(a, b) = a == b ? 0.5 + 0.3 * a : 0.1 * (a + b);
  setPacked<D>(s.psi(), 0, logOf<D>(Mat<D>(Mat<D>::Identity() + tau0 / kModulus)));
  setPacked<D>(s.psiPred(), 0, symmetricAt<D>(s.psi(), 0));
  const auto rest = [](double) { return Mat<D>::Zero().eval(); };
  // tau_p(t) = tau_p(0) e^{-t / lambda}: at dt = lambda / 20 to Heun's (dt / lambda)^2 / 2 of
  // tau_p(t) = e^-3 tau_p(0), 6e-5 of tau_p(0) (measured 5.5e-5 in 2D), so 1e-4; 4x closer at dt / 2.
  double previous = 0.0;
  for (const int steps : {60, 120}) {
    ParticleStore<D> run = s;
    integrate<D>(run, kLaw, rest, 3.0 * kLambda, steps);
    const double err = maxAbs<D>(polymerStress<D>(run, 0) - std::exp(-3.0) * tau0) / maxAbs<D>(tau0);
    SCOPED_TRACE(::testing::Message() << steps << " steps: error " << err);
    EXPECT_LT(err, 1e-4 * std::pow(60.0 / steps, 2));
    if (previous > 0.0) {
      EXPECT_GT(previous / err, 3.0);
      EXPECT_LT(previous / err, 5.0);
    }
    previous = err;
  }
  // Psi -> 0: after 40 lambda, c - I is e^-40 ~ 4e-18 of where it started.
  integrate<D>(s, kLaw, rest, 40.0 * kLambda, 800);
  EXPECT_LT(maxAbs<D>(symmetricAt<D>(s.psi(), 0)), 1e-15);
}

TYPED_TEST(LogConformation, StartUpOfSimpleShearConvergesAtSecondOrder) {
  constexpr int D = TypeParam::value;
  const double g = 2.0, t = 1.5 * kLambda;  // Wi = lambda g = 10: tau_xx is 20x tau_xy at the end
  const auto [xyExact, xxExact] = startUpShear(g, t);
  double previous = 0.0;
  for (const int steps : {100, 200, 400}) {
    ParticleStore<D> s = twoParticles<D>(true);
    integrate<D>(s, kLaw, [&](double) { return simpleShear<D>(g); }, t, steps);
    const Mat<D> tauP = polymerStress<D>(s, 0);
    const double errXy = std::abs(tauP(0, 1) / xyExact - 1.0), errXx = std::abs(tauP(0, 0) / xxExact - 1.0);
    SCOPED_TRACE(::testing::Message() << steps << " steps: tau_xy error " << errXy << ", tau_xx error " << errXx);
    // The plain form's bound (test_oldroyd_b.cpp), 0.6% at dt = lambda / 67. Measured 0.18% at 100
    // steps, 0.013% at 400: 45x the plain form's error, whose tau_p is a polynomial times
    // exponentials here, while Psi's equation is nonlinear (log c spans +-5.3 at Wi = 10).
    EXPECT_LT(std::max(errXy, errXx), 6e-3);
    // Halving dt divides the error by about 4 (3 to 5 allows the higher-order terms at 100 steps).
    if (previous > 0.0) {
      EXPECT_GT(previous / errXx, 3.0);
      EXPECT_LT(previous / errXx, 5.0);
    }
    previous = errXx;
    // tau_yy: the exact solution has none; the log form's steps do not keep c_yy = 1 exactly
    // (the plain form's do: test_oldroyd_b.cpp), so it is an integration error: 1.2e-4 of tau_xy
    // at 100 steps, falling 4x as dt halves: below 2e-4 (100 / steps)^2 of it.
    EXPECT_LT(std::abs(tauP(1, 1)), 2e-4 * std::pow(100.0 / steps, 2) * xyExact);
    // The wall particle is integrated too, with the same L: the same values bit for bit.
    for (int k = 0; k < ParticleStore<D>::kStressComponents; ++k) EXPECT_EQ(s.psi()[k][1], s.psi()[k][0]);
    EXPECT_EQ(s.v()[0][1], 0.0);  // ... and the velocity is not (walls do not move)
  }
}

// Planar extension v = eps (x, -y) at lambda eps = 0.4, below the UCM's blow-up at 0.5:
// c_xx = c_x + (1 - c_x) e^{-(1 - 2 lambda eps) t / lambda}, c_x = 1 / (1 - 2 lambda eps), and c_yy
// the same with -eps, so tau_xx -> 2 eta_p eps / (1 - 2 lambda eps), tau_yy -> -2 eta_p eps / (1 + 2 lambda eps).
TYPED_TEST(LogConformation, PlanarExtensionApproachesTheSteadyStress) {
  constexpr int D = TypeParam::value;
  const double eps = 0.4 / kLambda;
  Mat<D> L = Mat<D>::Zero();
  L(0, 0) = eps;
  L(1, 1) = -eps;
  const auto exact = [&](double t) {
    const double cx = 1.0 / (1.0 - 2.0 * kLambda * eps), cy = 1.0 / (1.0 + 2.0 * kLambda * eps);
    return std::pair{kModulus * (cx - 1.0) * (1.0 - std::exp(-(1.0 - 2.0 * kLambda * eps) * t / kLambda)),
                     kModulus * (cy - 1.0) * (1.0 - std::exp(-(1.0 + 2.0 * kLambda * eps) * t / kLambda))};
  };
  // On the way (t = 5 lambda, c_xx at 3.6 of its final 5): Heun's second-order error at
  // dt = lambda / 10, measured 5e-4 (tau_xx) and 1.5e-5 (tau_yy, which settles 9x faster).
  ParticleStore<D> s = twoParticles<D>(true);
  integrate<D>(s, kLaw, [&](double) { return L; }, 5.0 * kLambda, 50);
  const auto [xx5, yy5] = exact(5.0 * kLambda);
  EXPECT_NEAR(polymerStress<D>(s, 0)(0, 0), xx5, 1e-3 * xx5);
  EXPECT_NEAR(polymerStress<D>(s, 0)(1, 1), yy5, 1e-4 * std::abs(yy5));
  // Settled (t = 80 lambda: e^-16 of the transient left): the steady stress, which the scheme holds
  // exactly (its rate is zero there), to 1e-6: the transient's remainder, 1.1e-7 (measured 1.13e-7).
  integrate<D>(s, kLaw, [&](double) { return L; }, 75.0 * kLambda, 750);
  const Mat<D> tauP = polymerStress<D>(s, 0);
  const double xxSteady = 2.0 * kEtaP * eps / (1.0 - 2.0 * kLambda * eps);
  const double yySteady = -2.0 * kEtaP * eps / (1.0 + 2.0 * kLambda * eps);
  EXPECT_NEAR(tauP(0, 0), xxSteady, 1e-6 * xxSteady);
  EXPECT_NEAR(tauP(1, 1), yySteady, 1e-6 * std::abs(yySteady));
  EXPECT_LT(std::abs(tauP(0, 1)), 1e-15);  // no shear: the axes are the eigenbasis throughout
  if constexpr (D == 3) EXPECT_LT(std::abs(tauP(2, 2)), 1e-15);  // nothing stretches z
}

// Both forms integrate the same equation: on the same velocity history (a shear, an extension and
// a rotation that change over time, Wi about 1) their tau_p agree to the time-integration error,
// which falls 4x when dt halves (each form second order toward the same exact solution).
TYPED_TEST(LogConformation, BothFormsGiveTheSameStressOnTheSameVelocityHistory) {
  constexpr int D = TypeParam::value;
  const double w = 2.0 * M_PI / (2.0 * kLambda);  // one period over the run
  const auto L = [&](double t) {
    Mat<D> m = Mat<D>::Zero();
    m(0, 1) = 0.2 * (1.0 + std::sin(w * t));   // shear, Wi up to 2
    m(0, 0) = 0.04 * std::cos(w * t);          // extension, lambda eps up to 0.2
    m(1, 1) = -m(0, 0);
    m(1, 0) = -0.05;                           // with m(0, 1), a rotation
    if constexpr (D == 3) { m(2, 0) = 0.1 * std::sin(0.5 * w * t); m(0, 2) = -0.03; }
    return m;
  };
  const double t = 2.0 * kLambda;
  double previous = 0.0;
  for (const int steps : {100, 200, 400}) {
    ParticleStore<D> plain = twoParticles<D>(false), log = twoParticles<D>(true);
    integrate<D>(plain, kPlainLaw, L, t, steps);
    integrate<D>(log, kLaw, L, t, steps);
    const Mat<D> tauPlain = polymerStress<D>(plain, 0);
    const double diff = maxAbs<D>(polymerStress<D>(log, 0) - tauPlain) / maxAbs<D>(tauPlain);
    SCOPED_TRACE(::testing::Message() << steps << " steps: difference " << diff);
    // dt = lambda / 50 .. / 200: they differ by 1.9e-4 (2D) and 2.5e-4 (3D) of tau_p at 100 steps.
    EXPECT_LT(diff, 5e-4 * std::pow(100.0 / steps, 2));
    if (previous > 0.0) {
      EXPECT_GT(previous / diff, 3.0);
      EXPECT_LT(previous / diff, 5.0);
    }
    previous = diff;
  }
}

TYPED_TEST(LogConformation, AWallWithoutGradientCarriesNoStress) {
  constexpr int D = TypeParam::value;
  ParticleStore<D> s = twoParticles<D>(true);
  for (int k = 0; k < ParticleStore<D>::kStressComponents; ++k)
    s.psi()[k][1] = s.psiPred()[k][1] = s.dpsidt()[k][1] = s.tau()[k][1] = 3.0;
  kLaw.applyWithoutGradient(s, 1);
  for (int k = 0; k < ParticleStore<D>::kStressComponents; ++k) {
    EXPECT_EQ(s.psi()[k][1], 0.0);  // c = I
    EXPECT_EQ(s.psiPred()[k][1], 0.0);
    EXPECT_EQ(s.dpsidt()[k][1], 0.0);
    EXPECT_EQ(s.tau()[k][1], 0.0);
  }
  // And it keeps none: the integrator kicks it with a zero rate.
  LeapfrogIntegrator<D> integrator;
  integrator.kickDrift(s, 0.1);
  integrator.kick(s, 0.1);
  for (int k = 0; k < ParticleStore<D>::kStressComponents; ++k) EXPECT_EQ(s.psi()[k][1], 0.0);
}

namespace {
Settings logConformationDrop() {
  Settings st = scenes::dropImpact(1e-3);
  st.physics.polymerViscosity_Pas = kEtaP;
  st.physics.relaxationTime_s = kLambda;
  st.physics.polymerForm = PolymerForm::LogConformation;
  return st;
}
}  // namespace

// c = exp(Psi) is positive definite for any finite Psi: a strongly stretched one is healthy (the
// plain form's conformation check has nothing to check), a NaN in Psi is not.
TEST(LogConformationHealth, OnlyANonFiniteLogConformationStopsTheRun) {
  const Settings st = logConformationDrop();
  Simulation<2> sim(st, buildScene<2>(st));
  EXPECT_FALSE(checkHealth(sim.store(), st, 1e-5, 1e-5).has_value());
  ParticleStore<2> s = sim.store();
  s.psi()[symIndex<2>(0, 0)][9] = 30.0;  // c_xx = 1e13
  s.psi()[symIndex<2>(1, 1)][9] = -30.0;
  s.psi()[symIndex<2>(0, 1)][9] = 5.0;
  EXPECT_FALSE(checkHealth(s, st, 1e-5, 1e-5).has_value());
  s.psi()[symIndex<2>(0, 1)][9] = std::numeric_limits<double>::quiet_NaN();
  const auto pb = checkHealth(s, st, 1e-5, 1e-5);
  ASSERT_TRUE(pb.has_value());
  EXPECT_EQ(pb->failure, HealthFailure::NonFinite);
  EXPECT_EQ(pb->ids, std::vector<std::int64_t>{s.id[9]});
  EXPECT_NE(pb->what.find("log_conformation"), std::string::npos) << pb->what;
}

TEST(LogConformationScheme, ItsFieldsExistOnlyWithThatForm) {
  const Field logFields[] = {Field::LogConformation, Field::LogConformationPred, Field::LogConformationRate};
  const Field plainFields[] = {Field::PolymerStress, Field::PolymerStressPred, Field::PolymerStressRate};
  Settings st = logConformationDrop();
  Simulation<2> log(st, buildScene<2>(st));
  for (Field f : logFields) EXPECT_TRUE(log.store().isActive(f)) << fieldInfo(f).name;
  for (Field f : plainFields) EXPECT_FALSE(log.store().isActive(f)) << fieldInfo(f).name;
  // The polymer's time-step limits are the plain form's.
  EXPECT_DOUBLE_EQ(log.limits().relaxation_s, 0.5 * kLambda);
  st.physics.polymerForm = PolymerForm::Stress;
  Simulation<2> plain(st, buildScene<2>(st));
  for (Field f : logFields) EXPECT_FALSE(plain.store().isActive(f)) << fieldInfo(f).name;
  for (Field f : plainFields) EXPECT_TRUE(plain.store().isActive(f)) << fieldInfo(f).name;
  EXPECT_EQ(plain.limits().elastic_s, log.limits().elastic_s);
  st = scenes::dropImpact(1e-3);
  st.physics.polymerForm = PolymerForm::LogConformation;  // (the case reader refuses this without eta_p)
  Simulation<2> newtonian(st, buildScene<2>(st));
  for (Field f : logFields) EXPECT_FALSE(newtonian.store().isActive(f)) << fieldInfo(f).name;
  for (Field f : plainFields) EXPECT_FALSE(newtonian.store().isActive(f)) << fieldInfo(f).name;
}
