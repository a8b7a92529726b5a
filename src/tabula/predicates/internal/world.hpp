// Internal to tabula::predicates: the scene's geometry precomputed once (models, bounds, stack
// relations, grasps and the open gripper at every grasp pose), and the queries on it that the
// grasp and push computations share.
#pragma once

#include <optional>
#include <vector>

#include "tabula/predicates/gripper.hpp"
#include "tabula/predicates/internal/bounds.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::predicates::internal {

/// A solid and its bounds, not owned (what the queries take: copying a solid copies its hull).
struct SolidRef {
  const geometry::ConvexSolid* solid = nullptr;
  Aabb bounds;
};

/// A solid with its bounds.
struct Body {
  geometry::ConvexSolid solid;
  Aabb bounds;

  static Body of(geometry::ConvexSolid solid_W) {
    Aabb bounds = Aabb::of(solid_W);
    return {std::move(solid_W), bounds};
  }
  operator SolidRef() const { return {&solid, bounds}; }  // NOLINT: a view of it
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
};

/// A box built once and moved where needed: the gripper's boxes at one orientation differ only by
/// where they are (a box turned 180° about one of its axes is the same box), so every gripper
/// pose of an object — grasp, four pushes — reuses a few hulls.
struct ReferenceBox {
  geometry::ConvexSolid solid;
  geometry::Vec3 centre_W = geometry::Vec3::Zero();

  static ReferenceBox of(const GripperPart& part) {
    return {geometry::make_box(part.size, part.X_WP), part.X_WP.translation()};
  }
  geometry::ConvexSolid at(const GripperPart& part) const {
    return solid.translated(part.X_WP.translation() - centre_W);
  }
};

/// An object's reference boxes, per closing axis: index 0 along d1 (and d2), 1 along d3 (and d4).
struct GripperShapes {
  std::array<ReferenceBox, 2> finger;
  std::array<ReferenceBox, 2> closed_palm;
};

struct World {
  const scene::Scene* scene = nullptr;
  std::vector<ObjectModel> objects;
  std::vector<Aabb> bounds;                 ///< of each object's solid
  std::vector<std::vector<int>> supports;   ///< supports[a]: every b with on(a, b), ascending
  std::vector<std::vector<int>> loads;      ///< loads[b]: every a with on(a, b), ascending
  std::vector<GraspOption> grasps;          ///< without blockers until grasp_blockers() ran
  std::vector<GripperBody> grasp_grippers;  ///< the open gripper at each grasp pose
  std::vector<GripperShapes> gripper_shapes;

  const scene::PlanningParameters& planning() const { return scene->planning; }
  SolidRef body(int i) const { return {&objects[i].solid, bounds[i]}; }
  /// Objects stacked directly with o (on o, or under o), ascending.
  std::vector<int> stack_partners(int o) const;
};

/// Push directions d(2·axis + 1) and d(2·axis + 2) (d1, d2 | d3, d4) share closing axis `axis`.
inline constexpr int kDirectionsPerAxis = 2;
/// Which of the object's two axes (0: d1, 1: d3) the closing axis of a gripper at X_WG is along.
int closing_axis_index(const ObjectModel& object, const geometry::Pose& X_WG);

/// World with models, bounds, stack relations and grasp poses (blockers not yet computed).
/// known_models[i], when given and not null, is object i's model, already made (it must equal
/// make_object_model(scene.objects[i])).
World build_world(const scene::Scene& scene,
                  const std::vector<const ObjectModel*>& known_models = {});

/// "Meets": penetration deeper than tolerance.
bool meets(const SolidRef& a, const SolidRef& b, double tolerance);
/// a blocks one part of a gripper: closer than clearance, or meeting it.
bool blocks_part(const SolidRef& a, const SolidRef& part, double clearance, double tolerance);
/// a blocks a gripper: blocks one of its parts.
bool blocks_gripper(const SolidRef& a, const GripperBody& gripper, double clearance,
                    double tolerance);

/// block_grasp(b, o) for every b, ascending (empty when o is not graspable).
std::vector<int> grasp_blockers(const World& world, int o);
/// block_grasp(b, o) for one b ≠ o, o graspable.
bool blocks_grasp(const World& world, int o, int b);

/// The push of object o along its direction index k (0..3).
PushOption compute_push(const World& world, int o, int k);

/// Where the push scan of o along k, whose result was `push`, consulted its neighbours: the
/// bounds of o's sweep, of its open gripper's sweep (at the grasp pose, when o is graspable) and
/// of the pushing gripper's sweep, each up to the length found (or the last candidate when none
/// was). An object b enters the scan only through bounds tests against these, so b cannot
/// change the push if
///   - b's bounds stay farther than the contact tolerance from object_sweep and gripper_sweep
///     (blockers), and farther than grasp_clearance from grasp_sweep (o's grasp at its new place);
///   - b's open gripper at its grasp pose, when b is graspable, stays farther than
///     grasp_clearance from object_sweep (o clear of b's grasp);
/// nor d_min if b's bounds stay farther than safe_distance from gripper_sweep. Nothing (no
/// region) when o alone decided the push, before any neighbour was consulted.
struct PushRegion {
  Aabb object_sweep;
  std::optional<Aabb> grasp_sweep;
  Aabb gripper_sweep;
};
std::optional<PushRegion> push_region(const World& world, int o, int k, const PushOption& push);

/// d_min of an offered push of o along k with the given length and blockers (as compute_push
/// finds it).
double push_clearance(const World& world, int o, int k, const PushOption& push);

}  // namespace tabula::predicates::internal
