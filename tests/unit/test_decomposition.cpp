// The cell decomposition (engine/decomposition.hpp): every cell owned once, the parts connected
// boxes, their weights within one slab of the mean, the errors a caller reports, and the ranks a
// rank exchanges halos with, periodic axes included.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <queue>
#include <random>
#include <set>
#include <type_traits>

#include "engine/decomposition.hpp"

using namespace sph;

namespace {

template <int D>
std::array<std::int64_t, D> coordinates(const CellGrid<D>& grid, std::int64_t c) {
  std::array<std::int64_t, D> k{};
  for (int d = 0; d < D; ++d) {
    k[d] = c % grid.cells[d];
    c /= grid.cells[d];
  }
  return k;
}

template <int D>
std::int64_t cellIndex(const CellGrid<D>& grid, const std::type_identity_t<std::array<std::int64_t, D>>& k) {
  std::int64_t c = 0, stride = 1;
  for (int d = 0; d < D; ++d) {
    c += k[d] * stride;
    stride *= grid.cells[d];
  }
  return c;
}

/// The heaviest slab of cells across any axis of the whole grid: the balance bound.
template <int D>
double heaviestSlab(const CellGrid<D>& grid, const std::vector<double>& w) {
  double heaviest = 0.0;
  for (int d = 0; d < D; ++d) {
    std::vector<double> slab(static_cast<std::size_t>(grid.cells[d]), 0.0);
    for (std::int64_t c = 0; c < grid.cellCount(); ++c)
      slab[static_cast<std::size_t>(coordinates(grid, c)[d])] += w[static_cast<std::size_t>(c)];
    heaviest = std::max(heaviest, *std::max_element(slab.begin(), slab.end()));
  }
  return heaviest;
}

/// The number of face-connected pieces of `part`'s cells (no wrap: an RCB part never wraps).
template <int D>
int pieces(const CellGrid<D>& grid, const std::vector<std::int32_t>& owner, int part) {
  std::vector<char> seen(owner.size(), 0);
  int count = 0;
  for (std::int64_t start = 0; start < grid.cellCount(); ++start) {
    if (owner[static_cast<std::size_t>(start)] != part || seen[static_cast<std::size_t>(start)]) continue;
    ++count;
    std::queue<std::int64_t> todo;
    todo.push(start);
    seen[static_cast<std::size_t>(start)] = 1;
    while (!todo.empty()) {
      const auto k = coordinates(grid, todo.front());
      todo.pop();
      for (int d = 0; d < D; ++d)
        for (const int step : {-1, 1}) {
          auto n = k;
          n[d] += step;
          if (n[d] < 0 || n[d] >= grid.cells[d]) continue;
          const auto c = static_cast<std::size_t>(cellIndex(grid, n));
          if (owner[c] == part && !seen[c]) {
            seen[c] = 1;
            todo.push(static_cast<std::int64_t>(c));
          }
        }
    }
  }
  return count;
}

/// Every property the decomposition promises, for one grid, weights and part count.
template <int D>
void checkDecomposition(const CellGrid<D>& grid, const std::vector<double>& w, int parts) {
  SCOPED_TRACE("parts = " + std::to_string(parts));
  const auto result = decomposeCells<D>(grid, w, parts);
  ASSERT_TRUE(std::holds_alternative<Decomposition>(result)) << std::get<DecompositionError>(result).message;
  const Decomposition& dec = std::get<Decomposition>(result);
  ASSERT_EQ(dec.owner.size(), w.size());
  ASSERT_EQ(dec.partWeight.size(), static_cast<std::size_t>(parts));
  std::vector<double> recount(static_cast<std::size_t>(parts), 0.0);
  for (std::size_t c = 0; c < w.size(); ++c) {
    ASSERT_GE(dec.owner[c], 0);
    ASSERT_LT(dec.owner[c], parts);
    recount[static_cast<std::size_t>(dec.owner[c])] += w[c];
  }
  const double total = std::accumulate(w.begin(), w.end(), 0.0);
  const double mean = total / parts;
  double largest = 0.0;
  for (int p = 0; p < parts; ++p) {
    EXPECT_DOUBLE_EQ(dec.partWeight[static_cast<std::size_t>(p)], recount[static_cast<std::size_t>(p)]) << "part " << p;
    EXPECT_GT(dec.partWeight[static_cast<std::size_t>(p)], 0.0) << "part " << p << " holds no particle";
    EXPECT_EQ(pieces(grid, dec.owner, p), 1) << "part " << p << " is not connected";
    largest = std::max(largest, dec.partWeight[static_cast<std::size_t>(p)]);
  }
  EXPECT_LE(largest - mean, heaviestSlab(grid, w));
  EXPECT_NEAR(dec.imbalance, largest / mean - 1.0, 1e-12);
}

/// A disc of weight 10 per cell in a 2D grid (a drop), nothing elsewhere.
std::vector<double> discWeights(const CellGrid<2>& grid) {
  std::vector<double> w(static_cast<std::size_t>(grid.cellCount()), 0.0);
  for (std::int64_t c = 0; c < grid.cellCount(); ++c) {
    const auto k = coordinates(grid, c);
    const double x = static_cast<double>(k[0]) - 0.4 * static_cast<double>(grid.cells[0]);
    const double y = static_cast<double>(k[1]) - 0.3 * static_cast<double>(grid.cells[1]);
    if (x * x + y * y < 100.0) w[static_cast<std::size_t>(c)] = 10.0;
  }
  return w;
}

}  // namespace

