// Internal to tabula::geometry: the 2-D hull with an explicit tolerance, shared by the public
// convex_hull_2d / footprint and by the 3-D hull (which turns coplanar triangles into polygons).
#pragma once

#include <vector>

#include "tabula/geometry/pose.hpp"

namespace tabula::geometry::internal {

/// Indices of the convex hull corners of points, counter-clockwise, starting at the lowest x
/// (then lowest y). Points closer than tolerance to a kept point, or to the line through their
/// neighbours on the hull, are dropped. Fewer than 3 corners means the points are (nearly)
/// collinear: the distinct extreme points are returned (1 or 2 of them).
std::vector<int> convex_hull_2d_indices(const std::vector<Vec2>& points, double tolerance);

/// Tolerance for convex_hull_2d_indices relative to the extent (bounding-box diagonal) of points.
double hull_2d_tolerance(const std::vector<Vec2>& points);

}  // namespace tabula::geometry::internal
