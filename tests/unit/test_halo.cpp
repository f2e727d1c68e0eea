// Halo particles come in without touching the passes (issue 20): a domain that holds its own
// fluid particles plus, after them, a halo of copies of the other fluid particles within reach
// gets, for its own particles, the rates the whole scene gives them; no pass writes a halo row.
// The store's ranges carry this: every fluid pass updates owned(), and takes fluid() (owned and
// halo) as its fluid neighbours.
#include <gtest/gtest.h>
#include <omp.h>

#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "bench/bench_scenes.hpp"
#include "engine/passes/hydro.hpp"
#include "engine/scene_builder.hpp"
#include "engine/halo_exchange.hpp"
#include "engine/simulation.hpp"
#include "tests/support/halo_compare.hpp"

using namespace sph;
using namespace sph::bench;
using testing_halo::largestOwnedDifference;
using testing_halo::rowsById;

namespace {

/// A store of `from`'s particles: the fluid ones `owned` says, then the fluid ones `halo` says
/// (as the halo), then every wall and dummy particle.
template <int D, class Owned, class Halo>
ParticleStore<D> domainOf(const ParticleStore<D>& from, const Owned& owned, const Halo& halo) {
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < from.nFluid; ++i)
    if (owned(i)) rows.push_back(i);
  const auto nOwned = static_cast<Eigen::Index>(rows.size());
  for (Eigen::Index i = 0; i < from.nFluid; ++i)
    if (!owned(i) && halo(i)) rows.push_back(i);
  return storeOfRows<D>(from, rows, nOwned);
}

/// The drop's sweeps (velocity gradient, then hydro with stress, AV, gravity and energy) on `s`,
/// with `haloStress` run between them: what a halo exchange of tau does.
template <int D, class Exchange>
void sweeps(PassScene<D>& sc, ParticleStore<D>& s, const Exchange& haloStress) {
  std::array<double, D> lo, hi;
  for (int d = 0; d < D; ++d) {
    lo[d] = std::min(sc.settings.domain.min[d], sc.store.x()[d].minCoeff());
    hi[d] = std::max(sc.settings.domain.max[d], sc.store.x()[d].maxCoeff());
  }
  CellList<D> cells(lo, hi, sc.kernel.support());
  cells.build(s);
  NeighbourList<D> list;
  list.build(s, cells);
  velocityGradientPass(s, list, sc.kernel, NewtonianLaw{sc.settings.physics.viscosity_Pas});
  haloStress(s);
  hydroPass<D, HydroTerms<true, true, true>>(s, list, sc.kernel, sc.av, kernels::NoLaplacianViscosity{},
                                             sc.settings.physics.gravity_ms2);
}

struct Rates {
  double maxDiff = 0.0, scale = 0.0;  ///< largest |domain - whole| over the owned rows, largest |whole|
  void add(double domain, double whole) {
    maxDiff = std::max(maxDiff, std::abs(domain - whole));
    scale = std::max(scale, std::abs(whole));
  }
};

/// Each rate and the stress of the owned rows of `dom` against the same particles (by id) of `whole`.
template <int D>
std::vector<Rates> compareOwned(const ParticleStore<D>& dom, const ParticleStore<D>& whole) {
  const auto row = rowsById(whole);
  std::vector<Rates> r(D + 2 + ParticleStore<D>::kStressComponents);
  for (Eigen::Index i = 0; i < dom.nOwned(); ++i) {
    const Eigen::Index w = row.at(dom.id[static_cast<std::size_t>(i)]);
    for (int d = 0; d < D; ++d) r[d].add(dom.dvdt()[d][i], whole.dvdt()[d][w]);
    r[D].add(dom.drhodt()[i], whole.drhodt()[w]);
    r[D + 1].add(dom.dedt()[i], whole.dedt()[w]);
    for (int c = 0; c < ParticleStore<D>::kStressComponents; ++c)
      r[D + 2 + c].add(dom.tau()[c][i], whole.tau()[c][w]);
  }
  return r;
}

}  // namespace

