// data/scenes/original/*.json against the authors' worlds (tests/data/scenes/original_worlds.tsv,
// the bundled copy of shared/scenes/original_worlds.tsv): one file per world, ids, shapes, sizes
// and poses as in the TSV; every file loads, snapping only by what the physics left (< 2 mm).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tabula/scene/scene_io.hpp"

namespace tabula::scene {
namespace {

namespace fs = std::filesystem;
using geometry::Vec3;

const fs::path kTsv = fs::path(TABULA_TEST_DATA_DIR) / "scenes" / "original_worlds.tsv";
const fs::path kScenes =
    fs::path(TABULA_TEST_DATA_DIR) / ".." / ".." / "data" / "scenes" / "original";
constexpr double kRotationTolerance = 1e-12;
constexpr std::size_t kTsvColumns = 12;

struct Row {
  std::string world, model, shape;
  Vec3 size, xyz, rpy;
};

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, '\t')) fields.push_back(field);
  return fields;
}

std::map<std::string, std::vector<Row>> read_tsv() {
  std::ifstream in(kTsv);
  EXPECT_TRUE(in) << kTsv;
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "world\tmodel\tshape\tsize_x\tsize_y\tsize_z\tx\ty\tz\troll\tpitch\tyaw");
  std::map<std::string, std::vector<Row>> worlds;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split_tabs(line);
    EXPECT_EQ(f.size(), kTsvColumns) << line;
    if (f.size() != kTsvColumns) continue;
    Row row{f[0],
            f[1],
            f[2],
            {std::stod(f[3]), std::stod(f[4]), std::stod(f[5])},
            {std::stod(f[6]), std::stod(f[7]), std::stod(f[8])},
            {std::stod(f[9]), std::stod(f[10]), std::stod(f[11])}};
    worlds[row.world].push_back(row);
  }
  return worlds;
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

Vec3 vec3(const nlohmann::json& array) {
  return {array.at(0).get<double>(), array.at(1).get<double>(), array.at(2).get<double>()};
}

TEST(OriginalWorlds, OneFilePerWorld) {
  const auto worlds = read_tsv();
  EXPECT_EQ(worlds.size(), 8u);
  std::set<std::string> files;
  for (const auto& entry : fs::directory_iterator(kScenes)) {
    if (entry.path().extension() == ".json") files.insert(entry.path().stem().string());
  }
  std::set<std::string> names;
  for (const auto& [world, rows] : worlds) names.insert(world);
  EXPECT_EQ(files, names);
}

TEST(OriginalWorlds, FilesHoldTheTsvValues) {
  for (const auto& [world, rows] : read_tsv()) {
    SCOPED_TRACE(world);
    const nlohmann::json json = read_json(kScenes / (world + ".json"));
    EXPECT_EQ(json.at("format"), "tabula-scene/1");
    EXPECT_EQ(vec3(json.at("table").at("pose").at("xyz")), Vec3(0.8, 0.0, 0.74));
    EXPECT_EQ(json.at("table").at("size"), nlohmann::json::parse("[0.9, 1.0]"));
    EXPECT_EQ(json.at("robot").at("model"), "wam");
    EXPECT_EQ(vec3(json.at("robot").at("base").at("xyz")), Vec3(0.1, 0.0, 1.071));
    EXPECT_EQ(vec3(json.at("robot").at("base").at("rpy")), Vec3::Zero());
    EXPECT_EQ(json.at("gripper"), nlohmann::json::parse(R"({"preset": "default"})"));
    const nlohmann::json& objects = json.at("objects");
    ASSERT_EQ(objects.size(), rows.size());
    std::map<std::string, int> seen;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& row = rows[i];
      const nlohmann::json& object = objects[i];
      const int count = ++seen[row.model];
      EXPECT_EQ(object.at("id"), count == 1 ? row.model : row.model + "_" + std::to_string(count));
      EXPECT_EQ(object.at("shape"), row.shape);
      if (row.shape == "box") {
        EXPECT_EQ(vec3(object.at("size")), row.size);
      } else {
        ASSERT_EQ(row.shape, "cylinder");
        EXPECT_EQ(row.size.x(), row.size.y());
        EXPECT_EQ(object.at("radius").get<double>(), row.size.x() / 2);
        EXPECT_EQ(object.at("height").get<double>(), row.size.z());
      }
      EXPECT_EQ(vec3(object.at("pose").at("xyz")), row.xyz);
      EXPECT_EQ(vec3(object.at("pose").at("rpy")), row.rpy);
    }
  }
}

TEST(OriginalWorlds, EveryFileLoadsWithSmallSnaps) {
  for (const auto& [world, rows] : read_tsv()) {
    SCOPED_TRACE(world);
    const Scene scene = read_scene_file(kScenes / (world + ".json"));
    ASSERT_EQ(scene.objects.size(), rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const SceneObject& object = scene.objects[i];
      EXPECT_EQ(object.X_WO.translation().x(), rows[i].xyz.x());
      EXPECT_EQ(object.X_WO.translation().y(), rows[i].xyz.y());
      EXPECT_NEAR(object.X_WO.translation().z(), rows[i].xyz.z(), scene.planning.contact_tolerance);
      EXPECT_TRUE(object.X_WO.linear().isApprox(
          geometry::pose_from_xyz_rpy(rows[i].xyz, rows[i].rpy).linear(), kRotationTolerance));
    }
    // Every note is a snap up by at most the README's 1 mm (plus the tilt of a settled object).
    for (const std::string& note : scene.notes) {
      EXPECT_THAT(note,
                  ::testing::MatchesRegex(R"(.*: snapped (<0\.1|[01]\.[0-9]) mm up onto .*)"));
    }
  }
}

TEST(OriginalWorlds, SnapNotes) {
  // simple3_1: three boxes 1 mm into the table (z = 0.7790 for an 8 cm cube, and so on).
  EXPECT_EQ(read_scene_file(kScenes / "simple3_1.json").notes,
            (std::vector<std::string>{"wood_cube_8cm: snapped 1.0 mm up onto the table",
                                      "wood_rectangle: snapped 1.0 mm up onto the table",
                                      "wood_cube_10cm: snapped 1.0 mm up onto the table"}));
  EXPECT_EQ(read_scene_file(kScenes / "simple5_1.json").notes,
            (std::vector<std::string>{"wood_cube_5cm: snapped 0.2 mm up onto the table",
                                      "wood_cylinder_5x2cm: snapped 0.6 mm up onto wood_cube_10cm",
                                      "rectangle_green: snapped 0.4 mm up onto the table",
                                      "wood_rectangle: snapped <0.1 mm up onto the table",
                                      "wood_cube_10cm: snapped 0.3 mm up onto the table"}));
}

TEST(OriginalWorlds, TheCylinderOfSimple5RestsOnTheTallBox) {
  const Scene scene = read_scene_file(kScenes / "simple5_1.json");
  const int cylinder = find_object(scene, "wood_cylinder_5x2cm");
  ASSERT_GE(cylinder, 0);
  EXPECT_THAT(scene.notes,
              ::testing::Contains(::testing::StartsWith("wood_cylinder_5x2cm: snapped ")));
  EXPECT_THAT(scene.notes, ::testing::Contains(::testing::EndsWith(" onto wood_cube_10cm")));
  const int box = find_object(scene, "wood_cube_10cm");
  EXPECT_NEAR(solid_of(scene.objects[cylinder]).min_z(), solid_of(scene.objects[box]).max_z(),
              1e-12);
}

}  // namespace
}  // namespace tabula::scene
