// The perceived models' axes and shapes (perceive.hpp: the footprint's smallest bounding
// rectangle, box-like segments as boxes), and the crease split keeping every point of a cluster
// (crease_split.hpp), on rendered and synthetic clouds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "tabula/perception/crease_split.hpp"
#include "tabula/perception/depth_camera.hpp"
#include "tabula/perception/perceive.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::perception {
namespace {

/// An 8 cm cube yawed 0.1973 rad (11.3°), as in data/scenes/original/test2.json, alone on the
/// table: a square footprint, whose points' principal axis (PCA) is any axis at all.
constexpr const char* kCube = R"({"format": "tabula-scene/1",
  "table": {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0, 0, 0]}, "size": [0.9, 1.0]},
  "robot": {"model": "wam", "base": {"xyz": [0.1, 0.0, 1.071], "rpy": [0, 0, 0]}},
  "gripper": {"preset": "default"}, "objects": [
  {"id": "cube", "shape": "box", "size": [0.08, 0.08, 0.08],
   "pose": {"xyz": [0.5048, -0.2484, 0.779], "rpy": [0, 0, 0.1973]}}]})";
constexpr double kCubeYaw = 0.1973;
constexpr double kCubeSide_m = 0.08;
/// The widest object the default gripper takes (0.100 m opening less 2 × 0.005 m margins).
constexpr double kMaxGraspWidth_m = 0.09;
/// How far the perceived yaw may be from the true one, modulo a quarter turn (noise on the
/// outline's edges).
constexpr double kYawTolerance_rad = 3.0 * std::numbers::pi / 180;

double quarter_turn_difference(double a, double b) {
  constexpr double kQuarter = std::numbers::pi / 2;
  const double d = std::fmod(std::abs(a - b), kQuarter);
  return std::min(d, kQuarter - d);
}

TEST(PerceivedModels, ACubeIsABoxAlongItsOwnSidesNotItsDiagonal) {
  const scene::Scene truth = scene::parse_scene(kCube, "cube.json");
  for (const std::uint64_t seed : {1, 2, 3}) {
    const PointCloud cloud = render(truth, default_camera(truth), {NoiseModel::Kinect, seed});
    const PerceivedScene p = perceive(cloud, {}, "cube.pcd");
    ASSERT_EQ(p.scene.objects.size(), 1u) << "seed " << seed;
    const scene::SceneObject& o = p.scene.objects[0];
    EXPECT_EQ(o.shape.kind, scene::ShapeKind::Box) << "seed " << seed;
    const double yaw = std::atan2(o.X_WO.linear()(1, 0), o.X_WO.linear()(0, 0));
    EXPECT_LT(quarter_turn_difference(yaw, kCubeYaw), kYawTolerance_rad) << "seed " << seed;
    // Both sides a little wider than the cube (noise), both within the gripper's opening: the
    // diagonal (0.113 m) was what PCA's axes gave.
    for (int axis = 0; axis < 2; ++axis) {
      EXPECT_GE(o.shape.size(axis), kCubeSide_m - 0.005) << "seed " << seed << " axis " << axis;
      EXPECT_LE(o.shape.size(axis), kMaxGraspWidth_m) << "seed " << seed << " axis " << axis;
    }
  }
}

TEST(PerceivedModels, ACylinderStaysAHull) {
  const std::string text = R"({"format": "tabula-scene/1",
    "table": {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0, 0, 0]}, "size": [0.9, 1.0]},
    "robot": {"model": "wam", "base": {"xyz": [0.1, 0.0, 1.071], "rpy": [0, 0, 0]}},
    "gripper": {"preset": "default"}, "objects": [
    {"id": "can", "shape": "cylinder", "radius": 0.035, "height": 0.1,
     "pose": {"xyz": [0.6, 0.0, 0.79], "rpy": [0, 0, 0]}}]})";
  const scene::Scene truth = scene::parse_scene(text, "can.json");
  const PointCloud cloud = render(truth, default_camera(truth), {NoiseModel::Kinect, 1});
  const PerceivedScene p = perceive(cloud, {}, "can.pcd");
  ASSERT_EQ(p.scene.objects.size(), 1u);
  EXPECT_EQ(p.scene.objects[0].shape.kind, scene::ShapeKind::Convex);
}

/// A synthetic organized cloud seen from the origin (fx = fy = 525): a V-shaped valley
/// z = 1 − 0.5 |x| (a concave crease at x = 0, folding away from the camera) over a block of
/// pixels, and a small patch of the same cluster a few pixels apart from it (the grid walk from
/// the valley's two sides never reaches it).
struct Valley {
  PointCloud cloud;
  std::vector<std::size_t> cluster;
  std::size_t island = 0;  ///< points in the detached patch
};

Valley valley() {
  constexpr int kWidth = 120, kHeight = 60;
  constexpr float kFocal = 525.0f, kCx = 59.5f, kCy = 29.5f;
  Valley v;
  v.cloud.width = kWidth;
  v.cloud.height = kHeight;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  v.cloud.points.assign(static_cast<std::size_t>(kWidth * kHeight), Eigen::Vector3f(nan, nan, nan));
  const auto put = [&](int u, int vv) {
    const float a = (static_cast<float>(u) - kCx) / kFocal, b = (static_cast<float>(vv) - kCy) / kFocal;
    const float z = 1.0f / (1.0f + 0.5f * std::abs(a));  // on z = 1 − 0.5 |x| along the ray
    const std::size_t i = static_cast<std::size_t>(vv * kWidth + u);
    v.cloud.points[i] = Eigen::Vector3f(a * z, b * z, z);
    v.cluster.push_back(i);
  };
  for (int vv = 5; vv < 55; ++vv) {
    for (int u = 20; u < 100; ++u) put(u, vv);  // 50 × 80: two 40-pixel-wide sides
  }
  for (int vv = 2; vv < 4; ++vv) {  // one pixel row of NaN apart from the valley's top row
    for (int u = 30; u < 35; ++u) {
      put(u, vv);
      ++v.island;
    }
  }
  std::sort(v.cluster.begin(), v.cluster.end());
  return v;
}

TEST(CreaseSplit, EveryPointOfASplitClusterIsKept) {
  const Valley v = valley();
  // The link tolerance lets the 3-D clustering join the patch (2 px ≈ 4 mm away) to the valley.
  const auto parts = split_at_creases(v.cloud, {v.cluster}, 0.01);
  ASSERT_EQ(parts.size(), 2u) << "the valley's two sides";
  std::size_t total = 0;
  for (const auto& part : parts) total += part.size();
  EXPECT_EQ(total, v.cluster.size()) << v.island << " points of the detached patch";
  // The patch (over the left side, u 30-34) is in the left part (the one holding u = 25).
  const auto holds = [&](const std::vector<std::size_t>& part, int u, int vv) {
    return std::binary_search(part.begin(), part.end(), static_cast<std::size_t>(vv * v.cloud.width + u));
  };
  const std::vector<std::size_t>& left = holds(parts[0], 25, 30) ? parts[0] : parts[1];
  EXPECT_TRUE(holds(left, 25, 30));
  EXPECT_TRUE(holds(left, 30, 2));
  EXPECT_FALSE(holds(left, 95, 30));
}

}  // namespace
}  // namespace tabula::perception
