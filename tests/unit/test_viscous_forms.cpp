// Both viscous forms must give eta * Laplacian(v) / rho in the interior of the fluid: on the
// profile u = A y^2 the exact viscous acceleration is a_x = 2 eta A / rho, uniform.
#include <gtest/gtest.h>

#include "engine/cell_list.hpp"
#include "engine/passes/hydro.hpp"
#include "engine/passes/velocity_gradient.hpp"
#include "engine/passes/wall_velocity.hpp"
#include "engine/scene_builder.hpp"
#include "kernels/artificial_viscosity.hpp"
#include "kernels/cubic_spline.hpp"
#include "kernels/wendland_c2.hpp"

using namespace sph;

namespace {

template <class Kernel, bool kStress, class Laplacian>
double interiorAcceleration(double smoothingRatio, const Laplacian& laplacian) {
  const double dx = 1e-3, eta = 1.0, A = 100.0;
  Settings st;
  st.numerics.spacing_m = dx;
  FluidBlock b;
  b.min = {0.0, 0.0, 0.0};
  b.max = {40 * dx, 40 * dx, 0.0};
  st.fluids.push_back(b);
  ParticleStore<2> s = buildScene<2>(st);
  s.activate(Field::Stress);
  for (Eigen::Index i = 0; i < s.nFluid; ++i) s.v()[0][i] = s.vPred()[0][i] = A * s.x()[1][i] * s.x()[1][i];
  const Kernel kernel(smoothingRatio * dx);
  CellList<2> cells({-0.01, -0.01}, {0.05, 0.05}, kernel.support());
  cells.build(s);
  if constexpr (kStress) velocityGradientPass(s, cells, kernel, NewtonianLaw{eta});
  if constexpr (Laplacian::enabled) {
    s.activate(Field::NoSlipVelocity);
    WallVelocity<2>{}.apply(s, cells, WallActivity<2>{}, kernel);  // no walls here: copies vPred
  }
  hydroPass<2, HydroTerms<kStress, false, false>>(s, cells, kernel, kernels::NoArtificialViscosity{}, laplacian,
                                                 Vec3{0, 0, 0});
  // Mean over the particles at least 3 h from every edge of the block (full kernel support
  // for the gradient and again for the divergence).
  double sum = 0;
  int n = 0;
  for (Eigen::Index i = 0; i < s.nFluid; ++i) {
    const double x = s.x()[0][i], y = s.x()[1][i], edge = 3 * kernel.support();
    if (x > edge && x < 40 * dx - edge && y > edge && y < 40 * dx - edge) {
      sum += s.dvdt()[0][i];
      ++n;
    }
  }
  return (sum / n) / (2 * eta * A / 1000.0);
}

}  // namespace

// On a regular lattice the SPH second derivative is off by the lattice's discrete kernel
// moments: measured 1-3% at these h/dx; 4% is the tolerance (a missing factor 2 would be 50%).
TEST(ViscousForms, StressTensorGivesTheLaplacian) {
  EXPECT_NEAR((interiorAcceleration<kernels::CubicSpline<2>, true>(1.3, kernels::NoLaplacianViscosity{})), 1.0, 0.04);
  EXPECT_NEAR((interiorAcceleration<kernels::WendlandC2<2>, true>(2.0, kernels::NoLaplacianViscosity{})), 1.0, 0.04);
}

TEST(ViscousForms, MorrisLaplacianGivesTheLaplacian) {
  const double dx = 1e-3;
  EXPECT_NEAR((interiorAcceleration<kernels::CubicSpline<2>, false>(1.3, kernels::LaplacianViscosity{1.0, 1.3 * dx})), 1.0, 0.04);
  EXPECT_NEAR((interiorAcceleration<kernels::WendlandC2<2>, false>(2.0, kernels::LaplacianViscosity{1.0, 2.0 * dx})), 1.0, 0.04);
}
