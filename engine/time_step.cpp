#include "engine/time_step.hpp"

#include "engine/reduction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace sph {

double StepLimits::min() const { return std::min({cfl_s, viscous_s, force_s, elastic_s, relaxation_s, capillary_s}); }

const char* StepLimits::binding() const {
  const double m = min();
  if (m == viscous_s) return "viscous";
  if (m == force_s) return "force";
  if (m == elastic_s) return "elastic";
  if (m == relaxation_s) return "relaxation";
  if (m == capillary_s) return "capillary";
  return "cfl";
}

std::string StepLimits::describe() const {
  char buf[360];
  char polymer[120] = "";
  char capillary[60] = "";
  if (std::isfinite(elastic_s) || std::isfinite(relaxation_s))
    std::snprintf(polymer, sizeof polymer, ", elastic %.3g s, relaxation %.3g s", elastic_s, relaxation_s);
  if (std::isfinite(capillary_s)) std::snprintf(capillary, sizeof capillary, ", capillary %.3g s", capillary_s);
  std::snprintf(buf, sizeof buf, "cfl %.3g s, viscous %.3g s, force %.3g s%s%s (binding: %s)", cfl_s,
                viscous_s, force_s, polymer, capillary, binding());
  return buf;
}

double elasticWaveSpeed(const PhysicsSettings& ph) {
  return std::sqrt(ph.polymerViscosity_Pas / (ph.density_kgm3 * ph.relaxationTime_s));
}

template <int D>
StepLimits stepLimits(const ParticleStore<D>& s, const Settings& settings) {
  const double h = settings.numerics.smoothingRatio * settings.numerics.spacing_m;
  const double v2max = reduceOver(s.fluid(), LargestNorm2<D>{s.v()}).value;
  const double a2max = reduceOver(s.fluid(), LargestNorm2<D>{s.dvdt()}).value;
  StepLimits lim;
  lim.cfl_s = 0.25 * h / (settings.physics.soundSpeed_ms + std::sqrt(v2max));
  const double nu = settings.physics.viscosity_Pas / settings.physics.density_kgm3;
  if (nu > 0.0) lim.viscous_s = 0.125 * h * h / nu;
  if (a2max > 0.0) lim.force_s = 0.25 * std::sqrt(h / std::sqrt(a2max));
  const PhysicsSettings& ph = settings.physics;
  if (ph.polymerViscosity_Pas > 0.0 && ph.relaxationTime_s > 0.0) {
    lim.elastic_s = 0.25 * h / elasticWaveSpeed(ph);
    lim.relaxation_s = 0.5 * ph.relaxationTime_s;
  }
  if (ph.surfaceTension_Nm > 0.0)
    lim.capillary_s = 0.25 * std::sqrt(ph.density_kgm3 * h * h * h / (2.0 * std::numbers::pi * ph.surfaceTension_Nm));
  return lim;
}

template StepLimits stepLimits<2>(const ParticleStore<2>&, const Settings&);
template StepLimits stepLimits<3>(const ParticleStore<3>&, const Settings&);

}  // namespace sph
