#pragma once
/// @file cell_list.hpp
/// @brief Uniform cell list (cell edge >= kernel support) rebuilt by a counting sort in O(N),
/// and the one neighbour visitor every pass uses.
///
/// The grid has one empty cell of padding on every side, so the 3^D block around any particle's
/// cell is always inside the grid and the visitor needs no bounds checks. Cells are numbered
/// x-fastest, so the three cells of a row are one contiguous range of the sorted order.
///
/// A periodic axis has exactly [lo, hi) as its period: its cells tile the period (edge =
/// period / floor(period / cutoff) >= cutoff, at least 3 cells so no cell is visited twice), the
/// neighbour cells wrap around, and x_ij is the minimum image. Particles must already lie in
/// [lo, hi) along that axis (the simulation wraps them after each drift).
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

  using Periodic = std::array<bool, D>;

  /// Grid over [lo, hi] (padded by one cell each side), cells of edge >= cutoff_m; axes marked
  /// in `periodic` wrap with period hi - lo.
  CellList(const Point& lo, const Point& hi, double cutoff_m, const Periodic& periodic = {});

  /// Bin every particle of `store` (counting sort, OpenMP-threaded, deterministic order).
  /// Particles outside [lo, hi] are clamped into the edge cells (the caller removes escapees
  /// beforehand; clamping only keeps a stray particle from corrupting memory).
  /// Wall and dummy particles never move: their cells are computed on the first build (and
  /// again only if their number changes), not every step.
  void build(const ParticleStore<D>& store);

  /// Call f(j, x_ij, r_ij) for every j != i with r_ij < cutoff, x_ij = x_i - x_j.
  template <class F>
  void forEachNeighbor(const ParticleStore<D>& s, Index i, F&& f) const;

  /// As forEachNeighbor, for the fluid neighbours (j < s.nFluid) only, in the same order. A cell
  /// holds its particles in index order (build's sort is stable), so its fluid come first and its
  /// scan stops at its first wall or dummy particle: a wall particle's gather then skips the wall
  /// and dummy particles around it, most of its candidates.
  template <class F>
  void forEachFluidNeighbor(const ParticleStore<D>& s, Index i, F&& f) const;

  double cutoff() const { return cutoff_; }
  bool anyPeriodic() const { return anyPeriodic_; }
  /// Which axes wrap (their interior cells 1 .. n-2 tile the period).
  const Periodic& periodic() const { return periodic_; }
  /// x_i - x_j along axis d exactly as the visitor computes it: the minimum image on a periodic
  /// axis (NeighbourList recomputes x_ij with it).
  double separation(int d, double xi, double xj) const {
    double dx = xi - xj;
    if (periodic_[d]) {
      if (dx > halfPeriod_[d]) dx -= period_[d];
      else if (dx < -halfPeriod_[d]) dx += period_[d];
    }
    return dx;
  }
  Index cellCount() const { return static_cast<Index>(cellStart_.size()) - 1; }
  const std::array<Index, D>& gridSize() const { return n_; }
  /// Particle indices in cell order; cell c holds sorted()[cellStart(c) .. cellStart(c+1)).
  const std::vector<std::int32_t>& sorted() const { return sorted_; }
  Index cellStart(Index c) const { return cellStart_[static_cast<std::size_t>(c)]; }
  Index cellOf(const ParticleStore<D>& s, Index i) const;

 private:
  template <class F>
  void forEachNeighborPeriodic(const ParticleStore<D>& s, Index i, F&& f) const;
  /// The 3^D block of i's cell without a periodic axis: every particle, or the fluid ones only.
  template <bool kFluidOnly, class F>
  void forEachNeighborInBlock(const ParticleStore<D>& s, Index i, F&& f) const;

  Point lo_;
  double cutoff_;
  Point invEdge_;           // per axis: a periodic axis stretches its cells to tile the period
  Periodic periodic_;
  bool anyPeriodic_ = false;
  Point period_{}, halfPeriod_{};
  std::array<Index, D> n_;
  std::vector<std::int32_t> cellStart_;   // size cells + 1
  std::vector<std::int32_t> cellOfParticle_;
  std::vector<std::int32_t> sorted_;
  std::vector<std::int32_t> threadCounts_;  // per-thread histograms for the parallel sort
  static constexpr std::size_t kTotalStride = 16;  // one 64-byte line per thread's total
  std::vector<std::int32_t> rangeTotals_;   // each thread's count over its range of cells
  std::vector<std::int32_t> boundaryCells_; // cells of the wall and dummy particles, in order
};

template <int D>
inline Eigen::Index CellList<D>::cellOf(const ParticleStore<D>& s, Index i) const {
  Index c = 0, stride = 1;
  for (int d = 0; d < D; ++d) {
    Index k = static_cast<Index>(std::floor((s.x()[d][i] - lo_[d]) * invEdge_[d])) + 1;
    k = k < 1 ? 1 : (k > n_[d] - 2 ? n_[d] - 2 : k);
    c += k * stride;
    stride *= n_[d];
  }
  return c;
}

