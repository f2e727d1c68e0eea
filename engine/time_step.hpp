#pragma once
/// @file time_step.hpp
/// @brief Stability limits of the explicit step (Morris et al. 1997; Monaghan 1992):
///   dt <= min( 0.25 h / (c0 + v_max), 0.125 h^2 / nu, 0.25 sqrt(h / a_max) )
#include <limits>
#include <string>

#include "engine/particle_store.hpp"
#include "engine/settings.hpp"

namespace sph {

struct StepLimits {
  double cfl_s = std::numeric_limits<double>::infinity();      ///< acoustic: 0.25 h/(c0+v_max)
  double viscous_s = std::numeric_limits<double>::infinity();  ///< 0.125 h^2/nu
  double force_s = std::numeric_limits<double>::infinity();    ///< 0.25 sqrt(h/a_max)

  double min() const;
  /// "cfl", "viscous" or "force": the limit that binds.
  const char* binding() const;
  /// One line: all three limits, with the binding one marked.
  std::string describe() const;
};

/// Limits for the current fluid state (v_max from v, a_max from dvdt).
template <int D>
StepLimits stepLimits(const ParticleStore<D>& s, const Settings& settings);

}  // namespace sph
