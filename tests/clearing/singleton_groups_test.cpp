// plan_scene on many groups of one object (objects apart): each planned once per distinct
// problem under one name must give exactly what planning every group on its own gives — the
// same steps (with the object's own name), costs, optimality and expanded count.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tabula/clearing/pddl_problem.hpp"
#include "tabula/clearing/scene_planner.hpp"
#include "tabula/planner/planner.hpp"

namespace tabula::clearing {
namespace {

// Singletons of several kinds: pushes offered or not, cheap or dear, IK facts, ungraspable.
predicates::SymbolicState mixed_singletons(int n) {
  predicates::SymbolicState s;
  s.objects.resize(static_cast<std::size_t>(n));
  s.grasps.resize(static_cast<std::size_t>(n));
  s.pushes.resize(static_cast<std::size_t>(n));
  for (int o = 0; o < n; ++o) {
    const auto i = static_cast<std::size_t>(o);
    s.objects[i].id = "obj" + std::to_string(o);
    s.grasps[i].graspable = o % 11 != 5;
    for (int d = 0; d < predicates::kPushDirections; ++d) {
      predicates::PushOption& p = s.pushes[i][static_cast<std::size_t>(d)];
      p.offered = (o + d) % 3 != 0;
      p.cost = 1 + (o * 7 + d) % 4 * 33;
      p.length = 0.05;
    }
  }
  return s;
}

TEST(SingletonGroups, PlannedOnceEachKindSameAsEachGroupAlone) {
  const int n = 60;
  const predicates::SymbolicState state = mixed_singletons(n);
  ScenePlanOptions options;
  for (int o = 0; o < n; o += 4) options.reachability.grasp_unfeasible.insert(o);
  for (int o = 1; o < n; o += 5) options.reachability.push_unfeasible.insert({o, o % 4});
  const ScenePlan plan = plan_scene(state, options);
  ASSERT_EQ(plan.status, planner::SearchStatus::Solved);

  // The reference: every group planned on its own, as plan_scene did before.
  const pddl::Domain domain = load_domain();
  std::vector<std::string> expected_steps;
  planner::Cost expected_cost = 0;
  std::uint64_t expected_expanded = 0;
  int groups = 0;
  for (int o = 0; o < n; ++o) {
    if (!state.grasps[static_cast<std::size_t>(o)].graspable) continue;
    const planner::PlannerResult r =
        planner::plan(domain, make_problem(state, {o}, {o}, options.reachability), options.planner);
    ASSERT_EQ(r.status, planner::SearchStatus::Solved) << o;
    for (const planner::PlanStep& step : r.plan) {
      std::string text = "(" + step.action;
      for (const std::string& arg : step.args) text += " " + arg;
      expected_steps.push_back(text + ")");
    }
    expected_cost += r.cost;
    expected_expanded += r.statistics.expanded;
    ++groups;
  }
  std::vector<std::string> steps;
  for (const PlannedStep& step : plan.steps) steps.push_back(pddl_text(step));
  EXPECT_EQ(steps, expected_steps);
  EXPECT_EQ(plan.cost, expected_cost);
  EXPECT_EQ(plan.expanded, expected_expanded);
  EXPECT_EQ(plan.groups_planned, groups);
  EXPECT_TRUE(plan.optimal);
  // Pushes were needed somewhere (an IK-unfeasible grasp), so the plans are not all one grasp.
  EXPECT_GT(plan.steps.size(), static_cast<std::size_t>(groups));
}

}  // namespace
}  // namespace tabula::clearing
