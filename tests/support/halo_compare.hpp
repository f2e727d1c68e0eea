#pragma once
// A domain's own particles against the same particles (by id) of the whole scene.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "engine/particle_store.hpp"

namespace sph::testing_halo {

/// A fluid particle's row in `s` by its id.
template <int D>
std::unordered_map<std::int64_t, Eigen::Index> rowsById(const ParticleStore<D>& s) {
  std::unordered_map<std::int64_t, Eigen::Index> row;
  for (Eigen::Index i = 0; i < s.nFluid; ++i) row[s.id[static_cast<std::size_t>(i)]] = i;
  return row;
}

/// The largest |dom - whole| of field f (every component) over `dom`'s owned particles, relative
/// to the largest |whole| there (absolute where that is 0).
template <int D>
double largestOwnedDifference(const ParticleStore<D>& dom, const ParticleStore<D>& whole, Field f) {
  const auto row = rowsById(whole);
  double diff = 0.0, scale = 0.0;
  const auto a = dom.columns(f);
  const auto b = whole.columns(f);
  for (std::size_t c = 0; c < a.size(); ++c)
    for (Eigen::Index i = 0; i < dom.nOwned(); ++i) {
      const double w = b[c][row.at(dom.id[static_cast<std::size_t>(i)])];
      diff = std::max(diff, std::abs(a[c][i] - w));
      scale = std::max(scale, std::abs(w));
    }
  return scale > 0.0 ? diff / scale : diff;
}

}  // namespace sph::testing_halo
