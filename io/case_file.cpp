/// @file case_file.cpp
/// @brief TOML case file -> overrides (io/case_override) -> whole-case validation
/// (io/case_schema) -> sph::Settings, and the one CaseError that carries every problem found.
#include "io/case_file.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

#include "io/case_override.hpp"
#include "io/case_schema.hpp"

namespace sph::io {

namespace {

std::string caseErrorMessage(const std::string& source, const std::vector<std::string>& problems) {
  std::string text = fmt::format("{}: {} problem{}", source, problems.size(),
                                 problems.size() == 1 ? "" : "s");
  for (const auto& p : problems) text += "\n  " + p;
  return text;
}

}  // namespace

CaseError::CaseError(std::string sourceName, std::vector<std::string> problems)
    : std::runtime_error(caseErrorMessage(sourceName, problems)), problems_(std::move(problems)) {}

CaseFile parseCase(std::string_view tomlText, std::string_view sourceName,
                   const std::vector<std::string>& overrides) {
  const std::string source(sourceName);
  toml::table root;
  try {
    root = toml::parse(tomlText, sourceName);
  } catch (const toml::parse_error& e) {
    // Nothing else can be checked in a file that does not parse.
    throw CaseError(source, {fmt::format("line {}, column {}: TOML syntax error: {}",
                                         e.source().begin.line, e.source().begin.column,
                                         e.description())});
  }

  Problems problems;
  for (const auto& o : overrides) {
    if (auto p = applyOverride(root, o)) problems.push_back(std::move(*p));
  }

  CaseFile out;
  out.sourceName = source;
  validateCase(root, out, problems);
  if (!problems.empty()) throw CaseError(source, std::move(problems));

  std::ostringstream resolved;
  resolved << root;
  out.resolvedToml = resolved.str();
  return out;
}

CaseFile loadCase(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  namespace fs = std::filesystem;
  const std::string source = file.string();
  const auto cannotRead = [&](std::string_view reason) {
    return CaseError(source, {fmt::format("cannot read the case file: {}", reason)});
  };
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (status.type() == fs::file_type::not_found) throw cannotRead("no such file");
  if (ec) throw cannotRead(ec.message());
  if (fs::is_directory(status)) throw cannotRead("it is a directory");

  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw cannotRead(errno ? std::strerror(errno) : "cannot open it");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw cannotRead("read error");
  return parseCase(text.str(), source, overrides);
}

}  // namespace sph::io
