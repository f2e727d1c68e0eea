// Particle shifting (engine/passes/particle_shifting.hpp) on a free 2D block of fluid:
//  - a perfect lattice in uniform motion is left where it is inside (grad C = 0 by symmetry);
//  - two particles pushed to 0.2 dx of each other inside the block are moved apart again;
//  - a disordered block becomes more ordered while its free surface does not move outward
//    (without the surface treatment the truncated kernel pushes the outer rows out by the cap,
//    0.1 dx, every step);
//  - nothing moves when the fluid is at rest (the shift scales with U_max dt).
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "engine/cell_list.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/laws/newtonian.hpp"
#include "engine/passes/particle_shifting.hpp"
#include "engine/passes/velocity_gradient.hpp"
#include "engine/scene_builder.hpp"
#include "kernels/cubic_spline.hpp"

using namespace sph;

namespace {

constexpr double kDx = 1e-3, kRho0 = 1000.0;
constexpr int kSide = 24;  // particles per side of the block

struct Block {
  ParticleStore<2> s;
  kernels::CubicSpline<2> kernel{1.5 * kDx};
  CellList<2> cells{{-0.01, -0.01}, {0.04, 0.04}, 3.0 * kDx};
  ParticleShifting<2> shifting{4.0, kDx};

  explicit Block(double speed_ms = 1.0) {
    Settings st;
    st.numerics.spacing_m = kDx;
    FluidBlock b;
    b.min = {0.0, 0.0, 0.0};
    b.max = {kSide * kDx, kSide * kDx, 0.0};
    st.fluids.push_back(b);
    s = buildScene<2>(st);
    for (Eigen::Index i = 0; i < s.nFluid; ++i) {
      s.rho()[i] = s.rhoPred()[i] = kRho0;
      s.v()[0][i] = speed_ms;
    }
    cells.build(s);
  }
  /// One shift with a step that moves the fastest particle by 0.1 dx.
  void shift() {
    cells.build(s);
    shifting.apply(s, cells, kernel, 0.1 * kDx / std::max(std::abs(s.v()[0][0]), 1e-300));
  }
  Eigen::Index nearest(double x, double y) const {
    Eigen::Index best = 0;
    double d2best = 1e9;
    for (Eigen::Index i = 0; i < s.nFluid; ++i) {
      const double d2 = std::pow(s.x()[0][i] - x, 2) + std::pow(s.x()[1][i] - y, 2);
      if (d2 < d2best) { d2best = d2; best = i; }
    }
    return best;
  }
  double distance(Eigen::Index a, Eigen::Index b) const {
    return std::hypot(s.x()[0][a] - s.x()[0][b], s.x()[1][a] - s.x()[1][b]);
  }
  /// Relative spread (std / mean) of the nearest-neighbour distances of the particles at least
  /// 3 dx inside the block (the surface rows are less ordered by construction).
  double interiorDisorder() const {
    double sum = 0.0, sum2 = 0.0;
    int count = 0;
    for (Eigen::Index i = 0; i < s.nFluid; ++i) {
      const double x = s.x()[0][i] / kDx, y = s.x()[1][i] / kDx;
      if (x < 3 || y < 3 || x > kSide - 4 || y > kSide - 4) continue;
      double best = 1e9;
      for (Eigen::Index j = 0; j < s.nFluid; ++j)
        if (j != i) best = std::min(best, distance(i, j));
      sum += best;
      sum2 += best * best;
      ++count;
    }
    const double mean = sum / count;
    return std::sqrt(std::max(sum2 / count - mean * mean, 0.0)) / mean;
  }
};

}  // namespace

TEST(ParticleShifting, PerfectLatticeInteriorStaysPut) {
  Block b;
  const ParticleStore<2> before = b.s;
  b.shift();
  for (Eigen::Index i = 0; i < b.s.nFluid; ++i) {
    const double x = before.x()[0][i] / kDx, y = before.x()[1][i] / kDx;
    if (x < 3 || y < 3 || x > kSide - 4 || y > kSide - 4) continue;  // full support inside
    EXPECT_NEAR(b.s.x()[0][i], before.x()[0][i], 1e-12 * kDx) << i;
    EXPECT_NEAR(b.s.x()[1][i], before.x()[1][i], 1e-12 * kDx) << i;
  }
}

TEST(ParticleShifting, SeparatesAClosePair) {
  Block b;
  const Eigen::Index a = b.nearest(12 * kDx, 12 * kDx), c = b.nearest(13 * kDx, 12 * kDx);
  b.s.x()[0][a] += 0.4 * kDx;  // 0.2 dx apart
  b.s.x()[0][c] -= 0.4 * kDx;
  ASSERT_NEAR(b.distance(a, c), 0.2 * kDx, 1e-12);
  for (int k = 0; k < 50; ++k) b.shift();
  // Each shift moves a particle at most 0.1 dx, so 50 are plenty to restore the spacing; the
  // pair's neighbours give a little way too, hence 0.8 dx, not 1.
  EXPECT_GT(b.distance(a, c), 0.8 * kDx);
}

