// The sub-goal of a decision whose searches all ran out of time (clearing/subgoal.hpp): the goal
// objects free now — a graspable candidate no object blocks, nothing resting on the object, no
// known reachability failure — and the loop that takes them one by one where it would otherwise
// stop with "the planner ran out of time"; and when no object is free either, one object planned
// for alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../predicates/dense_scenes.hpp"
#include "tabula/clearing/clearing_loop.hpp"
#include "tabula/clearing/subgoal.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace tabula::clearing {
namespace {

using predicates::testing::add_box;
using predicates::testing::empty_table;
using predicates::testing::kTableTopZ;

/// A free box; two boxes side by side along x whose fingers (closing along x, across their
/// 5 cm side) each need the other's place; a small box standing on a larger one.
scene::Scene table() {
  scene::Scene scene = empty_table();
  add_box(scene, "free", {0.05, 0.12, 0.10}, 0.75, 0.30);
  add_box(scene, "left", {0.05, 0.12, 0.10}, 0.70, -0.05);
  add_box(scene, "right", {0.05, 0.12, 0.10}, 0.75, -0.05);
  add_box(scene, "bottom", {0.07, 0.12, 0.05}, 0.95, -0.30);
  add_box(scene, "top", {0.05, 0.08, 0.05}, 0.95, -0.30, 0, kTableTopZ + 0.05);
  return scene;
}

std::vector<std::string> ids_of(const predicates::SymbolicState& state,
                                const std::vector<int>& objects) {
  std::vector<std::string> out;
  for (const int o : objects) out.push_back(state.objects[o].id);
  return out;
}

std::vector<std::string> ids(const predicates::SymbolicState& state,
                             const std::vector<PlannedStep>& steps) {
  std::vector<int> objects;
  for (const PlannedStep& s : steps) objects.push_back(s.object);
  return ids_of(state, objects);
}

std::vector<int> everything(const predicates::SymbolicState& state) {
  std::vector<int> goal(state.objects.size());
  for (int o = 0; o < static_cast<int>(goal.size()); ++o) goal[o] = o;
  return goal;
}

class FreeGrasps : public ::testing::TestWithParam<bool> {
 protected:
  predicates::ActionModel model() const {
    return GetParam() ? predicates::ActionModel::extended() : predicates::ActionModel::paper();
  }
};

TEST_P(FreeGrasps, AreTheObjectsNothingBlocksOrWeighsDown) {
  const predicates::SymbolicState state = predicates::compute_predicates(table(), model());
  const std::vector<PlannedStep> steps = free_grasps(state, {}, everything(state));
  EXPECT_EQ(ids(state, steps), (std::vector<std::string>{"free", "top"}));
  for (const PlannedStep& s : steps) {
    EXPECT_EQ(s.action, "grasp");
    EXPECT_EQ(s.cost, 1);
    const predicates::GraspOption& g = state.grasp_candidate(s.object, std::max(s.grasp, 0));
    EXPECT_TRUE(g.graspable);
    EXPECT_TRUE(g.blockers.empty());
    EXPECT_EQ(s.grasp >= 0, state.actions.several_grasps());
  }
  // Only goal objects.
  const int top = 4;
  EXPECT_EQ(ids(state, free_grasps(state, {}, {top, 1, 2})), (std::vector<std::string>{"top"}));
}

TEST_P(FreeGrasps, LeaveOutCandidatesKnownUnreachable) {
  const predicates::SymbolicState state = predicates::compute_predicates(table(), model());
  ReachabilityFacts facts;
  for (int g = 0; g < state.grasp_candidates(0); ++g) {
    facts.grasp_unfeasible.insert(0);
    facts.candidate_unfeasible.emplace(0, g);
  }
  EXPECT_EQ(ids(state, free_grasps(state, facts, everything(state))),
            (std::vector<std::string>{"top"}));
}

// With no time for any search (budget 0, greedy fallback 0 s), the loop still removes what is
// free, one object per step, and what that frees (the bottom box), and then stops as before:
// planning failed, the pair that blocks each other left.
TEST_P(FreeGrasps, LetTheLoopGoOnWhenEverySearchRunsOutOfTime) {
  sim::KinematicExecutor executor(table(), {});
  ClearingOptions options;
  options.actions = model();
  options.check_reachability = false;
  options.decision_budget_s = 0;
  options.min_fallback_s = 0;
  options.subgoal_tries = 0;  // no object planned for alone
  const ClearingResult result = run_clearing(executor, options);
  std::vector<std::string> removed;
  for (const StepRecord& step : result.steps) {
    EXPECT_EQ(step.action, "grasp");
    EXPECT_GE(step.subgoal_objects, 1);
    EXPECT_FALSE(step.optimal);
    removed.push_back(step.object_id);
  }
  EXPECT_EQ(removed, (std::vector<std::string>{"free", "top", "bottom"}));
  EXPECT_EQ(result.status, ClearingStatus::PlanningFailed);
  EXPECT_EQ(result.final_scene.objects.size(), 2u);
}

TEST_P(FreeGrasps, NearestToFreeOrdersByTheObjectsInTheWay) {
  const predicates::SymbolicState state = predicates::compute_predicates(table(), model());
  EXPECT_EQ(ids_of(state, nearest_to_free(state, {}, everything(state))),
            (std::vector<std::string>{"free", "top", "left", "right", "bottom"}));
  // An object whose every candidate is known unreachable is not planned for alone.
  ReachabilityFacts facts;
  for (int g = 0; g < state.grasp_candidates(0); ++g) {
    facts.grasp_unfeasible.insert(0);
    facts.candidate_unfeasible.emplace(0, g);
  }
  EXPECT_EQ(ids_of(state, nearest_to_free(state, facts, everything(state))),
            (std::vector<std::string>{"top", "left", "right", "bottom"}));
}

INSTANTIATE_TEST_SUITE_P(ActionModels, FreeGrasps, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) { return p.param ? "extended" : "paper"; });

