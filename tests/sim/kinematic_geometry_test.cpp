// Actions given by their geometry (ActionCommand::by_geometry, sim/action_target.hpp): the
// kinematic executor acts on whatever is at the gripper's poses, whatever the command's id.
#include <gtest/gtest.h>

#include "support/sim_scenes.hpp"
#include "tabula/scene/scene.hpp"
#include "tabula/sim/action_target.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace tabula::sim {
namespace {

using geometry::Vec3;

constexpr double kTableTop = test::kSimTableTop;
constexpr double kCube = test::kSimCube;
scene::Scene two_cubes() { return test::sim_two_cubes(); }  // a at (0.5, 0), b at (0.7, 0)

/// A grasp (gripper pointing down) with its fingertip centre at (x, y, z).
ActionCommand grasp_at(double x, double y, double z) {
  ActionCommand c;
  c.object_id = "obj9";  // perception's id: means nothing to the world
  c.by_geometry = true;
  c.X_WG_grasp = geometry::pose_from_xyz_rpy(Vec3(x, y, z), Vec3(3.14159265358979, 0, 0));
  return c;
}

TEST(KinematicGeometry, AGraspTakesTheObjectAtTheGripper) {
  KinematicExecutor executor(two_cubes());
  const ExecutionOutcome outcome = executor.execute(grasp_at(0.705, 0.004, kTableTop + 0.02));
  EXPECT_TRUE(outcome.changed);
  ASSERT_EQ(outcome.objects.size(), 1u);
  EXPECT_EQ(outcome.objects[0].id, "b");
  EXPECT_EQ(outcome.objects[0].result, ObjectResult::Removed);
  const scene::Scene after = executor.observe();
  ASSERT_EQ(after.objects.size(), 1u);
  EXPECT_EQ(after.objects[0].id, "a");
}

TEST(KinematicGeometry, AGraspWhereNothingIsChangesNothing) {
  KinematicExecutor executor(two_cubes());
  const ExecutionOutcome outcome = executor.execute(grasp_at(0.6, 0.0, kTableTop + 0.02));
  EXPECT_FALSE(outcome.changed);
  ASSERT_EQ(outcome.events.size(), 1u);
  EXPECT_EQ(outcome.events[0], "the grasp of obj9 closed on nothing");
  EXPECT_EQ(executor.observe().objects.size(), 2u);
}

TEST(KinematicGeometry, APushMovesTheObjectItMeetsByTheTravelLeftAfterContact) {
  KinematicExecutor executor(two_cubes());
  ActionCommand c;
  c.kind = ActionKind::Push;
  c.object_id = "obj9";
  c.by_geometry = true;
  c.push_direction_W = Vec3(0, 1, 0);
  // The closed gripper (G x along the push) 0.1 m behind a's centre, fingertips 1.5 cm above
  // the table: its box is 0.09 long along the push (closed_opening + 2 finger widths), so its
  // front face is 0.055 behind a's centre, 0.03 from a's back face.
  c.X_WG_push_start = geometry::pose_from_xyz_rpy(Vec3(0.5, -0.1, kTableTop + 0.015),
                                                  Vec3(3.14159265358979, 0, 1.5707963267949));
  c.push_travel = 0.15;
  const PushContact contact = push_contact(executor.observe(), c);
  ASSERT_EQ(contact.object, 0);
  const scene::Scene before = executor.observe();
  const ExecutionOutcome outcome = executor.execute(c);
  EXPECT_TRUE(outcome.changed);
  const scene::Scene after = executor.observe();
  const double moved = after.objects[0].X_WO.translation().y() - before.objects[0].X_WO.translation().y();
  EXPECT_NEAR(moved, c.push_travel - contact.before_m, 1e-9);
  // Contact once the overlap passes the contact tolerance (2 mm).
  EXPECT_NEAR(contact.before_m, 0.03 + 0.002, 1e-5);
  EXPECT_EQ(after.objects[1].X_WO.translation(), before.objects[1].X_WO.translation());
}

TEST(KinematicGeometry, APullDragsTheObjectUnderTheGripperByItsLength) {
  KinematicExecutor executor(two_cubes());
  ActionCommand c;
  c.kind = ActionKind::Push;
  c.pull = true;
  c.object_id = "obj9";
  c.by_geometry = true;
  c.push_direction_W = Vec3(-1, 0, 0);  // towards a robot at x < 0
  c.push_length = 0.04;
  c.push_travel = 0.04;
  // The closed gripper's fingertips on b's top, 1 cm off its centre.
  c.X_WG_push_start = geometry::pose_from_xyz_rpy(Vec3(0.71, 0.0, kTableTop + kCube),
                                                  Vec3(3.14159265358979, 0, 0));
  const scene::Scene before = executor.observe();
  const ExecutionOutcome outcome = executor.execute(c);
  EXPECT_TRUE(outcome.changed);
  const scene::Scene after = executor.observe();
  EXPECT_NEAR(after.objects[1].X_WO.translation().x(), 0.7 - 0.04, 1e-12);
  EXPECT_EQ(after.objects[0].X_WO.translation(), before.objects[0].X_WO.translation());
  // Where nothing is under the gripper, nothing moves.
  c.X_WG_push_start.translation().x() = 0.6;
  const ExecutionOutcome none = executor.execute(c);
  EXPECT_FALSE(none.changed);
  ASSERT_EQ(none.events.size(), 1u);
  EXPECT_EQ(none.events[0], "the pull of obj9 met nothing");
}

TEST(KinematicGeometry, AnIdCommandIgnoresTheGeometryFields) {
  KinematicExecutor executor(two_cubes());
  ActionCommand c;
  c.object_id = "a";
  c.X_WG_grasp = grasp_at(0.7, 0.0, kTableTop + 0.02).X_WG_grasp;  // at b: ignored by id
  EXPECT_TRUE(executor.execute(c).changed);
  const scene::Scene after = executor.observe();
  ASSERT_EQ(after.objects.size(), 1u);
  EXPECT_EQ(after.objects[0].id, "b");
}

}  // namespace
}  // namespace tabula::sim
