/// Case-file parsing: a valid case fills every setting, overrides change it, and each kind of
/// bad input is reported with its key path and rule.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "io/case_file.hpp"

namespace {

using sph::io::CaseError;
using sph::io::CaseFile;
using sph::io::loadCase;
using sph::io::parseCase;

// The drop-impact case the project runs (cases/drop_impact.toml), written out in full.
constexpr std::string_view kDrop = R"(
[case]
name = "drop_impact"
dimension = 2
reference_time = 0.02
reference_length = 0.02

[physics]
density = 1000
sound_speed = 20
viscosity = 4.0
gravity = [0.0, -9.81]
av_alpha = 0.05

[numerics]
spacing = 2e-4
kernel = "cubic_spline"
smoothing_ratio = 1.3

[time]
end = 0.12
dt = "auto"

[domain]
min = [-0.05, -0.002]
max = [0.05, 0.06]
on_exit = "error"

[output]
interval = 0.002

[[fluid]]
shape = "disc"
centre = [0.0, 0.04]
radius = 0.01
velocity = [0.0, -1.0]

[[wall]]
shape = "segment"
from = [-0.04, 0.0]
to = [0.04, 0.0]
normal = [0.0, 1.0]
)";

// A 3D case that sets every optional key away from its default.
constexpr std::string_view kTank3d = R"(
[case]
name = "tank-3d"
dimension = 3

[physics]
density = 998.2
sound_speed = 30
gamma = 7.5
viscosity = 1e-3
gravity = [0, 0, -9.81]
av_alpha = 0.1
av_beta = 0.2
energy = false

[numerics]
spacing = 0.01
kernel = "wendland_c2"
smoothing_ratio = 2.0

[time]
end = 1.0
dt = 1e-4
allow_unstable = true

[domain]
min = [0, 0, 0]
max = [1, 1, 1]
on_exit = "drop"

[output]
interval = 0.05
sample_interval = 0.01

[boundary]
clamp_negative_pressure = true

[[fluid]]
shape = "box"
min = [0.1, 0.1, 0.1]
max = [0.5, 0.5, 0.3]

[[fluid]]
shape = "sphere"
centre = [0.5, 0.5, 0.7]
radius = 0.1
velocity = [0, 0, -1]

[[wall]]
shape = "box"
min = [0.05, 0.05, 0.05]
max = [0.95, 0.95, 0.95]
open = ["zmax", "xmin"]
layers = 4

[[wall]]
shape = "rectangle"
origin = [0, 0, 0.5]
edge_u = [1, 0, 0]
edge_v = [0, 1, 0]
normal = [0, 0, 2]
)";

/// `text` with the first `from` replaced by `to` (the test fails if `from` is absent).
std::string edited(std::string_view text, std::string_view from, std::string_view to) {
  std::string s(text);
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: \"" << from << "\" not in the case";
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

/// The CaseError parseCase throws (an empty one, and a test failure, if it accepts the case).
CaseError errorOf(std::string_view toml, const std::vector<std::string>& overrides = {}) {
  try {
    parseCase(toml, "cases/test.toml", overrides);
  } catch (const CaseError& e) {
    return e;
  }
  ADD_FAILURE() << "the case was accepted";
  return CaseError("cases/test.toml", {});
}

/// Whether one problem line contains every fragment; prints the whole message when not.
::testing::AssertionResult hasProblem(const CaseError& e,
                                      std::initializer_list<std::string_view> fragments) {
  for (const auto& p : e.problems()) {
    bool all = true;
    for (const auto f : fragments) all = all && p.find(f) != std::string::npos;
    if (all) return ::testing::AssertionSuccess();
  }
  auto failure = ::testing::AssertionFailure() << "no problem line contains all of:";
  for (const auto f : fragments) failure << " [" << f << "]";
  return failure << "\nmessage was:\n" << e.what();
}

TEST(CaseFile, DropCaseParsesWithEveryFieldAndDefaults) {
  const CaseFile c = parseCase(kDrop, "cases/drop_impact.toml");
  EXPECT_EQ(c.sourceName, "cases/drop_impact.toml");
  EXPECT_EQ(c.name, "drop_impact");
  EXPECT_DOUBLE_EQ(c.referenceTime_s, 0.02);
  EXPECT_DOUBLE_EQ(c.referenceLength_m, 0.02);

  const sph::Settings& s = c.settings;
  EXPECT_EQ(s.dimension, 2);
  EXPECT_DOUBLE_EQ(s.physics.density_kgm3, 1000.0);
  EXPECT_DOUBLE_EQ(s.physics.soundSpeed_ms, 20.0);
  EXPECT_DOUBLE_EQ(s.physics.gamma, 7.0);  // default
  EXPECT_DOUBLE_EQ(s.physics.viscosity_Pas, 4.0);
  EXPECT_EQ(s.physics.gravity_ms2, (sph::Vec3{0.0, -9.81, 0.0}));
  EXPECT_DOUBLE_EQ(s.physics.avAlpha, 0.05);
  EXPECT_DOUBLE_EQ(s.physics.avBeta, 0.0);       // default
  EXPECT_TRUE(s.physics.computeEnergy);          // default
  EXPECT_FALSE(s.physics.clampWallPressure);     // default

  EXPECT_DOUBLE_EQ(s.numerics.spacing_m, 2e-4);
  EXPECT_EQ(s.numerics.kernel, sph::KernelType::CubicSpline);
  EXPECT_DOUBLE_EQ(s.numerics.smoothingRatio, 1.3);

  EXPECT_DOUBLE_EQ(s.time.end_s, 0.12);
  EXPECT_FALSE(s.time.fixedStep_s.has_value());  // "auto"
  EXPECT_DOUBLE_EQ(s.time.autoSafety, 1.0);      // default
  EXPECT_FALSE(s.time.allowUnstable);            // default

  EXPECT_EQ(s.domain.min, (sph::Vec3{-0.05, -0.002, 0.0}));
  EXPECT_EQ(s.domain.max, (sph::Vec3{0.05, 0.06, 0.0}));
  EXPECT_EQ(s.domain.onExit, sph::ExitPolicy::Error);

  EXPECT_DOUBLE_EQ(c.output.interval_s, 0.002);
  EXPECT_DOUBLE_EQ(c.output.sampleInterval_s, 0.0002);  // default interval / 10

  ASSERT_EQ(s.fluids.size(), 1u);
  EXPECT_EQ(s.fluids[0].shape, sph::FluidBlock::Shape::Ball);
  EXPECT_EQ(s.fluids[0].centre, (sph::Vec3{0.0, 0.04, 0.0}));
  EXPECT_DOUBLE_EQ(s.fluids[0].radius_m, 0.01);
  EXPECT_EQ(s.fluids[0].velocity_ms, (sph::Vec3{0.0, -1.0, 0.0}));

  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.walls[0].shape, sph::WallSpec::Shape::Segment);
  EXPECT_EQ(s.walls[0].from, (sph::Vec3{-0.04, 0.0, 0.0}));
  EXPECT_EQ(s.walls[0].to, (sph::Vec3{0.04, 0.0, 0.0}));
  EXPECT_EQ(s.walls[0].normal, (sph::Vec3{0.0, 1.0, 0.0}));
  EXPECT_EQ(s.walls[0].layers, 0);  // default: automatic
}

