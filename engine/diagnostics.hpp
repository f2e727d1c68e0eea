#pragma once
/// @file diagnostics.hpp
/// @brief Scalar observables of the fluid (for timeseries.csv) and a cheap health check.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/particle_store.hpp"
#include "engine/settings.hpp"

namespace sph {

struct FluidStats {
  double width_m = 0;            ///< span of fluid centres along x, plus one spacing
  double height_m = 0;           ///< span along the last axis (y in 2D, z in 3D), plus one spacing
  double maxPressure_Pa = 0;     ///< over fluid particles
  double maxWallPressure_Pa = 0; ///< over wall particles (0 without walls)
  double kineticEnergy_J = 0;    ///< sum 1/2 m v^2 (per metre of depth in 2D)
  double potentialEnergy_J = 0;  ///< sum -m g . x
  double internalEnergy_J = 0;   ///< sum m e (0 when the energy pass is off)
  double minDensity = 0, maxDensity = 0;
  double maxSpeed_ms = 0;
  std::array<double, 3> momentum = {0, 0, 0};  ///< sum m v
  std::int64_t fluidParticles = 0;
};

/// Serial sums, so the values do not depend on the thread count.
template <int D>
FluidStats measureFluid(const ParticleStore<D>& s, const Settings& settings);

/// Non-finite values or a density far from rho0 in the fluid: the run has blown up.
struct HealthProblem {
  std::string reason;
  std::vector<std::int64_t> ids;  ///< the first offending particles (at most 10)
};

/// @param maxDensityRatio  |rho/rho0 - 1| above this is a blow-up (weakly compressible flow
///                         stays within a few per cent).
template <int D>
std::optional<HealthProblem> checkHealth(const ParticleStore<D>& s, double rho0, double maxDensityRatio = 0.5);

}  // namespace sph
