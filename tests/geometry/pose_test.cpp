#include "tabula/geometry/pose.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace tabula::geometry {
namespace {

constexpr double kTolerance = 1e-12;

Eigen::Matrix3d rotation(double roll, double pitch, double yaw) {
  return pose_from_xyz_rpy(Vec3::Zero(), Vec3(roll, pitch, yaw)).linear();
}

TEST(PoseFromXyzRpy, FollowsUrdfConventionFixedAxesXThenYThenZ) {
  // Roll then pitch then yaw about fixed axes: yaw 90° alone maps x to y.
  const Pose X = pose_from_xyz_rpy(Vec3(1, 2, 3), Vec3(0, 0, M_PI / 2));
  EXPECT_TRUE((X * Vec3(1, 0, 0)).isApprox(Vec3(1, 3, 3), kTolerance));
  // Roll 90° (x) then yaw 90° (z): the local y axis goes to z by roll, and stays there.
  const Eigen::Matrix3d R = rotation(M_PI / 2, 0, M_PI / 2);
  EXPECT_TRUE((R * Vec3::UnitY()).isApprox(Vec3::UnitZ(), kTolerance));
  EXPECT_TRUE((R * Vec3::UnitX()).isApprox(Vec3::UnitY(), kTolerance));
}

TEST(RpyFromRotation, RoundTripsRandomAnglesInTheCanonicalRange) {
  std::mt19937 random(20240611);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> pitch_angle(-M_PI / 2 + 1e-3, M_PI / 2 - 1e-3);
  for (int trial = 0; trial < 1000; ++trial) {
    const Vec3 rpy(angle(random), pitch_angle(random), angle(random));
    const Vec3 back = rpy_from_rotation(rotation(rpy.x(), rpy.y(), rpy.z()));
    EXPECT_NEAR(back.x(), rpy.x(), 1e-9) << trial;
    EXPECT_NEAR(back.y(), rpy.y(), 1e-9) << trial;
    EXPECT_NEAR(back.z(), rpy.z(), 1e-9) << trial;
  }
}

TEST(RpyFromRotation, OutOfRangeAnglesGiveTheSameRotation) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-10.0, 10.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Matrix3d R = rotation(angle(random), angle(random), angle(random));
    const Vec3 rpy = rpy_from_rotation(R);
    EXPECT_LE(std::abs(rpy.y()), M_PI / 2);
    EXPECT_TRUE(rotation(rpy.x(), rpy.y(), rpy.z()).isApprox(R, 1e-12)) << trial;
  }
}

TEST(RpyFromRotation, GimbalLockSetsRollToZeroAndKeepsTheRotation) {
  for (double pitch : {M_PI / 2, -M_PI / 2}) {
    for (double roll : {0.0, 0.3, -1.2}) {
      const double yaw = 0.7;
      const Eigen::Matrix3d R = rotation(roll, pitch, yaw);
      const Vec3 rpy = rpy_from_rotation(R);
      EXPECT_EQ(rpy.x(), 0.0);
      EXPECT_NEAR(rpy.y(), pitch, 1e-12);
      // pitch +90°: only yaw − roll is defined; pitch −90°: only yaw + roll.
      const double expected_yaw = pitch > 0 ? yaw - roll : yaw + roll;
      EXPECT_NEAR(rpy.z(), expected_yaw, 1e-12) << "pitch " << pitch << " roll " << roll;
      EXPECT_TRUE(rotation(rpy.x(), rpy.y(), rpy.z()).isApprox(R, 1e-12));
    }
  }
}

TEST(RpyFromRotation, IdentityIsZero) {
  EXPECT_EQ(rpy_from_rotation(Eigen::Matrix3d::Identity()), Vec3::Zero());
}

}  // namespace
}  // namespace tabula::geometry
