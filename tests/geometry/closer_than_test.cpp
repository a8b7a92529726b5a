// closer_than(a, b, limit) gives distance(a, b) < limit on every input, decided early or not.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "tabula/geometry/convex_solid.hpp"

namespace tabula::geometry {
namespace {

Pose at(const Vec3& xyz, const Vec3& rpy = Vec3::Zero()) { return pose_from_xyz_rpy(xyz, rpy); }

// Random boxes and cylinders, turned and placed so that the pairs range from overlapping to
// about 10 cm apart: every limit below is tried on each pair, including limits a hair (well
// inside closer_than's margin) and a millimetre either side of the distance itself.
TEST(CloserThan, AgreesWithDistanceOnRandomPairs) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> size(0.02, 0.12);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> offset(-0.15, 0.15);
  auto solid = [&](const Vec3& centre) {
    const Vec3 rpy(angle(random), angle(random), angle(random));
    if (random() % 3 == 0) return make_cylinder(size(random) / 2, size(random), at(centre, rpy));
    return make_box(Vec3(size(random), size(random), size(random)), at(centre, rpy));
  };
  int closer = 0, farther = 0;
  for (int i = 0; i < 400; ++i) {
    const ConvexSolid a = solid(Vec3(0.5, 0.1, 0.8));
    const ConvexSolid b = solid(Vec3(0.5 + offset(random), 0.1 + offset(random), 0.8 + offset(random)));
    const double d = distance(a, b);
    for (const double limit : {0.005, 0.01, 0.02, 0.05, d - 1e-3, d - 1e-8, d, d + 1e-8, d + 1e-3}) {
      const bool expected = d < limit;
      EXPECT_EQ(closer_than(a, b, limit), expected) << "pair " << i << " limit " << limit;
      (expected ? closer : farther) += 1;
    }
  }
  EXPECT_GT(closer, 500);  // both answers were asked for often
  EXPECT_GT(farther, 500);
}

TEST(CloserThan, BoundaryLimits) {
  const ConvexSolid a = make_box(Vec3::Constant(0.1), at(Vec3::Zero()));
  const ConvexSolid b = make_box(Vec3::Constant(0.1), at(Vec3(0.2, 0, 0)));  // 0.1 apart
  EXPECT_TRUE(closer_than(a, b, 0.2));
  EXPECT_FALSE(closer_than(a, b, 0.05));
  EXPECT_FALSE(closer_than(a, b, 0.0));   // nothing is closer than 0
  EXPECT_FALSE(closer_than(a, a, 0.0));   // overlapping: distance 0, not < 0
  EXPECT_TRUE(closer_than(a, a, 1e-3));
  EXPECT_TRUE(closer_than(a, b, std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(closer_than(a, b, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_THROW(closer_than(a, ConvexSolid(), 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace tabula::geometry
