#pragma once
/// @file simulation.hpp
/// @brief Advances a scene in time: kick-drift-kick leapfrog with one force evaluation a step.
///
/// Scheme (velocity Verlet; the hydrodynamic forces see a predicted velocity and density, as in
/// GADGET-2, Springel 2005, because viscosity and continuity depend on v):
///   v_{n+1/2} = v_n + dt/2 a_n,     rho_{n+1/2} = rho_n + dt/2 (drho/dt)_n,   (e likewise)
///   x_{n+1}   = x_n + dt v_{n+1/2}
///   v*_{n+1}  = v_{n+1/2} + dt/2 a_n, rho* likewise          (what the passes see)
///   a_{n+1}, (drho/dt)_{n+1} = passes(x_{n+1}, v*, rho*)
///   v_{n+1}   = v_{n+1/2} + dt/2 a_{n+1}, rho_{n+1} likewise
/// Symplectic and time-reversible for the conservative (pressure) part, second order overall,
/// and it needs one neighbour sweep per pass per step, half of a predictor-corrector.
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/integrator.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/passes/contact_angle.hpp"
#include "engine/passes/particle_shifting.hpp"
#include "engine/passes/wall_activity.hpp"
#include "engine/passes/wall_slip.hpp"
#include "engine/passes/wall_velocity.hpp"
#include "engine/particle_store.hpp"
#include "engine/scheme.hpp"
#include "engine/settings.hpp"
#include "engine/time_step.hpp"
#include "kernels/tait.hpp"

namespace sph {

/// Fluid particles left the domain box and the case says stop.
class DomainExitError : public std::runtime_error {
 public:
  DomainExitError(const std::string& what, std::vector<std::int64_t> ids)
      : std::runtime_error(what), ids_(std::move(ids)) {}
  const std::vector<std::int64_t>& ids() const { return ids_; }

 private:
  std::vector<std::int64_t> ids_;
};

/// One pass of the step, as the step table (Simulation::buildStep) declares it.
struct StepPass {
  std::string name;    ///< as it is timed and reported
  std::string detail;  ///< its compile-time terms or variant, for `sph info` (empty if none)
  bool forces;         ///< part of the force evaluation (run once more at set-up, for the initial rates)
  std::function<void(double dt_s)> run;
  /// The fields it reads of halo particles (as their neighbours, or as its own input over
  /// fluid()), each as the particle's owner has it at this point of the step: what a halo
  /// exchange brings up to date before the pass runs (docs/mpi.md). Position, brought before the
  /// cell list, holds for the rest of the step. Empty: it reads nothing of the halo.
  std::vector<Field> haloReads;
  double seconds = 0.0;  ///< wall-clock time spent in it so far

  /// name(detail), as `sph info` lists it.
  std::string label() const { return detail.empty() ? name : name + "(" + detail + ")"; }
};

template <int D>
class Simulation {
 public:
  /// Takes the scene's particles; computes the derivatives of the initial state. The scheme
  /// (which passes and terms run) follows from the settings unless one is given, e.g. a term
  /// forced on with a zero coefficient (tests compare that against the term switched off).
  Simulation(const Settings& settings, ParticleStore<D> store,
             std::optional<Scheme> scheme = std::nullopt);
  // The step table's passes hold `this`: a copied or moved simulation would run its passes on the
  // original.
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const ParticleStore<D>& store() const { return store_; }
  const Settings& settings() const { return settings_; }
  const Scheme& scheme() const { return scheme_; }
  double time() const { return time_s_; }
  long steps() const { return steps_; }
  double smoothingLength() const { return h_; }
  /// The passes this scene's step runs, in order, each with the time spent in it so far.
  const std::vector<StepPass>& step() const { return step_; }
  /// The neighbour list (empty unless the scheme has two fluid sweeps, see neighbours_).
  const NeighbourList<D>& neighbours() const { return neighbours_; }
  /// How many times the neighbour list has been built (with a skin: fewer than the steps).
  long neighbourBuilds() const { return neighbourBuilds_; }
  /// Bytes the neighbour list keeps from step to step: the list, and with a skin the build
  /// positions and its cell list's two indices per particle.
  std::size_t neighbourBytes() const {
    std::size_t bytes = neighbours_.bytesAllocated();
    for (const auto& x : listPositions_) bytes += static_cast<std::size_t>(x.size()) * sizeof(double);
    if (listCells_) bytes += 2 * sizeof(std::int32_t) * static_cast<std::size_t>(store_.size());
    return bytes;
  }
  /// Bytes the simulation keeps from step to step: the store, the cell list's two indices per
  /// particle (its cell starts are per cell, not counted), the neighbour list, the wall activity
  /// and the shift's scratch arrays.
  std::size_t bytesAllocated() const {
    return store_.bytesAllocated() + 2 * sizeof(std::int32_t) * static_cast<std::size_t>(store_.size()) +
           neighbourBytes() + wallActivity_.bytesAllocated() + (shifting_ ? shifting_->bytesAllocated() : 0);
  }
  /// The neighbour grid as last built (on the current positions, in the store's order).
  const CellList<D>& cells() const { return *cells_; }
  /// The wall and dummy particles the wall passes visit this step.
  const WallActivity<D>& wallActivity() const { return wallActivity_; }

  /// Stability limits of the current state.
  StepLimits limits() const { return stepLimits(store_, settings_, comm_); }
  /// The step the next advance() will take: the fixed one, or safety x the current limit.
  double nextStep() const;

