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
enum ExitCode : int { kOk = 0, kInternalError = 1, kBadInput = 2, kRunFailed = 3 };

struct RunOptions {
  std::filesystem::path outDir;  ///< run folder
  bool force = false;            ///< overwrite an earlier run's outputs in outDir
  std::optional<long> maxSteps;  ///< stop after this many steps (benchmarks)
  bool quiet = false;            ///< no progress line / periodic log
};

/// Print what a case would run (particle counts, h, limits, steps, memory) without running it.
int infoCase(const CaseFile& c);

/// Run a case. Errors are printed to stderr; the return value is an ExitCode.
int runCase(const CaseFile& c, const RunOptions& options);

}  // namespace sph::io
