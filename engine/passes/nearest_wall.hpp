#pragma once
/// @file nearest_wall.hpp
/// @brief Dummy particles take their boundary values (pressure, density, stress) from their
/// nearest wall particle; the map is built once by the scene builder (walls never move).
#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"

namespace sph {

/// Call copy(dummy, wall) for every dummy particle and its nearest wall particle.
template <int D, class Copy>
void copyFromNearestWall(ParticleStore<D>& s, Copy&& copy) {
  const ParticleRange walls = s.walls(), dummies = s.dummies();
#pragma omp parallel for schedule(static) if (dummies.size() >= kMinParallelStreaming)
  for (Eigen::Index k = 0; k < dummies.size(); ++k)
    copy(dummies.begin + k, walls.begin + s.nearestWall[static_cast<std::size_t>(k)]);
}

}  // namespace sph
