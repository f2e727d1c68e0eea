#include "io/cli/run_case.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "engine/passes/surface_curvature.hpp"
#include "engine/diagnostics.hpp"
#include "engine/laws/log_conformation.hpp"
#include "engine/laws/oldroyd_b.hpp"
#include "engine/reduction.hpp"
#include "engine/scene_builder.hpp"
#include "engine/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/cli/omp_waiting.hpp"
#include "io/cli/stop_signal.hpp"
#include "io/pvd_series.hpp"
#include "io/timeseries.hpp"
#include "io/vtu_writer.hpp"

namespace sph::io {

namespace fs = std::filesystem;

namespace {

template <int D>
std::size_t bytesPerParticle(const Simulation<D>& sim) {
  return sim.bytesAllocated() / static_cast<std::size_t>(std::max<Eigen::Index>(sim.store().size(), 1));
}

template <int D>
void printScene(const CaseFile& c, const Simulation<D>& sim, std::FILE* out) {
  const auto& s = sim.store();
  const Settings& st = c.settings;
  const StepLimits lim = sim.limits();
  const double dt = sim.nextStep();
  fmt::print(out, "threads: {}, OpenMP waiting: {}\n", omp_get_max_threads(), ompWaitingDescription());
  fmt::print(out, "case {} ({}): {}D, {} fluid + {} wall + {} dummy = {} particles\n", c.name,
             c.sourceName, D, s.nFluid, s.nWall, s.nDummy, s.size());
  {
    // The lattice only approximates a curved shape: say by how much (a disc's area error is of
    // first order in dx with the default radius_margin; cases/README.md).
    double sampled = 0.0, shapes = 0.0;
    for (Eigen::Index i = 0; i < s.nFluid; ++i) sampled += s.m()[i] / s.rho()[i];
    for (const FluidBlock& b : st.fluids) {
      if (b.shape == FluidBlock::Shape::Ball) {
        shapes += D == 2 ? M_PI * b.radius_m * b.radius_m : 4.0 / 3.0 * M_PI * std::pow(b.radius_m, 3);
      } else {
        double v = 1.0;
        for (int a = 0; a < D; ++a) v *= b.max[a] - b.min[a];
        shapes += v;
      }
    }
    if (shapes > 0.0)
      fmt::print(out, "  fluid {}: {:.6g} m^{} (sum of m/rho) against {:.6g} m^{} in the blocks' shapes ({:+.2f}%)\n",
                 D == 2 ? "area" : "volume", sampled, D, shapes, D, 100.0 * (sampled / shapes - 1.0));
  }
  fmt::print(out, "  dx = {:.4g} m, h = {:.4g} m (h/dx = {}), kernel {}, c0 = {} m/s, eta = {} Pa s\n",
             st.numerics.spacing_m, sim.smoothingLength(), st.numerics.smoothingRatio,
             st.numerics.kernel == KernelType::CubicSpline ? "cubic_spline" : "wendland_c2",
             st.physics.soundSpeed_ms, st.physics.viscosity_Pas);
  if (const PhysicsSettings& ph = st.physics; ph.polymerViscosity_Pas > 0.0) {
    // Wi against the case's reference time: the flow's own time scale (cases/README.md, [case]).
    const bool logForm = ph.polymerForm == PolymerForm::LogConformation;
    fmt::print(out,
               "  Oldroyd-B polymer{}: eta_p = {} Pa s, lambda = {} s, beta = eta_s / (eta_s + eta_p) = {:.4g}, "
               "Wi = lambda / reference_time = {:.4g}, elastic wave speed c_e = {:.4g} m/s\n",
               logForm ? " (log-conformation form)" : "",
               ph.polymerViscosity_Pas, ph.relaxationTime_s,
               ph.viscosity_Pas / (ph.viscosity_Pas + ph.polymerViscosity_Pas),
               ph.relaxationTime_s / c.referenceTime_s, elasticWaveSpeed(ph));
    const double stableWi = logForm ? kLogConformationStableWeissenberg : kStressFormStableWeissenberg;
    if (const double wi = ph.relaxationTime_s / c.referenceTime_s; wi > stableWi)
      fmt::print(stderr,
                 "warning: Wi = {:.4g} is above {}, the largest Weissenberg number up to which the stability map ran "
                 "the planar visco-elastic drop to its end with the {} form (bench/results/stability_weissenberg.md): "
                 "the particle arrangement may break up (the tensile instability)\n",
                 wi, stableWi, logForm ? "log-conformation" : "plain stress");
  }
  if (const double sigma = st.physics.surfaceTension_Nm; sigma > 0.0) {
    // Under 5 spacings the surface layer (two rows) is a large part of the radius: on the Laplace
    // disc the curvature is 12% high at R/10 already (bench/results/surface_tension.md).
    for (std::size_t k = 0; k < st.fluids.size(); ++k)
      if (const FluidBlock& b = st.fluids[k];
          b.shape == FluidBlock::Shape::Ball && b.radius_m < kMinResolvedRadius_dx * st.numerics.spacing_m)
        fmt::print(stderr,
                   "warning: fluid[{}] radius = {} m is {:.3g} spacings, under {}: its surface curvature is not "
                   "resolved (physics.surface_tension)\n",
                   k, b.radius_m, b.radius_m / st.numerics.spacing_m, kMinResolvedRadius_dx);
  }
  fmt::print(out, "  time-step limits: {}\n", lim.describe());
  fmt::print(out, "  dt = {:.4g} s ({}), end = {} s: about {} steps\n", dt,
             st.time.fixedStep_s ? "fixed" : fmt::format("automatic, {} x limit", st.time.autoSafety),
             st.time.end_s, static_cast<long>(std::ceil(st.time.end_s / dt)));
  std::string passes, fields;
  for (const StepPass& p : sim.step()) passes += (passes.empty() ? "" : ", ") + p.label();
  for (const auto& f : sim.store().fieldNames()) fields += (fields.empty() ? "" : ", ") + f;
  fmt::print(out, "  passes: {}\n  fields: {}\n", passes, fields);
  fmt::print(out, "  memory: {} bytes/particle, {:.1f} MiB in all\n", bytesPerParticle(sim),
             bytesPerParticle(sim) * static_cast<double>(s.size()) / (1 << 20));
}

/// A fixed step above the stability limit is refused unless the case allows it.
template <int D>
std::optional<std::string> checkFixedStep(const CaseFile& c, const Simulation<D>& sim) {
  const auto& t = c.settings.time;
  if (!t.fixedStep_s) return std::nullopt;
  const StepLimits lim = sim.limits();
  if (*t.fixedStep_s <= lim.min() || t.allowUnstable) return std::nullopt;
  return fmt::format("{}: time.dt = {:.4g} s: exceeds the stability limit {:.4g} s ({} limit, {}; {}); "
                     "lower it, use dt = \"auto\", or set time.allow_unstable = true",
                     c.sourceName, *t.fixedStep_s, lim.min(), lim.binding(), bindingRule(lim, c.settings),
                     lim.describe());
}

/// Outputs of a run folder that cannot be written (full disk, read-only place): exit kOutputFailed.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Refuse to overwrite an earlier run unless forced; with --force remove only our own outputs.
void prepareOutputDir(const fs::path& dir, const std::string& caseName, bool force) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      throw CaseError("--out", {fmt::format("--out = {}: exists and is not a folder", dir.string())});
    if (!fs::is_empty(dir, ec)) {
      if (!force)
        throw CaseError("--out", {fmt::format("--out = {}: the folder holds an earlier run; choose another "
                                              "folder or pass --force to overwrite it", dir.string())});
      for (const char* name : {"frames", "timeseries.csv", "case.toml", kCheckpointFile}) fs::remove_all(dir / name, ec);
      fs::remove(dir / (caseName + ".pvd"), ec);
    }
  }
  fs::create_directories(dir / "frames", ec);
  if (ec)
    throw OutputError(fmt::format("--out = {}: cannot create the run folder: {}", dir.string(), ec.message()));
}

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s / 60) % 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

