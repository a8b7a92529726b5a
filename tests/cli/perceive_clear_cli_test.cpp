// `bench clear SCENE... --perceive` renders each scene file with the scene's own camera (its
// "camera" field), as `clear --perceive` does; generated tables and files without one get the
// default camera (issue 9, item 6).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "exit_codes.hpp"
#include "support/bundled_scenes.hpp"
#include "support/cli_run.hpp"

namespace {

using tabula::test::CommandRun;

class PerceiveClearCli : public tabula::test::CliTest {
 protected:
  /// data/scenes/original/test2.json with a camera above the table looking straight up: its
  /// clouds hold no table.
  std::string scene_with_camera_looking_up() {
    std::ifstream in(tabula::test::bundled_scene_path("original/test2.json"));
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(text.str());
    j["camera"] = {{"pose", {{"xyz", {0.8, 0.0, 1.4}}, {"rpy", {0.0, 0.0, 0.0}}}}};
    return write("looking_up.json", j.dump(1));
  }
};

TEST_F(PerceiveClearCli, BenchUsesTheScenesCamera) {
  const std::string scene = scene_with_camera_looking_up();
  const CommandRun bench = run("bench clear '" + scene + "' --perceive --seed 1 --jobs 1");
  EXPECT_EQ(bench.exit_code, tabula::cli::kInputError) << bench.out << bench.err;
  EXPECT_NE(bench.err.find("too few valid points to find a table plane"), std::string::npos)
      << bench.err;
  // clear sees it the same way.
  const CommandRun clear = run("clear '" + scene + "' --perceive --seed 1");
  EXPECT_EQ(clear.exit_code, tabula::cli::kInputError) << clear.out << clear.err;
  EXPECT_NE(clear.err.find("too few valid points to find a table plane"), std::string::npos)
      << clear.err;
}

TEST_F(PerceiveClearCli, BenchWithoutASceneCameraUsesTheDefaultOne) {
  const CommandRun r =
      run("bench clear '" + tabula::test::bundled_scene_path("original/test2.json") +
          "' --perceive --seed 1 --jobs 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("tables_cleared"), 1) << j.dump();
  EXPECT_EQ(j.at("objects_removed"), 3) << j.dump();
}

}  // namespace
