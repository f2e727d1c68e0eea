#pragma once
/// @file surface_depth.hpp
/// @brief SurfaceDepth: how far below the free surface a particle sits, from its Shepard sum
/// c_i = sum_j V_j W_ij (i included), for the curvature's depth correction (surface_curvature.hpp).
///
/// A particle at depth d below a plane surface, with the space on its fluid side filled, has
///   c(d) = integral over the half space z < d of W(|x|) dx = integral_{-H}^{d} w1(s) ds,
/// w1 the kernel integrated over the plane normal to the surface, H the support radius:
/// c(0) = 1/2, c(H) = 1. The table holds c(d) at evenly spaced d over [0, H]; depth_m inverts
/// it. Where the surface is (the convention of the whole code): half a spacing beyond the outer
/// particles, the volume sum m / rho of a particle being its cell; the disc's R = sqrt(A / pi)
/// and the Laplace check use it too.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace sph {

class SurfaceDepth {
 public:
  template <int D, class Kernel>
  static SurfaceDepth forKernel(const Kernel& kernel) {
    const double H = kernel.support();
    // w1(s) by the composite trapezoid rule; the kernel is C2 and vanishes at H, so the sums
    // converge as 1/n^2 (n = 2000: far below the discrete lattice's own departure from c(d)).
    constexpr int kSteps = 2000;
    const double dt = H / kSteps;
    const auto w1 = [&](double s) {
      double sum = 0.0;
      for (int k = 0; k <= kSteps; ++k) {
        const double t = k * dt;
        const double weight = (k == 0 || k == kSteps) ? 0.5 : 1.0;
        const double w = kernel.W(std::sqrt(s * s + t * t));
        sum += weight * (D == 2 ? 2.0 * w : 2.0 * std::numbers::pi * t * w);
      }
      return sum * dt;
    };
    // c(d) = 1/2 + integral_0^d w1, accumulated over the table's own intervals (w1 is even).
    SurfaceDepth table;
    table.step_m_ = H / (kEntries - 1);
    table.colour_.resize(kEntries);
    std::vector<double> w(kEntries);
    for (int k = 0; k < kEntries; ++k) w[static_cast<std::size_t>(k)] = w1(k * table.step_m_);
    double half = 0.0;  // integral_0^H w1: 1/2 up to the quadrature's error, normalised out
    std::vector<double> cumulative(kEntries, 0.0);
    for (int k = 1; k < kEntries; ++k) {
      half += 0.5 * (w[static_cast<std::size_t>(k - 1)] + w[static_cast<std::size_t>(k)]) * table.step_m_;
      cumulative[static_cast<std::size_t>(k)] = half;
    }
    for (int k = 0; k < kEntries; ++k)
      table.colour_[static_cast<std::size_t>(k)] = 0.5 + 0.5 * cumulative[static_cast<std::size_t>(k)] / half;
    return table;
  }

  /// The depth (m) at which a plane surface gives the Shepard sum c: 0 for c <= 1/2 (a particle
  /// is never taken to lie beyond its own surface), H for c >= 1.
  double depth_m(double colour) const {
    if (!(colour > colour_.front())) return 0.0;
    if (!(colour < colour_.back())) return step_m_ * (kEntries - 1);
    const auto above = std::upper_bound(colour_.begin(), colour_.end(), colour);
    const auto k = static_cast<std::size_t>(above - colour_.begin());
    const double c0 = colour_[k - 1], c1 = colour_[k];
    return step_m_ * (static_cast<double>(k - 1) + (colour - c0) / (c1 - c0));
  }

 private:
  static constexpr int kEntries = 401;
  double step_m_ = 0.0;
  std::vector<double> colour_;  ///< c(d) at d = k step_m_, increasing
};

}  // namespace sph