TEST(CaseFile, DefaultsForOptionalKeysLeftOut) {
  // Only the required keys.
  const CaseFile c = parseCase(R"(
[case]
name = "minimal"
dimension = 2
[physics]
density = 1000
sound_speed = 20
[numerics]
spacing = 0.01
[time]
end = 1
[domain]
min = [0, 0]
max = [1, 1]
[output]
interval = 0.1
[[fluid]]
shape = "box"
min = [0, 0]
max = [0.5, 0.5]
)",
                               "minimal.toml");
  const sph::Settings& s = c.settings;
  EXPECT_DOUBLE_EQ(c.referenceTime_s, 1.0);
  EXPECT_DOUBLE_EQ(c.referenceLength_m, 1.0);
  EXPECT_DOUBLE_EQ(s.physics.gamma, 7.0);
  EXPECT_DOUBLE_EQ(s.physics.viscosity_Pas, 0.0);
  EXPECT_EQ(s.physics.gravity_ms2, (sph::Vec3{0, 0, 0}));
  EXPECT_DOUBLE_EQ(s.physics.avAlpha, 0.0);
  EXPECT_DOUBLE_EQ(s.physics.avBeta, 0.0);
  EXPECT_TRUE(s.physics.computeEnergy);
  EXPECT_EQ(s.numerics.kernel, sph::KernelType::CubicSpline);
  EXPECT_DOUBLE_EQ(s.numerics.smoothingRatio, 1.3);
  EXPECT_FALSE(s.time.fixedStep_s.has_value());
  EXPECT_DOUBLE_EQ(s.time.autoSafety, 1.0);
  EXPECT_FALSE(s.time.allowUnstable);
  EXPECT_EQ(s.domain.onExit, sph::ExitPolicy::Error);
  EXPECT_DOUBLE_EQ(c.output.sampleInterval_s, 0.01);
  EXPECT_FALSE(s.physics.clampWallPressure);
  ASSERT_EQ(s.fluids.size(), 1u);
  EXPECT_EQ(s.fluids[0].shape, sph::FluidBlock::Shape::Box);
  EXPECT_EQ(s.fluids[0].velocity_ms, (sph::Vec3{0, 0, 0}));
  EXPECT_TRUE(s.walls.empty());
}

