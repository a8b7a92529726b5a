#include "tabula/predicates/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tabula/predicates/grasp.hpp"
#include "tabula/predicates/gripper.hpp"
#include "tabula/predicates/internal/world.hpp"
#include "tabula/predicates/object_model.hpp"

namespace tabula::predicates {

namespace {
// Costs are capped here so that an extreme cost gain cannot overflow.
constexpr double kMaxPushCost = 1e15;
}  // namespace

Cost push_cost(double d_min, const scene::PlanningParameters& parameters) {
  if (!(d_min < parameters.safe_distance)) return 1;  // also +∞ (nothing near)
  const double clearance = std::max(d_min, 0.0);
  const double cost =
      std::ceil(std::exp(parameters.cost_gain * (parameters.safe_distance - clearance)));
  return static_cast<Cost>(std::min(cost, kMaxPushCost));
}

namespace internal {

int closing_axis_index(const ObjectModel& object, const geometry::Pose& X_WG) {
  const double along_d1 = std::abs(X_WG.linear().col(0).dot(object.push_directions_W[0]));
  return along_d1 > std::sqrt(0.5) ? 0 : 1;
}

std::vector<int> World::stack_partners(int o) const {
  std::vector<int> partners = supports[o];
  partners.insert(partners.end(), loads[o].begin(), loads[o].end());
  std::sort(partners.begin(), partners.end());
  partners.erase(std::unique(partners.begin(), partners.end()), partners.end());
  return partners;
}

World build_world(const scene::Scene& scene) {
  World world;
  world.scene = &scene;
  const int n = static_cast<int>(scene.objects.size());
  world.objects.reserve(n);
  for (const scene::SceneObject& object : scene.objects) {
    world.objects.push_back(make_object_model(object));
    world.bounds.push_back(Aabb::of(world.objects.back().solid));
  }
  world.supports.resize(n);
  world.loads.resize(n);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      if (a != b && rests_on(world.objects[a], world.objects[b], scene.planning)) {
        world.supports[a].push_back(b);
        world.loads[b].push_back(a);
      }
    }
  }
  for (int o = 0; o < n; ++o) {
    const ObjectModel& object = world.objects[o];
    GripperShapes shapes;
    for (int axis = 0; axis < 2; ++axis) {
      const geometry::Pose X_WG = pointing_down_pose(
          object.solid.centroid(), object.push_directions_W[kDirectionsPerAxis * axis]);
      const GripperParts closed = gripper_parts(scene.gripper, X_WG, scene.gripper.closed_opening);
      shapes.finger[axis] = ReferenceBox::of(closed[0]);
      shapes.closed_palm[axis] = ReferenceBox::of(closed[2]);
    }
    world.grasps.push_back(grasp_of(object, scene.gripper, scene.planning));
    const geometry::Pose& X_WG = world.grasps.back().X_WG;
    const GripperParts open = gripper_parts(scene.gripper, X_WG, scene.gripper.opening);
    const ReferenceBox& finger = shapes.finger[closing_axis_index(object, X_WG)];
    world.grasp_grippers.push_back(GripperBody::of(
        {finger.at(open[0]), finger.at(open[1]), geometry::make_box(open[2].size, open[2].X_WP)}));
    world.gripper_shapes.push_back(std::move(shapes));
  }
  return world;
}

bool meets(const SolidRef& a, const SolidRef& b, double tolerance) {
  if (!may_penetrate(a.bounds, b.bounds, tolerance)) return false;
  return geometry::penetrates(*a.solid, *b.solid, tolerance);
}

bool blocks_part(const SolidRef& a, const SolidRef& part, double clearance, double tolerance) {
  if (clearance <= 0) return meets(a, part, tolerance);
  // Meeting the part implies distance 0 < clearance, so the distance alone decides.
  return lower_bound_distance(a.bounds, part.bounds) < clearance &&
         geometry::distance(*a.solid, *part.solid) < clearance;
}

bool blocks_gripper(const SolidRef& a, const GripperBody& gripper, double clearance,
                    double tolerance) {
  return std::any_of(gripper.parts.begin(), gripper.parts.end(),
                     [&](const Body& part) { return blocks_part(a, part, clearance, tolerance); });
}

}  // namespace internal

SymbolicState compute_predicates(const scene::Scene& scene) {
  internal::World world = internal::build_world(scene);
  const int n = static_cast<int>(world.objects.size());

  std::vector<std::vector<int>> grasp_blockers(n);
  for (int o = 0; o < n; ++o) grasp_blockers[o] = internal::grasp_blockers(world, o);
  for (int o = 0; o < n; ++o) world.grasps[o].blockers = std::move(grasp_blockers[o]);

  SymbolicState state;
  state.pushes.resize(n);
  for (int o = 0; o < n; ++o) {
    for (int k = 0; k < kPushDirections; ++k)
      state.pushes[o][k] = internal::compute_push(world, o, k);
  }
  for (int a = 0; a < n; ++a) {
    for (const int b : world.supports[a]) state.on.emplace_back(a, b);
  }
  state.objects = std::move(world.objects);
  state.grasps = std::move(world.grasps);
  return state;
}

}  // namespace tabula::predicates
