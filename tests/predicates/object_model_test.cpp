#include "tabula/predicates/object_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "predicates/scene_builders.hpp"

namespace tabula::predicates {
namespace {

using geometry::Vec2;
using geometry::Vec3;
using testing::add_box;
using testing::add_cylinder;
using testing::empty_table;
using testing::kTableTopZ;

constexpr double kTight = 1e-9;

ObjectModel model_of(const scene::Scene& scene, int i) {
  return make_object_model(scene.objects[i]);
}

void expect_axis(const ObjectModel& model, double angle) {
  const Vec3 a(std::cos(angle), std::sin(angle), 0);
  EXPECT_NEAR((model.push_directions_W[0] - a).norm(), 0, kTight)
      << model.push_directions_W[0].transpose();
  EXPECT_NEAR((model.push_directions_W[1] + a).norm(), 0, kTight);
  const Vec3 side(-a.y(), a.x(), 0);  // z × a
  EXPECT_NEAR((model.push_directions_W[2] - side).norm(), 0, kTight);
  EXPECT_NEAR((model.push_directions_W[3] + side).norm(), 0, kTight);
}

TEST(ObjectModel, BoxSolidFootprintTopAndBottom) {
  scene::Scene scene = empty_table();
  add_box(scene, "box", {0.15, 0.06, 0.05}, 0.7, 0.1);
  const ObjectModel model = model_of(scene, 0);
  EXPECT_EQ(model.id, "box");
  EXPECT_NEAR(model.bottom_z, kTableTopZ, kTight);
  EXPECT_NEAR(model.top_z, kTableTopZ + 0.05, kTight);
  ASSERT_EQ(model.footprint.size(), 4u);
  EXPECT_NEAR(geometry::polygon_area(model.footprint), 0.15 * 0.06, kTight);
  const Vec2 centroid = footprint_centroid(model.footprint);
  EXPECT_NEAR(centroid.x(), 0.7, kTight);
  EXPECT_NEAR(centroid.y(), 0.1, kTight);
  EXPECT_NEAR(extent_along(model.footprint, Vec2(1, 0)), 0.15, kTight);
  EXPECT_NEAR(extent_along(model.footprint, Vec2(0, 1)), 0.06, kTight);
  EXPECT_NEAR(support(model.footprint, Vec2(0, -1)), -0.07, kTight);
}

TEST(ObjectModel, RectangleAxisIsItsLongSidePointingTowardsPlusX) {
  scene::Scene scene = empty_table();
  add_box(scene, "rect", {0.15, 0.06, 0.06}, 0.55, 0.12, 1.697);  // as in simple3_1
  // The long side points along yaw 1.697 (x component < 0), so d1 is its opposite.
  expect_axis(model_of(scene, 0), 1.697 - std::numbers::pi);
}

TEST(ObjectModel, AxisAlongYPointsTowardsPlusY) {
  scene::Scene scene = empty_table();
  add_box(scene, "rect", {0.06, 0.15, 0.06}, 0.8, 0.0);
  expect_axis(model_of(scene, 0), std::numbers::pi / 2);
}

TEST(ObjectModel, SquareUsesTheEdgeClosestToPlusX) {
  for (const double yaw : {0.0, 0.3, -0.3, 1.0, 2.0, -2.5}) {
    scene::Scene scene = empty_table();
    add_box(scene, "cube", {0.08, 0.08, 0.08}, 0.8, 0.0, yaw);
    const double quarter = std::numbers::pi / 2;
    const double folded = yaw - quarter * std::round(yaw / quarter);
    SCOPED_TRACE(yaw);
    expect_axis(model_of(scene, 0), folded);
  }
}

TEST(ObjectModel, SquareAtFortyFiveDegreesTakesPlusFortyFive) {
  scene::Scene scene = empty_table();
  add_box(scene, "cube", {0.08, 0.08, 0.08}, 0.8, 0.0, std::numbers::pi / 4);
  expect_axis(model_of(scene, 0), std::numbers::pi / 4);
  scene.objects[0].X_WO =
      geometry::pose_from_xyz_rpy({0.8, 0, 0.78}, {0, 0, -std::numbers::pi / 4});
  expect_axis(model_of(scene, 0), std::numbers::pi / 4);
}

TEST(ObjectModel, CircleUsesTheEdgeClosestToPlusX) {
  // The 32-sided prism's edges lie at 90° + 5.625° + k·11.25° (+ yaw): ±5.625° tie, + wins.
  const double half_side_angle = std::numbers::pi / geometry::kCylinderSides;
  scene::Scene scene = empty_table();
  add_cylinder(scene, "can", 0.03, 0.1, 0.8, 0.0);
  expect_axis(model_of(scene, 0), half_side_angle);
  add_cylinder(scene, "turned can", 0.03, 0.1, 0.6, 0.2, 0.05);
  expect_axis(model_of(scene, 1), 0.05 - half_side_angle);
}

TEST(ObjectModel, PrincipalAxisIsAreaWeightedNotVertexCounted) {
  // 0.10 (x) × 0.09 (y) with slightly bulged long sides sampled by many vertices: the area
  // spreads more along x, the vertices more along y.
  scene::Scene scene = empty_table();
  scene::SceneObject object;
  object.id = "bulged";
  object.shape.kind = scene::ShapeKind::Convex;
  constexpr int kSamples = 21;
  constexpr double kHalfX = 0.05, kHalfY = 0.045, kBulge = 0.001, kHeight = 0.04;
  for (int i = 0; i < kSamples; ++i) {
    const double x = -kHalfX + 2 * kHalfX * i / (kSamples - 1);
    const double y = kHalfY + kBulge * (1 - (x / kHalfX) * (x / kHalfX));
    for (const double side : {1.0, -1.0}) {
      for (const double z : {-kHeight / 2, kHeight / 2})
        object.shape.vertices_O.push_back({x, side * y, z});
    }
  }
  object.X_WO = geometry::pose_from_xyz_rpy({0.8, 0, kTableTopZ + kHeight / 2}, {0, 0, 0});
  scene.objects.push_back(object);
  const ObjectModel model = model_of(scene, 0);
  ASSERT_GT(model.footprint.size(), 30u);
  expect_axis(model, 0);
}

TEST(ObjectModel, CentroidIsTheAreaCentroid) {
  const std::vector<Vec2> triangle = {{0, 0}, {0.09, 0}, {0, 0.03}};
  const Vec2 centroid = footprint_centroid(triangle);
  EXPECT_NEAR(centroid.x(), 0.03, kTight);
  EXPECT_NEAR(centroid.y(), 0.01, kTight);
  const std::vector<Vec2> pentagon = {{0, 0}, {0.1, 0}, {0.1, 0.1}, {0.099, 0.1005}, {0, 0.1}};
  // Nearly the square: the area centroid stays at x 0.05, the vertex mean would be at 0.0598.
  EXPECT_NEAR(footprint_centroid(pentagon).x(), 0.05, 1e-4);
}

TEST(RestsOn, StackedBoxRestsOnTheOneBelow) {
  scene::Scene scene = empty_table();
  add_box(scene, "base", {0.08, 0.08, 0.04}, 0.8, 0.0);
  add_box(scene, "top", {0.05, 0.05, 0.05}, 0.81, 0.01, 0.4, kTableTopZ + 0.04);
  const ObjectModel base = model_of(scene, 0), top = model_of(scene, 1);
  const scene::PlanningParameters planning;
  EXPECT_TRUE(rests_on(top, base, planning));
  EXPECT_FALSE(rests_on(base, top, planning));
}

TEST(RestsOn, WithinContactToleranceOnly) {
  const scene::PlanningParameters planning;
  for (const auto& [offset, expected] : {std::pair{-0.001, true}, std::pair{0.0015, true},
                                         std::pair{0.005, false}, std::pair{-0.003, false}}) {
    scene::Scene scene = empty_table();
    add_box(scene, "base", {0.08, 0.08, 0.04}, 0.8, 0.0);
    add_box(scene, "top", {0.05, 0.05, 0.05}, 0.8, 0.0, 0, kTableTopZ + 0.04 + offset);
    SCOPED_TRACE(offset);
    EXPECT_EQ(rests_on(model_of(scene, 1), model_of(scene, 0), planning), expected);
  }
}

TEST(RestsOn, NeighboursAndEdgeContactAreNotSupport) {
  const scene::PlanningParameters planning;
  scene::Scene scene = empty_table();
  add_box(scene, "a", {0.06, 0.06, 0.06}, 0.8, 0.0);
  add_box(scene, "b", {0.06, 0.06, 0.06}, 0.86, 0.0);  // touching side
  add_box(scene, "c", {0.06, 0.06, 0.02}, 0.92, 0.0, 0,
          kTableTopZ + 0.06);  // at b's top, edge only
  EXPECT_FALSE(rests_on(model_of(scene, 0), model_of(scene, 1), planning));
  EXPECT_FALSE(rests_on(model_of(scene, 1), model_of(scene, 0), planning));
  EXPECT_FALSE(rests_on(model_of(scene, 2), model_of(scene, 1), planning));
}

// ---- K push directions (action_model.hpp) ----------------------------------------------

TEST(PushDirections, TheFirstFourAreThePapersInThePapersOrder) {
  scene::Scene scene = empty_table();
  add_box(scene, "box", {0.15, 0.06, 0.05}, 0.7, 0.1, 0.3);
  const ObjectModel paper = make_object_model(scene.objects[0]);
  ASSERT_EQ(paper.push_directions_W.size(), 4u);
  for (const int k : {8, 12, 32}) {
    const ObjectModel extended = make_object_model(scene.objects[0], k);
    ASSERT_EQ(extended.push_directions_W.size(), static_cast<std::size_t>(k));
    for (int i = 0; i < 4; ++i) {
      // Bit for bit: the paper's model is contained.
      EXPECT_TRUE(extended.push_directions_W[i] == paper.push_directions_W[i]) << k << " " << i;
    }
  }
}

TEST(PushDirections, EightAddTheDiagonalsInOppositePairs) {
  const Vec2 a(1, 0);
  const std::vector<Vec3> d = push_directions_for(a, 8);
  ASSERT_EQ(d.size(), 8u);
  const double h = std::sqrt(0.5);
  EXPECT_NEAR((d[4] - Vec3(h, h, 0)).norm(), 0, kTight);     // 45°
  EXPECT_NEAR((d[5] - Vec3(-h, -h, 0)).norm(), 0, kTight);   // 225°
  EXPECT_NEAR((d[6] - Vec3(-h, h, 0)).norm(), 0, kTight);    // 135°
  EXPECT_NEAR((d[7] - Vec3(h, -h, 0)).norm(), 0, kTight);    // 315°
}

TEST(PushDirections, KAreEvenlySpacedUnitVectorsEachWithItsOpposite) {
  const Vec2 a(std::cos(0.3), std::sin(0.3));
  for (const int k : {4, 8, 12, 16, 32}) {
    const std::vector<Vec3> d = push_directions_for(a, k);
    ASSERT_EQ(d.size(), static_cast<std::size_t>(k));
    std::vector<int> steps;
    for (int i = 0; i < k; ++i) {
      EXPECT_NEAR(d[i].norm(), 1, kTight);
      EXPECT_EQ(d[i].z(), 0);
      if (i % 2 == 1) {
        EXPECT_TRUE(d[i] == Vec3(-d[i - 1])) << k << " " << i;
      }
      // The angle from a, in steps of 360°/k.
      const double angle = std::atan2(d[i].y(), d[i].x()) - 0.3;
      double step = angle / (2 * std::numbers::pi / k);
      step = std::fmod(std::fmod(step, k) + k, k);
      EXPECT_NEAR(step, std::round(step), 1e-9) << k << " " << i;
      steps.push_back(static_cast<int>(std::lround(step)) % k);
    }
    std::sort(steps.begin(), steps.end());
    EXPECT_EQ(std::unique(steps.begin(), steps.end()), steps.end()) << k;
  }
}

TEST(PushDirections, AModelWithAnUnsupportedCountIsRefused) {
  ActionModel model;
  EXPECT_EQ(validate(model), "");
  EXPECT_EQ(validate(ActionModel::paper()), "");
  model.push_directions = 6;
  EXPECT_EQ(validate(model), "push directions: 6 is not a multiple of 4 in [4, 32]");
  model.push_directions = 36;
  EXPECT_NE(validate(model), "");
  EXPECT_THROW(compute_predicates(empty_table(), model), std::invalid_argument);
}

}  // namespace
}  // namespace tabula::predicates
