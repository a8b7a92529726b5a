// 2-D polygons: convex hull (Andrew's monotone chain), area, convex clipping (Sutherland–Hodgman).
#include <algorithm>
#include <cmath>
#include <numeric>

#include "tabula/geometry/convex_solid.hpp"
#include "tabula/geometry/polygon_internal.hpp"

namespace tabula::geometry {

namespace {

/// Duplicate and collinearity tolerance of the 2-D hull, relative to the points' extent: far
/// above double rounding (1e-16) and far below any length that matters (sub-nanometre for a
/// table-sized input).
constexpr double kHull2dRelativeTolerance = 1e-10;

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

namespace internal {

double hull_2d_tolerance(const std::vector<Vec2>& points) {
  if (points.empty()) return 0.0;
  Vec2 lo = points.front();
  Vec2 hi = points.front();
  for (const Vec2& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return kHull2dRelativeTolerance * (hi - lo).norm();
}

std::vector<int> convex_hull_2d_indices(const std::vector<Vec2>& points, double tolerance) {
  auto at = [&](int i) -> const Vec2& { return points[static_cast<std::size_t>(i)]; };
  auto lexicographic_less = [&](int i, int j) {
    return at(i).x() < at(j).x() || (at(i).x() == at(j).x() && at(i).y() < at(j).y());
  };
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), lexicographic_less);
  // Drop near-duplicates (kept: the first in sorted order). Sorted by x, a point's duplicates
  // are within tolerance of it in x: a short scan back finds them.
  std::vector<int> unique;
  for (int i : order) {
    bool duplicate = false;
    for (auto it = unique.rbegin(); it != unique.rend() && at(i).x() - at(*it).x() <= tolerance; ++it) {
      if ((at(i) - at(*it)).norm() <= tolerance) {
        duplicate = true;
        break;
      }
    }
    if (!duplicate) unique.push_back(i);
  }
  if (unique.size() < 3) return unique;

  // Andrew's monotone chain on the exact coordinates (a point leaves the chain unless the turn
  // is strictly to the left): tolerances in this loop would misjudge points whose x differ by
  // rounding only, when they sort against their y.
  std::vector<int> hull;
  hull.reserve(2 * unique.size());
  for (int pass = 0; pass < 2; ++pass) {  // lower chain, then upper chain
    const std::size_t base = hull.size();
    for (std::size_t k = 0; k < unique.size(); ++k) {
      const int i = pass == 0 ? unique[k] : unique[unique.size() - 1 - k];
      while (hull.size() >= base + 2 && cross(at(hull[hull.size() - 2]), at(hull.back()), at(i)) <= 0.0) {
        hull.pop_back();
      }
      hull.push_back(i);
    }
    hull.pop_back();  // the last point of each chain starts the other
  }
  // Then drop corners within tolerance of the segment between their neighbours (nearly
  // collinear), until none is left. A corner near the line but beyond the segment is the tip of
  // a thin spike and stays.
  auto near_segment = [&](int a, int b, int c) {
    const Vec2 ac = at(c) - at(a);
    const double t = std::clamp((at(b) - at(a)).dot(ac) / ac.squaredNorm(), 0.0, 1.0);
    return (at(a) + t * ac - at(b)).norm() <= tolerance;
  };
  for (bool removed = true; removed && hull.size() >= 3;) {
    removed = false;
    for (std::size_t k = 0; k < hull.size() && hull.size() >= 3; ++k) {
      const int before = hull[(k + hull.size() - 1) % hull.size()];
      const int after = hull[(k + 1) % hull.size()];
      if (near_segment(before, hull[k], after)) {
        hull.erase(hull.begin() + static_cast<std::ptrdiff_t>(k));
        removed = true;
      }
    }
  }
  if (hull.size() < 3) {  // (nearly) collinear: the two points farthest apart
    std::pair<int, int> ends{unique.front(), unique.front()};
    double longest = -1.0;
    for (int i : hull) {
      for (int j : unique) {
        if ((at(i) - at(j)).norm() > longest) {
          longest = (at(i) - at(j)).norm();
          ends = {std::min(i, j), std::max(i, j)};
        }
      }
    }
    if (lexicographic_less(ends.second, ends.first)) std::swap(ends.first, ends.second);
    return {ends.first, ends.second};
  }
  // Start at the lowest x (then lowest y) of the corners left.
  const auto first = std::min_element(hull.begin(), hull.end(), lexicographic_less);
  std::rotate(hull.begin(), first, hull.end());
  return hull;
}

}  // namespace internal

std::vector<Vec2> convex_hull_2d(std::vector<Vec2> points) {
  const std::vector<int> corners =
      internal::convex_hull_2d_indices(points, internal::hull_2d_tolerance(points));
  std::vector<Vec2> hull;
  hull.reserve(corners.size());
  for (int i : corners) hull.push_back(points[static_cast<std::size_t>(i)]);
  return hull;
}

std::vector<Vec2> footprint(const ConvexSolid& solid) {
  std::vector<Vec2> projected;
  projected.reserve(solid.vertices().size());
  for (const Vec3& p : solid.vertices()) projected.emplace_back(p.x(), p.y());
  return convex_hull_2d(std::move(projected));
}

double polygon_area(const std::vector<Vec2>& polygon) {
  double twice_area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % polygon.size()];
    twice_area += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice_area;
}

double convex_intersection_area(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() < 3 || b.size() < 3) return 0.0;
  std::vector<Vec2> clipped = a;
  if (polygon_area(clipped) < 0.0) std::reverse(clipped.begin(), clipped.end());
  std::vector<Vec2> clipper = b;
  if (polygon_area(clipper) < 0.0) std::reverse(clipper.begin(), clipper.end());

  // Sutherland–Hodgman: keep the part of `clipped` left of (inside) each edge of `clipper`.
  std::vector<Vec2> input;
  for (std::size_t e = 0; e < clipper.size() && !clipped.empty(); ++e) {
    const Vec2& edge_from = clipper[e];
    const Vec2& edge_to = clipper[(e + 1) % clipper.size()];
    input.swap(clipped);
    clipped.clear();
    for (std::size_t i = 0; i < input.size(); ++i) {
      const Vec2& current = input[i];
      const Vec2& next = input[(i + 1) % input.size()];
      const double side_current = cross(edge_from, edge_to, current);
      const double side_next = cross(edge_from, edge_to, next);
      if (side_current >= 0.0) clipped.push_back(current);
      if ((side_current >= 0.0) != (side_next >= 0.0)) {
        const double t = side_current / (side_current - side_next);
        clipped.push_back(current + t * (next - current));
      }
    }
  }
  return clipped.size() < 3 ? 0.0 : std::max(0.0, polygon_area(clipped));
}

}  // namespace tabula::geometry
