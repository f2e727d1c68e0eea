#pragma once
/// @file wall_pressure.hpp
/// @brief wallPressurePass: boundary pressure extrapolated from the fluid (Adami et al. 2012,
/// eq. 27; Xu et al. 2013), physics notes section 3.
///   p_w = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f (x_w - x_f) W_wf ] / sum_f W_wf
/// over fluid neighbours f; a_w = 0 (fixed walls); p_w = 0 where no fluid is near.
/// Each dummy then copies the pressure of its nearest wall particle; wall and dummy densities
/// follow from the inverse EOS so that m/rho and p/rho^2 in the force passes are consistent.
/// Only the wall particles `visits` lists are computed (wall_activity.hpp: the others hold the
/// no-fluid value already), and their dummies.
/// Reads x, p, rhoPred (fluid); writes p, rhoPred (wall and dummy ranges).
#include <algorithm>

#include "engine/cell_list.hpp"
#include "engine/parallel.hpp"
#include "engine/passes/nearest_wall.hpp"
#include "engine/passes/wall_activity.hpp"
#include "engine/particle_store.hpp"
#include "engine/settings.hpp"
#include "kernels/tait.hpp"

namespace sph {

template <int D, class Kernel>
void wallPressurePass(ParticleStore<D>& s, const CellList<D>& cells, const WallActivity<D>& visits,
                      const Kernel& kernel, const kernels::Tait& eos, const Vec3& gravity_ms2, bool clampNegative) {
  const auto walls = visits.walls();
  const auto nVisits = static_cast<Eigen::Index>(walls.size());
#pragma omp parallel for schedule(static) if (nVisits >= kMinParallelNeighbour)
  for (Eigen::Index k = 0; k < nVisits; ++k) {
    const Eigen::Index w = s.wallBegin() + walls[static_cast<std::size_t>(k)];
    double sumPW = 0.0, sumW = 0.0, hydro = 0.0;
    // Only fluid carries information to the wall.
    cells.forEachFluidNeighbor(s, w, [&](Eigen::Index f, const std::array<double, D>& x_wf, double r) {
      const double W = kernel.W(r);
      sumPW += s.p()[f] * W;
      sumW += W;
      double gx = 0.0;
      for (int d = 0; d < D; ++d) gx += gravity_ms2[d] * x_wf[d];
      hydro += s.rhoPred()[f] * gx * W;
    });
    double p_w = sumW > 0.0 ? (sumPW + hydro) / sumW : 0.0;
    if (clampNegative) p_w = std::max(p_w, 0.0);
    s.p()[w] = p_w;
    s.rhoPred()[w] = eos.density(p_w);
  }
  copyFromNearestWall(s, visits, [&](Eigen::Index d, Eigen::Index w) {
    s.p()[d] = s.p()[w];
    s.rhoPred()[d] = s.rhoPred()[w];
  });
}

}  // namespace sph
