// tabula::predicates — pushes that make room (ActionModel::room_pushes; the extended domain's
// push_aside action). World frame W, metres.
//
// For an object o that is in no on fact, a push direction d of o (its K directions) and a grasp
// candidate g of another object n whose blockers hold o: the least length s of o's push scan
// grid (push.hpp: min_push, min_push + kPushScanStep, …, up to max_push and the table edge) at
// which o, translated by s·d, no longer blocks (n, g). The push is offered only when
//   - o's and the closed gripper's swept solids over [0, s] meet no object (no blockers: the
//     push's own test, PushScan in push.cpp),
//   - o at its new place blocks no grasp candidate of any object that it did not block before
//     (so that the facts stay sound after the push: it only deletes block_grasp(o, n, g)),
// and o stays on the table (the scan grid ends at its edge). d_min and cost are the paper's
// (push.cpp's least_clearance and push_cost over the same sweep), with no blocker to ignore.
// With ActionModel::pulls, o's directions with a component towards the robot base (or only the
// nearest one, the largest component, with PullDirections::Nearest) are also tried as pulls
// (push.hpp, pull_start_pose: the closed gripper on o's top drags it, so it needs no room
// behind o) for each (n, g) that no push aside along it frees: the same length rule and the
// same two conditions on its own sweeps, AsidePush::pull.
// With ActionModel::farther_room_pushes, where o at s would block a candidate it did not block,
// s is instead the least grid length from there on at which it blocks none (the conditions as
// above, the sweeps over that longer push).
// The search for s relies on each gripper part's obstruction holding on one interval of
// lengths (a distance between a fixed convex solid and a translated one is convex in s).
#pragma once

#include <vector>

#include "tabula/predicates/internal/world.hpp"
#include "tabula/predicates/predicates.hpp"

namespace tabula::predicates::internal {

/// What update_predicates knows of the previous state, for aside_pushes to keep what nothing it
/// depends on changed.
struct AsideReuse {
  /// The previous state (grasp candidates with blockers, pushes aside and their scans), in its
  /// own indices.
  const SymbolicState* previous = nullptr;
  /// Per object of this world: its index in the previous state when it and its grasp
  /// candidates are unchanged; −1 otherwise.
  std::vector<int> old_of;
  /// Per object of this world: whether its stack partners are the same unchanged objects.
  std::vector<char> same_partners;
  /// The bounds of each changed object's solid, as it was and as it is.
  std::vector<Aabb> changed_bodies;
  /// The bounds of the open gripper at each graspable candidate of a changed object, as it was
  /// and as it is, and at each candidate of an unchanged object whose candidates differ.
  std::vector<Aabb> changed_grippers;
};

/// Every push that makes room in `world`, whose grasp blockers are known (world.grasps[i] and
/// world.more_grasps[i][g] have their blockers), ascending by (object, direction, neighbour,
/// candidate), and the scans that found them (SymbolicState::aside_scans). Deterministic; it
/// reads only the world (and, with `reuse`, the previous state), so compute_predicates and
/// update_predicates give the same lists.
///
/// With `reuse`, for an object o whose candidates and stack partners are kept (old_of,
/// same_partners):
///   - the least length freeing a candidate of a kept neighbour is the previous scan's (it
///     depends on o and that candidate's gripper only);
///   - the answer at a length j that the previous search tested (offered, with its push, or
///     not) is kept when no changed object's solid may reach the sweep over [0, length(j)] and
///     no changed gripper may reach o moved to length(j) (PushProbe::sweep_may_reach,
///     moved_may_reach): then every query that decided it has the same operands.
/// `statistics`, when given, gets the aside_* counts.
struct AsidePushes {
  std::vector<AsidePush> pushes;
  std::vector<AsideScan> scans;
};
AsidePushes aside_pushes(const World& world, const AsideReuse* reuse = nullptr,
                         UpdateStatistics* statistics = nullptr);

}  // namespace tabula::predicates::internal