TEST(CaseFile, Full3dCaseWithEveryOptionSet) {
  const CaseFile c = parseCase(kTank3d, "tank.toml");
  const sph::Settings& s = c.settings;
  EXPECT_EQ(c.name, "tank-3d");
  EXPECT_EQ(s.dimension, 3);
  EXPECT_DOUBLE_EQ(s.physics.density_kgm3, 998.2);
  EXPECT_DOUBLE_EQ(s.physics.gamma, 7.5);
  EXPECT_DOUBLE_EQ(s.physics.viscosity_Pas, 1e-3);
  EXPECT_EQ(s.physics.gravity_ms2, (sph::Vec3{0, 0, -9.81}));
  EXPECT_DOUBLE_EQ(s.physics.avBeta, 0.2);
  EXPECT_FALSE(s.physics.computeEnergy);
  EXPECT_TRUE(s.physics.clampWallPressure);
  EXPECT_EQ(s.numerics.kernel, sph::KernelType::WendlandC2);
  EXPECT_DOUBLE_EQ(s.numerics.smoothingRatio, 2.0);
  ASSERT_TRUE(s.time.fixedStep_s.has_value());
  EXPECT_DOUBLE_EQ(*s.time.fixedStep_s, 1e-4);
  EXPECT_TRUE(s.time.allowUnstable);
  EXPECT_EQ(s.domain.onExit, sph::ExitPolicy::Drop);
  EXPECT_DOUBLE_EQ(c.output.sampleInterval_s, 0.01);

  ASSERT_EQ(s.fluids.size(), 2u);
  EXPECT_EQ(s.fluids[0].shape, sph::FluidBlock::Shape::Box);
  EXPECT_EQ(s.fluids[0].max, (sph::Vec3{0.5, 0.5, 0.3}));
  EXPECT_EQ(s.fluids[1].shape, sph::FluidBlock::Shape::Ball);
  EXPECT_EQ(s.fluids[1].velocity_ms, (sph::Vec3{0, 0, -1}));

  ASSERT_EQ(s.walls.size(), 2u);
  EXPECT_EQ(s.walls[0].shape, sph::WallSpec::Shape::Box);
  EXPECT_EQ(s.walls[0].openFaces, (1u << 5) | (1u << 0));  // zmax = 2*2+1, xmin = 2*0
  EXPECT_EQ(s.walls[0].layers, 4);
  EXPECT_EQ(s.walls[1].shape, sph::WallSpec::Shape::Rectangle);
  EXPECT_EQ(s.walls[1].edgeV, (sph::Vec3{0, 1, 0}));
  EXPECT_EQ(s.walls[1].normal, (sph::Vec3{0, 0, 1}));  // normalised
}

TEST(CaseFile, ResolvedTomlReadsBackToTheSameSettings) {
  const CaseFile a = parseCase(kDrop, "drop.toml", {"time.end=0.05"});
  const CaseFile b = parseCase(a.resolvedToml, "resolved.toml");
  EXPECT_DOUBLE_EQ(b.settings.time.end_s, 0.05);
  EXPECT_EQ(b.settings.physics.gravity_ms2, a.settings.physics.gravity_ms2);
  EXPECT_EQ(b.settings.numerics.spacing_m, a.settings.numerics.spacing_m);
  EXPECT_EQ(b.settings.fluids[0].centre, a.settings.fluids[0].centre);
  EXPECT_EQ(b.resolvedToml, a.resolvedToml);
}

TEST(CaseFileOverrides, GravityArray) {
  const CaseFile c = parseCase(kDrop, "drop.toml", {"physics.gravity=[0.0,0.0]"});
  EXPECT_EQ(c.settings.physics.gravity_ms2, (sph::Vec3{0, 0, 0}));
}

TEST(CaseFileOverrides, Spacing) {
  const CaseFile c = parseCase(kDrop, "drop.toml", {"numerics.spacing=0.001"});
  EXPECT_DOUBLE_EQ(c.settings.numerics.spacing_m, 0.001);
}

TEST(CaseFileOverrides, EndTime) {
  const CaseFile c = parseCase(kDrop, "drop.toml", {"time.end=0.12"});
  EXPECT_DOUBLE_EQ(c.settings.time.end_s, 0.12);
  const CaseFile shorter = parseCase(kDrop, "drop.toml", {"time.end=0.01"});
  EXPECT_DOUBLE_EQ(shorter.settings.time.end_s, 0.01);
}

TEST(CaseFileOverrides, FluidVelocityByIndex) {
  const CaseFile c = parseCase(kDrop, "drop.toml", {"fluid.0.velocity=[0.0,-2.0]"});
  EXPECT_EQ(c.settings.fluids[0].velocity_ms, (sph::Vec3{0.0, -2.0, 0.0}));
  EXPECT_NE(c.resolvedToml.find("-2.0"), std::string::npos) << c.resolvedToml;
}

TEST(CaseFileOverrides, BareWordIsAString) {
  const CaseFile c = parseCase(kDrop, "drop.toml",
                               {"numerics.kernel=wendland_c2", "domain.on_exit=drop"});
  EXPECT_EQ(c.settings.numerics.kernel, sph::KernelType::WendlandC2);
  EXPECT_EQ(c.settings.domain.onExit, sph::ExitPolicy::Drop);
}

TEST(CaseFileOverrides, QuotedStringBooleanAndFixedStep) {
  const CaseFile c = parseCase(
      kDrop, "drop.toml",
      {"case.name=\"drop-fine\"", "physics.energy=false", "time.dt=1e-6"});
  EXPECT_EQ(c.name, "drop-fine");
  EXPECT_FALSE(c.settings.physics.computeEnergy);
  ASSERT_TRUE(c.settings.time.fixedStep_s.has_value());
  EXPECT_DOUBLE_EQ(*c.settings.time.fixedStep_s, 1e-6);
}

