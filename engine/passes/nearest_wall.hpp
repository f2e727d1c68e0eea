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
  const Eigen::Index wallBegin = s.wallBegin(), dummyBegin = s.dummyBegin(), nDummy = s.nDummy;
#pragma omp parallel for schedule(static) if (nDummy >= kMinParallelStreaming)
  for (Eigen::Index k = 0; k < nDummy; ++k)
    copy(dummyBegin + k, wallBegin + s.nearestWall[static_cast<std::size_t>(k)]);
}

}  // namespace sph
