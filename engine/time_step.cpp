#include "engine/time_step.hpp"

#include "engine/reduction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string_view>

#include <fmt/format.h>

namespace sph {

namespace {

// Each limit's coefficient, once: stepLimits computes with it and bindingRule prints it.
constexpr double kCflCoefficient = 0.25;        // dt <= 0.25 h / (c0 + v_max)
constexpr double kViscousCoefficient = 0.125;   // dt <= 0.125 h^2 / nu
constexpr double kForceCoefficient = 0.25;      // dt <= 0.25 sqrt(h / a_max)
constexpr double kElasticCoefficient = 0.25;    // dt <= 0.25 h / c_e
constexpr double kRelaxationFraction = 0.5;     // dt <= lambda / 2
constexpr double kCapillaryCoefficient = 0.25;  // dt <= 0.25 sqrt(rho0 h^3 / (2 pi sigma))

double smoothingLength_m(const Settings& st) { return st.numerics.smoothingRatio * st.numerics.spacing_m; }

}  // namespace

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

std::string bindingRule(const StepLimits& lim, const Settings& st) {
  const PhysicsSettings& ph = st.physics;
  const double h = smoothingLength_m(st);
  const std::string_view b = lim.binding();
  if (b == "viscous")
    return fmt::format("dt <= {} h^2 / nu with h = {:.4g} m, nu = physics.viscosity / physics.density = {:.4g} m^2/s",
                       kViscousCoefficient, h, ph.viscosity_Pas / ph.density_kgm3);
  if (b == "force") return fmt::format("dt <= {} sqrt(h / a_max) with h = {:.4g} m", kForceCoefficient, h);
  if (b == "elastic")
    return fmt::format("dt <= {} h / c_e with h = {:.4g} m, c_e = sqrt(physics.polymer_viscosity / "
                       "(physics.density physics.relaxation_time)) = {:.4g} m/s", kElasticCoefficient, h,
                       elasticWaveSpeed(ph));
  if (b == "relaxation")
    return fmt::format("dt <= {} lambda with lambda = physics.relaxation_time = {} s", kRelaxationFraction,
                       ph.relaxationTime_s);
  if (b == "capillary")
    return fmt::format("dt <= {} sqrt(rho0 h^3 / (2 pi sigma)) with physics.density = {} kg/m^3, h = {:.4g} m, "
                       "physics.surface_tension = {} N/m", kCapillaryCoefficient, ph.density_kgm3, h,
                       ph.surfaceTension_Nm);
  return fmt::format("dt <= {} h / (c0 + v_max) with h = {:.4g} m, physics.sound_speed = {} m/s", kCflCoefficient, h,
                     ph.soundSpeed_ms);
}

template <int D>
StepLimits stepLimits(const ParticleStore<D>& s, const Settings& settings, const Communicator& comm) {
  const double h = smoothingLength_m(settings);
  const double v2max = reduceGlobal(comm, s.owned(), LargestNorm2<D>{s.v()}).value;
  const double a2max = reduceGlobal(comm, s.owned(), LargestNorm2<D>{s.dvdt()}).value;
  StepLimits lim;
  lim.cfl_s = kCflCoefficient * h / (settings.physics.soundSpeed_ms + std::sqrt(v2max));
  const double nu = settings.physics.viscosity_Pas / settings.physics.density_kgm3;
  if (nu > 0.0) lim.viscous_s = kViscousCoefficient * h * h / nu;
  if (a2max > 0.0) lim.force_s = kForceCoefficient * std::sqrt(h / std::sqrt(a2max));
  const PhysicsSettings& ph = settings.physics;
  if (ph.polymerViscosity_Pas > 0.0 && ph.relaxationTime_s > 0.0) {
    lim.elastic_s = kElasticCoefficient * h / elasticWaveSpeed(ph);
    lim.relaxation_s = kRelaxationFraction * ph.relaxationTime_s;
  }
  if (ph.surfaceTension_Nm > 0.0)
    lim.capillary_s = kCapillaryCoefficient * std::sqrt(ph.density_kgm3 * h * h * h / (2.0 * std::numbers::pi * ph.surfaceTension_Nm));
  return lim;
}

template StepLimits stepLimits<2>(const ParticleStore<2>&, const Settings&, const Communicator&);
template StepLimits stepLimits<3>(const ParticleStore<3>&, const Settings&, const Communicator&);

}  // namespace sph
