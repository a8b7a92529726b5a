// distance() and penetration_depth() on cases with a known answer.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tabula/geometry/convex_solid.hpp"
#include "tabula/geometry/convex_solid_impl.hpp"  // the exact fallback, as a reference

namespace tabula::geometry {
namespace {

constexpr double kDistanceTolerance = 1e-6;
constexpr double kDepthTolerance = 1e-9;  // the separating-axis depth is exact up to rounding

Pose at(const Vec3& xyz, const Vec3& rpy = Vec3::Zero()) { return pose_from_xyz_rpy(xyz, rpy); }

ConvexSolid cube(const Vec3& centre, double edge = 0.1, const Vec3& rpy = Vec3::Zero()) {
  return make_box(Vec3::Constant(edge), at(centre, rpy));
}

// ---- distance ---------------------------------------------------------------------------------

TEST(Distance, BoxesApartAlongX) {
  const ConvexSolid a = cube(Vec3(0, 0, 0));
  EXPECT_NEAR(distance(a, cube(Vec3(0.2, 0, 0))), 0.1, kDistanceTolerance);
  EXPECT_NEAR(distance(cube(Vec3(0.2, 0, 0)), a), 0.1, kDistanceTolerance);
  // Offset sideways too, still face to face.
  EXPECT_NEAR(distance(a, cube(Vec3(0.2, 0.05, -0.03))), 0.1, kDistanceTolerance);
}

TEST(Distance, DiagonalOffsetsAreEdgeEdgeAndCornerCornerDistances) {
  const ConvexSolid a = cube(Vec3(0, 0, 0));
  EXPECT_NEAR(distance(a, cube(Vec3(0.2, 0.2, 0))), std::sqrt(2.0) * 0.1, kDistanceTolerance);
  EXPECT_NEAR(distance(a, cube(Vec3(0.2, 0.2, 0.2))), std::sqrt(3.0) * 0.1, kDistanceTolerance);
  EXPECT_NEAR(distance(a, cube(Vec3(0.13, 0.14, 0))), std::hypot(0.03, 0.04), kDistanceTolerance);
}

TEST(Distance, RotatedBoxCornerTowardAFace) {
  // A cube turned 45° about z: its corner reaches edge/√2 from its centre along x.
  const ConvexSolid a = cube(Vec3(0, 0, 0));
  const ConvexSolid b = cube(Vec3(0.3, 0, 0), 0.1, Vec3(0, 0, M_PI / 4));
  EXPECT_NEAR(distance(a, b), 0.3 - 0.05 - 0.05 * std::sqrt(2.0), kDistanceTolerance);
}

TEST(Distance, TouchingAndOverlappingAreZero) {
  const ConvexSolid a = cube(Vec3(0, 0, 0));
  EXPECT_NEAR(distance(a, cube(Vec3(0.1, 0, 0))), 0.0, kDistanceTolerance);           // face-face
  EXPECT_NEAR(distance(a, cube(Vec3(0.1, 0.1, 0))), 0.0, kDistanceTolerance);         // edge-edge
  EXPECT_EQ(distance(a, cube(Vec3(0.05, 0.02, 0))), 0.0);                             // overlap
  EXPECT_EQ(distance(a, cube(Vec3(0, 0, 0), 0.02)), 0.0);                             // inside
  EXPECT_EQ(distance(a, a), 0.0);
}

TEST(Distance, NearlyTouchingIsResolvedToAMicrometre) {
  const ConvexSolid a = cube(Vec3(0, 0, 0));
  for (double gap : {1e-6, 2e-6, 1e-5, 1e-3}) {
    EXPECT_NEAR(distance(a, cube(Vec3(0.1 + gap, 0.01, 0.02))), gap, 1e-7) << gap;
    EXPECT_NEAR(distance(a, cube(Vec3(0.1 + gap, 0.1 + gap, 0.0))), std::sqrt(2.0) * gap, 1e-7) << gap;
  }
}

TEST(Distance, CylindersAsPrisms) {
  // Two 32-gon prisms side by side, each with a vertex pointing at the other (angle 0 and π).
  const ConvexSolid a = make_cylinder(0.03, 0.05, at(Vec3(0, 0, 0)));
  const ConvexSolid b = make_cylinder(0.03, 0.05, at(Vec3(0.1, 0, 0)));
  EXPECT_NEAR(distance(a, b), 0.1 - 2 * 0.03, kDistanceTolerance);
  // Stacked: a's top cap is 0.01 under b's bottom cap.
  const ConvexSolid c = make_cylinder(0.03, 0.05, at(Vec3(0.01, 0, 0.06)));
  EXPECT_NEAR(distance(a, c), 0.01, kDistanceTolerance);
}

TEST(Distance, MatchesTheClosestPointsOfRandomBoxesToAPointSizedBox) {
  // A tiny cube against a big rotated box: the distance is that of the tiny cube's nearest corner
  // to the box, computed in the box's frame by clamping.
  std::mt19937 random(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> coordinate(-0.3, 0.3);
  const Vec3 size(0.2, 0.1, 0.05);
  for (int trial = 0; trial < 200; ++trial) {
    const Pose X_WB = at(Vec3(0, 0, 0), Vec3(angle(random), angle(random), angle(random)));
    const ConvexSolid box = make_box(size, X_WB);
    const Vec3 p_W(coordinate(random), coordinate(random), coordinate(random));
    constexpr double kTiny = 1e-4;
    const ConvexSolid tiny = make_aabb(p_W - Vec3::Constant(kTiny), p_W + Vec3::Constant(kTiny));
    double expected = 1e9;
    for (const Vec3& corner : tiny.vertices()) {
      const Vec3 p_B = X_WB.inverse() * corner;
      const Vec3 clamped = p_B.cwiseMax(-0.5 * size).cwiseMin(0.5 * size);
      expected = std::min(expected, (p_B - clamped).norm());
    }
    // The nearest point of the tiny cube may be on an edge or face, not a corner: at most
    // kTiny·√3 closer than its nearest corner.
    const double d = distance(box, tiny);
    if (expected > 2 * kTiny) {
      EXPECT_LE(d, expected + kDistanceTolerance) << trial;
      EXPECT_GE(d, expected - std::sqrt(3.0) * 2 * kTiny - kDistanceTolerance) << trial;
    }
  }
}

TEST(Distance, ExactFallbackMatchesAnalyticCases) {
  const ConvexSolid a = cube(Vec3(0, 0, 0));
  auto exact = [&](const ConvexSolid& b) { return internal::exact_disjoint_distance(a.impl(), b.impl()); };
  EXPECT_NEAR(exact(cube(Vec3(0.2, 0.05, -0.03))), 0.1, 1e-15);
  EXPECT_NEAR(exact(cube(Vec3(0.2, 0.2, 0.2))), std::sqrt(3.0) * 0.1, 1e-15);
  EXPECT_NEAR(exact(cube(Vec3(0.3, 0, 0), 0.1, Vec3(0, 0, M_PI / 4))), 0.25 - 0.05 * std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(exact(cube(Vec3(0.1, 0.1, 0))), 0.0, 1e-15);
  // Crossed edges: a's top edge along x (rolled 45°), b's bottom edge along y (pitched 45°).
  const ConvexSolid rolled = cube(Vec3(0, 0, 0), 0.1, Vec3(M_PI / 4, 0, 0));
  const ConvexSolid pitched = cube(Vec3(0.01, 0.02, 0.1 * std::sqrt(2.0) + 0.004), 0.1, Vec3(0, M_PI / 4, 0));
  EXPECT_NEAR(internal::exact_disjoint_distance(rolled.impl(), pitched.impl()), 0.004, 1e-15);
  EXPECT_NEAR(distance(rolled, pitched), 0.004, 1e-9);
}

TEST(Distance, AgreesWithTheExactFeatureDistanceOnRandomPairs) {
  // Boxes, cylinders and swept solids in random orientations, and upright ones in scene-like
  // (axis-aligned, touching, stacked) placements: the certified answer is the exact one.
  std::mt19937 random(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> size(0.02, 0.12);
  std::uniform_real_distribution<double> offset(-0.15, 0.15);
  auto random_solid = [&](const Vec3& centre, bool upright) {
    const double yaw = unit(random) < 0.3 ? 0.0 : angle(random);
    const Vec3 rpy = upright ? Vec3(0, 0, yaw) : Vec3(angle(random), angle(random), yaw);
    const Pose X = at(centre, rpy);
    const double kind = unit(random);
    ConvexSolid solid = kind < 0.4 ? make_box(Vec3(size(random), size(random), size(random)), X)
                                   : make_cylinder(0.5 * size(random), size(random), X, 8 + static_cast<int>(unit(random) * 30));
    if (unit(random) < 0.3) solid = solid.swept(Vec3(offset(random), offset(random), upright ? 0.0 : offset(random)));
    return solid;
  };
  int disjoint = 0;
  const internal::DistanceStatistics before = internal::distance_statistics();
  for (int trial = 0; trial < 600; ++trial) {
    const bool upright = trial % 2 == 0;
    const ConvexSolid a = random_solid(Vec3::Zero(), upright);
    ConvexSolid b = random_solid(Vec3(offset(random), unit(random) < 0.3 ? 0.0 : offset(random), upright ? 0.0 : offset(random)), upright);
    const double placement = unit(random);
    if (upright && placement < 0.45) {  // b against a along x, or on top: touching or 1 µm–1 mm apart
      const double gap = unit(random) < 0.5 ? 0.0 : std::pow(10.0, -6 + 3 * unit(random));
      const int axis = placement < 0.3 ? 0 : 2;
      Vec3 shift = Vec3::Zero();
      shift[axis] = a.impl().max_W[axis] - b.impl().min_W[axis] + gap;
      b = b.translated(shift);
    }
    const double depth = penetration_depth(a, b);
    const double d = distance(a, b);
    if (depth > 0.0) {
      EXPECT_EQ(d, 0.0) << trial;
      continue;
    }
    ++disjoint;
    EXPECT_NEAR(d, internal::exact_disjoint_distance(a.impl(), b.impl()), 1e-9) << trial;
    EXPECT_NEAR(distance(b, a), d, 1e-9) << trial;
  }
  EXPECT_GT(disjoint, 200);
  // The main ways to an answer were taken (so each was checked here): tabula's GJK for the
  // disjoint pairs, the contact patches for the touching ones. FCL's GJK comes second, only
  // where the first cannot be certified (none of these pairs).
  const internal::DistanceStatistics after = internal::distance_statistics();
  EXPECT_GT(after.own_gjk, before.own_gjk);
  EXPECT_GT(after.touching, before.touching);
}

// ---- penetration depth ------------------------------------------------------------------------

TEST(PenetrationDepth, OverlappingBoxesOverlapAlongTheShallowAxis) {
  const ConvexSolid a = cube(Vec3(0, 0, 0));
  EXPECT_NEAR(penetration_depth(a, cube(Vec3(0.09, 0, 0))), 0.01, kDepthTolerance);
  EXPECT_NEAR(penetration_depth(a, cube(Vec3(0.09, 0.07, 0.02))), 0.01, kDepthTolerance);
  EXPECT_NEAR(penetration_depth(cube(Vec3(0.09, 0.07, 0.02)), a), 0.01, kDepthTolerance);
  EXPECT_NEAR(penetration_depth(a, cube(Vec3(0.02, 0.095, 0.04))), 0.005, kDepthTolerance);
  EXPECT_NEAR(penetration_depth(a, make_box(Vec3(0.3, 0.3, 0.1), at(Vec3(0, 0, 0.099)))), 0.001,
              kDepthTolerance);
}

TEST(PenetrationDepth, RotatedBoxCornerIntoAFace) {
  const ConvexSolid a = cube(Vec3(0, 0, 0));
  // Turned 45° about z, its corner 0.05·√2 from its centre along −x, 0.004 deep into a's face.
  const double x = 0.05 + 0.05 * std::sqrt(2.0) - 0.004;
  EXPECT_NEAR(penetration_depth(a, cube(Vec3(x, 0, 0), 0.1, Vec3(0, 0, M_PI / 4))), 0.004,
              kDepthTolerance);
}

TEST(PenetrationDepth, RotatedBoxesEdgeIntoEdge) {
  // b turned 45° about z and then lifted so its lowest edge (along y after a 45° roll) meets a's
  // top edge crosswise: the depth is along the common normal of the two edges.
  const ConvexSolid a = cube(Vec3(0, 0, 0), 0.1, Vec3(M_PI / 4, 0, 0));   // top edge along x
  const ConvexSolid b = cube(Vec3(0, 0, 0.1 * std::sqrt(2.0) - 0.003), 0.1, Vec3(0, M_PI / 4, 0));
  // a's top edge at z = 0.05√2, b's bottom edge (along y) at z = 0.1√2 − 0.003 − 0.05√2.
  EXPECT_NEAR(penetration_depth(a, b), 0.003, kDepthTolerance);
  EXPECT_EQ(penetration_depth(a, b.translated(Vec3(0, 0, 0.0031))), 0.0);
}

TEST(PenetrationDepth, SmallBoxInsideABigOneIsTheDistanceToEscape) {
  const ConvexSolid big = make_box(Vec3(0.4, 0.3, 0.2), at(Vec3(0, 0, 0)));
  // The small cube (edge 0.02) at x = 0.15, 0.05 from the +x face: its far side (x = 0.14) has
  // 0.06 to go to leave through that face.
  EXPECT_NEAR(penetration_depth(big, cube(Vec3(0.15, 0, 0), 0.02)), 0.06, kDepthTolerance);
  EXPECT_NEAR(penetration_depth(cube(Vec3(0.15, 0, 0), 0.02), big), 0.06, kDepthTolerance);
  // Near the −y face (y = −0.15): its far side at y = −0.12, 0.03 to go.
  EXPECT_NEAR(penetration_depth(big, cube(Vec3(-0.1, -0.13, 0.01), 0.02)), 0.03, kDepthTolerance);
  // Centred: the nearest faces are the z faces, 0.1 + 0.01 to go.
  EXPECT_NEAR(penetration_depth(big, cube(Vec3(0, 0, 0), 0.02)), 0.11, kDepthTolerance);
}

TEST(PenetrationDepth, NearlyTouchingOverlapsAreResolved) {
  const ConvexSolid a = cube(Vec3(0, 0, 0));
  for (double overlap : {1e-6, 1e-5, 1e-3}) {
    EXPECT_NEAR(penetration_depth(a, cube(Vec3(0.1 - overlap, 0.01, 0.02))), overlap, kDepthTolerance);
    EXPECT_NEAR(penetration_depth(a, cube(Vec3(0.1 - overlap, 0.1 - overlap, 0.03))), overlap, kDepthTolerance);
    EXPECT_EQ(distance(a, cube(Vec3(0.1 - overlap, 0.01, 0.02))), 0.0);
  }
}

TEST(PenetrationDepth, TouchingIsZero) {
  const ConvexSolid a = cube(Vec3(0.5, 0.2, 0.8));
  EXPECT_NEAR(penetration_depth(a, cube(Vec3(0.6, 0.2, 0.8))), 0.0, kDepthTolerance);
  EXPECT_NEAR(penetration_depth(a, cube(Vec3(0.6, 0.25, 0.83))), 0.0, kDepthTolerance);
  EXPECT_NEAR(penetration_depth(a, cube(Vec3(0.6, 0.3, 0.8))), 0.0, kDepthTolerance);   // edges
  EXPECT_NEAR(penetration_depth(a, cube(Vec3(0.6, 0.3, 0.9))), 0.0, kDepthTolerance);   // corners
  // A rotated box standing on the top face.
  const ConvexSolid on_top = make_box(Vec3(0.05, 0.08, 0.04), at(Vec3(0.5, 0.2, 0.87), Vec3(0, 0, 0.7)));
  EXPECT_NEAR(penetration_depth(a, on_top), 0.0, kDepthTolerance);
}

TEST(PenetrationDepth, DisjointIsZero) {
  const ConvexSolid a = cube(Vec3(0, 0, 0));
  EXPECT_EQ(penetration_depth(a, cube(Vec3(0.2, 0, 0))), 0.0);
  EXPECT_EQ(penetration_depth(a, cube(Vec3(0.1 + 1e-6, 0, 0))), 0.0);
  // Bounding boxes overlap, the solids do not: a rotated cube next to a's edge.
  const ConvexSolid b = cube(Vec3(0.1, 0.1, 0), 0.1, Vec3(0, 0, M_PI / 4));
  // b's edge facing a's corner (0.05, 0.05) lies on x + y = 0.2 − 0.05√2.
  const double gap = (0.2 - 0.05 * std::sqrt(2.0) - 0.1) / std::sqrt(2.0);
  EXPECT_EQ(penetration_depth(a, b), 0.0);
  EXPECT_NEAR(distance(a, b), gap, kDistanceTolerance);
}

TEST(PenetrationDepth, MatchesTheMinimumOverManyDirectionsForRandomOverlaps) {
  // Brute force: the least translation that separates is min over unit n of the overlap of the
  // projections. Sampling directions can only overestimate it, so depth ≤ sampled minimum, and
  // translating by depth along the best axis must separate (distance > 0 after a little more).
  std::mt19937 random(99);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> offset(-0.08, 0.08);
  std::normal_distribution<double> gauss;
  std::vector<Vec3> directions(4000);
  for (Vec3& n : directions) n = Vec3(gauss(random), gauss(random), gauss(random)).normalized();
  auto overlap = [](const ConvexSolid& a, const ConvexSolid& b, const Vec3& n) {
    double a_lo = 1e9, a_hi = -1e9, b_lo = 1e9, b_hi = -1e9;
    for (const Vec3& p : a.vertices()) { a_lo = std::min(a_lo, n.dot(p)); a_hi = std::max(a_hi, n.dot(p)); }
    for (const Vec3& p : b.vertices()) { b_lo = std::min(b_lo, n.dot(p)); b_hi = std::max(b_hi, n.dot(p)); }
    return std::min(a_hi - b_lo, b_hi - a_lo);
  };
  int overlapping = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const ConvexSolid a = make_box(Vec3(0.1, 0.06, 0.04), at(Vec3::Zero(), Vec3(angle(random), angle(random), angle(random))));
    const ConvexSolid b = make_box(Vec3(0.05, 0.08, 0.03),
                                   at(Vec3(offset(random), offset(random), offset(random)),
                                      Vec3(angle(random), angle(random), angle(random))));
    const double depth = penetration_depth(a, b);
    double sampled = 1e9;
    Vec3 best = Vec3::Zero();
    for (const Vec3& n : directions) {
      const double o = overlap(a, b, n);
      if (o < sampled) { sampled = o; best = n; }
    }
    if (sampled <= 0) {
      EXPECT_EQ(depth, 0.0) << trial;
      continue;
    }
    ++overlapping;
    EXPECT_LE(depth, sampled + 1e-12) << trial;
    EXPECT_GT(depth, 0.0) << trial;
    EXPECT_GE(depth, sampled - 0.01) << trial;  // 4000 directions: within a cm of the minimum
  }
  EXPECT_GT(overlapping, 30);
}

TEST(PenetrationDepth, TranslatingByTheDepthSeparatesExactly) {
  // For axis-aligned overlaps the separating translation is along an axis; moving b by depth
  // along it leaves them touching (depth 0, distance 0), by a bit more separates them.
  const ConvexSolid a = make_box(Vec3(0.1, 0.06, 0.04), at(Vec3::Zero(), Vec3(0.2, -0.4, 1.0)));
  const ConvexSolid b = make_box(Vec3(0.05, 0.08, 0.03), at(Vec3(0.06, 0.01, 0.0), Vec3(-0.3, 0.1, 0.5)));
  const double depth = penetration_depth(a, b);
  ASSERT_GT(depth, 0.0);
  bool separated_somewhere = false;
  std::mt19937 random(1);
  std::normal_distribution<double> gauss;
  for (int k = 0; k < 20000 && !separated_somewhere; ++k) {
    const Vec3 n = Vec3(gauss(random), gauss(random), gauss(random)).normalized();
    separated_somewhere = distance(a, b.translated(n * (depth * 1.2))) > 0.0;
  }
  EXPECT_TRUE(separated_somewhere);
  // No translation shorter than the depth separates them.
  for (int k = 0; k < 2000; ++k) {
    const Vec3 n = Vec3(gauss(random), gauss(random), gauss(random)).normalized();
    EXPECT_GT(penetration_depth(a, b.translated(n * (depth * 0.99))), 0.0) << k;
  }
}

TEST(Penetrates, IsDepthAboveTheTolerance) {
  const ConvexSolid a = cube(Vec3(0, 0, 0));
  constexpr double kContactTolerance = 0.002;
  EXPECT_FALSE(penetrates(a, cube(Vec3(0.1, 0, 0)), kContactTolerance));            // touching
  EXPECT_FALSE(penetrates(a, cube(Vec3(0.099, 0, 0)), kContactTolerance));          // 1 mm in
  EXPECT_FALSE(penetrates(a, cube(Vec3(0.0981, 0, 0)), kContactTolerance));         // 1.9 mm in
  EXPECT_TRUE(penetrates(a, cube(Vec3(0.0979, 0, 0)), kContactTolerance));          // 2.1 mm
  EXPECT_TRUE(penetrates(a, cube(Vec3(0, 0, 0), 0.01), kContactTolerance));         // inside
  EXPECT_FALSE(penetrates(a, cube(Vec3(0.3, 0, 0)), kContactTolerance));            // apart
  EXPECT_TRUE(penetrates(a, cube(Vec3(0.1, 0, 0)), -1.0));  // a negative tolerance: depth > 0
  // Rotated: a turned cube's corner 1.5 mm and 2.5 mm into a's face.
  for (double depth : {0.0015, 0.0025}) {
    const ConvexSolid b = cube(Vec3(0.05 + 0.05 * std::sqrt(2.0) - depth, 0, 0), 0.1, Vec3(0, 0, M_PI / 4));
    EXPECT_EQ(penetrates(a, b, kContactTolerance), depth > kContactTolerance) << depth;
    EXPECT_EQ(penetrates(a, b, kContactTolerance), penetration_depth(a, b) > kContactTolerance);
  }
}

TEST(PenetrationDepth, PrismsOfManySidesInsideAndAcross) {
  // Upright 32-gon prisms (their 300 edge-pair axes repeat face normals) side by side with
  // vertices facing, 0.004 deep along x: along the side faces' normals, π/32 off x, they
  // overlap by 0.004·cos(π/32) only.
  const ConvexSolid a = make_cylinder(0.03, 0.05, at(Vec3(0, 0, 0)));
  EXPECT_NEAR(penetration_depth(a, make_cylinder(0.03, 0.05, at(Vec3(0.056, 0, 0)))),
              0.004 * std::cos(M_PI / kCylinderSides), kDepthTolerance);
  // A thin rod through the axis of a: it leaves through the cap nearest to its end.
  const ConvexSolid rod = make_box(Vec3(0.004, 0.004, 0.03), at(Vec3(0, 0, 0.01)));
  EXPECT_NEAR(penetration_depth(a, rod), 0.025 - (0.01 - 0.015), kDepthTolerance);
}

// ---- swept volumes ----------------------------------------------------------------------------

TEST(SweptQuery, BoxPushedPastANeighbourAtOneMillimetreDoesNotPenetrate) {
  const ConvexSolid moving = cube(Vec3(0, 0, 0.05));
  const ConvexSolid neighbour = cube(Vec3(0.3, 0.101, 0.05));  // 1 mm to the side of the path
  const ConvexSolid sideways = moving.swept(Vec3(0.6, 0, 0));
  EXPECT_EQ(penetration_depth(sideways, neighbour), 0.0);
  EXPECT_NEAR(distance(sideways, neighbour), 0.001, kDistanceTolerance);
  // Toward it (along y): the swept box goes through it.
  const ConvexSolid toward = moving.swept(Vec3(0, 0.3, 0)).translated(Vec3(0.3, 0, 0));
  EXPECT_NEAR(penetration_depth(toward, neighbour), 0.1, kDepthTolerance);
  EXPECT_EQ(distance(toward, neighbour), 0.0);
  // Diagonally, ending right under the neighbour, 1 mm short of it.
  const ConvexSolid short_push = cube(Vec3(0.1, -0.2, 0.05)).swept(Vec3(0.2, 0.2, 0));
  EXPECT_EQ(penetration_depth(short_push, neighbour), 0.0);
  EXPECT_NEAR(distance(short_push, neighbour), 0.001, kDistanceTolerance);
}

}  // namespace
}  // namespace tabula::geometry
