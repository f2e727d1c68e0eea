#pragma once
/// @file wall_stress.hpp
/// @brief wallStressPass: Newtonian stress on wall particles, from their own velocity gradient,
/// and copied to each dummy from its nearest wall particle (as the pressure is).
///
/// Why: with sigma = -pI + tau, the symmetric pair term sum_j m_j (tau_i/rho_i^2 + tau_j/rho_j^2)
/// transmits a wall shear of (tau_fluid + tau_wall)/2. With tau_wall = 0 the wall drags the fluid
/// with only half the no-slip shear (0.49 eta du/dy on a linear profile, test_wall_shear.cpp); with
/// tau_wall = the wall shear, the drag is right.
/// The wall sees fluid on one side only, so its gradient is renormalised (Bonet & Lok 1999):
///   k_w = [ sum_f V_f (v_f - v_w) (x) grad_w W_wf ] L^-1,  L = sum_f V_f (x_f - x_w) (x) grad_w W_wf
/// over fluid neighbours f, exact for a linear velocity profile. Where L is nearly singular
/// (a wall particle with few fluid neighbours, e.g. at a contact line) tau_w = 0.
/// Reads x, vPred, m, rhoPred (fluid), vPred (wall: its surface velocity); writes tau (wall and
/// dummy ranges).
#include <Eigen/Dense>

#include "engine/cell_list.hpp"
#include "engine/parallel.hpp"
#include "engine/passes/nearest_wall.hpp"
#include "engine/passes/wall_gradient.hpp"
#include "engine/particle_store.hpp"

namespace sph {

template <int D, class Kernel>
void wallStressPass(ParticleStore<D>& s, const CellList<D>& cells, const Kernel& kernel,
                    double viscosity_Pas) {
  using Mat = Eigen::Matrix<double, D, D>;
  const Eigen::Index begin = s.wallBegin(), end = s.wallEnd();
#pragma omp parallel for schedule(static) if (end - begin >= kMinParallelNeighbour)
  for (Eigen::Index w = begin; w < end; ++w) {
    const WallGradientSums<D> sums = wallGradientSums<D>(s, cells, kernel, w, s.vPred);
    Mat tau = Mat::Zero();
    if (sums.trusted()) {
      const Mat grad = sums.k * sums.L.inverse();
      tau = viscosity_Pas * (grad + grad.transpose());
    }
    for (int a = 0; a < D; ++a) s.tau[a][w] = tau(a, a);
    s.tau[D][w] = tau(0, 1);
    if constexpr (D == 3) {
      s.tau[4][w] = tau(0, 2);
      s.tau[5][w] = tau(1, 2);
    }
  }
  copyFromNearestWall(s, [&](Eigen::Index d, Eigen::Index w) {
    for (auto& t : s.tau) t[d] = t[w];
  });
}

}  // namespace sph
