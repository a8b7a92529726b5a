// ReusableGrounder: every task is exactly ground()'s (facts, operators, initial state and goal,
// in the same order), whether the kept exploration was reused or the problem explored anew;
// which differences it reuses the exploration for.
#include "tabula/planner/reusable_grounder.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/same_task.hpp"
#include "tabula/pddl/parser.hpp"
#include "tabula/planner/planner.hpp"

namespace tabula::planner {
namespace {

using test::expect_same_task;

// `lit` is read only under negation (and deleted by `clean`, added by nothing): exploration
// does not read its initial value when the grounder is told that problems vary in it (else it
// folds the absent atoms as false throughout). `key` is read positively, `wall` is static.
// `painted` is fluent and read by no condition, but no cell can be painted (a wall cell cannot
// be reached): exploration never meets a painted atom.
constexpr const char* kDomain = R"(
(define (domain d)
 (:requirements :typing :negative-preconditions :conditional-effects)
 (:types cell)
 (:predicates (at ?c - cell) (lit ?c - cell) (key ?c - cell) (wall ?c - cell) (done ?c - cell)
   (painted ?c - cell))
 (:action go :parameters (?a ?b - cell)
  :precondition (and (at ?a) (not (wall ?b)) (not (lit ?b)))
  :effect (and (at ?b) (not (at ?a))))
 (:action clean :parameters (?c - cell)
  :precondition (and (at ?c) (key ?c))
  :effect (and (not (lit ?c)) (when (not (done ?c)) (done ?c))))
 (:action pick :parameters (?c - cell)
  :precondition (at ?c)
  :effect (key ?c))
 (:action paint :parameters (?c - cell)
  :precondition (and (key ?c) (wall ?c))
  :effect (painted ?c)))
)";

std::string problem_text(const std::string& init, const std::string& goal,
                         const std::string& objects = "c1 c2 c3 c4") {
  return "(define (problem p) (:domain d) (:objects " + objects + " - cell) (:init (at c1) " +
         init + ") (:goal " + goal + "))";
}

class ReusableGrounderTest : public ::testing::Test {
 protected:
  pddl::Problem problem(const std::string& init, const std::string& goal,
                        const std::string& objects = "c1 c2 c3 c4") {
    return pddl::parse_problem(problem_text(init, goal, objects), domain_, "p.pddl");
  }
  /// Grounds through the kept grounder and from scratch; expects the same task.
  void ground_both(const pddl::Problem& p) {
    const Task fresh = ground(domain_, p);
    const Task kept = grounder_.ground(p);
    expect_same_task(fresh, kept);
  }

