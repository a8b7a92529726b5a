// System tests of `tabula solve`'s heuristic fallback: without --heuristic, a task that LM-cut
// refuses (conditional effects) is searched with h^max, said in one line on stderr and in the
// JSON output; --heuristic lmcut given explicitly still refuses it (32).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_run.hpp"
#include "support/pddl_files.hpp"

namespace {

namespace fs = std::filesystem;

using tabula::test::CommandRun;

class SolveFallbackCli : public tabula::test::CliTest {};

// miconic-simpleadl s1-0: conditional effects, optimal cost 4 (tests/data/pddl/optimal-costs.tsv).
std::string conditional_files() {
  return "'" + tabula::test::data_path("pddl/miconic-simpleadl/domain.pddl") + "' '" +
         tabula::test::data_path("pddl/miconic-simpleadl/s1-0.pddl") + "'";
}
std::string strips_files() {
  return "'" + tabula::test::data_path("pddl/gripper/domain.pddl") + "' '" +
         tabula::test::data_path("pddl/gripper/prob01.pddl") + "'";
}
const std::string kFallbackLine =
    "tabula solve: lmcut does not handle conditional effects; using hmax (admissible)\n";

TEST_F(SolveFallbackCli, DefaultFallsBackToHmaxSaysSoOnceAndSolvesOptimally) {
  const CommandRun r = run("solve --validate " + conditional_files());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto at = r.err.find(kFallbackLine);
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(kFallbackLine, at + 1), std::string::npos) << "said twice: " << r.err;
  EXPECT_NE(r.err.find("solved, cost 4 (optimal)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[astar, hmax]\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("tabula solve: plan valid\n"), std::string::npos) << r.err;
  EXPECT_NE(tabula::test::slurp(dir_ / "sas_plan").find("; cost = 4 (unit cost)\n"),
            std::string::npos);
}

TEST_F(SolveFallbackCli, ExplicitLmcutStillRefusesWithThirtyTwoAndNoPlan) {
  const CommandRun r = run("solve --heuristic lmcut " + conditional_files());
  EXPECT_EQ(r.exit_code, 32) << r.err;
  EXPECT_NE(r.err.find("the lmcut heuristic does not support conditional effects"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("using hmax"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(dir_ / "sas_plan"));
}

TEST_F(SolveFallbackCli, ExplicitHmaxIsNoFallback) {
  const CommandRun r = run("solve --heuristic hmax " + conditional_files());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("using hmax"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[astar, hmax]\n"), std::string::npos) << r.err;
}

TEST_F(SolveFallbackCli, StripsTaskKeepsLmcutWithoutAFallbackLine) {
  const CommandRun r = run("solve " + strips_files());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("using "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[astar, lmcut]\n"), std::string::npos) << r.err;
}

TEST_F(SolveFallbackCli, JsonNamesTheHeuristicUsedAndWhy) {
  const CommandRun fell_back = run("solve --json " + conditional_files());
  ASSERT_EQ(fell_back.exit_code, 0) << fell_back.err;
  const auto j = nlohmann::json::parse(fell_back.out);
  EXPECT_EQ(j.at("heuristic"), "hmax");
  EXPECT_EQ(j.at("heuristic_fallback"),
            "lmcut does not handle conditional effects; using hmax (admissible)");
  EXPECT_EQ(j.at("cost"), 4);
  EXPECT_EQ(j.at("optimal"), true);

  const CommandRun kept = run("solve --json " + strips_files());
  ASSERT_EQ(kept.exit_code, 0) << kept.err;
  const auto k = nlohmann::json::parse(kept.out);
  EXPECT_EQ(k.at("heuristic"), "lmcut");
  EXPECT_TRUE(k.at("heuristic_fallback").is_null());
}

}  // namespace