TEST(ParticleShifting, OrdersTheBlockWithoutInflatingItsSurface) {
  Block b;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.2 * kDx, 0.2 * kDx);
  for (Eigen::Index i = 0; i < b.s.nFluid; ++i)
    for (int d = 0; d < 2; ++d) b.s.x()[d][i] += jitter(rng);
  auto extent = [&](int d) { return b.s.x()[d].head(b.s.nFluid).maxCoeff() - b.s.x()[d].head(b.s.nFluid).minCoeff(); };
  const double disorder0 = b.interiorDisorder(), width0 = extent(0), height0 = extent(1);
  for (int k = 0; k < 100; ++k) b.shift();
  // Disorder: the jitter gives a spread of about 0.15; shifting should at least halve it.
  EXPECT_LT(b.interiorDisorder(), 0.5 * disorder0) << "before " << disorder0;
  // Surface: 100 shifts of up to 0.1 dx each would carry an unprotected outer row 10 dx out;
  // allow a quarter of a spacing on each side (the jitter itself is 0.2 dx).
  EXPECT_LT(extent(0), width0 + 0.5 * kDx);
  EXPECT_LT(extent(1), height0 + 0.5 * kDx);
}

TEST(ParticleShifting, FluidAtRestDoesNotMove) {
  Block b(0.0);
  const Eigen::Index a = b.nearest(12 * kDx, 12 * kDx);
  b.s.x()[0][a] += 0.3 * kDx;
  const ParticleStore<2> before = b.s;
  b.cells.build(b.s);
  b.shifting.apply(b.s, b.cells, b.kernel, 1e-4);
  for (Eigen::Index i = 0; i < b.s.nFluid; ++i) EXPECT_EQ(b.s.x()[0][i], before.x()[0][i]);
}

// The pass over the step's neighbour list (SIMD blocks in sweep 1, the near-surface particles
// marked from the surface ones) must move every particle exactly as the cell list's visitor does,
// on one thread and on two, in a block big enough (4900 particles) for the parallel path. A
// disordered start and a velocity field, so that grad C, the surface projection and the cap all act.
TEST(ParticleShifting, NeighbourListMovesAsTheCellList) {
  constexpr int side = 70;
  Settings st;
  st.numerics.spacing_m = kDx;
  FluidBlock b;
  b.min = {0.0, 0.0, 0.0};
  b.max = {side * kDx, side * kDx, 0.0};
  b.positionJitter = 0.2;
  st.fluids.push_back(b);
  ParticleStore<2> start = buildScene<2>(st);
  std::mt19937 rng(7);
  std::normal_distribution<double> speed(0.0, 0.5);
  for (Eigen::Index i = 0; i < start.nFluid; ++i) {
    start.rho()[i] = start.rhoPred()[i] = kRho0;
    for (int d = 0; d < 2; ++d) start.v()[d][i] = speed(rng);
  }
  ASSERT_GE(start.nFluid, kMinParallelNeighbour);
  const kernels::CubicSpline<2> kernel{1.5 * kDx};
  const double dt = 2e-4;  // U_max dt ~ 0.4 dx: the 0.1 dx cap binds for some particles
  auto shifted = [&](bool list, int threads) {
    ParticleStore<2> s = start;
    CellList<2> cells{{-0.01, -0.01}, {0.08, 0.08}, 3.0 * kDx};
    cells.build(s);
    NeighbourList<2> neighbours;
    neighbours.build(s, cells);
    ParticleShifting<2> shifting{4.0, kDx};
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    if (list)
      shifting.apply(s, neighbours, kernel, dt);
    else
      shifting.apply(s, cells, kernel, dt);
    omp_set_num_threads(before);
    return s;
  };
  const ParticleStore<2> reference = shifted(false, 1);
  double moved = 0.0;
  for (Eigen::Index i = 0; i < start.nFluid; ++i) moved = std::max(moved, std::abs(reference.x()[0][i] - start.x()[0][i]));
  EXPECT_GT(moved, 0.05 * kDx);  // the shifts are not trivially zero
  for (const auto& [list, threads] : {std::pair{true, 1}, std::pair{true, 2}, std::pair{false, 2}}) {
    const ParticleStore<2> s = shifted(list, threads);
    for (Eigen::Index i = 0; i < start.nFluid; ++i)
      for (int d = 0; d < 2; ++d)
        ASSERT_EQ(s.x()[d][i], reference.x()[d][i]) << "list " << list << ", " << threads << " threads, particle " << i;
  }
}

