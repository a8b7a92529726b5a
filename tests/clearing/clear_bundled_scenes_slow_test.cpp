// `tabula clear`'s loop clears every bundled scene — the paper's demo with the WAM and with the
// Panda, and every original world — without push noise and with it (several seeds).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

#include "tabula/clearing/clearing_loop.hpp"
#include "tabula/scene/scene_io.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace tabula::clearing {
namespace {

namespace fs = std::filesystem;

constexpr double kPushNoise = 0.1;
constexpr int kNoiseSeeds = 3;

struct Case {
  std::string scene;  ///< under data/scenes
  double noise;
  std::uint64_t seed;
};

std::vector<Case> cases() {
  std::vector<std::string> scenes = {"paper_fig1.json", "paper_fig1_panda.json"};
  const fs::path originals = fs::path(TABULA_TEST_DATA_DIR) / ".." / ".." / "data" / "scenes" /
                             "original";
  std::vector<std::string> worlds;
  for (const auto& entry : fs::directory_iterator(originals)) {
    worlds.push_back("original/" + entry.path().filename().string());
  }
  std::sort(worlds.begin(), worlds.end());
  scenes.insert(scenes.end(), worlds.begin(), worlds.end());
  std::vector<Case> out;
  for (const std::string& s : scenes) {
    out.push_back({s, 0, 0});
    for (int seed = 1; seed <= kNoiseSeeds; ++seed) {
      out.push_back({s, kPushNoise, static_cast<std::uint64_t>(seed)});
    }
  }
  return out;
}

class ClearBundled : public ::testing::TestWithParam<Case> {};

TEST_P(ClearBundled, IsCleared) {
  const Case& c = GetParam();
  const scene::Scene scene = scene::read_scene_file(
      fs::path(TABULA_TEST_DATA_DIR) / ".." / ".." / "data" / "scenes" / c.scene);
  sim::KinematicOptions sim;
  sim.push_noise = c.noise;
  sim.seed = c.seed;
  sim::KinematicExecutor executor(scene, sim);
  const ClearingResult r = run_clearing(executor, {});
  EXPECT_EQ(r.status, ClearingStatus::Cleared) << c.scene << ": " << r.stop_reason;
  EXPECT_TRUE(r.left.empty());
  EXPECT_TRUE(r.final_scene.objects.empty());
  // Every object leaves by a grasp (none is pushed off the table).
  EXPECT_TRUE(r.fell_off.empty());
  int grasps = 0;
  for (const StepRecord& s : r.steps) {
    grasps += s.action == "grasp" ? 1 : 0;
    EXPECT_FALSE(s.waypoints.empty()) << s.pddl;
  }
  EXPECT_EQ(grasps, static_cast<int>(scene.objects.size()));
}

INSTANTIATE_TEST_SUITE_P(Scenes, ClearBundled, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           const Case& c = param_info.param;
                           std::string name = c.scene.substr(0, c.scene.size() - 5);
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name + (c.noise > 0 ? "_noise_seed" + std::to_string(c.seed)
                                                      : "_exact");
                         });

}  // namespace
}  // namespace tabula::clearing
