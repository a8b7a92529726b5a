// Settling a scene in MuJoCo (--settle): interpenetrating objects are pushed apart, a board
// leaning on a cube stays leaning, floating objects fall; notes say what moved; nothing is left
// behind on disk.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tabula/scene/scene.hpp"
#include "tabula/sim/mujoco/settle.hpp"

namespace tabula::sim {
namespace {

using geometry::Vec3;

constexpr double kTableTop = 0.74;

scene::SceneObject box(const std::string& id, const Vec3& centre, const Vec3& size,
                       const Vec3& rpy = Vec3::Zero()) {
  scene::SceneObject o;
  o.id = id;
  o.shape.kind = scene::ShapeKind::Box;
  o.shape.size = size;
  o.X_WO = geometry::pose_from_xyz_rpy(centre, rpy);
  return o;
}

scene::Scene table_with(std::vector<scene::SceneObject> objects) {
  scene::Scene s;
  s.table.X_WT = geometry::pose_from_xyz_rpy(Vec3(0.8, 0, kTableTop), Vec3::Zero());
  s.table.size = geometry::Vec2(0.9, 1.0);
  s.objects = std::move(objects);
  return s;
}

double tilt(const geometry::Pose& X) {
  return std::acos(std::clamp(X.linear()(2, 2), -1.0, 1.0));
}

/// A 20 × 5 × 2 cm board leaning at 30° on an 8 cm cube (its underside on the cube's near top
/// edge at x = 0.56), sunk 6 mm into the cube and the table as an exported world would be.
scene::Scene leaning_board() {
  constexpr double kTheta = M_PI / 6;
  constexpr double kSink = 0.006;
  const double x0 = 0.56 - 0.08 / std::tan(kTheta);  // the board's lower edge on the table
  const Vec3 centre(x0 + 0.1 * std::cos(kTheta) - 0.01 * std::sin(kTheta), 0,
                    kTableTop + 0.1 * std::sin(kTheta) + 0.01 * std::cos(kTheta) - kSink);
  return table_with({box("cube", Vec3(0.6, 0, kTableTop + 0.04), Vec3(0.08, 0.08, 0.08)),
                     box("board", centre, Vec3(0.20, 0.05, 0.02), Vec3(0, -kTheta, 0))});
}

TEST(MujocoSettle, ABoardLeaningOnACubeComesToRestLeaning) {
  const SettleResult r = settle_scene(leaning_board());
  EXPECT_TRUE(r.at_rest);
  ASSERT_EQ(r.scene.objects.size(), 2u);
  EXPECT_EQ(r.lost, 0);
  const scene::SceneObject& cube = r.scene.objects[0];
  const scene::SceneObject& board = r.scene.objects[1];
  EXPECT_EQ(board.id, "board");
  // The cube stays upright on the table; the board still leans on it (not flat, not upright).
  EXPECT_LT(tilt(cube.X_WO), 2 * M_PI / 180);
  EXPECT_NEAR(cube.X_WO.translation().z(), kTableTop + 0.04, 0.002);
  EXPECT_GT(tilt(board.X_WO), 15 * M_PI / 180);
  EXPECT_LT(tilt(board.X_WO), 45 * M_PI / 180);
  // Out of the cube: the board's lowest point is on the table, not in it.
  EXPECT_GT(scene::solid_of(board).min_z(), kTableTop - 0.002);
  // The note names the board and how far it moved.
  bool noted = false;
  for (const std::string& note : r.scene.notes) noted |= note.rfind("board: settled ", 0) == 0;
  EXPECT_TRUE(noted) << (r.scene.notes.empty() ? "no notes" : r.scene.notes[0]);
  EXPECT_LT(r.simulated_s, 3.0);
}

TEST(MujocoSettle, InterpenetratingBoxesArePushedApartAndFloatingOnesFall) {
  // a and b overlap by 6 mm along x; c floats 1 cm above the table.
  const SettleResult r = settle_scene(table_with(
      {box("a", Vec3(0.6, 0, kTableTop + 0.025), Vec3(0.05, 0.05, 0.05)),
       box("b", Vec3(0.644, 0, kTableTop + 0.025), Vec3(0.05, 0.05, 0.05)),
       box("c", Vec3(0.8, 0.2, kTableTop + 0.035), Vec3(0.05, 0.05, 0.05))}));
  ASSERT_EQ(r.scene.objects.size(), 3u);
  const Vec3 a = r.scene.objects[0].X_WO.translation();
  const Vec3 b = r.scene.objects[1].X_WO.translation();
  const Vec3 c = r.scene.objects[2].X_WO.translation();
  EXPECT_GT(b.x() - a.x(), 0.05 - 0.001);  // apart (within the contact softness)
  EXPECT_NEAR(c.z(), kTableTop + 0.025, 0.001);  // on the table
  EXPECT_EQ(r.moved, 3);
  EXPECT_TRUE(r.at_rest);
}

TEST(MujocoSettle, ConvexObjectsRestOnTheirFacesWhereTheyAre) {
  // A 6 cm cube and a thin 6 × 6 × 0.4 cm sheet given as convex vertices, resting on the table:
  // settling leaves them there (their contact feet stay inside them).
  const auto convex = [](const std::string& id, double x, double half_height) {
    scene::SceneObject o;
    o.id = id;
    o.shape.kind = scene::ShapeKind::Convex;
    for (const double sx : {-0.03, 0.03}) {
      for (const double sy : {-0.03, 0.03}) {
        for (const double sz : {-half_height, half_height}) o.shape.vertices_O.emplace_back(sx, sy, sz);
      }
    }
    o.X_WO = geometry::pose_from_xyz_rpy(Vec3(x, 0, kTableTop + half_height), Vec3::Zero());
    return o;
  };
  const SettleResult r = settle_scene(table_with({convex("cube", 0.6, 0.03), convex("sheet", 0.8, 0.002)}));
  ASSERT_EQ(r.scene.objects.size(), 2u);
  EXPECT_NEAR(r.scene.objects[0].X_WO.translation().z(), kTableTop + 0.03, 0.0005);
  EXPECT_NEAR(r.scene.objects[1].X_WO.translation().z(), kTableTop + 0.002, 0.0005);
  EXPECT_LT(tilt(r.scene.objects[0].X_WO), 0.01);
  EXPECT_LT(tilt(r.scene.objects[1].X_WO), 0.01);
  EXPECT_EQ(r.moved, 0) << (r.scene.notes.empty() ? "" : r.scene.notes[0]);
}

}  // namespace
}  // namespace tabula::sim
