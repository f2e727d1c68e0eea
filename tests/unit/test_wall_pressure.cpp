// The wall-pressure pass (physics notes section 3) on hand-set fluid pressures.
#include <gtest/gtest.h>

#include "engine/cell_list.hpp"
#include "engine/passes/wall_pressure.hpp"
#include "engine/scene_builder.hpp"
#include "kernels/cubic_spline.hpp"
#include "tests/support/scenes.hpp"

using namespace sph;

namespace {

struct Tank {
  Settings st;
  ParticleStore<2> s;
  double H;
};

// Fluid rows at y = dx .. 10 dx above a wall segment at y = 0, with 3 dummy layers.
Tank tank() {
  Tank t;
  const double dx = 1e-3;
  t.H = 10.5 * dx;
  t.st.numerics.spacing_m = dx;
  scenes::addBlockOnFloor(t.st, 0.0, 0.03, t.H, -0.005, 0.035);
  t.s = buildScene<2>(t.st);
  return t;
}

}  // namespace

// With p_f = rho g (H - y_f) every fluid neighbour extrapolates to p_f + rho g y_f = rho g H at
// the wall, so the weighted mean is rho g H to round-off; without the gravity term it would be
// the fluid's mean pressure 1-2 dx above the wall (10-20% low here).
TEST(WallPressure, HydrostaticExtrapolationIsExact) {
  Tank t = tank();
  const double rho = 1000.0, g = 9.81;
  const kernels::Tait eos(rho, 20.0, 7.0);
  for (Eigen::Index i = 0; i < t.s.nFluid; ++i) t.s.p()[i] = rho * g * (t.H - t.s.x()[1][i]);
  const kernels::CubicSpline<2> kernel(1.3e-3);
  CellList<2> cells({-0.01, -0.01}, {0.04, 0.02}, kernel.support());
  cells.build(t.s);
  WallActivity<2> visits;
  visits.update(t.s, cells);
  wallPressurePass(t.s, cells, visits, kernel, eos, Vec3{0.0, -g, 0.0}, false);
  int checked = 0;
  for (Eigen::Index w = t.s.wallBegin(); w < t.s.wallEnd(); ++w) {
    if (t.s.x()[0][w] < 0.0 || t.s.x()[0][w] > 0.03) continue;  // beyond the fluid's ends
    EXPECT_NEAR(t.s.p()[w], rho * g * t.H, 1e-9 * rho * g * t.H) << "x = " << t.s.x()[0][w];
    EXPECT_NEAR(t.s.rhoPred()[w], eos.density(t.s.p()[w]), 1e-12 * rho);
    ++checked;
  }
  EXPECT_GT(checked, 25);
  // Dummies copy their nearest wall particle, pressure and density.
  for (std::size_t k = 0; k < t.s.nearestWall.size(); ++k) {
    const Eigen::Index d = t.s.dummyBegin() + static_cast<Eigen::Index>(k);
    const Eigen::Index w = t.s.wallBegin() + t.s.nearestWall[k];
    EXPECT_EQ(t.s.p()[d], t.s.p()[w]);
    EXPECT_EQ(t.s.rhoPred()[d], t.s.rhoPred()[w]);
  }
}

TEST(WallPressure, NoFluidNearGivesZeroAndClampStopsSuction) {
  Tank t = tank();
  const kernels::Tait eos(1000.0, 20.0, 7.0);
  t.s.p().head(t.s.nFluid).setConstant(-500.0);  // tension everywhere
  const kernels::CubicSpline<2> kernel(1.3e-3);
  CellList<2> cells({-0.01, -0.01}, {0.04, 0.02}, kernel.support());
  cells.build(t.s);
  WallActivity<2> visits;
  visits.update(t.s, cells);  // the first update visits every wall particle
  wallPressurePass(t.s, cells, visits, kernel, eos, Vec3{0.0, 0.0, 0.0}, false);
  bool sawSuction = false, sawEmpty = false;
  for (Eigen::Index w = t.s.wallBegin(); w < t.s.wallEnd(); ++w) {
    if (t.s.x()[0][w] < -0.003) {  // more than 2h from every fluid particle
      EXPECT_EQ(t.s.p()[w], 0.0);
      sawEmpty = true;
    } else if (t.s.x()[0][w] > 0.005 && t.s.x()[0][w] < 0.025) {
      EXPECT_NEAR(t.s.p()[w], -500.0, 1e-9);
      sawSuction = true;
    }
  }
  EXPECT_TRUE(sawSuction && sawEmpty);
  visits.reset();
  visits.update(t.s, cells);
  wallPressurePass(t.s, cells, visits, kernel, eos, Vec3{0.0, 0.0, 0.0}, true);
  for (Eigen::Index w = t.s.wallBegin(); w < t.s.wallEnd(); ++w) EXPECT_GE(t.s.p()[w], 0.0);
}
