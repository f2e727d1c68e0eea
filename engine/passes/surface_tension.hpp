#pragma once
/// @file surface_tension.hpp
/// @brief surfaceTensionPass: the continuum surface force (Brackbill, Kothe & Zemach 1992; in SPH
/// Morris 2000, Adami, Hu & Adams 2010) of a free surface without an outer phase, added to dv/dt
/// after the hydro sweep (physics.surface_tension = sigma > 0):
///   dv_i/dt += 2 sigma kappa~_i grad c_i / rho_i,
///   kappa~_i = sum_s kappa_s W_is / sum_s W_is   (s: the surface particles within the support, i too)
/// with grad c_i from surface_normal.hpp (it points into the fluid, |grad c| is the surface's
/// smoothed delta) and kappa_s from surface_curvature.hpp. Particles with no surface particle
/// within the support get nothing. Why the surface's curvature carried to the layer below, not
/// the layer's own div n: there grad c is small and its direction noisy, and so is its divergence
/// (on the lattice disc it reached 40/R); the curvature is the interface's, and the CSF force
/// spreads it over the interface's smoothed delta, which is grad c.
/// Why the 2: without outer particles the layer's colour gradient covers only the inner half of
/// the smoothed interface (c falls from 1 to about 1/2 at the outermost particles, so
/// sum V |grad c| across the layer is about 1/2, not 1). The pressure term sees the same half
/// kernel and weighs it twice: with p uniform, sum_j m_j (p_i + p_j)/rho^2 grad_i W_ij =
/// 2 p grad c_i / rho (pair_force.hpp). With the 2 the two balance particle by particle at
/// p = sigma kappa, the Laplace pressure (p_outside = 0 at a free surface).
/// Reads x, colour_gradient, surface_flag, curvature, rhoPred; adds to dvdt (fluid range).
#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"

namespace sph {

/// `neighbours`: as surfaceNormalPass's.
template <int D, class Neighbours, class Kernel>
void surfaceTensionPass(ParticleStore<D>& s, const Neighbours& neighbours, const Kernel& kernel, double sigma_Nm) {
  const Eigen::Index n = s.nOwned(), nFluid = s.nFluid;  // updated; fluid neighbours
  const auto gradC = s.template column<Field::ColourGradient>();
  const auto& flag = s.template column<Field::SurfaceFlag>();
  const auto& kappa = s.template column<Field::Curvature>();
  const double w0 = kernel.W(0.0);
#pragma omp parallel for schedule(static) if (n >= kMinParallelNeighbour)
  for (Eigen::Index i = 0; i < n; ++i) {
    double kw = 0.0, w = 0.0;
    if (flag[i] > 0.0) {
      kw = kappa[i] * w0;
      w = w0;
    }
    neighbours.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>&, double r) {
      if (j >= nFluid || !(flag[j] > 0.0)) return;
      const double W = kernel.W(r);
      kw += kappa[j] * W;
      w += W;
    });
    if (!(w > 0.0)) continue;
    const double c = 2.0 * sigma_Nm * (kw / w) / s.rhoPred()[i];
    for (int d = 0; d < D; ++d) s.dvdt()[d][i] += c * gradC[d][i];
  }
}

}  // namespace sph
