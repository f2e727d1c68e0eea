#pragma once
/// @file bench_scenes.hpp
/// @brief Scenes of a chosen particle count for the benchmarks (and the baseline tests), and a
/// ready state for timing one pass at a time.
///
/// 2D: a dam break, a water column of width W and height 2W in an open-top tank of width 4W.
/// 3D: a block W x W x 2W standing on a floor (a square plate of 2W; no side walls, because the
/// scene builder maps each dummy to its nearest wall by brute force, O(dummies x walls), which
/// for a closed 3D tank of 1e6 particles takes longer than the benchmarks themselves).
/// Both use the drop case's scheme (cubic spline, h = 1.3 dx, Newtonian stress, Monaghan AV,
/// gravity, energy) so that the cost per particle is the same kind of work at every size.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/passes/equation_of_state.hpp"
#include "engine/passes/velocity_gradient.hpp"
#include "engine/passes/wall_pressure.hpp"
#include "engine/passes/wall_stress.hpp"
#include "engine/scene_builder.hpp"
#include "engine/settings.hpp"
#include "kernels/artificial_viscosity.hpp"
#include "kernels/cubic_spline.hpp"
#include "kernels/tait.hpp"

namespace sph::bench {

inline constexpr double kColumnWidth_m = 0.1;

/// Dam break (2D) or block on a floor (3D) with about `fluidParticles` fluid particles.
inline Settings scalingScene(int dimension, long fluidParticles) {
  const double W = kColumnWidth_m;
  // Column W x 2W (x W in 3D): N = 2 (W/dx)^D.
  const double dx = W / std::round(std::pow(static_cast<double>(fluidParticles) / 2.0, 1.0 / dimension));
  Settings st;
  st.dimension = dimension;
  st.physics.density_kgm3 = 1000.0;
  st.physics.soundSpeed_ms = 20.0;
  st.physics.viscosity_Pas = 1e-3;  // water: any eta > 0 selects the stress scheme
  st.physics.avAlpha = 0.05;
  st.physics.gravity_ms2 = {0.0, -9.81, 0.0};
  if (dimension == 3) st.physics.gravity_ms2 = {0.0, 0.0, -9.81};
  st.numerics.spacing_m = dx;
  st.numerics.smoothingRatio = 1.3;
  st.time.end_s = 1.0;
  st.domain.onExit = ExitPolicy::Drop;
  FluidBlock column;
  WallSpec wall;
  if (dimension == 2) {
    column.min = {0.0, 0.0, 0.0};
    column.max = {W, 2 * W, 0.0};
    wall.shape = WallSpec::Shape::Box;
    wall.min = {0.0, 0.0, 0.0};
    wall.max = {4 * W, 2.5 * W, 0.0};
    wall.openFaces = 1u << 3;  // ymax: open top
    st.domain.min = {-0.1 * W, -0.1 * W, 0.0};
    st.domain.max = {4.1 * W, 3 * W, 0.0};
  } else {
    column.min = {0.0, 0.0, 0.0};
    column.max = {W, W, 2 * W};
    wall.shape = WallSpec::Shape::Rectangle;
    wall.origin = {-0.5 * W, -0.5 * W, 0.0};
    wall.edgeU = {2 * W, 0.0, 0.0};
    wall.edgeV = {0.0, 2 * W, 0.0};
    wall.normal = {0.0, 0.0, 1.0};
    st.domain.min = {-W, -W, -0.1 * W};
    st.domain.max = {2 * W, 2 * W, 2.5 * W};
  }
  // A shear v_x = G (y - y_c): half the pairs approach, so the AV branch goes both ways, and the
  // velocity gradient and stress are not zero.
  column.velocityGradient_1s[0] = {0.0, 1.0, 0.0};
  st.fluids.push_back(column);
  st.walls.push_back(wall);
  return st;
}

/// A scene with every field a force pass reads already computed (EOS, wall pressure, stress),
/// its fluid in cell order (as the engine keeps it), the cell list and neighbour list built.
template <int D>
struct PassScene {
  Settings settings;
  ParticleStore<D> store;
  std::unique_ptr<CellList<D>> cells;
  NeighbourList<D> neighbours;
  WallActivity<D> wallActivity;  ///< the walls a step visits (after refresh())
  kernels::CubicSpline<D> kernel;
  kernels::Tait eos;
  kernels::MonaghanViscosity av;
  long fluidPairs = 0;       ///< (i, j) with i fluid, j any, r_ij < 2h
  long fluidCandidates = 0;  ///< j the cell scan looks at for fluid i (3^D cells)
  long wallPairs = 0;        ///< (w, j) with w a wall particle

