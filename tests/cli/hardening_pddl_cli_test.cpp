// System tests of `tabula solve` on hostile PDDL (issue 11): costs beyond the planner's range,
// unsupported metrics, unreadable paths, huge names, and grounding that would run for hours.
// Each checks the exit code, the key part of the message and that no plan file appeared.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "support/bundled_scenes.hpp"
#include "support/cli_run.hpp"
#include "tabula/pddl/parser.hpp"

namespace {

namespace fs = std::filesystem;

using tabula::test::CommandRun;

class HardeningPddlCli : public tabula::test::CliTest {
 protected:
  /// `tabula solve domain.pddl problem.pddl ARGS` on the given texts.
  CommandRun solve(const std::string& domain, const std::string& problem,
                   const std::string& args = "") {
    write("domain.pddl", domain);
    write("problem.pddl", problem);
    return run("solve domain.pddl problem.pddl " + args);
  }
  bool plan_written() const { return fs::exists(dir_ / "sas_plan"); }
};

/// Two actions (a o1), (a o2) needed; each costs (c o), given in the problem.
const std::string kCostDomain =
    "(define (domain d) (:requirements :action-costs)\n"
    "  (:predicates (done ?x)) (:functions (total-cost) (c ?x))\n"
    "  (:action a :parameters (?x) :precondition (not (done ?x))\n"
    "   :effect (and (done ?x) (increase (total-cost) (c ?x)))))\n";

std::string cost_problem(const std::string& cost, const std::string& metric = "minimize") {
  return "(define (problem p) (:domain d) (:objects o1 o2)\n"
         "  (:init (= (c o1) " + cost + ") (= (c o2) " + cost + "))\n"
         "  (:goal (and (done o1) (done o2))) (:metric " + metric + " (total-cost)))\n";
}

TEST_F(HardeningPddlCli, CostsBeyondThePlannersRangeAreUnsupported) {
  for (const std::string& cost : {std::string("4611686018427387904"),    // 2^62: sum overflows
                                  std::string("9223372036854775807")}) {  // INT64_MAX
    SCOPED_TRACE(cost);
    const CommandRun r = solve(kCostDomain, cost_problem(cost));
    EXPECT_EQ(r.exit_code, 32) << r.err;
    EXPECT_NE(r.err.find("action (a o1) costs " + cost +
                         ", outside the planner's range 0..2147483647"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(plan_written());
  }
  const CommandRun huge = solve(kCostDomain, cost_problem(std::string(40, '9')));
  EXPECT_EQ(huge.exit_code, 32) << huge.err;
  EXPECT_NE(huge.err.find("is beyond the 64-bit integer range (9.2e18)"), std::string::npos)
      << huge.err;
  const CommandRun exponent = solve(kCostDomain, cost_problem("1e400"));
  EXPECT_EQ(exponent.exit_code, 31) << exponent.err;
  EXPECT_NE(exponent.err.find("problem.pddl:2:20: invalid number '1e400'"), std::string::npos)
      << exponent.err;
}

TEST_F(HardeningPddlCli, TheTopOfTheCostRangeSolvesWithTheExactCost) {
  const CommandRun r = solve(kCostDomain, cost_problem("2147483647"), "--validate");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("; cost = 4294967294 (general cost)"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("plan valid"), std::string::npos) << r.err;
}

TEST_F(HardeningPddlCli, MaximizeIsUnsupported) {
  const CommandRun r = solve(kCostDomain, cost_problem("1", "maximize"));
  EXPECT_EQ(r.exit_code, 32) << r.err;
  EXPECT_NE(r.err.find("problem.pddl:3:37: only the metric (minimize (total-cost)) is supported"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(plan_written());
}

TEST_F(HardeningPddlCli, UnreadableFilesSayWhy) {
  fs::create_directory(dir_ / "dir");
  write("problem.pddl", cost_problem("1"));
  const CommandRun directory = run("solve dir problem.pddl");
  EXPECT_EQ(directory.exit_code, 31);
  EXPECT_EQ(directory.err, "tabula solve: dir: cannot read: Is a directory\n");
  const CommandRun missing = run("solve nowhere.pddl problem.pddl");
  EXPECT_EQ(missing.exit_code, 31);
  EXPECT_EQ(missing.err, "tabula solve: nowhere.pddl: cannot read: No such file or directory\n");
  EXPECT_FALSE(plan_written());
}

TEST_F(HardeningPddlCli, LongNamesAreCutInMessages) {
  const std::string long_name(5'000'000, 'x');
  const CommandRun r = solve(kCostDomain,
                             "(define (problem p) (:domain d) (:objects o1)\n"
                             "  (:init (done " + long_name + ")) (:goal (done o1)))\n");
  EXPECT_EQ(r.exit_code, 31);
  EXPECT_EQ(r.err, "tabula solve: problem.pddl:2:16: undeclared object " + std::string(40, 'x') +
                       "\u2026\n");
  // A bound on the whole message: the file name, the position and 40 quoted characters.
  EXPECT_LT(r.err.size(), 120u);
}

/// A 6-parameter action over 40 objects: 40^6 ≈ 4.1e9 bindings, each refused only once all six
/// are bound (by two equalities on the first and the last that never both hold; a static
/// predicate naming all six would give the bindings from its atoms instead), so grounding would
/// take minutes while holding no memory.
std::string slow_domain() {
  return "(define (domain d) (:predicates (t) (goal))\n"
         "  (:action a :parameters (?a ?b ?c ?d ?e ?f)\n"
         "   :precondition (and (= ?a ?f) (not (= ?a ?f)))\n"
         "   :effect (goal)))\n";
}

std::string objects_problem(int count) {
  std::string objects;
  for (int i = 0; i < count; ++i) objects += " o" + std::to_string(i);
  return "(define (problem p) (:domain d) (:objects" + objects + ") (:init (t)) (:goal (goal)))\n";
}

TEST_F(HardeningPddlCli, GroundingHoldsTheTimeLimit) {
  const auto start = std::chrono::steady_clock::now();
  const CommandRun r = solve(slow_domain(), objects_problem(40), "--time-limit 1");
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(r.exit_code, 23) << r.err;
  EXPECT_EQ(r.err, "tabula solve: out of time while grounding (limit 1 s)\n");
  EXPECT_FALSE(plan_written());
  // Not a speed measurement: a generous upper bound on the promise "the run ends within the
  // limit + 0.5 s" (without the check, grounding runs for minutes).
  EXPECT_LT(wall.count(), 1.5);
}

TEST_F(HardeningPddlCli, GroundingHoldsTheMemoryLimit) {
  // 3 parameters over 200 objects, no precondition: 8e6 operators (over 1 GB) if grounded.
  const std::string domain =
      "(define (domain d) (:predicates (p ?a ?b ?c) (t) (goal))\n"
      "  (:action a :parameters (?a ?b ?c) :effect (and (p ?a ?b ?c) (goal))))\n";
  const CommandRun r = solve(domain, objects_problem(200), "--memory-limit 20");
  EXPECT_EQ(r.exit_code, 22) << r.err;
  EXPECT_EQ(r.err, "tabula solve: out of memory while grounding (limit 20 MB)\n");
  EXPECT_FALSE(plan_written());
}

TEST_F(HardeningPddlCli, GroundedPddlOutIsStrictPddl) {
  // The grounded domain used to hold nested effect conjunctions, which VAL rejects ("Problem in
  // domain definition!"); strict mode rejects them too. (Checked by hand with VAL: the plan below
  // is valid at cost 87, the cost Fast Downward's astar(lmcut()) finds on it.)
  const std::string scene = tabula::test::bundled_scene_path("paper_fig1.json");
  const CommandRun plan = run("plan '" + scene + "' --pddl-out out --grounded");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const tabula::pddl::ParseOptions strict{.strict = true};
  tabula::pddl::Domain domain;
  ASSERT_NO_THROW(domain = tabula::pddl::read_domain_file(dir_ / "out/domain.pddl", strict));
  EXPECT_NO_THROW(tabula::pddl::read_problem_file(dir_ / "out/problem.pddl", domain, strict));
  const CommandRun solved = run("solve out/domain.pddl out/problem.pddl");
  EXPECT_EQ(solved.exit_code, 0) << solved.err;
  EXPECT_NE(solved.out.find("; cost = 87 (general cost)"), std::string::npos) << solved.out;
}

}  // namespace
