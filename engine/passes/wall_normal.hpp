#pragma once
/// @file wall_normal.hpp
/// @brief wallNormals: the unit normal into the fluid of each wall particle, the mean direction
/// from its dummies to it (walls never move: the passes that need it compute it once).
#include <Eigen/Core>

#include <vector>

#include "engine/particle_store.hpp"

namespace sph {

/// One normal per wall particle, in wall order (offsets from wallBegin()); zero for a wall particle
/// with no dummy.
template <int D>
std::vector<Eigen::Matrix<double, D, 1>> wallNormals(const ParticleStore<D>& s) {
  using Vec = Eigen::Matrix<double, D, 1>;
  std::vector<Vec> normals(static_cast<std::size_t>(s.nWall), Vec::Zero());
  for (std::size_t k = 0; k < s.nearestWall.size(); ++k) {
    const Eigen::Index d = s.dummyBegin() + static_cast<Eigen::Index>(k);
    const Eigen::Index w = s.wallBegin() + s.nearestWall[k];
    Vec step;
    for (int a = 0; a < D; ++a) step(a) = s.x()[a][w] - s.x()[a][d];
    const double len = step.norm();
    if (len > 0.0) normals[static_cast<std::size_t>(s.nearestWall[k])] += step / len;
  }
  for (auto& n : normals) {
    const double len = n.norm();
    if (len > 0.0) n /= len;
  }
  return normals;
}

}  // namespace sph
