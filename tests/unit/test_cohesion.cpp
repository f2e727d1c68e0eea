// The pairwise cohesion force's calibration (kernels/cohesion.hpp) against the definition, evaluated
// independently: sigma = -(n^2 / 2) integral_0^inf z Phi(z) dz with Phi the pair potential integrated
// over a plane (scipy's adaptive quadrature, nested: 0.0475678132 in 2D, 0.0423573929 in 3D for
// s = n = h_c = 1), and the bulk virial (n^2 / (2D)) integral F r d^D r (-0.3033122419, -0.2988773848).
#include <gtest/gtest.h>

#include <cmath>

#include "kernels/cohesion.hpp"

using namespace sph;

namespace {

TEST(Cohesion, SigmaCoefficientIsTheHalfSpaceEnergyIntegral) {
  EXPECT_NEAR(kernels::TartakovskyMeakinCohesion<2>::sigmaCoefficient(), 0.0475678132, 1e-9);
  EXPECT_NEAR(kernels::TartakovskyMeakinCohesion<3>::sigmaCoefficient(), 0.0423573929, 1e-9);
}

TEST(Cohesion, CalibratedStrengthGivesSigmaBack) {
  const double sigma = 0.07, dx = 5e-5, hc = 3.2 * dx;
  const double n2 = 1.0 / (dx * dx), n3 = n2 / dx;
  const auto f2 = kernels::TartakovskyMeakinCohesion<2>::forSurfaceTension(sigma, n2, hc);
  const auto f3 = kernels::TartakovskyMeakinCohesion<3>::forSurfaceTension(sigma, n3, hc);
  EXPECT_GT(f2.strength_N, 0.0);  // cohesive: attracts beyond h_c / 3
  EXPECT_NEAR(f2.strength_N * 0.0475678132 * n2 * n2 * std::pow(hc, 4), sigma, 1e-8 * sigma);
  EXPECT_NEAR(f3.strength_N * 0.0423573929 * n3 * n3 * std::pow(hc, 5), sigma, 1e-8 * sigma);
  EXPECT_NEAR(f2.bulkVirial_Pa(n2) / (sigma / hc), -0.3033122419 / 0.0475678132, 1e-8);
  EXPECT_NEAR(f3.bulkVirial_Pa(n3) / (sigma / hc), -0.2988773848 / 0.0423573929, 1e-8);
}

TEST(Cohesion, RepelsInsideAThirdOfTheRangeAttractsBeyondAndVanishesAtIt) {
  const kernels::TartakovskyMeakinCohesion<2> f{2.0, 3.0};
  EXPECT_NEAR(f.forceOverR(0.5) * 0.5, 2.0 * std::cos(0.25 * M_PI), 1e-14);
  EXPECT_GT(f.forceOverR(0.9), 0.0);
  EXPECT_NEAR(f.forceOverR(1.0), 0.0, 1e-15);
  EXPECT_LT(f.forceOverR(1.1), 0.0);
  EXPECT_NEAR(f.forceOverR(3.0 - 1e-12), 0.0, 1e-11);
  EXPECT_EQ(f.forceOverR(3.0), 0.0);
  EXPECT_EQ(f.forceOverR(4.0), 0.0);
}

}  // namespace
