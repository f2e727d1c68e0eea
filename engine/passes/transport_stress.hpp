#pragma once
/// @file transport_stress.hpp
/// @brief transportStressPass: what drifting with v~ = v + dv instead of v adds to the momentum and
/// continuity sums of the hydro pass (transport-velocity formulation, Adami, Hu & Adams 2013):
///   momentum:   dv_i/dt += (1/m_i) sum_j (V_i^2 + V_j^2) 1/2 (A_i + A_j) . grad_i W_ij,
///               A = rho v (x) dv  (the paper's extra stress: div A / rho is the momentum carried by
///               the relative drift dv, which the material derivative along v~ leaves out)
///   continuity: drho_i/dt += sum_j m_j (dv_i - dv_j) . grad_i W_ij  (the particle volumes follow
///               the particles, which move with v~; the paper gets the same from summation density)
/// with V = m / rho. Walls and dummies have dv = 0, so A_j = 0 and only dv_i is left for them.
/// Runs after hydroPass (it adds to dvdt and drhodt). Reads x, vPred, rhoPred, m, vShift;
/// adds to dvdt, drhodt (fluid range).
#include "engine/particle_store.hpp"

namespace sph {

/// `neighbours`: the step's NeighbourList or the CellList itself.
template <int D, class Neighbours, class Kernel>
void transportStressPass(ParticleStore<D>& s, const Neighbours& neighbours, const Kernel& kernel) {
  const ParticleRange fluid = s.owned();
  // A_j^ab = rho_j v_j^a dv_j^b, formed inside the pair loop from the stored fields (no array).
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = fluid.begin; i < fluid.end; ++i) {
    const double rho_i = s.rhoPred()[i];
    const double vol_i = s.m()[i] / rho_i;
    std::array<double, D> vi, dvi;
    for (int d = 0; d < D; ++d) {
      vi[d] = s.vPred()[d][i];
      dvi[d] = s.vShift()[d][i];
    }
    std::array<double, D> acc{};
    double drho = 0.0;
    neighbours.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
      const double gf = kernel.gradFactor(r);
      const double rho_j = s.rhoPred()[j];
      const double vol_j = s.m()[j] / rho_j;
      // (A_i + A_j) . x_ij: A^ab x^b = rho v^a (dv . x)
      double dvx_i = 0.0, dvx_j = 0.0, ddvx = 0.0;
      for (int d = 0; d < D; ++d) {
        dvx_i += dvi[d] * x_ij[d];
        dvx_j += s.vShift()[d][j] * x_ij[d];
        ddvx += (dvi[d] - s.vShift()[d][j]) * x_ij[d];
      }
      const double w = 0.5 * (vol_i * vol_i + vol_j * vol_j) * gf;
      for (int a = 0; a < D; ++a) acc[a] += w * (rho_i * vi[a] * dvx_i + rho_j * s.vPred()[a][j] * dvx_j);
      drho += s.m()[j] * ddvx * gf;
    });
    const double invMass = 1.0 / s.m()[i];
    for (int a = 0; a < D; ++a) s.dvdt()[a][i] += invMass * acc[a];
    s.drhodt()[i] += drho;
  }
}

}  // namespace sph
