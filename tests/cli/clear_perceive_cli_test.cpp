// `tabula clear SCENE --perceive` (issue 9, item 6): the loop plans on what a virtual Kinect
// sees of the executor's world, and the world (not the perceived scene) ends up clear.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "exit_codes.hpp"
#include "support/bundled_scenes.hpp"
#include "support/cli_run.hpp"

namespace {

using tabula::test::CommandRun;

std::string scene_path(const std::string& name) {
  return "'" + tabula::test::bundled_scene_path(name) + "'";
}

class ClearPerceiveCli : public tabula::test::CliTest {};

TEST_F(ClearPerceiveCli, PaperFigureOneIsClearedFromTheCamerasView) {
  const CommandRun r = run("clear " + scene_path("paper_fig1.json") + " --perceive --seed 1");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("planning on what the camera sees (kinect noise, seed 1)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("cleared: 7 of 7 objects removed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the world has 0 objects left on the table"), std::string::npos) << r.out;
}

TEST_F(ClearPerceiveCli, JsonReportsPerceptionAndTheWorldLeft) {
  const CommandRun r =
      run("clear " + scene_path("original/test1.json") + " --perceive --seed 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("status"), "cleared");
  EXPECT_EQ(j.at("perception").at("noise"), "kinect");
  EXPECT_EQ(j.at("perception").at("seed"), 2);
  EXPECT_EQ(j.at("perception").at("world_objects_left"), 0);
  // One observation per decision, the last one seeing the table empty.
  EXPECT_EQ(j.at("perception").at("observations").get<int>(),
            static_cast<int>(j.at("steps").size()) + 1);
}

TEST_F(ClearPerceiveCli, NoiseNeedsPerceiveAndSeedNeedsNoiseOrPerceive) {
  CommandRun r = run("clear " + scene_path("paper_fig1.json") + " --noise none");
  EXPECT_EQ(r.exit_code, tabula::cli::kUsageError);
  EXPECT_NE(r.err.find("--noise requires --perceive"), std::string::npos) << r.err;
  r = run("clear " + scene_path("paper_fig1.json") + " --seed 3");
  EXPECT_EQ(r.exit_code, tabula::cli::kUsageError);
  EXPECT_NE(r.err.find("--seed requires --push-noise or --perceive"), std::string::npos) << r.err;
  r = run("clear " + scene_path("paper_fig1.json") + " --perceive --noise loud");
  EXPECT_EQ(r.exit_code, tabula::cli::kUsageError);
  EXPECT_NE(r.err.find("--noise"), std::string::npos) << r.err;
}

}  // namespace