/// The run loop of `sph run` and `sph resume`: steps, output, health checks, checkpoints, signals.
template <int D>
class RunLoop {
 public:
  RunLoop(const CaseFile& c, const RunOptions& opt, Simulation<D>& sim, RunProgress progress)
      : c_(c), st_(c.settings), opt_(opt), sim_(sim), pr_(progress),
        pvd_(opt.outDir / (c.name + ".pvd")),
        series_(opt.outDir / "timeseries.csv", c.referenceTime_s, c.referenceLength_m),
        lastGoodTime_s_(sim.time()), lastGoodStep_(sim.steps()) {
    rememberGoodState();
    if (opt_.checkpointEvery) pr_.checkpointEvery = *opt_.checkpointEvery;
  }

  /// A fresh run: the t = 0 row and frame.
  void start() {
    pr_.dt_s = pr_.firstStep_s = sim_.nextStep();
    sample();
    writeFrame();
    pr_.nextFrame_s = c_.output.interval_s;
  }

  /// A resumed run: the outputs as the checkpoint recorded them (later ones are overwritten).
  void resumeFrom(std::vector<std::string> rows, std::vector<PvdSeries::Frame> frames) {
    series_.restoreRows(std::move(rows));
    pvd_.restoreFrames(std::move(frames));
    series_.write();
    pvd_.write();
  }

