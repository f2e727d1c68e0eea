// The wall passes visit only the boundary particles near fluid (wall_activity.hpp), and must leave
// every wall and dummy particle exactly as the full passes do: also one that was near the fluid at
// the last visit and is not now, and one that never was.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "engine/cell_list.hpp"
#include "engine/laws/newtonian.hpp"
#include "engine/passes/wall_activity.hpp"
#include "engine/passes/wall_pressure.hpp"
#include "engine/passes/wall_slip.hpp"
#include "engine/passes/wall_stress.hpp"
#include "engine/passes/wall_velocity.hpp"
#include "engine/scene_builder.hpp"
#include "kernels/cubic_spline.hpp"
#include "kernels/tait.hpp"
#include "tests/support/scenes.hpp"

using namespace sph;

namespace {

constexpr double kDx = 1e-3;

// A fluid block 10 dx wide over the left end of a wall segment 80 dx long, with dummies; the
// fluid has a shear flow and a pressure that varies, so every pass writes something non-trivial.
ParticleStore<2> scene() {
  Settings st;
  st.numerics.spacing_m = kDx;
  scenes::addBlockOnFloor(st, 0.0, 10 * kDx, 8 * kDx, -0.005, 0.075);
  ParticleStore<2> s = buildScene<2>(st);
  s.activate(Field::Stress);
  s.activate(Field::NoSlipVelocity);
  for (Eigen::Index i = 0; i < s.nFluid; ++i) {
    s.p()[i] = 100.0 + 3e4 * s.x()[0][i] - 2e4 * s.x()[1][i];
    s.vPred()[0][i] = 50.0 * s.x()[1][i] + 0.01;
    s.vPred()[1][i] = -20.0 * s.x()[0][i];
  }
  return s;
}

bool sameBits(const Eigen::ArrayXd& a, const Eigen::ArrayXd& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

struct WallPassRun {
  ParticleStore<2> s = scene();
  CellList<2> cells{{-0.01, -0.01}, {0.08, 0.02}, 2.6e-3};
  WallSlip<2> slip{2e-3};
  WallVelocity<2> wallVelocity{2e-3};  // slipping: its wall particles' u_s carries over between visits
  WallActivity<2> visits;

  /// Move the fluid by dx_m along the wall, then one step's wall passes: those of the stress form
  /// (with slip), or the Laplacian form's wall velocity (the two never run together).
  void step(double dx_m, bool visitAll, bool stressForm) {
    s.x()[0].head(s.nFluid) += dx_m;
    cells.build(s);
    if (visitAll) visits.reset();
    visits.update(s, cells);
    const kernels::CubicSpline<2> kernel(1.3e-3);
    const kernels::Tait eos(1000.0, 20.0, 7.0);
    wallPressurePass(s, cells, visits, kernel, eos, Vec3{0.0, -9.81, 0.0}, false);
    if (stressForm) {
      slip.apply(s, cells, visits, kernel);
      wallStressPass(s, cells, visits, kernel, NewtonianLaw{4.0});
    } else {
      wallVelocity.apply(s, cells, visits, kernel);
    }
  }
};

}  // namespace

TEST(WallActivity, VisitedPassesLeaveWhatFullPassesLeave) {
  for (const bool stressForm : {true, false}) {
    WallPassRun visited, full;
    bool sawLeaving = false;
    // Along the wall and back: walls join the fluid, leave it, and some never see it.
    for (const double shift : {0.0, 0.012, 0.012, -0.024, 0.03}) {
      visited.step(shift, false, stressForm);
      full.step(shift, true, stressForm);
      const ParticleStore<2>& a = visited.s;
      const ParticleStore<2>& b = full.s;
      // The test means something only if most of the plate is skipped (after the first update,
      // which visits all).
      if (shift != 0.0) EXPECT_LT(visited.visits.boundary().size(), static_cast<std::size_t>(a.nWall + a.nDummy) / 2) << shift;
      EXPECT_GT(visited.visits.activeCount(), 0u);
      // Visited without fluid near: they were near it at the last update.
      if (shift != 0.0 && visited.visits.boundary().size() > visited.visits.activeCount()) sawLeaving = true;
      EXPECT_TRUE(sameBits(a.p(), b.p())) << shift;
      EXPECT_TRUE(sameBits(a.rhoPred(), b.rhoPred())) << shift;
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(sameBits(a.tau()[k], b.tau()[k])) << shift;
      for (int d = 0; d < 2; ++d) {
        EXPECT_TRUE(sameBits(a.vPred()[d], b.vPred()[d])) << shift;
        EXPECT_TRUE(sameBits(a.vNoSlip()[d], b.vNoSlip()[d])) << shift;
      }
    }
    EXPECT_TRUE(sawLeaving);
  }
}
