// buildScene refuses fluid that overlaps a wall (behind its surface, or closer than 0.45 dx to a
// wall or dummy particle) and accepts fluid that only touches it (a box's first row at dx/2).
#include <gtest/gtest.h>

#include "engine/scene_builder.hpp"
#include "tests/support/scenes.hpp"

using namespace sph;

namespace {
std::string sceneError(const Settings& st) {
  try {
    buildScene<2>(st);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SceneOverlap, DiscThroughTheWallIsRefused) {
  Settings st = scenes::dropImpact(1e-3);
  st.fluids[0].centre = {0.0, 0.0095, 0.0};  // lowest particles below y = 0
  EXPECT_NE(sceneError(st).find("fluid[0] overlaps a wall"), std::string::npos) << sceneError(st);
}

TEST(SceneOverlap, DiscOnTopOfTheWallRowIsRefused) {
  Settings st = scenes::dropImpact(1e-3);
  st.fluids[0].centre = {0.0, 0.0103, 0.0};  // lowest particle 0.3 dx above the wall particles
  const std::string e = sceneError(st);
  EXPECT_NE(e.find("lies 0.3"), std::string::npos) << e;
}

TEST(SceneOverlap, FluidTouchingTheWallIsAccepted) {
  Settings st = scenes::dropImpact(1e-3);
  st.fluids[0].centre = {0.0, 0.0105, 0.0};  // lowest particle dx/2 above the wall
  EXPECT_EQ(sceneError(st), "");
  FluidBlock box;  // cell-centred box resting on the wall: first row at dx/2
  box.min = {0.02, 0.0, 0.0};
  box.max = {0.03, 0.01, 0.0};
  st.fluids.push_back(box);
  EXPECT_EQ(sceneError(st), "");
}
