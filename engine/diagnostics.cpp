#include "engine/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "engine/reduction.hpp"

namespace sph {

namespace {

/// measureFluid's sums and extremes over the fluid (in index order: the sums are floating point).
template <int D>
struct FluidSums {
  const ParticleStore<D>* s;
  const Settings* settings;
  bool energy;
  static constexpr bool kOrderIndependent = false;
  double xmin = std::numeric_limits<double>::max(), xmax = -xmin, zmin = xmin, zmax = -xmin;
  double maxPressure_Pa = -std::numeric_limits<double>::max();
  double minDensity = std::numeric_limits<double>::max(), maxDensity = -minDensity;
  double maxSpeed_ms = 0.0, kinetic_J = 0.0, potential_J = 0.0, internal_J = 0.0;
  std::array<double, 3> momentum{};

  void add(Eigen::Index i) {
    const auto x = s->x(), v = s->v();
    xmin = std::min(xmin, x[0][i]);
    xmax = std::max(xmax, x[0][i]);
    zmin = std::min(zmin, x[D - 1][i]);
    zmax = std::max(zmax, x[D - 1][i]);
    maxPressure_Pa = std::max(maxPressure_Pa, s->p()[i]);
    minDensity = std::min(minDensity, s->rho()[i]);
    maxDensity = std::max(maxDensity, s->rho()[i]);
    double v2 = 0.0, gx = 0.0;
    for (int d = 0; d < D; ++d) {
      v2 += v[d][i] * v[d][i];
      gx += settings->physics.gravity_ms2[d] * x[d][i];
      momentum[d] += s->m()[i] * v[d][i];
    }
    maxSpeed_ms = std::max(maxSpeed_ms, std::sqrt(v2));
    kinetic_J += 0.5 * s->m()[i] * v2;
    potential_J -= s->m()[i] * gx;
    if (energy) internal_J += s->m()[i] * s->e()[i];
  }
  void merge(const FluidSums& o) {
    xmin = std::min(xmin, o.xmin);
    xmax = std::max(xmax, o.xmax);
    zmin = std::min(zmin, o.zmin);
    zmax = std::max(zmax, o.zmax);
    maxPressure_Pa = std::max(maxPressure_Pa, o.maxPressure_Pa);
    minDensity = std::min(minDensity, o.minDensity);
    maxDensity = std::max(maxDensity, o.maxDensity);
    maxSpeed_ms = std::max(maxSpeed_ms, o.maxSpeed_ms);
    kinetic_J += o.kinetic_J;
    potential_J += o.potential_J;
    internal_J += o.internal_J;
    for (int d = 0; d < 3; ++d) momentum[d] += o.momentum[d];
  }
  void across(const Communicator& comm) {
    xmin = comm.min(xmin);
    xmax = comm.max(xmax);
    zmin = comm.min(zmin);
    zmax = comm.max(zmax);
    maxPressure_Pa = comm.max(maxPressure_Pa);
    minDensity = comm.min(minDensity);
    maxDensity = comm.max(maxDensity);
    maxSpeed_ms = comm.max(maxSpeed_ms);
    kinetic_J = comm.sum(kinetic_J);
    potential_J = comm.sum(potential_J);
    internal_J = comm.sum(internal_J);
    for (int d = 0; d < 3; ++d) momentum[d] = comm.sum(momentum[d]);
  }
};

/// The largest wall pressure.
template <int D>
struct LargestPressure {
  const ParticleStore<D>* s;
  double p_Pa = 0.0;
  static constexpr bool kOrderIndependent = true;
  void add(Eigen::Index i) { p_Pa = std::max(p_Pa, s->p()[i]); }
  void merge(const LargestPressure& o) { p_Pa = std::max(p_Pa, o.p_Pa); }
};

}  // namespace

template <int D>
FluidStats measureFluid(const ParticleStore<D>& s, const Settings& settings, const Communicator& comm) {
  FluidStats st;
  st.fluidParticles = comm.sum(static_cast<std::int64_t>(s.nOwned()));
  const double dx = settings.numerics.spacing_m;
  if (st.fluidParticles == 0) return st;
  const FluidSums<D> sums = reduceGlobal(comm, s.owned(), FluidSums<D>{&s, &settings, s.isActive(Field::Energy)});
  st.maxPressure_Pa = sums.maxPressure_Pa;
  st.minDensity = sums.minDensity;
  st.maxDensity = sums.maxDensity;
  for (int d = 0; d < D; ++d) st.momentum[d] = sums.momentum[d];
  st.maxSpeed_ms = sums.maxSpeed_ms;
  st.kineticEnergy_J = sums.kinetic_J;
  st.potentialEnergy_J = sums.potential_J;
  st.internalEnergy_J = sums.internal_J;
  st.width_m = sums.xmax - sums.xmin + dx;
  st.height_m = sums.zmax - sums.zmin + dx;
  st.maxWallPressure_Pa = reduceOver(s.walls(), LargestPressure<D>{&s}).p_Pa;
  const double rho0 = settings.physics.density_kgm3;
  st.maxDensityDeviation = std::max(std::abs(st.maxDensity / rho0 - 1.0), std::abs(st.minDensity / rho0 - 1.0));
  st.insideWalls = comm.sum(static_cast<std::int64_t>(particlesInsideWalls(s, settings).size()));
  return st;
}

namespace {

double dot3(const Vec3& a, const Vec3& b, int dim) {
  double r = 0.0;
  for (int d = 0; d < dim; ++d) r += a[d] * b[d];
  return r;
}

/// Is point p (first D components used) behind wall w's surface, within its extent?
bool behindWall(const WallSpec& w, const Vec3& p, int dim) {
  switch (w.shape) {
    case WallSpec::Shape::Segment: {
      Vec3 rel{}, edge{};
      for (int d = 0; d < dim; ++d) { rel[d] = p[d] - w.from[d]; edge[d] = w.to[d] - w.from[d]; }
      const double t = dot3(rel, edge, dim) / dot3(edge, edge, dim);
      return dot3(rel, w.normal, dim) < 0.0 && t >= 0.0 && t <= 1.0;
    }
    case WallSpec::Shape::Rectangle: {
      Vec3 rel{};
      for (int d = 0; d < dim; ++d) rel[d] = p[d] - w.origin[d];
      const double u = dot3(rel, w.edgeU, dim) / dot3(w.edgeU, w.edgeU, dim);
      const double v = dot3(rel, w.edgeV, dim) / dot3(w.edgeV, w.edgeV, dim);
      return dot3(rel, w.normal, dim) < 0.0 && u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0;
    }
    case WallSpec::Shape::Box: {
      for (int a = 0; a < dim; ++a) {
        bool withinOthers = true;
        for (int b = 0; b < dim; ++b)
          if (b != a && !(p[b] >= w.min[b] && p[b] <= w.max[b])) withinOthers = false;
        if (!withinOthers) continue;
        const bool minClosed = !(w.openFaces & (1u << (2 * a)));
        const bool maxClosed = !(w.openFaces & (1u << (2 * a + 1)));
        if ((minClosed && p[a] < w.min[a]) || (maxClosed && p[a] > w.max[a])) return true;
      }
      return false;
    }
  }
  return false;
}

template <int D>
std::string idList(const ParticleStore<D>& s, const std::vector<Eigen::Index>& indices) {
  std::string list;
  for (std::size_t k = 0; k < indices.size() && k < 10; ++k)
    list += fmt::format("{}{}", k ? ", " : "", s.id[static_cast<std::size_t>(indices[k])]);
  if (indices.size() > 10) list += fmt::format(", ... ({} in all)", indices.size());
  return list;
}

template <int D>
std::string where(const ParticleStore<D>& s, Eigen::Index i) {
  std::string pos = "(";
  for (int d = 0; d < D; ++d) pos += fmt::format("{}{:.4g}", d ? ", " : "", s.x()[d][i]);
  return pos + ") m";
}

}  // namespace

template <int D>
std::vector<Eigen::Index> particlesInsideWalls(const ParticleStore<D>& s, const Settings& settings) {
  std::vector<Eigen::Index> out;
  if (settings.walls.empty()) return out;
  for (Eigen::Index i = 0; i < s.nOwned(); ++i) {
    Vec3 p{};
    for (int d = 0; d < D; ++d) p[d] = s.x()[d][i];
    for (const WallSpec& w : settings.walls)
      if (behindWall(w, p, D)) {
        out.push_back(i);
        break;
      }
  }
  return out;
}

namespace {

/// The smallest distance from a fluid particle to any neighbour.
template <int D>
struct ClosestPair {
  const ParticleStore<D>* s;
  const CellList<D>* cells;
  double r = std::numeric_limits<double>::infinity();
  static constexpr bool kOrderIndependent = true;
  void add(Eigen::Index i) {
    cells->forEachNeighbor(*s, i, [&](Eigen::Index, const std::array<double, D>&, double rij) { r = std::min(r, rij); });
  }
  void merge(const ClosestPair& o) { r = std::min(r, o.r); }
};

}  // namespace

template <int D>
double minPairDistance(const ParticleStore<D>& s, const CellList<D>& cells) {
  return reduceOver(s.owned(), ClosestPair<D>{&s, &cells}).r;
}

namespace {

/// The closest fluid-fluid pair (the first in index order among equals, for any thread count) and
/// the fluid particles with a fluid neighbour closer than `below_m`, in index order.
template <int D>
struct ClosestFluidPair {
  const ParticleStore<D>* s;
  const CellList<D>* cells;
  double below_m;
  double r = std::numeric_limits<double>::infinity();
  Eigen::Index i = -1, j = -1;
  std::vector<Eigen::Index> close;
  // Parts are merged in thread order over a static schedule: ties and `close` keep index order.
  static constexpr bool kOrderIndependent = true;
  void add(Eigen::Index a) {
    bool isClose = false;
    cells->forEachFluidNeighbor(*s, a, [&](Eigen::Index b, const std::array<double, D>&, double rab) {
      if (rab < r) { r = rab; i = a; j = b; }
      isClose = isClose || rab < below_m;
    });
    if (isClose) close.push_back(a);
  }
  void merge(const ClosestFluidPair& o) {
    if (o.r < r) { r = o.r; i = o.i; j = o.j; }
    close.insert(close.end(), o.close.begin(), o.close.end());
  }
};

}  // namespace

template <int D>
std::optional<HealthProblem> checkClustering(const ParticleStore<D>& s, const Settings& settings,
                                             const CellList<D>& cells) {
  const double dx = settings.numerics.spacing_m;
  const ClosestFluidPair<D> pair =
      reduceOver(s.owned(), ClosestFluidPair<D>{&s, &cells, kClusteringPairDistance_dx * dx});
  if (pair.close.empty()) return std::nullopt;
  HealthProblem pb;
  pb.failure = HealthFailure::Clustering;
  pb.indices = pair.close;
  for (Eigen::Index i : pb.indices) pb.ids.push_back(s.id[static_cast<std::size_t>(i)]);
  pb.what = fmt::format("fluid particles id {} at {} and id {} at {} are {:.3g} dx apart, closer than {} dx "
                        "(particle clustering); {} fluid particle(s) have a fluid neighbour that close (ids {})",
                        s.id[static_cast<std::size_t>(pair.i)], where(s, pair.i), s.id[static_cast<std::size_t>(pair.j)],
                        where(s, pair.j), pair.r / dx, kClusteringPairDistance_dx, pb.indices.size(),
                        idList(s, pb.indices));
  return pb;
}

template <int D>
std::optional<HealthProblem> checkHealth(const ParticleStore<D>& s, const Settings& settings, double dt_s,
                                         double firstStep_s) {
  HealthProblem pb;
  const Eigen::Index n = s.nOwned();
  auto report = [&](HealthFailure f, std::vector<Eigen::Index> indices, std::string what) {
    pb.failure = f;
    pb.indices = std::move(indices);
    for (Eigen::Index i : pb.indices) pb.ids.push_back(s.id[static_cast<std::size_t>(i)]);
    pb.what = std::move(what);
    return std::optional<HealthProblem>(std::move(pb));
  };

  std::vector<Eigen::Index> bad;
  std::string field;
  // Every allocated field of the table (fields.hpp), named as in sph info and the VTU.
  for (const FieldInfo& f : kFields) {
    if (!s.isActive(f.field)) continue;
    for (const Eigen::ArrayXd& a : s.columns(f.field))
      for (Eigen::Index i = 0; i < n; ++i)
        if (!std::isfinite(a[i])) {
          if (field.empty()) field = f.name;
          bad.push_back(i);
        }
  }
  if (!bad.empty()) {
    std::sort(bad.begin(), bad.end());
    bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
    return report(HealthFailure::NonFinite, bad,
                  fmt::format("{} fluid particle(s) hold non-finite values (NaN or Inf), first in the {} field "
                              "(ids {})", bad.size(), field, idList(s, bad)));
  }

  for (Eigen::Index i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d)
      if (s.x()[d][i] < settings.domain.min[d] || s.x()[d][i] > settings.domain.max[d]) {
        bad.push_back(i);
        break;
      }
  if (!bad.empty())
    return report(HealthFailure::OutsideDomain, bad,
                  fmt::format("{} fluid particle(s) are outside the domain box, the first at {} (ids {})",
                              bad.size(), where(s, bad[0]), idList(s, bad)));

  bad = particlesInsideWalls(s, settings);
  if (!bad.empty())
    return report(HealthFailure::InsideWall, bad,
                  fmt::format("{} fluid particle(s) went through a wall surface, the first at {} (ids {})",
                              bad.size(), where(s, bad[0]), idList(s, bad)));

  const double rho0 = settings.physics.density_kgm3, limit = settings.health.maxDensityDeviation;
  Eigen::Index worst = -1;
  double worstDev = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double dev = std::abs(s.rho()[i] / rho0 - 1.0);
    if (dev > limit) {
      bad.push_back(i);
      if (dev > worstDev) { worstDev = dev; worst = i; }
    }
  }
  if (!bad.empty())
    return report(HealthFailure::DensityDeviation, bad,
                  fmt::format("{} fluid particle(s) have a density more than {:.3g}% from rho0 = {} kg/m^3 "
                              "(health.max_density_deviation = {}); the worst, id {}, has {:.6g} kg/m^3 at {} "
                              "(ids {})", bad.size(), 100 * limit, rho0, limit,
                              s.id[static_cast<std::size_t>(worst)], s.rho()[worst], where(s, worst),
                              idList(s, bad)));