TEST(Halo, ResizeHaloKeepsOwnedAndBoundaryParticles) {
  const ParticleStore<2> before = passScene<2>(10000).store;
  ParticleStore<2> s = before;
  s.resizeHalo(7);
  ASSERT_EQ(s.nHalo, 7);
  ASSERT_EQ(s.nOwned(), before.nFluid);
  ASSERT_EQ(s.nFluid, before.nFluid + 7);
  ASSERT_EQ(s.size(), before.size() + 7);
  for (Eigen::Index i = 0; i < s.nOwned(); ++i) ASSERT_EQ(s.x()[0][i], before.x()[0][i]);
  for (Eigen::Index k = 0; k < 7; ++k) {
    EXPECT_EQ(s.x()[0][s.nOwned() + k], 0.0);
    EXPECT_EQ(s.id[static_cast<std::size_t>(s.nOwned() + k)], -1);
    EXPECT_EQ(s.kind[static_cast<std::size_t>(s.nOwned() + k)], Kind::Fluid);
  }
  for (Eigen::Index b = 0; b < before.nWall + before.nDummy; ++b) {
    ASSERT_EQ(s.x()[1][s.wallBegin() + b], before.x()[1][before.wallBegin() + b]);
    ASSERT_EQ(s.p()[s.wallBegin() + b], before.p()[before.wallBegin() + b]);
    ASSERT_EQ(s.kind[static_cast<std::size_t>(s.wallBegin() + b)], before.kind[static_cast<std::size_t>(before.wallBegin() + b)]);
  }
  s.resizeHalo(0);
  EXPECT_EQ(s.nFluid, before.nFluid);
  EXPECT_TRUE((s.x()[1] == before.x()[1]).all());
  EXPECT_EQ(s.id, before.id);
}

// Half the scene (x below the middle) as a domain, with the other half's particles within reach
// (2h plus a spacing) as its halo. The sums take the same pairs in another order (a halo particle
// sits after every owned one, not among them), so the rates agree to rounding: each is a sum of
// ~30 pair terms, whose rounding is a few 1e-16 of the largest of them (measured: at most 3e-16
// of the largest rate); 1e-13 of the largest rate leaves room for the terms' cancellation and is
// still 1e9 times smaller than what a missing neighbour changes (the check without the halo below).
TEST(Halo, OwnedParticlesGetTheWholeScenesRatesWithAHalo) {
  PassScene<2>& sc = passScene<2>(10000);
  sc.refresh();
  omp_set_num_threads(2);
  ParticleStore<2> whole = sc.store;
  sweeps(sc, whole, [](ParticleStore<2>&) {});

  const auto& x = sc.store.x()[0];
  const double cut_m = 0.5 * (x.head(sc.store.nFluid).minCoeff() + x.head(sc.store.nFluid).maxCoeff());
  const double reach_m = sc.kernel.support() + sc.settings.numerics.spacing_m;
  const auto owned = [&](Eigen::Index i) { return x[i] < cut_m; };
  ParticleStore<2> dom = domainOf<2>(sc.store, owned, [&](Eigen::Index i) { return x[i] < cut_m + reach_m; });
  ASSERT_GT(dom.nHalo, 100);
  // The exchange: the halo's stress from its own domain (here the whole scene's sweep).
  sweeps(sc, dom, [&](ParticleStore<2>& s) {
    const auto row = rowsById(whole);
    for (Eigen::Index i = s.nOwned(); i < s.nFluid; ++i)
      for (int c = 0; c < 3; ++c) s.tau()[c][i] = whole.tau()[c][row.at(s.id[static_cast<std::size_t>(i)])];
  });
  const auto with = compareOwned(dom, whole);
  for (std::size_t k = 0; k < with.size(); ++k) EXPECT_LE(with[k].maxDiff, 1e-13 * with[k].scale) << "rate " << k;
  for (std::size_t k : {0, 1, 2, 3, 4}) EXPECT_GT(with[k].scale, 0.0) << "rate " << k;  // dv/dt, drho/dt, de/dt, tau_xx
  // No pass wrote a halo row: their rates are as resize left them, zero.
  for (Eigen::Index i = dom.nOwned(); i < dom.nFluid; ++i) {
    ASSERT_EQ(dom.dvdt()[0][i], 0.0);
    ASSERT_EQ(dom.drhodt()[i], 0.0);
  }

  // Not vacuous: without the halo the particles near the cut lose neighbours, and their rates
  // differ by far more than the tolerance above.
  ParticleStore<2> bare = domainOf<2>(sc.store, owned, [](Eigen::Index) { return false; });
  sweeps(sc, bare, [](ParticleStore<2>&) {});
  const auto without = compareOwned(bare, whole);
  EXPECT_GT(without[0].maxDiff, 1e-4 * without[0].scale);
  EXPECT_GT(without[2].maxDiff, 1e-4 * without[2].scale);
}

