#include "engine/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <variant>

#include "engine/laws/log_conformation.hpp"
#include "engine/laws/newtonian.hpp"
#include "engine/laws/oldroyd_b.hpp"
#include "engine/passes/artificial_stress.hpp"
#include "engine/passes/cohesion.hpp"
#include "engine/passes/equation_of_state.hpp"
#include "engine/passes/hydro.hpp"
#include "engine/passes/surface_curvature.hpp"
#include "engine/passes/surface_normal.hpp"
#include "engine/passes/surface_normal_smoothing.hpp"
#include "engine/passes/surface_tension.hpp"
#include "engine/passes/transport_stress.hpp"
#include "engine/passes/transport_velocity.hpp"
#include "engine/passes/velocity_gradient.hpp"
#include "engine/passes/wall_pressure.hpp"
#include "engine/passes/wall_stress.hpp"
#include "engine/passes/wall_velocity.hpp"
#include "engine/parallel.hpp"
#include "engine/reduction.hpp"
#include "kernels/artificial_viscosity.hpp"
#include "kernels/cubic_spline.hpp"
#include "kernels/density_diffusion.hpp"
#include "kernels/wendland_c2.hpp"

namespace sph {

namespace {

/// Accumulates the wall-clock time of one scope into a pass's seconds.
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
  const auto [lo, hi] = gridBox(store_, settings_);
  typename CellList<D>::Periodic periodic{};
  for (int d = 0; d < D; ++d) periodic[d] = settings_.domain.periodic[d];
  cells_ = std::make_unique<CellList<D>>(lo, hi, 2.0 * h_, periodic);
  const double skin_m = settings_.numerics.neighbourSkin_dx * settings_.numerics.spacing_m;
  if (skin_m > 0.0 && scheme_.neighbourList())
    listCells_ = std::make_unique<CellList<D>>(lo, hi, 2.0 * h_ + skin_m, periodic);
  switch (scheme_.kernel) {
    case KernelType::CubicSpline: buildStep(kernels::CubicSpline<D>(h_)); break;
    case KernelType::WendlandC2: buildStep(kernels::WendlandC2<D>(h_)); break;
  }
  computeDerivatives();
}

template <int D>
template <class Kernel>
void Simulation<D>::buildStep(const Kernel& kernel) {
  const PhysicsSettings& ph = settings_.physics;
  if (scheme_.logConformation)
    buildStep(kernel, LogConformationLaw{ph.viscosity_Pas, ph.polymerViscosity_Pas, ph.relaxationTime_s});
  else if (scheme_.polymer)
    buildStep(kernel, OldroydBLaw{ph.viscosity_Pas, ph.polymerViscosity_Pas, ph.relaxationTime_s});
  else
    buildStep(kernel, NewtonianLaw{ph.viscosity_Pas});
}

template <int D>
template <class Kernel, class Law>
void Simulation<D>::buildStep(const Kernel& kernel, const Law& law) {
  const Scheme& sc = scheme_;
  const Vec3& g = settings_.physics.gravity_ms2;
  if (sc.wallSlip) wallSlip_.emplace(settings_.physics.slipLength_m);
  if (sc.laplacianViscosity) wallVelocity_.emplace(sc.wallVelocitySlip ? settings_.physics.slipLength_m : 0.0);
  if (sc.contactAngle) contactAngle_.emplace(*settings_.physics.contactAngle_deg);
  // wall_velocity leaves an unvisited boundary particle's vNoSlip = vPred as it was, which holds
  // only while nothing changes a boundary particle's vPred between visits: wall_slip does.
  if (sc.wallSlip && sc.laplacianViscosity)
    throw std::logic_error("scheme: wall slip and the Laplacian viscosity's wall velocity do not combine");
  if (sc.particleShifting) shifting_.emplace(settings_.numerics.particleShifting, settings_.numerics.spacing_m);
  auto [hydro, hydroTerms] = hydroSweep(kernel);
  const auto velocityGradient = [this, kernel, law](auto correct) {
    return [this, kernel, law, correct](double) {
      if (shifting_)
        velocityGradientPass(store_, neighbours_, kernel, law, correct, shifting_->riderFor(store_, kernel));
      else
        velocityGradientPass(store_, neighbours_, kernel, law, correct);
    };
  };
  struct Declared {
    const char* name;
    bool enabled;
    bool forces;
    std::function<void(double)> run;
    std::string detail = "";
    std::vector<Field> writes = {};  ///< the optional fields it writes: allocated when it runs
    std::vector<Field> haloReads = {};  ///< StepPass::haloReads
  };
  using F = Field;
  // What the fluid sweeps read of their neighbours j besides x_ij: V_j = m_j / rho_j and v_j.
  const std::vector<Field> volumeAndVelocity{F::Mass, F::DensityPred, F::VelocityPred};
  std::vector<Field> hydroReads{F::Mass, F::DensityPred, F::VelocityPred, F::Pressure};
  if (sc.stress) hydroReads.push_back(F::Stress);
  if (sc.artificialStress) hydroReads.push_back(F::ArtificialStress);
  if (sc.laplacianViscosity) hydroReads.push_back(F::NoSlipVelocity);
  // The step, in the order it runs. One entry a pass: its name, when the scheme runs it, whether it
  // is part of the force evaluation, what it does, the optional fields it writes, and the fields it
  // reads of halo particles.
  Declared table[] = {
      // Before the drift: the cell list (or, with stress, the step's neighbour list) is still the one
      // built on these positions, and a checkpoint between steps holds the unshifted state.
      {"particle_shifting", sc.particleShifting, false,
       [this, kernel](double dt) {
         if (scheme_.stress) shifting_->apply(store_, neighbours_, kernel, dt);
         else shifting_->apply(store_, *cells_, kernel, dt);
       },
       "", {}, {F::Mass, F::DensityPred}},
      {"transport_shift", sc.transportVelocity, false, [this](double dt) { transportShiftPass(store_, dt); }, "",
       {Field::TransportShift}},
      {"kick_drift", true, false,
       [this](double dt) {
         integrator_.kickDrift(store_, dt);
         handleEscapees();
       }},
      {"cell_list", true, true, [this](double) { rebuildCells(); }, "", {}, {F::Position}},
      {"neighbour_list", sc.neighbourList(), true, [this](double) { updateNeighbours(); }, "", {}, {F::Position}},
      // On this step's cell list: the wall and dummy particles the wall passes below visit.
      {"wall_activity", sc.walls, true, [this](double) { wallActivity_.update(store_, *cells_); }},
      {"equation_of_state", true, true, [this](double) { equationOfStatePass(store_, eos_); }, "", {}, {F::DensityPred}},
      {"wall_pressure", sc.walls, true,
       [this, kernel, g](double) {
         wallPressurePass(store_, *cells_, wallActivity_, kernel, eos_, g, settings_.physics.clampWallPressure);
       },
       "", {}, {F::Pressure, F::DensityPred}},
      // Before the sweeps that read the walls' velocities.
      {"wall_slip", sc.wallSlip, true, [this, kernel](double) { wallSlip_->apply(store_, *cells_, wallActivity_, kernel); },
       "", {}, volumeAndVelocity},
      // With shifting, the sweep also sums the concentration gradient of the next step's shift:
      // its pairs and positions are the ones that shift sees (one walk over the pairs fewer).
      sc.gradientCorrection ? Declared{"velocity_gradient", sc.stress, true, velocityGradient(std::true_type{}),
                                       sc.particleShifting ? "corrected+concentration_gradient" : "corrected",
                                       law.writes(), volumeAndVelocity}
                            : Declared{"velocity_gradient", sc.stress, true, velocityGradient(std::false_type{}),
                                       sc.particleShifting ? "concentration_gradient" : "", law.writes(), volumeAndVelocity},
      {"wall_stress", sc.stress && sc.walls, true, [this, kernel, law](double) { wallStressPass(store_, *cells_, wallActivity_, kernel, law); },
       "", law.writes(), volumeAndVelocity},
      // On the stress the momentum equation sees: the law's (fluid, walls, dummies) and the pressure.
      {"artificial_stress", sc.artificialStress, true,
       [this](double) { artificialStressPass(store_, wallActivity_, settings_.numerics.artificialStress); }, "",
       {Field::ArtificialStress}, {F::Stress}},
      {"wall_velocity", sc.laplacianViscosity, true,
       [this, kernel](double) { wallVelocity_->apply(store_, *cells_, wallActivity_, kernel); },
       sc.wallVelocitySlip ? "navier_slip" : "", {Field::NoSlipVelocity}, {F::VelocityPred}},
      {"hydro", true, true, hydro, hydroTerms, sc.energy ? std::vector<Field>{Field::EnergyRate} : std::vector<Field>{},
       hydroReads},
      // After the hydro sweep, which sets dv/dt: the surface force adds to it.
      {"surface_normal", sc.surfaceTension, true, [this, kernel](double) { surfaceNormalPass(store_, neighbours_, kernel); },
       "", {Field::ColourGradient, Field::SurfaceFlag}, {F::Mass, F::DensityPred}},
      {"surface_normal_smoothing", sc.surfaceTension, true,
       [this, kernel](double) { surfaceNormalSmoothingPass(store_, neighbours_, kernel); }, "", {Field::SurfaceNormal},
       {F::Mass, F::DensityPred, F::ColourGradient}},
      // On the smoothed normals, before the curvature is taken of them.
      {"contact_angle", sc.contactAngle, true, [this, kernel](double) { contactAngle_->apply(store_, *cells_, kernel); },
       "", {Field::ContactLine}},
      {"surface_curvature", sc.surfaceTension, true,
       [this, kernel, depth = sc.surfaceTension ? SurfaceDepth::forKernel<D>(kernel) : SurfaceDepth{}](double) {
         surfaceCurvaturePass(store_, neighbours_, kernel, depth);
       },
       "", {Field::Curvature}, {F::Mass, F::DensityPred, F::SurfaceNormal, F::SurfaceFlag}},
      {"surface_tension", sc.surfaceTension, true,
       [this, kernel](double) { surfaceTensionPass(store_, neighbours_, kernel, settings_.physics.surfaceTension_Nm); },
       "", {}, {F::SurfaceFlag, F::Curvature}},
      // Range h_c = the kernel's support, the cell list's cutoff; n = 1 / dx^D, the lattice's.
      {"cohesion", sc.cohesion, true,
       [this, force = kernels::TartakovskyMeakinCohesion<D>::forSurfaceTension(
                settings_.physics.surfaceTension_Nm, 1.0 / std::pow(settings_.numerics.spacing_m, D), kernel.support())](double) {
         cohesionPass(store_, *cells_, force);
       }},
      // Reads this drift's shift: before the new a~.
      {"transport_stress", sc.transportVelocity, true, [this, kernel](double) { transportStressPass(store_, neighbours_, kernel); },
       "", {}, {F::Mass, F::DensityPred, F::VelocityPred, F::TransportShift}},
      {"transport_acceleration", sc.transportVelocity, true,
       [this, kernel](double) { transportAccelerationPass(store_, neighbours_, kernel, transportPressure_Pa_); }, "",
       {Field::TransportAcceleration}, {F::Mass, F::DensityPred}},
      {"kick", true, false, [this](double dt) { integrator_.kick(store_, dt); }},
  };
  for (Declared& p : table) {
    if (!p.enabled) continue;
    for (Field f : p.writes) activate(f);
    step_.push_back(StepPass{p.name, p.detail, p.forces, std::move(p.run), std::move(p.haloReads)});
  }
}

namespace {

/// A compile-time term: `on` if the scheme uses it, else `off`; the variant holds the policy.
template <class Off, class On>
std::variant<Off, On> term(bool used, On on, Off off = {}) {
  if (used) return on;
  return off;
}

/// The divergence of the deviatoric stress in the momentum equation (the velocity-gradient pass
/// and the law compute tau); a viscous form beside the Laplacian one.
struct StressDivergence {};
/// The same with Monaghan's artificial stress in the pair term (passes/artificial_stress.hpp): a
/// fourth viscous form rather than a term of its own, so that it adds the stress form's sweeps
/// once more, not the whole product of the sweep's terms again.
template <class Kernel>
struct StressDivergenceWithArtificialStress {
  ArtificialStressWeight<Kernel> weight;
};

}  // namespace

template <int D>
template <class Kernel>
std::pair<std::function<void(double)>, std::string> Simulation<D>::hydroSweep(const Kernel& kernel) {
  const Scheme& sc = scheme_;
  const PhysicsSettings& ph = settings_.physics;
  using std::false_type, std::true_type;
  // The sweep's terms, one variant each: std::visit compiles one sweep per combination and picks
  // this scheme's, once. A new term is one more line here and one more parameter below.
  const auto artificial = term<kernels::NoArtificialViscosity>(
      sc.artificialViscosity, kernels::MonaghanViscosity{ph.avAlpha, ph.avBeta, ph.soundSpeed_ms, h_});
  using WithArtificialStress = StressDivergenceWithArtificialStress<Kernel>;
  const std::variant<kernels::NoLaplacianViscosity, kernels::LaplacianViscosity, StressDivergence, WithArtificialStress>
      viscous = sc.artificialStress
                    ? decltype(viscous){WithArtificialStress{{kernel, settings_.numerics.spacing_m}}}
                : sc.stress ? decltype(viscous){StressDivergence{}}
                : sc.laplacianViscosity ? decltype(viscous){kernels::LaplacianViscosity{ph.viscosity_Pas, h_}}
                                        : decltype(viscous){kernels::NoLaplacianViscosity{}};
  const auto diffusion = term<kernels::NoDensityDiffusion>(
      sc.densityDiffusion,
      kernels::DeltaSphDensityDiffusion(ph.densityDiffusion, h_, ph.soundSpeed_ms, ph.density_kgm3));
  const auto gravity = term<false_type>(sc.gravity, true_type{});
  const auto energy = term<false_type>(sc.energy, true_type{});

  auto sweep = std::visit(
      [this, kernel](const auto& visc, const auto& viscousForm, const auto& diffusion, auto gravity, auto energy) {
        using Viscous = std::decay_t<decltype(viscousForm)>;
        constexpr bool kArtificialStress = std::is_same_v<Viscous, WithArtificialStress>;
        constexpr bool kStress = std::is_same_v<Viscous, StressDivergence> || kArtificialStress;
        using Laplacian = std::conditional_t<kStress, kernels::NoLaplacianViscosity, Viscous>;
        using Artificial = std::conditional_t<kArtificialStress, ArtificialStressWeight<Kernel>, NoArtificialStress>;
        using Terms = HydroTerms<kStress, decltype(gravity)::value, decltype(energy)::value>;
        Laplacian laplacian{};
        if constexpr (!kStress) laplacian = viscousForm;
        Artificial artificial = [&] {
          if constexpr (kArtificialStress) return viscousForm.weight;
          else return NoArtificialStress{};
        }();
        return std::function<void(double)>([this, kernel, visc, laplacian, diffusion, artificial](double) {
          const Vec3& g = settings_.physics.gravity_ms2;
          if constexpr (kStress)  // the neighbour list is built for the velocity gradient: reuse it
            hydroPass<D, Terms>(store_, neighbours_, kernel, visc, laplacian, g, diffusion, artificial);
          else
            hydroPass<D, Terms>(store_, *cells_, kernel, visc, laplacian, g, diffusion);
        });
      },
      artificial, viscous, diffusion, gravity, energy);

  // One sweep computes continuity, momentum and energy; its label lists the terms.
  std::string terms = sc.densityDiffusion ? "continuity+density_diffusion+pressure" : "continuity+pressure";
  if (sc.stress) terms += "+stress";
  if (sc.artificialStress) terms += "+artificial_stress";
  if (sc.laplacianViscosity) terms += "+laplacian_viscosity";
  if (sc.artificialViscosity) terms += "+artificial_viscosity";
  if (sc.gravity) terms += "+gravity";
  if (sc.energy) terms += "+energy";
  return {std::move(sweep), terms};
}

template <int D>
void Simulation<D>::activate(Field f) {
  if (!store_.isActive(f)) store_.activate(f);
  // A rate comes with the field it evolves, and that with its predicted copy.
  for (const FieldInfo& e : kFields) {
    if (e.role != Role::Evolved || e.rate != f) continue;
    if (!store_.isActive(e.field)) store_.activate(e.field);
    if (e.predicted != Field::Count && !store_.isActive(e.predicted)) store_.activate(e.predicted);
  }
}

template <int D>
void Simulation<D>::rebuildCells() {
  // Keep fluid particles in cell order so neighbours are near in memory; the order comes from
  // the previous build, which is still nearly right after a few steps.
  // Not with a halo: its exchange names owned rows, which a permutation would move under it (a
  // distributed run's redistribution renews both).
  if (steps_ > 0 && steps_ % kReorderInterval == 0 && store_.nHalo == 0) {
    std::vector<Eigen::Index> order;
    order.reserve(static_cast<std::size_t>(store_.nOwned()));
    const ParticleRange owned = store_.owned();
    // In the order of cells_ with a skin too, not of the list's wider cells: the permutation,
    // and with it the pairs' j order, then depends neither on the skin nor on when the list was
    // last built (a resumed run permutes as the uninterrupted one).
    for (std::int32_t j : cells_->sorted())
      if (owned.contains(j)) order.push_back(j);
    if (static_cast<Eigen::Index>(order.size()) == store_.nOwned()) {
      store_.permuteFluid(order);
      listStale_ = true;
    }
  }
  cells_->build(store_);
}

template <int D>
void Simulation<D>::updateNeighbours() {
  if (!listCells_) {
    neighbours_.build(store_, *cells_);
    ++neighbourBuilds_;
    return;
  }
  // With several ranks the largest displacement is every rank's (a halo particle moves on its
  // owner): a rank whose own list is stale counts as infinitely far, so that every rank takes
  // part in the reduction and rebuilds alike.
  if (!listStale_ || comm_.size() > 1) {
    std::array<double, D> period{};
    for (int d = 0; d < D; ++d)
      if (settings_.domain.periodic[d]) period[d] = settings_.domain.max[d] - settings_.domain.min[d];
    LargestDisplacement2<D> moved{store_.x(), listPositions_, period};
    if (listStale_) moved.value = std::numeric_limits<double>::infinity();
    else moved = reduceOver(store_.owned(), moved);
    moved.across(comm_);
    const double halfSkin_m = 0.5 * settings_.numerics.neighbourSkin_dx * settings_.numerics.spacing_m;
    if (moved.value <= halfSkin_m * halfSkin_m) return;
  }
  buildSkinnedNeighbours();
}

template <int D>
void Simulation<D>::buildSkinnedNeighbours() {
  listCells_->build(store_);
  neighbours_.buildWithSkin(store_, *listCells_, 2.0 * h_);
  for (int d = 0; d < D; ++d) listPositions_[d] = store_.x()[d].head(store_.nOwned());
  listStale_ = false;
  ++neighbourBuilds_;
}

template <int D>
void Simulation<D>::computeDerivatives() {
  for (StepPass& p : step_)
    if (p.forces) {
      ScopedTimer t(p.seconds);
      p.run(0.0);
    }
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
  dropped_.clear();
  for (StepPass& p : step_) {
    ScopedTimer t(p.seconds);
    if (haloExchange_ && !p.haloReads.empty()) haloExchange_(p, store_);
    p.run(dt);
  }
  time_s_ += dt;
  ++steps_;
  return std::move(dropped_);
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
  cells_->build(store_);
  wallActivity_.reset();  // the saved boundary values are not those the last visits left
  if (shifting_) shifting_->forgetSums();  // summed on the scene's store, not the saved one
  listStale_ = true;
  // The shifting pass reads the list first. (A skinned list built here takes the pairs in j order,
  // as the uninterrupted run's list does, so the sums come out as the uninterrupted run's.)
  if (scheme_.particleShifting && scheme_.stress) updateNeighbours();
}

template <int D>
void Simulation<D>::handleEscapees() {
  ParticleStore<D>& s = store_;
  const ParticleRange fluid = s.owned();
  Eigen::Index outside = 0;
#pragma omp parallel for schedule(static) reduction(+ : outside) if (fluid.size() >= kMinParallelStreaming)
  for (Eigen::Index i = fluid.begin; i < fluid.end; ++i) outside += wrapIntoDomain(i) ? 0 : 1;
  if (outside == 0) return;
  std::vector<Eigen::Index> out;
  for (Eigen::Index i = fluid.begin; i < fluid.end; ++i)
    if (!wrapIntoDomain(i)) out.push_back(i);  // (already wrapped: a second call leaves x as is)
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
  listStale_ = true;
  dropped_ = std::move(ids);
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace sph
