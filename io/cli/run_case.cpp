#include "io/cli/run_case.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "engine/diagnostics.hpp"
#include "engine/scene_builder.hpp"
#include "engine/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/pvd_series.hpp"
#include "io/timeseries.hpp"
#include "io/vtu_writer.hpp"

namespace sph::io {

namespace fs = std::filesystem;

namespace {

/// Steps between health checks: cheap, but no need to scan every step.
constexpr long kHealthInterval = 20;

template <int D>
std::size_t bytesPerParticle(const Simulation<D>& sim) {
  const auto& s = sim.store();
  // Cell list: cell index + sorted index per particle (the cell starts are per cell, not counted).
  const std::size_t cellList = 2 * sizeof(std::int32_t) * static_cast<std::size_t>(s.size());
  return (s.bytesAllocated() + cellList + sim.neighbours().bytesAllocated()) / static_cast<std::size_t>(std::max<Eigen::Index>(s.size(), 1));
}

template <int D>
void printScene(const CaseFile& c, const Simulation<D>& sim, std::FILE* out) {
  const auto& s = sim.store();
  const Settings& st = c.settings;
  const StepLimits lim = sim.limits();
  const double dt = sim.nextStep();
  fmt::print(out, "case {} ({}): {}D, {} fluid + {} wall + {} dummy = {} particles\n", c.name,
             c.sourceName, D, s.nFluid, s.nWall, s.nDummy, s.size());
  fmt::print(out, "  dx = {:.4g} m, h = {:.4g} m (h/dx = {}), kernel {}, c0 = {} m/s, eta = {} Pa s\n",
             st.numerics.spacing_m, sim.smoothingLength(), st.numerics.smoothingRatio,
             st.numerics.kernel == KernelType::CubicSpline ? "cubic_spline" : "wendland_c2",
             st.physics.soundSpeed_ms, st.physics.viscosity_Pas);
  fmt::print(out, "  time-step limits: {}\n", lim.describe());
  fmt::print(out, "  dt = {:.4g} s ({}), end = {} s: about {} steps\n", dt,
             st.time.fixedStep_s ? "fixed" : fmt::format("automatic, {} x limit", st.time.autoSafety),
             st.time.end_s, static_cast<long>(std::ceil(st.time.end_s / dt)));
  std::string passes, fields;
  for (const auto& p : sim.scheme().passes()) passes += (passes.empty() ? "" : ", ") + p;
  for (const auto& f : sim.scheme().fields()) fields += (fields.empty() ? "" : ", ") + f;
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
  return fmt::format("{}: time.dt = {:.4g} s: exceeds the stability limit {:.4g} s ({} limit; {}); "
                     "lower it, use dt = \"auto\", or set time.allow_unstable = true",
                     c.sourceName, *t.fixedStep_s, lim.min(), lim.binding(), lim.describe());
}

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
      for (const char* name : {"frames", "timeseries.csv", "case.toml"}) fs::remove_all(dir / name, ec);
      fs::remove(dir / (caseName + ".pvd"), ec);
    }
  }
  fs::create_directories(dir / "frames", ec);
  if (ec)
    throw CaseError("--out", {fmt::format("--out = {}: cannot create the folder: {}", dir.string(), ec.message())});
}

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s / 60) % 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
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
  writeFileAtomically(opt.outDir / "case.toml", c.resolvedToml);
  std::printf("threads: %d\n", omp_get_max_threads());
  printScene(c, sim, stdout);
  std::fflush(stdout);

  PvdSeries pvd(opt.outDir / (c.name + ".pvd"));
  Timeseries series(opt.outDir / "timeseries.csv", c.referenceTime_s, c.referenceLength_m);
  long frame = 0;
  double lastFrame = -1.0;
  auto writeFrame = [&]() {
    if (sim.time() <= lastFrame) return;  // this state is already on disk
    lastFrame = sim.time();
    const std::string rel = fmt::format("frames/{}_{:06}.vtu", c.name, frame++);
    writeVtu(sim.store(), opt.outDir / rel, sim.time());
    pvd.add(sim.time(), rel);
    series.write();
  };

  const double end = st.time.end_s;
  const double eps = 1e-9 * end;
  double nextFrame = 0.0, nextSample = 0.0, dt = sim.nextStep();
  long dropped = 0;
  bool unstableWarned = false;
  const bool tty = !opt.quiet && isatty(fileno(stderr));
  const double start = omp_get_wtime();
  double lastReport = start;
  int exitCode = kOk;
  bool blownUp = false;

  double lastSample = -1.0;
  auto sample = [&]() {
    series.add(sim.time(), dt, measureFluid(sim.store(), st));
    lastSample = sim.time();
    while (nextSample <= sim.time() + eps) nextSample += c.output.sampleInterval_s;
  };
  sample();
  writeFrame();
  nextFrame = c.output.interval_s;

  while (sim.time() < end - eps) {
    if (opt.maxSteps && sim.steps() >= *opt.maxSteps) break;
    dt = std::min(sim.nextStep(), end - sim.time());
    if (st.time.fixedStep_s && !unstableWarned && !st.time.allowUnstable && dt > 1.0001 * sim.limits().min()) {
      std::fprintf(stderr, "\nwarning: t = %.6g s: fixed dt %.4g s now exceeds the stability limit (%s)\n",
                   sim.time(), dt, sim.limits().describe().c_str());
      unstableWarned = true;
    }
    try {
      const auto ids = sim.advance(dt);
      if (!ids.empty()) {
        dropped += static_cast<long>(ids.size());
        std::string list;
        for (std::size_t k = 0; k < ids.size() && k < 10; ++k) list += fmt::format("{}{}", k ? ", " : "", ids[k]);
        std::fprintf(stderr, "\nwarning: t = %.6g s: %zu fluid particle(s) left the domain box and were "
                     "dropped (ids %s%s); %ld dropped so far\n", sim.time(), ids.size(), list.c_str(),
                     ids.size() > 10 ? ", ..." : "", dropped);
      }
    } catch (const DomainExitError& e) {
      std::fprintf(stderr, "\nerror: %s\n", e.what());
      exitCode = kRunFailed;
      break;
    }
    if (sim.store().nFluid == 0) {
      std::fprintf(stderr, "\nerror: t = %.6g s: no fluid particle is left in the domain\n", sim.time());
      exitCode = kRunFailed;
      break;
    }
    if (sim.steps() % kHealthInterval == 0) {
      if (auto h = checkHealth(sim.store(), st.physics.density_kgm3)) {
        std::string list;
        for (std::size_t k = 0; k < h->ids.size(); ++k) list += fmt::format("{}{}", k ? ", " : "", h->ids[k]);
        std::fprintf(stderr, "\nerror: the run blew up at step %ld, t = %.6g s: %s (particle ids %s); "
                     "try a smaller time.dt or dt_safety, or more artificial viscosity\n",
                     sim.steps(), sim.time(), h->reason.c_str(), list.c_str());
        exitCode = kRunFailed;
        blownUp = true;
        break;
      }
    }
    if (sim.time() >= nextSample - eps) sample();
    if (sim.time() >= nextFrame - eps) {
      writeFrame();
      while (nextFrame <= sim.time() + eps) nextFrame += c.output.interval_s;
    }
    const double now = omp_get_wtime();
    if (!opt.quiet && (now - lastReport > (tty ? 0.25 : 30.0))) {
      const double rate = sim.steps() / (now - start);
      const double eta = (end - sim.time()) / std::max(dt, 1e-300) / rate;
      const std::string line = fmt::format("step {} t = {:.5g} s T = {:.4f} {:.0f} steps/s ETA {}", sim.steps(),
                                           sim.time(), sim.time() / c.referenceTime_s, rate, formatDuration(eta));
      if (tty) std::fprintf(stderr, "\r%-78s", line.c_str());
      else std::fprintf(stderr, "%s\n", line.c_str());
      lastReport = now;
    }
  }
  if (tty) std::fprintf(stderr, "\n");
  // The last state lands on disk, also after a domain exit (it is what the user debugs); after a
  // blow-up the frames already written are the last good ones, so only the series is saved.
  if (sim.time() > lastSample) sample();
  if (blownUp) series.write();
  else writeFrame();

  const double wall = omp_get_wtime() - start;
  const double particleSteps = static_cast<double>(sim.steps()) * static_cast<double>(sim.store().size());
  const PassTimes& pt = sim.passTimes();
  std::printf("%s at t = %.6g s (T = %.4f) after %ld steps\n", exitCode == kOk ? "finished" : "stopped",
              sim.time(), sim.time() / c.referenceTime_s, sim.steps());
  std::printf("wall time %.2f s, %.3g particle-steps/s (%d threads), %ld frames in %s\n", wall,
              particleSteps / std::max(wall, 1e-9), omp_get_max_threads(), frame, opt.outDir.c_str());
  std::printf("pass times (s): cell_list %.2f, neighbour_list %.2f, eos %.2f, wall_pressure %.2f, velocity_gradient %.2f, "
              "wall_stress %.2f, wall_velocity %.2f, hydro %.2f, integrate %.2f\n",
              pt.cellList, pt.neighbourList, pt.equationOfState, pt.wallPressure, pt.velocityGradient, pt.wallStress,
              pt.wallVelocity, pt.hydro, pt.integrate);
  if (dropped > 0) std::printf("%ld fluid particle(s) left the domain and were dropped\n", dropped);
  return exitCode;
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
  }
}

}  // namespace sph::io
