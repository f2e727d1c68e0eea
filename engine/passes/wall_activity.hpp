#pragma once
/// @file wall_activity.hpp
/// @brief WallActivity: the wall and dummy particles the wall passes visit this step, taken from
/// the cell list once a step (the step table's wall_activity pass, right after cell_list).
///
/// Why: a plate is mostly far from the drop. A boundary particle whose 3^D block of cells holds no
/// fluid particle has no fluid neighbour, so each wall pass writes there what it writes with no
/// fluid near (p = 0 and rho = eos.density(0), tau = 0, no slip, vNoSlip = vPred), and no other
/// pass writes boundary particles: the value stays right while the particle stays away from the
/// fluid. So a pass visits, and runs its unchanged per-particle code (same sums, same order) on,
///   - the active particles: a fluid particle in their block of cells;
///   - those active at the last update and not now, once, to write the no-fluid value;
///   - every boundary particle at the first update and after reset() (the store may hold anything).
/// The result is the full pass's, bit for bit. The block is found from the fluid side: each cell
/// holding fluid marks its 3^D block, and the boundary particles of the marked cells are listed.
/// With a periodic axis the blocks wrap along every axis: a few extra particles are visited, none
/// is missed.
/// Indices are offsets from wallBegin() (walls first, then dummies), so removing fluid particles
/// leaves them valid.
#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/particle_store.hpp"

namespace sph {

template <int D>
class WallActivity {
 public:
  using Offset = std::int32_t;  ///< a boundary particle's index minus wallBegin()

  /// Find this step's visits from the cell list as last built on the store's current order.
  void update(const ParticleStore<D>& s, const CellList<D>& cells) {
    const Eigen::Index nBoundary = s.nWall + s.nDummy;
    if (static_cast<Eigen::Index>(boundaryMark_.size()) != nBoundary) {
      boundaryMark_.assign(static_cast<std::size_t>(nBoundary), 0);
      mapDummies(s);
      visitAll_ = true;
    }
    if (static_cast<Eigen::Index>(nearMark_.size()) != cells.cellCount()) {
      nearMark_.assign(static_cast<std::size_t>(cells.cellCount()), 0);
    }
    if (++stamp_ == 0) {  // wrapped: old marks could alias the new stamp
      std::fill(nearMark_.begin(), nearMark_.end(), 0);
      std::fill(boundaryMark_.begin(), boundaryMark_.end(), 0);
      stamp_ = 1;
    }
    markNearCells(s, cells);
    previous_.swap(active_);
    active_.clear();
    const auto& sorted = cells.sorted();
    for (Eigen::Index c : nearCells_)
      for (Eigen::Index k = cells.cellStart(c); k < cells.cellStart(c + 1); ++k) {
        const Eigen::Index j = sorted[static_cast<std::size_t>(k)];
        if (j < s.wallBegin()) continue;
        const auto b = static_cast<Offset>(j - s.wallBegin());
        boundaryMark_[static_cast<std::size_t>(b)] = stamp_;
        active_.push_back(b);
      }
    visits_ = active_;
    if (visitAll_) {
      for (Offset b = 0; b < static_cast<Offset>(nBoundary); ++b)
        if (boundaryMark_[static_cast<std::size_t>(b)] != stamp_) visits_.push_back(b);
      visitAll_ = false;
    } else {
      for (Offset b : previous_)
        if (boundaryMark_[static_cast<std::size_t>(b)] != stamp_) visits_.push_back(b);
    }
    // In index order: neighbouring particles are near in memory, and the walls come first.
    std::sort(visits_.begin(), visits_.end());
    wallVisits_ = static_cast<std::size_t>(
        std::lower_bound(visits_.begin(), visits_.end(), static_cast<Offset>(s.nWall)) - visits_.begin());
  }

  /// The next update visits every boundary particle (the store was replaced, e.g. by a restore).
  void reset() { visitAll_ = true; }