  if (s.isActive(Field::PolymerStress)) {
    const double scale = settings.physics.relaxationTime_s / settings.physics.polymerViscosity_Pas;
    double lowest = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Matrix<double, D, D> c =
          Eigen::Matrix<double, D, D>::Identity() + scale * symmetricAt<D>(s.tauP(), i);
      const double least = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>>(c, Eigen::EigenvaluesOnly)
                               .eigenvalues()(0);
      if (least <= 0.0) {
        if (bad.empty() || least < lowest) { lowest = least; worst = i; }
        bad.push_back(i);
      }
    }
    if (!bad.empty())
      return report(HealthFailure::ConformationLost, bad,
                    fmt::format("{} fluid particle(s) have a polymer conformation c = I + (lambda / eta_p) tau_p "
                                "that is not positive definite; the worst, id {} at {}, has the least eigenvalue "
                                "{:.3g} (ids {})", bad.size(), s.id[static_cast<std::size_t>(worst)], where(s, worst),
                                lowest, idList(s, bad)));
  }

  if (!settings.time.fixedStep_s && firstStep_s > 0 && dt_s < settings.health.minStepFraction * firstStep_s)
    return report(HealthFailure::StepCollapse, {},
                  fmt::format("the automatic time step collapsed to {:.3g} s, below health.min_dt_fraction = "
                              "{} of the first step {:.3g} s", dt_s, settings.health.minStepFraction, firstStep_s));
  return std::nullopt;
}

