// The kinematic executor: grasps remove, pushes slide by the commanded length (exactly without
// noise), stop against a neighbour, fall off the table edge, and noise is seeded.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "support/sim_scenes.hpp"
#include "tabula/scene/scene.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace tabula::sim {
namespace {

using geometry::Vec3;

constexpr double kTableTop = test::kSimTableTop;
constexpr double kCube = test::kSimCube;
scene::Scene two_cubes() { return test::sim_two_cubes(); }  // a at (0.5, 0), b at (0.7, 0)

ActionCommand push(const std::string& id, const Vec3& d, double length) {
  ActionCommand c;
  c.kind = ActionKind::Push;
  c.object_id = id;
  c.push_direction_W = d;
  c.push_length = length;
  return c;
}

TEST(KinematicExecutor, GraspRemovesTheObject) {
  KinematicExecutor executor(two_cubes());
  ActionCommand grasp;
  grasp.object_id = "a";
  const ExecutionOutcome outcome = executor.execute(grasp);
  EXPECT_TRUE(outcome.changed);
  EXPECT_TRUE(outcome.events.empty());
  const scene::Scene after = executor.observe();
  ASSERT_EQ(after.objects.size(), 1u);
  EXPECT_EQ(after.objects[0].id, "b");
}

TEST(KinematicExecutor, PushWithoutNoiseMovesExactlyTheLength) {
  KinematicExecutor executor(two_cubes());
  const ExecutionOutcome outcome = executor.execute(push("a", Vec3(0, 1, 0), 0.1));
  EXPECT_TRUE(outcome.changed);
  EXPECT_TRUE(outcome.events.empty());
  const scene::Scene after = executor.observe();
  EXPECT_EQ(after.objects[0].X_WO.translation(), Vec3(0.5, 0.1, kTableTop + kCube / 2));
  EXPECT_TRUE(after.objects[0].X_WO.linear().isIdentity(0));
  EXPECT_EQ(after.objects[1].X_WO.translation(), Vec3(0.7, 0, kTableTop + kCube / 2));
}

TEST(KinematicExecutor, PushStopsAgainstANeighbour) {
  KinematicExecutor executor(two_cubes());
  // a's face at x = 0.525, b's at 0.675: 0.15 free, then contact (2 mm tolerance of overlap).
  const ExecutionOutcome outcome = executor.execute(push("a", Vec3(1, 0, 0), 0.3));
  EXPECT_TRUE(outcome.changed);
  ASSERT_EQ(outcome.events.size(), 1u);
  EXPECT_EQ(outcome.events[0], "a stopped 0.148 m short against b");
  const double x = executor.observe().objects[0].X_WO.translation().x();
  EXPECT_NEAR(x, 0.5 + 0.15 + 0.002, 1e-5);
}

TEST(KinematicExecutor, PushOverTheEdgeFallsOff) {
  KinematicExecutor executor(two_cubes());
  const ExecutionOutcome outcome = executor.execute(push("a", Vec3(0, -1, 0), 0.6));
  EXPECT_TRUE(outcome.changed);
  ASSERT_EQ(outcome.events.size(), 1u);
  EXPECT_EQ(outcome.events[0], "a fell off the table");
  ASSERT_EQ(executor.observe().objects.size(), 1u);
}

TEST(KinematicExecutor, ZeroLengthPushChangesNothing) {
  KinematicExecutor executor(two_cubes());
  EXPECT_FALSE(executor.execute(push("a", Vec3(0, 1, 0), 0.0)).changed);
}

TEST(KinematicExecutor, NoiseIsSeededAndChangesTheOutcome) {
  KinematicOptions noisy;
  noisy.push_noise = 0.2;
  noisy.seed = 7;
  KinematicExecutor first(two_cubes(), noisy);
  KinematicExecutor second(two_cubes(), noisy);
  first.execute(push("a", Vec3(0, 1, 0), 0.1));
  second.execute(push("a", Vec3(0, 1, 0), 0.1));
  const geometry::Pose X1 = first.observe().objects[0].X_WO;
  const geometry::Pose X2 = second.observe().objects[0].X_WO;
  EXPECT_EQ(X1.matrix(), X2.matrix());  // same seed, same outcome, bit for bit
  EXPECT_NE(X1.translation().y(), 0.1);  // the distance is perturbed
  EXPECT_FALSE(X1.linear().isIdentity(1e-9));  // and the object turned
  EXPECT_DOUBLE_EQ(X1.translation().x(), 0.5);  // along the push direction only

  noisy.seed = 8;
  KinematicExecutor other(two_cubes(), noisy);
  other.execute(push("a", Vec3(0, 1, 0), 0.1));
  EXPECT_NE(other.observe().objects[0].X_WO.translation().y(), X1.translation().y());
}

TEST(KinematicExecutor, UnknownObjectIsAnError) {
  KinematicExecutor executor(two_cubes());
  ActionCommand grasp;
  grasp.object_id = "nope";
  try {
    executor.execute(grasp);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "no object 'nope' in the world");
  }
}

}  // namespace
}  // namespace tabula::sim
