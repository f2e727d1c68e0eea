// The depth below a plane free surface from a particle's Shepard sum (engine/passes/surface_depth.hpp),
// against the half-space integral of the cubic spline at h = 1.6 (dx = 1) evaluated independently
// (scipy's adaptive quadrature, split at q = 1: c(0.5) = 0.704003, c(1.5) = 0.951632 in 2D and
// 0.708978, 0.956275 in 3D); the table's linear interpolation is good to 1e-4 of h there.
#include <gtest/gtest.h>

#include "engine/passes/surface_depth.hpp"
#include "kernels/cubic_spline.hpp"

using namespace sph;

namespace {

constexpr double kH = 1.6;

TEST(SurfaceDepth, InvertsTheHalfSpaceColourOfTheCubicSpline2D) {
  const auto depth = SurfaceDepth::forKernel<2>(kernels::CubicSpline<2>(kH));
  EXPECT_NEAR(depth.depth_m(0.704003), 0.5, 1e-4 * kH);
  EXPECT_NEAR(depth.depth_m(0.951632), 1.5, 1e-4 * kH);
}

TEST(SurfaceDepth, InvertsTheHalfSpaceColourOfTheCubicSpline3D) {
  const auto depth = SurfaceDepth::forKernel<3>(kernels::CubicSpline<3>(kH));
  EXPECT_NEAR(depth.depth_m(0.708978), 0.5, 1e-4 * kH);
  EXPECT_NEAR(depth.depth_m(0.956275), 1.5, 1e-4 * kH);
}

TEST(SurfaceDepth, ClampsToTheSurfaceAndToTheSupport) {
  const auto depth = SurfaceDepth::forKernel<2>(kernels::CubicSpline<2>(kH));
  EXPECT_EQ(depth.depth_m(0.5), 0.0);
  EXPECT_EQ(depth.depth_m(0.3), 0.0);  // a corner particle: never beyond its own surface
  EXPECT_DOUBLE_EQ(depth.depth_m(1.02), 2.0 * kH);  // the bulk of a discrete sum can exceed 1
}

}  // namespace
