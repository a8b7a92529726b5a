#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tabula/geometry/convex_solid.hpp"

namespace tabula::geometry {
namespace {

using testing::ElementsAre;

constexpr double kTolerance = 1e-12;

std::vector<Vec2> square(const Vec2& lo, double edge) {
  return {lo, lo + Vec2(edge, 0), lo + Vec2(edge, edge), lo + Vec2(0, edge)};
}

TEST(ConvexHull2d, CounterClockwiseFromTheLowestXWithoutInteriorCollinearOrRepeatedPoints) {
  const std::vector<Vec2> hull = convex_hull_2d({{1, 1}, {0, 0}, {0.5, 0}, {1, 0}, {0.5, 0.5},
                                                 {0, 1}, {0, 0.5}, {1, 1}, {0, 0}, {1, 0.5 + 1e-14}});
  EXPECT_THAT(hull, ElementsAre(Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)));
  EXPECT_DOUBLE_EQ(polygon_area(hull), 1.0);
}

TEST(ConvexHull2d, KeepsCornersWhoseXDiffersFromTheirNeighboursByRoundingOnly) {
  // The left edge's points sort by x against their y order (x differs by 1e-17): the corners
  // (1e-17, 0) and (2e-17, 1) stay, the middle point (0, 0.3) goes.
  const std::vector<Vec2> hull = convex_hull_2d({{0, 0.3}, {1e-17, 0}, {2e-17, 1}, {1, 0}, {1, 1}});
  EXPECT_THAT(hull, ElementsAre(Vec2(1e-17, 0), Vec2(1, 0), Vec2(1, 1), Vec2(2e-17, 1)));
}

TEST(ConvexHull2d, DropsPointsWithinTheToleranceOfAnEdgeOnly) {
  // The tolerance is 1e-10 of the extent: 1e-12 outside an edge is on it, 1e-6 is a corner.
  EXPECT_EQ(convex_hull_2d({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, -1e-12}}).size(), 4u);
  EXPECT_THAT(convex_hull_2d({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, -1e-6}}),
              ElementsAre(Vec2(0, 0), Vec2(0.5, -1e-6), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)));
}

TEST(ConvexHull2d, DegenerateInputs) {
  EXPECT_TRUE(convex_hull_2d({}).empty());
  EXPECT_THAT(convex_hull_2d({{1, 2}}), ElementsAre(Vec2(1, 2)));
  EXPECT_THAT(convex_hull_2d({{1, 2}, {1, 2}, {1, 2}}), ElementsAre(Vec2(1, 2)));
  EXPECT_THAT(convex_hull_2d({{2, 2}, {0, 0}, {1, 1}, {3, 3}}), ElementsAre(Vec2(0, 0), Vec2(3, 3)));
  EXPECT_THAT(convex_hull_2d({{0, 2}, {0, 0}, {0, 1}}), ElementsAre(Vec2(0, 0), Vec2(0, 2)));
  EXPECT_THAT(convex_hull_2d({{0, 0}, {1, 0}, {0, 1}}), ElementsAre(Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)));
}

TEST(ConvexHull2d, ClockwiseInputComesOutCounterClockwise) {
  const std::vector<Vec2> hull = convex_hull_2d({{0, 0}, {0, 2}, {3, 2}, {3, 0}});
  EXPECT_THAT(hull, ElementsAre(Vec2(0, 0), Vec2(3, 0), Vec2(3, 2), Vec2(0, 2)));
}

TEST(PolygonArea, SignFollowsOrientation) {
  EXPECT_DOUBLE_EQ(polygon_area(square(Vec2(1, 1), 2)), 4.0);
  std::vector<Vec2> clockwise = square(Vec2(1, 1), 2);
  std::reverse(clockwise.begin(), clockwise.end());
  EXPECT_DOUBLE_EQ(polygon_area(clockwise), -4.0);
  EXPECT_DOUBLE_EQ(polygon_area({{0, 0}, {4, 0}, {0, 3}}), 6.0);
  EXPECT_EQ(polygon_area({}), 0.0);
  EXPECT_EQ(polygon_area({{0, 0}, {1, 1}}), 0.0);
}

TEST(ConvexIntersectionArea, SquaresOffsetByHalf) {
  EXPECT_NEAR(convex_intersection_area(square(Vec2(0, 0), 1), square(Vec2(0.5, 0), 1)), 0.5, kTolerance);
  EXPECT_NEAR(convex_intersection_area(square(Vec2(0, 0), 1), square(Vec2(0.5, 0.5), 1)), 0.25, kTolerance);
}

