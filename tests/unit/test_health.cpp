// The health monitor (engine/diagnostics checkHealth): each trigger on a small drop scene
// (one fault planted in an otherwise healthy state), the ids it names, and the likely cause.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "engine/diagnostics.hpp"
#include "engine/scene_builder.hpp"
#include "engine/simulation.hpp"
#include "tests/support/scenes.hpp"

using namespace sph;

namespace {

struct Drop {
  Settings st = scenes::dropImpact(1e-3);
  ParticleStore<2> s = buildScene<2>(st);
  double dt = 1e-5;
  std::optional<HealthProblem> check() const { return checkHealth(s, st, dt, dt); }
};

}  // namespace

TEST(Health, AHealthyStatePasses) {
  Drop d;
  EXPECT_FALSE(d.check().has_value());
}

TEST(Health, NonFiniteValueInAnyField) {
  for (int field = 0; field < 4; ++field) {
    Drop d;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    switch (field) {
      case 0: d.s.rho()[7] = nan; break;
      case 1: d.s.vPred()[1][7] = std::numeric_limits<double>::infinity(); break;
      case 2: d.s.dvdt()[0][7] = nan; break;
      case 3: d.s.p()[7] = nan; break;
    }
    const auto pb = d.check();
    ASSERT_TRUE(pb.has_value()) << field;
    EXPECT_EQ(pb->failure, HealthFailure::NonFinite);
    ASSERT_EQ(pb->ids.size(), 1u);
    EXPECT_EQ(pb->ids[0], d.s.id[7]);
    EXPECT_NE(pb->what.find("non-finite"), std::string::npos) << pb->what;
  }
}

TEST(Health, ParticleInsideTheWall) {
  Drop d;
  d.s.x()[1][3] = -0.5e-3;  // below the wall surface y = 0, within its extent |x| <= 4 cm
  d.s.x()[0][3] = 0.01;
  const auto pb = d.check();
  ASSERT_TRUE(pb.has_value());
  EXPECT_EQ(pb->failure, HealthFailure::InsideWall);
  EXPECT_EQ(pb->ids, std::vector<std::int64_t>{d.s.id[3]});
  EXPECT_NE(pb->what.find("through a wall"), std::string::npos) << pb->what;
  // Beside the wall's end it is not inside it.
  d.s.x()[0][3] = 0.045;
  EXPECT_FALSE(d.check().has_value());
}

TEST(Health, ParticleOutsideTheDomain) {
  Drop d;
  d.s.x()[0][5] = 0.06;  // domain x <= 0.05
  const auto pb = d.check();
  ASSERT_TRUE(pb.has_value());
  EXPECT_EQ(pb->failure, HealthFailure::OutsideDomain);
  EXPECT_EQ(pb->ids, std::vector<std::int64_t>{d.s.id[5]});
}

TEST(Health, DensityDeviationAboveTheCaseThreshold) {
  Drop d;
  d.st.health.maxDensityDeviation = 0.03;
  d.s.rho()[9] = 1000.0 * 1.029;
  EXPECT_FALSE(d.check().has_value());
  d.s.rho()[9] = 1000.0 * 1.031;
  const auto pb = d.check();
  ASSERT_TRUE(pb.has_value());
  EXPECT_EQ(pb->failure, HealthFailure::DensityDeviation);
  EXPECT_EQ(pb->ids, std::vector<std::int64_t>{d.s.id[9]});
  EXPECT_NE(pb->what.find("health.max_density_deviation = 0.03"), std::string::npos) << pb->what;
}

TEST(Health, TimeStepCollapse) {
  Drop d;
  d.st.health.minStepFraction = 1e-3;
  EXPECT_FALSE(checkHealth(d.s, d.st, 1.1e-8, 1e-5).has_value());
  const auto pb = checkHealth(d.s, d.st, 0.9e-8, 1e-5);
  ASSERT_TRUE(pb.has_value());
  EXPECT_EQ(pb->failure, HealthFailure::StepCollapse);
  // A fixed step is the user's choice, not a collapse.
  d.st.time.fixedStep_s = 0.9e-8;
  EXPECT_FALSE(checkHealth(d.s, d.st, 0.9e-8, 1e-5).has_value());
}

TEST(Health, LikelyCauseNamesTheLimitAStepExceeds) {
  Drop d;
  Simulation<2> sim(d.st, buildScene<2>(d.st));
  const StepLimits lim = sim.limits();
  HealthProblem pb;
  pb.failure = HealthFailure::NonFinite;
  d.st.time.fixedStep_s = 3.0 * lim.min();
  const std::string cause = likelyCause(pb, d.st, lim, 3.0 * lim.min(), 1.0);
  EXPECT_NE(cause.find(std::string("above the ") + lim.binding() + " limit"), std::string::npos) << cause;
  // An automatic step is at the limit by construction: another cause is named.
  d.st.time.fixedStep_s.reset();
  EXPECT_EQ(likelyCause(pb, d.st, lim, 3.0 * lim.min(), 1.0).find("above the"), std::string::npos);
  pb.failure = HealthFailure::DensityDeviation;
  EXPECT_NE(likelyCause(pb, d.st, lim, 0.5 * lim.min(), 5.0).find("too fast for the sound speed"), std::string::npos);
}

