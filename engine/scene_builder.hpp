#pragma once
/// @file scene_builder.hpp
/// @brief Turns a scene description (fluid blocks, walls) into particles: fluid on a lattice of
/// spacing dx, one row of wall particles on each wall surface, dummy layers behind it, and the
/// dummy-to-nearest-wall map (computed once: walls never move).
#include <stdexcept>

#include "engine/particle_store.hpp"
#include "engine/settings.hpp"

namespace sph {

/// A scene that cannot be built (e.g. no fluid particle at this spacing).
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Dummy layers used for a wall: its own `layers`, or enough to cover the kernel support.
int dummyLayers(const WallSpec& wall, const Settings& settings);

template <int D>
ParticleStore<D> buildScene(const Settings& settings);

}  // namespace sph
