// System tests of `tabula solve` on domains with derived predicates (:derived) and on a
// precondition whose DNF is beyond the grounder's limit: exit codes, costs, the fallback line,
// the plan file and --validate.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_run.hpp"
#include "support/pddl_files.hpp"

namespace {

namespace fs = std::filesystem;

using tabula::test::CommandRun;
using tabula::test::slurp;

class SolveDerivedCli : public tabula::test::CliTest {};

std::string files(const std::string& name) {
  const std::string dir = tabula::test::data_path("pddl/derived/");
  return "'" + dir + name + "/domain.pddl' '" + dir + name + "/p01.pddl'";
}

TEST_F(SolveDerivedCli, DefaultHeuristicFallsBackToHmaxAndSaysSo) {
  const CommandRun r = run("solve --validate " + files("reach"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("tabula solve: lmcut does not handle derived predicates; using hmax (admissible)\n"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("solved, cost 6 (optimal)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[astar, hmax]"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("plan valid"), std::string::npos) << r.err;
  const std::string plan = slurp(dir_ / "sas_plan");
  EXPECT_EQ(plan, "(build home a)\n(build a b)\n(build b d)\n; cost = 6 (general cost)\n");
  EXPECT_EQ(r.out, plan);
}

TEST_F(SolveDerivedCli, LmcutGivenExplicitlyRefusesWithThirtyTwo) {
  const CommandRun r = run("solve --heuristic lmcut " + files("reach"));
  EXPECT_EQ(r.exit_code, 32);
  EXPECT_NE(r.err.find("lmcut heuristic does not support derived predicates"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("using hmax"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "sas_plan"));
}

TEST_F(SolveDerivedCli, StratifiedNegationSolvesWithTheHandComputedOptimum) {
  const CommandRun r = run("solve --validate --json " + files("fire"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("cost"), 3);
  EXPECT_EQ(j.at("optimal"), true);
  EXPECT_EQ(j.at("validated"), true);
  EXPECT_EQ(j.at("heuristic"), "hmax");
  ASSERT_EQ(j.at("plan").size(), 3u);
  EXPECT_NE(r.out.find("(raise-alarm r"), std::string::npos) << r.out;
}

TEST_F(SolveDerivedCli, BlindGivenExplicitlyIsUsedWithoutFallbackLine) {
  const CommandRun r = run("solve --heuristic blind " + files("fire"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("does not handle"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("solved, cost 3 (optimal)"), std::string::npos) << r.err;
}

TEST_F(SolveDerivedCli, RulesThatAreNotStratifiedExitThirtyTwoNamingThePredicate) {
  // p holds when q does not, q when p and r do: p depends on its own negation.
  const std::string domain = write("cycle.pddl", R"((define (domain cycle)
  (:requirements :negative-preconditions :derived-predicates)
  (:predicates (p) (q) (r))
  (:derived (p) (not (q)))
  (:derived (q) (and (p) (r)))
  (:action set-r :parameters () :precondition (not (r)) :effect (r))))");
  const std::string problem = write("p.pddl", "(define (problem c) (:domain cycle) (:init) (:goal (p)))");
  write("sas_plan", "(old plan)\n");
  const CommandRun r = run("solve " + domain + " " + problem);
  EXPECT_EQ(r.exit_code, 32);
  EXPECT_NE(r.err.find("cycle.pddl:4:3: derived predicate p depends on its own negation (the "
                       ":derived rules are not stratified; not supported)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "sas_plan"));
}

TEST_F(SolveDerivedCli, PreconditionWithAHugeDnfSolves) {
  const CommandRun r = run("solve --validate " + files("colours"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("solved, cost 4 (optimal)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("plan valid"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("(finish)\n; cost = 4 (unit cost)"), std::string::npos) << r.out;
}

TEST_F(SolveDerivedCli, AnOldPlanFileIsReplacedByThisRunsPlan) {
  // A plan file left from before is replaced by this run's plan.
  write("sas_plan", "(old plan)\n");
  const CommandRun r = run("solve " + files("reach"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir_ / "sas_plan").rfind("(build home a)", 0), 0u);
}

}  // namespace
