// System tests of pulls until graspable (`--graspable-pulls on|off`, on by default with the
// extended model; tests/clearing/graspable_pull_test.cpp has the geometry): two rows of three
// touching boxes. `plan` lists the pull in place of the push towards the robot ("pull dirK",
// `"pull": true` in --json); `clear` clears the rows with it and leaves boxes without it
// (exit 12); the MuJoCo executor clears them with pulls too (the fingers pressed on the top drag).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_run.hpp"

namespace {

using tabula::test::CommandRun;

// 9 × 6 × 8 cm boxes, two rows of three touching along x and y, in front of the WAM.
constexpr const char* kRows = R"({
  "format": "tabula-scene/1",
  "table": {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0, 0, 0]}, "size": [0.9, 1.0]},
  "objects": [
    {"id": "r0c0", "shape": "box", "size": [0.09, 0.06, 0.08],
     "pose": {"xyz": [0.50, -0.06, 0.78], "rpy": [0, 0, 0]}},
    {"id": "r0c1", "shape": "box", "size": [0.09, 0.06, 0.08],
     "pose": {"xyz": [0.50, 0.0, 0.78], "rpy": [0, 0, 0]}},
    {"id": "r0c2", "shape": "box", "size": [0.09, 0.06, 0.08],
     "pose": {"xyz": [0.50, 0.06, 0.78], "rpy": [0, 0, 0]}},
    {"id": "r1c0", "shape": "box", "size": [0.09, 0.06, 0.08],
     "pose": {"xyz": [0.59, -0.06, 0.78], "rpy": [0, 0, 0]}},
    {"id": "r1c1", "shape": "box", "size": [0.09, 0.06, 0.08],
     "pose": {"xyz": [0.59, 0.0, 0.78], "rpy": [0, 0, 0]}},
    {"id": "r1c2", "shape": "box", "size": [0.09, 0.06, 0.08],
     "pose": {"xyz": [0.59, 0.06, 0.78], "rpy": [0, 0, 0]}}
  ],
  "robot": {"model": "wam", "base": {"xyz": [0.1, 0.0, 1.071], "rpy": [0, 0, 0]}},
  "gripper": {"preset": "default"}
})";

class GraspablePullCli : public tabula::test::CliTest {
 protected:
  std::string rows() { return "'" + write("rows.json", kRows) + "'"; }
};

TEST_F(GraspablePullCli, PlanListsPullsOnlyWithTheSwitchOn) {
  const CommandRun on = run("plan " + rows());
  ASSERT_EQ(on.exit_code, 0) << on.err;
  EXPECT_NE(on.out.find("      pull dir"), std::string::npos) << on.out;
  const CommandRun json = run("plan --json " + rows());
  ASSERT_EQ(json.exit_code, 0) << json.err;
  int pulls = 0;
  const auto j = nlohmann::json::parse(json.out);
  for (const auto& object : j.at("objects")) {
    for (const auto& push : object.at("pushes")) pulls += push.value("pull", false) ? 1 : 0;
  }
  EXPECT_GT(pulls, 0);
  const CommandRun off = run("plan --graspable-pulls off " + rows());
  EXPECT_EQ(off.out.find("      pull dir"), std::string::npos) << off.out;
  EXPECT_EQ(run("plan --actions paper " + rows()).out.find("      pull dir"), std::string::npos);
}

TEST_F(GraspablePullCli, ClearClearsTheRowsWithThemAndLeavesBoxesWithout) {
  // Pulls aside along the nearest direction only: the pulls until graspable make the difference.
  const CommandRun on = run("clear --json --pull-directions nearest " + rows());
  EXPECT_EQ(on.exit_code, 0) << on.err;
  EXPECT_EQ(nlohmann::json::parse(on.out).at("status"), "cleared");
  // Without them, and with pulls aside along the direction nearest to the robot only.
  const CommandRun off =
      run("clear --json --graspable-pulls off --pull-directions nearest " + rows());
  EXPECT_EQ(off.exit_code, 12) << off.err;
  EXPECT_FALSE(nlohmann::json::parse(off.out).at("left").empty());
  EXPECT_EQ(run("clear --pull-directions sideways " + rows()).exit_code, 30);
}

TEST_F(GraspablePullCli, ABadValueIsRefused) {
  const CommandRun bad = run("plan --graspable-pulls maybe " + rows());
  EXPECT_EQ(bad.exit_code, 30) << bad.err;
  EXPECT_TRUE(bad.out.empty()) << bad.out;
}

// MuJoCo drags too (the closed fingers pressed on the top): the rows are cleared in physics,
// with at least one pull executed.
TEST_F(GraspablePullCli, MujocoClearsTheRowsWithPulls) {
  const CommandRun r = run("clear --json --sim mujoco " + rows());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("status"), "cleared");
  int pulls = 0;
  for (const auto& step : j.at("steps")) pulls += step.value("pull", false) ? 1 : 0;
  EXPECT_GE(pulls, 1);
}

}  // namespace
