// The extended action model end to end: the extended domain's problem (grasp candidates as
// gpose objects), the planner choosing a candidate, the loop executing it, the reasons of what
// is left; the paper's model on the same scenes for comparison.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "predicates/scene_builders.hpp"
#include "tabula/clearing/clearing_loop.hpp"
#include "tabula/clearing/pddl_problem.hpp"
#include "tabula/clearing/removability.hpp"
#include "tabula/clearing/scene_planner.hpp"
#include "tabula/pddl/writer.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace tabula::clearing {
namespace {

using predicates::ActionModel;
using predicates::testing::add_box;
using predicates::testing::empty_table;
using ::testing::HasSubstr;
using ::testing::Not;

// The extended model without its tilted grasps (tilted_grasp_test.cpp tests those): the
// vertical candidates' numbering and facts pinned here.
ActionModel vertical_grasps() {
  ActionModel model = ActionModel::extended();
  model.tilted_grasps = false;
  return model;
}

// A long box whose centre is blocked by an ungraspable box beside it (grasp_candidates_test):
// only its candidates g4 and g5, a third of its length off centre, are free.
scene::Scene long_box_blocked_in_the_middle() {
  scene::Scene scene = empty_table();
  add_box(scene, "long", {0.36, 0.05, 0.06}, 0.6, 0.0);
  add_box(scene, "wide", {0.10, 0.10, 0.06}, 0.6, 0.08);
  return scene;
}

TEST(ExtendedModel, TheProblemHasGraspCandidates) {
  const predicates::SymbolicState state =
      predicates::compute_predicates(long_box_blocked_in_the_middle(), vertical_grasps());
  const std::string text = pddl::write_problem(make_problem(state, {0, 1}, {0}, {}));
  EXPECT_THAT(text, HasSubstr("(:domain table-clearing-extended)"));
  EXPECT_THAT(text, HasSubstr("g5 - gpose"));
  EXPECT_THAT(text, Not(HasSubstr("g6")));
  EXPECT_THAT(text, HasSubstr("(block_grasp o1 o0 g1)"));
  EXPECT_THAT(text, Not(HasSubstr("(block_grasp o1 o0 g4)")));
  EXPECT_THAT(text, HasSubstr("(grasp_unavailable o1 g1)"));  // too wide: every candidate
  EXPECT_THAT(text, HasSubstr("(grasp_unavailable o1 g5)"));
  // g4 (free) dominates g1..g3 (blocked) and g5 (free too, a later index): only g4 is offered.
  for (const char* g : {"g1", "g2", "g3", "g5"}) {
    EXPECT_THAT(text, HasSubstr("(grasp_unavailable o0 " + std::string(g) + ")"));
  }
  EXPECT_THAT(text, Not(HasSubstr("(grasp_unavailable o0 g4)")));
  EXPECT_THAT(text, HasSubstr("dir8 - dir"));
  // g4 unreachable: g5 is offered in its place.
  ReachabilityFacts facts;
  facts.candidate_unfeasible = {{0, 3}};
  const std::string replan = pddl::write_problem(make_problem(state, {0, 1}, {0}, facts));
  EXPECT_THAT(replan, HasSubstr("(ik_unfeasible_grasp o0 g4)"));
  EXPECT_THAT(replan, Not(HasSubstr("(grasp_unavailable o0 g5)")));
  EXPECT_THAT(replan, HasSubstr("(grasp_unavailable o0 g1)"));
}

TEST(ExtendedModel, ALongObjectIsGraspedOffCentreWhereThePapersModelMustPushFirst) {
  const scene::Scene scene = long_box_blocked_in_the_middle();
  ScenePlanOptions options;
  options.goal = {0};
  const ScenePlan extended =
      plan_scene(predicates::compute_predicates(scene, ActionModel::extended()), options);
  ASSERT_EQ(extended.status, planner::SearchStatus::Solved);
  EXPECT_EQ(extended.cost, 1);
  ASSERT_EQ(extended.steps.size(), 1u);
  EXPECT_EQ(extended.steps[0].action, "grasp");
  EXPECT_EQ(extended.steps[0].grasp, 3)
      << pddl_text(extended.steps[0]);
  const ScenePlan paper = plan_scene(predicates::compute_predicates(scene), options);
  ASSERT_EQ(paper.status, planner::SearchStatus::Solved);
  EXPECT_GE(paper.cost, 2);
  EXPECT_EQ(paper.steps.back().grasp, -1);
  EXPECT_EQ(pddl_text(paper.steps.back()), "(grasp o0)");
}

TEST(ExtendedModel, TheLoopExecutesTheCandidateThePlanChose) {
  const scene::Scene scene = long_box_blocked_in_the_middle();
  ClearingOptions options;
  options.check_reachability = false;
  options.actions = ActionModel::extended();
  sim::KinematicExecutor executor(scene, {});
  const ClearingResult r = run_clearing(executor, options);
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0].pddl, "(grasp o0 g4)");
  ASSERT_EQ(r.left.size(), 1u);
  EXPECT_EQ(r.left[0].id, "wide");
  EXPECT_THAT(r.left[0].reason, HasSubstr("ungraspable"));
  options.actions = ActionModel::paper();
  sim::KinematicExecutor paper_executor(scene, {});
  EXPECT_GE(run_clearing(paper_executor, options).steps.size(), 2u);
}

TEST(ExtendedModel, AnObjectLeftNamesTheCandidatesThatFailed) {
  const predicates::SymbolicState state =
      predicates::compute_predicates(long_box_blocked_in_the_middle(), vertical_grasps());
  ReachabilityFacts facts;
  for (int g = 0; g < 5; ++g) facts.candidate_unfeasible.emplace(0, g);
  // Still removable: a push moves it, and its reachability facts no longer hold.
  EXPECT_TRUE(removability(state, facts).removable[0]);
  // With every push unreachable too it is not.
  for (int k = 0; k < state.push_directions(); ++k) facts.push_unfeasible.emplace(0, k);
  const Removability cannot = removability(state, facts);
  EXPECT_FALSE(cannot.removable[0]);
  EXPECT_EQ(why_not_removable(state, 0, cannot, facts),
            "grasp unreachable in every candidate (g1, g2, g3, g4, g5)");
  facts.candidate_unfeasible.erase({0, 3});
  facts.candidate_unfeasible.erase({0, 4});
  facts.candidate_unfeasible.erase({0, 0});
  // Some candidates reachable: only the others are named.
  const std::string why = why_not_removable(state, 0, removability(state, facts), facts);
  EXPECT_THAT(why, HasSubstr("grasp unreachable in g2, g3 of 5 candidates"));
  // A blocker that cannot be moved says why: the wide box, with its pushes unreachable.
  for (int k = 0; k < state.push_directions(); ++k) facts.push_unfeasible.emplace(1, k);
  facts.candidate_unfeasible.emplace(0, 3);
  facts.candidate_unfeasible.emplace(0, 4);
  facts.candidate_unfeasible.erase({0, 0});
  facts.candidate_unfeasible.erase({0, 1});
  facts.candidate_unfeasible.erase({0, 2});
  EXPECT_EQ(why_not_removable(state, 0, removability(state, facts), facts),
            "grasp unreachable in g4, g5 of 5 candidates, blocked by wide (too wide to grasp)");
}

}  // namespace
}  // namespace tabula::clearing
