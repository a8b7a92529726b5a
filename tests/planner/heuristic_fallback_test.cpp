// The planner's heuristic fallback (PlannerOptions::heuristic_fallback): where the default
// heuristic (lmcut) refuses the task, plan() searches with an admissible one that accepts it and
// says why; with the fallback off, the refusal is thrown.
#include <gtest/gtest.h>

#include <string>

#include "support/pddl_files.hpp"
#include "tabula/planner/heuristic.hpp"
#include "tabula/planner/planner.hpp"
#include "tabula/planner/validator.hpp"

namespace tabula::planner {
namespace {

// miconic-simpleadl s1-0 has conditional effects (forall + when); its optimal cost is 4
// (tests/data/pddl/optimal-costs.tsv).
test::LoadedProblem conditional_effects_problem() {
  return test::load("pddl/miconic-simpleadl/domain.pddl", "pddl/miconic-simpleadl/s1-0.pddl");
}
constexpr Cost kConditionalOptimalCost = 4;

TEST(HeuristicFallback, LmcutRefusingConditionalEffectsFallsBackToHmaxAndStaysOptimal) {
  const auto p = conditional_effects_problem();
  const PlannerResult r = plan(p.domain, p.problem);  // the defaults: A*, lmcut, fallback on
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.heuristic, "hmax");
  EXPECT_EQ(r.fallback_reason, "lmcut does not handle conditional effects; using hmax (admissible)");
  EXPECT_TRUE(r.optimal);
  EXPECT_EQ(r.cost, kConditionalOptimalCost);
  const ValidationResult v = validate_plan(p.domain, p.problem, r.plan, r.cost);
  EXPECT_TRUE(v.valid) << v.error;
}

TEST(HeuristicFallback, WithTheFallbackOffTheRefusalIsThrownWithItsConstruct) {
  const auto p = conditional_effects_problem();
  PlannerOptions options;
  options.heuristic_fallback = false;
  try {
    plan(p.domain, p.problem, options);
    FAIL() << "expected UnsupportedTask";
  } catch (const UnsupportedTask& e) {
    EXPECT_EQ(e.construct(), "conditional effects");
    EXPECT_NE(std::string(e.what()).find("lmcut heuristic does not support conditional effects"),
              std::string::npos)
        << e.what();
  }
}

TEST(HeuristicFallback, NoFallbackWhereTheHeuristicAcceptsTheTask) {
  const auto strips = test::load("pddl/gripper/domain.pddl", "pddl/gripper/prob01.pddl");
  const PlannerResult r = plan(strips.domain, strips.problem);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.heuristic, "lmcut");
  EXPECT_EQ(r.fallback_reason, "");

  // hmax and ff handle conditional effects themselves: asked for, they are used.
  const auto p = conditional_effects_problem();
  for (const char* name : {"hmax", "ff", "blind"}) {
    PlannerOptions options;
    options.heuristic = name;
    const PlannerResult c = plan(p.domain, p.problem, options);
    ASSERT_EQ(c.status, SearchStatus::Solved) << name;
    EXPECT_EQ(c.heuristic, name);
    EXPECT_EQ(c.fallback_reason, "") << name;
  }
}

TEST(HeuristicFallback, EveryFallbackIsAdmissibleAndAcceptsConditionalEffects) {
  const auto p = conditional_effects_problem();
  const PlannerResult lifted = plan(p.domain, p.problem);
  ASSERT_EQ(lifted.status, SearchStatus::Solved);
  // The fallbacks accept a task with conditional effects and are admissible (A* stays optimal).
  PlannerOptions options;
  for (const char* name : kFallbackHeuristics) {
    options.heuristic = name;
    const PlannerResult r = plan(p.domain, p.problem, options);
    ASSERT_EQ(r.status, SearchStatus::Solved) << name;
    EXPECT_TRUE(r.optimal) << name;
    EXPECT_EQ(r.cost, kConditionalOptimalCost) << name;
  }
}

}  // namespace
}  // namespace tabula::planner