TEST(CaseFileOverrides, CreatesMissingTable) {
  const CaseFile c = parseCase(kDrop, "drop.toml", {"boundary.clamp_negative_pressure=true"});
  EXPECT_TRUE(c.settings.physics.clampWallPressure);
}

TEST(CaseFileOverrides, LaterOverrideWins) {
  const CaseFile c =
      parseCase(kDrop, "drop.toml", {"numerics.spacing=0.001", "numerics.spacing=0.0005"});
  EXPECT_DOUBLE_EQ(c.settings.numerics.spacing_m, 0.0005);
}

TEST(CaseFileErrors, MissingRequiredKey) {
  const auto e = errorOf(edited(kDrop, "density = 1000\n", ""));
  EXPECT_TRUE(hasProblem(e, {"physics.density", "required key is missing", "kg/m^3"}));
}

TEST(CaseFileErrors, MissingFluid) {
  const std::string text(kDrop.substr(0, kDrop.find("[[fluid]]")));
  EXPECT_TRUE(hasProblem(errorOf(text), {"fluid", "at least one [[fluid]]"}));
}

TEST(CaseFileErrors, WrongType) {
  const auto e = errorOf(edited(kDrop, "spacing = 2e-4", "spacing = \"big\""));
  EXPECT_TRUE(hasProblem(e, {"numerics.spacing = \"big\": must be a number (m)"}));
  const auto dim = errorOf(edited(kDrop, "dimension = 2", "dimension = 2.0"));
  EXPECT_TRUE(hasProblem(dim, {"case.dimension = 2.0", "must be the integer 2 or 3"}));
  const auto energy = errorOf(edited(kDrop, "av_alpha = 0.05", "energy = 1"));
  EXPECT_TRUE(hasProblem(energy, {"physics.energy = 1", "must be true or false"}));
}

TEST(CaseFileErrors, OutOfRangeValue) {
  const auto e = errorOf(edited(kDrop, "density = 1000", "density = -1000"));
  EXPECT_TRUE(hasProblem(e, {"physics.density = -1000 kg/m^3: must be > 0"}));
  const auto ratio = errorOf(edited(kDrop, "smoothing_ratio = 1.3", "smoothing_ratio = 3.0"));
  EXPECT_TRUE(hasProblem(ratio, {"numerics.smoothing_ratio = 3.0: must be in [1.0, 2.5]"}));
  const auto dim = errorOf(edited(kDrop, "dimension = 2", "dimension = 4"));
  EXPECT_TRUE(hasProblem(dim, {"case.dimension = 4: must be 2 or 3"}));
  const auto shift = errorOf(edited(kDrop, "smoothing_ratio = 1.3", "particle_shifting = -1.0"));
  EXPECT_TRUE(hasProblem(shift, {"numerics.particle_shifting = -1.0: must be in [0.0, 10.0]"}));
  const auto stress = errorOf(edited(kDrop, "smoothing_ratio = 1.3", "artificial_stress = 1.5"));
  EXPECT_TRUE(hasProblem(stress, {"numerics.artificial_stress = 1.5: must be in [0.0, 1.0]"}));
}

TEST(CaseFileErrors, ArtificialStressNeedsTheStressForm) {
  const std::string withStress = edited(kDrop, "smoothing_ratio = 1.3", "artificial_stress = 0.2");
  EXPECT_EQ(parseCase(withStress, "drop.toml").settings.numerics.artificialStress, 0.2);
  const auto laplacian = errorOf(edited(withStress, "viscosity = 4.0", "viscosity = 4.0\nviscous_form = \"laplacian\""));
  EXPECT_TRUE(hasProblem(laplacian, {"numerics.artificial_stress = 0.2", "needs physics.viscous_form = \"stress_tensor\""}));
}

TEST(CaseFileErrors, SurfaceTension) {
  const std::string with = edited(kDrop, "viscosity = 4.0", "viscosity = 4.0\nsurface_tension = 0.07");
  EXPECT_EQ(parseCase(with, "drop.toml").settings.physics.surfaceTension_Nm, 0.07);
  EXPECT_EQ(parseCase(kDrop, "drop.toml").settings.physics.surfaceTension_Nm, 0.0);  // absent: off
  const auto negative = errorOf(edited(kDrop, "viscosity = 4.0", "viscosity = 4.0\nsurface_tension = -0.07"));
  EXPECT_TRUE(hasProblem(negative, {"physics.surface_tension = -0.07 N/m: must be >= 0"}));
  EXPECT_EQ(parseCase(with, "drop.toml").settings.physics.surfaceTensionModel, sph::SurfaceTensionModel::Csf);  // default
  const std::string cohesion = edited(with, "surface_tension = 0.07", "surface_tension = 0.07\nsurface_tension_model = \"cohesion\"");
  EXPECT_EQ(parseCase(cohesion, "drop.toml").settings.physics.surfaceTensionModel, sph::SurfaceTensionModel::Cohesion);
  const auto unknown = errorOf(edited(with, "surface_tension = 0.07", "surface_tension = 0.07\nsurface_tension_model = \"pairwise\""));
  EXPECT_TRUE(hasProblem(unknown, {"physics.surface_tension_model = \"pairwise\"", "must be one of \"csf\", \"cohesion\""}));
  const auto withoutSigma = errorOf(edited(kDrop, "viscosity = 4.0", "viscosity = 4.0\nsurface_tension_model = \"cohesion\""));
  EXPECT_TRUE(hasProblem(withoutSigma, {"physics.surface_tension_model", "only applies with physics.surface_tension > 0"}));
}

