// The velocity-gradient pass on a linear field v = G x over a lattice block. Interior particles:
// the plain SPH gradient is G times the lattice sum L (1.0105 I for the cubic spline at
// h = 1.3 dx), so tau is 1% off; the renormalised gradient (numerics.gradient_correction) is
// exact to round-off there and at the block's free edges and corners, where the plain one
// loses up to half of the gradient.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/cell_list.hpp"
#include "engine/passes/velocity_gradient.hpp"
#include "engine/scene_builder.hpp"
#include "kernels/cubic_spline.hpp"

using namespace sph;

namespace {

struct GradientErrors {
  double interior, edge;  // largest |tau - tau_exact| / |tau_exact| over each set
};

template <class Correct>
GradientErrors linearFieldErrors(Correct correct) {
  const double dx = 0.01, eta = 2.0;
  Settings st;
  st.physics.viscosity_Pas = eta;
  st.numerics.spacing_m = dx;
  st.numerics.smoothingRatio = 1.3;
  FluidBlock b;
  b.min = {0.0, 0.0, 0.0};
  b.max = {0.2, 0.2, 0.0};
  st.fluids.push_back(b);
  ParticleStore<2> s = buildScene<2>(st);
  s.activate(Field::Stress);
  const double G[2][2] = {{0.3, 1.7}, {-0.9, -0.3}};  // v = G x, shear + strain, traceless
  for (Eigen::Index i = 0; i < s.nFluid; ++i)
    for (int a = 0; a < 2; ++a) s.vPred()[a][i] = G[a][0] * s.x()[0][i] + G[a][1] * s.x()[1][i];
  const double h = 1.3 * dx;
  const kernels::CubicSpline<2> kernel(h);
  CellList<2> cells({-0.05, -0.05}, {0.25, 0.25}, 2 * h);
  cells.build(s);
  velocityGradientPass(s, cells, kernel, NewtonianLaw{eta}, correct);
  const double exact[3] = {2 * eta * G[0][0], 2 * eta * G[1][1], eta * (G[0][1] + G[1][0])};
  const double scale = std::sqrt(exact[0] * exact[0] + exact[1] * exact[1] + exact[2] * exact[2]);
  GradientErrors e{0, 0};
  for (Eigen::Index i = 0; i < s.nFluid; ++i) {
    double err2 = 0;
    for (int c = 0; c < 3; ++c) err2 += std::pow(s.tau()[c][i] - exact[c], 2);
    const double err = std::sqrt(err2) / scale;
    const double margin = std::min({s.x()[0][i], s.x()[1][i], 0.2 - s.x()[0][i], 0.2 - s.x()[1][i]});
    (margin > 2 * h ? e.interior : e.edge) = std::max(margin > 2 * h ? e.interior : e.edge, err);
  }
  return e;
}

}  // namespace

TEST(VelocityGradient, PlainGradientCarriesTheLatticeSum) {
  const GradientErrors plain = linearFieldErrors(std::false_type{});
  // L = 1.0105 I: 1.05% off in the interior; at the free edges much more.
  EXPECT_NEAR(plain.interior, 0.0105, 0.001);
  EXPECT_GT(plain.edge, 0.2);
}

TEST(VelocityGradient, CorrectedGradientIsExactForALinearField) {
  const GradientErrors corrected = linearFieldErrors(std::true_type{});
  EXPECT_LT(corrected.interior, 1e-10);
  EXPECT_LT(corrected.edge, 1e-10);  // corners too: L stays invertible with a quarter of a support
}
