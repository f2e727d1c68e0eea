// The per-step neighbour list must give the passes exactly what the cell list's visitor gives:
// the same j in the same order with bit-identical x_ij and r (so a sweep over either is bit for
// bit the same), also across its storage blocks, on periodic axes, and in 3D.
#include <gtest/gtest.h>

#include <omp.h>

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

template <int D>
void expectListMatchesVisitor(const std::vector<std::array<double, D>>& points, double cutoff,
                              std::array<double, D> lo, std::array<double, D> hi,
                              typename CellList<D>::Periodic periodic = {}, int threads = 2) {
  ParticleStore<D> s;
  s.resize(static_cast<Eigen::Index>(points.size()), 0, 0);
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int d = 0; d < D; ++d) s.x[d][static_cast<Eigen::Index>(i)] = points[i][d];
  CellList<D> cells(lo, hi, cutoff, periodic);
  cells.build(s);
  omp_set_num_threads(threads);
  NeighbourList<D> list;
  list.build(s, cells);
  long pairs = 0;
  for (Eigen::Index i = 0; i < s.nFluid; ++i) {
    const Visit<D> expected = visits<D>(cells, s, i);
    pairs += static_cast<long>(expected.size());
    ASSERT_EQ(visits<D>(list, s, i), expected) << "particle " << i;
  }
  EXPECT_EQ(list.pairs(), pairs);
  EXPECT_GT(pairs, 0);
}

}  // namespace

TEST(NeighbourList, SameVisitsAsTheCellListAcrossManyBlocks2D) {
  // ~30 neighbours each, 4.5 M pairs: dozens of 65536-entry blocks per thread.
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<double, 2>> pts(150000);
  for (auto& p : pts) p = {u(rng), u(rng)};
  expectListMatchesVisitor<2>(pts, 0.008, {0.0, 0.0}, {1.0, 1.0});
  expectListMatchesVisitor<2>(pts, 0.008, {0.0, 0.0}, {1.0, 1.0}, {}, 1);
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
