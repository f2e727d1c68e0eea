#pragma once
/// @file cohesion.hpp
/// @brief cohesionPass: surface tension as a pairwise cohesion force between fluid particles
/// (physics.surface_tension_model = "cohesion"; Tartakovsky & Meakin 2005, kernels/cohesion.hpp),
/// added to dv/dt after the hydro sweep:
///   dv_i/dt += (1 / m_i) sum_j F(r_ij) x_ij / r_ij   (j: fluid particles within h_c)
/// F_ij = -F_ji, so momentum is conserved pair by pair. No normal and no curvature: the force is
/// the same in the bulk and at the surface; at the surface it is unbalanced, which is the tension.
/// Why fluid only: adhesion to the wall sets the contact angle, the next stage of issue 19.
/// Reads x, m; adds to dvdt (fluid range).
#include <array>

#include "engine/cell_list.hpp"
#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"
#include "kernels/cohesion.hpp"

namespace sph {

template <int D>
void cohesionPass(ParticleStore<D>& s, const CellList<D>& cells, const kernels::TartakovskyMeakinCohesion<D>& force) {
  const Eigen::Index n = s.nOwned();
#pragma omp parallel for schedule(static) if (n >= kMinParallelNeighbour)
  for (Eigen::Index i = 0; i < n; ++i) {
    std::array<double, D> F{};
    cells.forEachFluidNeighbor(s, i, [&](Eigen::Index, const std::array<double, D>& x_ij, double r) {
      const double f = force.forceOverR(r);
      for (int d = 0; d < D; ++d) F[d] += f * x_ij[d];
    });
    const double invM = 1.0 / s.m()[i];
    for (int d = 0; d < D; ++d) s.dvdt()[d][i] += invM * F[d];
  }
}

}  // namespace sph