TEST(Decomposition, UniformGrid2DIsBalancedConnectedAndOwnedOnce) {
  const CellGrid<2> grid{{40, 30}, {false, false}};
  const std::vector<double> w(static_cast<std::size_t>(grid.cellCount()), 4.0);
  for (const int parts : {2, 3, 4, 5, 7, 8}) checkDecomposition(grid, w, parts);
}

TEST(Decomposition, TwoPartsOfAUniformGridSplitItInHalves) {
  const CellGrid<2> grid{{40, 30}, {false, false}};
  const std::vector<double> w(static_cast<std::size_t>(grid.cellCount()), 1.0);
  const auto dec = std::get<Decomposition>(decomposeCells<2>(grid, w, 2));
  EXPECT_EQ(dec.imbalance, 0.0);
  // The longer axis (x, 40 cells) is cut in the middle.
  for (std::int64_t c = 0; c < grid.cellCount(); ++c)
    EXPECT_EQ(dec.owner[static_cast<std::size_t>(c)], coordinates(grid, c)[0] < 20 ? 0 : 1);
}

TEST(Decomposition, DropInALargeEmptyGrid2D) {
  const CellGrid<2> grid{{60, 50}, {true, false}};
  const std::vector<double> w = discWeights(grid);
  for (const int parts : {2, 3, 4, 6}) checkDecomposition(grid, w, parts);
}

TEST(Decomposition, RandomWeights3D) {
  const CellGrid<3> grid{{12, 10, 8}, {false, true, false}};
  std::mt19937 rng(20);
  std::uniform_int_distribution<int> count(0, 9);
  std::vector<double> w(static_cast<std::size_t>(grid.cellCount()));
  for (double& x : w) x = count(rng);
  for (const int parts : {2, 3, 4, 6, 9}) checkDecomposition(grid, w, parts);
}

TEST(Decomposition, OnePartOwnsEverything) {
  const CellGrid<3> grid{{4, 5, 6}, {false, false, false}};
  std::vector<double> w(static_cast<std::size_t>(grid.cellCount()), 0.0);
  w[7] = 3.0;
  const auto dec = std::get<Decomposition>(decomposeCells<3>(grid, w, 1));
  EXPECT_TRUE(std::all_of(dec.owner.begin(), dec.owner.end(), [](std::int32_t r) { return r == 0; }));
  EXPECT_EQ(dec.partWeight, std::vector<double>{3.0});
  EXPECT_EQ(dec.imbalance, 0.0);
  // An empty grid too: one rank can hold nothing.
  w[7] = 0.0;
  EXPECT_TRUE(std::holds_alternative<Decomposition>(decomposeCells<3>(grid, w, 1)));
}

TEST(Decomposition, MoreRanksThanOccupiedCellsIsAnErrorValue) {
  const CellGrid<2> grid{{10, 10}, {false, false}};
  std::vector<double> w(100, 0.0);
  w[3] = w[50] = w[99] = 1.0;
  EXPECT_TRUE(std::holds_alternative<Decomposition>(decomposeCells<2>(grid, w, 3)));
  const auto result = decomposeCells<2>(grid, w, 4);
  ASSERT_TRUE(std::holds_alternative<DecompositionError>(result));
  EXPECT_EQ(std::get<DecompositionError>(result).message, "4 ranks but only 3 cells hold particles: use at most 3 ranks");
}

TEST(Decomposition, BadArgumentsAreErrorValues) {
  const CellGrid<2> grid{{4, 4}, {false, false}};
  EXPECT_TRUE(std::holds_alternative<DecompositionError>(decomposeCells<2>(grid, std::vector<double>(15, 1.0), 2)));
  EXPECT_TRUE(std::holds_alternative<DecompositionError>(decomposeCells<2>(grid, std::vector<double>(16, 1.0), 0)));
  std::vector<double> w(16, 1.0);
  w[5] = -1.0;
  EXPECT_TRUE(std::holds_alternative<DecompositionError>(decomposeCells<2>(grid, w, 2)));
}

