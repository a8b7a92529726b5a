// tabula render, tabula perceive and tabula plan CLOUD, run as a user would: exit codes,
// messages, the files written (and not written).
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

std::string milk_cloud() {
  return (fs::path(TABULA_TEST_DATA_DIR) / "clouds" / "milk_cartoon_all_small_clorox.pcd").string();
}

class PerceptionCli : public CliTest {};

TEST_F(PerceptionCli, RenderWritesAnOrganizedCloudDeterministicallyForASeed) {
  const std::string scene = bundled_scene_path("paper_fig1.json");
  CommandRun r = run("render " + scene + " -o a.pcd --seed 5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr(": 640x480, "));
  ASSERT_EQ(run("render " + scene + " -o b.pcd --seed 5").exit_code, 0);
  ASSERT_EQ(run("render " + scene + " -o c.pcd --seed 6").exit_code, 0);
  ASSERT_EQ(run("render " + scene + " -o d.pcd --noise none").exit_code, 0);
  const std::string a = slurp(dir_ / "a.pcd");
  EXPECT_EQ(a, slurp(dir_ / "b.pcd"));
  EXPECT_NE(a, slurp(dir_ / "c.pcd"));
  EXPECT_NE(a, slurp(dir_ / "d.pcd"));
  EXPECT_THAT(a.substr(0, 400), HasSubstr("WIDTH 640\nHEIGHT 480\nVIEWPOINT "));
  EXPECT_THAT(a.substr(0, 400), HasSubstr("FIELDS x y z label\n"));
  EXPECT_THAT(a.substr(0, 400), HasSubstr("DATA binary\n"));
}

TEST_F(PerceptionCli, RenderErrors) {
  const std::string scene = bundled_scene_path("paper_fig1.json");
  CommandRun r = run("render " + scene + " -o a.pcd --noise loud");
  EXPECT_EQ(r.exit_code, 30);
  EXPECT_THAT(r.err, HasSubstr("--noise"));
  r = run("render missing.json -o a.pcd");
  EXPECT_EQ(r.exit_code, 31);
  EXPECT_THAT(r.err, HasSubstr("tabula render: missing.json: cannot read: No such file or directory"));
  r = run("render " + scene + " -o no/such/dir/a.pcd");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_THAT(r.err, HasSubstr("no/such/dir/a.pcd: cannot write"));
  r = run("render " + scene);
  EXPECT_EQ(r.exit_code, 30);
  EXPECT_FALSE(fs::exists(dir_ / "a.pcd"));
}

TEST_F(PerceptionCli, PerceiveTheRealCloudWritesThreeObjectsAndTheLabels) {
  CommandRun r = run("perceive " + milk_cloud() + " -o scene.json --segments-out seg.pcd");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr(": 3 objects (world frame from the table plane)"));
  const nlohmann::json scene = nlohmann::json::parse(slurp(dir_ / "scene.json"));
  EXPECT_EQ(scene.at("format"), "tabula-scene/1");
  EXPECT_EQ(scene.at("objects").size(), 3u);
  const std::string seg = slurp(dir_ / "seg.pcd");
  EXPECT_THAT(seg.substr(0, 400), HasSubstr("FIELDS x y z rgba label\n"));
  EXPECT_THAT(seg.substr(0, 400), HasSubstr("WIDTH 640\nHEIGHT 480\n"));
  // The perceived scene is a scene file tabula plan reads.
  r = run("plan scene.json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("plan: "));
}

TEST_F(PerceptionCli, PerceiveJson) {
  const CommandRun r = run("perceive --json " + milk_cloud());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("format"), "tabula-perception/1");
  EXPECT_EQ(j.at("frame"), "table plane");
  EXPECT_EQ(j.at("objects").size(), 3u);
  EXPECT_EQ(j.at("scene").at("objects").size(), 3u);
  EXPECT_TRUE(j.at("timings_ms").contains("segmentation"));
}

TEST_F(PerceptionCli, PerceiveErrorsAreExit31NamingTheFile) {
  write("garbage.pcd", "hello\n");
  CommandRun r = run("perceive garbage.pcd");
  EXPECT_EQ(r.exit_code, 31);
  EXPECT_EQ(r.err, "tabula perceive: garbage.pcd: not a readable PCD file (no FIELDS)\n");
  write("nan.pcd",
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
        "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\nnan nan nan\n");
  r = run("perceive nan.pcd -o out.json");
  EXPECT_EQ(r.exit_code, 31);
  EXPECT_EQ(r.err, "tabula perceive: nan.pcd: no valid point (all 1 are NaN or infinite)\n");
  EXPECT_FALSE(fs::exists(dir_ / "out.json"));
  r = run("perceive missing.ply");
  EXPECT_EQ(r.exit_code, 31);
  EXPECT_EQ(r.err, "tabula perceive: missing.ply: cannot read: No such file or directory\n");
  write("setup.json", R"({"format": "tabula-setup/1", "camera": {"pose": {"xyz": [0, 0]}}})");
  r = run("perceive " + milk_cloud() + " --setup setup.json");
  EXPECT_EQ(r.exit_code, 31);
  EXPECT_THAT(r.err, HasSubstr("setup.json: camera.pose"));
  r = run("perceive " + milk_cloud() + " --segmentation magic");
  EXPECT_EQ(r.exit_code, 30);
}

TEST_F(PerceptionCli, PlanAcceptsARenderedCloudAndLccpRuns) {
  ASSERT_EQ(run("render " + bundled_scene_path("paper_fig1.json") + " -o fig1.pcd --seed 2").exit_code, 0);
  CommandRun r = run("plan fig1.pcd");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("scene fig1.pcd: 7 objects"));
  EXPECT_THAT(r.out, HasSubstr("plan: "));
  r = run("perceive fig1.pcd --segmentation lccp -o lccp.json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "lccp.json"));
  r = run("plan missing.pcd");
  EXPECT_EQ(r.exit_code, 31);
  EXPECT_THAT(r.err, HasSubstr("tabula plan: missing.pcd: cannot read: No such file or directory"));
}

}  // namespace
}  // namespace tabula::test
