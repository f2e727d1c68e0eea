#pragma once
/// @file continuity.hpp
/// @brief continuityPass: drho_i/dt = sum_j m_j v_ij . grad_i W_ij (seed eq. 4), walls and
/// dummies included with their own (zero) velocity. Reads x, vPred, m; writes drhodt (fluid).
#include "engine/cell_list.hpp"
#include "engine/particle_store.hpp"

namespace sph {

template <int D, class Kernel>
void continuityPass(ParticleStore<D>& s, const CellList<D>& cells, const Kernel& kernel) {
  const Eigen::Index n = s.nFluid;
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < n; ++i) {
    double sum = 0.0;
    cells.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
      double vx = 0.0;
      for (int d = 0; d < D; ++d) vx += (s.vPred[d][i] - s.vPred[d][j]) * x_ij[d];
      sum += s.m[j] * vx * kernel.gradFactor(r);
    });
    s.drhodt[i] = sum;
  }
}

}  // namespace sph
