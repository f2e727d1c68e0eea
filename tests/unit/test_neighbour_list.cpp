// The per-step neighbour list must give the passes exactly what the cell list's visitor gives:
// the same j in the same order with bit-identical x_ij and r (so a sweep over either is bit for
// bit the same), also across its storage blocks, on periodic axes, and in 3D. With a skin: the
// visitor's pairs in j order.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

#include "engine/cell_list.hpp"
#include "engine/neighbour_list.hpp"

using namespace sph;

namespace {

template <int D>
using Visit = std::vector<std::tuple<long, std::array<double, D>, double>>;

template <int D, class Source>
Visit<D> visits(const Source& source, const ParticleStore<D>& s, Eigen::Index i) {
  Visit<D> out;
  source.forEachNeighbor(s, i, [&](Eigen::Index j, const std::array<double, D>& x_ij, double r) {
    out.emplace_back(static_cast<long>(j), x_ij, r);
  });
  return out;
}

/// The pairs as the sweeps read them: block by block through a cursor (the SIMD decode).
template <int D>
Visit<D> blockVisits(const NeighbourList<D>& list, const ParticleStore<D>& s, Eigen::Index i) {
  Visit<D> out;
  PairBlock<D> block;
  for (auto c = list.cursor(i); list.nextBlock(s, i, c, block);)
    for (int q = 0; q < block.size; ++q) {
      std::array<double, D> x_ij;
      for (int d = 0; d < D; ++d) x_ij[d] = block.x_ij[d][q];
      out.emplace_back(static_cast<long>(block.j[q]), x_ij, block.r[q]);
    }
  return out;
}

struct ListSize {
  long pairs = 0, words = 0;
};

template <int D>
ListSize expectListMatchesVisitor(const std::vector<std::array<double, D>>& points, double cutoff,
                              std::array<double, D> lo, std::array<double, D> hi,
                              typename CellList<D>::Periodic periodic = {}, int threads = 2) {
  ParticleStore<D> s;
  s.resize(static_cast<Eigen::Index>(points.size()), 0, 0);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int d = 0; d < D; ++d) s.x()[d][static_cast<Eigen::Index>(i)] = points[i][d];
  CellList<D> cells(lo, hi, cutoff, periodic);
  cells.build(s);
  omp_set_num_threads(threads);
  NeighbourList<D> list;
  list.build(s, cells);
  long pairs = 0;
  for (Eigen::Index i = 0; i < s.nFluid; ++i) {
    const Visit<D> expected = visits<D>(cells, s, i);
    pairs += static_cast<long>(expected.size());
    if (visits<D>(list, s, i) != expected || blockVisits<D>(list, s, i) != expected) {
      ADD_FAILURE() << "particle " << i;
      return {};
    }
  }
  EXPECT_EQ(list.pairs(), pairs);
  EXPECT_GT(pairs, 0);
  return {pairs, static_cast<long>(list.wordsUsed())};
}

}  // namespace

TEST(NeighbourList, SameVisitsAsTheCellListAcrossManyBlocks2D) {
  // ~30 neighbours each, 4.5 M pairs: dozens of 256 KiB blocks per thread. 2D keeps j as it is.
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<double, 2>> pts(150000);
  for (auto& p : pts) p = {u(rng), u(rng)};
  const ListSize two = expectListMatchesVisitor<2>(pts, 0.008, {0.0, 0.0}, {1.0, 1.0});
  expectListMatchesVisitor<2>(pts, 0.008, {0.0, 0.0}, {1.0, 1.0}, {}, 1);
  EXPECT_EQ(two.words, two.pairs);
}

