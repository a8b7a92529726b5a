// Touching objects and stacks come apart with the default segmentation (issue 9, item 4: the
// concave-crease split of crease_split.hpp and the stacked model of perceive.hpp), and the
// segmentation scores of segmentation_score.hpp, on a synthetic labelling and on a labelled
// real cloud (mOSD learn21: three stacked boxes).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "tabula/geometry/convex_solid.hpp"
#include "tabula/perception/depth_camera.hpp"
#include "tabula/perception/perceive.hpp"
#include "tabula/perception/segmentation_score.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::perception {
namespace {

constexpr const char* kHead = R"({"format": "tabula-scene/1",
  "table": {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0, 0, 0]}, "size": [0.9, 1.0]},
  "robot": {"model": "wam", "base": {"xyz": [0.1, 0.0, 1.071], "rpy": [0, 0, 0]}},
  "gripper": {"preset": "default"}, "objects": [)";

/// A tall box (10 cm) and a low one (6 cm) side by side, 0.5 mm apart, yawed 20°, the low one
/// 2 cm further back (two boxes of equal height with flush fronts form no crease: one segment).
const std::string kTouchingPair = std::string(kHead) + R"(
  {"id": "tall", "shape": "box", "size": [0.06, 0.06, 0.10],
   "pose": {"xyz": [0.70, -0.02843, 0.79], "rpy": [0, 0, 0.349066]}},
  {"id": "low", "shape": "box", "size": [0.06, 0.06, 0.06],
   "pose": {"xyz": [0.69811, 0.03526, 0.77], "rpy": [0, 0, 0.349066]}}]})";

/// A 5 cm box on a 12 × 12 × 6 cm one (its top at z = 0.80).
const std::string kStack = std::string(kHead) + R"(
  {"id": "bottom", "shape": "box", "size": [0.12, 0.12, 0.06],
   "pose": {"xyz": [0.70, 0.0, 0.77], "rpy": [0, 0, 0.2]}},
  {"id": "top", "shape": "box", "size": [0.05, 0.05, 0.05],
   "pose": {"xyz": [0.70, 0.0, 0.825], "rpy": [0, 0, 0.5]}}]})";

/// Seeds of the Kinect noise each case is rendered with.
constexpr std::uint64_t kSeeds[] = {1, 2, 3};
/// Where the perceived object's centre may be, in xy, from the true one's: the model is the
/// visible hull (the hidden back is filled in by the projection), so a few millimetres off.
constexpr double kCentreTolerance_m = 0.015;
/// How far the stacked model's bottom may be from the lower box's top: Kinect noise (σ ≈ 2 mm
/// at 0.9 m) on the lower box's highest points, which set the support height.
constexpr double kSupportTolerance_m = 0.005;

double bottom_z(const scene::SceneObject& o) {
  double z = 1e300;
  const geometry::ConvexSolid solid = scene::solid_of(o);
  for (const geometry::Vec3& v : solid.vertices()) z = std::min(z, v.z());
  return z;
}

/// The perceived object nearest in xy to the true object `id`, and that distance.
std::pair<const scene::SceneObject*, double> nearest(const scene::Scene& truth, const std::string& id,
                                                     const scene::Scene& seen) {
  const auto t = std::find_if(truth.objects.begin(), truth.objects.end(), [&](const auto& o) { return o.id == id; });
  const scene::SceneObject* best = nullptr;
  double best_d = 1e300;
  if (t == truth.objects.end()) return {best, best_d};
  for (const scene::SceneObject& o : seen.objects) {
    const double d = (o.X_WO.translation().head<2>() - t->X_WO.translation().head<2>()).norm();
    if (d < best_d) {
      best_d = d;
      best = &o;
    }
  }
  return {best, best_d};
}

TEST(StackSplit, TouchingBoxesOfDifferentHeightsAreTwoObjects) {
  const scene::Scene truth = scene::parse_scene(kTouchingPair, "pair.json");
  for (std::uint64_t seed : kSeeds) {
    const PointCloud cloud = render(truth, default_camera(truth), {NoiseModel::Kinect, seed});
    const PerceivedScene p = perceive(cloud, {}, "pair.pcd");
    ASSERT_EQ(p.scene.objects.size(), 2u) << "seed " << seed;
    for (const char* id : {"tall", "low"}) {
      const auto [o, d] = nearest(truth, id, p.scene);
      EXPECT_LT(d, kCentreTolerance_m) << id << ", seed " << seed;
    }
    // Two different perceived objects, the tall one the taller.
    const auto tall = nearest(truth, "tall", p.scene).first;
    const auto low = nearest(truth, "low", p.scene).first;
    ASSERT_TRUE(tall != nullptr && low != nullptr);
    ASSERT_NE(tall, low) << "seed " << seed;
    EXPECT_GT(tall->X_WO.translation().z(), low->X_WO.translation().z()) << "seed " << seed;
  }
}