// No time for any search of the whole goal, but some for one object's (subgoal_budget_s): a row
// of five boxes touching face to face (dense_scenes.hpp's), where no grasp is free at first, is
// cleared one object planned for alone at a time.
TEST(OneObjectAlone, ClearsARowWhereNothingIsFreeAndNoSearchOfTheWholeGoalHasTime) {
  const scene::Scene scene = predicates::testing::touching_row();
  const predicates::ActionModel model = predicates::ActionModel::extended();
  const predicates::SymbolicState state = predicates::compute_predicates(scene, model);
  ASSERT_TRUE(free_grasps(state, {}, everything(state)).empty());
  sim::KinematicExecutor executor(scene, {});
  ClearingOptions options;
  options.actions = model;
  options.check_reachability = false;
  options.decision_budget_s = 0;
  options.min_fallback_s = 0;
  options.subgoal_budget_s = 1;
  const ClearingResult result = run_clearing(executor, options);
  EXPECT_EQ(result.status, ClearingStatus::Cleared);
  EXPECT_TRUE(result.final_scene.objects.empty());
  ASSERT_FALSE(result.steps.empty());
  EXPECT_FALSE(result.steps.front().subgoal_alone.empty());  // nothing free at first
  for (const StepRecord& step : result.steps) {
    EXPECT_FALSE(step.optimal);
    EXPECT_TRUE(step.subgoal_alone.empty() || step.subgoal_objects == 0);
  }
  // Without it the loop stops at once.
  sim::KinematicExecutor again(scene, {});
  options.subgoal_tries = 0;
  const ClearingResult without = run_clearing(again, options);
  EXPECT_EQ(without.status, ClearingStatus::PlanningFailed);
  EXPECT_TRUE(without.steps.empty());
}

}  // namespace
}  // namespace tabula::clearing
