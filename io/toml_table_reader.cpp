/// @file toml_table_reader.cpp
/// @brief TableReader's typed getters and checks, the typo suggestion for unknown keys (edit
/// distance), and the report of keys that belong to another shape.
#include "io/toml_table_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sph::io {

namespace {

// Optimal string alignment distance: a swapped letter pair counts as one typo.
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

const Rule kPositive{[](double v) { return v > 0; }, "must be > 0"};
const Rule kNonNegative{[](double v) { return v >= 0; }, "must be >= 0"};
const Rule kAnyNumber{[](double) { return true; }, ""};

Rule inClosedRange(double lo, double hi) {
  return {[lo, hi](double v) { return v >= lo && v <= hi; },
          fmt::format("must be in [{}, {}]", formatDouble(lo), formatDouble(hi))};
}

std::string TableReader::keyPath(std::string_view key) const {
  return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
}

void TableReader::fail(std::string_view key, std::string_view unit, std::string_view rule) {
  const toml::node* n = table_.get(key);
  if (n && echoable(*n)) {
    problems_.push_back(
        fmt::format("{} = {}: {}", keyPath(key), withUnit(formatNode(*n), unit), rule));
  } else {
    problems_.push_back(fmt::format("{}: {}", keyPath(key), rule));
  }
}

void TableReader::missing(std::string_view key, std::string_view what) {
  problems_.push_back(fmt::format("{}: required key is missing ({})", keyPath(key), what));
}

std::optional<double> TableReader::number(std::string_view key, std::string_view unit, Need need,
                                          const Rule& rule) {
  const toml::node* n = get(key);
  if (!n) {
    if (need == Need::Required) {
      missing(key, unit.empty() ? std::string("a number")
                                : fmt::format("a number in {}", unit));
    }
    return std::nullopt;
  }
  const auto v = asNumber(*n);
  if (!v) {
    fail(key, "", fmt::format("must be a number{}", unitNote(unit)));
    return std::nullopt;
  }
  if (!std::isfinite(*v)) {
    fail(key, "", fmt::format("must be a finite number{}", unitNote(unit)));
    return std::nullopt;
  }
  if (!rule.ok(*v)) {
    fail(key, unit, rule.text);
    return std::nullopt;
  }
  return v;
}

std::optional<std::int64_t> TableReader::integer(std::string_view key, Need need,
                                                 std::string_view what) {
  const toml::node* n = get(key);
  if (!n) {
    if (need == Need::Required) missing(key, what);
    return std::nullopt;
  }
  if (const auto* i = n->as_integer()) return i->get();
  fail(key, "", fmt::format("must be {}", what));
  return std::nullopt;
}

std::optional<bool> TableReader::boolean(std::string_view key) {
  const toml::node* n = get(key);
  if (!n) return std::nullopt;
  if (const auto* b = n->as_boolean()) return b->get();
  fail(key, "", "must be true or false");
  return std::nullopt;
}

std::optional<std::string> TableReader::string(std::string_view key, Need need) {
  const toml::node* n = get(key);
  if (!n) {
    if (need == Need::Required) missing(key, "a string");
    return std::nullopt;
  }
  if (const auto* s = n->as_string()) return s->get();
  fail(key, "", "must be a string");
  return std::nullopt;
}

std::optional<std::array<Vec3, 3>> TableReader::matrix(std::string_view key, std::string_view unit,
                                                       int dim) {
  const toml::node* n = get(key);
  if (!n) return std::nullopt;
  const auto* rows = n->as_array();
  bool ok = rows != nullptr && rows->size() == static_cast<std::size_t>(dim);
  std::array<Vec3, 3> m{};
  for (int a = 0; ok && a < dim; ++a) {
    const auto* row = rows->get(static_cast<std::size_t>(a))->as_array();
    ok = row != nullptr && row->size() == static_cast<std::size_t>(dim);
    for (int b = 0; ok && b < dim; ++b) {
      const auto v = asNumber(*row->get(static_cast<std::size_t>(b)));
      ok = v.has_value() && std::isfinite(*v);
      if (ok) m[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = *v;
    }
  }
  if (!ok) {
    fail(key, "", fmt::format("must be {} rows of {} finite numbers{}, row a holding dv_a/dx_b", dim,
                              dim, unitNote(unit)));
    return std::nullopt;
  }
  return m;
}

std::optional<Vec3> TableReader::vector(std::string_view key, std::string_view unit,
                                        std::optional<int> dim, Need need) {
  const toml::node* n = get(key);
  const std::string count = dim ? fmt::format("{}", *dim) : std::string("2 or 3");
  if (!n) {
    if (need == Need::Required) {
      missing(key, unit.empty() ? fmt::format("an array of {} numbers", count)
                                : fmt::format("an array of {} numbers in {}", count, unit));
    }
    return std::nullopt;
  }
  const auto* a = n->as_array();
  bool numeric = a != nullptr;
  if (a) {
    for (const auto& e : *a) numeric = numeric && asNumber(e).has_value();
  }
  if (!numeric) {
    fail(key, "", fmt::format("must be an array of {} numbers{}", count, unitNote(unit)));
    return std::nullopt;
  }
  const std::size_t size = a->size();
  if (dim && size != static_cast<std::size_t>(*dim)) {
    fail(key, unit,
         fmt::format("must have {} components, one per axis, since case.dimension = {} "
                     "(it has {})",
                     *dim, *dim, size));
    return std::nullopt;
  }
  if (!dim && (size < 2 || size > 3)) {
    fail(key, unit, "must be an array of 2 or 3 numbers");
    return std::nullopt;
  }
  Vec3 v{0.0, 0.0, 0.0};
  for (std::size_t k = 0; k < size; ++k) v[k] = *asNumber(*a->get(k));
  if (!std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) {
    fail(key, "", fmt::format("must contain finite numbers{}", unitNote(unit)));
    return std::nullopt;
  }
  return v;
}

void TableReader::reportUnknown() {
  for (const auto& [key, value] : table_) {
    const std::string_view k = key.str();
    if (std::find(known_.begin(), known_.end(), k) != known_.end()) continue;
    const bool section = path_.empty() && (value.is_table() || value.is_array_of_tables());
    std::string text = fmt::format("{}: unknown {}", keyPath(k), section ? "section" : "key");
    std::string best;
    std::size_t bestDistance = 3;  // suggest only for one or two typos
    for (const auto& candidate : known_) {
      const std::size_t d = editDistance(k, candidate);
      if (d < bestDistance && d < k.size()) {
        bestDistance = d;
        best = candidate;
      }
    }
    if (!best.empty()) text += fmt::format(" (did you mean \"{}\"?)", best);
    problems_.push_back(std::move(text));
  }
}

std::optional<double> TableReader::asNumber(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) return f->get();
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}

void rejectForeignKeys(TableReader& r, std::span<const ShapeKeys> shapes, const ShapeKeys* shape) {
  // Every shape's geometry keys, then every shape's other keys, each key once.
  std::vector<std::string_view> allKeys;
  const auto addNew = [&](const std::vector<std::string_view>& keys) {
    for (const auto key : keys) {
      if (std::find(allKeys.begin(), allKeys.end(), key) == allKeys.end()) allKeys.push_back(key);
    }
  };
  for (const ShapeKeys& s : shapes) addNew(s.geometry);
  for (const ShapeKeys& s : shapes) addNew(s.other);

  std::vector<std::string_view> ownKeys;
  if (shape) {
    ownKeys = shape->geometry;
    ownKeys.insert(ownKeys.end(), shape->other.begin(), shape->other.end());
  }
  for (const auto key : allKeys) {
    if (!shape) {
      r.claim(key);  // shape itself is broken (reported); do not pile on
      continue;
    }
    if (std::find(ownKeys.begin(), ownKeys.end(), key) != ownKeys.end()) continue;
    r.claim(key);
    if (!r.has(key)) continue;
    std::string list;
    for (const auto k : ownKeys) list += (list.empty() ? "" : ", ") + std::string(k);
    r.fail(key, "", fmt::format("not a key of shape \"{}\" (its keys: {})", shape->name, list));
  }
}

}  // namespace sph::io
