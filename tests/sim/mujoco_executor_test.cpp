// The MuJoCo executor: the simulation is physical, not scripted. A box pushed 0.1 m ends near
// the prediction; a grasp puts a free box in the bin; a push into a neighbour moves the
// neighbour; objects pushed over the edge are lost; no file is left behind.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "tabula/scene/scene.hpp"
#include "tabula/sim/executor_factory.hpp"
#include "tabula/sim/mujoco/mujoco_executor.hpp"

namespace tabula::sim {
namespace {

using geometry::Vec3;

constexpr double kTableTop = 0.74;
/// A push's end is within this of the prediction (m and rad): the loop's own rule for an
/// outcome that differs from the plan (1 cm, 5°).
constexpr double kPushTolerance = 0.01;
constexpr double kTurnTolerance = 5 * M_PI / 180;

scene::SceneObject box(const std::string& id, double x, double y, const Vec3& size) {
  scene::SceneObject o;
  o.id = id;
  o.shape.kind = scene::ShapeKind::Box;
  o.shape.size = size;
  o.X_WO = geometry::pose_from_xyz_rpy(Vec3(x, y, kTableTop + size.z() / 2), Vec3::Zero());
  return o;
}

/// The bundled scenes' table: 0.9 × 1.0 centred at (0.8, 0), top at 0.74.
scene::Scene table_with(std::vector<scene::SceneObject> objects) {
  scene::Scene s;
  s.table.X_WT = geometry::pose_from_xyz_rpy(Vec3(0.8, 0, kTableTop), Vec3::Zero());
  s.table.size = geometry::Vec2(0.9, 1.0);
  s.objects = std::move(objects);
  return s;
}

ActionCommand push(const std::string& id, const Vec3& d, double length) {
  ActionCommand c;
  c.kind = ActionKind::Push;
  c.object_id = id;
  c.push_direction_W = d;
  c.push_length = length;
  return c;
}

const ObjectOutcome* outcome_of(const ExecutionOutcome& outcome, const std::string& id) {
  for (const ObjectOutcome& o : outcome.objects) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

TEST(MujocoExecutor, ABoxPushedTenCentimetresEndsNearThePrediction) {
  MujocoExecutor executor(table_with({box("a", 0.7, 0.0, Vec3(0.10, 0.05, 0.06))}));
  const Vec3 start = executor.observe().objects.at(0).X_WO.translation();
  const ExecutionOutcome outcome = executor.execute(push("a", Vec3(0, 1, 0), 0.1));
  EXPECT_TRUE(outcome.changed);
  const scene::Scene after = executor.observe();
  ASSERT_EQ(after.objects.size(), 1u);
  const geometry::Pose& X = after.objects[0].X_WO;
  const Vec3 planned = start + Vec3(0, 0.1, 0);
  EXPECT_LT((X.translation() - planned).norm(), kPushTolerance) << X.translation().transpose();
  EXPECT_LT(Eigen::AngleAxisd(X.linear()).angle(), kTurnTolerance);
  EXPECT_GT(X.translation().z(), kTableTop);  // still on the table
  const ObjectOutcome* a = outcome_of(outcome, "a");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->result, ObjectResult::Moved);
  EXPECT_NEAR(a->moved, 0.1, kPushTolerance);
  EXPECT_GT(outcome.simulated_s, 2.0);  // 0.13 m at a few cm/s takes seconds
}

TEST(MujocoExecutor, AGraspOfAFreeBoxPutsItInTheBin) {
  MujocoExecutor executor(table_with({box("a", 0.7, 0.0, Vec3(0.10, 0.05, 0.06)),
                                      box("b", 0.7, 0.25, Vec3(0.05, 0.05, 0.05))}));
  ActionCommand grasp;
  grasp.object_id = "a";
  const ExecutionOutcome outcome = executor.execute(grasp);
  EXPECT_TRUE(outcome.changed);
  const ObjectOutcome* a = outcome_of(outcome, "a");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->result, ObjectResult::Removed) << to_string(a->result);
  EXPECT_EQ(outcome_of(outcome, "b"), nullptr);  // b was not touched
  const scene::Scene after = executor.observe();
  ASSERT_EQ(after.objects.size(), 1u);
  EXPECT_EQ(after.objects[0].id, "b");
  EXPECT_TRUE(executor.fell_off().empty());
  EXPECT_THROW(executor.execute(grasp), std::invalid_argument);  // a is gone
}

TEST(MujocoExecutor, ASmallCylinderOnABoxIsGraspedIntoTheBin) {
  // simple5_1's 5 × 2 cm cylinder (radius 0.02, height 0.05) resting on a 5 cm cube.
  scene::SceneObject can;
  can.id = "can";
  can.shape.kind = scene::ShapeKind::Cylinder;
  can.shape.radius = 0.02;
  can.shape.height = 0.05;
  can.X_WO = geometry::pose_from_xyz_rpy(Vec3(0.62, 0.07, kTableTop + 0.05 + 0.025), Vec3::Zero());
  MujocoExecutor executor(table_with({box("cube", 0.62, 0.07, Vec3(0.05, 0.05, 0.05)), can}));
  ActionCommand grasp;
  grasp.object_id = "can";
  const ExecutionOutcome outcome = executor.execute(grasp);
  const ObjectOutcome* c = outcome_of(outcome, "can");
  ASSERT_NE(c, nullptr);
  const Bin& bin = executor.world().bin();
  EXPECT_EQ(c->result, ObjectResult::Removed)
      << to_string(c->result) << " at " << executor.world().object_pose(1).translation().transpose()
      << ", bin at " << bin.X_WB.translation().transpose();
  EXPECT_EQ(outcome_of(outcome, "cube"), nullptr);  // the cube under it stays
}

TEST(MujocoExecutor, APushIntoANeighbourMovesTheNeighbour) {
  // b stands 5 mm in front of a along the push (+y): a push of a by 0.1 m drags b along.
  MujocoExecutor executor(table_with({box("a", 0.7, 0.0, Vec3(0.10, 0.05, 0.06)),
                                      box("b", 0.7, 0.055, Vec3(0.10, 0.05, 0.06))}));
  const Vec3 b_start = executor.observe().objects.at(1).X_WO.translation();
  const ExecutionOutcome outcome = executor.execute(push("a", Vec3(0, 1, 0), 0.1));
  const ObjectOutcome* b = outcome_of(outcome, "b");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->result, ObjectResult::Moved);
  const Vec3 b_end = executor.observe().objects.at(1).X_WO.translation();
  EXPECT_GT(b_end.y() - b_start.y(), 0.05);  // at least half the push
}

