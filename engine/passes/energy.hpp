#pragma once
/// @file energy.hpp
/// @brief energyPass: de_i/dt = -1/2 sum_j v_ij . F_ij (seed eq. 6 with consistent indices;
/// F_ij from pair_force.hpp). Work done on wall particles is not tracked (physics notes 2).
/// Reads x, vPred, rhoPred, p, m, tau; writes dedt (fluid range).
#include "engine/cell_list.hpp"
#include "engine/passes/pair_force.hpp"

namespace sph {

template <int D, bool kStress, class Kernel, class Viscosity, class Laplacian>
void energyPass(ParticleStore<D>& s, const CellList<D>& cells, const Kernel& kernel,
                const Viscosity& visc, const Laplacian& laplacian) {
  const Eigen::Index n = s.nFluid;
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < n; ++i) {
    const PairSide<D> si = loadSide(s, i);
    double sum = 0.0;
    cells.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
      std::array<double, D> v_ij;
      const auto F = pairForce<D, kStress>(s, si, i, j, x_ij, kernel.gradFactor(r), visc, v_ij, laplacian);
      for (int d = 0; d < D; ++d) sum += v_ij[d] * F[d];
    });
    s.dedt[i] = -0.5 * sum;
  }
}

}  // namespace sph
