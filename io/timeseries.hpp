#pragma once
/// @file timeseries.hpp
/// @brief timeseries.csv: one row of fluid observables per sample time. Rows are kept in memory
/// and the whole file is rewritten atomically, so the file on disk is always complete.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/diagnostics.hpp"

namespace sph::io {

class Timeseries {
 public:
  /// @param referenceTime_s    T = t / referenceTime_s
  /// @param referenceLength_m  width_over_length = width / referenceLength_m
  Timeseries(std::filesystem::path file, double referenceTime_s, double referenceLength_m);
  void add(double time_s, double dt_s, const FluidStats& stats);
  void write() const;
  std::size_t rows() const { return rows_.size(); }
  /// The rows so far as CSV lines (a checkpoint keeps them; a resumed run starts from them).
  const std::vector<std::string>& rowTexts() const { return rows_; }
  void restoreRows(std::vector<std::string> rows) { rows_ = std::move(rows); }
  static const char* header();

 private:
  std::filesystem::path file_;
  double referenceTime_s_, referenceLength_m_;
  std::vector<std::string> rows_;
};

}  // namespace sph::io
