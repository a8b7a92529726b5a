#include "tabula/geometry/convex_solid.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace tabula::geometry {
namespace {

constexpr double kTolerance = 1e-12;

Pose at(const Vec3& xyz, const Vec3& rpy = Vec3::Zero()) { return pose_from_xyz_rpy(xyz, rpy); }

/// Every vertex on the inner side of (or on) every triangle's plane, every triangle non-degenerate.
void expect_outward_and_convex(const ConvexSolid& solid, double tolerance = 1e-12) {
  const auto& vertices = solid.vertices();
  for (const auto& t : solid.triangles()) {
    const Vec3& a = vertices[static_cast<std::size_t>(t[0])];
    const Vec3 normal = (vertices[static_cast<std::size_t>(t[1])] - a)
                            .cross(vertices[static_cast<std::size_t>(t[2])] - a);
    ASSERT_GT(normal.norm(), 0.0);
    for (const Vec3& p : vertices) EXPECT_LE(normal.normalized().dot(p - a), tolerance);
  }
}

/// Each undirected edge of the triangles is used once in each direction (a closed surface).
void expect_closed_surface(const ConvexSolid& solid) {
  std::multiset<std::pair<int, int>> edges;
  for (const auto& t : solid.triangles()) {
    for (int e = 0; e < 3; ++e) edges.insert({t[static_cast<std::size_t>(e)], t[static_cast<std::size_t>((e + 1) % 3)]});
  }
  for (const auto& [a, b] : edges) {
    EXPECT_EQ(edges.count({a, b}), 1u);
    EXPECT_EQ(edges.count({b, a}), 1u);
  }
}

/// Volume of the solid from its outward triangles (divergence theorem).
double volume(const ConvexSolid& solid) {
  double six_volume = 0.0;
  const Vec3 origin = solid.centroid();
  for (const auto& t : solid.triangles()) {
    const Vec3 a = solid.vertices()[static_cast<std::size_t>(t[0])] - origin;
    const Vec3 b = solid.vertices()[static_cast<std::size_t>(t[1])] - origin;
    const Vec3 c = solid.vertices()[static_cast<std::size_t>(t[2])] - origin;
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

bool contains_point(const ConvexSolid& solid, const Vec3& p, double tolerance) {
  return std::any_of(solid.vertices().begin(), solid.vertices().end(),
                     [&](const Vec3& v) { return (v - p).norm() <= tolerance; });
}

TEST(HullOf, BoxCornersGiveEightVerticesAndTwelveOutwardTriangles) {
  const ConvexSolid box = make_box(Vec3(0.1, 0.2, 0.3), at(Vec3(0.5, -0.2, 0.8), Vec3(0.1, 0.2, 0.3)));
  EXPECT_EQ(box.vertices().size(), 8u);
  EXPECT_EQ(box.triangles().size(), 12u);
  expect_outward_and_convex(box);
  expect_closed_surface(box);
  EXPECT_NEAR(volume(box), 0.1 * 0.2 * 0.3, 1e-15);
  EXPECT_TRUE(box.centroid().isApprox(Vec3(0.5, -0.2, 0.8), kTolerance));
}

TEST(HullOf, KeepsInputOrderOfTheExtremePoints) {
  const std::vector<Vec3> points = {{1, 1, 1}, {0, 0, 0}, {1, 0, 0}, {0.2, 0.2, 0.2},
                                    {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};
  const ConvexSolid solid = ConvexSolid::hull_of(points);
  EXPECT_THAT(solid.vertices(), testing::ElementsAre(Vec3(1, 1, 1), Vec3(0, 0, 0), Vec3(1, 0, 0),
                                                     Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 1, 0)));
  expect_outward_and_convex(solid);
  expect_closed_surface(solid);
}

TEST(HullOf, DropsPointsInsideFacesAndOnEdgesAndMergesNearDuplicates) {
  std::vector<Vec3> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  points.emplace_back(0.5, 0.5, 1.0);       // inside the top face
  points.emplace_back(0.5, 0.0, 0.0);       // on an edge
  points.emplace_back(0.5, 0.5, 0.5);       // inside
  points.emplace_back(1.0 + 1e-13, 1, 1);   // a near-duplicate corner
  const ConvexSolid solid = ConvexSolid::hull_of(points);
  EXPECT_EQ(solid.vertices().size(), 8u);
  EXPECT_EQ(solid.triangles().size(), 12u);
  expect_outward_and_convex(solid);
  expect_closed_surface(solid);
}

TEST(HullOf, RandomPointsAreAllInsideTheHull) {
  std::mt19937 random(42);
  std::uniform_real_distribution<double> coordinate(-0.1, 0.1);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Vec3> points(static_cast<std::size_t>(20 + 10 * trial));
    for (Vec3& p : points) p = Vec3(coordinate(random), coordinate(random), coordinate(random)) + Vec3(0.8, 0, 0.75);
    const ConvexSolid solid = ConvexSolid::hull_of(points);
    expect_closed_surface(solid);
    expect_outward_and_convex(solid, 1e-12);
    // Euler: V − E + F = 2 with all faces triangles: F = 2V − 4 when no face was merged.
    EXPECT_EQ(solid.triangles().size(), 2 * solid.vertices().size() - 4);
    for (const Vec3& p : points) {
      for (const auto& t : solid.triangles()) {
        const Vec3& a = solid.vertices()[static_cast<std::size_t>(t[0])];
        const Vec3 n = (solid.vertices()[static_cast<std::size_t>(t[1])] - a)
                           .cross(solid.vertices()[static_cast<std::size_t>(t[2])] - a)
                           .normalized();
        ASSERT_LE(n.dot(p - a), 1e-12) << "trial " << trial;
      }
    }
  }
}

TEST(HullOf, PointsOnASphereAreAllVertices) {
  std::vector<Vec3> points;
  std::mt19937 random(3);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 300; ++i) points.push_back(Vec3(gauss(random), gauss(random), gauss(random)).normalized());
  const ConvexSolid solid = ConvexSolid::hull_of(points);
  EXPECT_EQ(solid.vertices().size(), 300u);
  EXPECT_EQ(solid.triangles().size(), 596u);
  expect_outward_and_convex(solid);
  expect_closed_surface(solid);
}

TEST(HullOf, GridPointsWithManyCoplanarAndCollinearPointsGiveTheCube) {
  std::vector<Vec3> points;
  for (int i = 0; i <= 4; ++i) {
    for (int j = 0; j <= 4; ++j) {
      for (int k = 0; k <= 4; ++k) points.emplace_back(0.01 * i, 0.01 * j, 0.01 * k);
    }
  }
  const ConvexSolid solid = ConvexSolid::hull_of(points);
  EXPECT_EQ(solid.vertices().size(), 8u);
  EXPECT_EQ(solid.triangles().size(), 12u);
  expect_outward_and_convex(solid);
  expect_closed_surface(solid);
  EXPECT_NEAR(volume(solid), 0.04 * 0.04 * 0.04, 1e-16);
}

TEST(HullOf, IsDeterministic) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(-1, 1);
  std::vector<Vec3> points(100);
  for (Vec3& p : points) p = Vec3(coordinate(random), coordinate(random), coordinate(random));
  const ConvexSolid first = ConvexSolid::hull_of(points);
  const ConvexSolid second = ConvexSolid::hull_of(points);
  EXPECT_EQ(first.vertices(), second.vertices());
  EXPECT_EQ(first.triangles(), second.triangles());
}

