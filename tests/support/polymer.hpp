#pragma once
// The set-up the Oldroyd-B law tests share (test_oldroyd_b.cpp, test_log_conformation.cpp): the
// Waters & King fluid, a fluid and a wall particle carrying either form's fields, simple shear and
// its start-up solution, and the leapfrog with a law between its half kicks as the step table has it.
#include <Eigen/Core>

#include <cmath>
#include <functional>
#include <utility>

#include "engine/integrator.hpp"
#include "engine/particle_store.hpp"

namespace sph::polymer_tests {

inline constexpr double kEtaS = 0.1, kEtaP = 1.0, kLambda = 5.0;  // the Waters & King case's (Pa s, s)

template <int D>
using Mat = Eigen::Matrix<double, D, D>;

/// One fluid particle (0) and one wall particle (1) with the fields of the given polymer form, at rest.
template <int D>
ParticleStore<D> twoParticles(bool logForm) {
  ParticleStore<D> s;
  s.resize(1, 1, 0);
  s.activate(Field::Stress);
  if (logForm)
    for (Field f : {Field::LogConformation, Field::LogConformationPred, Field::LogConformationRate}) s.activate(f);
  else
    for (Field f : {Field::PolymerStress, Field::PolymerStressPred, Field::PolymerStressRate}) s.activate(f);
  s.m().setOnes();
  s.rho().setOnes();
  s.rhoPred().setOnes();
  return s;
}

/// Simple shear v_x = rate y: L_xy = rate.
template <int D>
Mat<D> simpleShear(double rate_1s) {
  Mat<D> L = Mat<D>::Zero();
  L(0, 1) = rate_1s;
  return L;
}

/// tau_p(t) in start-up of simple shear from rest (UCM): tau_xy = eta_p g (1 - e^-t/l),
/// tau_xx = 2 eta_p l g^2 (1 - e^-t/l (1 + t/l)), the rest 0. Returns {tau_xy, tau_xx}.
inline std::pair<double, double> startUpShear(double rate_1s, double t_s) {
  const double e = std::exp(-t_s / kLambda);
  return {kEtaP * rate_1s * (1.0 - e), 2.0 * kEtaP * kLambda * rate_1s * rate_1s * (1.0 - e * (1.0 + t_s / kLambda))};
}

/// The leapfrog from the store's state to t_s in `steps` steps, with the law between its two half
/// kicks as the step table has it, at the velocity gradient L(t) of the force evaluation's time;
/// the wall particle (1) is given the same L, as wall_stress.hpp hands it its one-sided one.
template <int D, class Law>
void integrate(ParticleStore<D>& s, const Law& law, const std::function<Mat<D>(double)>& L, double t_s, int steps) {
  LeapfrogIntegrator<D> integrator;
  const double dt = t_s / steps;
  const auto forces = [&](double t) {
    law.apply(s, 0, L(t));
    law.apply(s, 1, L(t));
  };
  forces(0.0);
  for (int n = 0; n < steps; ++n) {
    integrator.kickDrift(s, dt);
    forces((n + 1) * dt);
    integrator.kick(s, dt);
  }
}

}  // namespace sph::polymer_tests
