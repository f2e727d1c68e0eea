#pragma once
/// @file wendland_c2.hpp
/// @brief Wendland C2 kernel (Wendland 1995; Dehnen & Aly 2012), support 2h. Free of the
/// pairing instability, so it tolerates h/dx up to about 2.
///   W(q) = alpha (1 - q/2)^4 (2 q + 1)  for 0 <= q <= 2,   q = r / h
///   alpha = 7 / (4 pi h^2) in 2D, 21 / (16 pi h^3) in 3D.
#include <numbers>

namespace sph::kernels {

template <int D>
struct WendlandC2 {
  static_assert(D == 2 || D == 3);
  static constexpr double kSupportRatio = 2.0;

  double h, invH, alpha;

  explicit WendlandC2(double h_m)
      : h(h_m), invH(1.0 / h_m),
        alpha(D == 2 ? 7.0 / (4.0 * std::numbers::pi * h_m * h_m)
                     : 21.0 / (16.0 * std::numbers::pi * h_m * h_m * h_m)) {}

  double support() const { return kSupportRatio * h; }

  /// Selected without a branch (a branch would keep a pair-terms loop that calls it from
  /// vectorising); the values are exactly those of the branching form.
  double W(double r) const {
    const double q = r * invH;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    const double value = alpha * t2 * t2 * (2.0 * q + 1.0);
    return q < 2.0 ? value : 0.0;
  }

  /// dW/dr = alpha * (-5 q) (1 - q/2)^3 / h.
  double dWdr(double r) const {
    const double q = r * invH;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * alpha * invH * q * t * t * t;
  }

  /// (dW/dr) / r; the q cancels, so there is no division and it is finite at r = 0.
  double gradFactor(double r) const {
    const double q = r * invH;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * alpha * invH * invH * t * t * t;
  }
};

}  // namespace sph::kernels
