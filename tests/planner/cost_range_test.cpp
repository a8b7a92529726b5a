// The planner's action cost range 0..kMaxActionCost (task.hpp): costs beyond it are unsupported
// (naming the action and the value), costs at its top give exact plan costs, and the validator
// and the plan reader sum with checked arithmetic.
#include <gtest/gtest.h>

#include <string>

#include "tabula/pddl/parser.hpp"
#include "tabula/planner/grounding.hpp"
#include "tabula/planner/plan.hpp"
#include "tabula/planner/planner.hpp"
#include "tabula/planner/validator.hpp"

namespace tabula::planner {
namespace {

/// Two steps (a o1) (a o2) reach the goal; each costs (c o), given in the problem.
const std::string kDomain =
    "(define (domain d) (:requirements :action-costs)\n"
    "  (:predicates (done ?x)) (:functions (total-cost) (c ?x))\n"
    "  (:action a :parameters (?x) :precondition (not (done ?x))\n"
    "   :effect (and (done ?x) (increase (total-cost) (c ?x)))))\n";

pddl::Problem problem_with_costs(const pddl::Domain& domain, const std::string& cost) {
  return pddl::parse_problem(
      "(define (problem p) (:domain d) (:objects o1 o2)\n"
      "  (:init (= (c o1) " + cost + ") (= (c o2) " + cost + "))\n"
      "  (:goal (and (done o1) (done o2))) (:metric minimize (total-cost)))",
      domain, "p.pddl");
}

TEST(CostRange, TheTopOfTheRangeGivesExactCosts) {
  const pddl::Domain domain = pddl::parse_domain(kDomain);
  const pddl::Problem problem = problem_with_costs(domain, std::to_string(kMaxActionCost));
  const PlannerResult r = plan(domain, problem);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.cost, 2 * kMaxActionCost);
  const ValidationResult v = validate_plan(domain, problem, r.plan, r.cost);
  EXPECT_TRUE(v.valid) << v.error;
  EXPECT_EQ(v.cost, 2 * kMaxActionCost);
}

TEST(CostRange, CostsBeyondTheRangeAreUnsupported) {
  const pddl::Domain domain = pddl::parse_domain(kDomain);
  for (const std::string& cost : {std::to_string(kMaxActionCost + 1),
                                  std::string("4611686018427387904"),  // 2^62
                                  std::string("9223372036854775807")}) {
    SCOPED_TRACE(cost);
    const pddl::Problem problem = problem_with_costs(domain, cost);
    try {
      ground(domain, problem);
      FAIL() << "no error";
    } catch (const GroundingError& e) {
      EXPECT_TRUE(e.unsupported());
      EXPECT_EQ(std::string(e.what()), "domain.pddl:4:27: action (a o1) costs " + cost +
                                           ", outside the planner's range 0..2147483647 "
                                           "(not supported)");
    }
  }
}

TEST(CostRange, ConstantCostsAreCheckedToo) {
  const pddl::Domain domain = pddl::parse_domain(
      "(define (domain d) (:requirements :action-costs) (:predicates (p)) (:functions (total-cost))\n"
      "  (:action a :parameters () :effect (and (p) (increase (total-cost) 2147483648))))");
  const pddl::Problem problem = pddl::parse_problem(
      "(define (problem p) (:domain d) (:goal (p)) (:metric minimize (total-cost)))", domain);
  try {
    ground(domain, problem);
    FAIL() << "no error";
  } catch (const GroundingError& e) {
    EXPECT_TRUE(e.unsupported());
    EXPECT_NE(std::string(e.what()).find("action (a) costs 2147483648"), std::string::npos)
        << e.what();
  }
}

TEST(CostRange, CheckTaskRejectsCostsOutsideTheRange) {
  Task task;
  task.facts.push_back(Fact{"(p)", false});
  task.goal = {0};
  Operator op;
  op.name = "a";
  op.add = {0};
  op.cost = kMaxActionCost;
  task.operators.push_back(op);
  EXPECT_NO_THROW(check_task(task));
  task.operators[0].cost = kMaxActionCost + 1;
  EXPECT_THROW(check_task(task), std::invalid_argument);
}

TEST(CostRange, TheValidatorSumsWithCheckedArithmetic) {
  // The validator reads the AST directly, so it sees costs the grounder would refuse.
  const pddl::Domain domain = pddl::parse_domain(kDomain);
  const pddl::Problem problem = problem_with_costs(domain, "4611686018427387904");  // 2^62
  const std::vector<PlanStep> steps = {{"a", {"o1"}}, {"a", {"o2"}}};
  const ValidationResult v = validate_plan(domain, problem, steps);
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.failed_step, 1);
  EXPECT_EQ(v.error, "step 2 (a o2): the plan's cost exceeds the 64-bit integer range (9.2e18)");
}

TEST(CostRange, ValidatorMessagesCutLongNames) {
  const pddl::Domain domain = pddl::parse_domain(kDomain);
  const pddl::Problem problem = problem_with_costs(domain, "1");
  const std::string long_name(100'000, 'x');
  const ValidationResult v = validate_plan(domain, problem, {{long_name, {long_name}}});
  const std::string cut = std::string(40, 'x') + "\u2026";
  EXPECT_EQ(v.error, "step 1 (" + cut + " " + cut + "): unknown action " + cut);
}

}  // namespace
}  // namespace tabula::planner
