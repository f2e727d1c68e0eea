#pragma once
/// @file wall_velocity.hpp
/// @brief wallVelocityPass: the no-slip velocity that wall and dummy particles present to the
/// Laplacian viscosity (Morris et al. 1997; Adami et al. 2012, eq. 22-23):
///   v~_b = sum_f v_f W_bf / sum_f W_bf  (fluid neighbours f),   v_b = 2 v_wall - v~_b
/// with v_wall the wall's surface velocity (its particles' v), so the velocity extends through
/// the wall antisymmetrically about v_wall. Continuity still sees the true wall velocity.
/// Fluid particles copy vPred.
/// Only the wall and dummy particles `visits` lists are computed (wall_activity.hpp): the others
/// hold vPred, which does not change there (only wall_slip.hpp writes a boundary particle's vPred,
/// and it runs with the stress form only, never with this pass).
/// Reads x, vPred; writes vNoSlip (all particles).
#include "engine/cell_list.hpp"
#include "engine/parallel.hpp"
#include "engine/passes/wall_activity.hpp"
#include "engine/particle_store.hpp"

namespace sph {

template <int D, class Kernel>
void wallVelocityPass(ParticleStore<D>& s, const CellList<D>& cells, const WallActivity<D>& visits,
                      const Kernel& kernel) {
  const ParticleRange fluid = s.fluid();
  for (int d = 0; d < D; ++d) s.vNoSlip()[d].segment(fluid.begin, fluid.size()) = s.vPred()[d].segment(fluid.begin, fluid.size());
  const auto boundary = visits.boundary();
  const auto nVisits = static_cast<Eigen::Index>(boundary.size());
#pragma omp parallel for schedule(static) if (nVisits >= kMinParallelNeighbour)
  for (Eigen::Index k = 0; k < nVisits; ++k) {
    const Eigen::Index b = s.wallBegin() + boundary[static_cast<std::size_t>(k)];
    std::array<double, D> sumVW{};
    double sumW = 0.0;
    cells.forEachFluidNeighbor(s, b, [&](Eigen::Index f, const std::array<double, D>&, double r) {
      const double W = kernel.W(r);
      for (int d = 0; d < D; ++d) sumVW[d] += s.vPred()[d][f] * W;
      sumW += W;
    });
    for (int d = 0; d < D; ++d)
      s.vNoSlip()[d][b] = sumW > 0.0 ? 2.0 * s.vPred()[d][b] - sumVW[d] / sumW : s.vPred()[d][b];
  }
}

}  // namespace sph
