#pragma once
/// @file pair_force.hpp
/// @brief The pair term shared by the momentum and energy passes (seed eqs. 5-6):
///   F_ij^a = m_j (sigma_i^ab / rho_i^2 + sigma_j^ab / rho_j^2 - Pi_ij delta^ab) dW_ij/dx_i^b
/// with sigma = -p I + tau (and, with numerics.artificial_stress, + m_j (R_i + R_j) f_ij^n . grad_i W_ij:
/// passes/artificial_stress.hpp), plus, with viscous_form = laplacian instead of tau, the Morris term
/// (kernels/artificial_viscosity.hpp). dv_i/dt = sum_j F_ij + g and de_i/dt = -1/2 sum_j v_ij . F_ij,
/// so both passes use the very same pair term and energy is conserved pair by pair.
/// kStress and the viscosity policies are compile-time: a disabled term costs nothing.
#include <array>

#include "engine/particle_store.hpp"
#include "engine/passes/velocity_gradient.hpp"
#include "kernels/artificial_viscosity.hpp"

namespace sph {

/// What the pair term needs of particle i, loaded once per i.
template <int D>
struct PairSide {
  std::array<double, D> v;
  double rho, invRho2, pOverRho2;
};

template <int D>
inline PairSide<D> loadSide(const ParticleStore<D>& s, Eigen::Index i) {
  PairSide<D> side;
  for (int d = 0; d < D; ++d) side.v[d] = s.vPred()[d][i];
  side.rho = s.rhoPred()[i];
  side.invRho2 = 1.0 / (side.rho * side.rho);
  side.pOverRho2 = s.p()[i] * side.invRho2;
  return side;
}

/// No artificial stress (numerics.artificial_stress = 0): not in the loop.
struct NoArtificialStress {
  static constexpr bool enabled = false;
  double operator()(double) const { return 0.0; }
};

/// `artificialWeight`: f_ij^n of the artificial stress (artificial_stress.hpp), 0 without it.
template <int D, bool kStress, class Viscosity, class Laplacian = kernels::NoLaplacianViscosity,
          bool kArtificialStress = false>
inline std::array<double, D> pairForce(const ParticleStore<D>& s, const PairSide<D>& si,
                                       Eigen::Index i, Eigen::Index j,
                                       const std::array<double, D>& x_ij, double gradFactor,
                                       const Viscosity& visc, std::array<double, D>& v_ij,
                                       const Laplacian& laplacian = {}, double artificialWeight = 0.0) {
  const double rho_j = s.rhoPred()[j];
  const double invRho2_j = 1.0 / (rho_j * rho_j);
  double vx = 0.0, r2 = 0.0;
  for (int d = 0; d < D; ++d) {
    v_ij[d] = si.v[d] - s.vPred()[d][j];
    vx += v_ij[d] * x_ij[d];
    r2 += x_ij[d] * x_ij[d];
  }
  // Isotropic part: -(p_i/rho_i^2 + p_j/rho_j^2) - Pi_ij.
  double iso = -(si.pOverRho2 + s.p()[j] * invRho2_j);
  if constexpr (Viscosity::enabled) iso -= visc.pi(vx, r2, 0.5 * (si.rho + rho_j));
  const double mj = s.m()[j];
  std::array<double, D> F;
  for (int a = 0; a < D; ++a) F[a] = iso * x_ij[a];
  if constexpr (Laplacian::enabled) {
    // The no-slip velocities: equal to vPred for fluid, mirrored through the wall for boundaries.
    const double c = laplacian.factor(r2, si.rho, rho_j);
    for (int a = 0; a < D; ++a) F[a] += c * (s.vNoSlip()[a][i] - s.vNoSlip()[a][j]);
  }
  if constexpr (kStress) {
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b)
        F[a] += (s.tau()[symIndex<D>(a, b)][i] * si.invRho2 + s.tau()[symIndex<D>(a, b)][j] * invRho2_j) *
                x_ij[b];
    if constexpr (kArtificialStress) {
      const auto R = s.template column<Field::ArtificialStress>();
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b)
          F[a] += artificialWeight * (R[symIndex<D>(a, b)][i] + R[symIndex<D>(a, b)][j]) * x_ij[b];
    }
  }
  for (int a = 0; a < D; ++a) F[a] *= mj * gradFactor;
  return F;
}

}  // namespace sph
