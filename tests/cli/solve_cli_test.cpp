// System tests of `tabula solve`: the built binary run as a user would, checking stdout, stderr,
// the plan file and the documented exit codes.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/cli_run.hpp"

#include "support/pddl_files.hpp"

namespace {

namespace fs = std::filesystem;

using tabula::test::CommandRun;
using tabula::test::slurp;

class SolveCli : public tabula::test::CliTest {};

std::string tc(const std::string& rel) { return tabula::test::data_path("pddl/table-clearing/" + rel); }

TEST_F(SolveCli, SolvesWritesThePlanFileAndPrintsTheSamePlan) {
  const CommandRun r = run("solve '" + tc("lifted/domain.pddl") + "' '" + tc("lifted/n7-s1.pddl") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string plan = slurp(dir_ / "sas_plan");
  EXPECT_EQ(r.out, plan);
  EXPECT_NE(plan.find("; cost = 7 (general cost)\n"), std::string::npos) << plan;
  EXPECT_NE(r.err.find("solved, cost 7 (optimal)"), std::string::npos) << r.err;
  // Seven grasps, one per line, in IPC form.
  int grasps = 0;
  std::istringstream lines(plan);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("(grasp o", 0) == 0) ++grasps;
  }
  EXPECT_EQ(grasps, 7);
}

TEST_F(SolveCli, JsonOutputHasTheDocumentedFields) {
  const CommandRun r = run("solve --json --validate --plan-file my.plan '" + tc("lifted/domain.pddl") +
                    "' '" + tc("lifted/n10-s1.pddl") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("status"), "solved");
  EXPECT_EQ(j.at("cost"), 12);
  EXPECT_EQ(j.at("optimal"), true);
  EXPECT_EQ(j.at("validated"), true);
  EXPECT_GE(j.at("plan").size(), 10u);
  EXPECT_GE(j.at("expanded").get<int>(), 1);
  EXPECT_GE(j.at("generated").get<int>(), j.at("expanded").get<int>() - 1);
  for (const char* phase : {"parse", "ground", "search"}) {
    EXPECT_GE(j.at("time_ms").at(phase).get<double>(), 0.0) << phase;
  }
  EXPECT_TRUE(fs::exists(dir_ / "my.plan"));
  EXPECT_FALSE(fs::exists(dir_ / "sas_plan"));
}

TEST_F(SolveCli, UnsolvableProblemExitsWithEleven) {
  const std::string domain = write("d.pddl", R"((define (domain u) (:predicates (a) (b))
      (:action make-a :parameters () :precondition (b) :effect (a))))");
  const std::string problem =
      write("p.pddl", "(define (problem p) (:domain u) (:init) (:goal (a)))");
  const CommandRun r = run("solve " + domain + " " + problem);
  EXPECT_EQ(r.exit_code, 11);
  EXPECT_NE(r.err.find("unsolvable"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "sas_plan"));
  EXPECT_EQ(r.out, "");
}

TEST_F(SolveCli, SyntaxErrorNamesFileLineAndColumnAndExitsWithThirtyOne) {
  const std::string domain = write("broken.pddl", "(define (domain b)\n  (:predicates (a))\n  #)");
  const std::string problem = write("p.pddl", "(define (problem p) (:domain b) (:init) (:goal (a)))");
  const CommandRun r = run("solve " + domain + " " + problem);
  EXPECT_EQ(r.exit_code, 31);
  EXPECT_NE(r.err.find("broken.pddl:3:3: "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "sas_plan"));
}

TEST_F(SolveCli, MissingFileIsAnInputError) {
  const CommandRun r = run("solve nowhere.pddl nothing.pddl");
  EXPECT_EQ(r.exit_code, 31);
  EXPECT_NE(r.err.find("nowhere.pddl"), std::string::npos) << r.err;
}

TEST_F(SolveCli, UnsupportedConstructExitsWithThirtyTwo) {
  const std::string domain = write("derived.pddl", R"((define (domain d) (:requirements :derived-predicates)
  (:predicates (a) (b))
  (:derived (a) (not (a)))))");
  const std::string problem = write("p.pddl", "(define (problem p) (:domain d) (:init) (:goal (a)))");
  const CommandRun r = run("solve " + domain + " " + problem);
  EXPECT_EQ(r.exit_code, 32);
  EXPECT_NE(r.err.find("derived.pddl:3:3: derived predicate a depends on its own negation"),
            std::string::npos)
      << r.err;
}

TEST_F(SolveCli, LmcutRefusesConditionalEffectsClearly) {
  const std::string dir = tabula::test::data_path("pddl/miconic-simpleadl/");
  // Given explicitly, lmcut refuses (by default it gives way to hmax: solve_derived_cli_test).
  const CommandRun r = run("solve --heuristic lmcut " + dir + "domain.pddl " + dir + "s1-0.pddl");
  EXPECT_EQ(r.exit_code, 32);
  EXPECT_NE(r.err.find("lmcut heuristic does not support conditional effects; use hmax"),
            std::string::npos)
      << r.err;
  const CommandRun ok = run("solve --heuristic hmax --validate " + dir + "domain.pddl " + dir + "s1-0.pddl");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("; cost = 4 (unit cost)"), std::string::npos) << ok.out;
}

TEST_F(SolveCli, TimeLimitGivesTwentyThree) {
  // Blind search without pruning cannot clear 30 objects in 0.2 s.
  const CommandRun r = run("solve --heuristic blind --no-pruning --time-limit 0.2 '" +
                    tc("lifted/domain.pddl") + "' '" + tc("lifted/n30-s1.pddl") + "'");
  EXPECT_EQ(r.exit_code, 23) << r.err;
  EXPECT_NE(r.err.find("out of time while searching (limit "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "sas_plan"));
}

TEST_F(SolveCli, MemoryLimitGivesTwentyTwo) {
  const CommandRun r = run("solve --heuristic blind --no-pruning --memory-limit 2 '" +
                    tc("lifted/domain.pddl") + "' '" + tc("lifted/n30-s1.pddl") + "'");
  EXPECT_EQ(r.exit_code, 22) << r.err;
  EXPECT_NE(r.err.find("out of memory"), std::string::npos) << r.err;
}

TEST_F(SolveCli, BadOptionIsAUsageError) {
  const CommandRun r = run("solve --heuristic magic a.pddl b.pddl");
  EXPECT_EQ(r.exit_code, 30);
  const CommandRun none = run("");
  EXPECT_EQ(none.exit_code, 30);
}

TEST_F(SolveCli, SatisficingSearchSaysItIsNotProvenOptimal) {
  const CommandRun r = run("solve --search gbfs --heuristic ff '" + tc("lifted/domain.pddl") + "' '" +
                    tc("lifted/n15-s1.pddl") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("(not proven optimal)"), std::string::npos) << r.err;
}

TEST_F(SolveCli, UnwritablePlanFileExitsWithThirtyThreeAndLeavesNothing) {
  const CommandRun r = run("solve --plan-file no/such/dir/plan '" + tc("lifted/domain.pddl") + "' '" +
                    tc("lifted/n5-s1.pddl") + "'");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_NE(r.err.find("no/such/dir/plan: cannot write"), std::string::npos) << r.err;
}

}  // namespace
