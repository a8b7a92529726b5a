// PlannerOptions::incumbent and SearchOptions::cost_bound: a known plan checked (and repaired)
// on the grounded task bounds A* without changing the plan it finds; a wrong one is rejected;
// past the time limit a valid one is the result (not optimal).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tabula/pddl/parser.hpp"
#include "tabula/planner/grounding.hpp"
#include "tabula/planner/heuristic.hpp"
#include "tabula/planner/plan.hpp"
#include "tabula/planner/planner.hpp"
#include "tabula/planner/search.hpp"

namespace tabula::planner {
namespace {

// Two objects to take. `a` is ok at once; `b` is made ok for 3, or taken the long way for 10:
// the optimal plan costs 1 + 3 + 1 = 5. Poses are static: `take a g1` does not exist (only
// a g2 is free), so a plan naming it is repaired to `take a g2`.
constexpr const char* kDomain = R"(
(define (domain t)
 (:requirements :typing :action-costs)
 (:types obj pose)
 (:predicates (removed ?o - obj) (free ?o - obj ?g - pose) (ok ?o - obj))
 (:functions (total-cost) - number (ok-cost ?o - obj) - number)
 (:action make_ok :parameters (?o - obj)
  :effect (and (ok ?o) (increase (total-cost) (ok-cost ?o))))
 (:action take :parameters (?o - obj ?g - pose)
  :precondition (and (free ?o ?g) (ok ?o))
  :effect (and (removed ?o) (increase (total-cost) 1)))
 (:action take_long :parameters (?o - obj)
  :effect (and (removed ?o) (increase (total-cost) 10))))
)";

constexpr const char* kProblem = R"(
(define (problem p) (:domain t)
 (:objects a b - obj g1 g2 - pose)
 (:init (ok a) (free a g2) (free b g1) (= (ok-cost a) 3) (= (ok-cost b) 3) (= (total-cost) 0))
 (:goal (and (removed a) (removed b)))
 (:metric minimize (total-cost)))
)";

constexpr Cost kOptimalCost = 5;
constexpr Cost kLongWayCost = 11;  // take a g2, take_long b

/// "(a x) (b y)": steps written on one line (the IPC form has one a line).
std::vector<PlanStep> steps(std::string text) {
  for (std::size_t at = text.find(") ("); at != std::string::npos; at = text.find(") (", at)) {
    text[at + 1] = '\n';
  }
  return parse_ipc_plan(text, "incumbent");
}

class IncumbentTest : public ::testing::Test {
 protected:
  IncumbentTest()
      : domain_(pddl::parse_domain(kDomain, "t.pddl")),
        problem_(pddl::parse_problem(kProblem, domain_, "p.pddl")),
        task_(ground(domain_, problem_)),
        unbounded_(plan(task_)) {}

  PlannerResult plan_with(const std::string& incumbent, PlannerOptions options = {}) const {
    options.incumbent = steps(incumbent);
    return plan(task_, options);
  }

  pddl::Domain domain_;
  pddl::Problem problem_;
  Task task_;
  PlannerResult unbounded_;
};

TEST_F(IncumbentTest, TheTaskWithoutAnIncumbent) {
  ASSERT_EQ(unbounded_.status, SearchStatus::Solved);
  EXPECT_EQ(unbounded_.cost, kOptimalCost);
  EXPECT_TRUE(unbounded_.optimal);
  EXPECT_EQ(unbounded_.incumbent, IncumbentUse::None);
}

TEST_F(IncumbentTest, AValidIncumbentNeverChangesThePlanFound) {
  for (const std::string incumbent :
       {"(take a g2) (take_long b)", "(take_long a) (take_long b)",
        "(make_ok b) (take b g1) (take a g2)"}) {
    const PlannerResult r = plan_with(incumbent);
    ASSERT_EQ(r.status, SearchStatus::Solved) << incumbent;
    EXPECT_EQ(r.incumbent, IncumbentUse::Bounded) << incumbent;
    EXPECT_EQ(r.plan, unbounded_.plan) << incumbent;
    EXPECT_EQ(r.cost, kOptimalCost) << incumbent;
    EXPECT_TRUE(r.optimal) << incumbent;
    EXPECT_EQ(r.statistics.expanded, unbounded_.statistics.expanded) << incumbent;
  }
  EXPECT_EQ(plan_with("(take a g2) (take_long b)").incumbent_cost, kLongWayCost);
}

TEST_F(IncumbentTest, WithTiesPrunedAnOptimalIncumbentIsProvenAndReturned) {
  PlannerOptions options;
  options.prune_incumbent_ties = true;
  const PlannerResult r = plan_with("(make_ok b) (take b g1) (take a g2)", options);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.incumbent, IncumbentUse::Proven);
  EXPECT_EQ(r.plan, steps("(make_ok b) (take b g1) (take a g2)"));
  EXPECT_EQ(r.cost, kOptimalCost);
  EXPECT_TRUE(r.optimal);
  // A worse incumbent: the search finds the optimal plan below its bound.
  const PlannerResult worse = plan_with("(take a g2) (take_long b)", options);
  EXPECT_EQ(worse.incumbent, IncumbentUse::Bounded);
  EXPECT_EQ(worse.cost, kOptimalCost);
}

