#pragma once
/// @file density_diffusion.hpp
/// @brief Compile-time policies for a density diffusion term in the continuity equation
/// (delta-SPH). Molteni & Colagrossi (2009), with the hydrostatic part taken out as in Fourtakas
/// et al. (2019) so a fluid at rest under gravity is not diffused away from its hydrostatic state:
///   drho_i/dt += delta h c0 sum_j psi_ij . grad_i W_ij V_j,   V_j = m_j / rho_j,
///   psi_ij = 2 [(rho_j - rho_i) - (rho_j^H - rho_i^H)] x_ji / (r^2 + 0.01 h^2),
/// with the hydrostatic difference linearised, rho_j^H - rho_i^H = rho0 g . x_ji / c0^2
/// (exact to first order in rho0 g z / B, about 1% on the drop; the linear form keeps the pair
/// term antisymmetric, so sum_i V_i drho_i/dt gains nothing from it: no net density is created).
/// Applied between fluid particles only (the walls' density is not a fluid state).

namespace sph::kernels {

struct NoDensityDiffusion {
  static constexpr bool enabled = false;
  double pairRate(double, double, double, double) const { return 0.0; }
};

struct DeltaSphDensityDiffusion {
  static constexpr bool enabled = true;
  double coefficient;      ///< 2 delta h c0 (m^2/s)
  double eta2;             ///< 0.01 h^2 (m^2), keeps r -> 0 finite
  double rho0OverC0Sq;     ///< rho0 / c0^2 (kg s^2/m^5): hydrostatic density change per unit g . x

  DeltaSphDensityDiffusion(double delta, double h, double c0, double rho0)
      : coefficient(2.0 * delta * h * c0), eta2(0.01 * h * h), rho0OverC0Sq(rho0 / (c0 * c0)) {}

  /// The pair's contribution to drho_i/dt per unit volume V_j.
  /// @param rhoDiff  rho_j - rho_i
  /// @param gx       g . x_ij, x_ij = x_i - x_j
  /// @param r2       |x_ij|^2
  /// @param gradFactor  dW/dr / r, so grad_i W_ij = gradFactor x_ij
  double pairRate(double rhoDiff, double gx, double r2, double gradFactor) const {
    // (rho_j^H - rho_i^H) = rho0 g . x_ji / c0^2 = -rho0 g . x_ij / c0^2
    const double psi = rhoDiff + rho0OverC0Sq * gx;
    // x_ji . grad_i W_ij = -gradFactor r^2
    return coefficient * psi * (-gradFactor) * r2 / (r2 + eta2);
  }
};

}  // namespace sph::kernels
