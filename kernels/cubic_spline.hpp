#pragma once
/// @file cubic_spline.hpp
/// @brief M4 cubic B-spline kernel (Monaghan & Lattanzio 1985), support 2h.
///   W(q) = sigma [1 - 1.5 q^2 + 0.75 q^3]  for 0 <= q < 1
///        = sigma 0.25 (2 - q)^3            for 1 <= q < 2,   q = r / h
///   sigma = 10 / (7 pi h^2) in 2D, 1 / (pi h^3) in 3D.
#include <numbers>

namespace sph::kernels {

template <int D>
struct CubicSpline {
  static_assert(D == 2 || D == 3);
  static constexpr double kSupportRatio = 2.0;  ///< support radius over h

  double h, invH, sigma;

  explicit CubicSpline(double h_m)
      : h(h_m), invH(1.0 / h_m),
        sigma(D == 2 ? 10.0 / (7.0 * std::numbers::pi * h_m * h_m)
                     : 1.0 / (std::numbers::pi * h_m * h_m * h_m)) {}

  double support() const { return kSupportRatio * h; }

  /// Both pieces computed and one selected, without a branch (as gradFactor, and for the same
  /// reason; a branch would also keep a pair-terms loop that calls it from vectorising). The
  /// values are exactly those of the piecewise form.
  double W(double r) const {
    const double q = r * invH;
    const double inner = sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double t = 2.0 - q;
    const double outer = sigma * 0.25 * t * t * t;
    const double value = q < 1.0 ? inner : outer;
    return q < 2.0 ? value : 0.0;
  }

  /// dW/dr.
  double dWdr(double r) const {
    const double q = r * invH;
    if (q < 1.0) return sigma * invH * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -sigma * invH * 0.75 * t * t;
    }
    return 0.0;
  }

  /// (dW/dr) / r, so that grad_i W_ij = x_ij * gradFactor(r). Finite at r = 0. For r < 2h (what
  /// the neighbour loops call it with) both pieces are computed and one is selected, without a
  /// branch: which piece a pair needs is random, and a mispredicted branch costs more than the
  /// division of the outer piece (the values are exactly those of the two-branch form).
  double gradFactor(double r) const {
    const double q = r * invH;
    const double inner = sigma * invH * invH * (-3.0 + 2.25 * q);
    const double t = 2.0 - q;
    const double outer = -sigma * invH * 0.75 * t * t / r;
    const double value = q < 1.0 ? inner : outer;
    return q < 2.0 ? value : 0.0;
  }
};

}  // namespace sph::kernels
