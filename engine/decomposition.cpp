#include "engine/decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sph {

namespace {

// A box of cells [lo, hi) along each axis.
template <int D>
struct CellBox {
  std::array<std::int64_t, D> lo{}, hi{};
};

// Calls f(cell index, coordinates) for every cell of `box`, x fastest.
template <int D, class F>
void forEachCell(const CellGrid<D>& grid, const CellBox<D>& box, F&& f) {
  for (int d = 0; d < D; ++d)
    if (box.lo[d] >= box.hi[d]) return;
  std::array<std::int64_t, D> k = box.lo;
  while (true) {
    std::int64_t c = 0, stride = 1;
    for (int d = 0; d < D; ++d) {
      c += k[d] * stride;
      stride *= grid.cells[d];
    }
    f(c, k);
    int d = 0;
    for (; d < D; ++d) {
      if (++k[d] < box.hi[d]) break;
      k[d] = box.lo[d];
    }
    if (d == D) return;
  }
}

// One cut of a box: left = [lo, at) along `axis` gets `leftParts` of the parts.
struct Cut {
  int axis = -1;
  std::int64_t at = 0;
  int leftParts = 0;
  double score = 0.0;  // the heavier side's weight per part
};

template <int D>
class Bisection {
 public:
  Bisection(const CellGrid<D>& grid, std::span<const double> weights, Decomposition& out)
      : grid_(grid), weights_(weights), out_(out) {}

  // Gives the cells of `box` to parts first .. first + parts - 1; false if a cut is impossible.
  bool split(const CellBox<D>& box, int first, int parts) {
    if (parts == 1) {
      forEachCell(grid_, box, [&](std::int64_t c, const auto&) {
        out_.owner[static_cast<std::size_t>(c)] = first;
        out_.partWeight[static_cast<std::size_t>(first)] += weights_[static_cast<std::size_t>(c)];
      });
      return true;
    }
    // Per axis, the weight and the number of occupied cells of each slab of the box.
    std::array<std::vector<double>, D> slabWeight;
    std::array<std::vector<std::int64_t>, D> slabOccupied;
    for (int d = 0; d < D; ++d) {
      slabWeight[d].assign(static_cast<std::size_t>(box.hi[d] - box.lo[d]), 0.0);
      slabOccupied[d].assign(slabWeight[d].size(), 0);
    }
    forEachCell(grid_, box, [&](std::int64_t c, const std::array<std::int64_t, D>& k) {
      const double w = weights_[static_cast<std::size_t>(c)];
      for (int d = 0; d < D; ++d) {
        const auto s = static_cast<std::size_t>(k[d] - box.lo[d]);
        slabWeight[d][s] += w;
        if (w > 0.0) ++slabOccupied[d][s];
      }
    });
    // Cut across the longest extent of the occupied cells (the box's own extent breaks ties),
    // which keeps the parts compact; another axis only if no cut along it leaves every part an
    // occupied cell.
    std::array<int, D> axes;
    std::array<std::int64_t, D> occupiedExtent{};
    for (int d = 0; d < D; ++d) {
      axes[d] = d;
      const auto& occ = slabOccupied[d];
      const auto first = std::find_if(occ.begin(), occ.end(), [](std::int64_t n) { return n > 0; });
      const auto last = std::find_if(occ.rbegin(), occ.rend(), [](std::int64_t n) { return n > 0; });
      occupiedExtent[d] = first == occ.end() ? 0 : static_cast<std::int64_t>(occ.rend() - last) - (first - occ.begin());
    }
    std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) {
      if (occupiedExtent[a] != occupiedExtent[b]) return occupiedExtent[a] > occupiedExtent[b];
      return box.hi[a] - box.lo[a] > box.hi[b] - box.lo[b];
    });
    // The parts halved (an odd count either way); only if no axis allows that, any division.
    for (const bool halves : {true, false}) {
      for (const int axis : axes) {
        Cut best;
        for (int leftParts = 1; leftParts < parts; ++leftParts) {
          if (halves && leftParts != parts / 2 && leftParts != parts - parts / 2) continue;
          const Cut cut = bestCut(slabWeight[axis], slabOccupied[axis], axis, leftParts, parts);
          if (cut.axis >= 0 && (best.axis < 0 || cut.score < best.score)) best = cut;
        }
        if (best.axis < 0) continue;
        CellBox<D> left = box, right = box;
        left.hi[axis] = box.lo[axis] + best.at;
        right.lo[axis] = box.lo[axis] + best.at;
        return split(left, first, best.leftParts) && split(right, first + best.leftParts, parts - best.leftParts);
      }
    }
    return false;
  }

 private:
  // The cut between slabs (after slab at - 1) that minimises the heavier side's weight per part
  // while each side keeps at least one occupied cell per part; axis -1 if there is none. Among
  // equal cuts (an empty gap between slabs) the middle of the first run of them.
  static Cut bestCut(const std::vector<double>& weight, const std::vector<std::int64_t>& occupied, int axis,
                     int leftParts, int parts) {
    const double total = std::accumulate(weight.begin(), weight.end(), 0.0);
    const std::int64_t totalOccupied = std::accumulate(occupied.begin(), occupied.end(), std::int64_t{0});
    const int rightParts = parts - leftParts;
    Cut best;
    std::int64_t runEnd = 0;  // the last cut of the first run of equal best cuts
    double left = 0.0;
    std::int64_t leftOccupied = 0;
    bool inRun = false;
    for (std::size_t at = 1; at < weight.size(); ++at) {
      left += weight[at - 1];
      leftOccupied += occupied[at - 1];
      const bool feasible = leftOccupied >= leftParts && totalOccupied - leftOccupied >= rightParts;
      if (!feasible) {
        inRun = false;
        continue;
      }
      const double score = std::max(left / leftParts, (total - left) / rightParts);
      if (best.axis < 0 || score < best.score) {
        best = Cut{axis, static_cast<std::int64_t>(at), leftParts, score};
        runEnd = best.at;
        inRun = true;
      } else if (inRun && score == best.score) {
        runEnd = static_cast<std::int64_t>(at);
      } else {
        inRun = false;
      }
    }
    if (best.axis >= 0) best.at += (runEnd - best.at) / 2;
    return best;
  }

  const CellGrid<D>& grid_;
  std::span<const double> weights_;
  Decomposition& out_;
};

}  // namespace

