#pragma once
/// @file artificial_viscosity.hpp
/// @brief Per-pair viscosity policies for the momentum and energy passes: the Morris physical
/// viscosity and the Monaghan artificial viscosity.
/// Monaghan (1992): for v_ij . x_ij < 0, mu_ij = h v_ij.x_ij / (r^2 + 0.01 h^2),
///   Pi_ij = (-alpha c_bar mu_ij + beta mu_ij^2) / rho_bar, else Pi_ij = 0.
/// c_bar is taken as c0: in weakly compressible flow the local sound speed differs from c0 by
/// (gamma-1)/2 times the density variation, well under 1% here.

namespace sph::kernels {

/// No pair viscosity (the stress tensor, if any, carries eta).
struct NoLaplacianViscosity {
  static constexpr bool enabled = false;
  double factor(double, double, double) const { return 0.0; }
};

/// Morris, Fox & Zhu (1997), eq. 8: the viscous acceleration of a pair,
///   m_j (eta_i + eta_j) x_ij . grad_i W_ij / (rho_i rho_j (r^2 + 0.01 h^2)) v_ij.
/// factor() is that coefficient divided by m_j (x_ij . grad W / r^2 = gradFactor is applied by
/// the caller with the rest of the pair term).
struct LaplacianViscosity {
  static constexpr bool enabled = true;
  double eta, h;

  /// @param r2  |x_ij|^2;  returns 2 eta r^2 / (rho_i rho_j (r^2 + 0.01 h^2))
  double factor(double r2, double rho_i, double rho_j) const {
    return 2.0 * eta * r2 / (rho_i * rho_j * (r2 + 0.01 * h * h));
  }
};

struct NoArtificialViscosity {
  static constexpr bool enabled = false;
  double pi(double, double, double) const { return 0.0; }
};

struct MonaghanViscosity {
  static constexpr bool enabled = true;
  double alpha, beta, c0, h;

  /// @param vx   v_ij . x_ij
  /// @param r2   |x_ij|^2
  /// @param rhoBar  (rho_i + rho_j) / 2
  /// Only approaching pairs (vx < 0) are damped. Computed for every pair and then selected, without
  /// a branch: half the pairs approach, in no predictable order. With den = r^2 + 0.01 h^2,
  ///   Pi = (-alpha c0 h vx den + beta h^2 vx^2) / (den^2 rhoBar),
  /// the same value as the two-division form above to round-off, with one division (the
  /// divider is the pair loops' narrowest unit).
  double pi(double vx, double r2, double rhoBar) const {
    const double den = r2 + 0.01 * h * h;
    const double hvx = h * vx;
    const double value = (-alpha * c0 * hvx * den + beta * hvx * hvx) / (den * den * rhoBar);
    return vx < 0.0 ? value : 0.0;
  }
};

}  // namespace sph::kernels
