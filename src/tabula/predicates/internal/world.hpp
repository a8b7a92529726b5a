// Internal to tabula::predicates: the scene's geometry precomputed once (models, bounds, stack
// relations, grasps and the open gripper at every grasp pose), and the queries on it that the
// grasp and push computations share.
#pragma once

#include <vector>

#include "tabula/predicates/gripper.hpp"
#include "tabula/predicates/internal/bounds.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::predicates::internal {

/// A solid with its bounds.
struct Body {
  geometry::ConvexSolid solid;
  Aabb bounds;

  static Body of(geometry::ConvexSolid solid_W) {
    Aabb bounds = Aabb::of(solid_W);
    return {std::move(solid_W), bounds};
  }
};

/// The gripper's parts with their bounds.
struct GripperBody {
  std::array<Body, kGripperParts> parts;
  Aabb bounds;  ///< of all parts

  static GripperBody of(const GripperSolids& solids) {
    GripperBody body;
    for (int i = 0; i < kGripperParts; ++i) body.parts[i] = Body::of(solids[i]);
    body.bounds = body.parts[0].bounds;
    for (const Body& part : body.parts) body.bounds = body.bounds.merged(part.bounds);
    return body;
  }
  GripperBody translated(const geometry::Vec3& v_W) const {
    GripperBody body;
    for (int i = 0; i < kGripperParts; ++i) {
      body.parts[i] = {parts[i].solid.translated(v_W), parts[i].bounds.translated(v_W)};
    }
    body.bounds = bounds.translated(v_W);
    return body;
  }
  GripperBody swept(const geometry::Vec3& v_W) const {
    GripperBody body;
    for (int i = 0; i < kGripperParts; ++i) {
      body.parts[i] = {parts[i].solid.swept(v_W), parts[i].bounds.swept(v_W)};
    }
    body.bounds = bounds.swept(v_W);
    return body;
  }
};

struct World {
  const scene::Scene* scene = nullptr;
  std::vector<ObjectModel> objects;
  std::vector<Aabb> bounds;                 ///< of each object's solid
  std::vector<std::vector<int>> supports;   ///< supports[a]: every b with on(a, b), ascending
  std::vector<std::vector<int>> loads;      ///< loads[b]: every a with on(a, b), ascending
  std::vector<GraspOption> grasps;          ///< without blockers until grasp_blockers() ran
  std::vector<GripperBody> grasp_grippers;  ///< the open gripper at each grasp pose

  const scene::PlanningParameters& planning() const { return scene->planning; }
  Body body(int i) const { return {objects[i].solid, bounds[i]}; }
  /// Objects stacked directly with o (on o, or under o), ascending.
  std::vector<int> stack_partners(int o) const;
};

/// World with models, bounds, stack relations and grasp poses (blockers not yet computed).
World build_world(const scene::Scene& scene);

/// "Meets": penetration deeper than tolerance.
bool meets(const Body& a, const Body& b, double tolerance);
bool meets(const Body& a, const GripperBody& gripper, double tolerance);
/// a blocks a gripper: closer than clearance to any part, or meeting one.
bool blocks_gripper(const Body& a, const GripperBody& gripper, double clearance, double tolerance);
/// Least distance from a to any part of the gripper (exact, no bounds cut-off).
double distance_to(const Body& a, const GripperBody& gripper);

/// block_grasp(b, o) for every b, ascending (empty when o is not graspable).
std::vector<int> grasp_blockers(const World& world, int o);

/// The push of object o along its direction index k (0..3).
PushOption compute_push(const World& world, int o, int k);

}  // namespace tabula::predicates::internal
