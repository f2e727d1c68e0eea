// Monaghan's artificial stress (engine/passes/artificial_stress.hpp): the repulsive stress R a
// particle gets against the tensile part of its total stress, in the states where it is known in
// closed form, and its pair weight.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/passes/artificial_stress.hpp"
#include "kernels/cubic_spline.hpp"

using namespace sph;

namespace {

constexpr double kEpsilon = 0.2, kRho = 1000.0;

/// One fluid particle with pressure p_Pa and deviatoric stress tau (packed by symIndex).
ParticleStore<2> oneParticle(double p_Pa, double tauXX, double tauYY, double tauXY) {
  ParticleStore<2> s;
  s.resize(1, 0, 0);
  for (Field f : {Field::Stress, Field::ArtificialStress}) s.activate(f);
  s.rhoPred().setConstant(kRho);
  s.p()[0] = p_Pa;
  s.tau()[symIndex<2>(0, 0)][0] = tauXX;
  s.tau()[symIndex<2>(1, 1)][0] = tauYY;
  s.tau()[symIndex<2>(0, 1)][0] = tauXY;
  return s;
}

double R(const ParticleStore<2>& s, int a, int b) {
  return s.column<Field::ArtificialStress>()[symIndex<2>(a, b)][0];
}

}  // namespace

// Round-off: the eigen-decomposition of a 2x2 with entries ~1e3 Pa, divided by rho^2 = 1e6.
constexpr double kTol = 1e-12;

TEST(ArtificialStress, NoneUnderCompression) {
  // p = 500 Pa with a shear of 100 Pa: principal stresses -400 and -600 Pa, both compressive.
  auto s = oneParticle(500.0, 0.0, 0.0, 100.0);
  artificialStressOf(s, 0, kEpsilon);
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) EXPECT_EQ(R(s, a, b), 0.0);
}

TEST(ArtificialStress, OpposesATensionAlongItsAxis) {
  // sigma = diag(tau_xx - p, -p) = diag(+300, -100) Pa: only x is tensile.
  auto s = oneParticle(100.0, 400.0, 0.0, 0.0);
  artificialStressOf(s, 0, kEpsilon);
  EXPECT_NEAR(R(s, 0, 0), -kEpsilon * 300.0 / (kRho * kRho), kTol);
  EXPECT_NEAR(R(s, 1, 1), 0.0, kTol);
  EXPECT_NEAR(R(s, 0, 1), 0.0, kTol);
}

TEST(ArtificialStress, FollowsThePrincipalAxes) {
  // A tension T = 300 Pa along the unit vector n at 30 degrees, -100 Pa across it:
  // sigma = -100 I + 400 n n^T, so R = -epsilon 300/rho^2 n n^T.
  const double c = std::cos(M_PI / 6.0), sn = std::sin(M_PI / 6.0);
  const double p = 100.0;
  auto s = oneParticle(p, 400.0 * c * c, 400.0 * sn * sn, 400.0 * c * sn);
  artificialStressOf(s, 0, kEpsilon);
  const double scale = -kEpsilon * 300.0 / (kRho * kRho);
  EXPECT_NEAR(R(s, 0, 0), scale * c * c, kTol);
  EXPECT_NEAR(R(s, 1, 1), scale * sn * sn, kTol);
  EXPECT_NEAR(R(s, 0, 1), scale * c * sn, kTol);
}

TEST(ArtificialStress, ANegativePressureIsATensionToo) {
  // No deviatoric stress, p = -200 Pa: isotropic tension of 200 Pa.
  auto s = oneParticle(-200.0, 0.0, 0.0, 0.0);
  artificialStressOf(s, 0, kEpsilon);
  EXPECT_NEAR(R(s, 0, 0), -kEpsilon * 200.0 / (kRho * kRho), kTol);
  EXPECT_NEAR(R(s, 1, 1), -kEpsilon * 200.0 / (kRho * kRho), kTol);
  EXPECT_NEAR(R(s, 0, 1), 0.0, kTol);
}

TEST(ArtificialStress, PairWeightIsOneAtTheSpacingAndFallsAsTheFourthPower) {
  const double dx = 1e-3;
  const kernels::CubicSpline<2> kernel(1.5 * dx);
  const ArtificialStressWeight<kernels::CubicSpline<2>> f(kernel, dx);
  EXPECT_NEAR(f(dx), 1.0, 1e-14);
  const double ratio = kernel.W(0.5 * dx) / kernel.W(dx);
  EXPECT_NEAR(f(0.5 * dx), std::pow(ratio, 4), 1e-12);
  EXPECT_GT(f(0.5 * dx), 1.0);  // closer than dx: a stronger repulsion
  EXPECT_LT(f(1.5 * dx), 1.0);
  EXPECT_EQ(f(2.0 * 1.5 * dx), 0.0);  // outside the kernel
}
