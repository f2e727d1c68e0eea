#pragma once
/// @file case_override.hpp
/// @brief The `--set path=value` override language: a dotted key path (array entries by index,
/// e.g. fluid.0.radius) and a TOML value (a bare word reads as a string), applied to the parsed
/// case before it is validated.
#include <optional>
#include <string>

#include <toml++/toml.h>

namespace sph::io {

/// Applies one "path=value" override to the parsed case. Returns the problem, if any.
std::optional<std::string> applyOverride(toml::table& root, const std::string& text);

}  // namespace sph::io
