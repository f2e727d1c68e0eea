/// @file value_text.cpp
/// @brief Formatting values for case-file messages the way they appear in the file.
#include "io/value_text.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

namespace sph::io {

std::string formatDouble(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{}", v);  // shortest text that reads back to the same double
  // A float written as 1.0 must not look like the integer 1.
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string plain(double v) { return fmt::format("{}", v); }

std::string rounded(double v) { return fmt::format("{:.6g}", v); }

std::string tomlQuoted(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += fmt::format("\\u{:04X}", static_cast<unsigned>(c));
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string formatNode(const toml::node& n) {
  if (const auto* s = n.as_string()) return tomlQuoted(s->get());
  if (const auto* i = n.as_integer()) return fmt::format("{}", i->get());
  if (const auto* f = n.as_floating_point()) return formatDouble(f->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t k = 0; k < a->size(); ++k) {
      out += (k ? ", " : "") + formatNode(*a->get(k));
    }
    return out + "]";
  }
  if (const auto* t = n.as_table()) {
    std::string out = "{";
    bool first = true;
    for (const auto& [key, value] : *t) {
      out += fmt::format("{} {} = {}", first ? "" : ",", key.str(), formatNode(value));
      first = false;
    }
    return out + (first ? "}" : " }");
  }
  std::ostringstream os;  // dates and times: toml++ prints them as TOML
  os << toml::node_view<const toml::node>{&n};
  return os.str();
}

std::string withUnit(std::string value, std::string_view unit) {
  return unit.empty() ? value : fmt::format("{} {}", value, unit);
}

std::string unitNote(std::string_view unit) {
  return unit.empty() ? std::string{} : fmt::format(" ({})", unit);
}

std::string formatVec(const Vec3& v, int dim, bool computed) {
  std::string out = "[";
  for (int a = 0; a < dim; ++a) out += (a ? ", " : "") + (computed ? rounded(v[a]) : plain(v[a]));
  return out + "]";
}

// Tables and [[arrays of tables]] are too long to echo in a one-line message.
bool echoable(const toml::node& n) {
  if (n.is_table()) return false;
  if (const auto* a = n.as_array()) return !(a->size() > 0 && a->is_array_of_tables());
  return true;
}

}  // namespace sph::io
