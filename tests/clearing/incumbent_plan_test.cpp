// ScenePlanOptions::incumbent: a known plan of the scene (the rest of the decision before's plan)
// never changes the optimal plan found, a wrong one is rejected, and past the budget a valid one
// is the plan instead of the greedy fallback's. And the loop, which hands it on, clears the
// paper's scene as before.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "tabula/clearing/clearing_loop.hpp"
#include "tabula/clearing/scene_planner.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/scene_io.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace tabula::clearing {
namespace {

scene::Scene paper_fig1() {
  return scene::read_scene_file(std::filesystem::path(TABULA_TEST_DATA_DIR) / ".." / ".." /
                                "data" / "scenes" / "paper_fig1.json");
}

std::vector<std::string> texts(const std::vector<PlannedStep>& steps) {
  std::vector<std::string> out;
  for (const PlannedStep& s : steps) out.push_back(pddl_text(s));
  return out;
}

class IncumbentPlanTest : public ::testing::TestWithParam<bool> {
 protected:
  IncumbentPlanTest()
      : state_(predicates::compute_predicates(paper_fig1(),
                                              GetParam() ? predicates::ActionModel::extended()
                                                         : predicates::ActionModel::paper())),
        plain_(plan_scene(state_, {})) {}

  predicates::SymbolicState state_;
  ScenePlan plain_;
};

TEST_P(IncumbentPlanTest, TheOptimalPlanIsTheSameWithItsOwnOrAWorseIncumbent) {
  ASSERT_EQ(plain_.status, planner::SearchStatus::Solved);
  ASSERT_TRUE(plain_.optimal);
  ASSERT_GE(plain_.steps.size(), 2u);
  ScenePlanOptions options;
  options.incumbent = plain_.steps;
  const ScenePlan again = plan_scene(state_, options);
  EXPECT_EQ(texts(again.steps), texts(plain_.steps));
  EXPECT_EQ(again.cost, plain_.cost);
  EXPECT_TRUE(again.optimal);
  EXPECT_GT(again.incumbents_valid, 0);
  EXPECT_EQ(again.incumbents_rejected, 0);
}

TEST_P(IncumbentPlanTest, AWrongIncumbentIsRejectedAndChangesNothing) {
  ScenePlanOptions options;
  // The plan without its first step: the rest does not reach the goal (or is not applicable).
  options.incumbent.assign(plain_.steps.begin() + 1, plain_.steps.end());
  const ScenePlan again = plan_scene(state_, options);
  EXPECT_EQ(texts(again.steps), texts(plain_.steps));
  EXPECT_EQ(again.cost, plain_.cost);
  EXPECT_GT(again.incumbents_rejected, 0);
}

TEST_P(IncumbentPlanTest, PastTheBudgetAValidIncumbentIsThePlanNotTheGreedyOne) {
  ScenePlanOptions options;
  options.time_budget_s = 0;
  options.fallback = greedy_fallback(1);
  options.incumbent = plain_.steps;
  const ScenePlan past = plan_scene(state_, options);
  ASSERT_EQ(past.status, planner::SearchStatus::Solved);
  EXPECT_FALSE(past.optimal);
  EXPECT_GT(past.groups_incumbent, 0);
  EXPECT_EQ(past.cost, plain_.cost);
  // Without it, the fallback plans the same groups greedily.
  options.incumbent.clear();
  const ScenePlan greedy = plan_scene(state_, options);
  EXPECT_EQ(greedy.groups_incumbent, 0);
  EXPECT_EQ(greedy.groups_fallback, past.groups_incumbent + past.groups_fallback);
}

INSTANTIATE_TEST_SUITE_P(Models, IncumbentPlanTest, ::testing::Bool(),
                         [](const auto& model) { return model.param ? "extended" : "paper"; });

TEST(IncumbentLoop, PastTheBudgetTheLoopKeepsThePlanBeforeAndStillClears) {
  // A budget of 0: every decision after the first takes the rest of the plan before (the first
  // has none and plans greedily).
  for (const bool extended : {false, true}) {
    const scene::Scene scene = paper_fig1();
    sim::KinematicExecutor executor(scene, {});
    ClearingOptions options;
    options.actions =
        extended ? predicates::ActionModel::extended() : predicates::ActionModel::paper();
    options.check_reachability = false;
    options.decision_budget_s = 0;
    const ClearingResult result = run_clearing(executor, options);
    EXPECT_EQ(result.status, ClearingStatus::Cleared) << extended;
    ASSERT_GE(result.steps.size(), 2u);
    EXPECT_FALSE(result.steps.front().from_incumbent);
    int kept = 0;
    for (const StepRecord& s : result.steps) {
      EXPECT_FALSE(s.optimal);
      kept += s.from_incumbent ? 1 : 0;
    }
    EXPECT_GT(kept, 0) << extended;
  }
}

}  // namespace
}  // namespace tabula::clearing
