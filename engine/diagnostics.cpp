#include "engine/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

template <int D>
FluidStats measureFluid(const ParticleStore<D>& s, const Settings& settings) {
  FluidStats st;
  st.fluidParticles = s.nFluid;
  const double dx = settings.numerics.spacing_m;
  if (s.nFluid == 0) return st;
  double xmin = std::numeric_limits<double>::max(), xmax = -xmin, zmin = xmin, zmax = -xmin;
  st.maxPressure_Pa = -std::numeric_limits<double>::max();
  st.minDensity = std::numeric_limits<double>::max();
  st.maxDensity = -st.minDensity;
  const bool energy = s.isActive(Field::Energy);
  for (Eigen::Index i = 0; i < s.nFluid; ++i) {
    xmin = std::min(xmin, s.x[0][i]);
    xmax = std::max(xmax, s.x[0][i]);
    zmin = std::min(zmin, s.x[D - 1][i]);
    zmax = std::max(zmax, s.x[D - 1][i]);
    st.maxPressure_Pa = std::max(st.maxPressure_Pa, s.p[i]);
    st.minDensity = std::min(st.minDensity, s.rho[i]);
    st.maxDensity = std::max(st.maxDensity, s.rho[i]);
    double v2 = 0.0, gx = 0.0;
    for (int d = 0; d < D; ++d) {
      v2 += s.v[d][i] * s.v[d][i];
      gx += settings.physics.gravity_ms2[d] * s.x[d][i];
      st.momentum[d] += s.m[i] * s.v[d][i];
    }
    st.maxSpeed_ms = std::max(st.maxSpeed_ms, std::sqrt(v2));
    st.kineticEnergy_J += 0.5 * s.m[i] * v2;
    st.potentialEnergy_J -= s.m[i] * gx;
    if (energy) st.internalEnergy_J += s.m[i] * s.e[i];
  }
  st.width_m = xmax - xmin + dx;
  st.height_m = zmax - zmin + dx;
  for (Eigen::Index w = s.wallBegin(); w < s.wallEnd(); ++w)
    st.maxWallPressure_Pa = std::max(st.maxWallPressure_Pa, s.p[w]);
  return st;
}

template <int D>
std::optional<HealthProblem> checkHealth(const ParticleStore<D>& s, double rho0, double maxDensityRatio) {
  HealthProblem problem;
  for (Eigen::Index i = 0; i < s.nFluid && problem.ids.size() < 10; ++i) {
    bool finite = std::isfinite(s.rho[i]) && std::isfinite(s.p[i]);
    for (int d = 0; d < D; ++d) finite = finite && std::isfinite(s.x[d][i]) && std::isfinite(s.v[d][i]);
    if (!finite) {
      if (problem.reason.empty()) problem.reason = "non-finite position, velocity, density or pressure";
      problem.ids.push_back(s.id[static_cast<std::size_t>(i)]);
    } else if (std::abs(s.rho[i] / rho0 - 1.0) > maxDensityRatio) {
      if (problem.reason.empty())
        problem.reason = "density " + std::to_string(s.rho[i]) + " kg/m^3 is more than " +
                         std::to_string(static_cast<int>(maxDensityRatio * 100)) + "% from rho0";
      problem.ids.push_back(s.id[static_cast<std::size_t>(i)]);
    }
  }
  if (problem.ids.empty()) return std::nullopt;
  return problem;
}

template FluidStats measureFluid<2>(const ParticleStore<2>&, const Settings&);
template FluidStats measureFluid<3>(const ParticleStore<3>&, const Settings&);
template std::optional<HealthProblem> checkHealth<2>(const ParticleStore<2>&, double, double);
template std::optional<HealthProblem> checkHealth<3>(const ParticleStore<3>&, double, double);

}  // namespace sph