  int run();

 private:
  void sample() {
    FluidStats stats = measureFluid(sim_.store(), st_);
    stats.minPairDistanceOverDx = minPairDistance(sim_.store(), sim_.cells()) / st_.numerics.spacing_m;
    series_.add(sim_.time(), pr_.dt_s, stats);
    pr_.lastSample_s = sim_.time();
    while (pr_.nextSample_s <= sim_.time() + eps()) pr_.nextSample_s += c_.output.sampleInterval_s;
  }
  /// A frame of the current state, unless it is on disk already.
  void writeFrame() {
    if (sim_.time() <= pr_.lastFrame_s) return;
    writeFrameOf(frameView(sim_.store()), sim_.time(), {});
  }
  std::string writeFrameOf(FrameView<D> frame, double time_s, const std::vector<std::uint8_t>& flag) {
    const std::string rel = fmt::format("frames/{}_{:06}.vtu", c_.name, pr_.nextFrameIndex++);
    frame.polymerModulus_Pa = polymerModulus(st_.physics);  // for tau_p from a log-conformation
    writeVtu(frame, opt_.outDir / rel, time_s, VtuCompression::LZ4, flag);
    pvd_.add(time_s, rel);
    series_.write();
    pr_.lastFrame_s = time_s;
    return rel;
  }
  void writeCheckpointNow() {
    writeCheckpoint(opt_.outDir / kCheckpointFile, c_.resolvedToml, sim_.time(), sim_.steps(), sim_.store(), pr_,
                    series_.rowTexts(), pvd_.frames());
  }
  /// Runs the health monitor; on success remembers the state as the last good one.
  bool healthy() {
    // The step the state allows (not the last step of a run, cut short to land on time.end).
    auto pb = checkHealth(sim_.store(), st_, sim_.nextStep(), pr_.firstStep_s);
    if (!pb && st_.physics.surfaceTension_Nm > 0.0) {
      pb = checkClustering(sim_.store(), st_, sim_.cells());
      // Where the flow's inertia rules at the particle scale, the same flow clusters with sigma = 0,
      // which the monitor does not stop: say so once, and go on (the timeseries follows the pairs).
      // Judged by the speed the failure report's likely cause is (the last good state's), so the
      // two agree.
      if (pb && particleScaleWeber(st_, lastGoodVmax_ms_) >= 1.0) {
        if (!warnedInertialClustering_)
          std::fprintf(stderr, "\nwarning: step %ld, t = %.6g s: %s; not stopped: %s (later such pairs are not "
                       "reported; the timeseries' min_pair_distance_over_dx follows them)\n",
                       sim_.steps(), sim_.time(), pb->what.c_str(),
                       likelyCause(*pb, st_, sim_.limits(), sim_.nextStep(), lastGoodVmax_ms_).c_str());
        warnedInertialClustering_ = true;
        pb.reset();
      }
    }
    if (pb) {
      reportFailure(*pb);
      return false;
    }
    rememberGoodState();
    return true;
  }
  /// Keeps what a failure report needs of the current state: its frame arrays (not a whole
  /// store: about half the memory) and the two figures the likely cause is judged by.
  void rememberGoodState() {
    const ParticleStore<D>& s = sim_.store();
    lastGood_.assign(s);
    lastGoodLimits_ = stepLimits(s, st_);
    lastGoodVmax_ms_ = maxFluidSpeed(s);
    lastGoodTime_s_ = sim_.time();
    lastGoodStep_ = sim_.steps();
  }
  void reportFailure(const HealthProblem& pb);
  static double maxFluidSpeed(const ParticleStore<D>& s) {
    return std::sqrt(reduceOver(s.owned(), LargestNorm2<D>{s.v()}).value);
  }
  double eps() const { return 1e-9 * st_.time.end_s; }
  void progressLine(double start, double& lastReport, bool tty) const;
  void printSummary(int exitCode, double wall) const;

