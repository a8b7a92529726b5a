// The planner's heuristic fallback (PlannerOptions::fallback_heuristic): where the heuristic
// (lmcut) refuses the task, plan() searches with the admissible fallback and says why; without a
// fallback (the default), the refusal is thrown.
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
  PlannerOptions options;  // A*, lmcut
  options.fallback_heuristic = "hmax";
  const PlannerResult r = plan(p.domain, p.problem, options);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.heuristic, "hmax");
  EXPECT_EQ(r.fallback_reason, "conditional effects");
  EXPECT_TRUE(r.optimal);
  EXPECT_EQ(r.cost, kConditionalOptimalCost);
  const ValidationResult v = validate_plan(p.domain, p.problem, r.plan, r.cost);
  EXPECT_TRUE(v.valid) << v.error;
}

TEST(HeuristicFallback, WithTheFallbackOffTheRefusalIsThrownWithItsConstruct) {
  const auto p = conditional_effects_problem();
  PlannerOptions options;  // no fallback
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
  PlannerOptions with_fallback;
  with_fallback.fallback_heuristic = "hmax";
  const PlannerResult r = plan(strips.domain, strips.problem, with_fallback);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.heuristic, "lmcut");
  EXPECT_EQ(r.fallback_reason, "");

  // hmax and ff handle conditional effects themselves: asked for, they are used.
  const auto p = conditional_effects_problem();
  for (const char* name : {"hmax", "ff", "blind"}) {
    PlannerOptions options;
    options.heuristic = name;
    options.fallback_heuristic = "blind";
    const PlannerResult c = plan(p.domain, p.problem, options);
    ASSERT_EQ(c.status, SearchStatus::Solved) << name;
    EXPECT_EQ(c.heuristic, name);
    EXPECT_EQ(c.fallback_reason, "") << name;
  }
}

TEST(HeuristicFallback, EveryFallbackIsAdmissibleAndAcceptsConditionalEffects) {
  const auto p = conditional_effects_problem();
  // The fallbacks accept a task with conditional effects and are admissible (A* stays optimal).
  PlannerOptions options;
  for (const char* name : {"hmax", "blind"}) {
    options.heuristic = name;
    const PlannerResult r = plan(p.domain, p.problem, options);
    ASSERT_EQ(r.status, SearchStatus::Solved) << name;
    EXPECT_TRUE(r.optimal) << name;
    EXPECT_EQ(r.cost, kConditionalOptimalCost) << name;
  }
}

}  // namespace
}  // namespace tabula::planner
