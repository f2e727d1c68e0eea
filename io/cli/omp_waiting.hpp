#pragma once
/// @file omp_waiting.hpp
/// @brief How the OpenMP threads of `sph` wait between parallel regions.
///
/// libgomp's default, when neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT is set, is to spin for
/// 300000 rounds before a waiting thread sleeps, longer than a step of a small case, so the
/// waiting threads never sleep: when another process holds a core they take CPU time from the
/// thread doing the work, and 2 threads run slower than 1. Not spinning at all (passive) costs a
/// wake-up per parallel region instead. So `sph` runs with a short spin count of its own when the
/// user has set neither variable; a user's setting is kept. libgomp reads the variables once,
/// when it loads, before main: so `sph` sets its count and executes itself again.
/// Measurements: bench/results/under_load.md.

#include <string>

namespace sph::io {

/// Call first in main, before anything uses OpenMP. If the user has set neither variable, sets
/// sph's spin count and re-executes the program (/proc/self/exe, same arguments); returns when
/// the setting in force is final (or the re-execution failed: libgomp's default then stays).
void chooseOmpWaiting(char** argv);

/// The waiting behaviour in force, for the run header and `sph info`, e.g.
/// "GOMP_SPINCOUNT=300 (set by sph: ...)" or "OMP_WAIT_POLICY=active (from the environment)".
const std::string& ompWaitingDescription();

}  // namespace sph::io
