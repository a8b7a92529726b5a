#include "tabula/sim/action_target.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "tabula/geometry/convex_solid.hpp"

namespace tabula::sim {

namespace {

using geometry::Vec2;
using geometry::Vec3;

/// Bisection steps for where the gripper touches: 2⁻²⁰ of the travel, under a micrometre.
constexpr int kContactBisections = 20;

/// Distance in x-y from p to the convex polygon (counter-clockwise); 0 inside or on it.
double distance_to_polygon(const std::vector<Vec2>& polygon, const Vec2& p) {
  if (polygon.empty()) return std::numeric_limits<double>::infinity();
  if (polygon.size() == 1) return (p - polygon[0]).norm();
  bool inside = polygon.size() >= 3;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    const Vec2 ab = b - a;
    const Vec2 ap = p - a;
    if (ab.x() * ap.y() - ab.y() * ap.x() < 0) inside = false;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0 ? std::clamp(ap.dot(ab) / length2, 0.0, 1.0) : 0.0;
    nearest = std::min(nearest, (p - (a + t * ab)).norm());
  }
  return inside ? 0.0 : nearest;
}

}  // namespace

int grasp_target(const scene::Scene& world, const geometry::Pose& X_WG_grasp) {
  const Vec3 p = X_WG_grasp.translation();
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  double best_top = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(world.objects.size()); ++i) {
    const geometry::ConvexSolid solid = scene::solid_of(world.objects[static_cast<std::size_t>(i)]);
    if (p.z() < solid.min_z() - kGraspReach_m || p.z() > solid.max_z() + kGraspReach_m) continue;
    const double d = distance_to_polygon(geometry::footprint(solid), Vec2(p.x(), p.y()));
    if (d > kGraspReach_m) continue;
    // Nearest first; among those holding the point, the uppermost (the top of a stack).
    const double top = solid.max_z();
    if (d < best_distance || (d == best_distance && top > best_top)) {
      best = i;
      best_distance = d;
      best_top = top;
    }
  }
  return best;
}

PushContact push_contact(const scene::Scene& world, const ActionCommand& action) {
  const scene::GripperParameters& g = world.gripper;
  const Vec3 size(g.closed_opening + 2 * g.finger_width, g.finger_depth, g.finger_length);
  // G z points down (predicates/gripper.hpp): the fingers reach from the tips (z = 0) up to
  // z = −finger_length.
  geometry::Pose X_WBox = action.X_WG_push_start;
  X_WBox.translation() = action.X_WG_push_start * Vec3(0, 0, -g.finger_length / 2);
  const geometry::ConvexSolid pusher = geometry::make_box(size, X_WBox);
  const Vec3 travel = action.push_direction_W.normalized() * std::max(0.0, action.push_travel);
  const double tolerance = world.planning.contact_tolerance;
  PushContact contact;
  double first = std::numeric_limits<double>::infinity();
  const geometry::ConvexSolid sweep = pusher.swept(travel);
  for (int i = 0; i < static_cast<int>(world.objects.size()); ++i) {
    const geometry::ConvexSolid solid = scene::solid_of(world.objects[static_cast<std::size_t>(i)]);
    if (!geometry::penetrates(sweep, solid, tolerance)) continue;
    double clear = 0;
    double blocked = 1;
    if (geometry::penetrates(pusher, solid, tolerance)) {
      blocked = 0;  // already in contact at the start
    } else {
      for (int k = 0; k < kContactBisections; ++k) {
        const double mid = (clear + blocked) / 2;
        (geometry::penetrates(pusher.swept(travel * mid), solid, tolerance) ? blocked : clear) = mid;
      }
    }
    const double before = clear * travel.norm();
    if (before < first) {
      first = before;
      contact = {i, before};
    }
  }
  return contact;
}

}  // namespace tabula::sim
