#pragma once
/// @file transport_velocity.hpp
/// @brief transportAccelerationPass: the background-pressure acceleration of the transport-velocity
/// formulation (Adami, Hu & Adams 2013, J. Comput. Phys. 241):
///   a~_i = -(p_b / m_i) sum_j (V_i^2 + V_j^2) dW_ij/dr e_ij,   V = m / rho
/// i.e. -grad p_b / rho of a constant pressure p_b. On a uniform arrangement the sum vanishes; where
/// the particles bunch up or open a gap it does not, and it points from the crowded side to the
/// sparse one. The particles drift with v~ = v + dt/2 a~ (simulation.cpp), so the arrangement
/// stays regular while v itself is untouched by p_b (no background pressure in the momentum equation,
/// hence no tensile instability from it). Why this case needs it: with the particles drifting at v,
/// the Taylor-Green vortex's stagnation points stretch the lattice as exp(2 pi t) until it breaks up.
/// Wall and dummy particles take part as neighbours (pushing fluid off the wall evenly).
/// Reads x, m, rhoPred; writes aTransport (fluid range).
/// transportShiftPass, before the drift: the shift of this step's drift, v~ - v = dt/2 a~_n.
/// Reads aTransport; writes vShift (fluid range).
#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"

namespace sph {

template <int D>
void transportShiftPass(ParticleStore<D>& s, double dt_s) {
  const ParticleRange fluid = s.owned();
  const double half = 0.5 * dt_s;
  for (int d = 0; d < D; ++d) {
    double* dv = s.vShift()[d].data();
    const double* a = s.aTransport()[d].data();
#pragma omp parallel for schedule(static) if (fluid.size() >= kMinParallelStreaming)
    for (Eigen::Index i = fluid.begin; i < fluid.end; ++i) dv[i] = half * a[i];
  }
}

/// `neighbours`: the step's NeighbourList or the CellList itself.
template <int D, class Neighbours, class Kernel>
void transportAccelerationPass(ParticleStore<D>& s, const Neighbours& neighbours, const Kernel& kernel,
                               double backgroundPressure_Pa) {
  const ParticleRange fluid = s.owned();
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = fluid.begin; i < fluid.end; ++i) {
    const double vi = s.m()[i] / s.rhoPred()[i];
    const double vi2 = vi * vi;
    std::array<double, D> sum{};
    neighbours.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
      const double vj = s.m()[j] / s.rhoPred()[j];
      // dW/dr e_ij = grad_i W_ij = gradFactor(r) x_ij
      const double f = (vi2 + vj * vj) * kernel.gradFactor(r);
      for (int d = 0; d < D; ++d) sum[d] += f * x_ij[d];
    });
    const double scale = -backgroundPressure_Pa / s.m()[i];
    for (int d = 0; d < D; ++d) s.aTransport()[d][i] = scale * sum[d];
  }
}

}  // namespace sph
