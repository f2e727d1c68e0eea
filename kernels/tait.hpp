#pragma once
/// @file tait.hpp
/// @brief Tait equation of state (Monaghan 1994; Batchelor): p = B ((rho/rho0)^gamma - 1),
/// B = rho0 c0^2 / gamma, and its inverse rho = rho0 (1 + p/B)^(1/gamma). An optional background
/// pressure p_b is added to p (a closed or periodic box without a free surface only: it keeps
/// p > 0 and so away from the tensile instability; a free surface needs p = 0 there).
#include <algorithm>
#include <cmath>

namespace sph::kernels {

struct Tait {
  double rho0, c0, gamma, B, background;

  Tait(double rho0_kgm3, double c0_ms, double gamma_, double background_Pa = 0.0)
      : rho0(rho0_kgm3), c0(c0_ms), gamma(gamma_), B(rho0_kgm3 * c0_ms * c0_ms / gamma_),
        background(background_Pa) {}

  double pressure(double rho) const {
    const double ratio = rho / rho0;
    // gamma = 7 is the common case; a multiply chain is much cheaper than pow.
    if (gamma == 7.0) {
      const double r2 = ratio * ratio, r3 = r2 * ratio;
      return B * (r3 * r3 * ratio - 1.0) + background;
    }
    return B * (std::pow(ratio, gamma) - 1.0) + background;
  }

  /// Inverse EOS. Pressures at or below -B have no density; they are clamped to a tiny positive
  /// base so a strongly tensile wall estimate cannot produce NaN.
  double density(double p) const {
    const double base = std::max(1.0 + (p - background) / B, 1e-6);
    return rho0 * std::pow(base, 1.0 / gamma);
  }
};

}  // namespace sph::kernels
