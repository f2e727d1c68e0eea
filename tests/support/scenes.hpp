#pragma once
// Small scenes shared by the tests, built in code so a test states its own set-up.
#include <cmath>

#include "engine/settings.hpp"

namespace sph::scenes {

/// The drop-impact case (physics notes section 1) at spacing dx.
inline Settings dropImpact(double dx_m) {
  Settings st;
  st.dimension = 2;
  st.physics.density_kgm3 = 1000.0;
  st.physics.soundSpeed_ms = 20.0;
  st.physics.viscosity_Pas = 4.0;
  st.physics.avAlpha = 0.05;
  st.physics.gravity_ms2 = {0.0, -9.81, 0.0};
  st.numerics.spacing_m = dx_m;
  st.numerics.smoothingRatio = 1.3;
  st.time.end_s = 0.12;
  st.domain.min = {-0.05, -0.002, 0.0};
  st.domain.max = {0.05, 0.06, 0.0};
  FluidBlock disc;
  disc.shape = FluidBlock::Shape::Ball;
  disc.centre = {0.0, 0.04, 0.0};
  disc.radius_m = 0.01;
  disc.velocity_ms = {0.0, -1.0, 0.0};
  st.fluids.push_back(disc);
  WallSpec wall;
  wall.shape = WallSpec::Shape::Segment;
  wall.from = {-0.04, 0.0, 0.0};
  wall.to = {0.04, 0.0, 0.0};
  wall.normal = {0.0, 1.0, 0.0};
  st.walls.push_back(wall);
  return st;
}

/// A 2D fluid block on a floor: its box from (x0, dx/2) to (x1, yTop), so its rows continue the
/// wall's lattice one spacing above it, over the wall segment y = 0 from wallFrom to wallTo (normal
/// +y, dummies below). dx is st.numerics.spacing_m.
inline void addBlockOnFloor(Settings& st, double x0_m, double x1_m, double yTop_m, double wallFrom_m,
                            double wallTo_m) {
  FluidBlock b;
  b.min = {x0_m, 0.5 * st.numerics.spacing_m, 0.0};
  b.max = {x1_m, yTop_m, 0.0};
  st.fluids.push_back(b);
  WallSpec w;
  w.from = {wallFrom_m, 0.0, 0.0};
  w.to = {wallTo_m, 0.0, 0.0};
  w.normal = {0.0, 1.0, 0.0};
  st.walls.push_back(w);
}

/// A free square block of fluid, no walls, no gravity.
inline Settings freeBlock2d(double dx_m, double viscosity_Pas, double alpha) {
  Settings st;
  st.dimension = 2;
  st.physics.density_kgm3 = 1000.0;
  st.physics.soundSpeed_ms = 10.0;
  st.physics.viscosity_Pas = viscosity_Pas;
  st.physics.avAlpha = alpha;
  st.numerics.spacing_m = dx_m;
  st.domain.min = {-1.0, -1.0, 0.0};
  st.domain.max = {1.0, 1.0, 0.0};
  FluidBlock b;
  b.min = {0.0, 0.0, 0.0};
  b.max = {20 * dx_m, 20 * dx_m, 0.0};
  st.fluids.push_back(b);
  return st;
}

}  // namespace sph::scenes