  const CaseFile& c_;
  const Settings& st_;
  const RunOptions& opt_;
  Simulation<D>& sim_;
  RunProgress pr_;
  PvdSeries pvd_;
  Timeseries series_;
  FrameCopy<D> lastGood_;  ///< the frame of the state at the last passed health check
  StepLimits lastGoodLimits_;
  double lastGoodVmax_ms_ = 0.0;  ///< its largest fluid speed
  bool warnedInertialClustering_ = false;  ///< a clustering pair where inertia rules has been reported
  double lastGoodTime_s_;
  long lastGoodStep_;
  /// Particles advanced, summed over this session's steps: all of them, and the fluid alone (the
  /// figure a large plate does not inflate).
  double particleSteps_ = 0.0, fluidParticleSteps_ = 0.0;
};

template <int D>
void RunLoop<D>::reportFailure(const HealthProblem& pb) {
  // The last good state is on disk (unless it is already), then the bad one with the culprits marked.
  const StepLimits& lim = lastGoodLimits_;
  const double vmax = lastGoodVmax_ms_;
  std::string goodFrame = "already written";
  if (lastGoodTime_s_ > pr_.lastFrame_s) goodFrame = writeFrameOf(lastGood_.view(), lastGoodTime_s_, {});
  std::vector<std::uint8_t> flag(static_cast<std::size_t>(sim_.store().size()), 0);
  for (Eigen::Index i : pb.indices) flag[static_cast<std::size_t>(i)] = 1;
  std::string badFrame = "not written";
  if (sim_.time() > pr_.lastFrame_s) badFrame = writeFrameOf(frameView(sim_.store()), sim_.time(), flag);
  std::fprintf(stderr,
               "\nerror: the run failed its health check at step %ld, t = %.6g s (T = %.4f): %s.\n"
               "  likely cause: %s.\n"
               "  last good state: step %ld, t = %.6g s (frame %s); the failing state with the particles at "
               "fault marked by the array health_flag = 1: frame %s\n",
               sim_.steps(), sim_.time(), sim_.time() / c_.referenceTime_s, pb.what.c_str(),
               likelyCause(pb, st_, lim, pr_.dt_s, vmax).c_str(), lastGoodStep_, lastGoodTime_s_, goodFrame.c_str(),
               badFrame.c_str());
}

template <int D>
void RunLoop<D>::progressLine(double start, double& lastReport, bool tty) const {
  const double now = omp_get_wtime();
  if (opt_.quiet || now - lastReport <= (tty ? 0.25 : 30.0)) return;
  const double rate = sim_.steps() / (now - start);
  const double eta = (st_.time.end_s - sim_.time()) / std::max(pr_.dt_s, 1e-300) / rate;
  const std::string line = fmt::format("step {} t = {:.5g} s T = {:.4f} {:.0f} steps/s ETA {}", sim_.steps(),
                                       sim_.time(), sim_.time() / c_.referenceTime_s, rate, formatDuration(eta));
  if (tty) std::fprintf(stderr, "\r%-78s", line.c_str());
  else std::fprintf(stderr, "%s\n", line.c_str());
  lastReport = now;
}

