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
// The search for s relies on each gripper part's obstruction holding on one interval of
// lengths (a distance between a fixed convex solid and a translated one is convex in s).
#pragma once

#include <vector>

#include "tabula/predicates/internal/world.hpp"
#include "tabula/predicates/predicates.hpp"

namespace tabula::predicates::internal {

/// What update_predicates knows of the previous state, for aside_pushes to keep the pushes aside
/// that nothing they depend on changed.
struct AsideReuse {
  /// The previous state (grasp candidates with blockers, pushes aside), in its own indices.
  const SymbolicState* previous = nullptr;
  /// Per object of this world: its index in the previous state when it, its stack partners and
  /// its grasp candidates are unchanged; −1 otherwise.
  std::vector<int> old_of;
  /// Per previous object: its index in this world when it and its grasp candidates are
  /// unchanged; −1 otherwise.
  std::vector<int> kept_as;
  /// Everything that changed, as it was and as it is: the bounds of each changed object's solid
  /// and of the open gripper at each of its graspable candidates, and those of the candidates'
  /// grippers of an unchanged object whose candidates differ.
  std::vector<Aabb> changed;
};

/// Every push that makes room in `world`, whose grasp blockers are known (world.grasps[i] and
/// world.more_grasps[i][g] have their blockers), ascending by (object, direction, neighbour,
/// candidate), and SymbolicState::aside_tested_up_to. Deterministic; it reads only the world
/// (and, with `reuse`, the previous state), so compute_predicates and update_predicates give
/// the same lists.
///
/// With `reuse`, the pushes aside of o along k are the previous ones (neighbours renumbered)
/// when o is kept (old_of), blocks the same candidates of kept objects as before, and nothing
/// in `changed` is one that the push's probe may consult up to the candidate it last tested
/// (PushProbe::may_consult): the least length freeing each candidate depends on o and that
/// candidate only, and every other query that decided them has the same operands.
/// `searched`, when given, counts the (object, direction) pairs searched again, and `kept` the
/// pushes aside taken from the previous state.
struct AsidePushes {
  std::vector<AsidePush> pushes;
  std::vector<PerDirection<int>> tested_up_to;
};
AsidePushes aside_pushes(const World& world, const AsideReuse* reuse = nullptr,
                         int* searched = nullptr, int* kept = nullptr);

}  // namespace tabula::predicates::internal
