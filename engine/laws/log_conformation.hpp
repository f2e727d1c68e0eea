#pragma once
/// @file log_conformation.hpp
/// @brief LogConformationLaw: the Oldroyd-B fluid of oldroyd_b.hpp (solvent eta_s, polymer eta_p,
/// relaxation time lambda) with the polymer carried as the log-conformation Psi = log c, where
/// c = I + (lambda / eta_p) tau_p is the conformation tensor (Fattal & Kupferman 2004, 2005):
///   d Psi / dt = (Omega Psi - Psi Omega) + 2 B + (1 / lambda) (exp(-Psi) - I)
///   tau = eta_s (L + L^T) + (eta_p / lambda) (exp(Psi) - I)
/// L_ab = d v_a / d x_b is split in the eigenbasis of c (c = R diag(l_k) R^T, l_k = exp(psi_k),
/// the psi_k and R being Psi's eigenvalues and eigenvectors; M = R^T L R):
///   B = R diag(M_11 .. M_DD) R^T,  Omega = R w R^T,  w_kl = (l_l M_kl + l_k M_lk) / (l_l - l_k) (k != l).
/// Why: c = exp(Psi) is positive definite for any Psi the integrator makes, so the conformation
/// cannot be lost as the plain form's can at high Weissenberg number, and the exponential growth
/// of c in strong extension is linear growth of Psi, which an explicit step follows. The equation
/// is the plain form's for every c, not an approximation of it (test_log_conformation.cpp checks
/// the rate against d/dt log c with the upper-convected Maxwell rate of c).
/// The commutator is formed in the eigenbasis, where its (k, l) entry w_kl (psi_l - psi_k) is
///   x coth(x) (M_kl + M_lk) + x (M_kl - M_lk),  x = (psi_l - psi_k) / 2,
/// the same value for distinct eigenvalues, and at equal ones its limit M_kl + M_lk. Taking
/// w_kl = 0 there instead would drop that part of the strain: from rest (c = I, where every run
/// starts) a simple shear would never load the polymer.
/// At wall particles as the plain form (wall_stress.hpp): the wall's Psi evolves from its
/// one-sided gradient; a wall particle without a trusted gradient has Psi = 0, rate 0 and tau = 0.
/// Writes tau, Psi's rate (and at such walls Psi and its copy) of the particle it is given.
#include <Eigen/Eigenvalues>

#include <cmath>
#include <vector>

#include "engine/fields.hpp"
#include "engine/particle_store.hpp"
#include "engine/settings.hpp"

namespace sph {

/// G = eta_p / lambda (Pa), with which tau_p = G (c - I); 0 for a Newtonian fluid.
inline double polymerModulus(const PhysicsSettings& ph) {
  return ph.polymerViscosity_Pas > 0.0 ? ph.polymerViscosity_Pas / ph.relaxationTime_s : 0.0;
}

/// Psi's eigenvectors and eigenvalues (ascending). In 2D the closed form (Eigen's computeDirect,
/// 74 ns against 106 ns, as accurate); in 3D the iterative solver (358 ns against 151 ns): the 3x3
/// closed form's eigenvectors are orthogonal only to 1e-7 where two eigenvalues are equal, as in
/// any axisymmetric stretch, against 1e-15.
template <int D>
Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> eigenOfLogConformation(const Eigen::Matrix<double, D, D>& Psi) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> eig;
  if constexpr (D == 2) eig.computeDirect(Psi);
  else eig.compute(Psi);
  return eig;
}

/// tau_p = G (exp(Psi) - I) from Psi's eigenvectors R and eigenvalues psi: G R diag(e^psi_k - 1) R^T
/// (expm1: no cancellation near Psi = 0, where tau_p is small).
template <int D>
Eigen::Matrix<double, D, D> polymerStressOfEigen(const Eigen::Matrix<double, D, D>& R,
                                                 const Eigen::Matrix<double, D, 1>& psi, double modulus_Pa) {
  Eigen::Matrix<double, D, 1> stretch;
  for (int k = 0; k < D; ++k) stretch(k) = modulus_Pa * std::expm1(psi(k));
  return R * stretch.asDiagonal() * R.transpose();
}

/// The same from Psi itself, for code without a decomposition at hand (the VTU writer).
template <int D>
Eigen::Matrix<double, D, D> polymerStressOfLogConformation(const Eigen::Matrix<double, D, D>& Psi, double modulus_Pa) {
  const auto eig = eigenOfLogConformation<D>(Psi);
  return polymerStressOfEigen<D>(eig.eigenvectors(), eig.eigenvalues(), modulus_Pa);
}

/// As kStressFormStableWeissenberg (oldroyd_b.hpp), for this form.
inline constexpr double kLogConformationStableWeissenberg = 1.0;

struct LogConformationLaw {
  double solventViscosity_Pas;  ///< eta_s
  double polymerViscosity_Pas;  ///< eta_p
  double relaxationTime_s;      ///< lambda

  /// The fields it writes (a rate brings its evolved field and the predicted copy).
  static std::vector<Field> writes() { return {Field::Stress, Field::LogConformationRate}; }

  template <int D>
  void apply(ParticleStore<D>& s, Eigen::Index i, const Eigen::Matrix<double, D, D>& L) const {
    using Mat = Eigen::Matrix<double, D, D>;
    const auto eig = eigenOfLogConformation<D>(symmetricAt<D>(s.psiPred(), i));
    const Mat& R = eig.eigenvectors();
    const auto& psi = eig.eigenvalues();
    const Mat M = R.transpose() * L * R;
    const double inverseLambda = 1.0 / relaxationTime_s;
    Mat rateInEigenbasis;
    for (int k = 0; k < D; ++k) {
      rateInEigenbasis(k, k) = 2.0 * M(k, k) + inverseLambda * std::expm1(-psi(k));
      for (int l = k + 1; l < D; ++l) {
        const double x = 0.5 * (psi(l) - psi(k));
        const double xCothX = x == 0.0 ? 1.0 : x / std::tanh(x);
        rateInEigenbasis(k, l) = rateInEigenbasis(l, k) = xCothX * (M(k, l) + M(l, k)) + x * (M(k, l) - M(l, k));
      }
    }
    const Mat rate = R * rateInEigenbasis * R.transpose();
    const Mat tauP = polymerStressOfEigen<D>(R, psi, polymerViscosity_Pas * inverseLambda);
    const Mat strain = L + L.transpose();  // L + L^T
    auto dpsi = s.dpsidt();
    auto tau = s.tau();
    for (int a = 0; a < D; ++a)
      for (int b = a; b < D; ++b) {
        const int k = symIndex<D>(a, b);
        dpsi[k][i] = rate(a, b);
        tau[k][i] = solventViscosity_Pas * strain(a, b) + tauP(a, b);
      }
  }

  /// A wall particle with no trusted gradient: no stress, and none building up (c = I).
  template <int D>
  void applyWithoutGradient(ParticleStore<D>& s, Eigen::Index w) const {
    for (int k = 0; k < ParticleStore<D>::kStressComponents; ++k) {
      s.psi()[k][w] = 0.0;
      s.psiPred()[k][w] = 0.0;
      s.dpsidt()[k][w] = 0.0;
      s.tau()[k][w] = 0.0;
    }
  }
};

}  // namespace sph