template <int D>
int RunLoop<D>::run() {
  const double end = st_.time.end_s;
  const long healthEvery = std::max<long>(1, st_.health.interval_steps);
  const bool tty = !opt_.quiet && isatty(fileno(stderr));
  const double start = omp_get_wtime();
  double lastReport = start;
  int exitCode = kOk;
  bool failed = false;
  installStopHandlers();

  while (sim_.time() < end - eps()) {
    if (opt_.maxSteps && sim_.steps() >= *opt_.maxSteps) break;
    pr_.dt_s = std::min(sim_.nextStep(), end - sim_.time());
    if (st_.time.fixedStep_s && !pr_.unstableWarned && !st_.time.allowUnstable &&
        pr_.dt_s > 1.0001 * sim_.limits().min()) {
      std::fprintf(stderr, "\nwarning: t = %.6g s: fixed dt %.4g s now exceeds the stability limit (%s)\n",
                   sim_.time(), pr_.dt_s, sim_.limits().describe().c_str());
      pr_.unstableWarned = true;
    }
    try {
      const auto ids = sim_.advance(pr_.dt_s);
      particleSteps_ += static_cast<double>(sim_.store().size());
      fluidParticleSteps_ += static_cast<double>(sim_.store().nOwned());
      if (!ids.empty()) {
        pr_.dropped += static_cast<long>(ids.size());
        std::string list;
        for (std::size_t k = 0; k < ids.size() && k < 10; ++k) list += fmt::format("{}{}", k ? ", " : "", ids[k]);
        std::fprintf(stderr, "\nwarning: t = %.6g s: %zu fluid particle(s) left the domain box and were "
                     "dropped (ids %s%s); %ld dropped so far\n", sim_.time(), ids.size(), list.c_str(),
                     ids.size() > 10 ? ", ..." : "", pr_.dropped);
      }
    } catch (const DomainExitError& e) {
      // The escapees are still in the store (mid-step): the health check names and marks them.
      if (healthy()) std::fprintf(stderr, "\nerror: %s\n", e.what());
      exitCode = kRunFailed;
      failed = true;
      break;
    }
    if (sim_.store().nOwned() == 0) {
      std::fprintf(stderr, "\nerror: t = %.6g s: no fluid particle is left in the domain\n", sim_.time());
      exitCode = kRunFailed;
      break;
    }
    const bool frameDue = sim_.time() >= pr_.nextFrame_s - eps();
    const bool checkpointDue = pr_.checkpointEvery > 0 && sim_.steps() % pr_.checkpointEvery == 0;
    // Nothing unchecked reaches the disk: frames and checkpoints only after a passed check.
    if ((sim_.steps() % healthEvery == 0 || frameDue || checkpointDue || stopSignal()) && !healthy()) {
      exitCode = kRunFailed;
      failed = true;
      break;
    }
    if (sim_.time() >= pr_.nextSample_s - eps()) sample();
    if (frameDue) {
      writeFrame();
      while (pr_.nextFrame_s <= sim_.time() + eps()) pr_.nextFrame_s += c_.output.interval_s;
    }
    if (checkpointDue) writeCheckpointNow();
    if (stopSignal()) {
      exitCode = kInterrupted;
      break;
    }
    progressLine(start, lastReport, tty);
  }
  if (tty) std::fprintf(stderr, "\n");
  // The final state is checked too before it lands on disk.
  if (!failed && exitCode != kRunFailed && !healthy()) {
    exitCode = kRunFailed;
    failed = true;
  }
  if (failed) {
    series_.write();
  } else {
    // The last state lands on disk, with a checkpoint to go on from when asked for (or stopped).
    if (sim_.time() > pr_.lastSample_s) sample();
    writeFrame();
    if (pr_.checkpointEvery > 0 || exitCode == kInterrupted) writeCheckpointNow();
  }
  if (exitCode == kInterrupted)
    std::fprintf(stderr, "stopped by signal %d after step %ld; wrote a frame and %s; continue with: sph resume %s\n",
                 stopSignal(), sim_.steps(), (opt_.outDir / kCheckpointFile).c_str(), opt_.outDir.c_str());
  printSummary(exitCode, omp_get_wtime() - start);
  return exitCode;
}

template <int D>
void RunLoop<D>::printSummary(int exitCode, double wall) const {
  std::printf("%s at t = %.6g s (T = %.4f) after %ld steps\n", exitCode == kOk ? "finished" : "stopped",
              sim_.time(), sim_.time() / c_.referenceTime_s, sim_.steps());
  std::printf("wall time %.2f s, %.3g particle-steps/s (%d threads), %.3g fluid particle-steps/s, %ld frames in %s\n",
              wall, particleSteps_ / std::max(wall, 1e-9), omp_get_max_threads(),
              fluidParticleSteps_ / std::max(wall, 1e-9), pr_.nextFrameIndex, opt_.outDir.c_str());
  std::printf("pass times (s):");
  for (const StepPass& p : sim_.step()) std::printf("%s %s %.2f", &p == &sim_.step().front() ? "" : ",", p.name.c_str(), p.seconds);
  std::printf("\n");
  if (pr_.dropped > 0) std::printf("%ld fluid particle(s) left the domain and were dropped\n", pr_.dropped);
}

