// Internal to tabula::predicates: axis-aligned bounds in W, used to skip exact (FCL) queries that
// cannot change a result. Both tests are conservative: they only ever skip a query whose exact
// answer is already known from the bounds.
#pragma once

#include <algorithm>
#include <cmath>

#include "tabula/geometry/convex_solid.hpp"

namespace tabula::predicates::internal {

struct Aabb {
  geometry::Vec3 min_W = geometry::Vec3::Zero();
  geometry::Vec3 max_W = geometry::Vec3::Zero();

  static Aabb of(const geometry::ConvexSolid& solid) {
    Aabb box;
    const auto& vertices = solid.vertices();
    if (vertices.empty()) return box;
    box.min_W = box.max_W = vertices.front();
    for (const geometry::Vec3& p : vertices) {
      box.min_W = box.min_W.cwiseMin(p);
      box.max_W = box.max_W.cwiseMax(p);
    }
    return box;
  }
  /// The bounds of a box of edge lengths size centred at X_WB.
  static Aabb of_box(const geometry::Vec3& size, const geometry::Pose& X_WB) {
    const geometry::Vec3 half = X_WB.linear().cwiseAbs() * (size / 2);
    return {X_WB.translation() - half, X_WB.translation() + half};
  }
  Aabb translated(const geometry::Vec3& v_W) const { return {min_W + v_W, max_W + v_W}; }
  /// The bounds of this box swept by v_W (the union of its start and end).
  Aabb swept(const geometry::Vec3& v_W) const {
    return {min_W.cwiseMin(min_W + v_W), max_W.cwiseMax(max_W + v_W)};
  }
  Aabb merged(const Aabb& other) const {
    return {min_W.cwiseMin(other.min_W), max_W.cwiseMax(other.max_W)};
  }
};

/// A lower bound on the distance between any two solids inside a and b.
inline double lower_bound_distance(const Aabb& a, const Aabb& b) {
  const geometry::Vec3 gap =
      (a.min_W - b.max_W).cwiseMax(b.min_W - a.max_W).cwiseMax(geometry::Vec3::Zero());
  return gap.norm();
}

/// False when solids inside a and b cannot overlap deeper than tolerance: if the boxes overlap by
/// at most `tolerance` along some axis, a translation that short separates them.
inline bool may_penetrate(const Aabb& a, const Aabb& b, double tolerance) {
  const geometry::Vec3 overlap = a.max_W.cwiseMin(b.max_W) - a.min_W.cwiseMax(b.min_W);
  return overlap.minCoeff() > tolerance;
}

}  // namespace tabula::predicates::internal
