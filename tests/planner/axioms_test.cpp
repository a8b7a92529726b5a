// Axioms (derived predicates) in grounding, evaluation, search, heuristics and the validator, and
// auxiliary derived atoms for preconditions whose DNF would be too large.
#include "tabula/planner/axioms.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "support/pddl_files.hpp"
#include "tabula/pddl/parser.hpp"
#include "tabula/planner/grounding.hpp"
#include "tabula/planner/heuristic.hpp"
#include "tabula/planner/planner.hpp"
#include "tabula/planner/state.hpp"
#include "tabula/planner/validator.hpp"

namespace tabula::planner {
namespace {

test::LoadedProblem derived(const std::string& name) {
  return test::load("pddl/derived/" + name + "/domain.pddl", "pddl/derived/" + name + "/p01.pddl");
}

PlannerResult solve(const test::LoadedProblem& p, const std::string& heuristic) {
  PlannerOptions options;
  options.heuristic = heuristic;
  return plan(p.domain, p.problem, options);
}

FactId fact_named(const Task& task, const std::string& name) {
  for (std::size_t f = 0; f < task.facts.size(); ++f) {
    if (task.facts[f].name == name) return static_cast<FactId>(f);
  }
  ADD_FAILURE() << "no fact " << name;
  return 0;
}

TEST(Axioms, RecursiveRuleInTheGoalSolvesOptimally) {
  const test::LoadedProblem p = derived("reach");
  const Task task = ground(p.domain, p.problem);
  EXPECT_TRUE(task.has_axioms());
  EXPECT_TRUE(task.facts[fact_named(task, "(reachable d)")].derived);
  for (const char* h : {"hmax", "blind"}) {
    SCOPED_TRACE(h);
    const PlannerResult r = solve(p, h);
    ASSERT_EQ(r.status, SearchStatus::Solved);
    EXPECT_EQ(r.cost, 6);  // home-a-b-d, worked out in reach-p01.pddl
    EXPECT_TRUE(r.optimal);
    ASSERT_EQ(r.plan.size(), 3u);
    EXPECT_EQ(format_step(r.plan.back()), "(build b d)");
    EXPECT_TRUE(validate_plan(p.domain, p.problem, r.plan, r.cost).valid);
  }
}

TEST(Axioms, InitialStateHoldsWhatTheAxiomsDerive) {
  const test::LoadedProblem p = derived("reach");
  const Task task = ground(p.domain, p.problem);
  const PackedState s = initial_state(task);
  EXPECT_TRUE(holds(s, fact_named(task, "(reachable home)")));
  EXPECT_FALSE(holds(s, fact_named(task, "(reachable a)")));
  // After building home-a and a-b, a and b are reachable, d is not.
  PackedState next(s.size()), after(s.size());
  AxiomEvaluator axioms(task);
  const auto op_named = [&](const std::string& name) -> const Operator& {
    return *std::find_if(task.operators.begin(), task.operators.end(),
                         [&](const Operator& o) { return o.name == name; });
  };
  apply(op_named("build home a"), s, next);
  axioms.evaluate(next);
  apply(op_named("build a b"), next, after);
  axioms.evaluate(after);
  EXPECT_TRUE(holds(after, fact_named(task, "(reachable b)")));
  EXPECT_FALSE(holds(after, fact_named(task, "(reachable d)")));
}

TEST(Axioms, StratifiedNegationInGoalAndPrecondition) {
  const test::LoadedProblem p = derived("fire");
  const Task task = ground(p.domain, p.problem);
  EXPECT_FALSE(task.derived_negations.empty());
  // safe is computed one layer above danger.
  const FactId safe = fact_named(task, "(safe r1)");
  const auto axiom = std::find_if(task.axioms.begin(), task.axioms.end(),
                                  [&](const Axiom& a) { return a.head == safe; });
  ASSERT_NE(axiom, task.axioms.end());
  EXPECT_EQ(axiom->layer, 1);
  const PlannerResult r = solve(p, "hmax");
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.cost, 3);
  EXPECT_EQ(std::count_if(r.plan.begin(), r.plan.end(),
                          [](const PlanStep& s) { return s.action == "raise-alarm"; }),
            1);
  EXPECT_TRUE(validate_plan(p.domain, p.problem, r.plan, r.cost).valid);
}

TEST(Axioms, LmcutRefusesAxiomsNamingTheConstruct) {
  const test::LoadedProblem p = derived("reach");
  const Task task = ground(p.domain, p.problem);
  try {
    make_heuristic("lmcut", task);
    FAIL() << "lmcut accepted axioms";
  } catch (const UnsupportedTask& e) {
    EXPECT_EQ(e.construct(), "derived predicates");
    EXPECT_STREQ(e.what(), "the lmcut heuristic does not support derived predicates; use hmax");
  }
}

TEST(Axioms, PlannerFallsBackWhenAsked) {
  const test::LoadedProblem p = derived("reach");
  PlannerOptions options;
  EXPECT_THROW(plan(p.domain, p.problem, options), UnsupportedTask);
  options.fallback_heuristic = "hmax";
  const PlannerResult r = plan(p.domain, p.problem, options);
  EXPECT_EQ(r.heuristic, "hmax");
  EXPECT_EQ(r.fallback_reason, "derived predicates");
  EXPECT_EQ(r.cost, 6);
}

TEST(Axioms, HmaxCountsAxiomsAsFreeAndStaysBelowTheOptimum) {
  const test::LoadedProblem p = derived("reach");
  const Task task = ground(p.domain, p.problem);
  const auto h = make_heuristic("hmax", task);
  // The most expensive link on the cheapest path costs 2 and h^max takes the max along a chain:
  // hmax(reachable d) = max over the chain = ... at most the optimum 6, at least one link (2).
  const Cost value = h->evaluate(initial_state(task));
  EXPECT_GE(value, 2);
  EXPECT_LE(value, 6);
}

TEST(Axioms, ValidatorRejectsAPlanWhoseLastStepDoesNotMakeTheDerivedGoalTrue) {
  const test::LoadedProblem p = derived("reach");
  const std::vector<PlanStep> short_plan = {{"build", {"home", "a"}}, {"build", {"a", "b"}}};
  const ValidationResult r = validate_plan(p.domain, p.problem, short_plan);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.error, "goal not satisfied: (reachable d) is false");
  // A dead-end link does not help either: d-e leaves d unreachable.
  const std::vector<PlanStep> wrong = {{"build", {"home", "a"}}, {"build", {"d", "e"}}};
  EXPECT_EQ(validate_plan(p.domain, p.problem, wrong).error,
            "goal not satisfied: (reachable d) is false");
  const std::vector<PlanStep> good = {
      {"build", {"home", "a"}}, {"build", {"a", "b"}}, {"build", {"b", "d"}}};
  const ValidationResult ok = validate_plan(p.domain, p.problem, good, 6);
  EXPECT_TRUE(ok.valid) << ok.error;
}