namespace {

/// likelyCause's part that depends on what failed.
std::string failureCause(const HealthProblem& pb, const Settings& st, const StepLimits& lim, double maxSpeed_ms) {
  const double c0 = st.physics.soundSpeed_ms;
  switch (pb.failure) {
    case HealthFailure::Clustering: {
      // Which stress rules the flow at the particle scale: its rho U_max^2 or the capillary sigma / dx.
      // An impact clusters with no surface force at all (bench/results/surface_tension.md, Maximum
      // spreading); a slow drop only under the surface force.
      const double sigma = st.physics.surfaceTension_Nm;
      const double weberDx = particleScaleWeber(st, maxSpeed_ms);
      const std::string shifting = st.numerics.particleShifting > 0.0
                                       ? fmt::format("raise numerics.particle_shifting (now {})", st.numerics.particleShifting)
                                       : std::string("turn on particle shifting (numerics.particle_shifting)");
      if (weberDx >= 1.0)
        return fmt::format("the flow compressed the lattice (the particle-scale Weber number rho U_max^2 dx / sigma = "
                           "{:.3g} >= 1: the flow's inertia, not surface tension, rules; an impact clusters so with "
                           "physics.surface_tension = 0 too): refine numerics.spacing, use "
                           "numerics.kernel = \"wendland_c2\" (the cubic spline pairs up first) or {}",
                           weberDx, shifting);
      return fmt::format("surface tension (physics.surface_tension = {} N/m) pulled particles onto each other (the "
                         "particle-scale Weber number rho U_max^2 dx / sigma = {:.3g} < 1: the capillary stress "
                         "rules): {} or lower physics.surface_tension", sigma, weberDx, shifting);
    }
    case HealthFailure::DensityDeviation:
    case HealthFailure::InsideWall:
      if (maxSpeed_ms > 0.1 * c0)
        return fmt::format("the flow is too fast for the sound speed: max speed {:.3g} m/s is {:.0f}% of "
                           "physics.sound_speed = {} m/s (weakly compressible SPH needs c0 >= 10 x the fastest "
                           "flow); raise physics.sound_speed", maxSpeed_ms, 100 * maxSpeed_ms / c0, c0);
      if (pb.failure == HealthFailure::InsideWall)
        return "the wall pressure did not hold the fluid back: try more dummy layers, a smaller dt_safety or "
               "artificial viscosity (physics.av_alpha)";
      return "compression beyond the weakly compressible range: raise physics.sound_speed or add artificial "
             "viscosity or density diffusion (physics.density_diffusion)";
    case HealthFailure::ConformationLost:
      return fmt::format("the polymer stress outgrew what the plain stress form holds at this Weissenberg number "
                         "(lambda = {} s): refine numerics.spacing, lower time.dt_safety or carry the polymer "
                         "as its log-conformation (physics.polymer_form = \"log_conformation\")",
                         st.physics.relaxationTime_s);
    case HealthFailure::StepCollapse:
      return fmt::format("accelerations grew without bound (force limit now {:.3g} s): the run is going "
                         "unstable; try artificial viscosity, density diffusion or a smaller dt_safety",
                         lim.force_s);
    case HealthFailure::OutsideDomain:
      return "particles were thrown out (splash or blow-up): enlarge the domain box or set domain.on_exit = "
             "\"drop\" if that is expected";
    case HealthFailure::NonFinite:
    default:
      return "a force term blew up within the step; try a smaller time.dt_safety, artificial viscosity "
             "(physics.av_alpha) or density diffusion";
  }
}

}  // namespace

