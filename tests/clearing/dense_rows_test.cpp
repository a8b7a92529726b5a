// Dense clutter not made by `generate` (issue 8).
// - A row of boxes packed touching face to face, narrow sides together, in the robot's reach:
//   every grasp is blocked by the neighbours; the extended model clears the row.
// - Pulls that make room (ActionModel::pulls): a cluster of four objects a few centimetres apart
//   (from the generated table of seed 123, 10 objects, as it was when the extended model without
//   pulls gave up) where every push aside needs room behind the pushed object that a neighbour
//   takes. A pull (the closed gripper on an object's top drags it towards the robot) needs none:
//   with pulls the cluster is cleared, without them (and with the paper's model) it is not.
//   That is in a world where pulls slide (pull_height_ratio infinite, as the kinematic executor
//   moves objects): box7 is 14.8 cm high on a 6.7 cm base along the pull, and a real drag
//   (MuJoCo) tips it onto its side, 11.4 cm wide, ungraspable; so with pulls along the
//   direction nearest to the robot only, the model does not offer that pull and leaves the
//   cluster (tests/predicates/pull_tipping_test.cpp). The default tries pulls along every
//   direction towards the robot (PullDirections::Towards), and one beside it clears it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>

#include "predicates/dense_scenes.hpp"
#include "tabula/clearing/clearing_loop.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace tabula::clearing {
namespace {

using predicates::ActionModel;
using ::testing::HasSubstr;
using ::testing::StartsWith;

using predicates::testing::kRowBoxes;
using predicates::testing::seed123_cluster;
using predicates::testing::touching_row;

ClearingResult clear(const scene::Scene& scene, const ActionModel& actions) {
  sim::KinematicExecutor executor(scene, {});
  ClearingOptions options;
  options.actions = actions;
  return run_clearing(executor, options);
}

ActionModel sliding_pulls() {
  ActionModel model = ActionModel::extended();
  model.pull_height_ratio = std::numeric_limits<double>::infinity();
  return model;
}

ActionModel without_pulls() {
  ActionModel model = ActionModel::extended();
  model.pulls = false;
  return model;
}

TEST(DenseRows, EveryBoxOfTheRowIsGraspBlockedInEveryCandidate) {
  const predicates::SymbolicState state =
      predicates::compute_predicates(touching_row(), ActionModel::extended());
  for (int o = 0; o < kRowBoxes; ++o) {
    for (int g = 0; g < state.grasp_candidates(o); ++g) {
      EXPECT_FALSE(state.grasp_candidate(o, g).blockers.empty()) << state.objects[o].id << " g" << g;
    }
  }
}

TEST(DenseRows, TheExtendedModelClearsTheRow) {
  const ClearingResult r = clear(touching_row(), ActionModel::extended());
  EXPECT_EQ(r.status, ClearingStatus::Cleared);
  EXPECT_TRUE(r.left.empty());
  EXPECT_GE(r.steps.size(), static_cast<std::size_t>(kRowBoxes));
}

TEST(Pull, TheClusterIsClearedWithPullsAndLeftWithout) {
  const ClearingResult with = clear(seed123_cluster(), sliding_pulls());
  EXPECT_EQ(with.status, ClearingStatus::Cleared);
  EXPECT_TRUE(with.left.empty());
  // Some step moves an object aside (push_aside is the PDDL action of a pull too).
  EXPECT_TRUE(std::any_of(with.steps.begin(), with.steps.end(), [](const StepRecord& s) {
    return s.pddl.rfind("(push_aside ", 0) == 0;
  }));
  const ClearingResult without = clear(seed123_cluster(), without_pulls());
  EXPECT_EQ(without.status, ClearingStatus::PartiallyCleared);
  EXPECT_EQ(without.left.size(), 4u);
  EXPECT_THAT(without.left[0].reason, HasSubstr("blocked by"));
  EXPECT_EQ(clear(seed123_cluster(), ActionModel::paper()).left.size(), 4u);
  // Pulls along the nearest direction only: the one pull that clears it would tip box7 into an
  // ungraspable pose. The default also tries the directions beside it, and clears the cluster.
  ActionModel nearest = ActionModel::extended();
  nearest.pull_directions = predicates::PullDirections::Nearest;
  EXPECT_EQ(clear(seed123_cluster(), nearest).left.size(), 4u);
  const ClearingResult by_default = clear(seed123_cluster(), ActionModel::extended());
  EXPECT_EQ(by_default.status, ClearingStatus::Cleared);
  EXPECT_TRUE(by_default.left.empty());
}

TEST(Pull, APullGoesTowardsTheRobotWithTheGripperOnTheTopAndFreesANeighbour) {
  EXPECT_FALSE(ActionModel::paper().pulls);
  EXPECT_TRUE(ActionModel::extended().pulls);
  const scene::Scene scene = seed123_cluster();
  const predicates::SymbolicState state = predicates::compute_predicates(scene, sliding_pulls());
  const geometry::Vec3 p_WB = scene.robot.X_WB.translation();
  int pulls = 0;
  for (const predicates::AsidePush& aside : state.aside_pushes) {
    if (!aside.pull) continue;
    ++pulls;
    const predicates::ObjectModel& o = state.objects[aside.object];
    // Towards the robot base, with the fingertips on the object's top face.
    const geometry::Vec3 start = aside.push.X_WG_start.translation();
    EXPECT_GT(aside.push.direction_W.dot(p_WB - start), 0) << o.id;
    EXPECT_NEAR(start.z(), o.top_z, 1e-9) << o.id;
    EXPECT_TRUE(aside.push.offered);
    EXPECT_TRUE(aside.push.blockers.empty());
    EXPECT_GT(aside.push.length, 0);
    EXPECT_GE(aside.push.cost, 1);
    // It frees a neighbour's candidate that the object blocks now.
    const std::vector<int>& blockers =
        state.grasp_candidate(aside.neighbour, aside.candidate).blockers;
    EXPECT_TRUE(std::binary_search(blockers.begin(), blockers.end(), aside.object)) << o.id;
  }
  EXPECT_GT(pulls, 0);
  for (const predicates::AsidePush& aside :
       predicates::compute_predicates(scene, without_pulls()).aside_pushes) {
    EXPECT_FALSE(aside.pull);
  }
}

TEST(FartherRoomPushes, TheyAreOffByDefaultAndNeverShorter) {
  EXPECT_FALSE(ActionModel::paper().farther_room_pushes);
  EXPECT_FALSE(ActionModel::extended().farther_room_pushes);
  // Every push aside offered without the rule is offered with it, with the same length (the
  // rule only goes on where the least length was refused), and some more are offered.
  const scene::Scene scene = seed123_cluster();
  const ActionModel strict = ActionModel::extended();
  ActionModel farther = strict;
  farther.farther_room_pushes = true;
  const auto with = predicates::compute_predicates(scene, farther).aside_pushes;
  const auto without = predicates::compute_predicates(scene, strict).aside_pushes;
  EXPECT_GE(with.size(), without.size());
  for (const predicates::AsidePush& a : without) {
    const auto same = std::find_if(with.begin(), with.end(), [&](const predicates::AsidePush& b) {
      return b.object == a.object && b.direction == a.direction && b.neighbour == a.neighbour &&
             b.candidate == a.candidate;
    });
    ASSERT_NE(same, with.end());
    if (same->pull == a.pull) {
      EXPECT_DOUBLE_EQ(same->push.length, a.push.length);
    }
  }
}

}  // namespace
}  // namespace tabula::clearing
