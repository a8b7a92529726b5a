// `tabula clear --perceive` on more seeds and on the bundled original worlds (slow: a few
// seconds each). The worlds whose objects stand apart are cleared; those with touching objects
// or stacks (simple3_1, simple3_2, simple3_3, simple4_1, simple5_1, test3) are not yet: the
// default segmentation merges touching objects into one segment (issue 9, item 4, open), and a
// merged segment is too wide to grasp. For those the run must still end cleanly (0, 12 or 13)
// and say what is left in the world.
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

class ClearPerceiveSlow : public tabula::test::CliTest {
 protected:
  nlohmann::json clear(const std::string& scene, int seed, int* exit_code) {
    const CommandRun r = run("clear " + scene_path(scene) + " --perceive --json --seed " +
                             std::to_string(seed));
    *exit_code = r.exit_code;
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == tabula::cli::kPartiallyCleared ||
                r.exit_code == tabula::cli::kNotCleared)
        << scene << " seed " << seed << ": " << r.exit_code << "\n" << r.err;
    return nlohmann::json::parse(r.out);
  }
};

TEST_F(ClearPerceiveSlow, PaperFigureOneIsClearedWithEverySeed) {
  for (const int seed : {2, 3}) {
    int code = -1;
    const nlohmann::json j = clear("paper_fig1.json", seed, &code);
    EXPECT_EQ(code, 0) << "seed " << seed;
    EXPECT_EQ(j.at("perception").at("world_objects_left"), 0) << "seed " << seed;
  }
}

TEST_F(ClearPerceiveSlow, OriginalWorldsWithObjectsApartAreCleared) {
  for (const std::string scene : {"original/test1.json", "original/test2.json"}) {
    int code = -1;
    const nlohmann::json j = clear(scene, 1, &code);
    EXPECT_EQ(code, 0) << scene;
    EXPECT_EQ(j.at("perception").at("world_objects_left"), 0) << scene;
  }
}

TEST_F(ClearPerceiveSlow, OriginalWorldsWithTouchingObjectsEndCleanly) {
  for (const std::string scene :
       {"original/simple3_1.json", "original/simple3_2.json", "original/simple3_3.json",
        "original/simple4_1.json", "original/simple5_1.json", "original/test3.json"}) {
    int code = -1;
    const nlohmann::json j = clear(scene, 1, &code);
    EXPECT_TRUE(j.at("perception").contains("world_objects_left")) << scene;
  }
}

TEST_F(ClearPerceiveSlow, BenchReportsThePerceivedRateBesideTheGroundTruth) {
  const CommandRun r = run("bench clear --perceive --jobs 1 " + scene_path("paper_fig1.json") +
                           " " + scene_path("original/test1.json") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("perceive").at("noise"), "kinect");
  EXPECT_EQ(j.at("ground_truth").at("tables_cleared"), 2);
  EXPECT_EQ(j.at("ground_truth").at("objects"), 10);
  EXPECT_EQ(j.at("ground_truth").at("objects_removed"), 10);
  // The perceived run's objects are the world's (7 + 3), counted in the world.
  EXPECT_EQ(j.at("objects"), 10) << j.dump();
  EXPECT_EQ(j.at("tables_cleared"), 2) << j.dump();
}

}  // namespace