TEST(HullOf, RejectsDegenerateInput) {
  const std::string message = "convex hull: points are coplanar or too few";
  auto expect_rejected = [&](const std::vector<Vec3>& points) {
    try {
      ConvexSolid::hull_of(points);
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(e.what(), message);
    }
  };
  expect_rejected({});
  expect_rejected({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  expect_rejected({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.2, 0}});  // coplanar
  expect_rejected({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}});                 // collinear
  expect_rejected({{1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}});                 // one point
  expect_rejected({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1e-12}});             // nearly flat
  EXPECT_THROW(ConvexSolid::hull_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, NAN}}),
               std::invalid_argument);
}

TEST(HullOf, SaysPointsWhoseExtentOverflowsAreTooFarApartNotCoplanar) {
  try {
    ConvexSolid::hull_of({{-1e300, 0, 0}, {1e300, 0, 0}, {0, 1e300, 0}, {0, 0, 1e300}});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "convex hull: the points are too far apart (their extent overflows)");
  }
}

TEST(MakeCylinder, IsAnInscribedPrismStartingOnTheLocalXAxis) {
  const Pose X_WC = at(Vec3(0.5, 0.1, 0.8), Vec3(0, 0, M_PI / 2));
  const ConvexSolid cylinder = make_cylinder(0.03, 0.05, X_WC);
  ASSERT_EQ(cylinder.vertices().size(), 2u * kCylinderSides);
  // 32 side rectangles (2 triangles each) and two 32-gons (30 triangles each).
  EXPECT_EQ(cylinder.triangles().size(), 2u * kCylinderSides + 2u * (kCylinderSides - 2));
  expect_outward_and_convex(cylinder);
  expect_closed_surface(cylinder);
  // First vertex at angle 0 of the local x axis (world +y here), on the bottom cap.
  EXPECT_TRUE(cylinder.vertices()[0].isApprox(X_WC * Vec3(0.03, 0, -0.025), kTolerance));
  for (const Vec3& p : cylinder.vertices()) {
    const Vec3 p_C = X_WC.inverse() * p;
    EXPECT_NEAR(std::hypot(p_C.x(), p_C.y()), 0.03, kTolerance);
    EXPECT_NEAR(std::abs(p_C.z()), 0.025, kTolerance);
  }
  EXPECT_NEAR(cylinder.min_z(), 0.775, kTolerance);
  EXPECT_NEAR(cylinder.max_z(), 0.825, kTolerance);
  const double prism_area = 0.5 * kCylinderSides * 0.03 * 0.03 * std::sin(2 * M_PI / kCylinderSides);
  EXPECT_NEAR(volume(cylinder), prism_area * 0.05, 1e-15);
  EXPECT_EQ(make_cylinder(0.1, 0.1, Pose::Identity(), 6).vertices().size(), 12u);
}

