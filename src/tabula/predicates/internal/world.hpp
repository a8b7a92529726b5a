// Internal to tabula::predicates: the scene's geometry precomputed once (models, bounds, stack
// relations, grasps and the open gripper at every grasp pose), and the queries on it that the
// grasp and push computations share.
#pragma once

#include <memory>
#include <vector>

#include "tabula/geometry/spatial_grid.hpp"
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

/// An object's reference boxes, per closing axis: index p along d(2p + 1) and d(2p + 2) (0: d1
/// and d2, 1: d3 and d4, then the other pairs of opposite directions).
struct GripperShapes {
  std::vector<ReferenceBox> finger;
  std::vector<ReferenceBox> closed_palm;
};

struct World {
  const scene::Scene* scene = nullptr;
  ActionModel actions = ActionModel::paper();
  std::vector<ObjectModel> objects;
  std::vector<Aabb> bounds;                 ///< of each object's solid
  std::vector<std::vector<int>> supports;   ///< supports[a]: every b with on(a, b), ascending
  std::vector<std::vector<int>> loads;      ///< loads[b]: every a with on(a, b), ascending
  std::vector<GraspOption> grasps;          ///< without blockers until grasp_blockers() ran
  std::vector<GripperBody> grasp_grippers;  ///< the open gripper at each grasp pose
  std::vector<GripperShapes> gripper_shapes;
  /// Each object's grasp candidates after grasps[i] (empty with one grasp pose), without
  /// blockers until computed, and the open gripper at each. Not in reach_bounds: only grasp
  /// queries of their own object consult them (pushes keep to the paper's grasps).
  std::vector<std::vector<GraspOption>> more_grasps;
  std::vector<std::vector<GripperBody>> more_grasp_grippers;
  /// bounds[i], merged with grasp_grippers[i].bounds when i is graspable: everything of i that
  /// another object's grasp or push tests against.
  std::vector<Aabb> reach_bounds;
  /// reach_bounds[i] in x-y under id i: the broadphase of every query (through near()).
  geometry::SpatialGrid grid;

  const scene::PlanningParameters& planning() const { return scene->planning; }
  SolidRef body(int i) const { return {&objects[i].solid, bounds[i]}; }
  /// Every object whose reach_bounds come within `margin` (≥ 0, metres) of `box` in x and in y,
  /// ascending: it includes every object whose reach_bounds are nearer than `margin` to `box` in
  /// 3D (the grid is queried with a slack far above rounding, so the set errs only on the
  /// inclusive side; a NaN bound counts as near). It only ever narrows a loop over all objects:
  /// every object it leaves out is one the bounds tests (bounds.hpp) already answer "no" for,
  /// so loops over it compute the same facts, in the same order, as loops over all indices.
  std::vector<int> near(const Aabb& box, double margin) const;
  /// Objects stacked directly with o (on o, or under o), ascending.
  std::vector<int> stack_partners(int o) const;
};

/// Push directions d(2·axis + 1) and d(2·axis + 2) (d1, d2 | d3, d4 | …) share closing axis `axis`.
inline constexpr int kDirectionsPerAxis = 2;
/// Which of the object's two axes (0: d1, 1: d3) the closing axis of a gripper at X_WG is along.
int closing_axis_index(const ObjectModel& object, const geometry::Pose& X_WG);