TEST(MujocoExecutor, AnObjectPushedOverTheEdgeIsLost) {
  // a 2 cm from the table's +y edge (y = 0.5), pushed 0.15 m towards it.
  MujocoExecutor executor(table_with({box("a", 0.7, 0.455, Vec3(0.10, 0.05, 0.06))}));
  const ExecutionOutcome outcome = executor.execute(push("a", Vec3(0, 1, 0), 0.15));
  const ObjectOutcome* a = outcome_of(outcome, "a");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->result, ObjectResult::FellOff);
  EXPECT_TRUE(executor.observe().objects.empty());
  ASSERT_EQ(executor.fell_off().size(), 1u);
  EXPECT_EQ(executor.fell_off()[0], "a");
}

TEST(MujocoExecutor, TheFactoryMakesBothExecutorsByName) {
  const scene::Scene s = table_with({box("a", 0.7, 0.0, Vec3(0.05, 0.05, 0.05))});
  EXPECT_EQ(make_executor("kinematic", s)->name(), "kinematic");
  EXPECT_EQ(make_executor("mujoco", s)->name(), "mujoco");
  try {
    make_executor("bullet", s);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown executor 'bullet' (known: kinematic, mujoco)");
  }
}

TEST(MujocoExecutor, NoFileIsLeftBehind) {
  const auto before = std::distance(std::filesystem::directory_iterator("."),
                                    std::filesystem::directory_iterator());
  MujocoExecutor executor(table_with({box("a", 0.7, 0.0, Vec3(0.05, 0.05, 0.05))}));
  executor.execute(push("a", Vec3(1, 0, 0), 0.05));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator("."),
                          std::filesystem::directory_iterator()),
            before);
  EXPECT_FALSE(std::filesystem::exists("MUJOCO_LOG.TXT"));
}

}  // namespace
}  // namespace tabula::sim