TEST(StackSplit, StackedBoxIsItsOwnObjectModelledDownToTheLowerBoxsTop) {
  const scene::Scene truth = scene::parse_scene(kStack, "stack.json");
  for (std::uint64_t seed : kSeeds) {
    const PointCloud cloud = render(truth, default_camera(truth), {NoiseModel::Kinect, seed});
    const PerceivedScene p = perceive(cloud, {}, "stack.pcd");
    ASSERT_EQ(p.scene.objects.size(), 2u) << "seed " << seed;
    // Both centred over (0.70, 0): the top one is the higher.
    const bool first_higher = p.scene.objects[0].X_WO.translation().z() > p.scene.objects[1].X_WO.translation().z();
    const scene::SceneObject* top = &p.scene.objects[first_higher ? 0 : 1];
    const scene::SceneObject* bottom = &p.scene.objects[first_higher ? 1 : 0];
    // The top box ends at the lower box's top (0.80), not at the table (0.74).
    EXPECT_NEAR(bottom_z(*top), 0.80, kSupportTolerance_m) << "seed " << seed;
    EXPECT_NEAR(bottom_z(*bottom), 0.74, kSupportTolerance_m) << "seed " << seed;
    EXPECT_LT((top->X_WO.translation().head<2>() - geometry::Vec2(0.70, 0.0)).norm(), kCentreTolerance_m);
  }
}

TEST(SegmentationScore, FoundOverAndUnderSegmentedByBestOverlap) {
  // Objects 1 (10 points), 2 (10 points), 3 (10 points); segment 7 = all of 1 and 2 (under),
  // segments 8 and 9 = halves of 3 (over), one background point.
  std::vector<std::uint32_t> truth, predicted;
  for (int i = 0; i < 10; ++i) { truth.push_back(1); predicted.push_back(7); }
  for (int i = 0; i < 10; ++i) { truth.push_back(2); predicted.push_back(7); }
  for (int i = 0; i < 10; ++i) { truth.push_back(3); predicted.push_back(i < 5 ? 8 : 9); }
  truth.push_back(0);
  predicted.push_back(0);
  const SegmentationScore s = score_segmentation(truth, predicted);
  EXPECT_EQ(s.segments, 3);
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_DOUBLE_EQ(s.objects[0].best_iou, 0.5);  // 10 of 20
  EXPECT_TRUE(s.objects[0].found);
  EXPECT_TRUE(s.objects[0].under_segmented);
  EXPECT_DOUBLE_EQ(s.objects[2].best_iou, 0.5);  // 5 of 10
  EXPECT_TRUE(s.objects[2].over_segmented);
  EXPECT_FALSE(s.objects[2].under_segmented);
  EXPECT_EQ(s.found, 3);
  EXPECT_EQ(s.over_segmented, 1);
  EXPECT_EQ(s.under_segmented, 2);
  EXPECT_THROW((void)score_segmentation({1}, {}), std::invalid_argument);
  EXPECT_EQ(mosd_objects({0, 1, 9, 20, 29, 31}), (std::vector<std::uint32_t>{0, 0, 0, 1, 1, 2}));
}

TEST(SegmentationScore, StackedBoxesOfARealLabelledCloudAreFoundApart) {
  // mOSD learn21 (tests/data/clouds/README.md): three boxes stacked on each other. The issue's
  // target: ≥ 90 % of the ground-truth objects found (point IoU ≥ 0.5) with the default.
  const PointCloud cloud =
      read_cloud(std::filesystem::path(TABULA_TEST_DATA_DIR) / "clouds" / "mosd_learn21.pcd");
  ASSERT_EQ(cloud.label.size(), cloud.size());
  const std::vector<std::uint32_t> truth = mosd_objects(cloud.label);
  const Segmentation seg = segment(cloud, {}, "mosd_learn21.pcd");
  const SegmentationScore s = score_segmentation(truth, segment_objects(seg.labels));
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_GE(static_cast<double>(s.found), 0.9 * static_cast<double>(s.objects.size()));
  EXPECT_EQ(s.under_segmented, 0);
  for (const ObjectScore& o : s.objects) {
    EXPECT_GE(o.best_iou, kFoundIoU) << "object " << o.object;
    RecordProperty("iou_object_" + std::to_string(o.object), std::to_string(o.best_iou));
  }
}

}  // namespace
}  // namespace tabula::perception
