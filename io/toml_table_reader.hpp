#pragma once
/// @file toml_table_reader.hpp
/// @brief Reading one TOML table of a case file: typed getters that check and report each value
/// as "path = value unit: rule", unknown keys with a typo suggestion, and keys that belong to
/// another shape of a [[fluid]] or [[wall]] entry. Knows nothing of the case's sections.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "engine/settings.hpp"
#include "io/value_text.hpp"

namespace sph::io {

/// Problems found so far, one line each.
using Problems = std::vector<std::string>;

enum class Need { Required, Optional };

/// A range rule on a number: the test and the text the user sees when it fails.
struct Rule {
  std::function<bool(double)> ok;
  std::string text;
};

extern const Rule kPositive;
extern const Rule kNonNegative;
extern const Rule kAnyNumber;

/// "must be in [lo, hi]".
Rule inClosedRange(double lo, double hi);

/// One TOML table being read. It remembers which keys were asked for, so the leftovers can be
/// reported as unknown, and it formats every problem as "path = value unit: rule".
class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, Problems& problems)
      : table_(table), path_(std::move(path)), problems_(problems) {}

  std::string keyPath(std::string_view key) const;
  const std::string& path() const { return path_; }
  bool has(std::string_view key) const { return table_.contains(key); }

  /// The node under `key` (nullptr if absent); the key counts as known from now on.
  const toml::node* get(std::string_view key) {
    claim(key);
    return table_.get(key);
  }
  void claim(std::string_view key) { known_.emplace_back(key); }

  /// "path = value unit: rule", or "path: rule" when the key is absent or is a table.
  void fail(std::string_view key, std::string_view unit, std::string_view rule);
  void missing(std::string_view key, std::string_view what);

  std::optional<double> number(std::string_view key, std::string_view unit, Need need,
                               const Rule& rule = kAnyNumber);

  /// `what` names the expected value in the missing/type messages, e.g. "an integer >= 0".
  std::optional<std::int64_t> integer(std::string_view key, Need need, std::string_view what);

  std::optional<bool> boolean(std::string_view key);

  std::optional<std::string> string(std::string_view key, Need need);

  /// An optional dim x dim matrix written as `dim` rows of `dim` numbers.
  std::optional<std::array<Vec3, 3>> matrix(std::string_view key, std::string_view unit, int dim);

  /// An array of `dim` numbers; with the dimension unknown (already reported), 2 or 3 pass.
  /// Components beyond the dimension are zero.
  std::optional<Vec3> vector(std::string_view key, std::string_view unit, std::optional<int> dim,
                             Need need);

  /// An enum given by name; numbers and unlisted names are rejected alike.
  template <class E>
  std::optional<E> choice(std::string_view key,
                          const std::vector<std::pair<std::string_view, E>>& names, Need need) {
    const toml::node* n = get(key);
    std::string list;
    for (const auto& [name, value] : names) list += (list.empty() ? "" : ", ") + tomlQuoted(name);
    if (!n) {
      if (need == Need::Required) missing(key, "one of " + list);
      return std::nullopt;
    }
    if (const auto* s = n->as_string()) {
      for (const auto& [name, value] : names) {
        if (s->get() == name) return value;
      }
    }
    fail(key, "", "must be one of " + list);
    return std::nullopt;
  }

  /// Reports every key nobody asked for, suggesting the nearest known key for a likely typo.
  void reportUnknown();

  static std::optional<double> asNumber(const toml::node& n);

 private:
  const toml::table& table_;
  std::string path_;
  Problems& problems_;
  std::vector<std::string> known_;
};

/// The keys valid for one shape of a [[fluid]] or [[wall]] entry, each written once: `geometry`
/// (shape and the keys that place it) and `other` (what the entry carries besides). A shape's keys
/// are the two lists in that order; keys of other shapes are checked geometry first.
struct ShapeKeys {
  std::string_view name;
  std::vector<std::string_view> geometry;
  std::vector<std::string_view> other;
};

/// The shape names as TableReader::choice() takes them: shape k stands for Kind(k).
template <class Kind>
std::vector<std::pair<std::string_view, Kind>> shapeChoices(std::span<const ShapeKeys> shapes) {
  std::vector<std::pair<std::string_view, Kind>> names;
  for (std::size_t k = 0; k < shapes.size(); ++k) names.emplace_back(shapes[k].name, static_cast<Kind>(k));
  return names;
}

/// Reports keys that belong to another of `shapes` (e.g. radius on a box) with a clearer message
/// than "unknown key", and claims them so reportUnknown() does not repeat them. `shape` is the
/// entry's own, or nullptr when its shape is broken (already reported).
void rejectForeignKeys(TableReader& r, std::span<const ShapeKeys> shapes, const ShapeKeys* shape);

}  // namespace sph::io