TEST(Axioms, ValidatorEvaluatesStratifiedNegationInPreconditions) {
  const test::LoadedProblem p = derived("fire");
  // r1 is in danger while r2 burns: raising the alarm there is not allowed yet.
  const std::vector<PlanStep> early = {{"raise-alarm", {"r1"}}};
  const ValidationResult r = validate_plan(p.domain, p.problem, early);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.error, "step 1 (raise-alarm r1): precondition (safe r1) is false");
}

TEST(Axioms, PreconditionBeyondTheDnfLimitGetsAuxiliaryAtoms) {
  const test::LoadedProblem p = derived("colours");
  const Task task = ground(p.domain, p.problem);
  EXPECT_TRUE(task.has_axioms());
  const PlannerResult r = solve(p, "hmax");
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.cost, 4);
  EXPECT_EQ(r.plan.back().action, "finish");
  EXPECT_TRUE(validate_plan(p.domain, p.problem, r.plan, r.cost).valid);
  // A smaller limit gives the same plan cost with more auxiliary atoms.
  GroundingOptions small;
  small.max_dnf_disjuncts = 4;
  const Task split = ground(p.domain, p.problem, small);
  EXPECT_GT(split.axioms.size(), 0u);
  PlannerOptions options;
  options.heuristic = "hmax";
  EXPECT_EQ(plan(split, options).cost, 4);
}