double particleScaleWeber(const Settings& settings, double maxSpeed_ms) {
  return settings.physics.density_kgm3 * maxSpeed_ms * maxSpeed_ms * settings.numerics.spacing_m /
         settings.physics.surfaceTension_Nm;
}

std::string likelyCause(const HealthProblem& pb, const Settings& st, const StepLimits& lim, double dt_s,
                        double maxSpeed_ms) {
  // Only a fixed step can be above the limit: an automatic one is the limit at its step's start.
  if (st.time.fixedStep_s && dt_s > 1.0001 * lim.min())
    return fmt::format("the time step {:.3g} s is above the {} limit {:.3g} s ({}; {}); use time.dt = \"auto\" "
                       "or a smaller fixed dt", dt_s, lim.binding(), lim.min(), bindingRule(lim, st), lim.describe());
  const std::string cause = failureCause(pb, st, lim, maxSpeed_ms);
  // An automatic step at the capillary limit: the surface force is the fastest thing in the run.
  if (!st.time.fixedStep_s && std::string_view(lim.binding()) == "capillary")
    return fmt::format("{}; surface tension set the time step: the capillary limit {:.3g} s binds ({}); lower "
                       "physics.surface_tension or time.dt_safety", cause, lim.capillary_s, bindingRule(lim, st));
  return cause;
}

template FluidStats measureFluid<2>(const ParticleStore<2>&, const Settings&, const Communicator&);
template FluidStats measureFluid<3>(const ParticleStore<3>&, const Settings&, const Communicator&);
template std::vector<Eigen::Index> particlesInsideWalls<2>(const ParticleStore<2>&, const Settings&);
template std::vector<Eigen::Index> particlesInsideWalls<3>(const ParticleStore<3>&, const Settings&);
template double minPairDistance<2>(const ParticleStore<2>&, const CellList<2>&);
template double minPairDistance<3>(const ParticleStore<3>&, const CellList<3>&);
template std::optional<HealthProblem> checkHealth<2>(const ParticleStore<2>&, const Settings&, double, double);
template std::optional<HealthProblem> checkHealth<3>(const ParticleStore<3>&, const Settings&, double, double);
template std::optional<HealthProblem> checkClustering<2>(const ParticleStore<2>&, const Settings&, const CellList<2>&);
template std::optional<HealthProblem> checkClustering<3>(const ParticleStore<3>&, const Settings&, const CellList<3>&);

}  // namespace sph