  /// Called before each pass that reads halo fields (StepPass::haloReads), with the pass and the
  /// store: a halo exchange. Unset (a single process), nothing is called.
  using HaloExchange = std::function<void(const StepPass& pass, ParticleStore<D>& store)>;
  void setHaloExchange(HaloExchange exchange) { haloExchange_ = std::move(exchange); }
  /// The ranks this simulation is one domain of: the time step's limits and the skinned list's
  /// largest displacement are then taken over all of them (collectives: every rank must call
  /// nextStep(), limits() and advance() alike). The single process by default.
  void setCommunicator(const Communicator& comm) { comm_ = comm; }

  /// Advance one step of `dt` seconds. Fluid particles that leave the domain are dropped
  /// (their ids returned) or, under ExitPolicy::Error, a DomainExitError is thrown after the
  /// step, with the state left as it was when they left.
  std::vector<std::int64_t> advance(double dt);

  /// Continue from a saved state (a checkpoint): the store as it was after step `steps` at
  /// `time_s`, with its derivatives and predicted fields. Only the cell list is rebuilt, on the
  /// saved positions in the saved order, which is what the uninterrupted run holds at that point
  /// (its next cell-order permutation reads it), so the run goes on bit for bit. A skinned
  /// neighbour list is rebuilt at the next step: its pairs in j order make the sums those of the
  /// uninterrupted run's older list. Throws
  /// std::invalid_argument if the store's fields do not match this scheme's.
  void restore(ParticleStore<D> store, double time_s, long steps);

 private:
  /// The step table: every pass declared once, with the scheme flag that enables it; the enabled
  /// ones become step_.
  template <class Kernel>
  void buildStep(const Kernel& kernel);
  /// The step table for this kernel and constitutive law (laws/).
  template <class Kernel, class Law>
  void buildStep(const Kernel& kernel, const Law& law);
  /// The hydro sweep with this scheme's compile-time terms (and its label's terms).
  template <class Kernel>
  std::pair<std::function<void(double)>, std::string> hydroSweep(const Kernel& kernel);
  /// Allocate an optional field a pass writes (and, for a rate, the field it evolves).
  void activate(Field f);
  /// The force passes alone (at set-up: the initial rates).
  void computeDerivatives();
  /// Keep fluid particles in cell order every kReorderInterval steps, then rebuild the cell list.
  void rebuildCells();
  /// The neighbour list on the current positions: rebuilt every step without a skin; with one,
  /// only when it is stale (the store permuted or shrunk, or a fluid particle moved more than
  /// half the skin since the last build).
  void updateNeighbours();
  /// Build the skinned list (listCells_, neighbours_) on the current positions and keep them.
  void buildSkinnedNeighbours();
  /// Wrap fluid particle i back into the box on periodic axes; false if it is outside the box
  /// (or its position is NaN).
  bool wrapIntoDomain(Eigen::Index i);
  /// After a drift: wrap the fluid particles on periodic axes, and drop those outside the box
  /// (domain.on_exit = "drop", their ids into dropped_) or throw DomainExitError ("error").
  void handleEscapees();

  Settings settings_;
  Scheme scheme_;
  ParticleStore<D> store_;
  double h_;
  double transportPressure_Pa_;  ///< p_b of the transport-velocity formulation (used only when on)
  kernels::Tait eos_;
  std::unique_ptr<CellList<D>> cells_;
  /// The fluid particles' neighbours, kept when two sweeps or more use them (stress on: velocity
  /// gradient and hydro; transport velocity on: its two passes); with one sweep, it scans the cell
  /// list directly. Rebuilt every step, or with a skin when stale (updateNeighbours).
  NeighbourList<D> neighbours_;
  /// With a skin (numerics.neighbour_skin > 0): the cells the list is built from (edge 2h + skin),
  /// the fluid positions it was built on, and whether it must be rebuilt whatever they say. Null
  /// and unused without a skin (the list is built from cells_ every step).
  std::unique_ptr<CellList<D>> listCells_;
  std::array<Eigen::ArrayXd, D> listPositions_;
  bool listStale_ = true;
  long neighbourBuilds_ = 0;
  LeapfrogIntegrator<D> integrator_;
  /// Particle shifting (numerics.particle_shifting > 0); empty when off.
  std::optional<ParticleShifting<D>> shifting_;
  /// Navier slip at the walls (boundary.slip_length > 0); empty when off.
  std::optional<WallSlip<D>> wallSlip_;
  /// The Laplacian viscosity's wall velocity, no-slip or slipping; empty with the stress form.
  std::optional<WallVelocity<D>> wallVelocity_;
  /// The contact angle at the walls (boundary.contact_angle); empty when not given.
  std::optional<ContactAngle<D>> contactAngle_;
  /// The wall and dummy particles the wall passes visit this step (the wall_activity pass).
  WallActivity<D> wallActivity_;
  std::vector<StepPass> step_;
  HaloExchange haloExchange_;  ///< empty in a single process
  Communicator comm_;          ///< the single process unless setCommunicator
  std::vector<std::int64_t> dropped_;  ///< ids of the fluid particles the current step dropped

  double time_s_ = 0.0;
  long steps_ = 0;
  static constexpr long kReorderInterval = 50;  ///< steps between cell-order permutations
};

extern template class Simulation<2>;
extern template class Simulation<3>;

}  // namespace sph