TEST(Decomposition, ParticlesInOneColumnAreCutAcrossIt) {
  // All the weight in one column of cells: only cuts along y can give both parts particles.
  const CellGrid<2> grid{{20, 8}, {false, false}};
  std::vector<double> w(static_cast<std::size_t>(grid.cellCount()), 0.0);
  for (std::int64_t y = 0; y < 8; ++y) w[static_cast<std::size_t>(cellIndex<2>(grid, {13, y}))] = 1.0;
  checkDecomposition(grid, w, 2);
  checkDecomposition(grid, w, 4);
}

TEST(Decomposition, SameInputSameSplit) {
  const CellGrid<2> grid{{60, 50}, {false, false}};
  const std::vector<double> w = discWeights(grid);
  EXPECT_EQ(std::get<Decomposition>(decomposeCells<2>(grid, w, 5)).owner,
            std::get<Decomposition>(decomposeCells<2>(grid, w, 5)).owner);
}

TEST(HaloRanks, StripOfFourParts) {
  // Eight columns, two per rank: 0 0 1 1 2 2 3 3.
  CellGrid<2> grid{{8, 3}, {false, false}};
  std::vector<std::int32_t> owner(24);
  for (std::int64_t c = 0; c < 24; ++c) owner[static_cast<std::size_t>(c)] = static_cast<std::int32_t>((c % 8) / 2);
  EXPECT_EQ(haloRanks<2>(grid, owner, 0, 1), (std::vector<int>{1}));
  EXPECT_EQ(haloRanks<2>(grid, owner, 1, 1), (std::vector<int>{0, 2}));
  EXPECT_EQ(haloRanks<2>(grid, owner, 1, 2), (std::vector<int>{0, 2}));
  EXPECT_EQ(haloRanks<2>(grid, owner, 1, 3), (std::vector<int>{0, 2, 3}));
  EXPECT_EQ(haloRanks<2>(grid, owner, 3, 1), (std::vector<int>{2}));
  // Periodic along x, rank 0's left neighbour is rank 3; periodic along y adds nobody.
  grid.periodic = {true, true};
  EXPECT_EQ(haloRanks<2>(grid, owner, 0, 1), (std::vector<int>{1, 3}));
  EXPECT_EQ(haloRanks<2>(grid, owner, 3, 1), (std::vector<int>{0, 2}));
}

TEST(HaloRanks, DiagonalNeighboursCountAndTheRelationIsSymmetric) {
  // A uniform 3D grid split over 8 ranks is its eight octants: each touches every other across a face,
  // an edge or a corner.
  const CellGrid<3> grid{{10, 10, 10}, {false, false, false}};
  const std::vector<double> w(1000, 1.0);
  const auto dec = std::get<Decomposition>(decomposeCells<3>(grid, w, 8));
  for (int r = 0; r < 8; ++r) EXPECT_EQ(haloRanks<3>(grid, dec.owner, r, 1).size(), 7u) << "rank " << r;
  // A random-weight split: a is b's halo rank exactly when b is a's.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> count(0, 5);
  std::vector<double> rw(1000);
  for (double& x : rw) x = count(rng);
  const CellGrid<3> periodic{{10, 10, 10}, {true, false, true}};
  const auto split = std::get<Decomposition>(decomposeCells<3>(periodic, rw, 7));
  std::set<std::pair<int, int>> pairs;
  for (int r = 0; r < 7; ++r)
    for (const int other : haloRanks<3>(periodic, split.owner, r, 1)) pairs.insert({r, other});
  for (const auto& [a, b] : pairs) EXPECT_TRUE(pairs.count({b, a})) << a << " -> " << b;
}

TEST(Decomposition, CellListGridAndCounts) {
  // The interior of a CellList's grid, its periodic axes and the particles of each cell.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleStore<2> s;
  s.resize(500, 0, 0);
  for (Eigen::Index i = 0; i < 500; ++i) {
    s.x()[0][i] = u(rng);
    s.x()[1][i] = 0.5 * u(rng);
  }
  CellList<2> list({0.0, 0.0}, {1.0, 0.5}, 0.1, {true, false});
  list.build(s);
  const CellGrid<2> grid = interiorGrid(list);
  EXPECT_EQ(grid.cells[0], list.gridSize()[0] - 2);
  EXPECT_EQ(grid.cells[1], list.gridSize()[1] - 2);
  EXPECT_EQ(grid.periodic, (std::array<bool, 2>{true, false}));
  const std::vector<double> counts = interiorCellCounts(list);
  ASSERT_EQ(static_cast<std::int64_t>(counts.size()), grid.cellCount());
  EXPECT_EQ(std::accumulate(counts.begin(), counts.end(), 0.0), 500.0);
  for (Eigen::Index i = 0; i < 500; ++i) {
    const Eigen::Index c = list.cellOf(s, i);
    const std::array<std::int64_t, 2> k{c % list.gridSize()[0] - 1, c / list.gridSize()[0] - 1};
    EXPECT_GE(counts[static_cast<std::size_t>(cellIndex<2>(grid, k))], 1.0);
  }
  checkDecomposition(grid, counts, 3);
}
