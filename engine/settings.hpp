#pragma once
/// @file settings.hpp
/// @brief Plain, validated run settings and scene description handed from io/ to the engine.
/// Dimension-independent: vectors are 3-component; 2D runs ignore the third component.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sph {

using Vec3 = std::array<double, 3>;

enum class KernelType { CubicSpline, WendlandC2 };

/// How the physical viscosity enters the momentum equation.
enum class ViscousForm {
  StressTensor,  ///< the seed paper's: velocity gradient, tau = eta (k + k^T), div of sigma
  Laplacian      ///< Morris et al. (1997): eta Laplacian of v straight from v_ij, pair by pair
};

/// The state an Oldroyd-B polymer carries (physics.polymer_form).
enum class PolymerForm {
  Stress,          ///< tau_p, by the upper-convected Maxwell equation (laws/oldroyd_b.hpp)
  LogConformation  ///< Psi = log c, c = I + (lambda / eta_p) tau_p (Fattal & Kupferman 2004; laws/log_conformation.hpp)
};

/// How surface tension acts (physics.surface_tension_model), with physics.surface_tension > 0.
enum class SurfaceTensionModel {
  Csf,      ///< continuum surface force with the surface particles' curvature (passes/surface_tension.hpp)
  Cohesion  ///< pairwise cohesion between fluid particles, Tartakovsky & Meakin 2005 (passes/cohesion.hpp)
};

/// What happens to a fluid particle that leaves the domain box.
enum class ExitPolicy { Drop, Error };

struct PhysicsSettings {
  double density_kgm3 = 1000.0;       ///< rho0, reference density
  double soundSpeed_ms = 20.0;        ///< c0, numerical speed of sound
  double gamma = 7.0;                 ///< Tait exponent
  double backgroundPressure_Pa = 0.0; ///< added to the Tait pressure (no free surface only)
  double viscosity_Pas = 0.0;         ///< dynamic viscosity eta (Newtonian stress; the solvent's eta_s with a polymer)
  double polymerViscosity_Pas = 0.0;  ///< Oldroyd-B polymer viscosity eta_p (laws/oldroyd_b.hpp); 0 = Newtonian
  double relaxationTime_s = 0.0;      ///< its relaxation time lambda (> 0 with a polymer)
  PolymerForm polymerForm = PolymerForm::Stress;  ///< with a polymer: the state it carries
  ViscousForm viscousForm = ViscousForm::StressTensor;
  double avAlpha = 0.0;               ///< Monaghan artificial viscosity alpha
  double avBeta = 0.0;                ///< Monaghan artificial viscosity beta
  Vec3 gravity_ms2 = {0.0, 0.0, 0.0}; ///< body acceleration
  bool clampWallPressure = false;     ///< p_w >= 0 on wall particles
  double slipLength_m = 0.0;         ///< Navier slip length at the walls (passes/wall_slip.hpp); 0 = no-slip, the paper's
  bool computeEnergy = true;          ///< run the energy pass and keep the e field
  double densityDiffusion = 0.0;      ///< delta-SPH coefficient delta (0 = term off)
  double surfaceTension_Nm = 0.0;     ///< sigma of the free surface (passes/surface_tension.hpp); 0 = off
  SurfaceTensionModel surfaceTensionModel = SurfaceTensionModel::Csf;  ///< how it acts, with sigma > 0
  /// Static contact angle at the walls (degrees, through the fluid; passes/contact_angle.hpp); empty = the
  /// wall counts as filled for the surface normal, as without wetting.
  std::optional<double> contactAngle_deg;
};

struct NumericsSettings {
  double spacing_m = 0.0;                     ///< dx, initial particle spacing
  KernelType kernel = KernelType::CubicSpline;
  double smoothingRatio = 1.3;                ///< h / dx
  bool gradientCorrection = false;  ///< renormalised velocity gradient (Bonet & Lok), off = the paper's
  double particleShifting = 0.0;    ///< A of particle shifting (passes/particle_shifting.hpp); 0 = off, the paper's
  double artificialStress = 0.0;    ///< epsilon of Monaghan's artificial stress (passes/artificial_stress.hpp); 0 = off
  /// Transport-velocity formulation (Adami, Hu & Adams 2013): particles drift with v + dv, where dv
  /// comes from a background pressure, and momentum and continuity get the terms this implies.
  /// Off = the paper's method (particles drift with v). Internal flows only: no free surface.
  bool transportVelocity = false;
  /// Its background pressure p_b (Pa); empty = rho0 c0^2 (transportBackgroundPressure()).
  std::optional<double> transportBackgroundPressure_Pa;
  /// The neighbour list's skin in spacings: pairs within 2h + skin are kept, and the list is
  /// rebuilt once a fluid particle has moved skin / 2 since its build. 0 = rebuilt every step.
  double neighbourSkin_dx = kDefaultNeighbourSkin_dx;
  static constexpr double kDefaultNeighbourSkin_dx = 0.3;
};

struct TimeSettings {
  double end_s = 0.0;
  std::optional<double> fixedStep_s;  ///< empty = automatic from the limits
  double autoSafety = 1.0;            ///< automatic dt = autoSafety * min(limits)
  bool allowUnstable = false;         ///< accept a fixed dt above the stability limit
};

