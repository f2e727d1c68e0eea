#pragma once
/// @file checkpoint.hpp
/// @brief A complete binary snapshot of a run (checkpoint.bin in the run folder), written
/// atomically, from which `sph resume` continues bit for bit.
///
/// Holds every allocated particle array as raw doubles (including the predicted fields and the
/// derivatives the next half kick uses), the particle order, time and step count, the output
/// bookkeeping (frames, timeseries rows, next output times) and the resolved case text.
/// Layout: magic "SPHCKPT\0", format version, then tagged sections, and an FNV-1a checksum of
/// everything before it at the end, so a truncated or altered file is refused.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/particle_store.hpp"
#include "io/pvd_series.hpp"

namespace sph::io {

/// Where the run loop is between outputs; the rest of a run's state is in the Simulation.
struct RunProgress {
  long nextFrameIndex = 0;      ///< number in the next frame's file name
  double lastFrame_s = -1.0;    ///< time of the newest frame on disk
  double nextFrame_s = 0.0;     ///< time the next frame is due
  double lastSample_s = -1.0;   ///< time of the newest timeseries row
  double nextSample_s = 0.0;    ///< time the next row is due
  double dt_s = 0.0;            ///< the step last taken
  double firstStep_s = 0.0;     ///< the first step (the health monitor's dt floor is relative to it)
  long dropped = 0;             ///< fluid particles dropped at the domain edge so far
  bool unstableWarned = false;  ///< the "fixed dt above the limit" warning was printed
  long checkpointEvery = 0;     ///< --checkpoint-every of the run (0 = only at the end / on a signal)
};

/// What a checkpoint holds (for writing, references to the live run would do; a copy of the
/// store costs a few MB, far less than one step's work).
template <int D>
struct Checkpoint {
  std::string resolvedToml;  ///< the case with overrides applied
  double time_s = 0.0;
  long steps = 0;
  ParticleStore<D> store;
  RunProgress progress;
  std::vector<std::string> timeseriesRows;
  std::vector<PvdSeries::Frame> frames;
};

/// A checkpoint that cannot be read: missing, truncated, corrupt, or another format version.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The file name inside a run folder.
inline constexpr const char* kCheckpointFile = "checkpoint.bin";

/// Write atomically (temporary + rename): an interruption leaves the previous checkpoint intact.
/// Throws std::runtime_error naming the file if it cannot be written.
template <int D>
void writeCheckpoint(const std::filesystem::path& file, const std::string& resolvedToml, double time_s,
                     long steps, const ParticleStore<D>& store, const RunProgress& progress,
                     const std::vector<std::string>& timeseriesRows,
                     const std::vector<PvdSeries::Frame>& frames);

/// The dimension stored in a checkpoint (2 or 3), to pick readCheckpoint<D>.
int checkpointDimension(const std::filesystem::path& file);

template <int D>
Checkpoint<D> readCheckpoint(const std::filesystem::path& file);

}  // namespace sph::io
