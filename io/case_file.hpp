#pragma once
/// @file case_file.hpp
/// @brief Reads a TOML case file (plus `--set section.key=value` overrides), validates all of it
/// up front and returns plain settings. Every problem found is collected into one CaseError.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/settings.hpp"

namespace sph::io {

struct OutputSettings {
  double interval_s = 0.0;        ///< output.interval: time between VTU frames
  double sampleInterval_s = 0.0;  ///< output.sample_interval: time between timeseries.csv rows
};

/// A case after parsing, overrides and validation.
struct CaseFile {
  std::string sourceName;          ///< file name used in messages
  std::string name;                ///< case.name
  double referenceTime_s = 1.0;    ///< case.reference_time: T = t / reference_time
  double referenceLength_m = 1.0;  ///< case.reference_length: width is reported over this too
  Settings settings;
  OutputSettings output;
  std::string resolvedToml;        ///< the case with overrides applied, as TOML text
};

/// Every problem in a case, one per line, each naming key, value and rule.
class CaseError : public std::runtime_error {
 public:
  CaseError(std::string sourceName, std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// Parse TOML text. `overrides` are "section.key=value" strings, value parsed as TOML.
CaseFile parseCase(std::string_view tomlText, std::string_view sourceName,
                   const std::vector<std::string>& overrides = {});

/// Read and parse a case file; a missing or unreadable file is a CaseError too.
CaseFile loadCase(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

}  // namespace sph::io
