// The health monitor (engine/diagnostics checkHealth): each trigger on a small drop scene
// (one fault planted in an otherwise healthy state), the ids it names, and the likely cause.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
