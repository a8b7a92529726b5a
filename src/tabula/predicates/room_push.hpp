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
// With ActionModel::pulls, o's direction nearest to the robot base (the largest component
// towards it, > 0) is also tried as a pull (push.hpp, pull_start_pose: the closed gripper on
// o's top drags it, so it needs no room behind o) for each (n, g) that no push aside along it
// frees: the same length rule and the same two conditions on its own sweeps, AsidePush::pull.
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

/// Every push that makes room in `world`, whose grasp blockers are known (world.grasps[i] and
/// world.more_grasps[i][g] have their blockers), ascending by (object, direction, neighbour,
/// candidate). Deterministic; it reads only the world, so compute_predicates and
/// update_predicates give the same list.
std::vector<AsidePush> aside_pushes(const World& world);

}  // namespace tabula::predicates::internal