TEST(CaseFileErrors, BadDt) {
  const auto e = errorOf(edited(kDrop, "dt = \"auto\"", "dt = -0.1"));
  EXPECT_TRUE(hasProblem(e, {"time.dt = -0.1 s: must be \"auto\" or a number > 0"}));
  const auto word = errorOf(edited(kDrop, "dt = \"auto\"", "dt = \"fast\""));
  EXPECT_TRUE(hasProblem(word, {"time.dt = \"fast\"", "must be \"auto\" or a number > 0"}));
}

TEST(CaseFileErrors, BadCaseName) {
  const auto e = errorOf(edited(kDrop, "name = \"drop_impact\"", "name = \"drop impact\""));
  EXPECT_TRUE(hasProblem(e, {"case.name = \"drop impact\"", "letters, digits, _ and -"}));
}

TEST(CaseFileErrors, UnknownTopLevelSection) {
  const auto e = errorOf(std::string(kDrop) + "\n[simulation]\nsteps = 3\n");
  EXPECT_TRUE(hasProblem(e, {"simulation: unknown section"}));
}

TEST(CaseFileErrors, UnknownKeyWithSuggestion) {
  const auto e = errorOf(edited(kDrop, "spacing = 2e-4", "spacnig = 2e-4"));
  EXPECT_TRUE(hasProblem(e, {"numerics.spacnig: unknown key", "did you mean \"spacing\""}));
  EXPECT_TRUE(hasProblem(e, {"numerics.spacing", "required key is missing"}));
}

TEST(CaseFileErrors, UnknownKeyInsideFluid) {
  const auto e = errorOf(edited(kDrop, "radius = 0.01", "radius = 0.01\ncolour = \"blue\""));
  EXPECT_TRUE(hasProblem(e, {"fluid[0].colour: unknown key"}));
}

TEST(CaseFileErrors, KeyOfAnotherShape) {
  const auto e = errorOf(edited(kTank3d, "max = [0.5, 0.5, 0.3]", "max = [0.5, 0.5, 0.3]\nradius = 1"));
  EXPECT_TRUE(hasProblem(e, {"fluid[0].radius", "not a key of shape \"box\""}));
}

TEST(CaseFileErrors, BadEnumName) {
  const auto e = errorOf(edited(kDrop, "kernel = \"cubic_spline\"", "kernel = \"gaussian\""));
  EXPECT_TRUE(hasProblem(
      e, {"numerics.kernel = \"gaussian\": must be one of \"cubic_spline\", \"wendland_c2\""}));
  const auto number = errorOf(edited(kDrop, "kernel = \"cubic_spline\"", "kernel = 1"));
  EXPECT_TRUE(hasProblem(number, {"numerics.kernel = 1: must be one of"}));
  const auto exitPolicy = errorOf(edited(kDrop, "on_exit = \"error\"", "on_exit = \"wrap\""));
  EXPECT_TRUE(hasProblem(exitPolicy, {"domain.on_exit = \"wrap\"", "\"drop\", \"error\""}));
}

TEST(CaseFileErrors, GravityLengthMismatch) {
  const auto e = errorOf(edited(kDrop, "gravity = [0.0, -9.81]", "gravity = [0.0, 0.0, -9.81]"));
  EXPECT_TRUE(hasProblem(e, {"physics.gravity = [0.0, 0.0, -9.81] m/s^2", "must have 2 components",
                             "case.dimension = 2"}));
}

TEST(CaseFileErrors, DomainMinNotBelowMax) {
  const auto e = errorOf(edited(kDrop, "max = [0.05, 0.06]", "max = [0.05, -0.002]"));
  EXPECT_TRUE(hasProblem(e, {"domain.min = [-0.05, -0.002] m", "must be < domain.max",
                             "fails along y"}));
}

TEST(CaseFileErrors, OutputIntervalAboveEnd) {
  const auto e = errorOf(edited(kDrop, "interval = 0.002", "interval = 0.2"));
  EXPECT_TRUE(hasProblem(e, {"output.interval = 0.2 s: must be <= time.end = 0.12 s"}));
}

TEST(CaseFileErrors, SampleIntervalAboveInterval) {
  const auto e = errorOf(edited(kDrop, "interval = 0.002", "interval = 0.002\nsample_interval = 0.01"));
  EXPECT_TRUE(hasProblem(e, {"output.sample_interval = 0.01 s", "must be <= output.interval"}));
}

TEST(CaseFileErrors, DtSafetyWithNumericDt) {
  const auto e = errorOf(edited(kDrop, "dt = \"auto\"", "dt = 1e-6\ndt_safety = 0.5"));
  EXPECT_TRUE(hasProblem(e, {"time.dt_safety = 0.5", "only applies with time.dt = \"auto\""}));
  // With dt = "auto" it is fine.
  const CaseFile c = parseCase(edited(kDrop, "dt = \"auto\"", "dt_safety = 0.5"), "drop.toml");
  EXPECT_DOUBLE_EQ(c.settings.time.autoSafety, 0.5);
}