// The concentration gradient summed as a rider of the velocity-gradient sweep (riderFor) shifts
// the particles bit for bit as the shift's own sweep 1 does, in 2D and 3D, with and without the
// gradient correction, on one thread and two. The shift does use the rider's sums (densities
// changed after the rider's sweep do not change it), and forgetSums() brings sweep 1 back.
template <int D, class Correct>
void riderMatchesSweep() {
  const int side = D == 2 ? 70 : 18;  // 4900 and 5832 particles: the parallel path
  Settings st;
  st.numerics.spacing_m = kDx;
  FluidBlock b;
  b.min = {0.0, 0.0, 0.0};
  b.max = {side * kDx, side * kDx, D == 3 ? side * kDx : 0.0};
  b.positionJitter = 0.2;
  st.fluids.push_back(b);
  ParticleStore<D> start = buildScene<D>(st);
  std::mt19937 rng(11);
  std::normal_distribution<double> speed(0.0, 0.5);
  for (Eigen::Index i = 0; i < start.nFluid; ++i) {
    start.rho()[i] = start.rhoPred()[i] = kRho0 * (1.0 + 0.01 * speed(rng));
    for (int d = 0; d < D; ++d) start.v()[d][i] = start.vPred()[d][i] = speed(rng);
  }
  start.activate(Field::Stress);
  ASSERT_GE(start.nFluid, kMinParallelNeighbour);
  const kernels::CubicSpline<D> kernel{1.5 * kDx};
  const double dt = 2e-4;
  // Sweep: sweep 1. Rider: the rider's sums. Stale: the rider's, then the densities change.
  // Forgotten: as Stale, then forgetSums(). Denser: sweep 1 on the changed densities.
  enum class Sums { Sweep, Rider, Stale, Forgotten, Denser };
  auto shifted = [&](Sums how, int threads) {
    ParticleStore<D> s = start;
    std::array<double, D> lo, hi;
    lo.fill(-0.01);
    hi.fill(0.08);
    CellList<D> cells{lo, hi, 3.0 * kDx};
    cells.build(s);
    NeighbourList<D> neighbours;
    neighbours.build(s, cells);
    ParticleShifting<D> shifting{4.0, kDx};
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    if (how == Sums::Rider || how == Sums::Stale || how == Sums::Forgotten)
      velocityGradientPass(s, neighbours, kernel, NewtonianLaw{1.0}, Correct{}, shifting.riderFor(s, kernel));
    if (how == Sums::Stale || how == Sums::Forgotten || how == Sums::Denser) s.rhoPred() *= 1.1;
    if (how == Sums::Forgotten) shifting.forgetSums();
    shifting.apply(s, neighbours, kernel, dt);
    omp_set_num_threads(before);
    return s;
  };
  const auto expectSame = [&](const ParticleStore<D>& a, const ParticleStore<D>& b, const char* what) {
    for (Eigen::Index i = 0; i < start.nFluid; ++i)
      for (int d = 0; d < D; ++d) ASSERT_EQ(a.x()[d][i], b.x()[d][i]) << what << ", particle " << i << " axis " << d;
  };
  const ParticleStore<D> reference = shifted(Sums::Sweep, 1);
  double moved = 0.0;
  for (Eigen::Index i = 0; i < start.nFluid; ++i) moved = std::max(moved, std::abs(reference.x()[0][i] - start.x()[0][i]));
  EXPECT_GT(moved, 0.05 * kDx);  // the shifts are not trivially zero
  expectSame(shifted(Sums::Rider, 1), reference, "rider, 1 thread");
  expectSame(shifted(Sums::Rider, 2), reference, "rider, 2 threads");
  expectSame(shifted(Sums::Stale, 1), reference, "stale rider sums");
  const ParticleStore<D> denser = shifted(Sums::Denser, 1);
  expectSame(shifted(Sums::Forgotten, 1), denser, "forgotten rider sums");
  double changed = 0.0;  // V_j = m_j / rho_j fell by 1/1.1: grad C, and the shift, with it
  for (Eigen::Index i = 0; i < start.nFluid; ++i) changed = std::max(changed, std::abs(denser.x()[0][i] - reference.x()[0][i]));
  EXPECT_GT(changed, 1e-3 * kDx);
}

TEST(ParticleShifting, RiderSumsMatchTheSweep2D) { riderMatchesSweep<2, std::false_type>(); }
TEST(ParticleShifting, RiderSumsMatchTheSweep2DCorrected) { riderMatchesSweep<2, std::true_type>(); }
TEST(ParticleShifting, RiderSumsMatchTheSweep3D) { riderMatchesSweep<3, std::false_type>(); }
TEST(ParticleShifting, RiderSumsMatchTheSweep3DCorrected) { riderMatchesSweep<3, std::true_type>(); }
