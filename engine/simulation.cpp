#include "engine/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "engine/passes/equation_of_state.hpp"
#include "engine/passes/hydro.hpp"
#include "engine/passes/transport_stress.hpp"
#include "engine/passes/transport_velocity.hpp"
#include "engine/passes/velocity_gradient.hpp"
#include "engine/passes/wall_pressure.hpp"
#include "engine/passes/wall_stress.hpp"
#include "engine/passes/wall_velocity.hpp"
#include "engine/parallel.hpp"
#include "kernels/artificial_viscosity.hpp"
#include "kernels/cubic_spline.hpp"
#include "kernels/density_diffusion.hpp"
#include "kernels/wendland_c2.hpp"

namespace sph {

namespace {

/// Accumulates the wall-clock time of one scope into a PassTimes member.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& sink) : sink_(sink), start_(omp_get_wtime()) {}
  ~ScopedTimer() { sink_ += omp_get_wtime() - start_; }

 private:
  double& sink_;
  double start_;
};

/// The cell grid must hold the domain box and every wall/dummy particle (which may lie outside it);
/// along a periodic axis it is exactly the period.
template <int D>
std::pair<std::array<double, D>, std::array<double, D>> gridBox(const ParticleStore<D>& s,
                                                                const Settings& settings) {
  std::array<double, D> lo, hi;
  for (int d = 0; d < D; ++d) {
    lo[d] = settings.domain.min[d];
    hi[d] = settings.domain.max[d];
    if (settings.domain.periodic[d]) continue;
    for (Eigen::Index i = s.wallBegin(); i < s.size(); ++i) {
      lo[d] = std::min(lo[d], s.x()[d][i]);
      hi[d] = std::max(hi[d], s.x()[d][i]);
    }
  }
  return {lo, hi};
}

}  // namespace

template <int D>
Simulation<D>::Simulation(const Settings& settings, ParticleStore<D> store, std::optional<Scheme> scheme)
    : settings_(settings),
      // Members initialise in declaration order: scheme_ reads `store` before store_ takes it.
      scheme_(scheme ? *scheme : resolveScheme(settings, store.nWall > 0)),
      store_(std::move(store)),
      h_(settings.numerics.smoothingRatio * settings.numerics.spacing_m),
      transportPressure_Pa_(transportBackgroundPressure(settings)),
      eos_(settings.physics.density_kgm3, settings.physics.soundSpeed_ms, settings.physics.gamma,
           settings.physics.backgroundPressure_Pa) {
  for (const FieldInfo& f : kFields)
    if (scheme_.uses(f.field) && !store_.isActive(f.field)) store_.activate(f.field);
  const auto [lo, hi] = gridBox(store_, settings_);
  typename CellList<D>::Periodic periodic{};
  for (int d = 0; d < D; ++d) periodic[d] = settings_.domain.periodic[d];
  cells_ = std::make_unique<CellList<D>>(lo, hi, 2.0 * h_, periodic);
  switch (scheme_.kernel) {
    case KernelType::CubicSpline: choosePasses(kernels::CubicSpline<D>(h_)); break;
    case KernelType::WendlandC2: choosePasses(kernels::WendlandC2<D>(h_)); break;
  }
  computeDerivatives();
}

template <int D>
template <class Kernel>
void Simulation<D>::choosePasses(const Kernel& kernel) {
  chooseForces(kernel);
  if (scheme_.wallSlip) wallSlip_.emplace(settings_.physics.slipLength_m);
  if (scheme_.particleShifting) {
    shifting_.emplace(settings_.numerics.particleShifting, settings_.numerics.spacing_m);
    // The step's neighbour list when there is one: it is still the one built on these positions.
    if (scheme_.stress)
      shift_ = [kernel](Simulation& s, double dt) { s.shifting_->apply(s.store_, s.neighbours_, kernel, dt); };
    else
      shift_ = [kernel](Simulation& s, double dt) { s.shifting_->apply(s.store_, *s.cells_, kernel, dt); };
  }
}

