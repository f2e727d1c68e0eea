// The halo exchange between ranks (engine/halo_exchange.hpp) on the dam break's whole step (the
// drop's scheme: stress, AV, gravity, energy, walls). Every rank runs the whole scene itself and,
// beside it, its own domain of it (the RCB split of the scene's cells), whose halo the exchange
// fills before each pass with the fields the step table declares, from the ranks that own them.
// After three steps the owned particles must be where the whole scene has them.
// Registered as a unit test (one rank: the domain is the whole scene, no halo, no MPI) and under
// `mpirun -np 2` and `-np 3` (label mpi).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>

#include "bench/bench_scenes.hpp"
#include "engine/communicator.hpp"
#include "engine/decomposition.hpp"
#include "engine/diagnostics.hpp"
#include "engine/halo_exchange.hpp"
#include "engine/scene_builder.hpp"
#include "engine/simulation.hpp"
#include "tests/support/halo_compare.hpp"
#include "tests/support/mpi_main.hpp"

using namespace sph;
using testing_halo::largestOwnedDifference;

namespace {

/// The RCB split of `scene` over the ranks of `comm` (cells of edge `edge_m`, weighted by the
/// particles they hold), with a halo of `layers` cells: the map every rank shares and this rank's
/// domain.
struct Split {
  std::array<double, 2> lo;
  DomainMap<2> map;
  SceneDomain<2> part;
};
Split splitScene(const Settings& st, const ParticleStore<2>& scene, double edge_m, const Communicator& comm, int layers) {
  std::array<double, 2> lo, hi;
  for (int d = 0; d < 2; ++d) {
    lo[d] = std::min(st.domain.min[d], scene.x()[d].minCoeff());
    hi[d] = std::max(st.domain.max[d], scene.x()[d].maxCoeff());
  }
  CellList<2> cells(lo, hi, edge_m);
  cells.build(scene);
  const CellGrid<2> grid = interiorGrid(cells);
  const auto split = decomposeCells(grid, interiorCellCounts(cells), comm.size());
  if (const auto* error = std::get_if<DecompositionError>(&split)) throw std::runtime_error(error->message);
  DomainMap<2> map(lo, edge_m, grid, std::get<Decomposition>(split).owner, layers);
  SceneDomain<2> part = domainOfScene<2>(scene, map, comm.rank());
  return {lo, std::move(map), std::move(part)};
}

}  // namespace

// Tolerance 1e-13 of each field's largest value: the domain sums the same pairs as the whole
// scene in another order (its halo sits after its own particles), whose rounding the in-process
// check (tests/unit/test_halo.cpp) measured at 1.1e-17; positions and densities come out bit for
// bit there.
TEST(HaloExchange, DomainsAdvanceAsTheWholeScene) {
  const Communicator comm = Communicator::world();
  const Settings st = bench::scalingScene(2, 10000);
  Simulation<2> whole(st, buildScene<2>(st));
  for (int k = 0; k < 3; ++k) whole.advance(whole.nextStep());  // some flow, stress and rates

  // The split: RCB over cells of edge 2h weighted by the particles they hold; the halo: the
  // particles within 3 cells (6h) of an owned one's cell, beyond the 4h a wall particle an owned
  // particle sees reads (the fluid within 2h of itself), with room for the steps' motion.
  const ParticleStore<2>& scene = whole.store();
  SceneDomain<2> part = splitScene(st, scene, 2.0 * whole.smoothingLength(), comm, 3).part;
  EXPECT_EQ(comm.sum(static_cast<std::int64_t>(part.store.nOwned())), scene.nFluid);
  if (comm.size() > 1) {
    EXPECT_GT(part.store.nHalo, 100);
  }

  HaloExchange<2> halo(comm, part.links);
  Simulation<2> dom(st, std::move(part.store));
  dom.setHaloExchange([&](const StepPass& pass, ParticleStore<2>& s) { halo.exchange(s, pass.haloReads); });
  for (int k = 0; k < 3; ++k) {
    const double dt = whole.nextStep();  // the same on every rank: each runs the whole scene
    whole.advance(dt);
    dom.advance(dt);
  }
  for (Field f : {Field::Position, Field::Velocity, Field::Density, Field::Acceleration, Field::DensityRate,
                  Field::Stress, Field::Energy})
    EXPECT_LE(largestOwnedDifference(dom.store(), whole.store(), f), 1e-13) << "field " << static_cast<int>(f);
  if (comm.size() > 1) {
    EXPECT_GT(halo.bytesSent(), 0);
  }
}

