#pragma once
/// @file oldroyd_b.hpp
/// @brief OldroydBLaw: a solvent of viscosity eta_s with a polymer of viscosity eta_p and
/// relaxation time lambda (the seed's eq. 7 with theta tau_p; physics notes section 2). The polymer
/// stress tau_p is an evolved field (fields.hpp), advanced by the integrator from the upper-convected
/// Maxwell rate this law writes:
///   d tau_p / dt = L tau_p + tau_p L^T - tau_p / lambda + (eta_p / lambda) (L + L^T)
///   tau = eta_s (L + L^T) + tau_p        (the extra stress the momentum equation sees)
/// L_ab = d v_a / d x_b from the velocity-gradient pass; tau_p is the predicted copy the passes see.
/// At wall particles (wall_stress.hpp) the law gets the wall's one-sided renormalised gradient, so
/// the wall's tau_p evolves by the same equation, as its solvent stress follows the same law. A wall
/// particle without a trusted gradient (no fluid near, or too little at a contact line) carries no
/// stress at all: tau_p = 0 and rate 0, which it keeps until fluid comes back (so the wall
/// activity's visits give the full pass's values: wall_activity.hpp).
/// Writes tau, tau_p's rate (and at such walls tau_p and its copy) of the particle it is given.
#include <Eigen/Core>

#include <vector>

#include "engine/fields.hpp"
#include "engine/particle_store.hpp"

namespace sph {

/// The largest Weissenberg number (lambda over the case's reference time) up to which the stability
/// map's planar visco-elastic drop ran to its end at every Wi it tried with this form
/// (log_conformation.hpp has the other form's)
/// (bench/results/stability_weissenberg.md); above it `sph` warns.
inline constexpr double kStressFormStableWeissenberg = 0.1;

struct OldroydBLaw {
  double solventViscosity_Pas;  ///< eta_s
  double polymerViscosity_Pas;  ///< eta_p
  double relaxationTime_s;      ///< lambda

  /// The fields it writes (a rate brings its evolved field and the predicted copy).
  static std::vector<Field> writes() { return {Field::Stress, Field::PolymerStressRate}; }

  template <int D>
  void apply(ParticleStore<D>& s, Eigen::Index i, const Eigen::Matrix<double, D, D>& L) const {
    using Mat = Eigen::Matrix<double, D, D>;
    const Mat T = symmetricAt<D>(s.tauPPred(), i);
    const double inverseLambda = 1.0 / relaxationTime_s;
    const Mat strain = L + L.transpose();  // L + L^T
    const Mat rate = L * T + T * L.transpose() - inverseLambda * T + (polymerViscosity_Pas * inverseLambda) * strain;
    auto dtauP = s.dtauPdt();
    auto tau = s.tau();
    for (int a = 0; a < D; ++a)
      for (int b = a; b < D; ++b) {
        const int k = symIndex<D>(a, b);
        dtauP[k][i] = rate(a, b);
        tau[k][i] = solventViscosity_Pas * strain(a, b) + T(a, b);
      }
  }

  /// A wall particle with no trusted gradient: no stress, and none building up.
  template <int D>
  void applyWithoutGradient(ParticleStore<D>& s, Eigen::Index w) const {
    for (int k = 0; k < ParticleStore<D>::kStressComponents; ++k) {
      s.tauP()[k][w] = 0.0;
      s.tauPPred()[k][w] = 0.0;
      s.dtauPdt()[k][w] = 0.0;
      s.tau()[k][w] = 0.0;
    }
  }
};

}  // namespace sph
