/// @file case_override.cpp
/// @brief Parsing a `--set` override (path, value) and writing the value into the case's TOML
/// tree, creating missing tables on the way; each problem names the override as it was given.
#include "io/case_override.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string_view>
#include <utility>
#include <vector>

#include "io/value_text.hpp"

namespace sph::io {

namespace {

bool isIndex(std::string_view s) {
  return !s.empty() && s.size() <= 9 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool isBareWord(std::string_view s) {
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  return !s.empty() && letter(s[0]) &&
         std::all_of(s.begin() + 1, s.end(), [&](char c) { return letter(c) || (c >= '0' && c <= '9'); });
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

std::string_view typeName(const toml::node& n) {
  if (n.is_string()) return "a string";
  if (n.is_integer() || n.is_floating_point()) return "a number";
  if (n.is_boolean()) return "a boolean";
  if (n.is_array()) return "an array";
  return "a date/time";
}

}  // namespace

std::optional<std::string> applyOverride(toml::table& root, const std::string& text) {
  const auto problem = [&](std::string_view what) {
    return fmt::format("override {}: {}", tomlQuoted(text), what);  // escaped: one line each
  };
  const auto eq = text.find('=');
  if (eq == std::string::npos) return problem("must be path=value, e.g. numerics.spacing=0.001");
  const std::string_view path = trim(std::string_view(text).substr(0, eq));
  const std::string value(trim(std::string_view(text).substr(eq + 1)));
  if (value.empty()) return problem("there is no value after '='");

  std::vector<std::string> segments;
  for (std::size_t start = 0;;) {
    const auto dot = path.find('.', start);
    segments.emplace_back(path.substr(start, dot == std::string_view::npos ? dot : dot - start));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  if (std::any_of(segments.begin(), segments.end(), [](const auto& s) { return s.empty(); })) {
    return problem(fmt::format("\"{}\" is not a key path like section.key", path));
  }

  // The value is whatever TOML makes of "v = <value>"; a bare word is taken as a string so
  // enum names need no shell quoting.
  toml::table holder;
  std::string parseError;
  try {
    holder = toml::parse(std::string_view("v = " + value));
    if (holder.size() != 1 || !holder.contains("v")) parseError = "more than one value";
  } catch (const toml::parse_error& e) {
    parseError = std::string(e.description());
  }
  if (!parseError.empty()) {
    if (!isBareWord(value)) {
      return problem(fmt::format(
          "the value is not valid TOML ({}); quote text, e.g. case.name=\"my-case\"", parseError));
    }
    holder = toml::table{};
    holder.insert_or_assign("v", value);
  }
  toml::node& newValue = *holder.get("v");

  toml::node* cur = &root;
  std::string walked;  // the path so far, for messages
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const std::string& seg = segments[s];
    const bool last = s + 1 == segments.size();
    if (auto* t = cur->as_table()) {
      if (last) {
        newValue.visit([&](auto&& v) { t->insert_or_assign(seg, std::move(v)); });
        return std::nullopt;
      }
      toml::node* next = t->get(seg);
      if (!next) {
        const std::string here = walked.empty() ? seg : walked + "." + seg;
        if (isIndex(segments[s + 1])) {
          return problem(fmt::format("{} does not exist, so it has no entry {}", here,
                                     segments[s + 1]));
        }
        next = &t->insert_or_assign(seg, toml::table{}).first->second;
      }
      cur = next;
      walked = walked.empty() ? seg : walked + "." + seg;
    } else if (auto* a = cur->as_array()) {
      if (!isIndex(seg)) {
        return problem(fmt::format("{} is an array, so \"{}\" must be an index", walked, seg));
      }
      const std::size_t index = std::stoul(seg);
      if (index >= a->size()) {
        return problem(fmt::format("index {} is out of range: {} has {} entr{}", index, walked,
                                   a->size(), a->size() == 1 ? "y" : "ies"));
      }
      if (last) {
        newValue.visit([&](auto&& v) { a->replace(a->cbegin() + index, std::move(v)); });
        return std::nullopt;
      }
      cur = a->get(index);
      walked += fmt::format("[{}]", index);
    } else {
      return problem(fmt::format("{} is {}, not a table", walked, typeName(*cur)));
    }
  }
  return std::nullopt;
}

}  // namespace sph::io
