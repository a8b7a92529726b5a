// Perception end to end: rendered bundled scenes perceived back (count, centroids, the table
// plane), the real Kinect cloud (3 objects), unorganized clouds, setup files, the error cases.
#include "tabula/perception/perceive.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "support/bundled_scenes.hpp"
#include "tabula/geometry/convex_solid.hpp"
#include "tabula/perception/depth_camera.hpp"

namespace tabula::perception {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string cloud_path(const std::string& name) {
  return (fs::path(TABULA_TEST_DATA_DIR) / "clouds" / name).string();
}

/// For each true object, the perceived object nearest to its centre, and that distance.
std::vector<std::pair<int, double>> nearest(const scene::Scene& truth, const scene::Scene& seen) {
  std::vector<std::pair<int, double>> out;
  for (const scene::SceneObject& t : truth.objects) {
    int best = -1;
    double best_d = 1e9;
    for (std::size_t j = 0; j < seen.objects.size(); ++j) {
      const double d = (seen.objects[j].X_WO.translation() - t.X_WO.translation()).norm();
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(j);
      }
    }
    out.emplace_back(best, best_d);
  }
  return out;
}

struct RenderedCase {
  std::string scene;
  std::vector<std::string> hidden;  ///< ids of objects another hides in part (no centroid bound)
};

class RenderedScenes : public ::testing::TestWithParam<RenderedCase> {};

TEST_P(RenderedScenes, PerceivedObjectsMatchTheTrueOnes) {
  const scene::Scene truth = scene::read_scene_file(test::bundled_scene_path(GetParam().scene));
  const DepthCamera camera = default_camera(truth);
  const PointCloud cloud = render(truth, camera, {NoiseModel::Kinect, 1});
  const PerceivedScene p = perceive(cloud, {}, "rendered.pcd");
  EXPECT_EQ(p.frame_source, "viewpoint");
  ASSERT_EQ(p.scene.objects.size(), truth.objects.size());
  const auto matches = nearest(truth, p.scene);
  std::vector<int> used;
  double worst_iou = 1;
  for (std::size_t i = 0; i < truth.objects.size(); ++i) {
    const std::string& id = truth.objects[i].id;
    used.push_back(matches[i].first);
    if (std::find(GetParam().hidden.begin(), GetParam().hidden.end(), id) != GetParam().hidden.end()) {
      EXPECT_LT(matches[i].second, 0.04) << id;
    } else {
      EXPECT_LT(matches[i].second, 0.01) << id;
      // Footprint IoU of the model with the true object (the issue asks ≥ 0.7).
      const auto a = geometry::footprint(scene::solid_of(truth.objects[i]));
      const auto b = geometry::footprint(
          scene::solid_of(p.scene.objects[static_cast<std::size_t>(matches[i].first)]));
      const double common = geometry::convex_intersection_area(a, b);
      const double iou = common / (geometry::polygon_area(a) + geometry::polygon_area(b) - common);
      EXPECT_GE(iou, 0.7) << id;
      worst_iou = std::min(worst_iou, iou);
    }
  }
  RecordProperty("worst_footprint_iou", std::to_string(worst_iou));
  std::sort(used.begin(), used.end());
  EXPECT_EQ(std::unique(used.begin(), used.end()), used.end()) << "one perceived object for two";
  // The table plane within 1° and 5 mm.
  const geometry::Vec3 n_W = camera.X_WC.linear() * p.segmentation.normal_C;
  EXPECT_LT(std::acos(std::min(1.0, n_W.z())) * 180 / std::numbers::pi, 1.0);
  EXPECT_NEAR(p.segmentation.offset, camera.X_WC.translation().z() - truth.table.top_z(), 0.005);
  EXPECT_NEAR(p.scene.table.top_z(), truth.table.top_z(), 0.005);
}

// The bundled scenes whose objects are all more than 1 cm apart and none stands on another
// (beyond_reach's far stack has a 5 mm rim at 1.5 m: one segment; original/simple* have
// touching objects, split now but partly hidden by each other: stack_split_test.cpp and
// `tabula bench perception` measure those).
INSTANTIATE_TEST_SUITE_P(Bundled, RenderedScenes,
                         ::testing::Values(RenderedCase{"paper_fig1.json", {"obj3"}},
                                           RenderedCase{"reach_replan.json", {}},
                                           RenderedCase{"original/simple3_3.json", {}},
                                           RenderedCase{"original/test1.json", {}},
                                           RenderedCase{"original/test2.json", {}},
                                           RenderedCase{"original/test3.json", {}}),
                         [](const auto& param_info) {
                           const std::string& file = param_info.param.scene;
                           std::string name = file.substr(0, file.find('.'));
                           std::replace(name.begin(), name.end(), '/', '_');
                           return name;
                         });

