#pragma once
/// @file stop_signal.hpp
/// @brief SIGINT / SIGTERM ask a run to stop after the current step (the run loop then writes a
/// frame and a checkpoint and exits with kInterrupted). The handler only stores the signal
/// number in one std::sig_atomic_t, the one thing a handler may safely do.

namespace sph::io {

/// Install the handlers (once, before the run loop).
void installStopHandlers();

/// The signal that asked to stop (SIGINT or SIGTERM), or 0.
int stopSignal();

}  // namespace sph::io
