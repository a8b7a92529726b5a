// generate_scene: deterministic, graspable tabletop sizes, no interpenetration, supported stacks,
// and scenes that load back unchanged.
#include "tabula/scene/generate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "tabula/scene/scene_io.hpp"
#include "support/sanitized_build.hpp"

namespace tabula::scene {
namespace {

using geometry::Vec2;
using geometry::Vec3;

constexpr double kMinClearance = 0.002;
constexpr double kExact = 1e-9;
constexpr double kGraspableWidth = 0.10 - 2 * 0.005;  // default gripper
// Fewer under the sanitizers (support/sanitized_build.hpp).
constexpr int kSeeds = test::cases(20, 4);
const int kObjectCounts[] = {5, 10, 20, 50};
// A 0.5 m square holds about 25 objects for every seed; 50 need more room.
constexpr double kSpreadFor50 = 0.4;

bool inside_convex(const std::vector<Vec2>& polygon, const Vec2& p) {
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 edge = polygon[(i + 1) % polygon.size()] - polygon[i];
    const Vec2 to_p = p - polygon[i];
    if (edge.x() * to_p.y() - edge.y() * to_p.x() < -kExact) return false;
  }
  return true;
}

bool footprint_inside(const std::vector<Vec2>& outer, const std::vector<Vec2>& inner) {
  return std::all_of(inner.begin(), inner.end(),
                     [&](const Vec2& p) { return inside_convex(outer, p); });
}

/// Checks every property of a generated scene; returns the number of stacked objects.
int check_scene(const Scene& scene, const GenerateOptions& options) {
  EXPECT_EQ(static_cast<int>(scene.objects.size()), options.objects);
  std::vector<geometry::ConvexSolid> solids;
  std::vector<std::vector<Vec2>> footprints;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    SCOPED_TRACE(object.id);
    const Shape& shape = object.shape;
    if (shape.kind == ShapeKind::Box) {
      EXPECT_EQ(object.id, "box" + std::to_string(i));
      EXPECT_GE(shape.size.head<2>().minCoeff(), 0.04);
      EXPECT_LE(shape.size.head<2>().maxCoeff(), 0.12);
      EXPECT_LE(shape.size.head<2>().minCoeff(), 0.08);
      EXPECT_LE(shape.size.head<2>().minCoeff(), kGraspableWidth);
      EXPECT_GE(shape.size.z(), 0.04);
      EXPECT_LE(shape.size.z(), 0.15);
    } else {
      EXPECT_EQ(shape.kind, ShapeKind::Cylinder);
      EXPECT_EQ(object.id, "cyl" + std::to_string(i));
      EXPECT_GE(shape.radius, 0.02);
      EXPECT_LE(shape.radius, 0.04);
      EXPECT_LE(2 * shape.radius, kGraspableWidth);
      EXPECT_GE(shape.height, 0.05);
      EXPECT_LE(shape.height, 0.15);
    }
    // Upright: rotated about z only.
    EXPECT_TRUE(object.X_WO.linear().col(2).isApprox(Vec3::UnitZ(), kExact));
    solids.push_back(solid_of(object));
    footprints.push_back(geometry::footprint(solids.back()));
  }
  int stacked = 0;
  const double table_top = scene.table.top_z();
  for (std::size_t i = 0; i < solids.size(); ++i) {
    SCOPED_TRACE(scene.objects[i].id);
    const Vec3 centre = scene.objects[i].X_WO.translation() - scene.table.X_WT.translation();
    if (std::abs(solids[i].min_z() - table_top) <= kExact) {
      EXPECT_LE(std::abs(centre.x()), effective_spread(options));
      EXPECT_LE(std::abs(centre.y()), effective_spread(options));
      continue;
    }
    // Stacked: its bottom on exactly one supporter's top, its footprint inside the supporter's.
    ++stacked;
    int supporters = 0;
    for (std::size_t j = 0; j < solids.size(); ++j) {
      if (j == i || std::abs(solids[j].max_z() - solids[i].min_z()) > kExact) continue;
      if (geometry::convex_intersection_area(footprints[i], footprints[j]) <= 0) continue;
      ++supporters;
      EXPECT_TRUE(footprint_inside(footprints[j], footprints[i])) << scene.objects[j].id;
      EXPECT_LE(std::abs(solids[j].min_z() - table_top), kExact) << "supporter on the table";
    }
    EXPECT_EQ(supporters, 1);
  }
  // No interpenetration; clearance to every object but the supporter.
  for (std::size_t i = 0; i < solids.size(); ++i) {
    for (std::size_t j = i + 1; j < solids.size(); ++j) {
      const bool resting = std::abs(solids[i].min_z() - solids[j].max_z()) <= kExact ||
                           std::abs(solids[j].min_z() - solids[i].max_z()) <= kExact;
      const bool overlapping_footprints =
          geometry::convex_intersection_area(footprints[i], footprints[j]) > 0;
      if (resting && overlapping_footprints) {
        EXPECT_LE(geometry::penetration_depth(solids[i], solids[j]), kExact);
        continue;
      }
      EXPECT_GE(geometry::distance(solids[i], solids[j]), kMinClearance)
          << scene.objects[i].id << " " << scene.objects[j].id;
    }
  }
  return stacked;
}

