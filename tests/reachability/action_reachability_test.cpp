// Reachability of grasps and pushes with the WAM of the bundled scenes: the waypoints a
// controller would move through, their IK (checked by FK), the cache, and unreachable actions.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "tabula/reachability/action_reachability.hpp"
#include "support/bundled_scenes.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::reachability {
namespace {

using geometry::Pose;
using geometry::Vec3;

constexpr double kPoseTolerance = 1e-6;

scene::Scene bundled(const std::string& name) {
  return scene::read_scene_file(test::bundled_scene_path(name));
}

/// FK of every waypoint gives its pose, and every joint vector is within the limits.
void expect_consistent(const ReachabilityChecker& checker, const scene::Scene& scene,
                       const ActionReachability& r) {
  for (const Waypoint& w : r.waypoints) {
    const Pose X_WG = scene.robot.X_WB * kinematics::forward_kinematics(checker.robot(), w.q);
    EXPECT_LT((X_WG.translation() - w.X_WG.translation()).norm(), kPoseTolerance) << w.label;
    EXPECT_LT((X_WG.linear() - w.X_WG.linear()).norm(), kPoseTolerance) << w.label;
    EXPECT_TRUE(checker.robot().within_limits(w.q)) << w.label;
  }
}

class WamOnPaperFig1 : public ::testing::Test {
 protected:
  WamOnPaperFig1()
      : scene_(bundled("paper_fig1.json")),
        state_(predicates::compute_predicates(scene_)),
        checker_(kinematics::load_robot("wam"), scene_.robot.X_WB) {}
  int index(const std::string& id) const { return scene::find_object(scene_, id); }

