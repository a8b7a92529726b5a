// Pulls until graspable (ActionModel::graspable_pulls, issue 8): the paper's pull — the closed
// gripper on an object's top drags it towards the robot until it is graspable — offered as the
// push along the direction nearest to the robot base where it meets fewer objects.
// - Two rows of three boxes packed touching (2 × 3, the rows one behind the other as seen from
//   the robot): every grasp candidate of every box is blocked by two or three neighbours, and a
//   push needs room behind the box that a neighbour takes. A push or pull aside deletes one block
//   fact and the moved box keeps its own blockers, so without pulls until graspable (and with
//   pulls aside along the direction nearest to the robot only) the rows are left; with them a
//   front box is dragged out of the rows and grasped, and so on. Pulls aside along every
//   direction towards the robot (the default) can clear the rows without them, but their search
//   there runs to the decision budget (the sanitizer build ran out of time even greedily), so no
//   test relies on it.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "predicates/scene_builders.hpp"
#include "tabula/clearing/clearing_loop.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace tabula::clearing {
namespace {

using predicates::ActionModel;

// The boxes: 9 cm along x (towards the robot), 6 cm along y (they fit the gripper across y),
// 8 cm high, touching along x and y.
constexpr double kAlongX = 0.09;
constexpr double kAlongY = 0.06;
constexpr double kHeight = 0.08;
constexpr int kRows = 2;
constexpr int kPerRow = 3;
constexpr double kFrontRowX = 0.50;  // world x of the row nearer the robot (metres)

scene::Scene touching_rows() {
  scene::Scene scene = predicates::testing::with_wam(predicates::testing::empty_table());
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kPerRow; ++c) {
      predicates::testing::add_box(scene, "r" + std::to_string(r) + "c" + std::to_string(c),
                                   {kAlongX, kAlongY, kHeight}, kFrontRowX + r * kAlongX,
                                   (c - (kPerRow - 1) / 2.0) * kAlongY);
    }
  }
  return scene;
}

ClearingResult clear(const scene::Scene& scene, const ActionModel& actions) {
  sim::KinematicExecutor executor(scene, {});
  ClearingOptions options;
  options.actions = actions;
  return run_clearing(executor, options);
}

ActionModel without_graspable_pulls() {
  ActionModel model = ActionModel::extended();
  model.graspable_pulls = false;
  return model;
}

TEST(GraspablePull, OnInTheExtendedModelOffInThePapers) {
  EXPECT_TRUE(ActionModel::extended().graspable_pulls);
  EXPECT_FALSE(ActionModel::paper().graspable_pulls);
}

TEST(GraspablePull, TheTouchingRowsAreClearedWithPullsUntilGraspableAndLeftWithout) {
  const scene::Scene scene = touching_rows();
  // Pulls aside along the direction nearest to the robot only, so that the pulls until
  // graspable are what makes the difference (the default's pulls aside clear the rows alone).
  ActionModel nearest = ActionModel::extended();
  nearest.pull_directions = predicates::PullDirections::Nearest;
  const ClearingResult with = clear(scene, nearest);
  EXPECT_EQ(with.status, ClearingStatus::Cleared);
  EXPECT_TRUE(with.left.empty());
  // Some step is a pull until graspable: a push in the PDDL, executed as a pull.
  EXPECT_TRUE(std::any_of(with.steps.begin(), with.steps.end(), [](const StepRecord& s) {
    return s.pddl.rfind("(push ", 0) == 0 && s.pull;
  }));
  ActionModel neither = without_graspable_pulls();
  neither.pull_directions = predicates::PullDirections::Nearest;
  const ClearingResult without = clear(scene, neither);
  EXPECT_EQ(without.status, ClearingStatus::PartiallyCleared);
  EXPECT_FALSE(without.left.empty());
}

// room_push_test.cpp's pair (7 × 12 cm boxes touching along their long faces, on a 30 cm
// table): with pulls until graspable a pull (a push in the PDDL) frees it, then two grasps.
TEST(GraspablePull, TheTouchingPairIsClearedByAPull) {
  scene::Scene scene = predicates::testing::with_wam(predicates::testing::empty_table());
  scene.table.size = {0.9, 0.30};
  predicates::testing::add_box(scene, "a", {0.07, 0.12, 0.06}, 0.55, 0.0);
  predicates::testing::add_box(scene, "b", {0.07, 0.12, 0.06}, 0.62, 0.0);
  const ClearingResult r = clear(scene, ActionModel::extended());
  EXPECT_EQ(r.status, ClearingStatus::Cleared);
  ASSERT_EQ(r.steps.size(), 3u);
  EXPECT_EQ(r.steps[0].pddl.rfind("(push o", 0), 0u) << r.steps[0].pddl;
  EXPECT_EQ(r.steps[1].action, "grasp");
  EXPECT_EQ(r.steps[2].action, "grasp");
}

TEST(GraspablePull, AFrontBoxIsPulledTowardsTheRobotAndIsThenIsolated) {
  const scene::Scene scene = touching_rows();
  const predicates::SymbolicState with =
      predicates::compute_predicates(scene, ActionModel::extended());
  const predicates::SymbolicState without =
      predicates::compute_predicates(scene, without_graspable_pulls());
  const geometry::Vec3 p_WB = scene.robot.X_WB.translation();
  int pulls = 0;
  for (int o = 0; o < static_cast<int>(with.objects.size()); ++o) {
    for (int k = 0; k < with.push_directions(); ++k) {
      const predicates::PushOption& pull = with.pushes[o][k];
      const predicates::PushOption& push = without.pushes[o][k];
      if (!pull.pull) {
        EXPECT_EQ(pull.offered, push.offered) << o << " dir" << k + 1;
        EXPECT_EQ(pull.blockers, push.blockers) << o << " dir" << k + 1;
        continue;
      }
      ++pulls;
      const std::string& id = with.objects[o].id;
      // Towards the robot base, the fingertips on the box's top face, meeting fewer objects
      // than the push it replaces (the push needs room behind the box, where a neighbour is).
      const geometry::Vec3 start = pull.X_WG_start.translation();
      EXPECT_GT(pull.direction_W.dot(p_WB - start), 0) << id;
      EXPECT_NEAR(start.z(), with.objects[o].top_z, 1e-9) << id;
      ASSERT_TRUE(pull.offered) << id;
      EXPECT_TRUE(!push.offered || pull.blockers.size() < push.blockers.size()) << id;
      if (!pull.blockers.empty()) continue;
      // Moved by its length, the box is graspable by its first candidate with no blocker, and
      // blocks no other box's first candidate: every block fact the push action deletes is
      // false there.
      scene::Scene moved = scene;
      geometry::Pose& X_WO = moved.objects[static_cast<std::size_t>(o)].X_WO;
      X_WO.translation() += pull.length * pull.direction_W;
      const predicates::SymbolicState after =
          predicates::compute_predicates(moved, ActionModel::extended());
      EXPECT_TRUE(after.grasps[o].graspable) << id;
      EXPECT_TRUE(after.grasps[o].blockers.empty()) << id;
      for (int n = 0; n < static_cast<int>(after.objects.size()); ++n) {
        const std::vector<int>& b = after.grasps[n].blockers;
        EXPECT_FALSE(std::binary_search(b.begin(), b.end(), o)) << id << " blocks " << n;
      }
    }
  }
  EXPECT_GT(pulls, 0);
}

}  // namespace
}  // namespace tabula::clearing
