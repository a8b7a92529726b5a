#include "tabula/predicates/gripper.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tabula/predicates/internal/bounds.hpp"

namespace tabula::predicates {
namespace {

using geometry::Pose;
using geometry::Vec3;
using internal::Aabb;

constexpr double kTight = 1e-12;

void expect_bounds(const geometry::ConvexSolid& solid, const Vec3& min_W, const Vec3& max_W) {
  const Aabb box = Aabb::of(solid);
  EXPECT_NEAR((box.min_W - min_W).norm(), 0, kTight) << box.min_W.transpose();
  EXPECT_NEAR((box.max_W - max_W).norm(), 0, kTight) << box.max_W.transpose();
}

TEST(Gripper, OpenPartsInTheGripperFrame) {
  const scene::GripperParameters gripper;  // opening 0.10, fingers 0.03 × 0.06 × 0.045, palm 0.055
  const GripperSolids parts = gripper_solids(gripper, Pose::Identity(), gripper.opening);
  expect_bounds(parts[0], {-0.08, -0.03, -0.045}, {-0.05, 0.03, 0});
  expect_bounds(parts[1], {0.05, -0.03, -0.045}, {0.08, 0.03, 0});
  expect_bounds(parts[2], {-0.08, -0.03, -0.1}, {0.08, 0.03, -0.045});
}

TEST(Gripper, ClosedOriginalPreset) {
  const scene::GripperParameters gripper =
      scene::GripperParameters{"original", 0.07, 0.03, 0.03, 0.06, 0.045, 0.055, 0.005};
  const GripperSolids parts = gripper_solids(gripper, Pose::Identity(), gripper.closed_opening);
  expect_bounds(parts[0], {-0.045, -0.03, -0.045}, {-0.015, 0.03, 0});
  expect_bounds(parts[2], {-0.045, -0.03, -0.1}, {0.045, 0.03, -0.045});  // outer width 0.09
}

TEST(Gripper, PointingDownPose) {
  const Pose X_WG = pointing_down_pose({0.8, 0.0, 0.8}, {0, 2, 0.5});  // z of the axis ignored
  EXPECT_NEAR((X_WG.linear().col(0) - Vec3::UnitY()).norm(), 0, kTight);
  EXPECT_NEAR((X_WG.linear().col(1) - Vec3::UnitX()).norm(), 0, kTight);
  EXPECT_NEAR((X_WG.linear().col(2) + Vec3::UnitZ()).norm(), 0, kTight);
  EXPECT_NEAR(X_WG.linear().determinant(), 1, kTight);

  const scene::GripperParameters gripper;
  const GripperSolids parts = gripper_solids(gripper, X_WG, gripper.opening);
  // Fingers hang down to the fingertip plane z = 0.8, across W y; the palm above them.
  expect_bounds(parts[0], {0.77, -0.08, 0.8}, {0.83, -0.05, 0.845});
  expect_bounds(parts[1], {0.77, 0.05, 0.8}, {0.83, 0.08, 0.845});
  expect_bounds(parts[2], {0.77, -0.08, 0.845}, {0.83, 0.08, 0.9});
}

TEST(Gripper, VerticalClosingAxisIsRejected) {
  EXPECT_THROW(pointing_down_pose({0, 0, 0}, {0, 0, 1}), std::invalid_argument);
}

TEST(Gripper, TranslatedAndSwept) {
  const scene::GripperParameters gripper;
  const GripperSolids parts = gripper_solids(gripper, Pose::Identity(), gripper.opening);
  const GripperSolids moved = translated(parts, {0.1, 0, 0});
  expect_bounds(moved[1], {0.15, -0.03, -0.045}, {0.18, 0.03, 0});
  const GripperSolids sweep = swept(parts, {0.1, 0, 0});
  expect_bounds(sweep[1], {0.05, -0.03, -0.045}, {0.18, 0.03, 0});
  expect_bounds(sweep[2], {-0.08, -0.03, -0.1}, {0.18, 0.03, -0.045});
}

TEST(Gripper, PartsDescribeTheSolids) {
  const scene::GripperParameters gripper;
  const Pose X_WG = pointing_down_pose({0.7, 0.1, 0.76}, {std::cos(0.7), std::sin(0.7), 0});
  const GripperParts parts = gripper_parts(gripper, X_WG, gripper.closed_opening);
  const GripperSolids solids = gripper_solids(gripper, X_WG, gripper.closed_opening);
  for (int i = 0; i < kGripperParts; ++i) {
    const geometry::ConvexSolid box = geometry::make_box(parts[i].size, parts[i].X_WP);
    const Aabb a = Aabb::of(box), b = Aabb::of(solids[i]),
               c = Aabb::of_box(parts[i].size, parts[i].X_WP);
    EXPECT_NEAR((a.min_W - b.min_W).norm(), 0, 1e-12);
    EXPECT_NEAR((a.max_W - b.max_W).norm(), 0, 1e-12);
    EXPECT_NEAR((a.min_W - c.min_W).norm(), 0, 1e-12);
    EXPECT_NEAR((a.max_W - c.max_W).norm(), 0, 1e-12);
  }
  EXPECT_NEAR((parts[0].size - Vec3(0.03, 0.06, 0.045)).norm(), 0, 1e-15);
  EXPECT_NEAR((parts[2].size - Vec3(0.09, 0.06, 0.055)).norm(), 0, 1e-15);
}

}  // namespace
}  // namespace tabula::predicates
