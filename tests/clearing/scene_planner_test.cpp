// From a symbolic state to PDDL and a plan: the problem's facts, independent groups, dropped
// goals, and the external-planner path with `tabula solve` as the IPC planner.
#include "tabula/clearing/scene_planner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "tabula/clearing/pddl_problem.hpp"
#include "tabula/pddl/writer.hpp"

namespace tabula::clearing {
namespace {

using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::Not;

/// n objects, every push offered with the given cost and no blockers, every object graspable.
predicates::SymbolicState free_objects(int n, predicates::Cost push_cost = 1) {
  predicates::SymbolicState s;
  s.objects.resize(static_cast<std::size_t>(n));
  s.grasps.resize(static_cast<std::size_t>(n));
  s.pushes.resize(static_cast<std::size_t>(n));
  for (int o = 0; o < n; ++o) {
    s.objects[static_cast<std::size_t>(o)].id = "obj" + std::to_string(o);
    s.grasps[static_cast<std::size_t>(o)].graspable = true;
    for (predicates::PushOption& p : s.pushes[static_cast<std::size_t>(o)]) {
      p.offered = true;
      p.cost = push_cost;
      p.length = 0.05;
    }
  }
  return s;
}

std::vector<std::string> init_lines(const pddl::Problem& p) {
  std::vector<std::string> out;
  for (const pddl::Atom& a : p.init) out.push_back(pddl::write_atom(a));
  return out;
}

TEST(PddlProblem, WritesTheFactsOfTheGivenObjectsOnly) {
  predicates::SymbolicState s = free_objects(3);
  s.on = {{1, 0}};
  s.grasps[0].blockers = {2};
  s.pushes[2][1].blockers = {0};
  s.pushes[2][3].offered = false;
  s.grasps[1].graspable = false;
  ReachabilityFacts ik;
  ik.grasp_unfeasible = {2};
  const pddl::Problem all = make_problem(s, {0, 1, 2}, {0, 2}, ik);
  const auto lines = init_lines(all);
  EXPECT_THAT(lines, Contains("(on o1 o0)"));
  EXPECT_THAT(lines, Contains("(block_grasp o2 o0)"));
  EXPECT_THAT(lines, Contains("(block_push o0 o2 dir2)"));
  EXPECT_THAT(lines, Contains("(push_unavailable o2 dir4)"));
  EXPECT_THAT(lines, Contains("(ungraspable o1)"));
  EXPECT_THAT(lines, Contains("(ik_unfeasible_grasp o2)"));
  EXPECT_EQ(all.function_values.size(), 3u * 4u + 1u);  // push-cost for all, and total-cost
  EXPECT_EQ(pddl::write_condition(all.goal), "(and (removed o0) (removed o2))");

  const pddl::Problem part = make_problem(s, {0, 2}, {0}, {});
  EXPECT_THAT(init_lines(part), Not(Contains("(on o1 o0)")));
  EXPECT_EQ(part.objects.size(), 2u + 4u);
}

TEST(PddlProblem, IndependentGroupsFollowEveryKindOfFact) {
  predicates::SymbolicState s = free_objects(6);
  s.on = {{1, 0}};              // 0-1
  s.grasps[3].blockers = {2};   // 2-3
  s.pushes[5][0].blockers = {3};  // 3-5
  EXPECT_THAT(independent_groups(s),
              ElementsAre(ElementsAre(0, 1), ElementsAre(2, 3, 5), ElementsAre(4)));
}

TEST(ScenePlanner, PlansGroupsSeparatelyAndAddsTheirCosts) {
  predicates::SymbolicState s = free_objects(4, 5);
  s.grasps[1].blockers = {0};
  s.grasps[0].blockers = {1};  // a cycle: one of them must be pushed
  s.pushes[0][2].cost = 2;
  const ScenePlan plan = plan_scene(s, ScenePlanOptions{});
  ASSERT_EQ(plan.status, planner::SearchStatus::Solved);
  EXPECT_EQ(plan.cost, 4 + 2);  // four grasps and the cheapest push that breaks the cycle
  EXPECT_TRUE(plan.optimal);
  EXPECT_EQ(plan.groups_planned, 3);
  ASSERT_FALSE(plan.steps.empty());
  EXPECT_EQ(plan.steps[0].action, "push");
  EXPECT_EQ(plan.steps[0].object, 0);
  EXPECT_EQ(plan.steps[0].direction, 2);
  EXPECT_EQ(plan.steps[0].cost, 2);
}

TEST(ScenePlanner, UngraspableObjectsAreDroppedButStayObstacles) {
  predicates::SymbolicState s = free_objects(2, 3);
  s.grasps[0].graspable = false;
  s.grasps[0].reason = "wider than the gripper opening";
  s.grasps[1].blockers = {0};
  const ScenePlan plan = plan_scene(s, ScenePlanOptions{});
  ASSERT_EQ(plan.status, planner::SearchStatus::Solved);
  EXPECT_THAT(plan.goal, ElementsAre(1));
  ASSERT_EQ(plan.dropped.size(), 1u);
  EXPECT_EQ(plan.dropped[0].first, 0);
  EXPECT_EQ(plan.dropped[0].second, "ungraspable: wider than the gripper opening");
  EXPECT_EQ(plan.cost, 1 + 3);  // push the wide object (or o1) out of the way, grasp o1
}

TEST(ScenePlanner, GoalSubsetLeavesOtherGroupsAlone) {
  predicates::SymbolicState s = free_objects(3);
  ScenePlanOptions options;
  options.goal = {2};
  const ScenePlan plan = plan_scene(s, options);
  EXPECT_EQ(plan.cost, 1);
  EXPECT_EQ(plan.groups_planned, 1);
  ASSERT_EQ(plan.steps.size(), 1u);
  EXPECT_EQ(plan.steps[0].object, 2);
}

TEST(ScenePlanner, BlockedStackIsReportedUnsolvable) {
  predicates::SymbolicState s = free_objects(2);
  s.on = {{1, 0}};
  s.grasps[1].graspable = false;  // the top cannot be removed, so the bottom cannot either
  ScenePlanOptions options;
  options.goal = {0};
  const ScenePlan plan = plan_scene(s, options);
  EXPECT_EQ(plan.status, planner::SearchStatus::Unsolvable);
  EXPECT_TRUE(plan.steps.empty());
}

TEST(ScenePlanner, ExternalPlannerFollowingTheIpcConventionGivesTheSameCost) {
  predicates::SymbolicState s = free_objects(3, 4);
  s.grasps[1].blockers = {0, 2};
  s.grasps[0].blockers = {1};
  ScenePlanOptions options;
  options.planner_command = std::string("'") + TABULA_BIN + "' solve";
  const ScenePlan external = plan_scene(s, options);
  const ScenePlan internal = plan_scene(s, ScenePlanOptions{});
  ASSERT_EQ(external.status, planner::SearchStatus::Solved);
  EXPECT_EQ(external.cost, internal.cost);
  EXPECT_FALSE(external.optimal);  // an external planner's word is not taken for it
}

TEST(ScenePlanner, FailingExternalPlannerIsAnErrorWithItsLastWords) {
  ScenePlanOptions options;
  options.planner_command = "false";
  EXPECT_THROW(plan_scene(free_objects(1), options), std::runtime_error);
  options.planner_command = "sh -c 'echo cannot parse domain >&2; exit 31' --";
  try {
    plan_scene(free_objects(1), options);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("failed (exit 31): cannot parse domain"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace tabula::clearing
