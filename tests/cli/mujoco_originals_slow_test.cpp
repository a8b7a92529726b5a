// `tabula clear --sim mujoco` clears every bundled original world (data/scenes/original/), with
// nothing lost off the table (about 10 s of CPU together: labelled slow).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/bundled_scenes.hpp"
#include "support/cli_run.hpp"

namespace {

class MujocoOriginals : public tabula::test::CliTest {};

TEST_F(MujocoOriginals, EveryOriginalWorldIsCleared) {
  const std::filesystem::path dir = tabula::test::bundled_scene_path("original");
  int worlds = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    ++worlds;
    const tabula::test::CommandRun r = run("clear --sim mujoco --json '" + entry.path().string() + "'");
    ASSERT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "cleared") << entry.path();
    EXPECT_TRUE(j["fell_off"].empty()) << entry.path() << ": " << j["fell_off"].dump();
    EXPECT_GT(j["sim"]["simulated_s"].get<double>(), 0) << entry.path();
  }
  EXPECT_EQ(worlds, 8);
}

}  // namespace