TEST(Health, MinPairDistanceOnTheLattice) {
  Drop d;
  Simulation<2> sim(d.st, buildScene<2>(d.st));
  // The disc is a square lattice of spacing dx: its closest pairs are exactly dx apart.
  EXPECT_NEAR(minPairDistance(sim.store(), sim.cells()) / 1e-3, 1.0, 1e-9);
}

namespace {

/// The drop with surface tension on, and a fluid particle b one spacing from particle a (their
/// lattice neighbour along x), for the clustering check to move together.
struct ClusteringDrop {
  Settings st = [] {
    Settings s = scenes::dropImpact(1e-3);
    s.physics.surfaceTension_Nm = 0.07;
    return s;
  }();
  Simulation<2> sim{st, buildScene<2>(st)};
  ParticleStore<2> s = sim.store();
  Eigen::Index a = 0, b = -1;
  ClusteringDrop() {
    for (Eigen::Index j = 1; j < s.nFluid && b < 0; ++j)
      if (std::abs(s.x()[0][j] - s.x()[0][a] - 1e-3) < 1e-9 && std::abs(s.x()[1][j] - s.x()[1][a]) < 1e-9) b = j;
  }
  /// b moved along x to `distance_dx` spacings from a (the cell list of the lattice still finds
  /// the pair: b stays within a's neighbour cells).
  std::optional<HealthProblem> checkAt(double distance_dx) {
    s.x()[0][b] = s.x()[0][a] + distance_dx * 1e-3;
    return checkClustering(s, st, sim.cells());
  }
};

}  // namespace

TEST(Health, ClusteringBelowThreeTenthsOfTheSpacingNamesThePairAndSurfaceTension) {
  ClusteringDrop d;
  ASSERT_GE(d.b, 0);
  EXPECT_FALSE(checkClustering(d.s, d.st, d.sim.cells()).has_value());  // the lattice: 1 dx
  EXPECT_FALSE(d.checkAt(0.31).has_value());
  const auto pb = d.checkAt(0.29);
  ASSERT_TRUE(pb.has_value());
  EXPECT_EQ(pb->failure, HealthFailure::Clustering);
  EXPECT_EQ(pb->ids, (std::vector<std::int64_t>{d.s.id[static_cast<std::size_t>(d.a)],
                                                 d.s.id[static_cast<std::size_t>(d.b)]}));
  EXPECT_NE(pb->what.find(fmt::format("id {} at (", d.s.id[static_cast<std::size_t>(d.a)])), std::string::npos)
      << pb->what;
  EXPECT_NE(pb->what.find("are 0.29 dx apart, closer than 0.3 dx"), std::string::npos) << pb->what;
  // The flow at 1 m/s: 1000 1^2 1e-3 / 0.07 = 14.3, its inertia rules at the particle scale, as at an impact.
  EXPECT_DOUBLE_EQ(particleScaleWeber(d.st, 1.0), 1000.0 * 1e-3 / 0.07);
  const std::string inertia = likelyCause(*pb, d.st, d.sim.limits(), 1e-5, 1.0);
  EXPECT_NE(inertia.find("the flow compressed the lattice (the particle-scale Weber number rho U_max^2 dx / sigma = 14.3 >= 1"),
            std::string::npos) << inertia;
  // At 0.01 m/s (0.00143): the capillary stress rules.
  const std::string capillary = likelyCause(*pb, d.st, d.sim.limits(), 1e-5, 0.01);
  EXPECT_NE(capillary.find("surface tension (physics.surface_tension = 0.07 N/m) pulled particles onto each other"),
            std::string::npos) << capillary;
  EXPECT_NE(capillary.find("sigma = 0.00143 < 1"), std::string::npos) << capillary;
  EXPECT_EQ(inertia.find("pulled particles"), std::string::npos) << inertia;
}

TEST(Health, LikelyCauseNamesTheCapillaryLimitWhenItBinds) {
  Drop d;
  d.st.physics.surfaceTension_Nm = 7.0;
  StepLimits lim;
  lim.cfl_s = 8e-6;
  lim.viscous_s = 1.2e-5;
  lim.capillary_s = 2.4e-6;
  HealthProblem pb;
  pb.failure = HealthFailure::DensityDeviation;
  // An automatic step at the capillary limit: whatever failed, the cause says surface tension set it.
  const std::string automatic = likelyCause(pb, d.st, lim, lim.min(), 0.1);
  EXPECT_NE(automatic.find("compression"), std::string::npos) << automatic;
  EXPECT_NE(automatic.find("surface tension set the time step: the capillary limit 2.4e-06 s binds"),
            std::string::npos) << automatic;
  EXPECT_NE(automatic.find("physics.surface_tension = 7 N/m"), std::string::npos) << automatic;
  // A fixed step above it: that limit, with its rule.
  d.st.time.fixedStep_s = 1e-5;
  const std::string fixed = likelyCause(pb, d.st, lim, 1e-5, 0.1);
  EXPECT_NE(fixed.find("above the capillary limit 2.4e-06 s (dt <= 0.25 sqrt(rho0 h^3 / (2 pi sigma))"),
            std::string::npos) << fixed;
  // Another limit binding: no word of the capillary one.
  lim.capillary_s = 1e-4;
  d.st.time.fixedStep_s.reset();
  EXPECT_EQ(likelyCause(pb, d.st, lim, lim.min(), 0.1).find("capillary"), std::string::npos);
}
