#pragma once
/// @file time_step.hpp
/// @brief Stability limits of the explicit step (Morris et al. 1997; Monaghan 1992):
///   dt <= min( 0.25 h / (c0 + v_max), 0.125 h^2 / nu, 0.25 sqrt(h / a_max) )
/// and with an Oldroyd-B polymer (eta_p, lambda) also
///   dt <= 0.25 h / c_e, c_e = sqrt(eta_p / (rho0 lambda))   (the elastic shear wave), and
///   dt <= lambda / 2                                          (the stress's relaxation).
/// Why both: the polymer stress and the velocity form a damped wave system whose modes of wave
/// number k have rates with product nu_0 k^2 / lambda and sum nu_s k^2 + 1/lambda. For
/// lambda > h^2 / nu_p the fast modes are waves at c_e; below it, one mode relaxes at 1/lambda.
/// (nu here is the solvent's: the polymer's viscous limit 0.125 h^2/nu_p is implied by the two.)
/// With surface tension sigma also the capillary wave's limit (Brackbill, Kothe & Zemach 1992;
/// Morris 2000, eq. 33), dt <= 0.25 sqrt(rho0 h^3 / (2 pi sigma)).
#include <limits>
#include <string>

#include "engine/communicator.hpp"
#include "engine/particle_store.hpp"
#include "engine/settings.hpp"

namespace sph {

struct StepLimits {
  double cfl_s = std::numeric_limits<double>::infinity();      ///< acoustic: 0.25 h/(c0+v_max)
  double viscous_s = std::numeric_limits<double>::infinity();  ///< 0.125 h^2/nu
  double force_s = std::numeric_limits<double>::infinity();    ///< 0.25 sqrt(h/a_max)
  double elastic_s = std::numeric_limits<double>::infinity();  ///< 0.25 h/c_e (polymer only)
  double relaxation_s = std::numeric_limits<double>::infinity(); ///< lambda/2 (polymer only)
  double capillary_s = std::numeric_limits<double>::infinity();  ///< 0.25 sqrt(rho0 h^3/(2 pi sigma)) (surface tension only)

  double min() const;
  /// "cfl", "viscous", "force", "elastic", "relaxation" or "capillary": the limit that binds.
  const char* binding() const;
  /// One line: all the limits (the polymer's only with a polymer, the capillary one only with
  /// surface tension), with the binding one marked.
  std::string describe() const;
};

/// c_e = sqrt(eta_p / (rho0 lambda)) (m/s), the polymer's elastic shear-wave speed.
double elasticWaveSpeed(const PhysicsSettings& ph);

/// The binding limit's rule with the values and keys it is made of, e.g. for the capillary one
/// "dt <= 0.25 sqrt(rho0 h^3 / (2 pi sigma)) with physics.density = 1000 kg/m^3, h = 8e-05 m,
/// physics.surface_tension = 7 N/m": what a user changes to move it.
std::string bindingRule(const StepLimits& lim, const Settings& settings);

/// Limits for the current fluid state (v_max from v, a_max from dvdt).
template <int D>
StepLimits stepLimits(const ParticleStore<D>& s, const Settings& settings, const Communicator& comm = {});

}  // namespace sph
