// The replans of a decision reuse the grounding of the plan before (PlanningContext,
// planner::ReusableGrounder) and give exactly what grounding anew gives: on generated scenes,
// with random IK failures added as Algorithm 1 adds them (the first action of the plan found
// unreachable) and objects dropped from the goal, the kept grounding's task is the task grounded
// from the rebuilt problem, field by field, and the plans are the same. Also why the failed
// action cannot simply be removed from the task: a push deletes the reachability facts.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "support/bundled_scenes.hpp"
#include "support/same_task.hpp"
#include "tabula/clearing/clearing_loop.hpp"
#include "tabula/clearing/pddl_problem.hpp"
#include "tabula/clearing/scene_planner.hpp"
#include "tabula/planner/grounding.hpp"
#include "tabula/planner/reusable_grounder.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/generate.hpp"
#include "tabula/scene/scene_io.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace tabula::clearing {
namespace {

/// Scenes: this many seeds, of kMinObjects + (seed mod kObjectSpread) objects each.
constexpr int kSeeds = 16;
constexpr int kMinObjects = 6;
constexpr int kObjectSpread = 7;
/// Replans per group at most (each adds a fact or drops an object).
constexpr int kMaxRounds = 8;
/// Chance that a round drops a goal object instead of adding an IK fact.
constexpr double kDropChance = 0.2;

void expect_same_plan(const planner::PlannerResult& fresh, const planner::PlannerResult& kept) {
  EXPECT_EQ(fresh.status, kept.status);
  EXPECT_EQ(fresh.cost, kept.cost);
  ASSERT_EQ(fresh.plan.size(), kept.plan.size());
  for (std::size_t i = 0; i < fresh.plan.size(); ++i) {
    EXPECT_EQ(fresh.plan[i].action, kept.plan[i].action) << i;
    EXPECT_EQ(fresh.plan[i].args, kept.plan[i].args) << i;
  }
  EXPECT_EQ(fresh.statistics.expanded, kept.statistics.expanded);
  EXPECT_EQ(fresh.statistics.generated, kept.statistics.generated);
}

TEST(ReusedGrounding, ReplansWithRandomIkFailuresGiveTheTaskAndPlanOfGroundingAnew) {
  const pddl::Domain domain = load_domain();
  std::mt19937_64 rng(12);  // fixed: the same failures on every run
  int reused = 0;
  int facts_added = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    scene::GenerateOptions generate;
    generate.objects = kMinObjects + seed % kObjectSpread;
    generate.seed = static_cast<std::uint64_t>(seed);
    const predicates::SymbolicState state =
        predicates::compute_predicates(scene::generate_scene(generate));
    for (const std::vector<int>& group : independent_groups(state)) {
      planner::ReusableGrounder grounder(domain, reachability_predicates());
      std::vector<int> goal;
      for (int o : group) {
        if (state.grasps[static_cast<std::size_t>(o)].graspable) goal.push_back(o);
      }
      ReachabilityFacts facts;
      for (int round = 0; round < kMaxRounds && !goal.empty(); ++round) {
        SCOPED_TRACE("seed " + std::to_string(seed) + ", group of o" + std::to_string(group[0]) +
                     ", round " + std::to_string(round));
        // The problem rebuilt and grounded anew (as before), and through the kept grounding.
        const pddl::Problem problem = make_problem(state, group, goal, facts);
        const planner::Task fresh_task = planner::ground(domain, problem);
        const planner::Task kept_task = grounder.ground(problem);
        if (round > 0) {
          EXPECT_TRUE(grounder.reused());
          reused += grounder.reused() ? 1 : 0;
        }
        test::expect_same_task(fresh_task, kept_task);
        const planner::PlannerResult fresh = planner::plan(fresh_task);
        const planner::PlannerResult kept = planner::plan(kept_task);
        expect_same_plan(fresh, kept);
        if (fresh.status != planner::SearchStatus::Solved || fresh.plan.empty()) break;
        // Algorithm 1: the plan's first action is unreachable (or an object is dropped).
        if (std::bernoulli_distribution(kDropChance)(rng)) {
          goal.erase(goal.begin() + static_cast<std::ptrdiff_t>(
                                         std::uniform_int_distribution<std::size_t>(
                                             0, goal.size() - 1)(rng)));
          continue;
        }
        const planner::PlanStep& first = fresh.plan.front();
        const int object = std::stoi(first.args[0].substr(1));
        if (first.action == "grasp") {
          facts.grasp_unfeasible.insert(object);
        } else {
          facts.push_unfeasible.emplace(object, std::stoi(first.args[1].substr(3)) - 1);
        }
        ++facts_added;
      }
    }
  }
  // The test exercised what it is about.
  EXPECT_GT(reused, 50);
  EXPECT_GT(facts_added, 40);
}

