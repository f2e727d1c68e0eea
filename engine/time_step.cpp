#include "engine/time_step.hpp"

#include "engine/reduction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sph {

double StepLimits::min() const { return std::min({cfl_s, viscous_s, force_s}); }

const char* StepLimits::binding() const {
  const double m = min();
  if (m == viscous_s) return "viscous";
  if (m == force_s) return "force";
  return "cfl";
}

std::string StepLimits::describe() const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "cfl %.3g s, viscous %.3g s, force %.3g s (binding: %s)", cfl_s,
                viscous_s, force_s, binding());
  return buf;
}

namespace {

/// The largest |v|^2 and |a|^2 of the fluid.
template <int D>
struct Largest {
  const ParticleStore<D>* s;
  double v2 = 0.0, a2 = 0.0;
  static constexpr bool kOrderIndependent = true;
  void add(Eigen::Index i) {
    double vi2 = 0.0, ai2 = 0.0;
    for (int d = 0; d < D; ++d) {
      vi2 += s->v()[d][i] * s->v()[d][i];
      ai2 += s->dvdt()[d][i] * s->dvdt()[d][i];
    }
    v2 = std::max(v2, vi2);
    a2 = std::max(a2, ai2);
  }
  void merge(const Largest& o) {
    v2 = std::max(v2, o.v2);
    a2 = std::max(a2, o.a2);
  }
};

}  // namespace

template <int D>
StepLimits stepLimits(const ParticleStore<D>& s, const Settings& settings) {
  const double h = settings.numerics.smoothingRatio * settings.numerics.spacing_m;
  const Largest<D> largest = reduceOver(s.fluid(), Largest<D>{&s});
  const double v2max = largest.v2, a2max = largest.a2;
  StepLimits lim;
  lim.cfl_s = 0.25 * h / (settings.physics.soundSpeed_ms + std::sqrt(v2max));
  const double nu = settings.physics.viscosity_Pas / settings.physics.density_kgm3;
  if (nu > 0.0) lim.viscous_s = 0.125 * h * h / nu;
  if (a2max > 0.0) lim.force_s = 0.25 * std::sqrt(h / std::sqrt(a2max));
  return lim;
}

template StepLimits stepLimits<2>(const ParticleStore<2>&, const Settings&);
template StepLimits stepLimits<3>(const ParticleStore<3>&, const Settings&);

}  // namespace sph
