// sph: command-line front end. `sph run CASE ...`, `sph resume DIR` and `sph info CASE ...`.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <optional>

#include "engine/communicator.hpp"
#include "io/case_file.hpp"
#include "io/cli/mpi_launch.hpp"
#include "io/cli/omp_waiting.hpp"
#include "io/cli/run_case.hpp"

int main(int argc, char** argv) {
  using namespace sph::io;
  chooseOmpWaiting(argv);
  CLI::App app{"sph: weakly compressible SPH for free-surface flows (drop impact on a wall)"};
  app.require_subcommand(1);

  std::string casePath;
  std::vector<std::string> overrides;
  int threads = 0;
  RunOptions options;
  long maxSteps = 0;

  auto addCommon = [&](CLI::App* cmd) {
    cmd->add_option("case", casePath, "case file (TOML)")->required();
    cmd->add_option("--set", overrides, "override a case key: section.key=value (value is TOML)")
        ->take_all();
    cmd->add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
  };
  CLI::App* run = app.add_subcommand("run", "run a case");
  addCommon(run);
  std::string outDir;
  run->add_option("--out", outDir, "run folder (default: runs/<case.name>)");
  run->add_flag("--force", options.force, "overwrite the outputs of an earlier run in the folder");
  run->add_option("--max-steps", maxSteps, "stop after this many steps (for benchmarks)")
      ->check(CLI::PositiveNumber);
  run->add_flag("--quiet", options.quiet, "no progress line or periodic log");
  long checkpointEvery = 0;
  run->add_option("--checkpoint-every", checkpointEvery,
                  "write checkpoint.bin every N steps and at the end (sph resume continues from it)")
      ->check(CLI::PositiveNumber);
  CLI::App* info = app.add_subcommand("info", "describe a case without running it");
  addCommon(info);
  CLI::App* resume = app.add_subcommand("resume", "continue a run from its folder's checkpoint.bin");
  std::string resumeDir;
  resume->add_option("dir", resumeDir, "run folder")->required();
  resume->add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
  resume->add_option("--max-steps", maxSteps, "stop when the run has taken this many steps in all")
      ->check(CLI::PositiveNumber);
  resume->add_option("--checkpoint-every", checkpointEvery, "checkpoint interval (default: the run's own)")
      ->check(CLI::PositiveNumber);
  resume->add_flag("--quiet", options.quiet, "no progress line or periodic log");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }
  if (threads > 0) omp_set_num_threads(threads);
  const auto launch = mpiLaunch();
  if (launch && launch->ranks > 1 && (run->parsed() || resume->parsed())) {
    if (launch->rank == 0)
      std::fprintf(stderr,
                   "error: sph was started as %d MPI ranks (%s = %d), but it does not yet split a case over "
                   "ranks: each would run the whole case and write the same run folder. Run it as one process "
                   "(e.g. sph run CASE --threads N); a distributed run is issue 20.\n",
                   launch->ranks, launch->variable.c_str(), launch->ranks);
    return kBadInput;
  }
  // MPI starts only when a launcher started this process and a case is to run (the one rank
  // the guard above lets through); a plain `sph`, and `sph info`, never initialise MPI.
  std::optional<sph::MpiSession> mpi;
  if (launch && (run->parsed() || resume->parsed())) {
    try {
      mpi.emplace(argc, argv);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return kInternalError;
    }
  }

  if (maxSteps > 0) options.maxSteps = maxSteps;
  if (checkpointEvery > 0) options.checkpointEvery = checkpointEvery;
  if (resume->parsed()) {
    try {
      return resumeRun(resumeDir, options);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return kInternalError;
    }
  }
  try {
    const CaseFile c = loadCase(casePath, overrides);
    if (info->parsed()) return infoCase(c);
    options.outDir = outDir.empty() ? std::filesystem::path("runs") / c.name : std::filesystem::path(outDir);
    return runCase(c, options);
  } catch (const CaseError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kInternalError;
  }
}
