// The no-slip wall must transmit the full viscous shear. On a linear shear profile u = A y above
// a wall at y = 0, the force that wall and dummy particles exert on the fluid, per unit length of
// wall, must be -eta A (the wall shear stress). With tau = 0 on wall particles it is about half.
#include <gtest/gtest.h>

#include "engine/cell_list.hpp"
#include "engine/passes/pair_force.hpp"
#include "engine/passes/velocity_gradient.hpp"
#include "engine/passes/wall_stress.hpp"
#include "engine/scene_builder.hpp"
#include "kernels/artificial_viscosity.hpp"
#include "kernels/cubic_spline.hpp"
#include "kernels/wendland_c2.hpp"
#include "tests/support/scenes.hpp"

using namespace sph;

namespace {

struct Traction {
  double withWallStress, withoutWallStress;
};

template <class Kernel>
Traction wallTraction(double smoothingRatio) {
  const double dx = 1e-3, eta = 1.0, A = 100.0;
  Settings st;
  st.physics.viscosity_Pas = eta;
  st.numerics.spacing_m = dx;
  st.numerics.smoothingRatio = smoothingRatio;
  scenes::addBlockOnFloor(st, 0.0, 0.06, 20.5 * dx, -0.01, 0.07);  // rows at y = dx, 2 dx, ..., as at rest
  ParticleStore<2> s = buildScene<2>(st);
  s.activate(Field::Stress);
  s.rhoPred().setConstant(1000.0);
  for (Eigen::Index i = 0; i < s.nFluid; ++i) s.v()[0][i] = s.vPred()[0][i] = A * s.x()[1][i];
  const Kernel kernel(smoothingRatio * dx);
  CellList<2> cells({-0.02, -0.02}, {0.08, 0.05}, kernel.support());
  cells.build(s);
  velocityGradientPass(s, cells, kernel, NewtonianLaw{eta});

  auto traction = [&]() {
    // Force on the fluid of a band 0.02 m long, far from the block's ends, from wall/dummy pairs.
    double fx = 0.0;
    for (Eigen::Index i = 0; i < s.nFluid; ++i) {
      if (s.x()[0][i] < 0.02 || s.x()[0][i] >= 0.04) continue;
      const PairSide<2> si = loadSide(s, i);
      cells.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, 2>& x_ij, double r) {
        if (j < s.nFluid) return;
        std::array<double, 2> v_ij;
        fx += s.m()[i] * pairForce<2, true>(s, si, i, j, x_ij, kernel.gradFactor(r),
                                          kernels::NoArtificialViscosity{}, v_ij)[0];
      });
    }
    return fx / 0.02 / (-eta * A);  // in units of the exact wall shear
  };
  Traction t;
  t.withoutWallStress = traction();
  WallActivity<2> visits;
  visits.update(s, cells);
  wallStressPass(s, cells, visits, kernel, NewtonianLaw{eta});
  t.withWallStress = traction();
  return t;
}

}  // namespace

// Measured: 1.003 (cubic, h = 1.3 dx) and 0.942 (Wendland, h = 2 dx). The fluid's own gradient
// next to the wall is a few per cent low (the dummies carry v = 0, not the profile's extension),
// more so for the wider kernel; 8% is the tolerance. The failure it guards against
// (tau_wall = 0) gives 0.44-0.49.
TEST(WallShear, CubicSplineTransmitsTheFullShear) {
  const Traction t = wallTraction<kernels::CubicSpline<2>>(1.3);
  std::printf("cubic h/dx=1.3: traction/(eta A) = %.4f (without wall stress %.4f)\n", t.withWallStress,
              t.withoutWallStress);
  EXPECT_NEAR(t.withWallStress, 1.0, 0.08);
  EXPECT_LT(t.withoutWallStress, 0.6);  // the half-drag of tau_wall = 0, shown for contrast
}

TEST(WallShear, WendlandTransmitsTheFullShear) {
  const Traction t = wallTraction<kernels::WendlandC2<2>>(2.0);
  std::printf("wendland h/dx=2.0: traction/(eta A) = %.4f (without wall stress %.4f)\n", t.withWallStress,
              t.withoutWallStress);
  EXPECT_NEAR(t.withWallStress, 1.0, 0.08);
}
