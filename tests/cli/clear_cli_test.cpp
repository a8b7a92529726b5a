// System tests of `tabula clear`: the closed loop through the built binary — exit codes, the
// text and JSON outputs, the report directory, bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/bundled_scenes.hpp"
#include "support/cli_run.hpp"

namespace {

namespace fs = std::filesystem;

using tabula::test::CommandRun;
using tabula::test::slurp;

std::string scene_path(const std::string& name) { return tabula::test::bundled_scene_path(name); }

class ClearCli : public tabula::test::CliTest {};

TEST_F(ClearCli, ClearsTheDemoWithOneLinePerStep) {
  const CommandRun r = run("clear --actions paper '" + scene_path("paper_fig1.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("step  1  grasp obj4 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\ncleared: 7 of 7 objects removed in "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("left:"), std::string::npos);
}

TEST_F(ClearCli, JsonDocumentsEveryStepWithJointWaypoints) {
  const CommandRun r = run("clear --json --push-noise 0.1 --seed 2 '" +
                           scene_path("paper_fig1.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("format"), "tabula-clear/1");
  EXPECT_EQ(j.at("status"), "cleared");
  EXPECT_EQ(j.at("robot").at("model"), "wam");
  EXPECT_EQ(j.at("robot").at("joints").size(), 7u);
  EXPECT_EQ(j.at("sim").at("push_noise"), 0.1);
  EXPECT_TRUE(j.at("left").empty());
  std::size_t grasps = 0;
  for (const auto& step : j.at("steps")) {
    grasps += step.at("action") == "grasp" ? 1 : 0;
    ASSERT_FALSE(step.at("waypoints").empty());
    EXPECT_EQ(step.at("waypoints")[0].at("q").size(), 7u);
    EXPECT_TRUE(step.at("ik").contains("eager"));
    if (step.at("action") == "push") {
      EXPECT_GT(step.at("length").get<double>(), 0);
    }
  }
  EXPECT_EQ(grasps, 7u);
  EXPECT_LE(j.at("ik_checks").at("lazy").get<int>(), j.at("ik_checks").at("eager").get<int>());
  // Progress lines go to stderr with --json, so stdout stays one JSON document.
  EXPECT_NE(r.err.find("step  1 "), std::string::npos);
}

// The extended model's demo plan makes room with a pull (push_aside obj1 dir2 obj0 g1): the
// text names it a pull, the JSON marks it, and the pushes stay pushes.
TEST_F(ClearCli, APullIsShownAsAPull) {
  const std::string scene = "'" + scene_path("paper_fig1.json") + "'";
  const CommandRun text = run("clear " + scene);
  const CommandRun json = run("clear --json " + scene);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  ASSERT_EQ(json.exit_code, 0) << json.err;
  int pulls = 0;
  int pushes = 0;
  const nlohmann::json document = nlohmann::json::parse(json.out);
  for (const auto& step : document.at("steps")) {
    if (step.at("action") != "push") continue;
    const bool pull = step.at("pull").get<bool>();
    (pull ? pulls : pushes) += 1;
    const std::string line = std::string(pull ? "pull " : "push ") +
                             step.at("object").get<std::string>() + " dir" +
                             std::to_string(step.at("direction").get<int>()) + " ";
    EXPECT_NE(text.out.find(line), std::string::npos) << line << "\n" << text.out;
  }
  EXPECT_GE(pulls, 1) << text.out;
  EXPECT_GE(pushes, 1) << text.out;
}

TEST_F(ClearCli, PartiallyClearedExitsTwelveAndSaysWhy) {
  const CommandRun r = run("clear --actions paper '" + scene_path("beyond_reach.json") + "'");
  EXPECT_EQ(r.exit_code, 12) << r.err;
  EXPECT_NE(r.out.find("partially cleared: 3 of 5 objects removed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("left: far_top (grasp unreachable)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("left: far_bottom (blocked by far_top)\n"), std::string::npos) << r.out;
}

TEST_F(ClearCli, StepLimitExitsThirteen) {
  const CommandRun r = run("clear --max-steps 1 '" + scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 13) << r.err;
  EXPECT_NE(r.out.find("stopped: stopped after 1 actions"), std::string::npos) << r.out;
}

TEST_F(ClearCli, ReportWritesTheJsonAndOneSvgPerStep) {
  const CommandRun r = run("clear --report rep '" + scene_path("reach_replan.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir_ / "rep" / "clear.json"));
  const std::size_t steps = j.at("steps").size();
  ASSERT_EQ(steps, 3u);
  for (std::size_t i = 1; i <= steps; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "step-%03zu.svg", i);
    const std::string svg = slurp(dir_ / "rep" / name);
    EXPECT_EQ(svg.rfind("<svg", 0) == 0 || svg.rfind("<?xml", 0) == 0, true) << name;
  }
  EXPECT_FALSE(fs::exists(dir_ / "rep" / "step-004.svg"));
  // Nothing is left beside it.
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    entries += entry.path().filename() == "stderr.txt" ? 0 : 1;
  }
  EXPECT_EQ(entries, 1);
}

TEST_F(ClearCli, UnwritableReportLeavesNothing) {
  write("blocker", "a file where the report's parent directory would go\n");
  const CommandRun r = run("clear --report blocker/rep '" + scene_path("reach_replan.json") + "'");
  EXPECT_EQ(r.exit_code, 33) << r.err;
  EXPECT_EQ(r.err.rfind("tabula clear: ", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "blocker" / "rep"));
}

TEST_F(ClearCli, GoalAndBadInput) {
  CommandRun r = run("clear --goal nope '" + scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 30);
  EXPECT_EQ(r.err, "tabula clear: --goal: no object \"nope\" in " + scene_path("paper_fig1.json") +
                       "\n");
  r = run("clear missing.json");
  EXPECT_EQ(r.exit_code, 31);
  EXPECT_EQ(r.err.rfind("tabula clear: missing.json: ", 0), 0u) << r.err;
  const std::string text = slurp(scene_path("paper_fig1.json"));
  const std::string bad_robot = write(
      "bad_robot.json", text.substr(0, text.find("\"wam\"")) + "\"ur5\"" +
                            text.substr(text.find("\"wam\"") + 5));
  r = run("clear bad_robot.json");
  EXPECT_EQ(r.exit_code, 31);
  EXPECT_EQ(r.err.rfind("tabula clear: bad_robot.json: robot.model: unknown robot model 'ur5'", 0),
            0u)
      << r.err;
  r = run("clear --push-noise -1 '" + scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 30);
  r = run("clear --sim bullet '" + scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 30);
}

}  // namespace
