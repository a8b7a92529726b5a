// System tests of `tabula solve --pruning`: every choice keeps the optimal cost and the plan
// validates, the choices differ in what they prune, and a bad value is a command-line error.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_run.hpp"
#include "support/pddl_files.hpp"

namespace {

using tabula::test::CommandRun;

class SolvePruningCli : public tabula::test::CliTest {};

std::string pddl(const std::string& rel) { return tabula::test::data_path("pddl/" + rel); }

TEST_F(SolvePruningCli, EveryChoiceKeepsTheOptimalCost) {
  // elevators-opt08 p01: optimal cost 42 (Fast Downward, A* + LM-cut).
  std::map<std::string, long> pruned;
  for (const char* choice : {"all", "safe", "stubborn", "none"}) {
    const CommandRun r =
        run(std::string("solve --json --validate --plan-file '' --pruning ") + choice + " '" +
            pddl("elevators-opt08-strips/domain.pddl") + "' '" +
            pddl("elevators-opt08-strips/p01.pddl") + "'");
    ASSERT_EQ(r.exit_code, 0) << choice << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("cost"), 42) << choice;
    EXPECT_EQ(j.at("optimal"), true) << choice;
    EXPECT_EQ(j.at("validated"), true) << choice;
    pruned[choice] = j.at("pruned").get<long>();
  }
  EXPECT_EQ(pruned["none"], 0);
  EXPECT_GT(pruned["stubborn"], 0);  // stubborn sets prune here on their own
  EXPECT_GT(pruned["all"], 0);
}

TEST_F(SolvePruningCli, NoPruningIsTheSameAsPruningNone) {
  const std::string files = " '" + pddl("gripper/domain.pddl") + "' '" + pddl("gripper/prob01.pddl") + "'";
  const CommandRun a = run("solve --json --plan-file '' --no-pruning" + files);
  const CommandRun b = run("solve --json --plan-file '' --pruning none" + files);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out);
  const auto jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja.at("pruned"), 0);
  EXPECT_EQ(ja.at("expanded"), jb.at("expanded"));
  EXPECT_EQ(ja.at("cost"), 11);
  EXPECT_EQ(jb.at("cost"), 11);
}

TEST_F(SolvePruningCli, AnUnknownChoiceIsACommandLineError) {
  const CommandRun r = run("solve --pruning partial '" + pddl("gripper/domain.pddl") + "' '" +
                           pddl("gripper/prob01.pddl") + "'");
  EXPECT_EQ(r.exit_code, 30) << r.err;
  EXPECT_NE(r.err.find("--pruning"), std::string::npos) << r.err;
}

}  // namespace
