#pragma once
/// @file momentum.hpp
/// @brief momentumPass: dv_i/dt = sum_j F_ij + g (seed eq. 5; pair term in pair_force.hpp).
/// kGravity is compile-time like the pair terms: a scene without gravity does not add zeros.
/// Reads x, vPred, rhoPred, p, m, tau; writes dvdt (fluid range).
#include "engine/cell_list.hpp"
#include "engine/passes/pair_force.hpp"
#include "engine/settings.hpp"

namespace sph {

template <int D, bool kStress, bool kGravity, class Kernel, class Viscosity, class Laplacian>
void momentumPass(ParticleStore<D>& s, const CellList<D>& cells, const Kernel& kernel,
                  const Viscosity& visc, const Laplacian& laplacian, const Vec3& gravity_ms2) {
  const Eigen::Index n = s.nFluid;
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < n; ++i) {
    const PairSide<D> si = loadSide(s, i);
    std::array<double, D> acc{};
    cells.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
      std::array<double, D> v_ij;
      const auto F = pairForce<D, kStress>(s, si, i, j, x_ij, kernel.gradFactor(r), visc, v_ij, laplacian);
      for (int d = 0; d < D; ++d) acc[d] += F[d];
    });
    for (int d = 0; d < D; ++d) {
      if constexpr (kGravity) acc[d] += gravity_ms2[d];
      s.dvdt[d][i] = acc[d];
    }
  }
}

}  // namespace sph