TEST(GenerateScene, DeterministicAndPlausibleForManySeeds) {
  for (const int objects : kObjectCounts) {
    for (int seed = 1; seed <= kSeeds; ++seed) {
      SCOPED_TRACE("objects " + std::to_string(objects) + " seed " + std::to_string(seed));
      GenerateOptions options;
      options.objects = objects;
      options.seed = static_cast<std::uint64_t>(seed);
      if (objects == 50) options.spread = kSpreadFor50;
      const Scene scene = generate_scene(options);
      const std::string text = write_scene(scene);
      EXPECT_EQ(write_scene(generate_scene(options)), text);
      check_scene(scene, options);
      // It loads back without any snap, identical.
      const Scene back = parse_scene(text);
      EXPECT_TRUE(back.notes.empty());
      EXPECT_EQ(write_scene(back), text);
    }
  }
}

TEST(GenerateScene, StacksAreSupported) {
  int stacked = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    GenerateOptions options;
    options.objects = 20;
    options.seed = static_cast<std::uint64_t>(seed);
    options.stack_probability = 0.5;
    const Scene scene = generate_scene(options);
    stacked += check_scene(scene, options);
    EXPECT_TRUE(parse_scene(write_scene(scene)).notes.empty());
  }
  EXPECT_GT(stacked, kSeeds);  // about a third of the objects, in fact
}

TEST(GenerateScene, NoStacksWithoutStackProbability) {
  GenerateOptions options;
  options.objects = 20;
  options.stack_probability = 0;
  EXPECT_EQ(check_scene(generate_scene(options), options), 0);
}

TEST(GenerateScene, SeedsGiveDifferentScenes) {
  GenerateOptions a;
  GenerateOptions b;
  b.seed = 2;
  EXPECT_NE(write_scene(generate_scene(a)), write_scene(generate_scene(b)));
}

TEST(GenerateScene, TheSpreadBoundsTheCentres) {
  GenerateOptions options;
  options.objects = 8;
  options.spread = 0.12;
  options.stack_probability = 0;
  check_scene(generate_scene(options), options);
  EXPECT_TRUE(generate_scene(GenerateOptions{0, 1, 0.25, 0.1}).objects.empty());
}

TEST(GenerateScene, TooManyObjectsForTheSpread) {
  GenerateOptions options;
  options.objects = 200;
  options.spread = 0.05;
  try {
    (void)generate_scene(options);
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "200 objects do not fit within the spread 0.05 m on the 0.9 × 1 m table; placed "
                 "3, no room found for the next in 20000 tries: use a larger --spread (0.5 m "
                 "covers the whole table), fewer --objects or a higher --stack-prob");
  }
}

TEST(GenerateScene, AutomaticSpreadGrowsWithTheObjectCountAndFitsFifty) {
  EXPECT_DOUBLE_EQ(effective_spread(GenerateOptions{4, 1, 0, 0.1}), kMinAutoSpread);
  EXPECT_NEAR(effective_spread(GenerateOptions{50, 1, 0, 0.1}), 0.06 * std::sqrt(50.0), 1e-12);
  EXPECT_DOUBLE_EQ(effective_spread(GenerateOptions{50, 1, 0.3, 0.1}), 0.3);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    EXPECT_EQ(generate_scene(GenerateOptions{50, seed, 0, 0.1}).objects.size(), 50u);
  }
}

TEST(GenerateScene, RejectsBadOptions) {
  EXPECT_THROW((void)generate_scene(GenerateOptions{-1, 1, 0.25, 0.1}), std::invalid_argument);
  EXPECT_THROW((void)generate_scene(GenerateOptions{5, 1, -0.1, 0.1}), std::invalid_argument);
  EXPECT_THROW((void)generate_scene(GenerateOptions{5, 1, 0.25, 1.5}), std::invalid_argument);
}

}  // namespace
}  // namespace tabula::scene