  scene::Scene scene_;
  predicates::SymbolicState state_;
  ReachabilityChecker checker_;
};

TEST_F(WamOnPaperFig1, GraspGoesThroughApproachGraspAndLift) {
  const int o = index("obj4");
  const ActionReachability& r = checker_.grasp(state_, o);
  ASSERT_TRUE(r.reachable) << r.reason;
  ASSERT_EQ(r.waypoints.size(), 3u);
  EXPECT_EQ(r.waypoints[0].label, "approach");
  EXPECT_EQ(r.waypoints[1].label, "grasp");
  EXPECT_EQ(r.waypoints[2].label, "lift");
  // The grasp pose itself (or its twin turned by π about the gripper's z).
  const Pose& X_WG = state_.grasps[o].X_WG;
  EXPECT_LT((r.waypoints[1].X_WG.translation() - X_WG.translation()).norm(), 1e-12);
  EXPECT_NEAR(std::abs(r.waypoints[1].X_WG.linear().col(0).dot(X_WG.linear().col(0))), 1, 1e-12);
  // Approach 0.10 back along the gripper's z (which points down), lift 0.30 straight up.
  const Vec3 grasp_p = r.waypoints[1].X_WG.translation();
  EXPECT_NEAR((r.waypoints[0].X_WG.translation() - grasp_p).z(), 0.10, 1e-12);
  EXPECT_NEAR((r.waypoints[2].X_WG.translation() - grasp_p).z(), 0.30, 1e-12);
  EXPECT_EQ(r.ik_solves, 3);
  EXPECT_EQ(r.action_waypoints, 3u);
  expect_consistent(checker_, scene_, r);
}

TEST_F(WamOnPaperFig1, PushGoesAlongTheLineThenGraspsAtTheNewPlace) {
  const int o = index("obj6");
  const int k = 0;
  const predicates::PushOption& push = state_.pushes[o][k];
  ASSERT_TRUE(push.offered);
  const ActionReachability& r = checker_.push(state_, o, k);
  ASSERT_TRUE(r.reachable) << r.reason;
  // above start, start, a point every 1 cm strictly inside the push, end, above end, then the
  // following approach, grasp and lift.
  const int line_points = static_cast<int>(std::ceil(push.length / 0.01 - 0.5)) - 1;
  ASSERT_EQ(static_cast<int>(r.waypoints.size()), 2 + line_points + 2 + 3);
  EXPECT_EQ(r.waypoints[0].label, "above start");
  EXPECT_EQ(r.waypoints[1].label, "push start");
  EXPECT_EQ(r.waypoints[2].label, "push 0.010");
  EXPECT_EQ(r.waypoints[2 + line_points].label, "push end");
  EXPECT_EQ(r.waypoints[r.waypoints.size() - 3].label, "following approach");
  EXPECT_EQ(r.action_waypoints, static_cast<std::size_t>(2 + line_points + 2));
  const Vec3 moved = r.waypoints[2 + line_points].X_WG.translation() -
                     r.waypoints[1].X_WG.translation();
  EXPECT_LT((moved - push.direction_W * push.length).norm(), 1e-12);
  // The following grasp is the object's grasp pose moved by the push.
  const Vec3 grasp_after = r.waypoints[r.waypoints.size() - 2].X_WG.translation();
  EXPECT_LT((grasp_after - (state_.grasps[o].X_WG.translation() + push.direction_W * push.length))
                .norm(),
            1e-12);
  // Along the straight line no joint jumps.
  for (int i = 2; i <= 2 + line_points; ++i) {
    EXPECT_LE((r.waypoints[i].q - r.waypoints[i - 1].q).cwiseAbs().maxCoeff(),
              checker_.parameters().max_joint_step);
  }
  expect_consistent(checker_, scene_, r);
}

TEST_F(WamOnPaperFig1, ResultsAreCachedWhileTheObjectStays) {
  const int o = index("obj3");
  EXPECT_EQ(checker_.cached_grasp(state_, o), nullptr);
  const ActionReachability& first = checker_.grasp(state_, o);
  EXPECT_EQ(checker_.counters().checks, 1u);
  EXPECT_EQ(checker_.cached_grasp(state_, o), &first);
  const ActionReachability& again = checker_.grasp(state_, o);
  EXPECT_EQ(&again, &first);
  EXPECT_EQ(checker_.counters().checks, 1u);
  EXPECT_EQ(checker_.counters().cache_hits, 1u);
  // Moved by 1 mm: a new check.
  predicates::SymbolicState moved = state_;
  moved.grasps[o].X_WG.pretranslate(Vec3(0.001, 0, 0));
  EXPECT_EQ(checker_.cached_grasp(moved, o), nullptr);
  checker_.grasp(moved, o);
  EXPECT_EQ(checker_.counters().checks, 2u);
}

TEST(Reachability, FarObjectIsUnreachableAndSaysWhere) {
  const scene::Scene scene = bundled("beyond_reach.json");
  const predicates::SymbolicState state = predicates::compute_predicates(scene);
  ReachabilityChecker checker(kinematics::load_robot(scene.robot.model), scene.robot.X_WB);
  const int top = scene::find_object(scene, "far_top");
  const ActionReachability& r = checker.grasp(state, top);
  EXPECT_FALSE(r.reachable);
  EXPECT_EQ(r.reason, "no IK solution for the approach pose (either gripper orientation)");
  EXPECT_TRUE(r.waypoints.empty());
  // Far beyond the reach: refused by the reach bounds without an IK attempt's cost.
  EXPECT_EQ(r.ik_solves, 2);
  const ActionReachability& near = checker.grasp(state, scene::find_object(scene, "near_can"));
  EXPECT_TRUE(near.reachable) << near.reason;
}

TEST(Reachability, TheSameCheckTwiceIsBitIdentical) {
  const scene::Scene scene = bundled("paper_fig1.json");
  const predicates::SymbolicState state = predicates::compute_predicates(scene);
  ReachabilityChecker a(kinematics::load_robot("wam"), scene.robot.X_WB);
  ReachabilityChecker b(kinematics::load_robot("wam"), scene.robot.X_WB);
  const int o = scene::find_object(scene, "obj2");
  const ActionReachability& ra = a.push(state, o, 0);
  const ActionReachability& rb = b.push(state, o, 0);
  ASSERT_TRUE(ra.reachable) << ra.reason;
  ASSERT_EQ(ra.waypoints.size(), rb.waypoints.size());
  for (std::size_t i = 0; i < ra.waypoints.size(); ++i) {
    EXPECT_EQ(ra.waypoints[i].q, rb.waypoints[i].q);
  }
}

}  // namespace
}  // namespace tabula::reachability
