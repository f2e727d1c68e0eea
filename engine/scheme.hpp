#pragma once
/// @file scheme.hpp
/// @brief Which passes and per-pair terms a scene uses, decided once from its settings. The step
/// table (Simulation::buildStep) runs the passes whose flags are set here.
#include <string>
#include <vector>

#include "engine/settings.hpp"

namespace sph {

struct Scheme {
  KernelType kernel = KernelType::CubicSpline;
  bool walls = false;                ///< wall-pressure pass (scene has wall particles)
  bool stress = false;               ///< velocity-gradient pass and the constitutive law's stress
                                     ///< (eta > 0 or a polymer); with walls also the wall-stress pass
  bool polymer = false;              ///< Oldroyd-B law: the polymer stress field and its rate (eta_p > 0)
  bool logConformation = false;      ///< ... carried as Psi = log c instead (physics.polymer_form)
  bool laplacianViscosity = false;   ///< Morris pair viscosity (eta > 0, viscous_form = laplacian)
  bool artificialViscosity = false;  ///< Monaghan Pi_ij term (alpha or beta > 0)
  bool gravity = false;              ///< body force term (g != 0)
  bool energy = false;               ///< energy term of the hydro pass and the e field
  bool gradientCorrection = false;   ///< renormalised velocity gradient (with stress only)
  bool densityDiffusion = false;     ///< delta-SPH term in continuity (delta > 0)
  bool particleShifting = false;     ///< shifting pass at the start of each step (A > 0)
  bool artificialStress = false;     ///< artificial-stress pass and its hydro term (epsilon > 0, with stress)
  bool transportVelocity = false;    ///< transport-velocity passes and fields (Adami et al. 2013)
  bool wallSlip = false;             ///< Navier slip pass (walls, stress form, slip length > 0)
  bool wallVelocitySlip = false;     ///< the Laplacian form's wall velocity with slip (walls, slip length > 0)
  bool surfaceTension = false;       ///< the CSF's surface normal, curvature and force passes (sigma > 0, model csf)
  bool cohesion = false;             ///< the pairwise cohesion pass instead (sigma > 0, model cohesion)
  bool contactAngle = false;         ///< contact-angle pass on the surface normal (walls, CSF, angle given)
  /// The velocity gradient and hydro (stress), the transport passes and the four surface passes
  /// walk the step's pairs: listed once (with a skin, not every step), not scanned per pass.
  bool neighbourList() const { return stress || transportVelocity || surfaceTension; }
};

Scheme resolveScheme(const Settings& settings, bool sceneHasWalls);

/// The transport-velocity formulation's background pressure p_b (Pa): the case's, or rho0 c0^2.
double transportBackgroundPressure(const Settings& settings);

}  // namespace sph