TEST(CaseFileErrors, DiscIn3d) {
  const auto e = errorOf(edited(kTank3d, "shape = \"sphere\"", "shape = \"disc\""));
  EXPECT_TRUE(hasProblem(e, {"fluid[1].shape = \"disc\"", "case.dimension = 2"}));
}

TEST(CaseFileErrors, FluidOutsideDomain) {
  const auto e = errorOf(edited(kDrop, "centre = [0.0, 0.04]", "centre = [0.045, 0.04]"));
  EXPECT_TRUE(hasProblem(e, {"fluid[0]: lies outside the domain", "domain.max = [0.05, 0.06]"}));
}

TEST(CaseFileErrors, SpacingLeavesNoParticles) {
  const auto disc = errorOf(edited(kDrop, "radius = 0.01", "radius = 5e-5"));
  EXPECT_TRUE(hasProblem(disc, {"fluid[0].radius = 5e-05 m", "numerics.spacing = 0.0002 m",
                                "no particles"}));
  const auto box = errorOf(edited(kTank3d, "max = [0.5, 0.5, 0.3]", "max = [0.5, 0.105, 0.3]"));
  EXPECT_TRUE(hasProblem(box, {"fluid[0].max", "numerics.spacing = 0.01 m", "along y",
                               "no particles"}));
}

TEST(CaseFileErrors, SegmentNormalNotPerpendicular) {
  const auto e = errorOf(edited(kDrop, "normal = [0.0, 1.0]", "normal = [0.1, 1.0]"));
  EXPECT_TRUE(hasProblem(e, {"wall[0].normal = [0.1, 1.0]", "must be perpendicular",
                             "wall[0].to - wall[0].from"}));
}

TEST(CaseFileErrors, SegmentIn3dAndBadOpenFace) {
  auto text = edited(kTank3d, "shape = \"rectangle\"", "shape = \"segment\"");
  text = edited(text, "open = [\"zmax\", \"xmin\"]", "open = [\"top\"]");
  const auto e = errorOf(text);
  EXPECT_TRUE(hasProblem(e, {"wall[1].shape = \"segment\"", "case.dimension = 2"}));
  EXPECT_TRUE(hasProblem(e, {"wall[0].open = [\"top\"]", "\"zmax\""}));
}

TEST(CaseFileErrors, TomlSyntaxErrorGivesLine) {
  const auto e = errorOf("[case]\nname = \"x\"\ndimension = = 2\n");
  ASSERT_EQ(e.problems().size(), 1u);
  EXPECT_TRUE(hasProblem(e, {"line 3", "column", "TOML syntax error"}));
  EXPECT_EQ(std::string(e.what()).rfind("cases/test.toml: 1 problem\n", 0), 0u) << e.what();
}

TEST(CaseFileErrors, OverrideToNonExistentIndex) {
  const auto e = errorOf(kDrop, {"fluid.3.velocity=[0.0,1.0]"});
  EXPECT_TRUE(hasProblem(e, {"override \"fluid.3.velocity=[0.0,1.0]\"", "index 3 is out of range",
                             "fluid has 1 entry"}));
  const auto noWalls = errorOf(edited(kDrop, "[[wall]]", "[[wallx]]"), {"wall.0.layers=2"});
  EXPECT_TRUE(hasProblem(noWalls, {"override \"wall.0.layers=2\"", "wall does not exist"}));
}

TEST(CaseFileErrors, OverrideToUnknownKeyIsAnUnknownKey) {
  const auto e = errorOf(kDrop, {"numerics.spacnig=0.001"});
  EXPECT_TRUE(hasProblem(e, {"numerics.spacnig: unknown key"}));
}

TEST(CaseFileErrors, OverrideValueNotToml) {
  const auto e = errorOf(kDrop, {"case.name=my-case"});
  EXPECT_TRUE(hasProblem(e, {"override \"case.name=my-case\"", "not valid TOML"}));
  const auto noEquals = errorOf(kDrop, {"numerics.spacing"});
  EXPECT_TRUE(hasProblem(noEquals, {"override \"numerics.spacing\"", "path=value"}));
  const auto intoNumber = errorOf(kDrop, {"physics.density.x=1"});
  EXPECT_TRUE(hasProblem(intoNumber, {"physics.density is a number, not a table"}));
}

TEST(CaseFileErrors, LoadCaseOfMissingFile) {
  try {
    loadCase("/nonexistent/dir/case.toml");
    FAIL() << "loadCase accepted a missing file";
  } catch (const CaseError& e) {
    EXPECT_TRUE(hasProblem(e, {"cannot read the case file", "no such file"}));
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/dir/case.toml: 1 problem", 0), 0u);
  }
}

