// tabula::sim — which object of the world an action given by its geometry acts on
// (ActionCommand::by_geometry: the loop on perceived objects, whose ids and shapes are the
// camera's, not the world's). Frame W, metres.
//
// A grasp takes the object whose footprint holds the grasp point (the fingertip-plane centre,
// X_WG_grasp's origin) in x-y and whose height range holds it within kGraspReach_m (the
// uppermost such object when several do: a stack's top); else the object whose footprint
// comes nearest the point in x-y, within kGraspReach_m, and whose height range holds it. No
// such object: nothing is taken (-1).
// A push: the closed gripper (a box: closed_opening + 2·finger_width along G x, finger_depth
// along G y, finger_length from the fingertips up; the fingers of predicates/gripper.hpp closed)
// moves from X_WG_push_start along push_direction_W by push_travel; the object it meets first
// (penetration beyond the scene's contact tolerance) is pushed, by the travel left after
// contact.
#pragma once

#include "tabula/scene/scene.hpp"
#include "tabula/sim/executor.hpp"

namespace tabula::sim {

/// How far from the grasp point an object may be and still be taken (m): the closing fingers
/// sweep the space between them, a few centimetres either side of the perceived centre.
inline constexpr double kGraspReach_m = 0.02;

/// The index of the object a grasp at X_WG_grasp takes, or -1.
int grasp_target(const scene::Scene& world, const geometry::Pose& X_WG_grasp);

struct PushContact {
  int object = -1;        ///< the object the gripper meets first; -1: none
  double before_m = 0;    ///< how far the gripper travels before it touches it
};

/// The object a push (action.X_WG_push_start, push_direction_W, push_travel) meets first.
PushContact push_contact(const scene::Scene& world, const ActionCommand& action);

}  // namespace tabula::sim
