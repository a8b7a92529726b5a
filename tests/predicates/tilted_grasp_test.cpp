// Tilted grasp candidates (grasp.hpp, tilted_pose; ActionModel::tilted_grasps): each vertical
// candidate pitched by kTiltAngles about its closing axis, towards the robot base, after the
// vertical ones; not offered where the gripper would meet the table or the object's support;
// blockers computed with the gripper at the tilted pose.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "predicates/scene_builders.hpp"
#include "tabula/predicates/grasp.hpp"
#include "tabula/predicates/gripper.hpp"
#include "tabula/predicates/object_model.hpp"
#include "tabula/predicates/predicates.hpp"

namespace tabula::predicates {
namespace {

using geometry::Vec3;
using testing::add_box;
using testing::empty_table;
using testing::kTableTopZ;
using ::testing::Contains;
using ::testing::IsEmpty;

constexpr double kTight = 1e-9;

// The authors' table with the arm's base beside it, at the bundled scenes' place.
scene::Scene table_with_base() {
  scene::Scene scene = empty_table();
  scene.robot.X_WB = geometry::pose_from_xyz_rpy({0.1, 0.0, 1.071}, {0, 0, 0});
  return scene;
}

bool vertical(const GraspOption& g) {
  return std::abs(g.X_WG.linear().col(2).z() + 1) < kTight;
}

// The pitch of a grasp pose: the angle between its approach G z and straight down.
double pitch(const GraspOption& g) {
  return std::acos(std::clamp(-g.X_WG.linear().col(2).z(), -1.0, 1.0));
}

TEST(TiltedGrasps, ThePapersModelAndTheSwitchOffHaveNone) {
  scene::Scene scene = table_with_base();
  add_box(scene, "box", {0.05, 0.05, 0.1}, 0.9, 0.0);
  const SymbolicState paper = compute_predicates(scene, ActionModel::paper());
  EXPECT_FALSE(ActionModel::paper().tilted_grasps);
  EXPECT_EQ(paper.grasp_candidates(0), 1);
  ActionModel off = ActionModel::extended();
  off.tilted_grasps = false;
  const SymbolicState vertical_only = compute_predicates(scene, off);
  for (int g = 0; g < vertical_only.grasp_candidates(0); ++g) {
    EXPECT_TRUE(vertical(vertical_only.grasp_candidate(0, g))) << g;
  }
  const SymbolicState tilted = compute_predicates(scene, ActionModel::extended());
  EXPECT_TRUE(ActionModel::extended().tilted_grasps);
  EXPECT_GT(tilted.grasp_candidates(0), vertical_only.grasp_candidates(0));
}

TEST(TiltedGrasps, ComeAfterTheVerticalOnesPitchedTowardsTheBase) {
  scene::Scene scene = table_with_base();
  add_box(scene, "box", {0.05, 0.05, 0.1}, 0.9, 0.0);
  ActionModel off = ActionModel::extended();
  off.tilted_grasps = false;
  const SymbolicState before = compute_predicates(scene, off);
  const SymbolicState state = compute_predicates(scene, ActionModel::extended());
  const int verticals = before.grasp_candidates(0);
  // g1 stays the paper's; the vertical candidates keep their places.
  for (int g = 0; g < verticals; ++g) {
    EXPECT_TRUE(state.grasp_candidate(0, g).X_WG.matrix() ==
                before.grasp_candidate(0, g).X_WG.matrix())
        << g;
  }
  const Vec3 p_WB = scene.robot.X_WB.translation();
  const double fingertip_z = before.grasp_candidate(0, 0).X_WG.translation().z();
  bool angles_seen[2] = {false, false};
  for (int g = verticals; g < state.grasp_candidates(0); ++g) {
    SCOPED_TRACE(g);
    const GraspOption& c = state.grasp_candidate(0, g);
    EXPECT_TRUE(c.graspable);
    EXPECT_THAT(c.blockers, IsEmpty());
    const Vec3 x = c.X_WG.linear().col(0);
    const Vec3 z = c.X_WG.linear().col(2);
    EXPECT_NEAR(x.z(), 0, kTight);  // the closing axis stays horizontal
    const Vec3 p = c.X_WG.translation();
    EXPECT_NEAR(p.z(), fingertip_z, kTight);  // grasp_fingertip_depth below the top
    const Vec3 u = Vec3(p.x() - p_WB.x(), p.y() - p_WB.y(), 0).normalized();
    EXPECT_LE(std::abs(x.dot(u)), kTiltMaxClosingAxisCosine);
    EXPECT_GT(z.dot(u), 0);  // the approach leans away from the base: the hand comes from it
    const double angle = pitch(c);
    for (int a = 0; a < 2; ++a) {
      if (std::abs(angle - kTiltAngles[a]) < kTight) angles_seen[a] = true;
    }
    EXPECT_TRUE(std::abs(angle - kTiltAngles[0]) < kTight ||
                std::abs(angle - kTiltAngles[1]) < kTight)
        << angle;
    // At one of the vertical candidates' points.
    bool at_a_vertical = false;
    for (int v = 0; v < verticals; ++v) {
      at_a_vertical = at_a_vertical ||
                      (state.grasp_candidate(0, v).X_WG.translation() - p).norm() < kTight;
    }
    EXPECT_TRUE(at_a_vertical);
  }
  EXPECT_TRUE(angles_seen[0]);
  EXPECT_TRUE(angles_seen[1]);
}

TEST(TiltedGrasps, OnlyWhereTheBaseDirectionIsAboutPerpendicularToTheClosingAxis) {
  const Vec3 p_WB(0, 0, 1);
  // Closing axis along W y, the base straight behind along −x: tilted, away from the base.
  const geometry::Pose across = pointing_down_pose(Vec3(1, 0, 0.8), Vec3::UnitY());
  const auto tilted = tilted_pose(across, p_WB, kTiltAngles[1]);
  ASSERT_TRUE(tilted.has_value());
  EXPECT_NEAR(tilted->linear().col(2).x(), std::sin(kTiltAngles[1]), kTight);
  EXPECT_NEAR(tilted->linear().col(2).z(), -std::cos(kTiltAngles[1]), kTight);
  EXPECT_TRUE(tilted->translation() == across.translation());
  // The same pose with its fingers the other way round tilts the other way about its G x, to
  // the same approach.
  const geometry::Pose flipped = pointing_down_pose(Vec3(1, 0, 0.8), -Vec3::UnitY());
  const auto tilted_flipped = tilted_pose(flipped, p_WB, kTiltAngles[1]);
  ASSERT_TRUE(tilted_flipped.has_value());
  EXPECT_NEAR((tilted_flipped->linear().col(2) - tilted->linear().col(2)).norm(), 0, kTight);
  // Closing axis along the base direction: no tilt.
  EXPECT_FALSE(tilted_pose(pointing_down_pose(Vec3(1, 0, 0.8), Vec3::UnitX()), p_WB,
                           kTiltAngles[0]));
  // 40° off perpendicular (|cos| = sin 40° > ½): none; 20° off: tilted.
  const double deg = std::numbers::pi / 180;
  EXPECT_FALSE(tilted_pose(pointing_down_pose(Vec3(1, 0, 0.8),
                                              Vec3(std::sin(40 * deg), std::cos(40 * deg), 0)),
                           p_WB, kTiltAngles[0]));
  EXPECT_TRUE(tilted_pose(pointing_down_pose(Vec3(1, 0, 0.8),
                                             Vec3(std::sin(20 * deg), std::cos(20 * deg), 0)),
                          p_WB, kTiltAngles[0]));
  // The base right above the point: no direction.
  EXPECT_FALSE(tilted_pose(across, Vec3(1, 0, 2), kTiltAngles[0]));
}

TEST(TiltedGrasps, NotOfferedWhereTheGripperWouldMeetTheTable) {
  scene::Scene scene = table_with_base();
  // 4 cm tall: fingertips 2 cm above the table; the 6 cm deep fingers pitched 22.5° reach
  // 1.15 cm lower (clear), at 45° 2.12 cm lower (below the table).
  add_box(scene, "flat", {0.05, 0.05, 0.04}, 0.9, 0.0);
  const SymbolicState state = compute_predicates(scene, ActionModel::extended());
  int tilted = 0;
  for (int g = 0; g < state.grasp_candidates(0); ++g) {
    const GraspOption& c = state.grasp_candidate(0, g);
    if (vertical(c)) continue;
    ++tilted;
    EXPECT_NEAR(pitch(c), kTiltAngles[0], kTight) << g;
    const GripperSolids solids = gripper_solids(scene.gripper, c.X_WG, scene.gripper.opening);
    for (const auto& solid : solids) {
      EXPECT_GE(solid.min_z(), kTableTopZ + scene.planning.contact_tolerance) << g;
    }
  }
  EXPECT_GT(tilted, 0);
}

TEST(TiltedGrasps, NotOfferedWhereTheGripperWouldMeetTheSupport) {
  // 3 cm tall on a box wider than the open gripper: the fingers pitched 22.5° stay 1.15 cm above their lowest point
  // at the vertical pose, clear of the support's top; at 45° they go 0.6 cm into it.
  scene::Scene scene = table_with_base();
  add_box(scene, "bottom", {0.2, 0.2, 0.1}, 0.9, 0.0);
  add_box(scene, "top", {0.05, 0.05, 0.03}, 0.9, 0.0, 0, kTableTopZ + 0.1);
  const SymbolicState state = compute_predicates(scene, ActionModel::extended());
  ASSERT_THAT(state.on, Contains(std::pair<int, int>(1, 0)));
  // The same box at the same height with nothing below it (a test of the support check alone).
  scene::Scene floating = table_with_base();
  add_box(floating, "top", {0.05, 0.05, 0.03}, 0.9, 0.0, 0, kTableTopZ + 0.1);
  const SymbolicState alone = compute_predicates(floating, ActionModel::extended());
  auto pitches = [](const SymbolicState& s, int o) {
    std::vector<double> out;
    for (int g = 0; g < s.grasp_candidates(o); ++g) {
      if (!vertical(s.grasp_candidate(o, g))) out.push_back(pitch(s.grasp_candidate(o, g)));
    }
    return out;
  };
  const std::vector<double> on_support = pitches(state, 1);
  const std::vector<double> in_the_air = pitches(alone, 0);
  ASSERT_EQ(on_support.size(), 1u);
  EXPECT_NEAR(on_support[0], kTiltAngles[0], kTight);
  ASSERT_EQ(in_the_air.size(), 2u);
  EXPECT_NEAR(in_the_air[1], kTiltAngles[1], kTight);
}

TEST(TiltedGrasps, BlockersAreThoseOfTheGripperAtTheTiltedPose) {
  scene::Scene scene = table_with_base();
  add_box(scene, "box", {0.05, 0.05, 0.1}, 0.9, 0.0);
  // A tall box on the base side, 2.3 cm clear of the vertical grippers (the fingers closing
  // along x reach x = 0.82; beyond the 2 cm grasp clearance): the gripper pitched 45° leans its
  // palm to about 1 cm of it.
  add_box(scene, "tall", {0.04, 0.3, 0.3}, 0.777, 0.0);
  const SymbolicState state = compute_predicates(scene, ActionModel::extended());
  bool some_tilted_blocked = false;
  for (int g = 0; g < state.grasp_candidates(0); ++g) {
    const GraspOption& c = state.grasp_candidate(0, g);
    if (vertical(c)) {
      EXPECT_THAT(c.blockers, IsEmpty()) << g;
      continue;
    }
    some_tilted_blocked = some_tilted_blocked || c.blockers == std::vector<int>{1};
  }
  EXPECT_TRUE(some_tilted_blocked);
}

TEST(TiltedGrasps, AreDeterministicAndFollowTheBase) {
  scene::Scene scene = table_with_base();
  add_box(scene, "box", {0.05, 0.05, 0.1}, 0.9, 0.0);
  const SymbolicState a = compute_predicates(scene, ActionModel::extended());
  const SymbolicState b = compute_predicates(scene, ActionModel::extended());
  ASSERT_EQ(a.grasp_candidates(0), b.grasp_candidates(0));
  for (int g = 0; g < a.grasp_candidates(0); ++g) {
    EXPECT_TRUE(a.grasp_candidate(0, g).X_WG.matrix() == b.grasp_candidate(0, g).X_WG.matrix());
  }
  // The base moved to the other side of the table: the approach leans the other way.
  scene.robot.X_WB = geometry::pose_from_xyz_rpy({1.6, 0.0, 1.071}, {0, 0, 0});
  const SymbolicState other = compute_predicates(scene, ActionModel::extended());
  const int last = other.grasp_candidates(0) - 1;
  ASSERT_FALSE(vertical(other.grasp_candidate(0, last)));
  EXPECT_LT(other.grasp_candidate(0, last).X_WG.linear().col(2).x(), 0);
}

TEST(TiltedGrasps, UpdatePredicatesEqualsComputePredicatesWhenTheSupportGoes) {
  scene::Scene before = table_with_base();
  add_box(before, "bottom", {0.2, 0.2, 0.1}, 0.9, 0.0);
  add_box(before, "top", {0.05, 0.05, 0.03}, 0.9, 0.0, 0, kTableTopZ + 0.1);
  add_box(before, "flat", {0.05, 0.05, 0.04}, 0.7, 0.2);
  const SymbolicState previous = compute_predicates(before, ActionModel::extended());
  // The support moves away under "top" (the top left where it was, as a test of the update:
  // its tilted candidates now depend on nothing below it).
  scene::Scene after = before;
  after.objects[0].X_WO.translation().y() = -0.35;
  const SymbolicState updated =
      update_predicates(after, before, previous, ActionModel::extended());
  const SymbolicState expected = compute_predicates(after, ActionModel::extended());
  ASSERT_EQ(updated.grasp_candidates(1), expected.grasp_candidates(1));
  ASSERT_NE(previous.grasp_candidates(1), expected.grasp_candidates(1));  // the 45° ones came
  for (int o = 0; o < 3; ++o) {
    for (int g = 0; g < expected.grasp_candidates(o); ++g) {
      EXPECT_TRUE(updated.grasp_candidate(o, g).X_WG.matrix() ==
                  expected.grasp_candidate(o, g).X_WG.matrix())
          << o << " " << g;
      EXPECT_EQ(updated.grasp_candidate(o, g).blockers, expected.grasp_candidate(o, g).blockers)
          << o << " " << g;
    }
  }
}

}  // namespace
}  // namespace tabula::predicates
