#include "tabula/predicates/grasp.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "predicates/scene_builders.hpp"
#include "tabula/predicates/gripper.hpp"
#include "tabula/predicates/object_model.hpp"
#include "tabula/predicates/predicates.hpp"

namespace tabula::predicates {
namespace {

using geometry::Vec3;
using testing::add_box;
using ::testing::ElementsAre;
using testing::empty_table;
using ::testing::IsEmpty;
using testing::kTableTopZ;

constexpr double kTight = 1e-9;

GraspOption grasp_of_object(const scene::Scene& scene, int i) {
  return grasp_of(make_object_model(scene.objects[i]), scene.gripper, scene.planning);
}

TEST(GraspPose, FromAboveAcrossTheNarrowSide) {
  scene::Scene scene = empty_table();
  add_box(scene, "rect", {0.15, 0.06, 0.06}, 0.8, 0.05);
  const GraspOption grasp = grasp_of_object(scene, 0);
  EXPECT_TRUE(grasp.graspable);
  EXPECT_EQ(grasp.reason, "");
  EXPECT_NEAR(grasp.width, 0.06, kTight);
  EXPECT_NEAR((grasp.X_WG.translation() - Vec3(0.8, 0.05, kTableTopZ + 0.06 - 0.0225)).norm(), 0,
              kTight);
  EXPECT_NEAR((grasp.X_WG.linear().col(0) - Vec3::UnitY()).norm(), 0, kTight);  // across y
  EXPECT_NEAR((grasp.X_WG.linear().col(2) + Vec3::UnitZ()).norm(), 0, kTight);  // pointing down
}

TEST(GraspPose, ThinObjectIsHeldAtHalfItsHeight) {
  scene::Scene scene = empty_table();
  add_box(scene, "plate", {0.06, 0.04, 0.02}, 0.8, 0.0);
  const GraspOption grasp = grasp_of_object(scene, 0);
  EXPECT_NEAR(grasp.X_WG.translation().z(), kTableTopZ + 0.01, kTight);
  EXPECT_NEAR((grasp.X_WG.linear().col(0) - Vec3::UnitY()).norm(), 0, kTight);
  EXPECT_NEAR(grasp.width, 0.04, kTight);
}

TEST(GraspPose, WideBoxIsUngraspableWithTheNumbers) {
  scene::Scene scene = empty_table();
  add_box(scene, "wide", {0.15, 0.095, 0.05}, 0.8, 0.0);
  const GraspOption grasp = grasp_of_object(scene, 0);
  EXPECT_FALSE(grasp.graspable);
  EXPECT_NEAR(grasp.width, 0.095, kTight);
  EXPECT_EQ(grasp.reason,
            "wider than the gripper opening (0.095 m > 0.090 m: the 0.100 m opening less a 0.005 m "
            "margin per finger)");
}

TEST(GraspPose, EightCentimetreCubeFitsTheDefaultGripperOnlyNotTheOriginal) {
  scene::Scene scene = empty_table();
  add_box(scene, "cube", {0.08, 0.08, 0.08}, 0.8, 0.0, 0.197);
  EXPECT_TRUE(grasp_of_object(scene, 0).graspable);
  scene.gripper = scene::gripper_preset("original");
  EXPECT_FALSE(grasp_of_object(scene, 0).graspable);
}

// A 6 cm cube; the open default gripper's fingers reach 0.05 beyond its faces along the closing
// axis (x) and exactly to its faces along y.
TEST(GraspBlockers, NeighbourBesideTheFingersBlocksAt1CmNotAt5Cm) {
  for (const auto& [gap, blocked] : {std::pair{0.01, true}, std::pair{0.05, false}}) {
    scene::Scene scene = empty_table();
    add_box(scene, "cube", {0.06, 0.06, 0.06}, 0.8, 0.0);
    add_box(scene, "long", {0.2, 0.06, 0.06}, 0.8, 0.03 + gap + 0.03);
    const SymbolicState state = compute_predicates(scene);
    SCOPED_TRACE(gap);
    EXPECT_TRUE(state.grasps[0].graspable);
    if (blocked) {
      EXPECT_THAT(state.grasps[0].blockers, ElementsAre(1));
    } else {
      EXPECT_THAT(state.grasps[0].blockers, IsEmpty());
    }
  }
}

TEST(GraspBlockers, NeighbourAlongTheClosingAxisNeedsFingerPlusClearance) {
  // Finger outer face 0.05 beyond the cube's face, plus the 0.02 clearance: free from 0.07.
  for (const auto& [gap, blocked] : {std::pair{0.06, true}, std::pair{0.08, false}}) {
    scene::Scene scene = empty_table();
    add_box(scene, "cube", {0.06, 0.06, 0.06}, 0.8, 0.0);
    add_box(scene, "next", {0.06, 0.06, 0.06}, 0.8 + 0.03 + gap + 0.03, 0.0);
    const SymbolicState state = compute_predicates(scene);
    SCOPED_TRACE(gap);
    EXPECT_EQ(state.grasps[0].blockers.size(), blocked ? 1u : 0u);
    EXPECT_EQ(state.grasps[1].blockers.size(), blocked ? 1u : 0u);
  }
}

TEST(GraspBlockers, UngraspableBoxIsStillAnObstacle) {
  scene::Scene scene = empty_table();
  add_box(scene, "wide", {0.12, 0.12, 0.05}, 0.8, 0.0);
  add_box(scene, "cube", {0.06, 0.06, 0.06}, 0.8 + 0.06 + 0.01 + 0.03, 0.0);
  const SymbolicState state = compute_predicates(scene);
  EXPECT_FALSE(state.grasps[0].graspable);
  EXPECT_THAT(state.grasps[0].blockers, IsEmpty());
  EXPECT_EQ(state.grasps[0].reason,
            "wider than the gripper opening (0.120 m > 0.090 m: the 0.100 m opening less a 0.005 m "
            "margin per finger)");
  EXPECT_THAT(state.grasps[1].blockers, ElementsAre(0));
  // ... and pushable: away from the cube nothing is in the way.
  EXPECT_TRUE(state.pushes[0][1].offered) << state.pushes[0][1].reason;
}

TEST(GraspBlockers, StackTopIgnoresItsSupportAndBlocksTheBottom) {
  scene::Scene scene = empty_table();
  add_box(scene, "base", {0.08, 0.08, 0.04}, 0.8, 0.0);
  add_box(scene, "top", {0.05, 0.05, 0.05}, 0.8, 0.0, 0, kTableTopZ + 0.04);
  const SymbolicState state = compute_predicates(scene);
  EXPECT_THAT(state.on, ElementsAre(std::pair{1, 0}));
  EXPECT_THAT(state.grasps[1].blockers, IsEmpty());
  EXPECT_THAT(state.grasps[0].blockers, ElementsAre(1));  // the top sits in the palm
}

TEST(GraspBlockers, ThinObjectOnAWideOneIgnoresTheSupportWhileTheFingersStayAbove) {
  scene::Scene scene = empty_table();
  add_box(scene, "board", {0.2, 0.2, 0.03}, 0.8, 0.0);
  add_box(scene, "coin", {0.06, 0.06, 0.01}, 0.8, 0.0, 0, kTableTopZ + 0.03);
  const SymbolicState state = compute_predicates(scene);
  EXPECT_THAT(state.on, ElementsAre(std::pair{1, 0}));
  // The fingertips are 5 mm above the board, within the clearance: only the rule frees it.
  const GripperSolids open =
      gripper_solids(scene.gripper, state.grasps[1].X_WG, scene.gripper.opening);
  EXPECT_NEAR(geometry::distance(state.objects[0].solid, open[0]), 0.005, 1e-6);
  EXPECT_THAT(state.grasps[1].blockers, IsEmpty());
}

TEST(GraspBlockers, SupportBlocksWhenTheFingertipsGoBelowItsTop) {
  // A 3 mm plate sunk 1.8 mm into the board (within the contact tolerance): fingertips at half
  // its height are 0.3 mm below the board's top.
  scene::Scene scene = empty_table();
  add_box(scene, "board", {0.2, 0.2, 0.03}, 0.8, 0.0);
  add_box(scene, "plate", {0.06, 0.06, 0.003}, 0.8, 0.0, 0, kTableTopZ + 0.03 - 0.0018);
  const SymbolicState state = compute_predicates(scene);
  EXPECT_THAT(state.on, ElementsAre(std::pair{1, 0}));
  EXPECT_LT(state.grasps[1].X_WG.translation().z(), state.objects[0].top_z);
  EXPECT_THAT(state.grasps[1].blockers, ElementsAre(0));
}

}  // namespace
}  // namespace tabula::predicates
