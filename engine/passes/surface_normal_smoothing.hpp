#pragma once
/// @file surface_normal_smoothing.hpp
/// @brief surfaceNormalSmoothingPass: the unit surface normal, smoothed once over the layer
/// (physics.surface_tension > 0; between surface_normal.hpp and surface_curvature.hpp):
///   n_i = N(V_i W(0) m_i + sum_j V_j W_ij m_j),  m_j = -grad c_j / |grad c_j|,  N(a) = a / |a|,
/// the sums over the fluid particles with a reliable normal (|grad c| h > kReliableNormal,
/// below); n = 0 for the others.
/// Why: each particle's own normal tilts with the particle arrangement of the surface at the
/// scale dx, and the curvature, its divergence over a layer two rows thin, takes that tilt in
/// whole. Measured on the relaxed disc of cases/laplace_disc.toml (the same estimator offline,
/// bench/results/surface_tension.md): the surface particles' mean kappa R goes from 1.058 to 1.043
/// at R/20 and from 1.054 to 1.023 at R/40 with one smoothing (a second: 1.040, 1.018).
/// Reads colour_gradient, m, rhoPred; writes surface_normal (fluid range).
#include <array>
#include <cmath>

#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"

namespace sph {

/// |grad c| h above this: a reliable normal. Measured on the lattice disc of
/// cases/laplace_disc.toml (h = 1.3 dx): |grad c| h is 0.26-0.66 on the surface row, 0.02-0.3 on the
/// next and below 0.03 deeper, where its direction is noise (with Morris 2000's 0.01 those
/// particles' curvature reached 40/R).
inline constexpr double kReliableNormal = 0.1;

/// `neighbours`: as surfaceNormalPass's.
template <int D, class Neighbours, class Kernel>
void surfaceNormalSmoothingPass(ParticleStore<D>& s, const Neighbours& neighbours, const Kernel& kernel) {
  const Eigen::Index n = s.nOwned(), nFluid = s.nFluid;  // updated; fluid neighbours
  const auto gradC = s.template column<Field::ColourGradient>();
  auto normal = s.template column<Field::SurfaceNormal>();
  const double min2 = (kReliableNormal / kernel.h) * (kReliableNormal / kernel.h);
  const double w0 = kernel.W(0.0);
  // The reliable unit normal of j weighted by V_j W, or nothing.
  const auto addWeighted = [&](std::array<double, D>& sum, Eigen::Index j, double W) {
    double g2 = 0.0;
    for (int d = 0; d < D; ++d) g2 += gradC[d][j] * gradC[d][j];
    if (!(g2 > min2)) return false;
    const double c = -W * s.m()[j] / (s.rhoPred()[j] * std::sqrt(g2));
    for (int d = 0; d < D; ++d) sum[d] += c * gradC[d][j];
    return true;
  };
#pragma omp parallel for schedule(static) if (n >= kMinParallelNeighbour)
  for (Eigen::Index i = 0; i < n; ++i) {
    std::array<double, D> sum{};
    if (addWeighted(sum, i, w0))
      neighbours.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>&, double r) {
        if (j < nFluid) addWeighted(sum, j, kernel.W(r));
      });
    double len2 = 0.0;
    for (int d = 0; d < D; ++d) len2 += sum[d] * sum[d];
    const double inv = len2 > 0.0 ? 1.0 / std::sqrt(len2) : 0.0;
    for (int d = 0; d < D; ++d) normal[d][i] = sum[d] * inv;
  }
}

}  // namespace sph
