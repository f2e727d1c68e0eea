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
/// The result is the full pass's, bit for bit. Each cell that holds boundary particles (a fixed
/// list: walls never move) checks its 3^D block, where a cell holds fluid if the cell list put more
/// particles in it than its boundary ones: a few lookups per boundary cell, no pass over the fluid.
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
    if (static_cast<Eigen::Index>(boundaryMark_.size()) != nBoundary ||
        static_cast<Eigen::Index>(staticCount_.size()) != cells.cellCount()) {
      mapBoundary(s, cells);
      visitAll_ = true;
    }
    if (++stamp_ == 0) {  // wrapped: old marks could alias the new stamp
      std::fill(boundaryMark_.begin(), boundaryMark_.end(), 0);
      stamp_ = 1;
    }
    previousWalls_.swap(activeWalls_);
    previousDummies_.swap(activeDummies_);
    activeWalls_.clear();
    activeDummies_.clear();
    constexpr std::size_t kBlock = D == 2 ? 9 : 27;
    for (std::size_t k = 0; k + 1 < memberStart_.size(); ++k) {
      bool near = false;
      // A cell holds fluid if it holds more particles than its (fixed) boundary ones.
      for (std::size_t q = k * kBlock; q < (k + 1) * kBlock && !near; ++q) {
        const Eigen::Index c = block_[q];
        near = cells.cellStart(c + 1) - cells.cellStart(c) > staticCount_[static_cast<std::size_t>(c)];
      }
      if (!near) continue;
      for (auto m = memberStart_[k]; m < memberStart_[k + 1]; ++m) {
        const Offset b = members_[static_cast<std::size_t>(m)];
        boundaryMark_[static_cast<std::size_t>(b)] = stamp_;
        (b < s.nWall ? activeWalls_ : activeDummies_).push_back(b);
      }
    }
    // Walls first, then dummies; each: the active ones, then those to reset.
    visits_.clear();
    auto add = [&](const std::vector<Offset>& active, const std::vector<Offset>& previous, Offset begin, Offset end) {
      visits_.insert(visits_.end(), active.begin(), active.end());
      if (visitAll_) {
        for (Offset b = begin; b < end; ++b)
          if (boundaryMark_[static_cast<std::size_t>(b)] != stamp_) visits_.push_back(b);
      } else {
        for (Offset b : previous)
          if (boundaryMark_[static_cast<std::size_t>(b)] != stamp_) visits_.push_back(b);
      }
    };
    add(activeWalls_, previousWalls_, 0, static_cast<Offset>(s.nWall));
    wallVisits_ = visits_.size();
    add(activeDummies_, previousDummies_, static_cast<Offset>(s.nWall), static_cast<Offset>(nBoundary));
    visitAll_ = false;
  }

  /// The next update visits every boundary particle (the store was replaced, e.g. by a restore).
  void reset() { visitAll_ = true; }

  /// Wall particles to visit (offsets from wallBegin()).
  std::span<const Offset> walls() const { return {visits_.data(), wallVisits_}; }
  /// Wall and dummy particles to visit (offsets from wallBegin()): the walls first.
  std::span<const Offset> boundary() const { return visits_; }
  /// The dummies whose nearest wall particle is wall offset w (offsets from wallBegin()).
  std::span<const Offset> dummiesOf(Offset w) const {
    const auto begin = dummyStart_[static_cast<std::size_t>(w)], end = dummyStart_[static_cast<std::size_t>(w) + 1];
    return {dummies_.data() + begin, static_cast<std::size_t>(end - begin)};
  }
  /// Boundary particles with a fluid particle in their block of cells at the last update.
  std::size_t activeCount() const { return activeWalls_.size() + activeDummies_.size(); }
  /// Bytes held by its arrays (their capacity).
  std::size_t bytesAllocated() const {
    return sizeof(std::uint32_t) * boundaryMark_.capacity() + sizeof(std::int32_t) * staticCount_.capacity() +
           sizeof(Eigen::Index) * block_.capacity() +
           sizeof(Offset) * (memberStart_.capacity() + members_.capacity() + activeWalls_.capacity() +
                             activeDummies_.capacity() + previousWalls_.capacity() + previousDummies_.capacity() +
                             visits_.capacity() + dummyStart_.capacity() + dummies_.capacity());
  }

 private:
  /// The fixed layout of the boundary particles in the cells (walls never move): how many of them
  /// each cell holds, each cell that holds some with its members and its 3^D block of cells, and
  /// each wall particle's dummies (the inverse of s.nearestWall).
  void mapBoundary(const ParticleStore<D>& s, const CellList<D>& cells) {
    const Eigen::Index nBoundary = s.nWall + s.nDummy;
    boundaryMark_.assign(static_cast<std::size_t>(nBoundary), 0);
    staticCount_.assign(static_cast<std::size_t>(cells.cellCount()), 0);
    std::vector<std::pair<Eigen::Index, Offset>> byCell;  // (cell, offset), as the cell list bins them
    for (Offset b = 0; b < static_cast<Offset>(nBoundary); ++b) {
      const Eigen::Index c = cells.cellOf(s, s.wallBegin() + b);
      ++staticCount_[static_cast<std::size_t>(c)];
      byCell.emplace_back(c, b);
    }
    std::sort(byCell.begin(), byCell.end());
    members_.clear();
    memberStart_.assign(1, 0);
    block_.clear();
    const auto& n = cells.gridSize();
    for (std::size_t q = 0; q < byCell.size(); ++q) {
      members_.push_back(byCell[q].second);
      if (q + 1 < byCell.size() && byCell[q + 1].first == byCell[q].first) continue;
      memberStart_.push_back(static_cast<Offset>(members_.size()));
      std::array<Eigen::Index, D> at;  // the cell's coordinates
      for (Eigen::Index rest = byCell[q].first, d = 0; d < D; ++d) {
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
        block_.push_back(near);
        int d = 0;
        for (; d < D; ++d) {
          if (++off[d] <= 1) break;
          off[d] = -1;
        }
        if (d == D) break;
      }
    }
    dummyStart_.assign(static_cast<std::size_t>(s.nWall) + 1, 0);
    for (auto w : s.nearestWall) ++dummyStart_[static_cast<std::size_t>(w) + 1];
    for (std::size_t w = 0; w < static_cast<std::size_t>(s.nWall); ++w) dummyStart_[w + 1] += dummyStart_[w];
    dummies_.resize(s.nearestWall.size());
    std::vector<Offset> fill(dummyStart_.begin(), dummyStart_.end() - 1);
    for (std::size_t k = 0; k < s.nearestWall.size(); ++k)
      dummies_[static_cast<std::size_t>(fill[static_cast<std::size_t>(s.nearestWall[k])]++)] =
          static_cast<Offset>(s.nWall + static_cast<Eigen::Index>(k));
    activeWalls_.clear();
    activeDummies_.clear();
  }

  std::uint32_t stamp_ = 0;                 ///< this update's mark
  std::vector<std::uint32_t> boundaryMark_; ///< per boundary particle: stamp_ if active
  std::vector<std::int32_t> staticCount_;   ///< per cell: the boundary particles it holds
  std::vector<Offset> memberStart_, members_;  ///< per cell with boundary particles: its members
  std::vector<Eigen::Index> block_;         ///< per cell with boundary particles: its 3^D cells
  std::vector<Offset> activeWalls_, activeDummies_, previousWalls_, previousDummies_, visits_;
  std::size_t wallVisits_ = 0;              ///< visits_[0 .. wallVisits_) are walls
  std::vector<Offset> dummyStart_, dummies_;
  bool visitAll_ = true;
};

}  // namespace sph
