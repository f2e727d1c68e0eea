#pragma once
/// @file artificial_stress.hpp
/// @brief artificialStressPass: Monaghan's artificial stress against the tensile instability
/// (Monaghan 2000; Gray, Monaghan & Swift 2001), for numerics.artificial_stress = epsilon > 0.
///
/// Why: where the total stress sigma = -p I + tau is tensile along some direction (a stretched
/// polymer's tau_xx above the pressure, or a negative pressure), SPH particles clump along it and
/// the arrangement breaks up (on the Oldroyd-B channel near the walls, at t = 1.6-2.5 s, particles
/// then cross the wall). Each particle gets a repulsive stress against the tensile part of its own:
///   R'_aa = -epsilon sigma'_aa / rho^2 where sigma'_aa > 0, else 0,
/// in the principal frame of sigma, rotated back (R = Q R' Q^T). The hydro sweep adds
///   m_j (R_i + R_j) f_ij^n . grad_i W_ij,  f_ij = W(r_ij) / W(dx), n = 4
/// to the momentum pair term (pair_force.hpp): a force that grows as particles come closer than
/// dx and is negligible at the kernel's edge. Compressive states (sigma'_aa <= 0) get none.
/// Fluid particles, and the boundary particles this step's wall passes visit (wall_activity.hpp:
/// a boundary particle far from fluid has p = 0 and tau = 0, so R = 0 there already).
/// Reads p, rhoPred, tau; writes the artificial stress R (fluid range, visited boundary).
#include <Eigen/Eigenvalues>

#include <cmath>

#include "engine/parallel.hpp"
#include "engine/particle_store.hpp"
#include "engine/passes/wall_activity.hpp"

namespace sph {

/// f_ij^n = (W(r) / W(dx))^4, the artificial stress's pair weight.
template <class Kernel>
struct ArtificialStressWeight {
  static constexpr bool enabled = true;
  Kernel kernel;
  double inverseWdx;  ///< 1 / W(dx)
  ArtificialStressWeight(const Kernel& k, double spacing_m) : kernel(k), inverseWdx(1.0 / k.W(spacing_m)) {}
  double operator()(double r) const {
    const double f = kernel.W(r) * inverseWdx;
    const double f2 = f * f;
    return f2 * f2;
  }
};

template <int D>
inline void artificialStressOf(ParticleStore<D>& s, Eigen::Index i, double epsilon) {
  using Mat = Eigen::Matrix<double, D, D>;
  const Mat sigma = symmetricAt<D>(s.tau(), i) - s.p()[i] * Mat::Identity();
  Eigen::SelfAdjointEigenSolver<Mat> eig;
  eig.computeDirect(sigma);
  const double rho = s.rhoPred()[i];
  Eigen::Matrix<double, D, 1> principal;
  for (int a = 0; a < D; ++a) principal(a) = eig.eigenvalues()(a) > 0.0 ? -epsilon * eig.eigenvalues()(a) / (rho * rho) : 0.0;
  const Mat R = eig.eigenvectors() * principal.asDiagonal() * eig.eigenvectors().transpose();
  auto out = s.template column<Field::ArtificialStress>();
  for (int a = 0; a < D; ++a)
    for (int b = a; b < D; ++b) out[symIndex<D>(a, b)][i] = R(a, b);
}

template <int D>
void artificialStressPass(ParticleStore<D>& s, const WallActivity<D>& visits, double epsilon) {
  const Eigen::Index n = s.nFluid;  // the halo too: R is its own (exchanged) stress's
#pragma omp parallel for schedule(static) if (n >= kMinParallelStreaming)
  for (Eigen::Index i = 0; i < n; ++i) artificialStressOf(s, i, epsilon);
  const auto boundary = visits.boundary();
  for (const auto b : boundary) artificialStressOf(s, s.wallBegin() + b, epsilon);
}

}  // namespace sph
