#pragma once
/// @file diagnostics.hpp
/// @brief Scalar observables of the fluid (for timeseries.csv) and a cheap health check.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/communicator.hpp"
#include "engine/particle_store.hpp"
#include "engine/settings.hpp"
#include "engine/time_step.hpp"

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
  double maxDensityDeviation = 0;   ///< max |rho/rho0 - 1|
  std::int64_t insideWalls = 0;     ///< fluid particles behind a wall surface (penetration)
  /// Smallest fluid-to-any pair distance over dx (clumping); NaN unless measured with the cells.
  double minPairDistanceOverDx = std::numeric_limits<double>::quiet_NaN();
};

/// Serial sums, so the values do not depend on the thread count. Over the owned particles of
/// every rank of `comm` (a collective then; sums added in rank order), except the largest wall
/// pressure, which is this rank's: with the walls on every rank, a wall's pressure is right only
/// where fluid is near it (docs/mpi.md).
template <int D>
FluidStats measureFluid(const ParticleStore<D>& s, const Settings& settings, const Communicator& comm = {});

/// Indices of fluid particles behind the surface of a wall (inside its solid side): for a
/// segment or rectangle, a negative distance along the normal within the wall's extent; for a
/// box, beyond a closed face within the box's extent along the other axes.
template <int D>
std::vector<Eigen::Index> particlesInsideWalls(const ParticleStore<D>& s, const Settings& settings);

/// Smallest distance from a fluid particle to any other particle within the kernel support
/// (infinity if none), with `cells` built on the current positions.
template <int D>
double minPairDistance(const ParticleStore<D>& s, const CellList<D>& cells);

/// What the health monitor found wrong, in the order it checks.
enum class HealthFailure {
  NonFinite, OutsideDomain, InsideWall, DensityDeviation, ConformationLost, StepCollapse,
  Clustering  ///< checkClustering's (surface tension only), after checkHealth's
};

struct HealthProblem {
  HealthFailure failure = HealthFailure::NonFinite;
  std::string what;                    ///< plain-language: what is wrong and where
  std::vector<Eigen::Index> indices;   ///< every offending particle (store indices)
  std::vector<std::int64_t> ids;       ///< their ids
};

/// The health monitor's check of the current state: non-finite values in any fluid field,
/// fluid outside the domain box or inside a wall, density deviation above
/// settings.health.maxDensityDeviation, an Oldroyd-B conformation c = I + (lambda / eta_p) tau_p
/// that is not positive definite (the plain stress form's failure at high Weissenberg number: a
/// conformation is a covariance of polymer end-to-end vectors; the log-conformation form's
/// c = exp(Psi) is positive definite for any finite Psi, which the non-finite check covers), and
/// (automatic dt) the step below
/// settings.health.minStepFraction x firstStep_s. Serial and O(N).
template <int D>
std::optional<HealthProblem> checkHealth(const ParticleStore<D>& s, const Settings& settings, double dt_s,
                                         double firstStep_s);

/// Fluid-fluid pairs closer than this (in initial spacings) fail a run with surface tension: the
/// issue 19 bound, far below any spacing a sound arrangement keeps and above a collapsed pair's.
inline constexpr double kClusteringPairDistance_dx = 0.3;

/// Which stress rules the flow at the particle scale: rho0 U_max^2 dx / sigma, U_max its largest
/// fluid speed. >= 1: the flow's inertia, which clusters an impact (at its rim, and where it is
/// squeezed at a stagnation point) with sigma = 0 too; < 1: the capillary stress (a drop that
/// oscillates or settles). The flow's speed, not the pair's: a stagnation point is slow.
double particleScaleWeber(const Settings& settings, double maxSpeed_ms);

/// The surface-tension part of the health monitor (run only with physics.surface_tension > 0):
/// the closest fluid-fluid pair below kClusteringPairDistance_dx x dx, the failure a surface force
/// that pulls particles together shows first (clustering; issue 19). Names that pair (ids,
/// positions, distance in dx) and marks every fluid particle with a fluid neighbour that close.
/// `cells` built on the current positions. One walk over the fluid pairs.
template <int D>
std::optional<HealthProblem> checkClustering(const ParticleStore<D>& s, const Settings& settings,
                                             const CellList<D>& cells);

/// The likely cause of a failure, from the limits of the state and the step taken, e.g.
/// "the time step 4e-06 s is above the viscous limit 2.8e-06 s". With surface tension on and its
/// capillary limit binding, it says so whatever failed: sigma set the step.
std::string likelyCause(const HealthProblem& problem, const Settings& settings, const StepLimits& limits,
                        double dt_s, double maxSpeed_ms);

}  // namespace sph
