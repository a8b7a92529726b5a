// `tabula bench clear --perceive` reports the perceived rate beside the ground truth (slow: two
// scenes cleared twice). That every bundled scene is cleared with --perceive, with several
// seeds: perceive_clear_slow_test.cpp.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "support/bundled_scenes.hpp"
#include "support/cli_run.hpp"

namespace {

using tabula::test::CommandRun;

std::string scene_path(const std::string& name) {
  return "'" + tabula::test::bundled_scene_path(name) + "'";
}

class ClearPerceiveSlow : public tabula::test::CliTest {};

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
