// Rendered clouds of 50 generated scenes (fixed seeds, Kinect noise) perceived back: in every
// scene whose objects are all more than 1 cm apart (no stacks, no touching), exactly the objects
// the camera sees (at least 200 pixels, segmentation's minimum segment) are found, and every
// object no other hides is perceived within 1 cm of its centre. Labelled slow (a few seconds).
#include <gtest/gtest.h>

#include <algorithm>

#include "tabula/geometry/convex_solid.hpp"
#include "tabula/perception/depth_camera.hpp"
#include "tabula/perception/perceive.hpp"
#include "tabula/scene/generate.hpp"

namespace tabula::perception {
namespace {

constexpr int kScenes = 50;
constexpr std::size_t kObjects = 6;
constexpr double kApart_m = 0.01;
constexpr int kMinVisiblePixels = 200;
constexpr double kUnhidden = 0.95;

TEST(GeneratedScenes, VisibleObjectsMoreThan1cmApartAreAllFound) {
  int checked = 0, unhidden = 0;
  for (std::uint64_t seed = 1; seed <= kScenes; ++seed) {
    scene::GenerateOptions options;
    options.objects = kObjects;
    options.seed = seed;
    const scene::Scene truth = scene::generate_scene(options);
    bool apart = true;
    for (std::size_t i = 0; i < truth.objects.size(); ++i) {
      for (std::size_t j = i + 1; j < truth.objects.size(); ++j) {
        apart = apart && geometry::distance(scene::solid_of(truth.objects[i]),
                                            scene::solid_of(truth.objects[j])) > kApart_m;
      }
    }
    if (!apart) continue;
    ++checked;
    const PointCloud cloud = render(truth, default_camera(truth), {NoiseModel::Kinect, seed});
    std::vector<int> pixels(truth.objects.size(), 0);
    for (std::uint32_t l : cloud.label) {
      if (l >= 2) ++pixels[l - 2];
    }
    std::size_t visible = 0;
    for (int n : pixels) visible += n >= kMinVisiblePixels ? 1 : 0;
    const PerceivedScene p = perceive(cloud, {}, "generated.pcd");
    EXPECT_EQ(p.scene.objects.size(), visible) << "seed " << seed;
    // Objects no other hides (seen with at least kUnhidden of the pixels they have alone):
    // the nearest perceived object within 1 cm of the centre.
    for (std::size_t i = 0; i < truth.objects.size(); ++i) {
      scene::Scene alone = truth;
      alone.objects = {truth.objects[i]};
      const PointCloud single = render(alone, default_camera(truth), {NoiseModel::None, 0});
      const auto own = std::count(single.label.begin(), single.label.end(), 2u);
      if (pixels[i] < kUnhidden * static_cast<double>(own) || pixels[i] < kMinVisiblePixels) continue;
      double nearest = 1e9;
      for (const scene::SceneObject& seen : p.scene.objects) {
        nearest = std::min(nearest, (seen.X_WO.translation() - truth.objects[i].X_WO.translation()).norm());
      }
      EXPECT_LT(nearest, 0.01) << "seed " << seed << ": " << truth.objects[i].id;
      ++unhidden;
    }
  }
  EXPECT_GE(checked, 15);  // 18 of the 50 seeds today
  EXPECT_GE(unhidden, 50);
}

}  // namespace
}  // namespace tabula::perception