namespace {

/// Three steps of the dam break (the drop's scheme: stress, AV, gravity, energy, walls) on the
/// whole scene and on half of it with a halo. The halo exchange brings, before each pass that
/// declares halo reads, exactly those fields from the whole run's store at the same point of the
/// same step (recorded there); `skip` leaves one field of one pass out. Returns the largest
/// relative difference of the owned particles' fields from the whole run's after the steps.
struct LockstepResult {
  double position, velocity, density, acceleration, densityRate, stress;
  Eigen::Index nOwned, nHalo;
};
LockstepResult lockstep(std::string_view skipPass = "", Field skipField = Field::Count) {
  const Settings st = scalingScene(2, 10000);
  Simulation<2> whole(st, buildScene<2>(st));
  for (int k = 0; k < 3; ++k) whole.advance(whole.nextStep());  // some flow, stress and rates

  const auto& x = whole.store().x()[0];
  const Eigen::Index n = whole.store().nFluid;
  const double cut_m = 0.5 * (x.head(n).minCoeff() + x.head(n).maxCoeff());
  // A wall particle an owned one sees reads the fluid within 2h of itself: 4h in all, and a
  // spacing for the steps' motion.
  const double reach_m = 2.0 * 2.0 * whole.smoothingLength() + st.numerics.spacing_m;
  Simulation<2> dom(st, domainOf<2>(whole.store(), [&](Eigen::Index i) { return x[i] < cut_m; },
                                    [&](Eigen::Index i) { return x[i] < cut_m + reach_m; }));

  std::vector<std::pair<std::string, ParticleStore<2>>> seen;
  whole.setHaloExchange([&](const StepPass& pass, ParticleStore<2>& s) { seen.emplace_back(pass.name, s); });
  std::size_t next = 0;
  dom.setHaloExchange([&](const StepPass& pass, ParticleStore<2>& s) {
    const auto& [name, from] = seen.at(next++);
    EXPECT_EQ(name, pass.name);
    const auto row = rowsById(from);
    for (Field f : pass.haloReads) {
      if (pass.name == skipPass && f == skipField) continue;
      const auto src = from.columns(f);
      const auto dst = s.columns(f);
      for (std::size_t c = 0; c < src.size(); ++c)
        for (Eigen::Index i = s.nOwned(); i < s.nFluid; ++i) dst[c][i] = src[c][row.at(s.id[static_cast<std::size_t>(i)])];
    }
  });
  for (int k = 0; k < 3; ++k) {
    const double dt = whole.nextStep();
    seen.clear();
    next = 0;
    whole.advance(dt);
    dom.advance(dt);
    EXPECT_EQ(next, seen.size());
  }
  const ParticleStore<2>& a = dom.store();
  const ParticleStore<2>& b = whole.store();
  return {largestOwnedDifference(a, b, Field::Position), largestOwnedDifference(a, b, Field::Velocity),
          largestOwnedDifference(a, b, Field::Density), largestOwnedDifference(a, b, Field::Acceleration),
          largestOwnedDifference(a, b, Field::DensityRate), largestOwnedDifference(a, b, Field::Stress),
          a.nOwned(), a.nHalo};
}

}  // namespace

// The step table's declared halo reads are what a domain needs: with them brought before each
// pass, the owned particles advance as in the whole scene (the same pairs summed in another
// order: rounding, measured at most 1.1e-17 of each field's largest value, positions and
// densities bit for bit; tolerance 1e-13). A field a pass reads of the halo and does not declare
// would reach it as it was before the step (unless a pass before it in the step declares it).
TEST(Halo, TheStepTablesHaloReadsAreWhatADomainNeeds) {
  const LockstepResult r = lockstep();
  ASSERT_GT(r.nOwned, 1000);
  ASSERT_GT(r.nHalo, 200);
  EXPECT_LE(r.position, 1e-13);
  EXPECT_LE(r.velocity, 1e-13);
  EXPECT_LE(r.density, 1e-13);
  EXPECT_LE(r.acceleration, 1e-13);
  EXPECT_LE(r.densityRate, 1e-13);
  EXPECT_LE(r.stress, 1e-13);
}

// Not vacuous: leave a field out of a pass's exchange, where no pass before it in the step brings
// it, and the owned particles' fields differ by 1e4 times the tolerance above or more (measured:
// the stress out of the hydro sweep's, acceleration 8.6e-8; the velocity out of the velocity
// gradient's, stress 3.5e-3).
TEST(Halo, AnUndeclaredHaloReadShows) {
  EXPECT_GT(lockstep("hydro", Field::Stress).acceleration, 1e-9);
  EXPECT_GT(lockstep("velocity_gradient", Field::VelocityPred).stress, 1e-9);
}