struct DomainSettings {
  Vec3 min = {0, 0, 0};
  Vec3 max = {0, 0, 0};
  ExitPolicy onExit = ExitPolicy::Error;
  /// Axes that wrap around with period max - min (fluid leaving one face re-enters the other;
  /// neighbours see each other across it). On a periodic axis onExit does not apply.
  std::array<bool, 3> periodic = {false, false, false};
};

/// The run's health monitor (engine/diagnostics): what counts as a failed run.
struct HealthSettings {
  long interval_steps = 20;          ///< steps between checks
  /// |rho/rho0 - 1| above this fails the run. Not a few per cent: on the paper case the particles
  /// hit first go above that for a moment at impact, a transient, not a blow-up (the measured
  /// peak: cases/README.md, [health] max_density_deviation; docs/validation.md, long run).
  double maxDensityDeviation = 0.25;
  /// dt below this fraction of the first step fails the run (automatic dt only).
  double minStepFraction = 1e-3;
};

/// A block of fluid on a square/cubic lattice with spacing dx.
struct FluidBlock {
  enum class Shape { Box, Ball };  ///< Box: rectangle/box; Ball: disc/sphere
  Shape shape = Shape::Box;
  Vec3 min = {0, 0, 0}, max = {0, 0, 0};  ///< Box corners
  Vec3 centre = {0, 0, 0};                ///< Ball centre (a lattice node sits here)
  double radius_m = 0.0;                  ///< Ball radius; nodes with r <= R + radiusMargin dx are kept
  Vec3 velocity_ms = {0, 0, 0};           ///< initial velocity at the block's centre
  /// Taylor-Green vortex (2D box, period = the box's x width L, amplitude U, x from box.min):
  ///   u = -U cos(kx) sin(ky), v = U sin(kx) cos(ky), p = -rho0 U^2/4 (cos 2kx + cos 2ky), k = 2 pi/L
  /// added to `velocity`, with the density that gives this p.
  bool taylorGreen = false;
  double taylorGreenAmplitude_ms = 0.0;
  /// Start at rest in hydrostatic balance: p = rho0 |g| depth below the block's top face (the
  /// face facing against gravity), and the density that gives it. Box only.
  bool hydrostatic = false;
  /// Random displacement of each lattice node, uniform in [-j dx, j dx] per axis (j = this fraction;
  /// 0 = a perfect lattice). Deterministic: a hash of the block and lattice index. Why: on a lattice
  /// strained uniformly the transport velocity's background-pressure term vanishes by symmetry, so
  /// a perfect lattice is not regularised until round-off grows; a little disorder lets it act.
  double positionJitter = 0.0;
  /// Disc or sphere: lattice nodes with r <= radius + radiusMargin dx are kept (dx units). 0.25 gives
  /// the paper's 7957-particle disc at 0.2 mm, whose area N dx^2 is above pi R^2 by an error of
  /// first order in dx; 0 keeps r <= R, whose N dx^2 stays close to the shape's area at every
  /// spacing measured (engine/scene_builder.cpp; the measured areas: cases/README.md, [[fluid]]
  /// radius_margin, and docs/validation.md, Accuracy).
  double radiusMargin = 0.25;
  /// Initial velocity gradient (1/s), row a = dv_a/dx_b: v(x) = velocity + G (x - centre), with
  /// the centre of a box at its middle. Zero for a uniform velocity.
  std::array<Vec3, 3> velocityGradient_1s = {};
};

/// A rigid, fixed wall: one row of wall particles on the surface, dummy layers behind it.
struct WallSpec {
  enum class Shape { Segment, Rectangle, Box };
  Shape shape = Shape::Segment;
  Vec3 from = {0, 0, 0}, to = {0, 0, 0};  ///< Segment (2D) end points
  Vec3 normal = {0, 0, 0};                ///< Segment/Rectangle: unit normal pointing into the fluid
  Vec3 origin = {0, 0, 0};                ///< Rectangle (3D): one corner
  Vec3 edgeU = {0, 0, 0}, edgeV = {0, 0, 0}; ///< Rectangle (3D): the two edge vectors
  Vec3 min = {0, 0, 0}, max = {0, 0, 0};  ///< Box: inner faces of a closed container
  /// Box faces left open, bit 2*axis (min face) or 2*axis+1 (max face), e.g. an open-top tank.
  std::uint32_t openFaces = 0;
  int layers = 0;                         ///< dummy layers; 0 = enough to cover the kernel support
  /// Surface velocity of the wall, tangential to it (a sliding plate or belt, e.g. Couette flow):
  /// its particles carry this velocity but stay where they are.
  Vec3 velocity_ms = {0, 0, 0};
};

/// Everything the engine needs to build and advance one scene.
struct Settings {
  int dimension = 2;
  PhysicsSettings physics;
  NumericsSettings numerics;
  TimeSettings time;
  DomainSettings domain;
  HealthSettings health;
  std::vector<FluidBlock> fluids;
  std::vector<WallSpec> walls;
};

}  // namespace sph
