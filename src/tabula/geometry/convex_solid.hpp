// tabula::geometry — convex solids and the collision and distance queries on them (FCL).
//
// Every object, every gripper part and every swept volume in tabula is a convex solid: the
// convex hull of a set of points, in the world frame. A box has its 8 corners, a cylinder is a
// prism with kCylinderSides sides inscribed in its circle, a "convex" object its vertices.
// A solid translated along a straight line sweeps exactly the convex hull of its start and end
// positions (swept()), so one query decides a whole push, with no sampling.
//
// Boundary cases, said once: distance() is the Euclidean clearance (0 when the solids touch or
// overlap); penetration_depth() is how deep they overlap (0 when apart or touching).
// "Collides" in tabula means penetration_depth() > a tolerance given by the caller (predicates
// use the scene's contact tolerance, 2 mm by default), so sliding contact is not a collision.
// FCL is behind this interface; no FCL header leaks out of it.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "tabula/geometry/pose.hpp"

namespace tabula::geometry {

/// Sides of the prism that stands for a cylinder (inscribed; error r·(1 − cos(π/n))).
inline constexpr int kCylinderSides = 32;

class ConvexSolid {
 public:
  /// The convex hull of the points (at least 4, not all coplanar: std::invalid_argument otherwise).
  /// Deterministic: the same points in the same order give the same hull.
  static ConvexSolid hull_of(const std::vector<Vec3>& points);

  /// Hull vertices and outward-facing triangles (indices into vertices()).
  const std::vector<Vec3>& vertices() const;
  const std::vector<std::array<int, 3>>& triangles() const;

  ConvexSolid translated(const Vec3& v_W) const;
  /// The volume swept by translating this solid by v_W: hull(vertices ∪ vertices + v_W).
  ConvexSolid swept(const Vec3& v_W) const;

  double min_z() const;
  double max_z() const;
  Vec3 centroid() const;  ///< of the vertices (not the volume)

  ConvexSolid();
  ~ConvexSolid();
  ConvexSolid(const ConvexSolid&);
  ConvexSolid& operator=(const ConvexSolid&);
  ConvexSolid(ConvexSolid&&) noexcept;
  ConvexSolid& operator=(ConvexSolid&&) noexcept;

  struct Impl;  ///< vertices, triangles and the cached FCL geometry
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// A box with edge lengths size (along its own axes), centred at X_WB.
ConvexSolid make_box(const Vec3& size, const Pose& X_WB);
/// A cylinder of the given radius and height, axis along the local z of X_WC, centred there.
ConvexSolid make_cylinder(double radius, double height, const Pose& X_WC, int sides = kCylinderSides);
/// An axis-aligned box in world between two corners.
ConvexSolid make_aabb(const Vec3& min_W, const Vec3& max_W);

/// Euclidean clearance between the solids; 0 when they touch or overlap.
double distance(const ConvexSolid& a, const ConvexSolid& b);
/// distance(a, b) < limit: always the same answer, often without the distance itself. When the
/// gap between the solids' projections onto a face normal of either exceeds limit, or two of
/// their vertices are nearer than limit, by far more than distance()'s error (both by
/// kDecidedMargin), that decides; otherwise distance() does.
bool closer_than(const ConvexSolid& a, const ConvexSolid& b, double limit);
/// Depth of overlap (the shortest translation that separates them); 0 when disjoint or touching.
double penetration_depth(const ConvexSolid& a, const ConvexSolid& b);
/// penetration_depth(a, b) > tolerance, often faster: it stops at the first axis along which the
/// solids overlap by at most tolerance (touching neighbours, objects resting on each other).
bool penetrates(const ConvexSolid& a, const ConvexSolid& b, double tolerance);

/// The 2-D convex hull of the solid's projection onto the xy plane, counter-clockwise, no
/// repeated or collinear points.
std::vector<Vec2> footprint(const ConvexSolid& solid);
/// The 2-D convex hull of points (Andrew's monotone chain), counter-clockwise.
std::vector<Vec2> convex_hull_2d(std::vector<Vec2> points);
/// Area of a simple polygon (positive when counter-clockwise).
double polygon_area(const std::vector<Vec2>& polygon);
/// Area of the intersection of two convex polygons (counter-clockwise).
double convex_intersection_area(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

}  // namespace tabula::geometry