TEST(Perceive, RealKinectCloudHasThreeObjectsAndTheFurnitureIsRejected) {
  const PointCloud cloud = read_cloud(cloud_path("milk_cartoon_all_small_clorox.pcd"));
  const PerceivedScene p = perceive(cloud, {}, "milk.pcd");
  EXPECT_EQ(p.frame_source, "table plane");
  EXPECT_EQ(p.scene.objects.size(), 3u);
  EXPECT_EQ(p.segmentation.object_count, 3);
  // The floor plane the shared README measured: n = (0.006, -0.820, -0.573), d = 0.466.
  EXPECT_GT(p.segmentation.normal_C.dot(Eigen::Vector3d(0.006, -0.820, -0.573).normalized()),
            std::cos(2.0 * std::numbers::pi / 180));
  EXPECT_NEAR(p.segmentation.offset, 0.466, 0.01);
  // The world's z is the plane normal: the table top at 0, objects 0.21-0.26 m tall stand on it.
  EXPECT_NEAR(p.scene.table.top_z(), 0.0, 1e-9);
  for (const scene::SceneObject& o : p.scene.objects) {
    EXPECT_GT(o.X_WO.translation().z(), 0.08) << o.id;
    EXPECT_LT(o.X_WO.translation().z(), 0.15) << o.id;
  }
  const PointCloud labelled = labelled_cloud(cloud, p.segmentation);
  EXPECT_EQ(labelled.label.size(), cloud.size());
  EXPECT_EQ(*std::max_element(labelled.label.begin(), labelled.label.end()), 4u);
}

TEST(Perceive, UnorganizedCloudGivesTheSameObjects) {
  const scene::Scene truth = scene::read_scene_file(test::bundled_scene_path("paper_fig1.json"));
  const PointCloud organized = render(truth, default_camera(truth), {NoiseModel::Kinect, 2});
  PointCloud cloud;
  cloud.X_WC = organized.X_WC;
  for (const Eigen::Vector3f& p : organized.points) {
    if (is_valid(p)) cloud.points.push_back(p);
  }
  cloud.width = static_cast<int>(cloud.points.size());
  const PerceivedScene p = perceive(cloud, {}, "flat.pcd");
  EXPECT_EQ(p.scene.objects.size(), truth.objects.size());
}

TEST(Perceive, NoPlaneIsAnErrorNamingTheFile) {
  PointCloud cloud;
  cloud.points = {{0, 0, 1}, {0.1f, 0, 1}};
  cloud.width = 2;
  try {
    (void)perceive(cloud, {}, "two.pcd");
    FAIL() << "no error";
  } catch (const CloudError& e) {
    EXPECT_EQ(std::string(e.what()), "two.pcd: too few valid points to find a table plane");
  }
}

class SetupFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tabula_setup_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& text) {
    std::ofstream(dir_ / "setup.json") << text;
    return dir_ / "setup.json";
  }
  std::string error_of(const std::string& text) {
    try {
      (void)read_setup_file(write(text));
    } catch (const scene::SceneError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

TEST_F(SetupFile, CameraPoseFromTheSetupPlacesTheWorld) {
  const scene::Scene truth = scene::read_scene_file(test::bundled_scene_path("paper_fig1.json"));
  const DepthCamera camera = default_camera(truth);
  PointCloud cloud = render(truth, camera, {NoiseModel::Kinect, 3});
  cloud.X_WC = geometry::Pose::Identity();  // as a real driver writes it
  const geometry::Vec3 xyz = camera.X_WC.translation();
  const geometry::Vec3 rpy = geometry::rpy_from_rotation(camera.X_WC.linear());
  std::ostringstream text;
  text.precision(17);
  text << R"({"format": "tabula-setup/1", "camera": {"pose": {"xyz": [)" << xyz.x() << ", " << xyz.y()
       << ", " << xyz.z() << R"(], "rpy": [)" << rpy.x() << ", " << rpy.y() << ", " << rpy.z()
       << R"(]}}, "robot": {"model": "wam", "base": {"xyz": [0.1, 0, 1.071], "rpy": [0, 0, 0]}},
           "gripper": {"preset": "default"}})";
  PerceiveOptions options;
  options.setup = read_setup_file(write(text.str()));
  const PerceivedScene p = perceive(cloud, options, "cloud.pcd");
  EXPECT_EQ(p.frame_source, "setup");
  ASSERT_EQ(p.scene.objects.size(), truth.objects.size());
  EXPECT_LT(nearest(truth, p.scene)[0].second, 0.01);
  EXPECT_TRUE(p.scene.robot.X_WB.isApprox(truth.robot.X_WB, 1e-9));
}

TEST_F(SetupFile, ErrorsNameTheSetupFileAndTheField) {
  const std::string f = (dir_ / "setup.json").string();
  EXPECT_EQ(error_of(R"({"format": "tabula-scene/1"})"), f + ": format: expected \"tabula-setup/1\"");
  EXPECT_EQ(error_of(R"({"format": "tabula-setup/1", "lens": 1})"), f + ": lens: unknown field");
  EXPECT_EQ(error_of(R"({"format": "tabula-setup/1", "camera": {"intrinsics": {"fx": -1}}})"),
            f + ": camera.intrinsics.fx: expected a positive number");
  EXPECT_THAT(error_of(R"({"format": "tabula-setup/1", "gripper": {"opening": "wide"}})"),
              HasSubstr(f + ": gripper.opening: "));
}

}  // namespace
}  // namespace tabula::perception
