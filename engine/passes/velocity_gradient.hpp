#pragma once
/// @file velocity_gradient.hpp
/// @brief velocityGradientPass: velocity gradient and Newtonian deviatoric stress (seed eqs. 8-9,
/// indices made consistent; physics notes section 2):
///   k_i^ab = sum_j (m_j / rho_j) (v_j^a - v_i^a) dW_ij/dx_i^b,   tau_i = eta (k_i + k_i^T)
/// Wall and dummy particles take part with zero velocity (no-slip). Their own tau comes from
/// wallStressPass (wall_stress.hpp).
/// Reads x, vPred, m, rhoPred; writes tau (fluid range).
#include "engine/cell_list.hpp"
#include "engine/particle_store.hpp"

namespace sph {

template <int D, class Kernel>
void velocityGradientPass(ParticleStore<D>& s, const CellList<D>& cells, const Kernel& kernel,
                          double viscosity_Pas) {
  const Eigen::Index n = s.nFluid;
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < n; ++i) {
    double k[D][D] = {};
    cells.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
      const double f = kernel.gradFactor(r) * s.m[j] / s.rhoPred[j];
      for (int a = 0; a < D; ++a) {
        const double dv = s.vPred[a][j] - s.vPred[a][i];
        for (int b = 0; b < D; ++b) k[a][b] += dv * x_ij[b] * f;
      }
    });
    // Stress components in store order: diagonal first, then xy (2D) or xy, xz, yz (3D).
    for (int a = 0; a < D; ++a) s.tau[a][i] = 2.0 * viscosity_Pas * k[a][a];
    s.tau[D][i] = viscosity_Pas * (k[0][1] + k[1][0]);
    if constexpr (D == 3) {
      s.tau[4][i] = viscosity_Pas * (k[0][2] + k[2][0]);
      s.tau[5][i] = viscosity_Pas * (k[1][2] + k[2][1]);
    }
  }
}

/// tau^ab of particle i from the packed symmetric storage.
template <int D>
inline double stressComponent(const ParticleStore<D>& s, Eigen::Index i, int a, int b) {
  if (a == b) return s.tau[a][i];
  if constexpr (D == 2) {
    return s.tau[2][i];
  } else {
    const int ab = a + b;  // (0,1) -> 1, (0,2) -> 2, (1,2) -> 3
    return s.tau[2 + ab][i];
  }
}

}  // namespace sph
