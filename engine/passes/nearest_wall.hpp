#pragma once
/// @file nearest_wall.hpp
/// @brief Dummy particles take their boundary values (pressure, density, stress) from their
/// nearest wall particle; the map is built once by the scene builder (walls never move).
#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"
#include "engine/passes/wall_activity.hpp"

namespace sph {

/// Call copy(dummy, wall) for every dummy particle whose nearest wall particle this step's wall
/// passes visit (the others hold a copy of their wall's unchanged value already).
template <int D, class Copy>
void copyFromNearestWall(ParticleStore<D>& s, const WallActivity<D>& visits, Copy&& copy) {
  const auto walls = visits.walls();
  const auto nVisits = static_cast<Eigen::Index>(walls.size());
#pragma omp parallel for schedule(static) if (nVisits >= kMinParallelStreaming)
  for (Eigen::Index k = 0; k < nVisits; ++k) {
    const auto w = walls[static_cast<std::size_t>(k)];
    for (const auto d : visits.dummiesOf(w)) copy(s.wallBegin() + d, s.wallBegin() + w);
  }
}

}  // namespace sph
