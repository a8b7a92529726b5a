// Grounding holds the search's limits (GroundingOptions::deadline, memory_limit_bytes; and
// through planner::plan, SearchOptions::time_limit_s and memory_limit_mb). No test here waits on
// the clock: a deadline already passed, or a budget of a few bytes, must stop grounding at once.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "tabula/pddl/parser.hpp"
#include "tabula/planner/grounding.hpp"
#include "tabula/planner/planner.hpp"

namespace tabula::planner {
namespace {

/// An action with 4 parameters over 12 objects: 12^4 = 20736 bindings, all reachable.
struct Big {
  pddl::Domain domain = pddl::parse_domain(
      "(define (domain d) (:predicates (p ?a ?b ?c ?d))\n"
      "  (:action a :parameters (?a ?b ?c ?d) :effect (p ?a ?b ?c ?d)))");
  pddl::Problem problem = pddl::parse_problem(
      "(define (problem x) (:domain d) (:objects o1 o2 o3 o4 o5 o6 o7 o8 o9 o10 o11 o12)\n"
      "  (:goal (p o1 o2 o3 o4)))",
      domain);
};

TEST(GroundingLimits, APassedDeadlineStopsGrounding) {
  const Big big;
  GroundingOptions options;
  options.deadline = std::chrono::steady_clock::now();
  try {
    ground(big.domain, big.problem, options);
    FAIL() << "no limit reached";
  } catch (const GroundingLimitExceeded& e) {
    EXPECT_EQ(e.limit(), GroundingLimitExceeded::Limit::Time);
    EXPECT_STREQ(e.what(), "out of time while grounding");
  }
}

TEST(GroundingLimits, ATinyMemoryBudgetStopsGrounding) {
  const Big big;
  GroundingOptions options;
  options.memory_limit_bytes = 1000;
  try {
    ground(big.domain, big.problem, options);
    FAIL() << "no limit reached";
  } catch (const GroundingLimitExceeded& e) {
    EXPECT_EQ(e.limit(), GroundingLimitExceeded::Limit::Memory);
    EXPECT_STREQ(e.what(), "out of memory while grounding");
  }
  options.memory_limit_bytes = std::uint64_t{64} << 20;  // plenty
  // All 20736 bindings are grounded; only the one that adds the goal is relevant and kept.
  EXPECT_EQ(ground(big.domain, big.problem, options).operators.size(), 1u);
}

TEST(GroundingLimits, ThePlannerReportsGroundingLimitsAsStatuses) {
  const Big big;
  PlannerOptions options;
  options.heuristic = "blind";
  options.search.time_limit_s = 0;
  const PlannerResult out_of_time = plan(big.domain, big.problem, options);
  EXPECT_EQ(out_of_time.status, SearchStatus::OutOfTime);
  EXPECT_TRUE(out_of_time.stopped_in_grounding);
  EXPECT_EQ(out_of_time.num_operators, 0u);

  options.search.time_limit_s = std::numeric_limits<double>::infinity();
  options.search.memory_limit_mb = 0;
  const PlannerResult out_of_memory = plan(big.domain, big.problem, options);
  EXPECT_EQ(out_of_memory.status, SearchStatus::OutOfMemory);
  EXPECT_TRUE(out_of_memory.stopped_in_grounding);

  options.search.memory_limit_mb = 4096;
  const PlannerResult solved = plan(big.domain, big.problem, options);
  EXPECT_EQ(solved.status, SearchStatus::Solved);
  EXPECT_FALSE(solved.stopped_in_grounding);
  EXPECT_EQ(solved.cost, 1);
}

}  // namespace
}  // namespace tabula::planner