TEST(NeighbourList, EscapedDifferencesAcrossManyBlocks3D) {
  // Points in random order: many index differences exceed 16 bits, so the 3D list's escape words
  // (and the decoder's fall-back from its 8-at-a-time path) are exercised; ~30 neighbours each,
  // 2 M pairs across many blocks.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<double, 3>> pts(70000);  // > 65536: escapes use both words
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  const ListSize three = expectListMatchesVisitor<3>(pts, 0.0466, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
  expectListMatchesVisitor<3>(pts, 0.0466, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {}, 1);
  EXPECT_GT(three.words, three.pairs + three.pairs / 4);  // over 1 in 8 pairs escaped (3 words each)
}

TEST(NeighbourList, SortedLatticeTakesOneWordAPair) {
  // Particles in cell order, as the engine keeps them (reordered by cell): neighbours are close
  // in index, so every 3D pair is one 16-bit difference -- 2 bytes a pair, not 4. 64^3 points.
  const int n = 64;
  const double dx = 1.0 / n;
  std::vector<std::array<double, 3>> pts;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) pts.push_back({(x + 0.5) * dx, (y + 0.5) * dx, (z + 0.5) * dx});
  const ListSize size = expectListMatchesVisitor<3>(pts, 2.6 * dx, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
  EXPECT_GT(size.pairs, 60L * n * n * n);
  EXPECT_EQ(size.words, size.pairs);
}

TEST(NeighbourList, SameVisitsOnPeriodicAxes) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<double, 2>> pts(3000);
  for (auto& p : pts) p = {u(rng), u(rng)};
  expectListMatchesVisitor<2>(pts, 0.05, {0.0, 0.0}, {1.0, 1.0}, {true, false});
  std::vector<std::array<double, 3>> pts3(3000);
  for (auto& p : pts3) p = {u(rng), u(rng), u(rng)};
  expectListMatchesVisitor<3>(pts3, 0.12, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {true, true, true});
}

TEST(NeighbourList, SameVisits3DAndAllInOneCell) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<std::array<double, 3>> pts(5000);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  expectListMatchesVisitor<3>(pts, 0.1, {-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5});
  std::uniform_real_distribution<double> tight(0.40, 0.45);
  std::vector<std::array<double, 3>> clump(300);
  for (auto& p : clump) p = {tight(rng), tight(rng), tight(rng)};
  expectListMatchesVisitor<3>(clump, 0.1, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
}

namespace {

/// A list with a skin: forEachNeighbor gives the visitor's pairs within `cutoff` and the blocks
/// every pair within cutoff + skin, both in j order, with the visitor's x_ij and r.
template <int D>
void expectSkinnedListIsTheVisitorsByIndex(const std::vector<std::array<double, D>>& points, double cutoff,
                                           double skin, std::array<double, D> lo, std::array<double, D> hi,
                                           typename CellList<D>::Periodic periodic = {}) {
  ParticleStore<D> s;
  s.resize(static_cast<Eigen::Index>(points.size()), 0, 0);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int d = 0; d < D; ++d) s.x()[d][static_cast<Eigen::Index>(i)] = points[i][d];
  CellList<D> cells(lo, hi, cutoff, periodic), wide(lo, hi, cutoff + skin, periodic);
  cells.build(s);
  wide.build(s);
  omp_set_num_threads(2);
  NeighbourList<D> list;
  list.buildWithSkin(s, wide, cutoff);
  auto byIndex = [](Visit<D> v) {
    std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
    return v;
  };
  long inCutoff = 0, inSkin = 0;
  for (Eigen::Index i = 0; i < s.nFluid; ++i) {
    const Visit<D> expected = byIndex(visits<D>(cells, s, i)), expectedWide = byIndex(visits<D>(wide, s, i));
    inCutoff += static_cast<long>(expected.size());
    inSkin += static_cast<long>(expectedWide.size());
    if (visits<D>(list, s, i) != expected || blockVisits<D>(list, s, i) != expectedWide) {
      ADD_FAILURE() << "particle " << i;
      return;
    }
  }
  EXPECT_EQ(list.pairs(), inSkin);
  EXPECT_GT(inSkin, inCutoff + inCutoff / 10);  // the skin holds pairs beyond the cutoff
}

}  // namespace

TEST(NeighbourList, WithASkinThePairsInIndexOrder) {
  // Random order: the candidates come far from sorted, so the sort is exercised.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<double, 2>> pts(20000);
  for (auto& p : pts) p = {u(rng), u(rng)};
  expectSkinnedListIsTheVisitorsByIndex<2>(pts, 0.02, 0.004, {0.0, 0.0}, {1.0, 1.0});
  expectSkinnedListIsTheVisitorsByIndex<2>(pts, 0.02, 0.004, {0.0, 0.0}, {1.0, 1.0}, {true, false});
  std::vector<std::array<double, 3>> pts3(20000);
  for (auto& p : pts3) p = {u(rng), u(rng), u(rng)};
  expectSkinnedListIsTheVisitorsByIndex<3>(pts3, 0.08, 0.015, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
  expectSkinnedListIsTheVisitorsByIndex<3>(pts3, 0.08, 0.015, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {true, true, true});
}