TEST(Axioms, ConditionsWithinTheDnfLimitAreMultipliedOutAsBefore) {
  // (or a b) ∧ (or c d): four disjuncts. Within the limit: four operators, no axioms. Beyond it:
  // one operator whose precondition is two auxiliary atoms, each with two axioms.
  const pddl::Domain domain = pddl::parse_domain(R"((define (domain d)
    (:requirements :disjunctive-preconditions)
    (:predicates (a) (b) (c) (e) (done))
    (:action make-a :parameters () :effect (a))
    (:action make-b :parameters () :effect (b))
    (:action make-c :parameters () :effect (c))
    (:action make-e :parameters () :effect (e))
    (:action finish :parameters () :precondition (and (or (a) (b)) (or (c) (e))) :effect (done))))");
  const pddl::Problem problem = pddl::parse_problem(
      "(define (problem p) (:domain d) (:init) (:goal (done)))", domain);
  GroundingOptions options;
  options.max_dnf_disjuncts = 4;
  const Task multiplied = ground(domain, problem, options);
  EXPECT_FALSE(multiplied.has_axioms());
  EXPECT_EQ(std::count_if(multiplied.operators.begin(), multiplied.operators.end(),
                          [](const Operator& o) { return o.name == "finish"; }),
            4);
  options.max_dnf_disjuncts = 3;
  const Task split = ground(domain, problem, options);
  EXPECT_TRUE(split.has_axioms());
  EXPECT_EQ(split.axioms.size(), 4u);
  EXPECT_EQ(std::count_if(split.operators.begin(), split.operators.end(),
                          [](const Operator& o) { return o.name == "finish"; }),
            1);
  PlannerOptions search;
  search.heuristic = "hmax";
  EXPECT_EQ(plan(multiplied, search).cost, 3);  // make one of a, b; one of c, e; finish
  EXPECT_EQ(plan(split, search).cost, 3);
}

TEST(Axioms, EvaluatorComputesLayersToTheirFixpoint) {
  // Facts: 0 b (basic), 1 d1, 2 d2, 3 not-d2, 4 d3. d1 ← b; d2 ← d1; d3 ← not-d2 (layer 1).
  Task task;
  task.facts = {{"b", false, false}, {"d1", false, true}, {"d2", false, true},
                {"(not d2)", true, true}, {"d3", false, true}};
  task.axioms = {{{0}, 1, 0}, {{1}, 2, 0}, {{3}, 4, 1}};
  task.derived_negations = {{2, 3, 0}};
  task.goal = {4};
  check_task(task);
  AxiomEvaluator axioms(task);
  PackedState s(1, 0);
  axioms.evaluate(s);  // b false: d1, d2 false, so not-d2 and d3 true
  EXPECT_EQ(true_facts(s, 5), (std::vector<FactId>{3, 4}));
  set_fact(s, 0);
  axioms.evaluate(s);  // b true: d1, d2 true, not-d2 and d3 false
  EXPECT_EQ(true_facts(s, 5), (std::vector<FactId>{0, 1, 2}));
}

TEST(Axioms, CheckTaskRefusesOperatorsThatChangeDerivedFacts) {
  Task task;
  task.facts = {{"b", false, false}, {"d", false, true}};
  task.axioms = {{{0}, 1, 0}};
  Operator op;
  op.name = "bad";
  op.add = {1};
  task.operators.push_back(op);
  EXPECT_THROW(check_task(task), std::invalid_argument);
}

}  // namespace
}  // namespace tabula::planner
