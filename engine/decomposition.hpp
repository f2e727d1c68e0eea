#pragma once
/// @file decomposition.hpp
/// @brief The split of a uniform cell grid over ranks (issue 20): recursive coordinate bisection
/// (RCB) over cells weighted by the particles each holds, and the ranks a rank exchanges halos
/// with. Serial and deterministic: every rank computes the same split from the same global cell
/// weights, so no rank has to be told who owns what. Why home-made and not Zoltan: docs/mpi.md.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "engine/cell_list.hpp"

namespace sph {

/// A uniform grid of cells numbered x fastest (as CellList numbers its cells): the number of cells
/// along each axis and which axes wrap around (the last cell of a periodic axis touches its first).
template <int D>
struct CellGrid {
  std::array<std::int64_t, D> cells{};
  std::array<bool, D> periodic{};

  std::int64_t cellCount() const {
    std::int64_t n = 1;
    for (const std::int64_t c : cells) n *= c;
    return n;
  }
};

/// Which rank owns each cell, and how evenly the weight came out.
struct Decomposition {
  std::vector<std::int32_t> owner;  ///< per cell (grid numbering), the owning rank 0 .. parts-1
  std::vector<double> partWeight;   ///< per rank, the summed weight of the cells it owns
  double imbalance = 0.0;           ///< max(partWeight) / mean(partWeight) - 1; 0 is perfect
};

/// Why a grid cannot be split (reported by the caller, e.g. "more ranks than occupied cells").
struct DecompositionError {
  std::string message;
};

/// Splits `grid` into `parts` boxes of cells by recursive coordinate bisection: the box's axis
/// along which its occupied cells (weight > 0) extend furthest is cut between two slabs of
/// cells where the heavier side per part is lightest, the parts halved (an odd count: floor or
/// ceil of half to the left, whichever balances better; divided otherwise only where no halving
/// cut leaves every part an occupied cell), until each box is one part. Each part is then a box, so compact and connected, holds at least one
/// occupied cell, and on grids of many slabs the largest part exceeds the mean by less than the
/// weight of one slab. Periodic axes are cut like the others (a part never wraps).
/// `weights` has one entry per cell, >= 0 (e.g. its particle count). An error when the weights do
/// not fit the grid, when there are more parts than occupied cells (with parts > 1), or when no
/// cut can leave every part an occupied cell.
template <int D>
std::variant<Decomposition, DecompositionError> decomposeCells(const CellGrid<D>& grid, std::span<const double> weights,
                                                               int parts);

/// The ranks other than `rank` that own a cell within `layers` cells (along every axis, so the
/// (2 layers + 1)^D block) of a cell `rank` owns: those it exchanges halo particles with when
/// the cell edge is the interaction radius and `layers` is 1. Periodic axes wrap. Ascending.
template <int D>
std::vector<int> haloRanks(const CellGrid<D>& grid, std::span<const std::int32_t> owner, int rank, int layers);

/// For each cell of `grid`, the ranks owning a cell within `layers` cells of it (the (2 layers +
/// 1)^D block around it, itself included; periodic axes wrap), ascending: the ranks that keep a
/// copy of the particles in that cell.
template <int D>
std::vector<std::vector<std::int32_t>> ownersNear(const CellGrid<D>& grid, std::span<const std::int32_t> owner, int layers);

/// The interior of a CellList's grid (without its one cell of padding on every side, which never
/// holds a particle) and its periodic axes: the grid a run decomposes.
template <int D>
CellGrid<D> interiorGrid(const CellList<D>& list) {
  CellGrid<D> grid;
  for (int d = 0; d < D; ++d) {
    grid.cells[d] = list.gridSize()[d] - 2;
    grid.periodic[d] = list.periodic()[d];
  }
  return grid;
}

/// The particles (of every kind) each interior cell of a built CellList holds, in the numbering
/// of interiorGrid(list): the weights for decomposeCells.
template <int D>
std::vector<double> interiorCellCounts(const CellList<D>& list) {
  const CellGrid<D> grid = interiorGrid(list);
  std::vector<double> counts(static_cast<std::size_t>(grid.cellCount()));
  std::array<std::int64_t, D> k{};
  for (std::size_t c = 0; c < counts.size(); ++c) {
    Eigen::Index cell = 0, stride = 1;
    for (int d = 0; d < D; ++d) {
      cell += (k[d] + 1) * stride;
      stride *= list.gridSize()[d];
    }
    counts[c] = static_cast<double>(list.cellStart(cell + 1) - list.cellStart(cell));
    for (int d = 0; d < D && ++k[d] == grid.cells[d]; ++d) k[d] = 0;
  }
  return counts;
}

}  // namespace sph
