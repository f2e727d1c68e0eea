#include "io/cli/omp_waiting.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

namespace sph::io {

namespace {

/// Rounds libgomp spins before a waiting thread sleeps (a round is a load and a pause): enough to
/// catch a thread that arrives a few microseconds late at the end of a region, too short to take
/// a shared core's time from a thread that does work (longer counts did: under_load.md).
constexpr const char* kSpinCount = "300";

/// Marks the re-executed process, so that it knows the spin count is sph's, not the user's.
constexpr const char* kMarker = "SPH_OMP_WAITING_SET";

std::string description = "libgomp's default (chooseOmpWaiting was not called)";

}  // namespace

void chooseOmpWaiting(char** argv) {
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  const char* spin = std::getenv("GOMP_SPINCOUNT");
  if (std::getenv(kMarker) && spin && std::strcmp(spin, kSpinCount) == 0 && !policy) {
    // The re-executed process: libgomp has read the count; the environment goes back to the user's.
    unsetenv(kMarker);
    unsetenv("GOMP_SPINCOUNT");
    description = std::string("GOMP_SPINCOUNT=") + kSpinCount +
                  " (set by sph: a waiting thread spins briefly, then sleeps; set OMP_WAIT_POLICY or GOMP_SPINCOUNT to choose)";
    return;
  }
  if (policy || spin) {
    description = "";
    if (policy) description += std::string("OMP_WAIT_POLICY=") + policy;
    if (spin) description += std::string(policy ? ", " : "") + "GOMP_SPINCOUNT=" + spin;
    description += " (from the environment)";
    return;
  }
  setenv("GOMP_SPINCOUNT", kSpinCount, 1);
  setenv(kMarker, "1", 1);
  execv("/proc/self/exe", argv);
  // Only on failure (no /proc): go on with libgomp's default.
  const int error = errno;
  unsetenv("GOMP_SPINCOUNT");
  unsetenv(kMarker);
  description = std::string("libgomp's default (sph could not re-execute itself with its spin count: ") +
                std::strerror(error) + "; set OMP_WAIT_POLICY=passive on a shared machine)";
}

const std::string& ompWaitingDescription() { return description; }

}  // namespace sph::io
