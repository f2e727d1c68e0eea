#pragma once
/// @file velocity_gradient.hpp
/// @brief velocityGradientPass: the velocity gradient of each fluid particle (seed eq. 9, indices
/// made consistent; physics notes section 2), handed to the constitutive law (laws/), which turns it
/// into the deviatoric stress (seed eq. 8 for the Newtonian law):
///   k_i^ab = sum_j (m_j / rho_j) (v_j^a - v_i^a) dW_ij/dx_i^b,   law(i, L_i = k_i)
/// Wall and dummy particles take part with zero velocity (no-slip). Their own tau comes from
/// wallStressPass (wall_stress.hpp).
/// With Correct = std::true_type (numerics.gradient_correction) k_i is renormalised (Bonet & Lok
/// 1999): k_i L_i^-1, L_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij, exact for a linear field. Why:
/// on a lattice L is not I (cubic spline, h = 1.3 dx: 1.0105 I), so the plain gradient, and with
/// the momentum divergence the viscous force, comes out about 1% (2%) too strong. Where L is
/// nearly singular (a free-surface particle with few neighbours) the plain gradient is kept.
/// Reads x, vPred, m, rhoPred; writes what the law writes (tau for the Newtonian law; fluid range).
#include <Eigen/Dense>

#include <omp.h>

#include <array>
#include <type_traits>

#include "engine/cell_list.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/passes/pair_terms_sum.hpp"
#include "engine/laws/newtonian.hpp"
#include "engine/particle_store.hpp"

namespace sph {

/// Where a renormalisation matrix M = sum_j V_j (x_j - x_i) (x) grad_i W_ij (Bonet & Lok 1999) is
/// trusted: above a tenth of a half-space's determinant (2^-D; a full neighbourhood has M = I, a
/// flat wall's one-sided sum I/2). Below it the neighbours are too sparse to invert M.
template <int D>
inline constexpr double kMinRenormalisationDet = 0.1 / (1 << D);

/// One pair's terms of k_i (and of L_i with the correction), each as it is added, so that the
/// sums come out bit for bit the same whichever loop adds them (the visitor's, or the SIMD blocks').
template <int D, bool kCorrect>
struct GradientPairTerms {
  double k[D][D];  ///< (v_j^a - v_i^a) x_ij^b gradFactor m_j / rho_j
  double L[D][D];  ///< x_ij^a x_ij^b gradFactor m_j / rho_j (subtracted: x_j - x_i = -x_ij)
};
/// Without the correction L is not a field: it would cost the SIMD blocks a lane array each.
template <int D>
struct GradientPairTerms<D, false> {
  double k[D][D];
};

/// Particle i's sums: k_i, and L_i with the correction (added as the terms come, pair by pair).
template <int D, bool kCorrect>
struct GradientSums {
  double k[D][D] = {};
  double L[D][D] = {};
  void add(const GradientPairTerms<D, kCorrect>& t, const std::array<double, D>& /*x_ij*/) {
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) k[a][b] += t.k[a][b];
    if constexpr (kCorrect)
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) L[a][b] -= t.L[a][b];
  }
};

template <int D, bool kCorrect, class Kernel>
inline GradientPairTerms<D, kCorrect> gradientPairTerms(const ParticleStore<D>& s, Eigen::Index i, Eigen::Index j,
                                                        const std::array<double, D>& x_ij, double r,
                                                        const Kernel& kernel) {
  GradientPairTerms<D, kCorrect> t;
  const double f = kernel.gradFactor(r) * s.m()[j] / s.rhoPred()[j];
  for (int a = 0; a < D; ++a) {
    const double dv = s.vPred()[a][j] - s.vPred()[a][i];
    for (int b = 0; b < D; ++b) t.k[a][b] = dv * x_ij[b] * f;
  }
  if constexpr (kCorrect)
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) t.L[a][b] = x_ij[a] * x_ij[b] * f;
  return t;
}

/// `neighbours`: the step's NeighbourList (neighbour_list.hpp) or the CellList itself; both visit
/// the same pairs in the same order. Over the list the pair terms of each block are computed in
/// SIMD lanes, then added in order (pair_terms_sum.hpp). `rider`: another pass's sums over the
/// same pairs (terms(s, j, x_ij, r), Sums, keep(i, sums)), added in the same walk, or NoRider.
template <int D, class Neighbours, class Kernel, class Law, class Correct = std::false_type, class Rider = NoRider>
void velocityGradientPass(ParticleStore<D>& s, const Neighbours& neighbours, const Kernel& kernel,
                          const Law& law, Correct = {}, const Rider& rider = {}) {
  using Mat = Eigen::Matrix<double, D, D>;
  constexpr bool kCorrect = Correct::value;
  using Own = GradientSums<D, kCorrect>;
  const auto applyLaw = [&](Eigen::Index i, const Own& sums) {
    Mat L;  // the velocity gradient, L_ab = dv_a/dx_b
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) L(a, b) = sums.k[a][b];
    if constexpr (kCorrect) {
      Mat M;
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) M(a, b) = sums.L[a][b];
      if (M.determinant() > kMinRenormalisationDet<D>) L = (L * M.inverse()).eval();
    }
    law.apply(s, i, L);
  };
#pragma omp parallel
  {
    const auto [begin, end] = sweepRange(neighbours, s, omp_get_thread_num(), omp_get_num_threads());
    for (Eigen::Index i = begin; i < end; ++i) {
      if constexpr (std::is_same_v<Rider, NoRider>) {
        applyLaw(i, sumPairTerms<D, Own>(s, neighbours, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
          return gradientPairTerms<D, kCorrect>(s, i, j, x_ij, r, kernel);
        }));
      } else {
        const auto both = sumPairTerms<D, SumsWithRider<Own, typename Rider::Sums>>(
            s, neighbours, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
              return TermsWithRider{gradientPairTerms<D, kCorrect>(s, i, j, x_ij, r, kernel), rider.terms(s, j, x_ij, r)};
            });
        rider.keep(i, both.rider);
        applyLaw(i, both.own);
      }
    }
  }
}

}  // namespace sph