template <int D>
template <class Kernel>
void Simulation<D>::chooseForces(const Kernel& kernel) {
  const PhysicsSettings& ph = settings_.physics;
  // One dispatch per run over the compile-time terms; nothing is decided inside the loops.
  // Each level picks one term's policy and hands it on; the innermost stores the instantiation.
  auto withTerms = [&](auto stress, auto visc, auto laplacian, auto diffusion) {
    constexpr bool kStress = decltype(stress)::value;
    const int key = (scheme_.gravity ? 1 : 0) + (scheme_.energy ? 2 : 0);
    switch (key) {
      case 0: forces_ = [=](Simulation& s) { s.runForces<HydroTerms<kStress, false, false>>(kernel, visc, laplacian, diffusion); }; break;
      case 1: forces_ = [=](Simulation& s) { s.runForces<HydroTerms<kStress, true, false>>(kernel, visc, laplacian, diffusion); }; break;
      case 2: forces_ = [=](Simulation& s) { s.runForces<HydroTerms<kStress, false, true>>(kernel, visc, laplacian, diffusion); }; break;
      default: forces_ = [=](Simulation& s) { s.runForces<HydroTerms<kStress, true, true>>(kernel, visc, laplacian, diffusion); }; break;
    }
  };
  auto withDiffusion = [&](auto stress, auto visc, auto laplacian) {
    if (scheme_.densityDiffusion)
      withTerms(stress, visc, laplacian,
                kernels::DeltaSphDensityDiffusion(ph.densityDiffusion, h_, ph.soundSpeed_ms, ph.density_kgm3));
    else
      withTerms(stress, visc, laplacian, kernels::NoDensityDiffusion{});
  };
  auto withViscous = [&](auto visc) {
    if (scheme_.stress)
      withDiffusion(std::true_type{}, visc, kernels::NoLaplacianViscosity{});
    else if (scheme_.laplacianViscosity)
      withDiffusion(std::false_type{}, visc, kernels::LaplacianViscosity{ph.viscosity_Pas, h_});
    else
      withDiffusion(std::false_type{}, visc, kernels::NoLaplacianViscosity{});
  };
  if (scheme_.artificialViscosity)
    withViscous(kernels::MonaghanViscosity{ph.avAlpha, ph.avBeta, ph.soundSpeed_ms, h_});
  else
    withViscous(kernels::NoArtificialViscosity{});
}

template <int D>
template <class Terms, class Kernel, class Visc, class Laplacian, class Diffusion>
void Simulation<D>::runForces(const Kernel& kernel, const Visc& visc, const Laplacian& laplacian,
                              const Diffusion& diffusion) {
  constexpr bool kStress = Terms::stress;
  const Vec3& g = settings_.physics.gravity_ms2;
  if (kStress || scheme_.transportVelocity) {
    ScopedTimer t(times_.neighbourList);
    neighbours_.build(store_, *cells_);
  }
  {
    ScopedTimer t(times_.equationOfState);
    equationOfStatePass(store_, eos_);
  }
  if (scheme_.walls) {
    ScopedTimer t(times_.wallPressure);
    wallPressurePass(store_, *cells_, kernel, eos_, g, settings_.physics.clampWallPressure);
  }
  if (scheme_.wallSlip) {  // before the sweeps that read the walls' velocities
    ScopedTimer t(times_.wallSlip);
    wallSlip_->apply(store_, *cells_, kernel);
  }
  if constexpr (kStress) {
    ScopedTimer t(times_.velocityGradient);
    if (scheme_.gradientCorrection)  // once a step, outside the loops
      velocityGradientPass(store_, neighbours_, kernel, NewtonianLaw{settings_.physics.viscosity_Pas}, std::true_type{});
    else
      velocityGradientPass(store_, neighbours_, kernel, NewtonianLaw{settings_.physics.viscosity_Pas});
  }
  if constexpr (kStress) {
    if (scheme_.walls) {
      ScopedTimer t(times_.wallStress);
      wallStressPass(store_, *cells_, kernel, NewtonianLaw{settings_.physics.viscosity_Pas});
    }
  }
  if constexpr (Laplacian::enabled) {
    ScopedTimer t(times_.wallVelocity);
    wallVelocityPass(store_, *cells_, kernel);
  }
  {
    ScopedTimer t(times_.hydro);
    if constexpr (kStress)
      hydroPass<D, Terms>(store_, neighbours_, kernel, visc, laplacian, g, diffusion);
    else
      hydroPass<D, Terms>(store_, *cells_, kernel, visc, laplacian, g, diffusion);
  }
  if (scheme_.transportVelocity) {
    ScopedTimer t(times_.transport);
    transportStressPass(store_, neighbours_, kernel);  // reads this drift's shift: before the new a~
    transportAccelerationPass(store_, neighbours_, kernel, transportPressure_Pa_);
  }
}

template <int D>
void Simulation<D>::computeDerivatives() {
  {
    ScopedTimer t(times_.cellList);
    // Keep fluid particles in cell order so neighbours are near in memory; the order comes from
    // the previous build, which is still nearly right after a few steps.
    if (steps_ > 0 && steps_ % kReorderInterval == 0) {
      std::vector<Eigen::Index> order;
      order.reserve(static_cast<std::size_t>(store_.nFluid));
      for (std::int32_t j : cells_->sorted())
        if (j < store_.nFluid) order.push_back(j);
      if (static_cast<Eigen::Index>(order.size()) == store_.nFluid) store_.permuteFluid(order);
    }
    cells_->build(store_);
  }
  forces_(*this);
}

template <int D>
double Simulation<D>::nextStep() const {
  if (settings_.time.fixedStep_s) return *settings_.time.fixedStep_s;
  return settings_.time.autoSafety * limits().min();
}