/// One object, every push offered (cost 5), graspable, nothing blocking.
predicates::SymbolicState lone_object() {
  predicates::SymbolicState s;
  s.objects.resize(1);
  s.objects[0].id = "cube";
  s.grasps.resize(1);
  s.grasps[0].graspable = true;
  s.pushes.resize(1);
  for (predicates::PushOption& p : s.pushes[0]) {
    p.offered = true;
    p.cost = 5;
    p.length = 0.05;
  }
  return s;
}

std::vector<std::string> operator_names(const planner::Task& task) {
  std::vector<std::string> names;
  for (const planner::Operator& op : task.operators) names.push_back(op.name);
  return names;
}

// The unreachable grasp is not removed: a push deletes (ik_unfeasible_grasp o0), so the plan
// is push, then grasp. The pushes, which changed nothing the task cared about before (no
// blocks, no reachability facts), are operators now. Removing "grasp o0" would leave no plan.
TEST(ReusedGrounding, AnUnreachableGraspIsPushedIntoReachNotRemoved) {
  const pddl::Domain domain = load_domain();
  const predicates::SymbolicState state = lone_object();
  planner::ReusableGrounder grounder(domain, reachability_predicates());
  const planner::Task before = grounder.ground(make_problem(state, {0}, {0}, {}));
  EXPECT_EQ(operator_names(before), std::vector<std::string>{"grasp o0"});
  ReachabilityFacts facts;
  facts.grasp_unfeasible = {0};
  const pddl::Problem problem = make_problem(state, {0}, {0}, facts);
  const planner::Task after = grounder.ground(problem);
  EXPECT_TRUE(grounder.reused());
  test::expect_same_task(planner::ground(domain, problem), after);
  EXPECT_EQ(operator_names(after), (std::vector<std::string>{"grasp o0", "push o0 dir1",
                                                             "push o0 dir2", "push o0 dir3",
                                                             "push o0 dir4"}));
  const planner::PlannerResult r = planner::plan(after);
  ASSERT_EQ(r.status, planner::SearchStatus::Solved);
  EXPECT_EQ(r.cost, 6);
  ASSERT_EQ(r.plan.size(), 2u);
  EXPECT_EQ(r.plan[0].action, "push");
  EXPECT_EQ(r.plan[1].action, "grasp");
}

// With no push offered, nothing can make the grasp reachable again: the fact is static in
// effect, and the grounding drops the grasp (what removing the operator would do).
TEST(ReusedGrounding, AnUnreachableGraspThatNoPushCanFixIsDropped) {
  const pddl::Domain domain = load_domain();
  predicates::SymbolicState state = lone_object();
  for (predicates::PushOption& p : state.pushes[0]) p.offered = false;
  planner::ReusableGrounder grounder(domain, reachability_predicates());
  (void)grounder.ground(make_problem(state, {0}, {0}, {}));
  ReachabilityFacts facts;
  facts.grasp_unfeasible = {0};
  const planner::Task after = grounder.ground(make_problem(state, {0}, {0}, facts));
  EXPECT_TRUE(grounder.reused());
  EXPECT_TRUE(after.operators.empty());
  EXPECT_EQ(planner::plan(after).status, planner::SearchStatus::Unsolvable);
}

// The loop: reach_replan.json's first decision finds two pushes unreachable (two replans);
// each replan reuses the grounding kept from the plan before, and the loop's choices are the
// documented ones (clearing_loop_test.cpp).
TEST(ReusedGrounding, TheLoopsReplansReuseTheGrounding) {
  sim::KinematicExecutor executor(
      scene::read_scene_file(test::bundled_scene_path("reach_replan.json")), {});
  const ClearingResult r = run_clearing(executor, {});
  ASSERT_FALSE(r.steps.empty());
  EXPECT_EQ(r.steps[0].replans, 2);
  EXPECT_EQ(r.steps[0].facts_added.size(), 2u);
  EXPECT_EQ(r.steps[0].groundings_reused, 2);
  EXPECT_GT(r.steps[0].parse_ms, 0.0);  // the run's first plan read the domain
  for (std::size_t i = 1; i < r.steps.size(); ++i) {
    EXPECT_EQ(r.steps[i].parse_ms, 0.0) << "step " << r.steps[i].index;  // and no other did
  }
  EXPECT_GT(r.steps[0].ground_ms, 0.0);
  EXPECT_GT(r.steps[0].search_ms, 0.0);
  EXPECT_LE(r.steps[0].parse_ms + r.steps[0].ground_ms + r.steps[0].search_ms,
            r.steps[0].planning_ms);
}

}  // namespace
}  // namespace tabula::clearing