TEST(MakeShapes, AreTheHullsOfTheirCorners) {
  // make_box and make_cylinder build their faces directly; hull_of is the definition.
  std::mt19937 random(8);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int trial = 0; trial < 50; ++trial) {
    const Pose X = at(Vec3(0.8, -0.1, 0.77), Vec3(angle(random), angle(random), angle(random)));
    for (const ConvexSolid& solid : {make_box(Vec3(0.06, 0.15, 0.02), X), make_cylinder(0.03, 0.05, X, 3 + trial)}) {
      const ConvexSolid hull = ConvexSolid::hull_of(solid.vertices());
      EXPECT_EQ(hull.vertices(), solid.vertices());
      EXPECT_EQ(hull.triangles().size(), solid.triangles().size());
      EXPECT_NEAR(volume(hull), volume(solid), 1e-16);
      expect_outward_and_convex(solid);
      expect_closed_surface(solid);
    }
  }
  // A pose with a reflection still gives outward faces (through hull_of).
  Pose mirrored = Pose::Identity();
  mirrored.linear() = Eigen::Vector3d(1, 1, -1).asDiagonal();
  expect_outward_and_convex(make_box(Vec3(0.1, 0.2, 0.3), mirrored));
  expect_outward_and_convex(make_cylinder(0.1, 0.2, mirrored));
}

TEST(MakeShapes, RejectNonPositiveSizes) {
  EXPECT_THROW(make_box(Vec3(0.1, 0, 0.1), Pose::Identity()), std::invalid_argument);
  EXPECT_THROW(make_cylinder(-0.1, 0.1, Pose::Identity()), std::invalid_argument);
  EXPECT_THROW(make_cylinder(0.1, 0.1, Pose::Identity(), 2), std::invalid_argument);
  EXPECT_THROW(make_aabb(Vec3(0, 0, 0), Vec3(1, 1, 0)), std::invalid_argument);
}

