// Tilted grasps reach farther than vertical ones (ActionModel::tilted_grasps), checked with the
// real IK (reachability::ReachabilityChecker, the WAM at the bundled scenes' base): a box just
// beyond a vertical grasp's reach, found by bisection along the line from the base, is removed
// by the loop with the extended model and left "grasp unreachable" with the paper's.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "predicates/scene_builders.hpp"
#include "tabula/clearing/clearing_loop.hpp"
#include "tabula/kinematics/robot_model.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace tabula::clearing {
namespace {

using predicates::ActionModel;
using ::testing::HasSubstr;

constexpr double kBaseX = 0.1;
/// Bisection brackets along +x from the base (metres): reachable from above at the near end
/// (0.8, checked), not at the far one; 12 halvings of 0.45 m leave about 0.1 mm.
constexpr double kNear = 0.8;
constexpr double kFar = 1.25;
constexpr int kHalvings = 12;
/// How far beyond the last vertically reachable place the box is put: beyond the bisection's
/// resolution and IK's tolerance, well within the tilted grasps' extra reach (about 10 cm).
constexpr double kBeyond = 0.02;

scene::Scene box_at(double x) {
  scene::Scene scene;
  scene.table.X_WT = geometry::pose_from_xyz_rpy({1.0, 0.0, predicates::testing::kTableTopZ},
                                                 {0, 0, 0});
  scene.table.size = {1.6, 1.0};
  scene = predicates::testing::with_wam(scene, kBaseX);
  predicates::testing::add_box(scene, "box", {0.05, 0.05, 0.1}, x, 0.0);
  return scene;
}

bool vertically_reachable(double x) {
  const scene::Scene scene = box_at(x);
  ActionModel vertical = ActionModel::extended();
  vertical.tilted_grasps = false;
  const predicates::SymbolicState state = predicates::compute_predicates(scene, vertical);
  reachability::ReachabilityChecker checker(kinematics::load_robot(scene.robot.model),
                                            scene.robot.X_WB);
  for (int g = 0; g < state.grasp_candidates(0); ++g) {
    if (checker.grasp(state, 0, g).reachable) return true;
  }
  return false;
}

ClearingResult clear(const scene::Scene& scene, const ActionModel& actions) {
  sim::KinematicExecutor executor(scene, {});
  ClearingOptions options;
  options.actions = actions;
  return run_clearing(executor, options);
}

TEST(TiltedGraspLoop, ABoxJustBeyondVerticalReachIsRemovedWithTiltedGrasps) {
  ASSERT_TRUE(vertically_reachable(kNear));
  ASSERT_FALSE(vertically_reachable(kFar));
  double near = kNear, far = kFar;
  for (int i = 0; i < kHalvings; ++i) {
    const double mid = (near + far) / 2;
    (vertically_reachable(mid) ? near : far) = mid;
  }
  const double x = far + kBeyond;
  SCOPED_TRACE("vertical reach ends at x = " + std::to_string(near) + ", box at " +
               std::to_string(x));
  ASSERT_FALSE(vertically_reachable(x));
  const scene::Scene scene = box_at(x);

  const ClearingResult extended = clear(scene, ActionModel::extended());
  EXPECT_EQ(extended.status, ClearingStatus::Cleared);
  ASSERT_EQ(extended.steps.size(), 1u);
  EXPECT_EQ(extended.steps[0].action, "grasp");
  EXPECT_TRUE(extended.final_scene.objects.empty());
  // The candidate executed is a tilted one: after every vertical candidate.
  ActionModel vertical = ActionModel::extended();
  vertical.tilted_grasps = false;
  const int verticals = predicates::compute_predicates(scene, vertical).grasp_candidates(0);
  const std::string pddl = extended.steps[0].pddl;
  ASSERT_THAT(pddl, HasSubstr("(grasp o0 g"));
  EXPECT_GT(std::stoi(pddl.substr(pddl.find(" g") + 2)), verticals) << pddl;

  const ClearingResult paper = clear(scene, ActionModel::paper());
  EXPECT_EQ(paper.status, ClearingStatus::PartiallyCleared);
  ASSERT_EQ(paper.left.size(), 1u);
  EXPECT_EQ(paper.left[0].id, "box");
  EXPECT_EQ(paper.left[0].reason, "grasp unreachable");
  EXPECT_EQ(paper.final_scene.objects.size(), 1u);
}

TEST(TiltedGraspLoop, FarBeyondEveryGraspTheExtendedModelSaysWhichCandidatesFailed) {
  const ClearingResult r = clear(box_at(kFar), ActionModel::extended());
  EXPECT_EQ(r.status, ClearingStatus::PartiallyCleared);
  ASSERT_EQ(r.left.size(), 1u);
  EXPECT_THAT(r.left[0].reason, HasSubstr("grasp unreachable in every candidate"));
}

}  // namespace
}  // namespace tabula::clearing
