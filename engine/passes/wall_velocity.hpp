#pragma once
/// @file wall_velocity.hpp
/// @brief wallVelocityPass: the no-slip velocity that wall and dummy particles present to the
/// Laplacian viscosity (Morris et al. 1997; Adami et al. 2012, eq. 22-23):
///   v~_b = sum_f v_f W_bf / sum_f W_bf  (fluid neighbours f),   v_b = 2 v_wall - v~_b
/// with v_wall the wall's surface velocity (its particles' v), so the velocity extends through
/// the wall antisymmetrically about v_wall. Continuity still sees the true wall velocity.
/// Fluid particles copy vPred.
/// Reads x, vPred; writes vNoSlip (all particles).
#include "engine/cell_list.hpp"
#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"

namespace sph {

template <int D, class Kernel>
void wallVelocityPass(ParticleStore<D>& s, const CellList<D>& cells, const Kernel& kernel) {
  const ParticleRange fluid = s.fluid(), boundary = s.boundary();
  for (int d = 0; d < D; ++d) s.vNoSlip()[d].segment(fluid.begin, fluid.size()) = s.vPred()[d].segment(fluid.begin, fluid.size());
#pragma omp parallel for schedule(static) if (boundary.size() >= kMinParallelNeighbour)
  for (Eigen::Index b = boundary.begin; b < boundary.end; ++b) {
    std::array<double, D> sumVW{};
    double sumW = 0.0;
    cells.forEachNeighbor(s, b, [&](Eigen::Index f, const std::array<double, D>&, double r) {
      if (!fluid.contains(f)) return;
      const double W = kernel.W(r);
      for (int d = 0; d < D; ++d) sumVW[d] += s.vPred()[d][f] * W;
      sumW += W;
    });
    for (int d = 0; d < D; ++d)
      s.vNoSlip()[d][b] = sumW > 0.0 ? 2.0 * s.vPred()[d][b] - sumVW[d] / sumW : s.vPred()[d][b];
  }
}

}  // namespace sph