TEST(CaseFile, LoadCaseReadsAFile) {
  const auto path = std::filesystem::temp_directory_path() / "sph_test_case_file_drop.toml";
  {
    std::ofstream out(path);
    out << kDrop;
  }
  const CaseFile c = loadCase(path, {"time.end=0.06"});
  std::filesystem::remove(path);
  EXPECT_EQ(c.sourceName, path.string());
  EXPECT_DOUBLE_EQ(c.settings.time.end_s, 0.06);
}

TEST(CaseFileErrors, SeveralProblemsReportedTogether) {
  auto text = edited(kDrop, "density = 1000", "density = -1000");
  text = edited(text, "dt = \"auto\"", "dt = -0.1");
  text = edited(text, "radius = 0.01", "radius = 0.01\ncolour = \"blue\"");
  const auto e = errorOf(text);
  EXPECT_EQ(std::string(e.what()),
            "cases/test.toml: 3 problems\n"
            "  physics.density = -1000 kg/m^3: must be > 0\n"
            "  time.dt = -0.1 s: must be \"auto\" or a number > 0\n"
            "  fluid[0].colour: unknown key");
}

}  // namespace

TEST(CaseFileErrors, TransportVelocityKeys) {
  const auto pb = errorOf(edited(kDrop, "smoothing_ratio = 1.3", "smoothing_ratio = 1.3\ntransport_background_pressure = 1e5"));
  EXPECT_TRUE(hasProblem(pb, {"numerics.transport_background_pressure = 100000.0 Pa", "only applies with numerics.transport_velocity = true"}));
  const auto neg = errorOf(edited(kDrop, "smoothing_ratio = 1.3",
                                  "smoothing_ratio = 1.3\ntransport_velocity = true\ntransport_background_pressure = -1.0"));
  EXPECT_TRUE(hasProblem(neg, {"numerics.transport_background_pressure = -1.0 Pa: must be > 0"}));
  const auto jitter = errorOf(edited(kDrop, "velocity = [0.0, -1.0]", "velocity = [0.0, -1.0]\nposition_jitter = 0.5"));
  EXPECT_TRUE(hasProblem(jitter, {"fluid[0].position_jitter = 0.5: must be in [0.0, 0.25]"}));
}

TEST(CaseFileErrors, RadiusMargin) {
  const auto wide = errorOf(edited(kDrop, "velocity = [0.0, -1.0]", "velocity = [0.0, -1.0]\nradius_margin = 0.6"));
  EXPECT_TRUE(hasProblem(wide, {"fluid[0].radius_margin = 0.6 spacings: must be in [-0.5, 0.5]"}));
  const CaseFile ok = parseCase(edited(kDrop, "velocity = [0.0, -1.0]", "velocity = [0.0, -1.0]\nradius_margin = 0.0"), "drop.toml");
  EXPECT_EQ(ok.settings.fluids[0].radiusMargin, 0.0);
  EXPECT_EQ(parseCase(kDrop, "drop.toml").settings.fluids[0].radiusMargin, 0.25);  // the paper's 7957
}

TEST(CaseFileErrors, SlipLength) {
  const std::string withSlip = edited(kDrop, "interval = 0.002", "interval = 0.002\n\n[boundary]\nslip_length = 1e-4");
  EXPECT_EQ(parseCase(withSlip, "drop.toml").settings.physics.slipLength_m, 1e-4);
  const auto negative = errorOf(edited(kDrop, "interval = 0.002", "interval = 0.002\n\n[boundary]\nslip_length = -1e-4"));
  EXPECT_TRUE(hasProblem(negative, {"boundary.slip_length = -0.0001 m: must be >= 0"}));
  const std::string noWall = withSlip.substr(0, withSlip.find("[[wall]]"));
  EXPECT_TRUE(hasProblem(errorOf(noWall), {"boundary.slip_length = 0.0001 m", "no [[wall]] to slip on"}));
  // The Laplacian viscosity slips through its wall velocity (wall_velocity.hpp).
  const std::string laplacian = edited(withSlip, "viscosity = 4.0", "viscosity = 4.0\nviscous_form = \"laplacian\"");
  EXPECT_EQ(parseCase(laplacian, "drop.toml").settings.physics.slipLength_m, 1e-4);
  const auto inviscid = errorOf(edited(withSlip, "viscosity = 4.0", "viscosity = 0.0"));
  EXPECT_TRUE(hasProblem(inviscid, {"boundary.slip_length = 0.0001 m", "needs physics.viscosity > 0"}));
}

TEST(CaseFileErrors, ContactAngle) {
  const std::string wetting = edited(kDrop, "viscosity = 4.0", "viscosity = 4.0\nsurface_tension = 0.07");
  const auto withAngle = [&](const std::string& base, const std::string& angle) {
    return edited(base, "interval = 0.002", "interval = 0.002\n\n[boundary]\ncontact_angle = " + angle);
  };
  EXPECT_EQ(parseCase(withAngle(wetting, "60"), "drop.toml").settings.physics.contactAngle_deg, 60.0);
  EXPECT_FALSE(parseCase(wetting, "drop.toml").settings.physics.contactAngle_deg.has_value());  // absent: none
  EXPECT_TRUE(hasProblem(errorOf(withAngle(wetting, "0")), {"boundary.contact_angle = 0 degrees: must be in (0, 180)"}));
  EXPECT_TRUE(hasProblem(errorOf(withAngle(wetting, "180")), {"boundary.contact_angle = 180 degrees: must be in (0, 180)"}));
  EXPECT_TRUE(hasProblem(errorOf(withAngle(wetting, "-30")), {"boundary.contact_angle = -30 degrees: must be in (0, 180)"}));
  const std::string noWall = withAngle(wetting, "60").substr(0, withAngle(wetting, "60").find("[[wall]]"));
  EXPECT_TRUE(hasProblem(errorOf(noWall), {"boundary.contact_angle = 60 degrees", "no [[wall]] for the fluid to meet"}));
  EXPECT_TRUE(hasProblem(errorOf(withAngle(std::string(kDrop), "60")),
                         {"boundary.contact_angle = 60 degrees", "needs physics.surface_tension > 0"}));
}