// A longer run: 300 steps, the domains rebuilt every 10 (redistribute: particles that crossed into
// another rank's cells migrate there with every field, and the halo is taken anew), each domain's
// time step and neighbour-list rebuilds decided over all the ranks (setCommunicator). Tolerance
// 1e-10 of each field's largest value (the allowance for N ranks against one process):
// the rounding differences of the other sum order grow over the steps.
TEST(HaloExchange, MigratingDomainsFollowTheWholeSceneFor300Steps) {
  const Communicator comm = Communicator::world();
  Settings st = bench::scalingScene(2, 10000);
  // Thrown down and sideways at 0.5 m/s: a few spacings over the run, so that particles cross
  // between the ranks' cells (the shear and gravity alone move them 0.2 dx in 300 steps).
  st.fluids[0].velocity_ms = {0.5, -0.5, 0.0};
  Simulation<2> whole(st, buildScene<2>(st));
  const ParticleStore<2>& scene = whole.store();
  Split split = splitScene(st, scene, 2.0 * whole.smoothingLength(), comm, 3);
  const DomainMap<2>& map = split.map;
  SceneDomain<2>& part = split.part;

  std::optional<HaloExchange<2>> halo;
  halo.emplace(comm, part.links);
  Simulation<2> dom(st, std::move(part.store));
  dom.setHaloExchange([&](const StepPass& pass, ParticleStore<2>& s) { halo->exchange(s, pass.haloReads); });
  dom.setCommunicator(comm);  // the time step and the skin's displacement over every rank
  std::int64_t migrated = 0;
  for (int k = 1; k <= 300; ++k) {
    // Every rank's domain takes the same step, the whole scene's to rounding: its limits are
    // maxima over all the ranks' particles, whose accelerations are the whole scene's to 1e-13.
    const double dt = dom.nextStep(), wholeDt = whole.nextStep();
    ASSERT_EQ(comm.min(dt), comm.max(dt)) << "step " << k;
    ASSERT_LE(std::abs(dt - wholeDt), 1e-12 * wholeDt) << "step " << k;
    whole.advance(wholeDt);
    dom.advance(dt);
    if (k % 10 == 0) {
      Redistribution moved;
      SceneDomain<2> next = redistribute(dom.store(), map, comm, &moved);
      migrated += moved.migrated;
      halo.emplace(comm, next.links);
      dom.restore(std::move(next.store), dom.time(), dom.steps());
    }
  }
  EXPECT_EQ(comm.sum(static_cast<std::int64_t>(dom.store().nOwned())), whole.store().nFluid);
  const std::int64_t migratedAll = comm.sum(migrated);
  if (comm.size() > 1) {
    EXPECT_GT(migratedAll, 0);  // not vacuous: particles did cross between ranks
  }
  for (Field f : {Field::Position, Field::Velocity, Field::Density, Field::Acceleration, Field::DensityRate,
                  Field::Stress, Field::Energy})
    EXPECT_LE(largestOwnedDifference(dom.store(), whole.store(), f), 1e-10) << "field " << static_cast<int>(f);
  if (comm.isRoot()) std::printf("migrated %lld particles over 300 steps\n", static_cast<long long>(migratedAll));

  // The timeseries' quantities over every rank's particles are the whole scene's: extremes
  // exactly as far as the fields agree (1e-10 above), sums added in another order (rank order).
  const FluidStats a = measureFluid(dom.store(), st, comm), b = measureFluid(whole.store(), st);
  EXPECT_EQ(a.fluidParticles, b.fluidParticles);
  const auto near = [](double x, double y) { return std::abs(x - y) <= 1e-10 * std::max(std::abs(y), 1e-30); };
  EXPECT_TRUE(near(a.width_m, b.width_m)) << a.width_m << " vs " << b.width_m;
  EXPECT_TRUE(near(a.height_m, b.height_m)) << a.height_m << " vs " << b.height_m;
  EXPECT_TRUE(near(a.kineticEnergy_J, b.kineticEnergy_J)) << a.kineticEnergy_J << " vs " << b.kineticEnergy_J;
  EXPECT_TRUE(near(a.potentialEnergy_J, b.potentialEnergy_J)) << a.potentialEnergy_J << " vs " << b.potentialEnergy_J;
  EXPECT_TRUE(near(a.internalEnergy_J, b.internalEnergy_J)) << a.internalEnergy_J << " vs " << b.internalEnergy_J;
  EXPECT_TRUE(near(a.maxPressure_Pa, b.maxPressure_Pa)) << a.maxPressure_Pa << " vs " << b.maxPressure_Pa;
  EXPECT_TRUE(near(a.maxSpeed_ms, b.maxSpeed_ms)) << a.maxSpeed_ms << " vs " << b.maxSpeed_ms;
  EXPECT_TRUE(near(a.minDensity, b.minDensity) && near(a.maxDensity, b.maxDensity));
  // Momentum: a sum of terms of both signs, so relative to sqrt(2 E_k M) >= sum m |v|'s share,
  // not to itself.
  const double mass_kg = whole.store().m().head(whole.store().nFluid).sum();
  for (int d = 0; d < 2; ++d)
    EXPECT_LE(std::abs(a.momentum[d] - b.momentum[d]), 1e-10 * std::sqrt(2.0 * b.kineticEnergy_J * mass_kg));
}