TEST(MakeAabb, SpansTheTwoCorners) {
  const ConvexSolid box = make_aabb(Vec3(0.1, 0.2, 0.3), Vec3(0.4, 0.6, 0.8));
  EXPECT_EQ(box.vertices().size(), 8u);
  EXPECT_TRUE(contains_point(box, Vec3(0.1, 0.2, 0.3), kTolerance));
  EXPECT_TRUE(contains_point(box, Vec3(0.4, 0.6, 0.8), kTolerance));
  EXPECT_DOUBLE_EQ(box.min_z(), 0.3);
  EXPECT_DOUBLE_EQ(box.max_z(), 0.8);
}

TEST(Translated, MovesEveryVertexAndKeepsTheTriangles) {
  const ConvexSolid box = make_box(Vec3(0.1, 0.2, 0.3), at(Vec3(0, 0, 0), Vec3(0.3, 0, 0)));
  const ConvexSolid moved = box.translated(Vec3(1, 2, 3));
  ASSERT_EQ(moved.vertices().size(), box.vertices().size());
  for (std::size_t i = 0; i < box.vertices().size(); ++i) {
    EXPECT_TRUE(moved.vertices()[i].isApprox(box.vertices()[i] + Vec3(1, 2, 3), kTolerance));
  }
  EXPECT_EQ(moved.triangles(), box.triangles());
  EXPECT_NEAR(moved.min_z(), box.min_z() + 3, kTolerance);
}

TEST(Swept, AlongAnAxisIsTheElongatedBox) {
  const ConvexSolid box = make_aabb(Vec3(0, 0, 0), Vec3(0.1, 0.2, 0.3));
  const ConvexSolid swept = box.swept(Vec3(0.5, 0, 0));
  EXPECT_EQ(swept.vertices().size(), 8u);
  EXPECT_EQ(swept.triangles().size(), 12u);
  for (const Vec3& corner : {Vec3(0, 0, 0), Vec3(0.6, 0.2, 0.3), Vec3(0, 0.2, 0.3), Vec3(0.6, 0, 0)}) {
    EXPECT_TRUE(contains_point(swept, corner, kTolerance)) << corner.transpose();
  }
  EXPECT_NEAR(volume(swept), 0.6 * 0.2 * 0.3, 1e-15);
  expect_outward_and_convex(swept);
}

TEST(Swept, DiagonallyIsTheHullOfBothEnds) {
  const ConvexSolid box = make_box(Vec3(0.06, 0.15, 0.06), at(Vec3(0.55, 0.1, 0.77), Vec3(0, 0, 1.7)));
  const Vec3 push(0.2, 0.1, 0);
  const ConvexSolid swept = box.swept(push);
  // Swept prism of a box moving horizontally: the 8 corners of each end minus the 4 (2 top,
  // 2 bottom) hidden in the middle: 12 vertices.
  EXPECT_EQ(swept.vertices().size(), 12u);
  expect_outward_and_convex(swept, 1e-12);
  expect_closed_surface(swept);
  // Volume: the box plus the prism swept by its footprint's width across the push.
  const double height = 0.06;
  const double box_volume = 0.06 * 0.15 * height;
  // Width of the footprint perpendicular to the push.
  const Vec2 across = Vec2(-push.y(), push.x()).normalized();
  double lo = 1e9;
  double hi = -1e9;
  for (const Vec3& p : box.vertices()) {
    lo = std::min(lo, across.dot(p.head<2>()));
    hi = std::max(hi, across.dot(p.head<2>()));
  }
  EXPECT_NEAR(volume(swept), box_volume + (hi - lo) * push.norm() * height, 1e-14);
  EXPECT_NEAR(swept.min_z(), box.min_z(), kTolerance);
}

TEST(Swept, ByZeroIsACopy) {
  const ConvexSolid box = make_box(Vec3(0.1, 0.2, 0.3), at(Vec3(1, 0, 0), Vec3(0.1, 0.2, 0.3)));
  const ConvexSolid swept = box.swept(Vec3::Zero());
  EXPECT_EQ(swept.vertices(), box.vertices());
  EXPECT_EQ(swept.triangles(), box.triangles());
}