TEST_F(IncumbentTest, AWrongIncumbentIsRejectedAndTheSearchRunsAsWithout) {
  for (const std::string incumbent :
       {"(take b g1) (take a g2)",              // b is not ok yet
        "(take a g2)",                          // the goal is not reached
        "(fly a) (take_long b)",                // no such action
        "(take a g2) (take_long b) (take a g2)"}) {  // a is taken twice: fine, but g2 after
    const PlannerResult r = plan_with(incumbent);
    if (incumbent == "(take a g2) (take_long b) (take a g2)") {
      // Taking a again is applicable (take has no precondition on removed): still a plan.
      EXPECT_EQ(r.incumbent, IncumbentUse::Bounded);
      EXPECT_EQ(r.incumbent_cost, kLongWayCost + 1);
      continue;
    }
    EXPECT_EQ(r.incumbent, IncumbentUse::Rejected) << incumbent;
    ASSERT_EQ(r.status, SearchStatus::Solved) << incumbent;
    EXPECT_EQ(r.plan, unbounded_.plan) << incumbent;
    EXPECT_EQ(r.cost, kOptimalCost) << incumbent;
    EXPECT_FALSE(check_incumbent(task_, steps(incumbent)).has_value()) << incumbent;
  }
}

TEST_F(IncumbentTest, AStepWhoseOperatorIsGoneIsRepairedWithTheSameActionOnTheSameObject) {
  // take a g1 was never grounded (a g1 is not free): take a g2 stands in for it.
  std::vector<OperatorId> operators;
  const std::optional<Cost> cost =
      check_incumbent(task_, steps("(take a g1) (make_ok b) (take b g1)"), &operators);
  ASSERT_TRUE(cost.has_value());
  EXPECT_EQ(*cost, kOptimalCost);
  EXPECT_EQ(plan_steps(task_, operators), steps("(take a g2) (make_ok b) (take b g1)"));
  // Repair takes an applicable operator only: take b needs ok b, whatever the pose.
  EXPECT_FALSE(check_incumbent(task_, steps("(take b g2) (take a g2)")).has_value());
}

TEST_F(IncumbentTest, OutOfTimeAValidIncumbentIsTheResultNotOptimal) {
  PlannerOptions options;
  options.search.time_limit_s = 0;
  const PlannerResult without = plan(task_, options);
  EXPECT_EQ(without.status, SearchStatus::OutOfTime);
  const PlannerResult r = plan_with("(take a g2) (take_long b)", options);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.incumbent, IncumbentUse::Returned);
  EXPECT_FALSE(r.optimal);
  EXPECT_EQ(r.cost, kLongWayCost);
  EXPECT_EQ(r.plan, steps("(take a g2) (take_long b)"));
  // A rejected one leaves the run out of time.
  const PlannerResult wrong = plan_with("(take a g2)", options);
  EXPECT_EQ(wrong.status, SearchStatus::OutOfTime);
  EXPECT_EQ(wrong.incumbent, IncumbentUse::Rejected);
}

TEST_F(IncumbentTest, IncumbentFirstReturnsAValidOneWithoutSearching) {
  PlannerOptions options;
  options.incumbent_first = true;
  options.search.algorithm = SearchAlgorithm::GreedyBestFirst;
  const PlannerResult r = plan_with("(take a g2) (take_long b)", options);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.incumbent, IncumbentUse::Returned);
  EXPECT_EQ(r.statistics.expanded, 0u);
  EXPECT_EQ(r.cost, kLongWayCost);
  EXPECT_FALSE(r.optimal);
  // Rejected: the greedy search runs.
  const PlannerResult wrong = plan_with("(fly a)", options);
  EXPECT_EQ(wrong.incumbent, IncumbentUse::Rejected);
  EXPECT_EQ(wrong.status, SearchStatus::Solved);
  EXPECT_GT(wrong.statistics.expanded, 0u);
}

TEST_F(IncumbentTest, TheSearchLooksForPlansCheaperThanItsCostBoundOnly) {
  for (const SearchAlgorithm algorithm :
       {SearchAlgorithm::AStar, SearchAlgorithm::GreedyBestFirst}) {
    SearchOptions options;
    options.algorithm = algorithm;
    std::unique_ptr<Heuristic> lmcut = make_heuristic("lmcut", task_);
    options.cost_bound = kOptimalCost;
    const SearchResult none = search(task_, *lmcut, options);
    EXPECT_EQ(none.status, SearchStatus::Unsolvable);
    EXPECT_GT(none.statistics.bound_pruned, 0u);
    options.cost_bound = kOptimalCost + 1;
    const SearchResult found = search(task_, *lmcut, options);
    ASSERT_EQ(found.status, SearchStatus::Solved);
    EXPECT_EQ(found.cost, kOptimalCost);
  }
  // A* within the bound: the same plan and expansions as without one.
  SearchOptions options;
  std::unique_ptr<Heuristic> lmcut = make_heuristic("lmcut", task_);
  const SearchResult free_run = search(task_, *lmcut, options);
  options.cost_bound = kOptimalCost + 1;
  const SearchResult bounded = search(task_, *lmcut, options);
  EXPECT_EQ(bounded.plan, free_run.plan);
  EXPECT_EQ(bounded.statistics.expanded, free_run.statistics.expanded);
}

}  // namespace
}  // namespace tabula::planner
