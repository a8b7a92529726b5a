// The demo scene designed like the paper's Fig. 1 (data/scenes/README.md): the relations it was
// built to have, and its cheapest plan (cost and first action; ties may reorder the rest).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "tabula/clearing/scene_planner.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::clearing {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;
using ::testing::UnorderedElementsAre;

class PaperFig1 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new scene::Scene(scene::read_scene_file(
        std::filesystem::path(TABULA_TEST_DATA_DIR) / ".." / ".." / "data" / "scenes" / "paper_fig1.json"));
    state_ = new predicates::SymbolicState(predicates::compute_predicates(*scene_));
  }
  static void TearDownTestSuite() {
    delete state_;
    delete scene_;
  }
  static int index(const std::string& id) { return scene::find_object(*scene_, id); }
  static const std::vector<int>& grasp_blockers(const std::string& id) {
    return state_->grasps[static_cast<std::size_t>(index(id))].blockers;
  }
  static scene::Scene* scene_;
  static predicates::SymbolicState* state_;
};
scene::Scene* PaperFig1::scene_ = nullptr;
predicates::SymbolicState* PaperFig1::state_ = nullptr;

TEST_F(PaperFig1, Obj6IsGraspableOnlyAfterAPushItsGraspBlockedByObj3AndObj5) {
  EXPECT_THAT(grasp_blockers("obj6"), UnorderedElementsAre(index("obj3"), index("obj5")));
  // Along its long axis obj6 can be pushed without anything in the way.
  const auto& pushes = state_->pushes[static_cast<std::size_t>(index("obj6"))];
  const bool free_push = std::any_of(pushes.begin(), pushes.end(), [](const predicates::PushOption& p) {
    return p.offered && p.blockers.empty();
  });
  EXPECT_TRUE(free_push);
}

TEST_F(PaperFig1, Obj0AndObj1BlockEachOthersGraspAndObj2MustMoveFirst) {
  EXPECT_THAT(grasp_blockers("obj0"), ElementsAre(index("obj1")));
  EXPECT_THAT(grasp_blockers("obj1"), ElementsAre(index("obj0")));
  EXPECT_THAT(grasp_blockers("obj2"), UnorderedElementsAre(index("obj0"), index("obj1")));
  // Every push of obj0 and obj1 is blocked by something.
  for (const char* id : {"obj0", "obj1"}) {
    for (const predicates::PushOption& p : state_->pushes[static_cast<std::size_t>(index(id))]) {
      EXPECT_TRUE(!p.offered || !p.blockers.empty()) << id;
    }
  }
}

TEST_F(PaperFig1, TheTallCylinderIsFreeAndNothingIsStacked) {
  EXPECT_THAT(grasp_blockers("obj4"), IsEmpty());
  EXPECT_THAT(state_->on, IsEmpty());
  for (const predicates::GraspOption& g : state_->grasps) EXPECT_TRUE(g.graspable);
}

TEST_F(PaperFig1, CheapestPlanPushesThreeTimesAndGraspsSeven) {
  const ScenePlan plan = plan_scene(*state_, ScenePlanOptions{});
  ASSERT_EQ(plan.status, planner::SearchStatus::Solved);
  EXPECT_TRUE(plan.optimal);
  const auto pushes = std::count_if(plan.steps.begin(), plan.steps.end(),
                                    [](const PlannedStep& s) { return s.action == "push"; });
  EXPECT_EQ(pushes, 3);
  EXPECT_EQ(plan.steps.size(), 10u);
  EXPECT_EQ(plan.cost, 130);  // pushes of obj6 (55), obj2 (34), obj1 or obj0 (34), 7 grasps
  // The first action: grasp what is free (the commitment rule makes this deterministic).
  EXPECT_EQ(plan.steps[0].action, "grasp");
  EXPECT_EQ(plan.steps[0].object, index("obj4"));
}

}  // namespace
}  // namespace tabula::clearing
