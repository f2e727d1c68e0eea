#include "io/cli/stop_signal.hpp"

#include <csignal>

namespace sph::io {

namespace {
// The only global of the program: a signal handler has no other way to talk to the run loop.
volatile std::sig_atomic_t gStopSignal = 0;

extern "C" void onStopSignal(int sig) { gStopSignal = sig; }
}  // namespace

void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write in progress is resumed, not failed with EINTR
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int stopSignal() { return gStopSignal; }

}  // namespace sph::io
