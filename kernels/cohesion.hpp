#pragma once
/// @file cohesion.hpp
/// @brief TartakovskyMeakinCohesion: the pairwise cohesion force of Tartakovsky & Meakin (2005,
/// Phys. Rev. E 72, 026301) between two fluid particles, with its strength s derived from sigma.
///   F_ij = s cos(U r_ij / h_c) x_ij / r_ij   for r_ij <= h_c (0 beyond),  U = 3 pi / 2
/// F_ij is the force (N; N/m in 2D) on i from j, x_ij = x_i - x_j. Sign convention: F(r) > 0
/// pushes i away from j. With s > 0 the pair repels below h_c / 3 and attracts from h_c / 3 to
/// h_c; its potential phi(r) = integral_r^h_c F dr' = -(s h_c / U) (1 + sin(U r / h_c)) is <= 0.
///
/// s from sigma (mean field: particles at the number density n, uncorrelated). Two half-spaces
/// z < 0 and z > 0 in contact interact with the energy per unit area
///   E = n^2 integral_0^inf z Phi(z) dz,   Phi(z) = phi integrated over a plane at distance z
/// (of the pairs z apart along the normal, a fraction z per unit depth straddles the cut). Separating them makes two
/// surfaces, 2 sigma = -E. Over the half-space about one particle (z = r cos theta), then by
/// parts with phi' = -F:
///   2D: sigma = -n^2 integral_0^h_c r^2 phi dr       = -(n^2 / 3) integral_0^h_c r^3 F dr
///   3D: sigma = -(pi/2) n^2 integral_0^h_c r^3 phi dr = -(pi/8) n^2 integral_0^h_c r^4 F dr
/// and, with u = U r / h_c, integral_0^h_c r^k cos(U r / h_c) dr = (h_c / U)^(k+1) I_k,
/// I_k = integral_0^U u^k cos u du in closed form (sin U = -1, cos U = 0). The same mean field
/// gives the force's share of the bulk pressure, its virial (< 0 with s > 0: a tension),
///   p_c = (n^2 / (2 D)) integral F(r) r d^D r = (pi n^2 / 2) integral r^2 F dr (2D), (2 pi n^2 / 3) integral r^3 F dr (3D).
/// In a drop at rest the equation of state's pressure balances it, p_eos + p_c = (D - 1) sigma / R, in
/// the mean field; why the particles' inner stress is not that uniform: bench/results/surface_tension.md.
#include <cmath>
#include <numbers>

namespace sph::kernels {

template <int D>
struct TartakovskyMeakinCohesion {
  static constexpr bool enabled = true;
  static constexpr double kU = 1.5 * std::numbers::pi;

  double strength_N;  ///< s (N per pair; N/m in 2D)
  double range_m;     ///< h_c

  /// integral_0^U u^k cos u du, k = 2, 3, 4.
  static double cosMoment(int k) {
    const double U = kU;
    if (k == 2) return -U * U + 2.0;
    if (k == 3) return -U * U * U + 6.0 * U + 6.0;
    return -U * U * U * U + 12.0 * U * U - 24.0;
  }
  /// integral_0^h_c r^k F(r) dr for s = 1, h_c = 1.
  static double forceMoment(int k) { return cosMoment(k) / std::pow(kU, k + 1); }

  /// c_D of sigma = c_D s n^2 h_c^(D+2).
  static double sigmaCoefficient() {
    return D == 2 ? -forceMoment(3) / 3.0 : -std::numbers::pi / 8.0 * forceMoment(4);
  }

  /// The force calibrated to sigma_Nm at the number density n_m (1/m^D) with range h_c.
  static TartakovskyMeakinCohesion forSurfaceTension(double sigma_Nm, double n_m, double range_m) {
    return {sigma_Nm / (sigmaCoefficient() * n_m * n_m * std::pow(range_m, D + 2)), range_m};
  }

  /// The bulk virial p_c (Pa) of this force at the number density n_m (mean field).
  double bulkVirial_Pa(double n_m) const {
    const double moment = D == 2 ? std::numbers::pi / 2.0 * forceMoment(2) : 2.0 * std::numbers::pi / 3.0 * forceMoment(3);
    return moment * strength_N * n_m * n_m * std::pow(range_m, D + 1);
  }

  /// F(r) / r: F_ij = forceOverR(r_ij) x_ij (0 beyond h_c).
  double forceOverR(double r) const {
    if (!(r < range_m)) return 0.0;
    return strength_N * std::cos(kU * r / range_m) / r;
  }
};

}  // namespace sph::kernels