template <int D>
std::variant<Decomposition, DecompositionError> decomposeCells(const CellGrid<D>& grid, std::span<const double> weights,
                                                               int parts) {
  if (parts < 1) return DecompositionError{"cannot split the cells into " + std::to_string(parts) + " parts"};
  for (int d = 0; d < D; ++d)
    if (grid.cells[d] < 1) return DecompositionError{"the cell grid has no cells along axis " + std::to_string(d)};
  if (static_cast<std::int64_t>(weights.size()) != grid.cellCount())
    return DecompositionError{std::to_string(weights.size()) + " cell weights for a grid of " +
                              std::to_string(grid.cellCount()) + " cells"};
  std::int64_t occupied = 0;
  for (const double w : weights) {
    if (!(w >= 0.0) || !std::isfinite(w)) return DecompositionError{"a cell weight is negative or not finite"};
    if (w > 0.0) ++occupied;
  }
  if (parts > 1 && parts > occupied)
    return DecompositionError{std::to_string(parts) + " ranks but only " + std::to_string(occupied) +
                              " cells hold particles: use at most " + std::to_string(std::max<std::int64_t>(occupied, 1)) +
                              " ranks"};
  Decomposition out;
  out.owner.assign(weights.size(), 0);
  out.partWeight.assign(static_cast<std::size_t>(parts), 0.0);
  CellBox<D> all;
  all.hi = grid.cells;
  if (!Bisection<D>(grid, weights, out).split(all, 0, parts))
    return DecompositionError{"no cut between slabs of cells leaves each of the " + std::to_string(parts) +
                              " ranks a cell with particles: use fewer ranks"};
  const double total = std::accumulate(out.partWeight.begin(), out.partWeight.end(), 0.0);
  const double mean = total / parts;
  out.imbalance = mean > 0.0 ? *std::max_element(out.partWeight.begin(), out.partWeight.end()) / mean - 1.0 : 0.0;
  return out;
}

template <int D>
std::vector<std::vector<std::int32_t>> ownersNear(const CellGrid<D>& grid, std::span<const std::int32_t> owner, int layers) {
  std::vector<std::vector<std::int32_t>> near(static_cast<std::size_t>(grid.cellCount()));
  CellBox<D> all;
  all.hi = grid.cells;
  CellGrid<D> offsets;  // the block of offsets -layers .. layers along every axis
  offsets.cells.fill(2 * layers + 1);
  forEachCell(grid, all, [&](std::int64_t c, const std::array<std::int64_t, D>& k) {
    std::vector<std::int32_t>& ranks = near[static_cast<std::size_t>(c)];
    for (std::int64_t o = 0; o < offsets.cellCount(); ++o) {
      std::int64_t rest = o, neighbour = 0, stride = 1;
      bool inside = true;
      for (int d = 0; d < D; ++d) {
        std::int64_t kk = k[d] + rest % (2 * layers + 1) - layers;
        rest /= 2 * layers + 1;
        if (grid.periodic[d]) kk = ((kk % grid.cells[d]) + grid.cells[d]) % grid.cells[d];
        else if (kk < 0 || kk >= grid.cells[d]) inside = false;
        neighbour += kk * stride;
        stride *= grid.cells[d];
      }
      if (inside) ranks.push_back(owner[static_cast<std::size_t>(neighbour)]);
    }
    std::sort(ranks.begin(), ranks.end());
    ranks.erase(std::unique(ranks.begin(), ranks.end()), ranks.end());
  });
  return near;
}

template <int D>
std::vector<int> haloRanks(const CellGrid<D>& grid, std::span<const std::int32_t> owner, int rank, int layers) {
  const auto near = ownersNear(grid, owner, layers);
  std::vector<int> ranks;
  for (std::size_t c = 0; c < near.size(); ++c)
    if (owner[c] == rank)
      for (const std::int32_t other : near[c])
        if (other != rank) ranks.push_back(other);
  std::sort(ranks.begin(), ranks.end());
  ranks.erase(std::unique(ranks.begin(), ranks.end()), ranks.end());
  return ranks;
}

template std::variant<Decomposition, DecompositionError> decomposeCells<2>(const CellGrid<2>&, std::span<const double>, int);
template std::variant<Decomposition, DecompositionError> decomposeCells<3>(const CellGrid<3>&, std::span<const double>, int);
template std::vector<int> haloRanks<2>(const CellGrid<2>&, std::span<const std::int32_t>, int, int);
template std::vector<int> haloRanks<3>(const CellGrid<3>&, std::span<const std::int32_t>, int, int);
template std::vector<std::vector<std::int32_t>> ownersNear<2>(const CellGrid<2>&, std::span<const std::int32_t>, int);
template std::vector<std::vector<std::int32_t>> ownersNear<3>(const CellGrid<3>&, std::span<const std::int32_t>, int);

}  // namespace sph