// A particle that jumps beyond its rank's neighbours (here: moved into the cells of a rank that is
// not next to its own) stops every rank with an error, the finding rank's naming it; none is left
// waiting in the exchange. Needs a rank that is not next to rank 0: three ranks or more.
TEST(HaloExchange, AParticleMovedTooFarStopsEveryRank) {
  const Communicator comm = Communicator::world();
  const Settings st = bench::scalingScene(2, 10000);
  const ParticleStore<2> scene = buildScene<2>(st);
  const double edge_m = 2.0 * st.numerics.smoothingRatio * st.numerics.spacing_m;
  Split split = splitScene(st, scene, edge_m, comm, 1);
  const DomainMap<2>& map = split.map;
  const CellGrid<2>& grid = map.grid();
  const std::array<double, 2>& lo = split.lo;
  int far = -1;  // a rank not next to rank 0
  for (int r = 1; r < comm.size() && far < 0; ++r) {
    const auto& n = map.neighbourRanks(0);
    if (std::find(n.begin(), n.end(), r) == n.end()) far = r;
  }
  if (far < 0) GTEST_SKIP() << "every rank is next to rank 0 (" << comm.size() << " ranks)";
  SceneDomain<2>& part = split.part;
  if (comm.rank() == 0) {
    // Particle 0 of rank 0 onto the centre of one of rank `far`'s cells.
    std::int64_t target = 0;
    while (map.ownerOf(target) != far) ++target;
    for (int d = 0, rest = static_cast<int>(target); d < 2; ++d) {
      part.store.x()[d][0] = lo[d] + (static_cast<double>(rest % grid.cells[d]) + 0.5) * edge_m;
      rest /= static_cast<int>(grid.cells[d]);
    }
  }
  try {
    redistribute(part.store, map, comm);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (comm.rank() == 0) EXPECT_NE(what.find("moved into rank " + std::to_string(far)), std::string::npos) << what;
    else EXPECT_NE(what.find("on another rank"), std::string::npos) << what;
  }
}

int main(int argc, char** argv) { return testing_mpi::runOnEveryRank(argc, argv); }
