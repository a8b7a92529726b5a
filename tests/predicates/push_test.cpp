#include "tabula/predicates/push.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "predicates/scene_builders.hpp"
#include "tabula/predicates/object_model.hpp"
#include "tabula/predicates/predicates.hpp"

namespace tabula::predicates {
namespace {

using geometry::Vec2;
using geometry::Vec3;
using testing::add_box;
using ::testing::ElementsAre;
using testing::empty_table;
using ::testing::IsEmpty;
using testing::kTableTopZ;

constexpr double kTight = 1e-9;
// Directions of an axis-aligned box whose long side (or first edge) is along x.
constexpr int kPlusX = 0, kMinusX = 1, kPlusY = 2, kMinusY = 3;

TEST(PushCost, ValuesOfTheOriginal) {
  const scene::PlanningParameters planning;
  EXPECT_EQ(push_cost(0.04, planning), 3);
  EXPECT_EQ(push_cost(0.03, planning), 8);
  EXPECT_EQ(push_cost(0.02, planning), 21);
  EXPECT_EQ(push_cost(0.01, planning), 55);
  EXPECT_EQ(push_cost(0.0, planning), 149);
  EXPECT_EQ(push_cost(-0.01, planning), 149);  // never below 0
  EXPECT_EQ(push_cost(0.05, planning), 1);
  EXPECT_EQ(push_cost(0.3, planning), 1);
  EXPECT_EQ(push_cost(std::numeric_limits<double>::infinity(), planning), 1);
}

TEST(PushPose, BehindTheBackFaceAlongAnyDirection) {
  // The original used the wrong box extent for the sideways directions; the support function
  // gives the right one for each.
  scene::Scene scene = empty_table();
  add_box(scene, "rect", {0.15, 0.06, 0.06}, 0.8, 0.0, 0.4);
  const ObjectModel model = make_object_model(scene.objects[0]);
  const scene::PlanningParameters planning;
  const double behind[] = {0.075, 0.075, 0.03, 0.03};
  for (int k = 0; k < kPushDirections; ++k) {
    const Vec3 d = model.push_directions_W[k];
    const geometry::Pose X_WG = push_start_pose(model, d, kTableTopZ, planning);
    const Vec3 expected = Vec3(0.8, 0.0, kTableTopZ + 0.015) - (behind[k] + 0.045 + 0.03) * d;
    SCOPED_TRACE(k);
    EXPECT_NEAR(back_face_distance(model, d), behind[k], kTight);
    EXPECT_NEAR((X_WG.translation() - expected).norm(), 0, kTight);
    EXPECT_NEAR((X_WG.linear().col(0) - d).norm(), 0, kTight);  // closing axis along the push
    EXPECT_NEAR((X_WG.linear().col(2) + Vec3::UnitZ()).norm(), 0, kTight);
  }
}

TEST(PushPose, TallObjectIsPushedBelowItsTop) {
  scene::Scene scene = empty_table();
  add_box(scene, "tall", {0.06, 0.06, 0.12}, 0.8, 0.0);
  const ObjectModel model = make_object_model(scene.objects[0]);
  const geometry::Pose X_WG =
      push_start_pose(model, model.push_directions_W[0], kTableTopZ, scene.planning);
  EXPECT_NEAR(X_WG.translation().z(), kTableTopZ + 0.12 - 0.045, kTight);
  EXPECT_NEAR(push_travel(0.1, scene.planning), 0.13, kTight);
}

TEST(TableEdge, DistanceToTheEdgeAlongTheDirection) {
  scene::Scene scene = empty_table();  // x 0.35 .. 1.25, y −0.5 .. 0.5
  add_box(scene, "cube", {0.06, 0.06, 0.06}, 1.0, 0.2);
  const ObjectModel model = make_object_model(scene.objects[0]);
  EXPECT_NEAR(table_edge_limit(model.footprint, {1, 0, 0}, scene.table), 0.22, kTight);
  EXPECT_NEAR(table_edge_limit(model.footprint, {-1, 0, 0}, scene.table), 0.62, kTight);
  EXPECT_NEAR(table_edge_limit(model.footprint, {0, 1, 0}, scene.table), 0.27, kTight);
  const Vec3 diagonal = Vec3(1, 1, 0).normalized();
  EXPECT_NEAR(table_edge_limit(model.footprint, diagonal, scene.table), 0.22 * std::sqrt(2.0),
              kTight);
}

TEST(Push, IsolatedObjectIsPushedByTheMinimumLength) {
  scene::Scene scene = empty_table();
  add_box(scene, "cube", {0.06, 0.06, 0.06}, 0.8, 0.0);
  const SymbolicState state = compute_predicates(scene);
  for (int k = 0; k < kPushDirections; ++k) {
    const PushOption& push = state.pushes[0][k];
    SCOPED_TRACE(k);
    ASSERT_TRUE(push.offered) << push.reason;
    EXPECT_NEAR(push.length, 0.02, kTight);
    EXPECT_THAT(push.blockers, IsEmpty());
    EXPECT_TRUE(std::isinf(push.d_min));  // nothing else on the table (the table is excluded)
    EXPECT_EQ(push.cost, 1);
    EXPECT_NEAR((push.direction_W - state.objects[0].push_directions_W[k]).norm(), 0, kTight);
  }
}

TEST(Push, TouchingBoxesBlockTowardAndAwayButNotSideways) {
  scene::Scene scene = empty_table();
  add_box(scene, "a", {0.06, 0.06, 0.06}, 0.8, 0.0);
  add_box(scene, "b", {0.06, 0.064, 0.06}, 0.86, 0.0);  // touching a's +x face
  const SymbolicState state = compute_predicates(scene);
  EXPECT_THAT(state.on, IsEmpty());
  EXPECT_THAT(state.grasps[0].blockers, ElementsAre(1));
  EXPECT_THAT(state.grasps[1].blockers, ElementsAre(0));
  const auto& pushes = state.pushes[0];
  EXPECT_THAT(pushes[kPlusX].blockers, ElementsAre(1));   // toward b: a runs into it
  EXPECT_THAT(pushes[kMinusX].blockers, ElementsAre(1));  // away: the gripper stands in b
  EXPECT_NEAR(pushes[kPlusX].length, 0.02, kTight);
  EXPECT_NEAR(pushes[kMinusX].length, 0.02, kTight);
  for (const int k : {kPlusY, kMinusY}) {
    SCOPED_TRACE(k);
    ASSERT_TRUE(pushes[k].offered) << pushes[k].reason;
    EXPECT_THAT(pushes[k].blockers, IsEmpty());  // sliding along b's face is free
    // Graspable once a's fingers (y ±0.03) clear b (y ±0.032) by 0.02: s ≥ 0.082.
    EXPECT_NEAR(pushes[k].length, 0.085, kTight);
    // The 6 cm deep gripper slides along b's face.
    EXPECT_NEAR(pushes[k].d_min, 0, 1e-6);
    EXPECT_EQ(pushes[k].cost, 149);
  }
}

// a, with c touching its −y side over a longer stretch and b ahead of it along +x, 0.14 away.
scene::Scene box_behind_another() {
  scene::Scene scene = empty_table();
  add_box(scene, "a", {0.06, 0.06, 0.06}, 0.8, 0.0);
  add_box(scene, "b", {0.06, 0.06, 0.06}, 0.83 + 0.14 + 0.03, 0.0);
  add_box(scene, "c", {0.124, 0.06, 0.06}, 0.8, -0.06);
  return scene;
}

TEST(Push, BoxBehindAnotherBlocksExactlyThatDirection) {
  const SymbolicState state = compute_predicates(box_behind_another());
  const auto& pushes = state.pushes[0];
  // a is graspable once its fingers (x −0.08..0.08 around it) clear c (x 0.738..0.862) by 0.02:
  // s ≥ 0.162 either way along x; by then it has run 0.025 into b along +x.
  for (const int k : {kPlusX, kMinusX}) {
    SCOPED_TRACE(k);
    ASSERT_TRUE(pushes[k].offered) << pushes[k].reason;
    EXPECT_NEAR(pushes[k].length, 0.165, kTight);
  }
  EXPECT_THAT(pushes[kPlusX].blockers, ElementsAre(1));
  EXPECT_THAT(pushes[kMinusX].blockers, IsEmpty());      // the gripper fits between a and b
  EXPECT_THAT(pushes[kPlusY].blockers, ElementsAre(2));  // the gripper would stand in c
  EXPECT_THAT(pushes[kMinusY].blockers, ElementsAre(2));
}

TEST(Push, FixedLengthModePushesByTheExtent) {
  scene::Scene scene = empty_table();
  scene.planning.fixed_length_push = true;
  add_box(scene, "long", {0.2, 0.06, 0.06}, 0.7, 0.0);
  add_box(scene, "ahead", {0.06, 0.06, 0.06}, 0.8 + 0.15 + 0.03, 0.0);  // 0.15 beyond its face
  const SymbolicState state = compute_predicates(scene);
  const auto& pushes = state.pushes[0];
  EXPECT_NEAR(pushes[kPlusX].length, 0.2, kTight);
  EXPECT_THAT(pushes[kPlusX].blockers, ElementsAre(1));
  EXPECT_NEAR(pushes[kMinusX].length, 0.2, kTight);
  EXPECT_THAT(pushes[kMinusX].blockers, IsEmpty());
  EXPECT_NEAR(pushes[kPlusY].length, 0.06, kTight);
  EXPECT_THAT(pushes[kPlusY].blockers, IsEmpty());
}

TEST(Push, FixedLengthModeReasons) {
  scene::Scene scene = empty_table();
  scene.planning.fixed_length_push = true;
  scene.planning.max_push = 0.05;
  add_box(scene, "edge", {0.06, 0.04, 0.06}, 1.25 - 0.03 - 0.015, 0.0);  // 15 mm from the edge
  const SymbolicState state = compute_predicates(scene);
  EXPECT_EQ(state.pushes[0][kPlusX].reason, "longer than the maximum push (0.060 m > 0.050 m)");
  EXPECT_TRUE(state.pushes[0][kPlusY].offered);  // 0.04 along y
  scene.planning.max_push = 0.6;
  EXPECT_EQ(compute_predicates(scene).pushes[0][kPlusX].reason,
            "would leave the table (a 0.060 m push, the table edge is 0.015 m away)");
}

TEST(Push, WouldLeaveTheTable) {
  scene::Scene scene = empty_table();
  add_box(scene, "edge", {0.06, 0.06, 0.06}, 1.25 - 0.03 - 0.015, 0.0);  // 15 mm from the edge
  const SymbolicState state = compute_predicates(scene);
  const PushOption& push = state.pushes[0][kPlusX];
  EXPECT_FALSE(push.offered);
  EXPECT_EQ(push.reason,
            "would leave the table before it is graspable (the table edge is 0.015 m away)");
  EXPECT_TRUE(state.pushes[0][kMinusX].offered);
}

TEST(Push, WouldLeaveTheTableBeforeItIsGraspable) {
  // box_behind_another's a needs 0.165 along −x; the table edge is 0.10 behind it.
  scene::Scene scene = box_behind_another();
  for (scene::SceneObject& object : scene.objects)
    object.X_WO.translation().x() -= 0.8 - 0.03 - 0.35 - 0.1;
  const SymbolicState state = compute_predicates(scene);
  EXPECT_FALSE(state.pushes[0][kMinusX].offered);
  EXPECT_EQ(state.pushes[0][kMinusX].reason,
            "would leave the table before it is graspable (the table edge is 0.100 m away)");
  EXPECT_TRUE(state.pushes[0][kPlusX].offered);
}

TEST(Push, NotGraspableWithinTheMaximumPush) {
  scene::Scene scene = box_behind_another();
  scene.planning.max_push = 0.1;
  const SymbolicState state = compute_predicates(scene);
  EXPECT_FALSE(state.pushes[0][kMinusX].offered);
  EXPECT_EQ(state.pushes[0][kMinusX].reason, "not graspable within 0.10 m");
}

TEST(Push, DminExcludesBlockersAndTheTable) {
  scene::Scene scene = empty_table();
  add_box(scene, "cube", {0.06, 0.06, 0.06}, 0.8, 0.0);
  // Where the gripper stands to push the cube along +x (x 0.65..0.74, y ±0.03): a blocker.
  add_box(scene, "blocker", {0.04, 0.04, 0.06}, 0.675, 0.0);
  // Beside the gripper's path, 0.035 from its side.
  add_box(scene, "beside", {0.06, 0.06, 0.06}, 0.65, 0.03 + 0.035 + 0.03);
  const SymbolicState state = compute_predicates(scene);
  const PushOption& push = state.pushes[0][kPlusX];
  ASSERT_TRUE(push.offered) << push.reason;
  EXPECT_THAT(push.blockers, ElementsAre(1));
  EXPECT_NEAR(push.length, 0.02, kTight);
  EXPECT_NEAR(push.d_min, 0.035, 1e-6);
  EXPECT_EQ(push.cost, 5);  // ⌈e^1.5⌉
}

TEST(Push, DminIsInfiniteWhenNothingComesCloserThanTheSafeDistance) {
  scene::Scene scene = empty_table();
  add_box(scene, "cube", {0.06, 0.06, 0.06}, 0.8, 0.0);
  // Beside the gripper's path (y ±0.03), 0.06 from its side: farther than n = 0.05.
  add_box(scene, "beside", {0.06, 0.06, 0.06}, 0.65, 0.03 + 0.06 + 0.03);
  const SymbolicState state = compute_predicates(scene);
  const PushOption& push = state.pushes[0][kPlusX];
  ASSERT_TRUE(push.offered) << push.reason;
  EXPECT_THAT(push.blockers, IsEmpty());
  EXPECT_TRUE(std::isinf(push.d_min)) << push.d_min;
  EXPECT_EQ(push.cost, 1);
  // 0.045 from its side: the clearance itself.
  scene.objects[1].X_WO.translation().y() -= 0.015;
  const SymbolicState nearer_state = compute_predicates(scene);
  const PushOption& nearer = nearer_state.pushes[0][kPlusX];
  EXPECT_NEAR(nearer.d_min, 0.045, 1e-6);
  EXPECT_EQ(nearer.cost, 2);  // ⌈e^0.5⌉
}

TEST(Push, DminIsMeasuredAlongThePathNotAtTheStart) {
  scene::Scene scene = empty_table();
  add_box(scene, "cube", {0.06, 0.06, 0.06}, 0.8, 0.0);
  // A peg beside the cube (x 0.762..0.782, y 0.055..0.075): the cube blocks the peg's grasp
  // until pushed 0.102 along +x, so L = 0.105; the gripper (y ±0.03) starts 0.0333 from the peg
  // and passes 0.025 from it.
  add_box(scene, "peg", {0.02, 0.02, 0.06}, 0.772, 0.065);
  const SymbolicState state = compute_predicates(scene);
  EXPECT_THAT(state.grasps[1].blockers, ElementsAre(0));
  const PushOption& push = state.pushes[0][kPlusX];
  ASSERT_TRUE(push.offered) << push.reason;
  EXPECT_THAT(push.blockers, IsEmpty());
  EXPECT_NEAR(push.length, 0.105, kTight);
  EXPECT_NEAR(push.d_min, 0.025, 1e-6);
  EXPECT_EQ(push.cost, 13);  // ⌈e^2.5⌉
}

TEST(Push, StackPartnersAreNeitherBlockersNorObstacles) {
  scene::Scene scene = empty_table();
  add_box(scene, "base", {0.08, 0.08, 0.04}, 0.8, 0.0);
  add_box(scene, "top", {0.05, 0.05, 0.05}, 0.8, 0.0, 0, kTableTopZ + 0.04);
  const SymbolicState state = compute_predicates(scene);
  for (int o = 0; o < 2; ++o) {
    for (int k = 0; k < kPushDirections; ++k) {
      SCOPED_TRACE(o * 10 + k);
      EXPECT_TRUE(state.pushes[o][k].offered) << state.pushes[o][k].reason;
      EXPECT_THAT(state.pushes[o][k].blockers, IsEmpty());
    }
  }
}

TEST(Push, UngraspableObjectIsPushedUntilClearOfOtherGrasps) {
  scene::Scene scene = empty_table();
  add_box(scene, "wide", {0.12, 0.12, 0.05}, 0.8, 0.0);
  add_box(scene, "cube", {0.06, 0.06, 0.06}, 0.8, 0.06 + 0.035 + 0.03);  // 3.5 cm beside it
  const SymbolicState state = compute_predicates(scene);
  ASSERT_FALSE(state.grasps[0].graspable);
  EXPECT_THAT(state.grasps[1].blockers, IsEmpty());
  // Sideways it is clear at once; away from the cube too, but the gripper (y 0.09..0.18 at
  // the start) would stand in the cube.
  for (const int k : {kPlusX, kMinusX, kMinusY}) {
    SCOPED_TRACE(k);
    ASSERT_TRUE(state.pushes[0][k].offered) << state.pushes[0][k].reason;
    EXPECT_NEAR(state.pushes[0][k].length, 0.02, kTight);
  }
  EXPECT_THAT(state.pushes[0][kPlusX].blockers, IsEmpty());
  EXPECT_THAT(state.pushes[0][kMinusX].blockers, IsEmpty());
  EXPECT_THAT(state.pushes[0][kMinusY].blockers, ElementsAre(1));
  // Toward it: within the clearance of the cube's fingers from 0.015 on, until it runs into
  // the cube (met from 0.037), which then must go first.
  const PushOption& toward = state.pushes[0][kPlusY];
  ASSERT_TRUE(toward.offered) << toward.reason;
  EXPECT_NEAR(toward.length, 0.04, kTight);
  EXPECT_THAT(toward.blockers, ElementsAre(1));
}

void expect_same(const SymbolicState& x, const SymbolicState& y) {
  ASSERT_EQ(x.objects.size(), y.objects.size());
  EXPECT_EQ(x.on, y.on);
  for (std::size_t i = 0; i < x.objects.size(); ++i) {
    EXPECT_EQ(x.objects[i].footprint, y.objects[i].footprint);
    EXPECT_EQ(x.objects[i].push_directions_W, y.objects[i].push_directions_W);
    EXPECT_EQ(x.grasps[i].blockers, y.grasps[i].blockers);
    EXPECT_EQ(x.grasps[i].X_WG.matrix(), y.grasps[i].X_WG.matrix());
    for (int k = 0; k < kPushDirections; ++k) {
      const PushOption& p = x.pushes[i][k];
      const PushOption& q = y.pushes[i][k];
      EXPECT_EQ(p.offered, q.offered);
      EXPECT_EQ(p.reason, q.reason);
      EXPECT_EQ(p.length, q.length);
      EXPECT_EQ(p.d_min, q.d_min);
      EXPECT_EQ(p.cost, q.cost);
      EXPECT_EQ(p.blockers, q.blockers);
      EXPECT_EQ(p.X_WG_start.matrix(), q.X_WG_start.matrix());
    }
  }
}

TEST(Predicates, Deterministic) {
  scene::Scene scene = box_behind_another();
  add_box(scene, "base", {0.08, 0.08, 0.04}, 0.6, 0.3, 0.3);
  add_box(scene, "top", {0.05, 0.05, 0.05}, 0.6, 0.3, 0.1, kTableTopZ + 0.04);
  testing::add_cylinder(scene, "can", 0.03, 0.1, 0.7, 0.15);
  const SymbolicState first = compute_predicates(scene);
  const SymbolicState second = compute_predicates(scene);
  expect_same(first, second);
}

}  // namespace
}  // namespace tabula::predicates
