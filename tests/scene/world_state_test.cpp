// The world state apart from the setup, and the public validation and settling
// (scene/world_state.hpp).
#include <gtest/gtest.h>

#include <string>

#include "tabula/scene/scene_io.hpp"
#include "tabula/scene/world_state.hpp"

namespace tabula::scene {
namespace {

using geometry::Vec3;

Scene one_cube(double z_offset, double x = 0.8) {
  Scene s;
  s.table.X_WT = geometry::pose_from_xyz_rpy(Vec3(0.8, 0, 0.74), Vec3::Zero());
  s.table.size = geometry::Vec2(0.9, 1.0);
  SceneObject o;
  o.id = "c";
  o.shape.size = Vec3(0.05, 0.05, 0.05);
  o.X_WO = geometry::pose_from_xyz_rpy(Vec3(x, 0, 0.74 + 0.025 + z_offset), Vec3::Zero());
  s.objects = {o};
  s.robot.X_WB = geometry::pose_from_xyz_rpy(Vec3(0, 0, 0.9), Vec3::Zero());
  return s;
}

TEST(WorldState, SetupAndWorldComposeBackIntoTheScene) {
  const Scene s = one_cube(0);
  const Scene back = compose_scene(setup_of(s), world_state_of(s));
  EXPECT_EQ(write_scene(back), write_scene(s));
}

TEST(WorldState, ValidationSnapsAFloatingObjectAsAFileWould) {
  const Scene s = one_cube(0.001);
  const Scene settled = validate_and_settle(s, "observation 1");
  EXPECT_NEAR(settled.objects[0].X_WO.translation().z(), 0.765, 1e-12);
  ASSERT_EQ(settled.notes.size(), 1u);
  EXPECT_NE(settled.notes[0].find("snapped"), std::string::npos) << settled.notes[0];
}

TEST(WorldState, ValidationRefusesAnObjectOffTheTableNamingTheSource) {
  try {
    (void)validate_and_settle(one_cube(0, 2.0), "observation 3");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), "observation 3: objects[0] (\"c\"): off the table");
  }
}

}  // namespace
}  // namespace tabula::scene
