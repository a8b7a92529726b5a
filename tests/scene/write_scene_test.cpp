// write_scene: the layout, and parse_scene(write_scene(s)) == s exactly (poses included).
#include <gtest/gtest.h>

#include <string>

#include "scene/scene_test_util.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::scene {
namespace {

using geometry::pose_from_xyz_rpy;
using geometry::Vec3;

Scene example_scene() {
  Scene scene;
  scene.table.X_WT = pose_from_xyz_rpy(Vec3(0.8, 0.0, 0.74), Vec3(0, 0, 0.25));
  scene.table.size = geometry::Vec2(0.9, 1.0);
  scene.robot.model = "wam";
  scene.robot.X_WB = pose_from_xyz_rpy(Vec3(0.06, -0.1, 1.071), Vec3(0, 0, 0.3));
  SceneObject box;
  box.id = "wood_rectangle";
  box.shape.kind = ShapeKind::Box;
  box.shape.size = Vec3(0.06, 0.15, 0.06);
  box.X_WO = pose_from_xyz_rpy(Vec3(0.5541, 0.1162, 0.77), Vec3(0, 0, 1.6968));
  SceneObject can;
  can.id = "can";
  can.shape.kind = ShapeKind::Cylinder;
  can.shape.radius = 0.03;
  can.shape.height = 0.05;
  can.X_WO = pose_from_xyz_rpy(Vec3(0.9, 0.2, 0.765), Vec3(0, 0, 0.1));
  SceneObject part;
  part.id = "part";
  part.shape.kind = ShapeKind::Convex;
  part.shape.vertices_O = {Vec3(-0.02, -0.02, -0.02), Vec3(0.03, -0.02, -0.02),
                           Vec3(-0.02, 0.03, -0.02), Vec3(-0.02, -0.02, 0.03)};
  part.X_WO = pose_from_xyz_rpy(Vec3(0.7, -0.2, 0.76), Vec3(0, 0, -2.5));
  scene.objects = {box, can, part};
  scene.gripper = gripper_preset("original");
  scene.gripper.finger_width = 0.025;
  scene.planning.max_push = 0.4;
  scene.planning.fixed_length_push = true;
  return scene;
}

void expect_same_pose(const geometry::Pose& a, const geometry::Pose& b) {
  EXPECT_EQ(a.translation(), b.translation());
  EXPECT_EQ(a.linear(), b.linear()) << a.linear() << "\nvs\n" << b.linear();
}

TEST(WriteScene, RoundTrip) {
  const Scene scene = example_scene();
  const Scene back = parse_scene(write_scene(scene));
  EXPECT_TRUE(back.notes.empty());
  expect_same_pose(back.table.X_WT, scene.table.X_WT);
  EXPECT_EQ(back.table.size, scene.table.size);
  EXPECT_EQ(back.robot.model, scene.robot.model);
  expect_same_pose(back.robot.X_WB, scene.robot.X_WB);
  ASSERT_EQ(back.objects.size(), scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    SCOPED_TRACE(scene.objects[i].id);
    EXPECT_EQ(back.objects[i].id, scene.objects[i].id);
    EXPECT_EQ(back.objects[i].shape.kind, scene.objects[i].shape.kind);
    EXPECT_EQ(back.objects[i].shape.size, scene.objects[i].shape.size);
    EXPECT_EQ(back.objects[i].shape.radius, scene.objects[i].shape.radius);
    EXPECT_EQ(back.objects[i].shape.height, scene.objects[i].shape.height);
    EXPECT_EQ(back.objects[i].shape.vertices_O, scene.objects[i].shape.vertices_O);
    expect_same_pose(back.objects[i].X_WO, scene.objects[i].X_WO);
  }
  EXPECT_EQ(back.gripper.preset, "original");
  EXPECT_EQ(back.gripper.opening, 0.07);
  EXPECT_EQ(back.gripper.finger_width, 0.025);
  EXPECT_EQ(back.gripper.finger_depth, 0.06);
  EXPECT_EQ(back.planning.max_push, 0.4);
  EXPECT_TRUE(back.planning.fixed_length_push);
  EXPECT_EQ(back.planning.min_push, 0.02);
}

TEST(WriteScene, TheTextIsStableUnderARoundTrip) {
  const std::string text = write_scene(example_scene());
  EXPECT_EQ(write_scene(parse_scene(text)),
            write_scene(parse_scene(write_scene(parse_scene(text)))));
}

TEST(WriteScene, Layout) {
  Scene scene;
  scene.table.X_WT = pose_from_xyz_rpy(Vec3(0.8, 0.0, 0.74), Vec3::Zero());
  scene.table.size = geometry::Vec2(0.9, 1.0);
  scene.robot.X_WB = pose_from_xyz_rpy(Vec3(0.06, 0.0, 1.071), Vec3::Zero());
  SceneObject box;
  box.id = "a";
  box.shape.size = Vec3(0.06, 0.15, 0.06);
  box.X_WO = pose_from_xyz_rpy(Vec3(0.7, -0.0, 0.77), Vec3::Zero());
  scene.objects = {box};
  EXPECT_EQ(write_scene(scene), R"({
  "format": "tabula-scene/1",
  "table": {
    "pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0.0, 0.0, 0.0]},
    "size": [0.9, 1.0]
  },
  "objects": [
    {
      "id": "a",
      "shape": "box",
      "size": [0.06, 0.15, 0.06],
      "pose": {"xyz": [0.7, 0.0, 0.77], "rpy": [0.0, 0.0, 0.0]}
    }
  ],
  "robot": {
    "model": "wam",
    "base": {"xyz": [0.06, 0.0, 1.071], "rpy": [0.0, 0.0, 0.0]}
  },
  "gripper": {"preset": "default"}
}
)");
  scene.objects.clear();
  scene.planning.cost_gain = 50;
  const std::string text = write_scene(scene);
  EXPECT_NE(text.find(R"("objects": [],)"), std::string::npos) << text;
  EXPECT_NE(text.find(R"("planning": {"cost_gain": 50.0})"), std::string::npos) << text;
}

}  // namespace
}  // namespace tabula::scene
