// System tests of the MuJoCo executor and --settle through the built binary: `clear --sim
// mujoco` clears the paper's table and the authors' worlds; `plan --settle` loads a board
// leaning on a cube that the loader refuses without it; no file is left behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "support/bundled_scenes.hpp"
#include "support/cli_run.hpp"

namespace {

namespace fs = std::filesystem;

using tabula::test::CommandRun;

std::string scene_path(const std::string& name) { return tabula::test::bundled_scene_path(name); }

/// A 20 × 5 × 2 cm board leaning at 30° on an 8 cm cube, sunk 6 mm into the table and the cube
/// (as the authors' exported worlds are), and a free block.
constexpr const char* kLeaningBoard = R"({"format": "tabula-scene/1",
 "table": {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0, 0, 0]}, "size": [0.9, 1.0]},
 "objects": [
  {"id": "cube", "shape": "box", "size": [0.08, 0.08, 0.08],
   "pose": {"xyz": [0.6, 0.0, 0.78], "rpy": [0, 0, 0]}},
  {"id": "board", "shape": "box", "size": [0.2, 0.05, 0.02],
   "pose": {"xyz": [0.50304, 0.0, 0.79266], "rpy": [0, -0.5235987755982988, 0]}},
  {"id": "block", "shape": "box", "size": [0.05, 0.05, 0.05],
   "pose": {"xyz": [0.8, 0.2, 0.765], "rpy": [0, 0, 0]}}],
 "robot": {"model": "wam", "base": {"xyz": [0.1, 0.0, 1.071], "rpy": [0, 0, 0]}}})";

class MujocoCli : public tabula::test::CliTest {
 protected:
  std::set<std::string> files() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      names.insert(entry.path().filename().string());
    }
    return names;
  }
};

TEST_F(MujocoCli, ClearThePapersTableInMujoco) {
  const CommandRun r = run("clear --sim mujoco '" + scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find(", mujoco executor\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cleared: 7 of 7 objects removed"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("fell off"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("grasp failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nsimulated: "), std::string::npos) << r.out;
  EXPECT_EQ(files(), std::set<std::string>{"stderr.txt"});  // no MUJOCO_LOG.TXT, no model file
}

TEST_F(MujocoCli, ClearAnOriginalWorldInMujocoAsJson) {
  const CommandRun r =
      run("clear --sim mujoco --json '" + scene_path("original/simple5_1.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["sim"]["executor"], "mujoco");
  EXPECT_GT(j["sim"]["simulated_s"].get<double>(), 5.0);  // 7 actions of seconds each
  EXPECT_EQ(j["status"], "cleared");
  EXPECT_TRUE(j["fell_off"].empty()) << j["fell_off"].dump();
}

TEST_F(MujocoCli, PlanSettleLoadsABoardLeaningOnACube) {
  write("lean.json", kLeaningBoard);
  CommandRun r = run("plan lean.json");
  EXPECT_EQ(r.exit_code, 31);
  EXPECT_EQ(r.err, "tabula plan: lean.json: objects[1] (\"board\"): sinks 6.0 mm into the table\n");
  r = run("plan --settle --actions paper lean.json");  // the paper's facts: one grasp each
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("  note: settled in MuJoCo: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  note: board: settled "), std::string::npos) << r.out;
  // The board is planned on: it lies on the cube's edge, so the cube's grasp waits for it.
  EXPECT_NE(r.out.find("(block_grasp o1 o0)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plan: 3 steps"), std::string::npos) << r.out;
  EXPECT_EQ(files(), (std::set<std::string>{"lean.json", "stderr.txt"}));
}

TEST_F(MujocoCli, AnUnknownExecutorAndPushNoiseInPhysicsAreBadCommandLines) {
  CommandRun r = run("clear --sim bullet '" + scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 30);
  EXPECT_NE(r.err.find("--sim"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bullet"), std::string::npos) << r.err;
  r = run("clear --sim mujoco --push-noise 0.1 '" + scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 30);
  EXPECT_EQ(r.err, "tabula clear: --push-noise: only the kinematic executor adds noise (--sim "
                   "mujoco is physical)\n");
}

TEST_F(MujocoCli, ClearSettleSaysWhatMoved) {
  // The block alone is cleared (--goal), after the board and cube were settled.
  write("lean.json", kLeaningBoard);
  const CommandRun r = run("clear --settle --sim mujoco --no-ik --goal block lean.json");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("\n  note: board: settled "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cleared: 1 of 1 objects removed"), std::string::npos) << r.out;
}

}  // namespace
