// Grasp candidates of the extended action model (grasp.hpp, grasp_candidates_of): the paper's
// grasp first, offsets along the side the fingers lie on where the fingers fit, the other axis
// where its width fits; each candidate with its own blockers.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "predicates/scene_builders.hpp"
#include "tabula/predicates/grasp.hpp"
#include "tabula/predicates/object_model.hpp"
#include "tabula/predicates/predicates.hpp"

namespace tabula::predicates {
namespace {

using geometry::Vec3;
using testing::add_box;
using ::testing::ElementsAre;
using testing::empty_table;
using ::testing::IsEmpty;

constexpr double kTight = 1e-9;

// The extended model without its tilted grasps (tilted_grasp_test.cpp tests those): the
// vertical candidates' numbering and facts pinned here.
ActionModel vertical_grasps() {
  ActionModel model = ActionModel::extended();
  model.tilted_grasps = false;
  return model;
}

std::vector<GraspOption> candidates_of(const scene::Scene& scene, int i, const ActionModel& m) {
  return grasp_candidates_of(make_object_model(scene.objects[i]), scene.gripper, scene.planning, m);
}

TEST(GraspCandidates, ThePapersModelHasOnlyThePapersGrasp) {
  scene::Scene scene = empty_table();
  add_box(scene, "long", {0.36, 0.05, 0.06}, 0.8, 0.0);
  const std::vector<GraspOption> paper = candidates_of(scene, 0, ActionModel::paper());
  ASSERT_EQ(paper.size(), 1u);
  const GraspOption one = grasp_of(make_object_model(scene.objects[0]), scene.gripper,
                                   scene.planning);
  EXPECT_TRUE(paper[0].X_WG.matrix() == one.X_WG.matrix());
  const SymbolicState state = compute_predicates(scene);
  EXPECT_EQ(state.grasp_candidates(0), 1);
  ASSERT_EQ(state.more_grasps.size(), 1u);
  EXPECT_THAT(state.more_grasps[0], IsEmpty());
}

TEST(GraspCandidates, ALongBoxHasOffsetsAlongItsLongSideWhereTheFingersFit) {
  scene::Scene scene = empty_table();
  add_box(scene, "long", {0.36, 0.05, 0.06}, 0.8, 0.0);   // long along x
  add_box(scene, "short", {0.15, 0.05, 0.06}, 0.8, 0.3);  // ⅓ · 0.15 + 0.03 > 0.075
  const std::vector<GraspOption> c = candidates_of(scene, 0, ActionModel::extended());
  // The paper's, +¼, −¼, +⅓, −⅓ of 0.36 m; across x (0.36 m) does not fit.
  ASSERT_EQ(c.size(), 5u);
  const double xs[] = {0.8, 0.89, 0.71, 0.92, 0.68};
  for (int g = 0; g < 5; ++g) {
    EXPECT_NEAR(c[g].X_WG.translation().x(), xs[g], kTight) << g;
    EXPECT_NEAR(c[g].X_WG.translation().y(), 0, kTight) << g;
    EXPECT_NEAR(c[g].X_WG.translation().z(), c[0].X_WG.translation().z(), kTight) << g;
    EXPECT_NEAR(std::abs(c[g].X_WG.linear().col(0).y()), 1, kTight) << g;  // across y
    EXPECT_TRUE(c[g].graspable);
    EXPECT_NEAR(c[g].width, 0.05, kTight);
  }
  const std::vector<GraspOption> s = candidates_of(scene, 1, ActionModel::extended());
  ASSERT_EQ(s.size(), 3u);  // the paper's and ±¼ (0.0375 + 0.03 ≤ 0.075)
  EXPECT_NEAR(s[1].X_WG.translation().x(), 0.8 + 0.0375, kTight);
}

TEST(GraspCandidates, ACubeIsAlsoGraspedAcrossItsOtherAxis) {
  scene::Scene scene = empty_table();
  add_box(scene, "cube", {0.06, 0.06, 0.06}, 0.8, 0.0);
  const std::vector<GraspOption> c = candidates_of(scene, 0, ActionModel::extended());
  ASSERT_EQ(c.size(), 2u);  // no offsets: 0.015 + 0.03 > 0.03
  EXPECT_NEAR(std::abs(c[0].X_WG.linear().col(0).dot(c[1].X_WG.linear().col(0))), 0, kTight);
  EXPECT_NEAR((c[0].X_WG.translation() - c[1].X_WG.translation()).norm(), 0, kTight);
}

TEST(GraspCandidates, AnUngraspableObjectHasNoOtherCandidate) {
  scene::Scene scene = empty_table();
  add_box(scene, "wide", {0.15, 0.12, 0.06}, 0.8, 0.0);
  const std::vector<GraspOption> c = candidates_of(scene, 0, ActionModel::extended());
  ASSERT_EQ(c.size(), 1u);
  EXPECT_FALSE(c[0].graspable);
}

// A long box whose centre is blocked by an ungraspable box beside it: only the candidates a
// third of its length off centre are free.
scene::Scene long_box_blocked_in_the_middle() {
  scene::Scene scene = empty_table();
  add_box(scene, "long", {0.36, 0.05, 0.06}, 0.6, 0.0);
  add_box(scene, "wide", {0.10, 0.10, 0.06}, 0.6, 0.08);  // faces at y = 0.03, x = 0.55..0.65
  return scene;
}

TEST(GraspCandidates, EachCandidateHasItsOwnBlockers) {
  const scene::Scene scene = long_box_blocked_in_the_middle();
  const SymbolicState state = compute_predicates(scene, vertical_grasps());
  ASSERT_EQ(state.grasp_candidates(0), 5);
  EXPECT_THAT(state.grasp_candidate(0, 0).blockers, ElementsAre(1));  // the paper's
  EXPECT_THAT(state.grasp_candidate(0, 1).blockers, ElementsAre(1));  // +¼: 1 cm away
  EXPECT_THAT(state.grasp_candidate(0, 2).blockers, ElementsAre(1));  // −¼
  EXPECT_THAT(state.grasp_candidate(0, 3).blockers, IsEmpty());       // +⅓
  EXPECT_THAT(state.grasp_candidate(0, 4).blockers, IsEmpty());       // −⅓
  EXPECT_FALSE(state.grasps[1].graspable);
  EXPECT_EQ(state.grasp_candidates(1), 1);
  // The paper's facts are kept: the first candidate is the paper's grasp, its pushes the same.
  const SymbolicState paper = compute_predicates(scene);
  EXPECT_TRUE(paper.grasps[0].X_WG.matrix() == state.grasps[0].X_WG.matrix());
  EXPECT_EQ(paper.grasps[0].blockers, state.grasps[0].blockers);
  for (int k = 0; k < kPaperPushDirections; ++k) {
    EXPECT_EQ(paper.pushes[0][k].length, state.pushes[0][k].length) << k;
    EXPECT_EQ(paper.pushes[0][k].blockers, state.pushes[0][k].blockers) << k;
  }
}

TEST(GraspCandidates, ComputingTwiceGivesTheSameCandidates) {
  const scene::Scene scene = long_box_blocked_in_the_middle();
  const SymbolicState a = compute_predicates(scene, ActionModel::extended());
  const SymbolicState b = compute_predicates(scene, ActionModel::extended());
  ASSERT_EQ(a.more_grasps.size(), b.more_grasps.size());
  for (std::size_t o = 0; o < a.more_grasps.size(); ++o) {
    ASSERT_EQ(a.more_grasps[o].size(), b.more_grasps[o].size());
    for (std::size_t g = 0; g < a.more_grasps[o].size(); ++g) {
      EXPECT_TRUE(a.more_grasps[o][g].X_WG.matrix() == b.more_grasps[o][g].X_WG.matrix());
      EXPECT_EQ(a.more_grasps[o][g].blockers, b.more_grasps[o][g].blockers);
    }
  }
}

}  // namespace
}  // namespace tabula::predicates
