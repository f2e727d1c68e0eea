#include "engine/scheme.hpp"

namespace sph {

Scheme resolveScheme(const Settings& settings, bool sceneHasWalls) {
  Scheme s;
  s.kernel = settings.numerics.kernel;
  s.walls = sceneHasWalls;
  const bool viscous = settings.physics.viscosity_Pas > 0.0;
  const bool stressForm = settings.physics.viscousForm == ViscousForm::StressTensor;
  // A polymer stress needs the stress form (the case reader refuses it with the Laplacian one).
  s.polymer = settings.physics.polymerViscosity_Pas > 0.0 && stressForm;
  s.logConformation = s.polymer && settings.physics.polymerForm == PolymerForm::LogConformation;
  s.stress = (viscous && stressForm) || s.polymer;
  s.laplacianViscosity = viscous && settings.physics.viscousForm == ViscousForm::Laplacian;
  s.artificialViscosity = settings.physics.avAlpha > 0.0 || settings.physics.avBeta > 0.0;
  const Vec3& g = settings.physics.gravity_ms2;
  s.gravity = g[0] != 0.0 || g[1] != 0.0 || g[2] != 0.0;
  s.energy = settings.physics.computeEnergy;
  s.gradientCorrection = s.stress && settings.numerics.gradientCorrection;
  s.densityDiffusion = settings.physics.densityDiffusion > 0.0;
  s.particleShifting = settings.numerics.particleShifting > 0.0;
  s.artificialStress = s.stress && settings.numerics.artificialStress > 0.0;
  s.transportVelocity = settings.numerics.transportVelocity;
  s.wallSlip = s.walls && s.stress && settings.physics.slipLength_m > 0.0;
  s.wallVelocitySlip = s.walls && s.laplacianViscosity && settings.physics.slipLength_m > 0.0;
  const bool tension = settings.physics.surfaceTension_Nm > 0.0;
  s.surfaceTension = tension && settings.physics.surfaceTensionModel == SurfaceTensionModel::Csf;
  s.cohesion = tension && settings.physics.surfaceTensionModel == SurfaceTensionModel::Cohesion;
  s.contactAngle = s.walls && s.surfaceTension && settings.physics.contactAngle_deg.has_value();
  return s;
}

double transportBackgroundPressure(const Settings& settings) {
  const PhysicsSettings& ph = settings.physics;
  // rho0 c0^2 as in Adami et al.'s Taylor-Green set-up (p_b = p0 = rho0 c0^2): strong enough to
  // keep the arrangement regular against the flow's strain, without a term in the momentum equation.
  return settings.numerics.transportBackgroundPressure_Pa.value_or(ph.density_kgm3 * ph.soundSpeed_ms *
                                                                   ph.soundSpeed_ms);
}

}  // namespace sph
