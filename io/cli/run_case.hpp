#pragma once
/// @file run_case.hpp
/// @brief The `sph run` and `sph info` commands: build a case's scene, report it, and run it
/// with output to a run folder.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/case_file.hpp"

namespace sph::io {

/// Exit codes of the command-line tool.
/// kRunFailed: the health monitor stopped the run; kInterrupted: SIGINT/SIGTERM (a frame and a
/// checkpoint were written; `sph resume` continues); kOutputFailed: the run folder cannot be
/// written (read-only, full disk).
enum ExitCode : int { kOk = 0, kInternalError = 1, kBadInput = 2, kRunFailed = 3, kInterrupted = 4, kOutputFailed = 5 };

struct RunOptions {
  std::filesystem::path outDir;  ///< run folder
  bool force = false;            ///< overwrite an earlier run's outputs in outDir
  std::optional<long> maxSteps;  ///< stop after this many steps (benchmarks)
  bool quiet = false;            ///< no progress line / periodic log
  /// Write checkpoint.bin every this many steps (and at the end); empty = only on a signal
  /// (a resumed run keeps the interval it was started with).
  std::optional<long> checkpointEvery;
};

/// Print what a case would run (particle counts, h, limits, steps, memory) without running it.
int infoCase(const CaseFile& c);

/// Run a case. Errors are printed to stderr; the return value is an ExitCode.
int runCase(const CaseFile& c, const RunOptions& options);

/// Continue the run in folder `dir` from its checkpoint.bin (options.outDir is ignored).
int resumeRun(const std::filesystem::path& dir, const RunOptions& options);

}  // namespace sph::io
