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
  const double cost = std::ceil(std::exp(parameters.cost_gain * (parameters.safe_distance - clearance)));
  return static_cast<Cost>(std::min(cost, kMaxPushCost));
}

namespace internal {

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
    world.grasps.push_back(grasp_of(world.objects[o], scene.gripper, scene.planning));
    world.grasp_grippers.push_back(GripperBody::of(
        gripper_solids(scene.gripper, world.grasps.back().X_WG, scene.gripper.opening)));
  }
  return world;
}

bool meets(const Body& a, const Body& b, double tolerance) {
  if (!may_penetrate(a.bounds, b.bounds, tolerance)) return false;
  return geometry::penetration_depth(a.solid, b.solid) > tolerance;
}

bool meets(const Body& a, const GripperBody& gripper, double tolerance) {
  if (!may_penetrate(a.bounds, gripper.bounds, tolerance)) return false;
  return std::any_of(gripper.parts.begin(), gripper.parts.end(),
                     [&](const Body& part) { return meets(a, part, tolerance); });
}

bool blocks_gripper(const Body& a, const GripperBody& gripper, double clearance, double tolerance) {
  for (const Body& part : gripper.parts) {
    if (clearance > 0) {
      // Meeting a part implies distance 0 < clearance, so the distance alone decides.
      if (lower_bound_distance(a.bounds, part.bounds) < clearance &&
          geometry::distance(a.solid, part.solid) < clearance) {
        return true;
      }
    } else if (meets(a, part, tolerance)) {
      return true;
    }
  }
  return false;
}

double distance_to(const Body& a, const GripperBody& gripper) {
  double best = std::numeric_limits<double>::infinity();
  for (const Body& part : gripper.parts) best = std::min(best, geometry::distance(a.solid, part.solid));
  return best;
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
    for (int k = 0; k < kPushDirections; ++k) state.pushes[o][k] = internal::compute_push(world, o, k);
  }
  for (int a = 0; a < n; ++a) {
    for (const int b : world.supports[a]) state.on.emplace_back(a, b);
  }
  state.objects = std::move(world.objects);
  state.grasps = std::move(world.grasps);
  return state;
}

}  // namespace tabula::predicates