template <int D>
inline bool Simulation<D>::wrapIntoDomain(Eigen::Index i) {
  ParticleStore<D>& s = store_;
  const DomainSettings& box = settings_.domain;
  bool inside = true;
  for (int d = 0; d < D; ++d) {
    if (box.periodic[d]) {
      // A step moves a particle far less than a period, so one shift brings it back.
      const double period = box.max[d] - box.min[d];
      if (s.x()[d][i] >= box.max[d]) s.x()[d][i] -= period;
      else if (s.x()[d][i] < box.min[d]) s.x()[d][i] += period;
    }
    const double xd = s.x()[d][i];
    // Written so that NaN counts as outside.
    if (!(xd >= box.min[d] && xd <= box.max[d])) inside = false;
  }
  return inside;
}

template <int D>
std::vector<std::int64_t> Simulation<D>::advance(double dt) {
  ParticleStore<D>& s = store_;
  const Eigen::Index n = s.nFluid;
  const double half = 0.5 * dt;
  const bool energy = scheme_.energy;
  if (shift_) {
    // Before the drift: the cell list is still the one built on these positions, and a
    // checkpoint taken between steps holds the unshifted state the resumed run starts from.
    ScopedTimer t(times_.shifting);
    shift_(*this, dt);
  }
  const bool transport = scheme_.transportVelocity;
  Eigen::Index outside = 0;  // fluid particles outside the domain box after the drift
  {
    ScopedTimer t(times_.integrate);
#pragma omp parallel for schedule(static) reduction(+ : outside) if (n >= kMinParallelStreaming)
    for (Eigen::Index i = 0; i < n; ++i) {
      for (int d = 0; d < D; ++d) {
        const double a = s.dvdt()[d][i];
        const double vHalf = s.v()[d][i] + half * a;
        s.v()[d][i] = vHalf;
        if (transport) {
          // Adami et al.: v~_{n+1/2} = v_{n+1/2} + dt/2 a~_n; the particle drifts with v~.
          s.vShift()[d][i] = half * s.aTransport()[d][i];
          s.x()[d][i] += dt * (vHalf + s.vShift()[d][i]);
        } else {
          s.x()[d][i] += dt * vHalf;
        }
        s.vPred()[d][i] = vHalf + half * a;
      }
      const double rhoHalf = s.rho()[i] + half * s.drhodt()[i];
      s.rho()[i] = rhoHalf;
      s.rhoPred()[i] = rhoHalf + half * s.drhodt()[i];
      if (energy) s.e()[i] += half * s.dedt()[i];
      outside += wrapIntoDomain(i) ? 0 : 1;  // here, not in a serial pass of its own
    }
  }
  std::vector<std::int64_t> dropped = outside > 0 ? handleEscapees() : std::vector<std::int64_t>{};
  computeDerivatives();
  {
    ScopedTimer t(times_.integrate);
    const Eigen::Index m = s.nFluid;
#pragma omp parallel for schedule(static) if (m >= kMinParallelStreaming)
    for (Eigen::Index i = 0; i < m; ++i) {
      for (int d = 0; d < D; ++d) s.v()[d][i] += half * s.dvdt()[d][i];
      s.rho()[i] += half * s.drhodt()[i];
      if (energy) s.e()[i] += half * s.dedt()[i];
    }
  }
  time_s_ += dt;
  ++steps_;
  return dropped;
}

template <int D>
void Simulation<D>::restore(ParticleStore<D> store, double time_s, long steps) {
  for (const FieldInfo& f : kFields)
    if (store.isActive(f.field) != store_.isActive(f.field))
      throw std::invalid_argument("restore: field '" + std::string(f.name) + "' is " +
                                  (store.isActive(f.field) ? "present" : "missing") +
                                  " in the saved state but the case's scheme says otherwise");
  if (store.nWall != store_.nWall || store.nDummy != store_.nDummy)
    throw std::invalid_argument("restore: the saved state has other walls than the case's scene");
  store_ = std::move(store);
  time_s_ = time_s;
  steps_ = steps;
  ScopedTimer t(times_.cellList);
  cells_->build(store_);
  if (shift_ && scheme_.stress) neighbours_.build(store_, *cells_);  // the shifting pass reads it first
}

template <int D>
std::vector<std::int64_t> Simulation<D>::handleEscapees() {
  ParticleStore<D>& s = store_;
  std::vector<Eigen::Index> out;
  for (Eigen::Index i = 0; i < s.nFluid; ++i)
    if (!wrapIntoDomain(i)) out.push_back(i);  // (already wrapped: a second call leaves x as is)
  if (out.empty()) return {};
  std::vector<std::int64_t> ids;
  for (Eigen::Index i : out) ids.push_back(s.id[static_cast<std::size_t>(i)]);
  if (settings_.domain.onExit == ExitPolicy::Error) {
    std::string list;
    for (std::size_t k = 0; k < ids.size() && k < 10; ++k) list += (k ? ", " : "") + std::to_string(ids[k]);
    if (ids.size() > 10) list += ", ...";
    throw DomainExitError(std::to_string(ids.size()) + " fluid particle(s) left the domain box at t = " +
                              std::to_string(time_s_) + " s (ids " + list +
                              "); domain.on_exit = \"error\"",
                          ids);
  }
  s.removeFluid(out);
  return ids;
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace sph