TEST(ConvexIntersectionArea, ContainmentDisjointTouchingAndRotated) {
  EXPECT_NEAR(convex_intersection_area(square(Vec2(0, 0), 4), square(Vec2(1, 1), 1)), 1.0, kTolerance);
  EXPECT_NEAR(convex_intersection_area(square(Vec2(1, 1), 1), square(Vec2(0, 0), 4)), 1.0, kTolerance);
  EXPECT_EQ(convex_intersection_area(square(Vec2(0, 0), 1), square(Vec2(2, 0), 1)), 0.0);
  EXPECT_NEAR(convex_intersection_area(square(Vec2(0, 0), 1), square(Vec2(1, 0), 1)), 0.0, kTolerance);
  EXPECT_NEAR(convex_intersection_area(square(Vec2(0, 0), 1), square(Vec2(0, 0), 1)), 1.0, kTolerance);
  // A unit square and the same square turned 45° about its centre: an octagon of area 2(√2 − 1).
  const double h = std::sqrt(0.5);
  const std::vector<Vec2> diamond = {{0.5, 0.5 - h}, {0.5 + h, 0.5}, {0.5, 0.5 + h}, {0.5 - h, 0.5}};
  EXPECT_NEAR(convex_intersection_area(square(Vec2(0, 0), 1), diamond), 2 * (std::sqrt(2.0) - 1), kTolerance);
  // Clockwise input is accepted; fewer than 3 points have no area.
  std::vector<Vec2> clockwise = square(Vec2(0.5, 0), 1);
  std::reverse(clockwise.begin(), clockwise.end());
  EXPECT_NEAR(convex_intersection_area(square(Vec2(0, 0), 1), clockwise), 0.5, kTolerance);
  EXPECT_EQ(convex_intersection_area(square(Vec2(0, 0), 1), {{0, 0}, {1, 1}}), 0.0);
}

TEST(Footprint, RotatedBoxHasFourCornersAndItsArea) {
  const ConvexSolid box =
      make_box(Vec3(0.06, 0.15, 0.06), pose_from_xyz_rpy(Vec3(0.554, 0.116, 0.769), Vec3(0, 0, 1.697)));
  const std::vector<Vec2> print = footprint(box);
  ASSERT_EQ(print.size(), 4u);
  EXPECT_NEAR(polygon_area(print), 0.06 * 0.15, kTolerance);
  // Every corner 0.5·√(0.06² + 0.15²) from the centre.
  for (const Vec2& p : print) {
    EXPECT_NEAR((p - Vec2(0.554, 0.116)).norm(), 0.5 * std::hypot(0.06, 0.15), kTolerance);
  }
}

TEST(Footprint, TiltedBoxAndCylinder) {
  // Tilted 90° about x: the footprint is size.x by size.z.
  const ConvexSolid box = make_box(Vec3(0.1, 0.2, 0.3), pose_from_xyz_rpy(Vec3(0, 0, 1), Vec3(M_PI / 2, 0, 0)));
  const std::vector<Vec2> print = footprint(box);
  ASSERT_EQ(print.size(), 4u);
  EXPECT_NEAR(polygon_area(print), 0.1 * 0.3, kTolerance);
  const ConvexSolid can = make_cylinder(0.03, 0.05, pose_from_xyz_rpy(Vec3(0.6, 0, 0.8), Vec3::Zero()));
  const std::vector<Vec2> circle = footprint(can);
  EXPECT_EQ(circle.size(), static_cast<std::size_t>(kCylinderSides));
  EXPECT_NEAR(polygon_area(circle), 0.5 * kCylinderSides * 0.03 * 0.03 * std::sin(2 * M_PI / kCylinderSides),
              kTolerance);
  // A generally rotated box: the footprint is a hexagon (or a rectangle) of positive area, CCW.
  const ConvexSolid tumbled = make_box(Vec3(0.1, 0.2, 0.3), pose_from_xyz_rpy(Vec3(0, 0, 1), Vec3(0.3, 0.5, 0.7)));
  const std::vector<Vec2> hexagon = footprint(tumbled);
  EXPECT_EQ(hexagon.size(), 6u);
  EXPECT_GT(polygon_area(hexagon), 0.0);
}

}  // namespace
}  // namespace tabula::geometry
