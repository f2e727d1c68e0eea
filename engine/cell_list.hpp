#pragma once
/// @file cell_list.hpp
/// @brief Uniform cell list (cell edge >= kernel support) rebuilt by a counting sort in O(N),
/// and the one neighbour visitor every pass uses.
///
/// The grid has one empty cell of padding on every side, so the 3^D block around any particle's
/// cell is always inside the grid and the visitor needs no bounds checks. Cells are numbered
/// x-fastest, so the three cells of a row are one contiguous range of the sorted order.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/particle_store.hpp"

namespace sph {

template <int D>
class CellList {
 public:
  using Index = Eigen::Index;
  using Point = std::array<double, D>;

  /// Grid over [lo, hi] (padded by one cell each side), cells of edge >= cutoff_m.
  CellList(const Point& lo, const Point& hi, double cutoff_m);

  /// Bin every particle of `store` (counting sort, OpenMP-threaded, deterministic order).
  /// Particles outside [lo, hi] are clamped into the edge cells (the caller removes escapees
  /// beforehand; clamping only keeps a stray particle from corrupting memory).
  /// Wall and dummy particles never move: their cells are computed on the first build (and
  /// again only if their number changes), not every step.
  void build(const ParticleStore<D>& store);

  /// Call f(j, x_ij, r_ij) for every j != i with r_ij < cutoff, x_ij = x_i - x_j.
  template <class F>
  void forEachNeighbor(const ParticleStore<D>& s, Index i, F&& f) const;

  double cutoff() const { return cutoff_; }
  Index cellCount() const { return static_cast<Index>(cellStart_.size()) - 1; }
  const std::array<Index, D>& gridSize() const { return n_; }
  /// Particle indices in cell order; cell c holds sorted()[cellStart(c) .. cellStart(c+1)).
  const std::vector<std::int32_t>& sorted() const { return sorted_; }
  Index cellStart(Index c) const { return cellStart_[static_cast<std::size_t>(c)]; }
  Index cellOf(const ParticleStore<D>& s, Index i) const;

 private:
  Point lo_;
  double cutoff_, edge_, invEdge_;
  std::array<Index, D> n_;
  std::vector<std::int32_t> cellStart_;   // size cells + 1
  std::vector<std::int32_t> cellOfParticle_;
  std::vector<std::int32_t> sorted_;
  std::vector<std::int32_t> threadCounts_;  // per-thread histograms for the parallel sort
  std::vector<std::int32_t> boundaryCells_; // cells of the wall and dummy particles, in order
};

template <int D>
inline Eigen::Index CellList<D>::cellOf(const ParticleStore<D>& s, Index i) const {
  Index c = 0, stride = 1;
  for (int d = 0; d < D; ++d) {
    Index k = static_cast<Index>(std::floor((s.x[d][i] - lo_[d]) * invEdge_)) + 1;
    k = k < 1 ? 1 : (k > n_[d] - 2 ? n_[d] - 2 : k);
    c += k * stride;
    stride *= n_[d];
  }
  return c;
}

template <int D>
template <class F>
inline void CellList<D>::forEachNeighbor(const ParticleStore<D>& s, Index i, F&& f) const {
  const double cut2 = cutoff_ * cutoff_;
  const Index c = cellOfParticle_[static_cast<std::size_t>(i)];
  Point xi;
  for (int d = 0; d < D; ++d) xi[d] = s.x[d][i];
  auto visitRow = [&](Index rowCentre) {
    const Index begin = cellStart_[static_cast<std::size_t>(rowCentre - 1)];
    const Index end = cellStart_[static_cast<std::size_t>(rowCentre + 2)];
    for (Index k = begin; k < end; ++k) {
      const Index j = sorted_[static_cast<std::size_t>(k)];
      Point xij;
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) {
        xij[d] = xi[d] - s.x[d][j];
        r2 += xij[d] * xij[d];
      }
      if (r2 < cut2 && j != i) f(j, xij, std::sqrt(r2));
    }
  };
  if constexpr (D == 2) {
    for (Index dy = -1; dy <= 1; ++dy) visitRow(c + dy * n_[0]);
  } else {
    for (Index dz = -1; dz <= 1; ++dz)
      for (Index dy = -1; dy <= 1; ++dy) visitRow(c + dy * n_[0] + dz * n_[0] * n_[1]);
  }
}

extern template class CellList<2>;
extern template class CellList<3>;

}  // namespace sph