template <int D>
template <class F>
inline void CellList<D>::forEachNeighbor(const ParticleStore<D>& s, Index i, F&& f) const {
  if (anyPeriodic_) forEachNeighborPeriodic(s, i, std::forward<F>(f));
  else forEachNeighborInBlock<false>(s, i, std::forward<F>(f));
}

template <int D>
template <class F>
inline void CellList<D>::forEachFluidNeighbor(const ParticleStore<D>& s, Index i, F&& f) const {
  const Index nFluid = s.nFluid;
  if (anyPeriodic_) {
    forEachNeighborPeriodic(s, i, [&](Index j, const Point& xij, double r) {
      if (j < nFluid) f(j, xij, r);
    });
  } else {
    forEachNeighborInBlock<true>(s, i, std::forward<F>(f));
  }
}

template <int D>
template <bool kFluidOnly, class F>
inline void CellList<D>::forEachNeighborInBlock(const ParticleStore<D>& s, Index i, F&& f) const {
  const double cut2 = cutoff_ * cutoff_;
  const Index c = cellOfParticle_[static_cast<std::size_t>(i)];
  const Index nFluid = s.nFluid;
  Point xi;
  for (int d = 0; d < D; ++d) xi[d] = s.x()[d][i];
  // The particles at sorted positions [begin, end); fluid only: up to the first wall or dummy.
  auto visitRange = [&](Index begin, Index end) {
    for (Index k = begin; k < end; ++k) {
      const Index j = sorted_[static_cast<std::size_t>(k)];
      if constexpr (kFluidOnly)
        if (j >= nFluid) return;  // the rest of the cell is wall and dummy particles
      Point xij;
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) {
        xij[d] = xi[d] - s.x()[d][j];
        r2 += xij[d] * xij[d];
      }
      if (r2 < cut2 && j != i) f(j, xij, std::sqrt(r2));
    }
  };
  // A row of three cells is contiguous in sorted order: one range, or one per cell when each
  // cell's walls are to be skipped.
  auto visitRow = [&](Index rowCentre) {
    if constexpr (kFluidOnly) {
      for (Index cell = rowCentre - 1; cell <= rowCentre + 1; ++cell)
        visitRange(cellStart_[static_cast<std::size_t>(cell)], cellStart_[static_cast<std::size_t>(cell + 1)]);
    } else {
      visitRange(cellStart_[static_cast<std::size_t>(rowCentre - 1)], cellStart_[static_cast<std::size_t>(rowCentre + 2)]);
    }
  };
  if constexpr (D == 2) {
    for (Index dy = -1; dy <= 1; ++dy) visitRow(c + dy * n_[0]);
  } else {
    for (Index dz = -1; dz <= 1; ++dz)
      for (Index dy = -1; dy <= 1; ++dy) visitRow(c + dy * n_[0] + dz * n_[0] * n_[1]);
  }
}

template <int D>
template <class F>
void CellList<D>::forEachNeighborPeriodic(const ParticleStore<D>& s, Index i, F&& f) const {
  const double cut2 = cutoff_ * cutoff_;
  std::array<Index, D> k;  // cell coordinates of i (1 .. n-2 inside the padding)
  Index c = cellOfParticle_[static_cast<std::size_t>(i)];
  for (int d = 0; d < D; ++d) {
    k[d] = c % n_[d];
    c /= n_[d];
  }
  Point xi;
  for (int d = 0; d < D; ++d) xi[d] = s.x()[d][i];
  std::array<Index, D> off;
  off.fill(-1);
  while (true) {
    Index cell = 0, stride = 1;
    for (int d = 0; d < D; ++d) {
      Index kk = k[d] + off[d];
      if (periodic_[d]) {  // interior cells are 1 .. n-2; wrap into them
        if (kk < 1) kk += n_[d] - 2;
        if (kk > n_[d] - 2) kk -= n_[d] - 2;
      }
      cell += kk * stride;
      stride *= n_[d];
    }
    const Index begin = cellStart_[static_cast<std::size_t>(cell)];
    const Index end = cellStart_[static_cast<std::size_t>(cell + 1)];
    for (Index q = begin; q < end; ++q) {
      const Index j = sorted_[static_cast<std::size_t>(q)];
      Point xij;
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) {
        xij[d] = separation(d, xi[d], s.x()[d][j]);
        r2 += xij[d] * xij[d];
      }
      if (r2 < cut2 && j != i) f(j, xij, std::sqrt(r2));
    }
    int d = 0;
    for (; d < D; ++d) {
      if (++off[d] <= 1) break;
      off[d] = -1;
    }
    if (d == D) break;
  }
}

extern template class CellList<2>;
extern template class CellList<3>;

}  // namespace sph
