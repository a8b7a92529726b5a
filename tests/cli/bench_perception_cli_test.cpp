// `tabula bench perception`, run as a user would: the labelled cloud's scores, a rendered scene
// compared with its truth (JSON), the text table, and the errors' exit codes and messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/bundled_scenes.hpp"
#include "support/cli_run.hpp"

namespace tabula::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string cloud(const std::string& name) {
  return (fs::path(TABULA_TEST_DATA_DIR) / "clouds" / name).string();
}

class BenchPerceptionCli : public CliTest {};

TEST_F(BenchPerceptionCli, ScoresALabelledCloudAndARenderedSceneAsJson) {
  // mOSD learn21 (three stacked boxes) and the bundled simple4_1 (four boxes, two touching).
  const CommandRun r = run("bench perception " + cloud("mosd_learn21.pcd") + " " +
                           bundled_scene_path("original/simple4_1.json") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("format"), "tabula-bench-perception/1");
  ASSERT_EQ(j.at("labelled").size(), 1u);
  const nlohmann::json& l = j.at("labelled")[0];
  EXPECT_EQ(l.at("objects"), 3);
  // The target: ≥ 90 % of the ground-truth objects found with the default.
  const nlohmann::json& totals = j.at("totals").at("euclidean");
  EXPECT_GE(totals.at("found_percent").get<double>(), 90.0);
  EXPECT_EQ(totals.at("under_segmented"), 0);
  for (const auto& o : l.at("euclidean").at("objects")) EXPECT_GE(o.at("iou").get<double>(), 0.5);
  EXPECT_TRUE(l.at("lccp").contains("found"));  // side by side
  // The rendered scene: every object found, centroids within 1 cm and footprint IoU ≥ 0.7 for
  // the objects not hidden, the table plane within 1° and 5 mm.
  ASSERT_EQ(j.at("rendered").size(), 1u);
  const nlohmann::json& e = j.at("rendered")[0].at("euclidean");
  EXPECT_EQ(j.at("rendered")[0].at("objects"), 4);
  EXPECT_EQ(e.at("perceived"), 4);
  ASSERT_EQ(e.at("matched").size(), 4u);
  int unhidden = 0;
  for (const auto& m : e.at("matched")) {
    if (m.at("hidden").get<bool>()) continue;  // rectangle_green behind wood_cube_10cm, and one
                                               // of the touching pair behind the other
    ++unhidden;
    EXPECT_LT(m.at("centroid_error_m").get<double>(), 0.01);
    EXPECT_GE(m.at("footprint_iou").get<double>(), 0.7);
  }
  EXPECT_EQ(unhidden, 2);
  EXPECT_LT(e.at("plane_angle_deg").get<double>(), 1.0);
  EXPECT_LT(std::abs(e.at("plane_offset_m").get<double>()), 0.005);
  EXPECT_TRUE(e.at("facts").contains("block_grasp"));
}

TEST_F(BenchPerceptionCli, PrintsATableOfBothSegmentations) {
  fs::create_directories(dir_ / "labelled");
  fs::copy_file(cloud("mosd_learn21.pcd"), dir_ / "labelled" / "learn21.pcd");
  const CommandRun r = run("bench perception labelled");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("labelled/learn21.pcd"));
  EXPECT_THAT(r.out, HasSubstr("euclidean: 3 of 3 objects found (100.0 %)"));
  EXPECT_THAT(r.out, HasSubstr("lccp: "));
}

TEST_F(BenchPerceptionCli, ACloudWithoutLabelsOrABadSceneIsExit31) {
  CommandRun r = run("bench perception " + cloud("milk_cartoon_all_small_clorox.pcd"));
  EXPECT_EQ(r.exit_code, 31);
  EXPECT_THAT(r.err, HasSubstr("milk_cartoon_all_small_clorox.pcd: no label field (ground truth)"));
  r = run("bench perception " + write("bad.json", "{\"format\": \"tabula-scene/1\"}"));
  EXPECT_EQ(r.exit_code, 31);
  EXPECT_THAT(r.err, HasSubstr("bad.json"));
  r = run("bench perception --generated -1");
  EXPECT_EQ(r.exit_code, 30);
}

}  // namespace
}  // namespace tabula::test