template <int D>
int runTyped(const CaseFile& c, const RunOptions& opt) {
  const Settings& st = c.settings;
  Simulation<D> sim(st, buildScene<D>(st));
  if (auto problem = checkFixedStep(c, sim)) {
    std::fprintf(stderr, "error: %s\n", problem->c_str());
    return kBadInput;
  }
  prepareOutputDir(opt.outDir, c.name, opt.force);
  try {
    writeFileAtomically(opt.outDir / "case.toml", c.resolvedToml);
  } catch (const std::runtime_error& e) {
    throw OutputError(e.what());
  }
  printScene(c, sim, stdout);
  std::fflush(stdout);
  RunLoop<D> loop(c, opt, sim, RunProgress{});
  loop.start();
  return loop.run();
}

template <int D>
int resumeTyped(const std::filesystem::path& dir, const RunOptions& opt) {
  const fs::path file = dir / kCheckpointFile;
  Checkpoint<D> ck = readCheckpoint<D>(file);
  const CaseFile c = parseCase(ck.resolvedToml, file.string());
  Simulation<D> sim(c.settings, buildScene<D>(c.settings));
  try {
    sim.restore(std::move(ck.store), ck.time_s, ck.steps);
  } catch (const std::invalid_argument& e) {
    throw CheckpointError(fmt::format("{}: {}", file.string(), e.what()));
  }
  printScene(c, sim, stdout);
  std::printf("resuming from %s: step %ld, t = %.6g s (T = %.4f)\n", file.c_str(), sim.steps(), sim.time(),
              sim.time() / c.referenceTime_s);
  std::fflush(stdout);
  RunOptions o = opt;
  o.outDir = dir;
  RunLoop<D> loop(c, o, sim, ck.progress);
  loop.resumeFrom(std::move(ck.timeseriesRows), std::move(ck.frames));
  return loop.run();
}

template <int D>
int infoTyped(const CaseFile& c) {
  Simulation<D> sim(c.settings, buildScene<D>(c.settings));
  printScene(c, sim, stdout);
  if (auto problem = checkFixedStep(c, sim)) {
    std::fprintf(stderr, "error: %s\n", problem->c_str());
    return kBadInput;
  }
  return kOk;
}

}  // namespace

int infoCase(const CaseFile& c) {
  try {
    return c.settings.dimension == 2 ? infoTyped<2>(c) : infoTyped<3>(c);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "error: %s: %s\n", c.sourceName.c_str(), e.what());
    return kBadInput;
  }
}

int runCase(const CaseFile& c, const RunOptions& options) {
  try {
    return c.settings.dimension == 2 ? runTyped<2>(c, options) : runTyped<3>(c, options);
  } catch (const SceneError& e) {
    std::fprintf(stderr, "error: %s: %s\n", c.sourceName.c_str(), e.what());
    return kBadInput;
  } catch (const CaseError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const std::runtime_error& e) {
    // Only the writers throw plain runtime_errors here: the run folder cannot take the output.
    std::fprintf(stderr, "error: output: %s\n", e.what());
    return kOutputFailed;
  }
}

int resumeRun(const std::filesystem::path& dir, const RunOptions& options) {
  try {
    const fs::path file = dir / kCheckpointFile;
    return checkpointDimension(file) == 2 ? resumeTyped<2>(dir, options) : resumeTyped<3>(dir, options);
  } catch (const CheckpointError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const CaseError& e) {
    std::fprintf(stderr, "error: the case stored in the checkpoint: %s\n", e.what());
    return kBadInput;
  } catch (const SceneError& e) {
    std::fprintf(stderr, "error: the case stored in the checkpoint: %s\n", e.what());
    return kBadInput;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "error: output: %s\n", e.what());
    return kOutputFailed;
  }
}

}  // namespace sph::io
