// The virtual depth camera: geometry of the returns (pinhole, visible surfaces, labels), the
// default camera, the Kinect noise model's numbers, determinism for a seed, the scene's camera field.
#include "tabula/perception/depth_camera.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/bundled_scenes.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::perception {
namespace {

using ::testing::HasSubstr;

scene::Scene fig1() { return scene::read_scene_file(test::bundled_scene_path("paper_fig1.json")); }

TEST(DepthCamera, DefaultCameraIsOnTheRobotSideLookingDownAtTheTableCentre) {
  const scene::Scene s = fig1();
  const DepthCamera c = default_camera(s);
  const geometry::Vec3 p = c.X_WC.translation();
  EXPECT_NEAR(p.z() - s.table.top_z(), 0.6, 1e-9);
  EXPECT_LT(p.x(), s.table.X_WT.translation().x());  // the robot base is at x = 0
  const geometry::Vec3 forward = c.X_WC.linear().col(2);
  EXPECT_NEAR(std::asin(-forward.z()) * 180 / M_PI, 35.0, 1e-9);
  // The optical axis meets the table at its centre.
  const double t = (s.table.top_z() - p.z()) / forward.z();
  EXPECT_LT((p + t * forward - s.table.X_WT.translation()).norm(), 1e-9);
  EXPECT_NEAR(c.X_WC.linear().determinant(), 1.0, 1e-12);
  EXPECT_EQ(c.intrinsics.width, 640);
  EXPECT_EQ(c.intrinsics.fx, 525.0);
}

TEST(DepthCamera, NoiselessReturnsArePinholeProjectionsOnTheTableAndObjects) {
  const scene::Scene s = fig1();
  const DepthCamera c = default_camera(s);
  const PointCloud cloud = render(s, c, {NoiseModel::None, 0});
  ASSERT_EQ(cloud.width, 640);
  ASSERT_EQ(cloud.height, 480);
  ASSERT_EQ(cloud.label.size(), cloud.size());
  EXPECT_TRUE(cloud.X_WC.isApprox(c.X_WC));
  std::size_t table = 0, objects = 0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * 640 + u;
      const Eigen::Vector3f& p = cloud.points[i];
      if (!is_valid(p)) {
        EXPECT_EQ(cloud.label[i], 0u);
        continue;
      }
      ASSERT_NEAR(525.0 * p.x() / p.z() + 319.5, u, 1e-3);
      ASSERT_NEAR(525.0 * p.y() / p.z() + 239.5, v, 1e-3);
      const geometry::Vec3 p_W = c.X_WC * p.cast<double>();
      if (cloud.label[i] == 1) {
        ++table;
        ASSERT_NEAR(p_W.z(), s.table.top_z(), 1e-5);
      } else {
        ASSERT_GE(cloud.label[i], 2u);
        ++objects;
        const scene::SceneObject& o = s.objects[cloud.label[i] - 2];
        const geometry::Vec3 local = o.X_WO.inverse() * p_W;
        if (o.shape.kind == scene::ShapeKind::Box) {  // on the box's surface
          const geometry::Vec3 q = local.cwiseAbs() - o.shape.size / 2;
          ASSERT_NEAR(q.maxCoeff(), 0.0, 1e-5);
        }
      }
    }
  }
  EXPECT_GT(table, 100000u);
  EXPECT_GT(objects, 5000u);
  // Every object is seen.
  for (std::size_t o = 0; o < s.objects.size(); ++o) {
    EXPECT_NE(std::find(cloud.label.begin(), cloud.label.end(), 2 + o), cloud.label.end()) << o;
  }
}

TEST(DepthCamera, KinectNoiseModelNumbers) {
  EXPECT_DOUBLE_EQ(kinect_axial_sigma(0.4), 0.0012);
  EXPECT_NEAR(kinect_axial_sigma(1.4), 0.0031, 1e-12);
  // 1/8 px of disparity at 1 m is 1/(8·580·0.075) m² / z² ≈ 2.9 mm: depths snap to steps.
  const double z1 = quantize_kinect_depth(1.0);
  EXPECT_NEAR(z1, 1.0, 0.0015);
  EXPECT_EQ(quantize_kinect_depth(1.0004), z1);
  EXPECT_GT(quantize_kinect_depth(1.003), z1);
}

TEST(DepthCamera, SameSeedSameCloudOtherSeedOtherNoise) {
  const scene::Scene s = fig1();
  const DepthCamera c = default_camera(s);
  const PointCloud a = render(s, c, {NoiseModel::Kinect, 7});
  const PointCloud b = render(s, c, {NoiseModel::Kinect, 7});
  const PointCloud other = render(s, c, {NoiseModel::Kinect, 8});
  const PointCloud clean = render(s, c, {NoiseModel::None, 7});
  EXPECT_EQ(pcd_text(a), pcd_text(b));
  EXPECT_NE(pcd_text(a), pcd_text(other));
  // Noise moves points along their rays by millimetres.
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (is_valid(a.points[i]) && is_valid(clean.points[i])) {
      worst = std::max(worst, double(std::abs(a.points[i].z() - clean.points[i].z())));
    }
  }
  EXPECT_GT(worst, 0.001);
  EXPECT_LT(worst, 0.03);
}

TEST(DepthCamera, SceneCameraFieldIsReadAndValidated) {
  const std::string base = R"({"format": "tabula-scene/1",
    "table": {"pose": {"xyz": [0.8, 0, 0.74], "rpy": [0, 0, 0]}, "size": [0.9, 1.0]},
    "objects": [], "robot": {"model": "wam", "base": {"xyz": [0, 0, 0], "rpy": [0, 0, 0]}})";
  EXPECT_FALSE(scene::parse_scene_camera(base + "}").has_value());
  const std::string with = base + R"(, "camera": {"pose": {"xyz": [0, 0, 1.4], "rpy": [-1.5708, 0, -1.5708]},
      "intrinsics": {"width": 320, "height": 240, "fx": 262.5, "cx": 159.5}}})";
  (void)scene::parse_scene(with);  // the scene reader accepts the field
  const std::optional<scene::SceneCamera> cam = scene::parse_scene_camera(with);
  ASSERT_TRUE(cam.has_value());
  ASSERT_TRUE(cam->X_WC.has_value());
  EXPECT_NEAR(cam->X_WC->translation().z(), 1.4, 1e-12);
  EXPECT_EQ(cam->intrinsics.width, 320);
  EXPECT_EQ(cam->intrinsics.fx, 262.5);
  EXPECT_EQ(cam->intrinsics.fy, 525.0);  // the default where not given
  const DepthCamera c = scene_camera(scene::parse_scene(with), cam);
  EXPECT_EQ(render(scene::parse_scene(with), c, {NoiseModel::None, 0}).size(), 320u * 240u);

  auto error_of = [&](const std::string& camera) {
    try {
      (void)scene::parse_scene(base + R"(, "camera": )" + camera + "}", "s.json");
    } catch (const scene::SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of(R"({"intrinsics": {"fx": 0}})"),
            "s.json: camera.intrinsics.fx: expected a positive number");
  EXPECT_EQ(error_of(R"({"intrinsics": {"width": 1.5}})"),
            "s.json: camera.intrinsics.width: expected an integer");
  EXPECT_EQ(error_of(R"({"intrinsics": {"width": 100, "cx": 319.5}})"),
            "s.json: camera.intrinsics.cx: 319.5 is out of range [0, 100] px");
  EXPECT_EQ(error_of(R"({"lens": 1})"), "s.json: camera.lens: unknown field");
}

}  // namespace
}  // namespace tabula::perception