TEST(Swept, CylinderKeepsTheSidesFacingThePush) {
  const ConvexSolid cylinder = make_cylinder(0.03, 0.05, at(Vec3(0.6, 0, 0.765)));
  const ConvexSolid swept = cylinder.swept(Vec3(0.1, 0.05, 0));
  expect_outward_and_convex(swept, 1e-12);
  expect_closed_surface(swept);
  // The inscribed 32-gon's width across any direction lies between 2r cos(π/32) and 2r.
  const double cap_area = 0.5 * kCylinderSides * 0.03 * 0.03 * std::sin(2 * M_PI / kCylinderSides);
  const double length = std::hypot(0.1, 0.05);
  EXPECT_GT(volume(swept), (cap_area + 2 * 0.03 * std::cos(M_PI / kCylinderSides) * length) * 0.05 - 1e-15);
  EXPECT_LT(volume(swept), (cap_area + 2 * 0.03 * length) * 0.05 + 1e-15);
}

TEST(Swept, EqualsTheHullOfBothEndsForRandomSolidsAndDirections) {
  // swept() builds the Minkowski sum with the segment directly; hull_of is the definition.
  std::mt19937 random(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> coordinate(-0.2, 0.2);
  for (int trial = 0; trial < 300; ++trial) {
    const Pose X = at(Vec3(0.8, 0.1, 0.8), trial % 3 == 0 ? Vec3(0, 0, angle(random))
                                                          : Vec3(angle(random), angle(random), angle(random)));
    const ConvexSolid solid = trial % 2 == 0 ? make_box(Vec3(0.05, 0.1, 0.03), X)
                                             : make_cylinder(0.03, 0.06, X, 5 + trial % 20);
    // Directions: horizontal, along a solid axis (parallel faces), general, and tiny.
    Vec3 v(coordinate(random), coordinate(random), 0.0);
    if (trial % 5 == 1) v = 0.2 * X.linear().col(trial % 3);
    if (trial % 5 == 2) v.z() = coordinate(random);
    if (trial % 5 == 3) v *= 1e-4;
    const ConvexSolid swept = solid.swept(v);
    std::vector<Vec3> both = solid.vertices();
    for (const Vec3& p : solid.vertices()) both.push_back(p + v);
    const ConvexSolid hull = ConvexSolid::hull_of(both);
    expect_outward_and_convex(swept, 1e-12);
    expect_closed_surface(swept);
    EXPECT_NEAR(volume(swept), volume(hull), 1e-15) << trial;
    ASSERT_EQ(swept.vertices().size(), hull.vertices().size()) << trial;
    for (std::size_t i = 0; i < hull.vertices().size(); ++i) {
      EXPECT_TRUE(swept.vertices()[i].isApprox(hull.vertices()[i], 1e-15)) << trial << " vertex " << i;
    }
  }
}

TEST(Swept, TwiceIsSweptByTheSum) {
  const ConvexSolid box = make_aabb(Vec3(0, 0, 0), Vec3(0.1, 0.2, 0.3));
  const ConvexSolid twice = box.swept(Vec3(0.5, 0, 0)).swept(Vec3(0, 0.4, 0));
  // A box 0.6 × 0.6 × 0.3 minus two triangular prisms? No: sweeping along x then y gives the box
  // [0, 0.6] × [0, 0.6] × [0, 0.3] exactly (Minkowski sum of a box and two axis segments).
  EXPECT_EQ(twice.vertices().size(), 8u);
  EXPECT_NEAR(volume(twice), 0.6 * 0.6 * 0.3, 1e-15);
}

TEST(ConvexSolid, CopiesAndMovesKeepTheGeometry) {
  const ConvexSolid box = make_aabb(Vec3(0, 0, 0), Vec3(1, 1, 1));
  ConvexSolid copy = box;
  EXPECT_EQ(copy.vertices(), box.vertices());
  ConvexSolid moved = std::move(copy);
  EXPECT_EQ(moved.vertices(), box.vertices());
  EXPECT_TRUE(copy.vertices().empty());  // NOLINT(bugprone-use-after-move): documented state
  copy = moved;
  EXPECT_EQ(copy.triangles(), box.triangles());
  const ConvexSolid empty;
  EXPECT_TRUE(empty.vertices().empty());
  EXPECT_THROW(empty.min_z(), std::invalid_argument);
}

}  // namespace
}  // namespace tabula::geometry