  /// Wall particles to visit (offsets from wallBegin(), ascending).
  std::span<const Offset> walls() const { return {visits_.data(), wallVisits_}; }
  /// Wall and dummy particles to visit (offsets from wallBegin(), ascending).
  std::span<const Offset> boundary() const { return visits_; }
  /// The dummies whose nearest wall particle is wall offset w (offsets from wallBegin()).
  std::span<const Offset> dummiesOf(Offset w) const {
    const auto begin = dummyStart_[static_cast<std::size_t>(w)], end = dummyStart_[static_cast<std::size_t>(w) + 1];
    return {dummies_.data() + begin, static_cast<std::size_t>(end - begin)};
  }
  /// Boundary particles with a fluid particle in their block of cells at the last update.
  std::size_t activeCount() const { return active_.size(); }

 private:
  /// nearCells_ := the cells within one cell of a cell that holds a fluid particle.
  void markNearCells(const ParticleStore<D>& s, const CellList<D>& cells) {
    nearCells_.clear();
    const auto& sorted = cells.sorted();
    const auto& n = cells.gridSize();
    for (Eigen::Index c = 0; c < cells.cellCount(); ++c) {
      bool fluid = false;
      for (Eigen::Index k = cells.cellStart(c); k < cells.cellStart(c + 1) && !fluid; ++k)
        fluid = sorted[static_cast<std::size_t>(k)] < s.nFluid;
      if (!fluid) continue;
      std::array<Eigen::Index, D> at;  // c's cell coordinates
      for (Eigen::Index rest = c, d = 0; d < D; ++d) {
        at[d] = rest % n[d];
        rest /= n[d];
      }
      std::array<Eigen::Index, D> off;
      off.fill(-1);
      while (true) {
        Eigen::Index near = 0, stride = 1;
        for (int d = 0; d < D; ++d) {
          Eigen::Index k = at[d] + off[d];
          if (cells.anyPeriodic()) {  // as the visitor wraps: interior cells are 1 .. n-2
            if (k < 1) k += n[d] - 2;
            if (k > n[d] - 2) k -= n[d] - 2;
          }
          near += k * stride;
          stride *= n[d];
        }
        if (nearMark_[static_cast<std::size_t>(near)] != stamp_) {
          nearMark_[static_cast<std::size_t>(near)] = stamp_;
          nearCells_.push_back(near);
        }
        int d = 0;
        for (; d < D; ++d) {
          if (++off[d] <= 1) break;
          off[d] = -1;
        }
        if (d == D) break;
      }
    }
  }

  /// dummyStart_/dummies_: each wall particle's dummies (the inverse of s.nearestWall).
  void mapDummies(const ParticleStore<D>& s) {
    dummyStart_.assign(static_cast<std::size_t>(s.nWall) + 1, 0);
    for (auto w : s.nearestWall) ++dummyStart_[static_cast<std::size_t>(w) + 1];
    for (std::size_t w = 0; w < static_cast<std::size_t>(s.nWall); ++w) dummyStart_[w + 1] += dummyStart_[w];
    dummies_.resize(s.nearestWall.size());
    std::vector<Offset> fill(dummyStart_.begin(), dummyStart_.end() - 1);
    for (std::size_t k = 0; k < s.nearestWall.size(); ++k)
      dummies_[static_cast<std::size_t>(fill[static_cast<std::size_t>(s.nearestWall[k])]++)] =
          static_cast<Offset>(s.nWall + static_cast<Eigen::Index>(k));
  }

  std::uint32_t stamp_ = 0;                ///< this update's mark
  std::vector<std::uint32_t> nearMark_;     ///< per cell: stamp_ if near a fluid cell
  std::vector<std::uint32_t> boundaryMark_; ///< per boundary particle: stamp_ if active
  std::vector<Eigen::Index> nearCells_;
  std::vector<Offset> active_, previous_, visits_;
  std::size_t wallVisits_ = 0;              ///< visits_[0 .. wallVisits_) are walls
  std::vector<Offset> dummyStart_, dummies_;
  bool visitAll_ = true;
};

}  // namespace sph