  pddl::Domain domain_ = pddl::parse_domain(kDomain, "d.pddl");
  ReusableGrounder grounder_{domain_, {"lit"}};
};

TEST_F(ReusableGrounderTest, TheFirstProblemIsExploredAndGroundedAsGroundDoes) {
  ground_both(problem("(wall c3)", "(at c4)"));
  EXPECT_FALSE(grounder_.reused());
}

TEST_F(ReusableGrounderTest, ANegativelyReadFactAddedOrRemovedReusesTheExploration) {
  ground_both(problem("(wall c3)", "(at c4)"));
  // (lit c2) now in :init: a new complement fact in go's precondition, numbered as ground()
  // numbers it (its atom first in :init, before exploration's).
  ground_both(problem("(lit c2) (wall c3)", "(at c4)"));
  EXPECT_TRUE(grounder_.reused());
  ground_both(problem("(wall c3) (lit c4) (lit c2)", "(at c4)"));
  EXPECT_TRUE(grounder_.reused());
  ground_both(problem("(wall c3)", "(at c4)"));  // removed again
  EXPECT_TRUE(grounder_.reused());
}

// Not told that problems vary in `lit` (added by no action), the exploration folds its absent
// atoms (go's (not (lit ?b)) is then true): a problem with another (lit ...) is explored anew,
// and the tasks are still ground()'s.
TEST_F(ReusableGrounderTest, AFoldedDeleteOnlyFactDifferenceIsExploredAnew) {
  ReusableGrounder folding(domain_);
  const pddl::Problem first = problem("(wall c3)", "(at c4)");
  expect_same_task(ground(domain_, first), folding.ground(first));
  const pddl::Problem lit = problem("(lit c2) (wall c3)", "(at c4)");
  expect_same_task(ground(domain_, lit), folding.ground(lit));
  EXPECT_FALSE(folding.reused());
  expect_same_task(ground(domain_, lit), folding.ground(lit));
  EXPECT_TRUE(folding.reused());
}

// (p ?x) is added by no action and read only negated, inside a disjunction: with (p o1) in the
// explored :init its literal is kept (it may be deleted), without it the literal is true. A
// variant that drops (p o1) must not reuse that exploration (review of 2026-12-25).
TEST(ReusableGrounder, ADeleteOnlyFactReadEitherWayIsNotVaried) {
  const pddl::Domain domain = pddl::parse_domain(R"(
    (define (domain d) (:requirements :negative-preconditions :disjunctive-preconditions)
     (:predicates (p ?x) (q ?x) (done ?x))
     (:action a :parameters (?x) :precondition (or (not (p ?x)) (q ?x)) :effect (done ?x))
     (:action b :parameters (?x) :precondition (done ?x) :effect (not (p ?x))))
  )", "d.pddl");
  auto problem = [&](const std::string& init) {
    return pddl::parse_problem(
        "(define (problem p) (:domain d) (:objects o1) (:init " + init + ") (:goal (done o1)))",
        domain, "p.pddl");
  };
  ReusableGrounder grounder(domain);
  const pddl::Problem with_p = problem("(p o1)");
  expect_same_task(ground(domain, with_p), grounder.ground(with_p));
  const pddl::Problem without_p = problem("");
  expect_same_task(ground(domain, without_p), grounder.ground(without_p));
  EXPECT_FALSE(grounder.reused());
}

TEST_F(ReusableGrounderTest, ADifferentGoalReusesTheExploration) {
  ground_both(problem("(wall c3)", "(at c4)"));
  ground_both(problem("(wall c3)", "(and (at c2) (done c2))"));
  EXPECT_TRUE(grounder_.reused());
  ground_both(problem("(wall c3)", "(or (at c2) (not (done c4)))"));
  EXPECT_TRUE(grounder_.reused());
}

TEST_F(ReusableGrounderTest, AnInitialAtomExplorationNeverMetCountsForTheGoal) {
  ground_both(problem("(wall c3)", "(at c4)"));
  ground_both(problem("(wall c3) (painted c3)", "(and (at c4) (painted c3))"));
  EXPECT_TRUE(grounder_.reused());
  // True initially and never deleted: the goal is (at c4) alone, not unreachable.
  const Task task = grounder_.ground(problem("(wall c3) (painted c3)", "(and (at c4) (painted c3))"));
  ASSERT_EQ(task.goal.size(), 1u);
  EXPECT_EQ(task.facts[task.goal[0]].name, "(at c4)");
}

TEST_F(ReusableGrounderTest, APositivelyReadOrStaticFactDifferenceIsExploredAnew) {
  ground_both(problem("(wall c3)", "(at c4)"));
  ground_both(problem("(wall c3) (key c2)", "(at c4)"));  // key: read positively by clean
  EXPECT_FALSE(grounder_.reused());
  ground_both(problem("(key c2)", "(at c4)"));  // wall: static (folded at exploration)
  EXPECT_FALSE(grounder_.reused());
  ground_both(problem("(key c2) (lit c1)", "(at c4)"));  // and the new one is kept
  EXPECT_TRUE(grounder_.reused());
}

TEST_F(ReusableGrounderTest, DifferentObjectsAreExploredAnew) {
  ground_both(problem("(wall c3)", "(at c4)"));
  ground_both(problem("(wall c3)", "(at c4)", "c1 c2 c3 c4 c5"));
  EXPECT_FALSE(grounder_.reused());
  ground_both(problem("(wall c3)", "(at c4)", "c1 c4 c3 c2"));  // same names, other order
  EXPECT_FALSE(grounder_.reused());
}

TEST_F(ReusableGrounderTest, PlansAreTheSameAsFromScratch) {
  // pick c1, clean c1, go c1 c4 (not through the lit c2).
  const pddl::Problem first = problem("(wall c3)", "(and (at c4) (done c1))");
  const pddl::Problem second = problem("(wall c3) (lit c2)", "(and (at c4) (done c1))");
  PlannerOptions options;
  options.heuristic = "hmax";  // LM-cut refuses conditional effects
  (void)plan(grounder_, first, options);
  const PlannerResult kept = plan(grounder_, second, options);
  EXPECT_TRUE(grounder_.reused());
  const PlannerResult fresh = plan(domain_, second, options);
  ASSERT_EQ(fresh.status, SearchStatus::Solved);
  EXPECT_EQ(kept.status, fresh.status);
  EXPECT_EQ(kept.cost, fresh.cost);
  ASSERT_EQ(kept.plan.size(), fresh.plan.size());
  for (std::size_t i = 0; i < kept.plan.size(); ++i) {
    EXPECT_EQ(kept.plan[i].action, fresh.plan[i].action);
    EXPECT_EQ(kept.plan[i].args, fresh.plan[i].args);
  }
  EXPECT_EQ(kept.statistics.expanded, fresh.statistics.expanded);
  EXPECT_EQ(kept.cost, 3);
}

TEST_F(ReusableGrounderTest, ALimitWhileExploringForgetsTheKeptExploration) {
  ground_both(problem("(wall c3)", "(at c4)"));
  GroundingOptions tiny;
  tiny.memory_limit_bytes = 1;
  EXPECT_THROW(grounder_.ground(problem("(key c2)", "(at c4)"), tiny), GroundingLimitExceeded);
  // The next problem differs from the first only in lit, but nothing is kept any more.
  ground_both(problem("(wall c3) (lit c2)", "(at c4)"));
  EXPECT_FALSE(grounder_.reused());
}

TEST_F(ReusableGrounderTest, ALimitWhileBuildingKeepsTheExploration) {
  ground_both(problem("(wall c3)", "(at c4)"));
  GroundingOptions past;
  past.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  // The deadline is checked every few hundred steps: a build this small may finish first.
  try {
    (void)grounder_.ground(problem("(wall c3) (lit c2)", "(at c4)"), past);
  } catch (const GroundingLimitExceeded&) {
  }
  EXPECT_TRUE(grounder_.reused());
  ground_both(problem("(wall c3) (lit c1)", "(at c4)"));
  EXPECT_TRUE(grounder_.reused());
}

}  // namespace
}  // namespace tabula::planner