/// World with models, bounds, stack relations and grasp poses (blockers not yet computed).
/// known_models[i], when given and not null, is object i's model, already made (it must equal
/// make_object_model(scene.objects[i])).
World build_world(const scene::Scene& scene, const ActionModel& actions,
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
/// The same for a grasp candidate of o with its open gripper.
std::vector<int> grasp_blockers_at(const World& world, int o, const GraspOption& grasp,
                                   const GripperBody& gripper);
bool blocks_grasp_at(const World& world, int o, const GraspOption& grasp,
                     const GripperBody& gripper, int b);

/// The push of object o along its direction index k (0..K−1); with
/// ActionModel::graspable_pulls and pull_direction(world, o, k), the pull of the same rule
/// instead where it is offered and meets fewer objects than the push.
PushOption compute_push(const World& world, int o, int k);

/// Per push direction of o, its component towards the robot base at p_WB: d · (base − o's
/// footprint centroid), horizontal, in metres (not normalised); and that vector's length.
struct TowardsBase {
  std::vector<double> along;  ///< one per o.push_directions_W
  double distance = 0;        ///< |base − centroid|, horizontal
};
TowardsBase towards_base_components(const ObjectModel& object, const geometry::Vec3& p_WB);

/// The index of o's push direction that points most towards the robot base at p_WB (the first
/// of equals), or −1 when none has a positive component towards it.
int towards_base(const ObjectModel& object, const geometry::Vec3& p_WB);

/// Whether a drag of o along d (unit, frame W) from its top would tip o over its leading bottom
/// edge (height > ActionModel::pull_height_ratio × the footprint's extent along d) into a pose
/// no grasp fits: both extents of the footprint it would lie on (o's height along d, o's extent
/// across d) wider than max_grasp_width. Such pulls are not offered.
bool pull_tips_into_ungraspable(const World& world, const ObjectModel& object,
                                const geometry::Vec3& d);

/// Whether o's push along k may be a pull until graspable (ActionModel::graspable_pulls): on,
/// o in no on fact, and k is towards_base. Such a push is always scanned again by
/// update_predicates (which of the two it is depends on both scans).
bool pull_direction(const World& world, int o, int k);

/// One push of o along k probed at lengths of its scan grid (push.hpp), for pushes that make
/// room (room_push.cpp): the same grid, swept solids, blocker test and d_min as compute_push.
class PushProbe {
 public:
  /// With `pull`, the pull of o along k instead (push.hpp, pull_start_pose): the closed gripper
  /// on o's top drags it; the same grid, sweeps and tests.
  PushProbe(const World& world, int o, int k, bool pull = false);
  ~PushProbe();
  PushProbe(const PushProbe&) = delete;
  PushProbe& operator=(const PushProbe&) = delete;
  /// Candidate lengths (empty when o alone rules the push out: beyond max_push or the table).
  int size() const;
  double length(int j) const;
  /// The least candidate j at which o translated by length(j)·d blocks no part of `gripper`
  /// (blocks_part, grasp_clearance), given that it blocks it untranslated; size() if none.
  int first_clear_of(const GripperBody& gripper);
  /// o translated by length(j)·d (valid while the probe lives).
  SolidRef moved(int j);
  /// Whether a solid inside `box` can enter meets_anything(j) or push_at(j): it comes, along
  /// every axis, within the farthest distance their tests look of o or the closed gripper swept
  /// over [0, length(j)]. False means those answers do not depend on it.
  bool sweep_may_reach(const Aabb& box, int j) const;
  /// Whether a gripper inside `box` can be blocked by moved(j) (blocks_part: within the grasp
  /// clearance, or a negative contact tolerance, along every axis).
  bool moved_may_reach(const Aabb& box, int j) const;
  /// Whether o's or the gripper's sweep over [0, length(j)] meets an object (o's stack partners
  /// aside).
  bool meets_anything(int j);
  /// The objects o's or the gripper's sweep over [0, length(j)] meets (o's stack partners aside),
  /// ascending: the blockers a push of length(j) would have.
  std::vector<int> met_at(int j);
  /// The push of length(j): offered, with its blockers (met_at(j)), and d_min and cost as
  /// compute_push measures them (the blockers ignored).
  PushOption push_at(int j);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// An object that changed, as one world sees it: as it was (in the previous world: gone, or
/// before it moved) or as it is (in this one: new, or after it moved). Its index in that world,
/// its solid, and the open gripper at its grasp pose (null when it is not graspable).
struct ChangedObject {
  SolidRef body;
  const GripperBody* grasp = nullptr;
  int index = -1;
  bool as_it_was = false;
};

enum class PushReuse {
  Keep,              ///< the push is the same (up to renumbered or removed blockers)
  MeasureClearance,  ///< the same but for d_min and the cost, measured again
  Rescan,            ///< to be computed again (compute_push)
};
struct ReusedPush {
  PushReuse how = PushReuse::Keep;
  PushOption push;  ///< when not Rescan: the push in this world
};

/// The push of o along k after some objects changed, from `before` (the push in the previous
/// world, whose objects are this world's new_index[b], −1 for a changed or gone one), when it can
/// be told without scanning again; o and its stack partners are unchanged. A neighbour enters
/// the scan only as an obstruction of a candidate's clear-test, as a blocker at the length
/// found, and through d_min. So when no changed object obstructs any candidate up to the one
/// found (checked on the union of those candidates' solids, by bounds and then exactly), the
/// scan takes the same path to the same length; a changed object met there enters or leaves the
/// blockers, and one nearer than safe_distance to the gripper's sweep has d_min measured again.
ReusedPush reuse_push(const World& world, int o, int k, const PushOption& before,
                      const std::vector<int>& new_index, const std::vector<ChangedObject>& changed);

/// An object's reference gripper boxes, and its open gripper at its grasp pose (the same solids
/// for build_world and for update_predicates' objects as they were).
/// Appends o's tilted grasp candidates (grasp.hpp, tilted_pose; when world.actions has
/// tilted_grasps) to more_grasps[o] and more_grasp_grippers[o], after the vertical ones: each
/// vertical candidate (the paper's, then more_grasps[o]) at each of kTiltAngles, unless a
/// gripper part at the tilted pose comes below the table top + contact_tolerance or meets one
/// of o's supports (beyond contact_tolerance). Needs world.supports.
void add_tilted_grasps(World& world, int o);
GripperShapes gripper_shapes_of(const ObjectModel& object, const scene::GripperParameters& gripper);
GripperBody open_gripper_of(const ObjectModel& object, const GraspOption& grasp,
                            const GripperShapes& shapes, const scene::GripperParameters& gripper);

}  // namespace tabula::predicates::internal