  PassScene(const Settings& st, ParticleStore<D> s)
      : settings(st), store(std::move(s)),
        kernel(st.numerics.smoothingRatio * st.numerics.spacing_m),
        eos(st.physics.density_kgm3, st.physics.soundSpeed_ms, st.physics.gamma),
        av{st.physics.avAlpha, st.physics.avBeta, st.physics.soundSpeed_ms, kernel.h} {
    store.activate(Field::Stress);
    store.activate(Field::Energy);
    store.activate(Field::EnergyRate);
    // A small density wave, so that pressures differ from pair to pair.
    for (Eigen::Index i = 0; i < store.nFluid; ++i)
      store.rhoPred()[i] = st.physics.density_kgm3 * (1.0 + 1e-3 * std::sin(97.0 * store.x()[0][i] + 61.0 * store.x()[1][i]));
    std::array<double, D> lo, hi;
    for (int d = 0; d < D; ++d) {
      lo[d] = std::min(st.domain.min[d], store.x()[d].minCoeff());
      hi[d] = std::max(st.domain.max[d], store.x()[d].maxCoeff());
    }
    cells = std::make_unique<CellList<D>>(lo, hi, kernel.support());
    cells->build(store);
    sortByCell();
    refresh();
    count();
  }

  /// Fluid particles in the order of the cell list (what Simulation does every 50 steps).
  void sortByCell() {
    std::vector<Eigen::Index> order;
    for (std::int32_t j : cells->sorted())
      if (j < store.nFluid) order.push_back(j);
    store.permuteFluid(order);
    cells->build(store);
    neighbours.build(store, *cells);
  }
  /// Fluid particles in a random order: neighbours far apart in memory.
  void shuffle(unsigned seed) {
    std::vector<Eigen::Index> order(static_cast<std::size_t>(store.nFluid));
    std::iota(order.begin(), order.end(), Eigen::Index{0});
    std::shuffle(order.begin(), order.end(), std::mt19937(seed));
    store.permuteFluid(order);
    cells->build(store);
    neighbours.build(store, *cells);
  }
  /// The fields the hydro sweep reads: p (fluid and walls), wall density, tau.
  void refresh() {
    const Vec3& g = settings.physics.gravity_ms2;
    equationOfStatePass(store, eos);
    wallActivity.reset();
    wallActivity.update(store, *cells);
    wallPressurePass(store, *cells, wallActivity, kernel, eos, g, false);
    velocityGradientPass(store, *cells, kernel, NewtonianLaw{settings.physics.viscosity_Pas});
    wallStressPass(store, *cells, wallActivity, kernel, NewtonianLaw{settings.physics.viscosity_Pas});
    wallActivity.update(store, *cells);  // a step's visits: the active walls only
  }

 private:
  void count() {
    fluidPairs = fluidCandidates = wallPairs = 0;
    const auto& n = cells->gridSize();
    for (Eigen::Index i = 0; i < store.size(); ++i) {
      long k = 0;
      cells->forEachNeighbor(store, i, [&](Eigen::Index, const std::array<double, D>&, double) { ++k; });
      if (i < store.nFluid) fluidPairs += k;
      else if (i < store.wallEnd()) wallPairs += k;
      if (i >= store.nFluid) continue;
      const Eigen::Index c = cells->cellOf(store, i);
      auto row = [&](Eigen::Index centre) { fluidCandidates += cells->cellStart(centre + 2) - cells->cellStart(centre - 1); };
      if constexpr (D == 2) {
        for (Eigen::Index dy = -1; dy <= 1; ++dy) row(c + dy * n[0]);
      } else {
        for (Eigen::Index dz = -1; dz <= 1; ++dz)
          for (Eigen::Index dy = -1; dy <= 1; ++dy) row(c + dy * n[0] + dz * n[0] * n[1]);
      }
    }
  }
};

/// The scene for (D, fluid particles, shuffled?), built once per process: a 3D scene of 1e6
/// particles takes seconds to build, and every benchmark of that size uses the same one.
template <int D>
PassScene<D>& passScene(long fluidParticles, bool shuffled = false) {
  static std::map<std::pair<long, bool>, std::unique_ptr<PassScene<D>>> cache;
  auto& slot = cache[{fluidParticles, shuffled}];
  if (!slot) {
    const Settings st = scalingScene(D, fluidParticles);
    slot = std::make_unique<PassScene<D>>(st, buildScene<D>(st));
    if (shuffled) {
      slot->shuffle(12345);
      slot->refresh();
    }
  }
  return *slot;
}

}  // namespace sph::bench
