#pragma once
/// @file value_text.hpp
/// @brief Values as case-file messages show them: a number or string the way it appears in the
/// file, another key's value quoted in a rule, and a computed value without round-off digits.
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "engine/settings.hpp"

namespace sph::io {

/// A double as TOML text: shortest round-trip digits, and a float never reads as an integer.
std::string formatDouble(double v);

/// Another key's value quoted in a rule (shortest exact text), e.g. "time.end = 0.12 s".
std::string plain(double v);

/// A value computed here (differences, bounds): round-off digits would only distract.
std::string rounded(double v);

/// A TOML basic string, escaped so a message stays on one line.
std::string tomlQuoted(std::string_view s);

/// Any TOML value written back as TOML (inline tables and arrays included).
std::string formatNode(const toml::node& n);

/// "value unit", or the value alone for a dimensionless key.
std::string withUnit(std::string value, std::string_view unit);

/// " (m)" after a type rule, or nothing for a dimensionless key.
std::string unitNote(std::string_view unit);

/// The first `dim` components as "[a, b]"; `computed` rounds them (see rounded()).
std::string formatVec(const Vec3& v, int dim, bool computed = false);

/// Whether a value is short enough to echo in a one-line message.
bool echoable(const toml::node& n);

}  // namespace sph::io
