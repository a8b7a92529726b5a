#include "tabula/predicates/object_model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace tabula::predicates {

using geometry::Vec2;
using geometry::Vec3;

namespace {

// Angles (radians) and axis components closer than this count as equal when breaking ties, so
// that rounding noise in rotated vertices cannot flip a choice.
constexpr double kAngleTieTolerance = 1e-9;

struct Moments {
  double area = 0;
  Vec2 centroid = Vec2::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  ///< central second moments / area
};

// Area moments of a simple polygon by its signed triangle fan (Green's theorem), taken about its
// first vertex for numerical stability.
Moments polygon_moments(const std::vector<Vec2>& polygon) {
  Moments moments;
  if (polygon.empty()) return moments;
  const Vec2 origin = polygon.front();
  double area2 = 0;               // twice the area
  Vec2 first = Vec2::Zero();      // 6·A·centroid
  double xx = 0, yy = 0, xy = 0;  // 12·∫x², 12·∫y², 24·∫xy
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 p = polygon[i] - origin;
    const Vec2 q = polygon[(i + 1) % polygon.size()] - origin;
    const double cross = p.x() * q.y() - q.x() * p.y();
    area2 += cross;
    first += cross * (p + q);
    xx += cross * (p.x() * p.x() + p.x() * q.x() + q.x() * q.x());
    yy += cross * (p.y() * p.y() + p.y() * q.y() + q.y() * q.y());
    xy += cross * (p.x() * q.y() + 2 * p.x() * p.y() + 2 * q.x() * q.y() + q.x() * p.y());
  }
  moments.area = area2 / 2;
  if (std::abs(moments.area) <= std::numeric_limits<double>::min()) {
    Vec2 mean = Vec2::Zero();
    for (const Vec2& p : polygon) mean += p;
    moments.centroid = mean / static_cast<double>(polygon.size());
    moments.area = 0;
    return moments;
  }
  const Vec2 c = first / (3 * area2);
  const double cxx = xx / 12 / moments.area - c.x() * c.x();
  const double cyy = yy / 12 / moments.area - c.y() * c.y();
  const double cxy = xy / 24 / moments.area - c.x() * c.y();
  moments.centroid = c + origin;
  moments.covariance << cxx, cxy, cxy, cyy;
  return moments;
}

// The edge direction closest to +x, folded by multiples of 90° into [−45°, 45°].
Vec2 edge_axis_closest_to_x(const std::vector<Vec2>& polygon) {
  constexpr double kQuarterTurn = std::numbers::pi / 2;
  double best_angle = 0;
  bool found = false;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 edge = polygon[(i + 1) % polygon.size()] - polygon[i];
    if (edge.norm() == 0) continue;
    const double angle = std::atan2(edge.y(), edge.x());
    const double folded = angle - kQuarterTurn * std::round(angle / kQuarterTurn);
    const bool better = !found || std::abs(folded) < std::abs(best_angle) - kAngleTieTolerance ||
                        (std::abs(folded) <= std::abs(best_angle) + kAngleTieTolerance &&
                         folded > best_angle + kAngleTieTolerance);
    if (better) {
      best_angle = folded;
      found = true;
    }
  }
  return Vec2(std::cos(best_angle), std::sin(best_angle));
}

}  // namespace

Vec2 footprint_centroid(const std::vector<Vec2>& footprint) {
  return polygon_moments(footprint).centroid;
}

Vec2 footprint_principal_axis(const std::vector<Vec2>& footprint) {
  const Moments moments = polygon_moments(footprint);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(moments.covariance);
  const double larger = solver.eigenvalues()(1);
  const double smaller = solver.eigenvalues()(0);
  if (moments.area == 0 || larger - smaller <= kIsotropyTolerance * larger) {
    return edge_axis_closest_to_x(footprint);
  }
  Vec2 axis = solver.eigenvectors().col(1).normalized();
  const bool flip =
      axis.x() < -kAngleTieTolerance || (std::abs(axis.x()) <= kAngleTieTolerance && axis.y() < 0);
  return flip ? Vec2(-axis) : axis;
}

double support(const std::vector<Vec2>& footprint, const Vec2& u) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Vec2& p : footprint) best = std::max(best, p.dot(u));
  return best;
}

double extent_along(const std::vector<Vec2>& footprint, const Vec2& u) {
  return support(footprint, u) + support(footprint, -u);
}

std::string validate(const ActionModel& model) {
  const int k = model.push_directions;
  if (k >= kMinPushDirections && k <= kMaxPushDirections && k % kPaperPushDirections == 0) {
    return "";
  }
  return "push directions: " + std::to_string(k) + " is not a multiple of 4 in [" +
         std::to_string(kMinPushDirections) + ", " + std::to_string(kMaxPushDirections) + "]";
}

std::vector<Vec3> push_directions_for(const Vec2& a, int k) {
  const Vec3 d1(a.x(), a.y(), 0);
  const Vec3 d3 = Vec3::UnitZ().cross(d1);
  std::vector<Vec3> directions = {d1, Vec3(-d1), d3, Vec3(-d3)};
  // The other evenly spaced angles j·360°/k, j in (0, k/2), skipping 90°, each with its opposite.
  for (int j = 1; 2 * j < k; ++j) {
    if (4 * j == k) continue;  // 90°: d3
    const double theta = 2 * std::numbers::pi * j / k;
    const Vec3 d = std::cos(theta) * d1 + std::sin(theta) * d3;
    directions.push_back(d);
    directions.push_back(-d);
  }
  if (k < kPaperPushDirections) directions.resize(static_cast<std::size_t>(std::max(k, 0)));
  return directions;
}

ObjectModel make_object_model(const scene::SceneObject& object, int push_directions) {
  ObjectModel model;
  model.id = object.id;
  model.solid = scene::solid_of(object);
  model.footprint = geometry::footprint(model.solid);
  model.top_z = model.solid.max_z();
  model.bottom_z = model.solid.min_z();
  const Vec2 a = footprint_principal_axis(model.footprint);
  const std::vector<Vec3> directions = push_directions_for(a, push_directions);
  model.push_directions_W = PerDirection<Vec3>(directions.size());
  std::copy(directions.begin(), directions.end(), model.push_directions_W.begin());
  return model;
}

bool rests_on(const ObjectModel& a, const ObjectModel& b,
              const scene::PlanningParameters& planning) {
  if (std::abs(a.bottom_z - b.top_z) > planning.contact_tolerance) return false;
  return geometry::convex_intersection_area(a.footprint, b.footprint) > kMinSupportOverlapArea;
}

}  // namespace tabula::predicates
