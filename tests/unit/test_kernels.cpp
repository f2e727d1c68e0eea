// Smoothing kernels: normalisation, gradient consistency, compact support; Tait EOS round trip.
#include <gtest/gtest.h>

#include <cmath>

#include "kernels/cubic_spline.hpp"
#include "kernels/tait.hpp"
#include "kernels/wendland_c2.hpp"

using namespace sph::kernels;

template <class T>
class KernelTest : public ::testing::Test {};

template <class K, int D>
struct Typed { using Kernel = K; static constexpr int kDim = D; };

using Kernels = ::testing::Types<Typed<CubicSpline<2>, 2>, Typed<CubicSpline<3>, 3>,
                                 Typed<WendlandC2<2>, 2>, Typed<WendlandC2<3>, 3>>;
TYPED_TEST_SUITE(KernelTest, Kernels);

// Midpoint quadrature of W over [-2h, 2h]^D. Both kernels are C2 with breaks only in the
// second derivative, so the midpoint rule error is O(spacing^2 / h^2) ~ 1e-4 at 60 cells per h;
// 1e-3 leaves margin and still catches a wrong normalisation constant (errors of >= 1%).
TYPED_TEST(KernelTest, IntegratesToOne) {
  using K = typename TypeParam::Kernel;
  constexpr int D = TypeParam::kDim;
  const double h = 0.7;
  const K kernel(h);
  const int cellsPerH = D == 2 ? 60 : 20;
  const double step = h / cellsPerH;
  const int n = 4 * cellsPerH;
  double sum = 0.0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < (D == 3 ? n : 1); ++c) {
        const double x = -2 * h + (a + 0.5) * step, y = -2 * h + (b + 0.5) * step;
        const double z = D == 3 ? -2 * h + (c + 0.5) * step : 0.0;
        sum += kernel.W(std::sqrt(x * x + y * y + z * z));
      }
  sum *= std::pow(step, D);
  EXPECT_NEAR(sum, 1.0, 1e-3);
}

// dW/dr against a central difference of W (step 1e-6 h: truncation ~1e-12, round-off ~1e-10
// relative), away from the break points q = 1 and q = 2 where W'' jumps.
TYPED_TEST(KernelTest, GradientMatchesFiniteDifference) {
  using K = typename TypeParam::Kernel;
  const double h = 1.3e-3;
  const K kernel(h);
  double scale = 0.0;
  for (double q = 0.0; q < 2.0; q += 0.01) scale = std::max(scale, std::abs(kernel.dWdr(q * h)));
  for (double q = 0.05; q < 1.98; q += 0.0731) {
    if (std::abs(q - 1.0) < 1e-3) continue;
    const double r = q * h, eps = 1e-6 * h;
    const double fd = (kernel.W(r + eps) - kernel.W(r - eps)) / (2 * eps);
    EXPECT_NEAR(kernel.dWdr(r), fd, 1e-6 * scale) << "q = " << q;
    EXPECT_NEAR(kernel.gradFactor(r) * r, kernel.dWdr(r), 1e-12 * scale) << "q = " << q;
  }
}

TYPED_TEST(KernelTest, CompactSupportAndPositive) {
  using K = typename TypeParam::Kernel;
  const double h = 0.01;
  const K kernel(h);
  EXPECT_DOUBLE_EQ(kernel.support(), 2 * h);
  EXPECT_EQ(kernel.W(2 * h), 0.0);
  EXPECT_EQ(kernel.W(2.5 * h), 0.0);
  EXPECT_EQ(kernel.dWdr(2.0001 * h), 0.0);
  EXPECT_EQ(kernel.gradFactor(3 * h), 0.0);
  for (double q = 0.0; q < 2.0; q += 0.01) {
    EXPECT_GT(kernel.W(q * h), 0.0);
    EXPECT_LE(kernel.dWdr(q * h), 0.0);  // monotonically decreasing
  }
  EXPECT_TRUE(std::isfinite(kernel.gradFactor(0.0)));
}

TEST(Tait, RoundTripAndReference) {
  const Tait eos(1000.0, 20.0, 7.0);
  EXPECT_DOUBLE_EQ(eos.B, 1000.0 * 400.0 / 7.0);
  EXPECT_EQ(eos.pressure(1000.0), 0.0);
  for (double rho = 950.0; rho <= 1050.0; rho += 3.7) {
    EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-11 * rho);
    EXPECT_NEAR(eos.pressure(rho), eos.B * (std::pow(rho / 1000.0, 7.0) - 1.0), 1e-9 * eos.B);
  }
  // gamma != 7 goes through pow.
  const Tait eos5(1000.0, 20.0, 5.0);
  EXPECT_NEAR(eos5.density(eos5.pressure(1010.0)), 1010.0, 1e-9);
  // Deep tension has no density; the inverse stays finite and positive.
  EXPECT_GT(eos.density(-2.0 * eos.B), 0.0);
}
