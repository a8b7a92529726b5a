// `tabula clear SCENE --perceive` clears data/scenes/paper_fig1.json and every bundled original
// world (data/scenes/original) with Kinect noise, seeds 1, 2 and 3 (issue 9: "What it must
// show"): the loop plans only on what the virtual camera sees, and the world, not the perceived
// scene, ends up empty. Slow: 27 runs of 1-4 s.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "support/bundled_scenes.hpp"
#include "support/cli_run.hpp"

namespace {

using tabula::test::CommandRun;

/// The noise seeds every scene is cleared with.
constexpr int kSeeds[] = {1, 2, 3};

class PerceiveClearSlow : public tabula::test::CliTest,
                          public testing::WithParamInterface<const char*> {};

TEST_P(PerceiveClearSlow, IsClearedWithEverySeed) {
  const std::string scene = GetParam();
  for (const int seed : kSeeds) {
    const CommandRun r = run("clear '" + tabula::test::bundled_scene_path(scene) +
                             "' --perceive --json --seed " + std::to_string(seed));
    EXPECT_EQ(r.exit_code, 0) << scene << " seed " << seed << "\n" << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, /*allow_exceptions=*/false);
    ASSERT_TRUE(j.is_object()) << scene << " seed " << seed << ": " << r.out.substr(0, 200);
    EXPECT_EQ(j.at("status"), "cleared") << scene << " seed " << seed << ": "
                                         << j.value("stop_reason", "");
    EXPECT_EQ(j.at("perception").at("world_objects_left"), 0) << scene << " seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(BundledScenes, PerceiveClearSlow,
                         testing::Values("paper_fig1.json", "original/simple3_1.json",
                                         "original/simple3_2.json", "original/simple3_3.json",
                                         "original/simple4_1.json", "original/simple5_1.json",
                                         "original/test1.json", "original/test2.json",
                                         "original/test3.json"),
                         [](const testing::TestParamInfo<const char*>& param) {
                           std::string name = param.param;
                           name = name.substr(name.rfind('/') + 1);
                           name = name.substr(0, name.find('.'));
                           return name;
                         });

}  // namespace
