#pragma once
/// @file surface_normal.hpp
/// @brief surfaceNormalPass: which fluid particles are at the free surface, and the colour
/// gradient whose direction is the surface normal (physics.surface_tension > 0; the first of the
/// surface-tension model's three passes: normal, surface_curvature.hpp, surface_tension.hpp).
///
/// One phase, no outer particles: the colour is c = 1 on every particle and 0 where there are
/// none, so its SPH gradient (Morris 2000, eq. 17, with c_j = 1)
///   grad c_i = sum_j V_j grad_i W_ij,   V_j = m_j / rho_j
/// vanishes in the bulk (full support) and points into the fluid where the kernel is cut by the
/// surface; the outward unit normal is n_i = -grad c_i / |grad c_i| (smoothed once by
/// surface_normal_smoothing.hpp before the curvature is taken). It is not renormalised: the
/// truncation it measures is the signal (a corrected gradient of a constant is zero everywhere).
/// A particle is at the surface when div r_i = -sum_j V_j x_ij . grad_i W_ij < kFreeSurfaceDivR D
/// (Lind et al. 2012), the criterion particle shifting uses too (particle_shifting.hpp).
/// Wall and dummy particles count as filled (as in the shifting's detection): where fluid meets a
/// wall there is no free surface. (A contact angle there is the next stage of issue 19.)
/// Reads x, m, rhoPred; writes colour_gradient and surface_flag (1 at the surface, else 0; fluid range).
#include <array>

#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"

namespace sph {

/// div r / D below this: a free-surface particle (Lind et al. 2012 take 1.5 in 2D).
inline constexpr double kFreeSurfaceDivR = 0.75;

/// `neighbours`: the step's NeighbourList (or a CellList: the same pairs in the same order).
template <int D, class Neighbours, class Kernel>
void surfaceNormalPass(ParticleStore<D>& s, const Neighbours& neighbours, const Kernel& kernel) {
  const Eigen::Index n = s.nOwned();
  auto gradC = s.template column<Field::ColourGradient>();
  auto& flag = s.template column<Field::SurfaceFlag>();
#pragma omp parallel for schedule(static) if (n >= kMinParallelNeighbour)
  for (Eigen::Index i = 0; i < n; ++i) {
    std::array<double, D> g{};
    double divR = 0.0;
    neighbours.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
      const double f = kernel.gradFactor(r) * s.m()[j] / s.rhoPred()[j];
      for (int d = 0; d < D; ++d) g[d] += f * x_ij[d];
      divR -= f * r * r;
    });
    for (int d = 0; d < D; ++d) gradC[d][i] = g[d];
    flag[i] = divR < kFreeSurfaceDivR * D ? 1.0 : 0.0;
  }
}

}  // namespace sph
