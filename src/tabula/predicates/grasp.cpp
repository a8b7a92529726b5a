#include "tabula/predicates/grasp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "tabula/predicates/gripper.hpp"
#include "tabula/predicates/internal/world.hpp"
#include "tabula/predicates/object_model.hpp"

namespace tabula::predicates {

using geometry::Vec2;
using geometry::Vec3;

namespace {
// Widths (metres) closer than this are equal when choosing the grasp orientation.
constexpr double kWidthTieTolerance = 1e-9;
}  // namespace

double max_grasp_width(const scene::GripperParameters& gripper) {
  return gripper.opening - 2 * gripper.width_margin;
}

double grasp_fingertip_depth(const ObjectModel& object, const scene::PlanningParameters& planning) {
  return std::min(planning.grasp_depth, (object.top_z - object.bottom_z) / 2);
}

GraspOption grasp_of(const ObjectModel& object, const scene::GripperParameters& gripper,
                     const scene::PlanningParameters& planning) {
  struct Orientation {
    Vec3 closing_axis_W;
    double width;
  };
  auto orientation = [&object](const Vec3& axis_W) {
    return Orientation{axis_W, extent_along(object.footprint, Vec2(axis_W.x(), axis_W.y()))};
  };
  std::array<Orientation, 2> orientations = {orientation(object.push_directions_W[0]),
                                             orientation(object.push_directions_W[2])};
  // Equal widths (squares, circles) up to rounding keep d1, so the choice cannot flip on noise.
  if (orientations[1].width < orientations[0].width - kWidthTieTolerance) {
    std::swap(orientations[0], orientations[1]);
  }

  const double fits = max_grasp_width(gripper);
  const auto chosen = std::find_if(orientations.begin(), orientations.end(),
                                   [fits](const Orientation& o) { return o.width <= fits; });
  const Orientation& used = chosen != orientations.end() ? *chosen : orientations[0];

  GraspOption grasp;
  grasp.graspable = chosen != orientations.end();
  grasp.width = used.width;
  const Vec2 centroid = footprint_centroid(object.footprint);
  const Vec3 p_WG(centroid.x(), centroid.y(),
                  object.top_z - grasp_fingertip_depth(object, planning));
  grasp.X_WG = pointing_down_pose(p_WG, used.closing_axis_W);
  if (!grasp.graspable) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "wider than the gripper opening (%.3f m > %.3f m: the %.3f m opening less a "
                  "%.3f m margin per finger)",
                  used.width, fits, gripper.opening, gripper.width_margin);
    grasp.reason = text;
  }
  return grasp;
}

std::vector<GraspOption> grasp_candidates_of(const ObjectModel& object,
                                             const scene::GripperParameters& gripper,
                                             const scene::PlanningParameters& planning,
                                             const ActionModel& actions) {
  std::vector<GraspOption> candidates = {grasp_of(object, gripper, planning)};
  const GraspOption& paper = candidates.front();
  if (actions.grasp_poses == GraspPoses::One || !paper.graspable) return candidates;
  const double fits = max_grasp_width(gripper);
  const Vec2 centroid = footprint_centroid(object.footprint);
  const double fingertip_z = paper.X_WG.translation().z();
  const int paper_axis = internal::closing_axis_index(object, paper.X_WG);
  for (const int axis : {paper_axis, 1 - paper_axis}) {
    const Vec3& closing_W = object.push_directions_W[internal::kDirectionsPerAxis * axis];
    const double width = extent_along(object.footprint, Vec2(closing_W.x(), closing_W.y()));
    if (axis != paper_axis && width > fits) continue;
    const geometry::Pose centred =
        pointing_down_pose(Vec3(centroid.x(), centroid.y(), fingertip_z), closing_W);
    const Vec3 depth_W = centred.linear().col(1);  // G y: along the fingers' depth
    const Vec2 depth(depth_W.x(), depth_W.y());
    const double ahead = support(object.footprint, depth) - centroid.dot(depth);
    const double behind = support(object.footprint, -depth) + centroid.dot(depth);
    auto add = [&](double offset) {
      GraspOption candidate;
      candidate.graspable = true;
      candidate.width = width;
      const Vec2 p = centroid + offset * depth;
      candidate.X_WG = pointing_down_pose(Vec3(p.x(), p.y(), fingertip_z), closing_W);
      candidates.push_back(std::move(candidate));
    };
    if (axis != paper_axis) add(0);
    for (const double fraction : kGraspOffsetFractions) {
      const double offset = fraction * (ahead + behind);
      const double room = offset > 0 ? ahead : behind;
      if (std::abs(offset) + gripper.finger_depth / 2 <= room) add(offset);
    }
  }
  return candidates;
}

std::optional<geometry::Pose> tilted_pose(const geometry::Pose& X_WG, const Vec3& p_WB,
                                          double angle) {
  const Vec3 towards = X_WG.translation() - p_WB;
  const Vec2 u(towards.x(), towards.y());
  if (u.norm() == 0) return std::nullopt;
  const Vec2 unit = u.normalized();
  const Vec3 x_W = X_WG.linear().col(0);
  const Vec3 y_W = X_WG.linear().col(1);
  if (std::abs(x_W.head<2>().dot(unit)) > kTiltMaxClosingAxisCosine) return std::nullopt;
  // R · Rx(φ) turns G z into cos φ · z − sin φ · y: away from the base when sin φ · (y · u) < 0.
  const double along = y_W.head<2>().dot(unit);
  const double phi = along > 0 ? -angle : angle;
  geometry::Pose tilted = X_WG;
  tilted.linear() = X_WG.linear() * Eigen::AngleAxisd(phi, Vec3::UnitX()).toRotationMatrix();
  return tilted;
}

namespace internal {

bool blocks_grasp(const World& world, int o, int b) {
  return blocks_grasp_at(world, o, world.grasps[o], world.grasp_grippers[o], b);
}

bool blocks_grasp_at(const World& world, int o, const GraspOption& grasp,
                     const GripperBody& gripper, int b) {
  const scene::PlanningParameters& planning = world.planning();
  // The object o rests on is no blocker while the fingers stay above its top.
  const std::vector<int>& supports = world.supports[o];
  const bool is_support = std::binary_search(supports.begin(), supports.end(), b);
  if (is_support && grasp.X_WG.translation().z() >= world.objects[b].top_z) return false;
  return blocks_gripper(world.body(b), gripper, planning.grasp_clearance,
                        planning.contact_tolerance);
}

std::vector<int> grasp_blockers(const World& world, int o) {
  return grasp_blockers_at(world, o, world.grasps[o], world.grasp_grippers[o]);
}

std::vector<int> grasp_blockers_at(const World& world, int o, const GraspOption& grasp,
                                   const GripperBody& gripper) {
  std::vector<int> blockers;
  if (!grasp.graspable) return blockers;
  // Only objects whose bounds come within the clearance (or, when it is ≤ 0, a negative
  // tolerance) of the open gripper's can block it (see blocks_part): the grid's, ascending.
  const scene::PlanningParameters& planning = world.planning();
  const double margin =
      std::max(planning.grasp_clearance, 0.0) + std::max(-planning.contact_tolerance, 0.0);
  for (const int b : world.near(gripper.bounds, margin)) {
    if (b != o && blocks_grasp_at(world, o, grasp, gripper, b)) blockers.push_back(b);
  }
  return blockers;
}

}  // namespace internal
}  // namespace tabula::predicates