TEST(CaseFileErrors, PolymerViscosityAndRelaxationTime) {
  const std::string polymer =
      edited(kDrop, "viscosity = 4.0", "viscosity = 4.0\npolymer_viscosity = 2.0\nrelaxation_time = 0.01");
  const CaseFile ok = parseCase(polymer, "drop.toml");
  EXPECT_EQ(ok.settings.physics.polymerViscosity_Pas, 2.0);
  EXPECT_EQ(ok.settings.physics.relaxationTime_s, 0.01);
  EXPECT_EQ(parseCase(kDrop, "drop.toml").settings.physics.polymerViscosity_Pas, 0.0);  // Newtonian by default
  const auto noLambda = errorOf(edited(kDrop, "viscosity = 4.0", "viscosity = 4.0\npolymer_viscosity = 2.0"));
  EXPECT_TRUE(hasProblem(noLambda, {"physics.polymer_viscosity = 2.0 Pa s", "needs physics.relaxation_time"}));
  const auto lonelyLambda = errorOf(edited(kDrop, "viscosity = 4.0", "viscosity = 4.0\nrelaxation_time = 0.01"));
  EXPECT_TRUE(hasProblem(lonelyLambda, {"physics.relaxation_time = 0.01 s", "only applies with physics.polymer_viscosity > 0"}));
  const auto zeroLambda = errorOf(edited(polymer, "relaxation_time = 0.01", "relaxation_time = 0.0"));
  EXPECT_TRUE(hasProblem(zeroLambda, {"physics.relaxation_time = 0.0 s: must be > 0"}));
  const auto negative = errorOf(edited(polymer, "polymer_viscosity = 2.0", "polymer_viscosity = -2.0"));
  EXPECT_TRUE(hasProblem(negative, {"physics.polymer_viscosity = -2.0 Pa s: must be >= 0"}));
  const auto laplacian = errorOf(edited(polymer, "viscosity = 4.0", "viscosity = 4.0\nviscous_form = \"laplacian\""));
  EXPECT_TRUE(hasProblem(laplacian, {"physics.polymer_viscosity = 2.0 Pa s", "needs physics.viscous_form = \"stress_tensor\""}));
}

TEST(CaseFileErrors, PolymerForm) {
  const std::string polymer =
      edited(kDrop, "viscosity = 4.0", "viscosity = 4.0\npolymer_viscosity = 2.0\nrelaxation_time = 0.01");
  EXPECT_EQ(parseCase(polymer, "drop.toml").settings.physics.polymerForm, sph::PolymerForm::Stress);  // the default
  const std::string log = edited(polymer, "relaxation_time = 0.01", "relaxation_time = 0.01\npolymer_form = \"log_conformation\"");
  EXPECT_EQ(parseCase(log, "drop.toml").settings.physics.polymerForm, sph::PolymerForm::LogConformation);
  const std::string stress = edited(polymer, "relaxation_time = 0.01", "relaxation_time = 0.01\npolymer_form = \"stress\"");
  EXPECT_EQ(parseCase(stress, "drop.toml").settings.physics.polymerForm, sph::PolymerForm::Stress);
  // Either value without a polymer, named with the key and the rule.
  for (const char* form : {"\"log_conformation\"", "\"stress\""}) {
    const auto lonely = errorOf(edited(kDrop, "viscosity = 4.0", std::string("viscosity = 4.0\npolymer_form = ") + form));
    EXPECT_TRUE(hasProblem(lonely, {"physics.polymer_form = ", form, "only applies with physics.polymer_viscosity > 0"}));
  }
  const auto unknown = errorOf(edited(polymer, "relaxation_time = 0.01", "relaxation_time = 0.01\npolymer_form = \"log\""));
  EXPECT_TRUE(hasProblem(unknown, {"physics.polymer_form = \"log\": must be one of \"stress\", \"log_conformation\""}));
  const auto number = errorOf(edited(polymer, "relaxation_time = 0.01", "relaxation_time = 0.01\npolymer_form = 1"));
  EXPECT_TRUE(hasProblem(number, {"physics.polymer_form = 1: must be one of"}));
  // A command-line override goes through the same rules.
  const auto overridden = errorOf(kDrop, {"physics.polymer_form=\"log_conformation\""});
  EXPECT_TRUE(hasProblem(overridden, {"physics.polymer_form", "only applies with physics.polymer_viscosity > 0"}));
}
