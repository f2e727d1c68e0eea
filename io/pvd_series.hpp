#pragma once
/// @file pvd_series.hpp
/// @brief A ParaView .pvd collection of frames with their simulation times, rewritten
/// atomically after every frame so an interrupted run leaves a valid series.
#include <filesystem>
#include <string>
#include <vector>

namespace sph::io {

class PvdSeries {
 public:
  explicit PvdSeries(std::filesystem::path pvdFile);
  /// Record a frame (path relative to the .pvd's folder) and rewrite the .pvd.
  void add(double time_s, const std::string& relativeFile);
  std::size_t size() const { return frames_.size(); }

  struct Frame { double time_s; std::string file; };
  /// The frames so far (a checkpoint keeps them; a resumed run starts from them).
  const std::vector<Frame>& frames() const { return frames_; }
  void restoreFrames(std::vector<Frame> frames) { frames_ = std::move(frames); }
  /// Rewrite the .pvd from the frames held (add() does this itself).
  void write() const;

 private:
  std::filesystem::path pvdFile_;
  std::vector<Frame> frames_;
};

}  // namespace sph::io
