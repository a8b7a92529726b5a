// tabula::predicates — the parallel-jaw gripper as convex solids.
//
// Frame G (see geometry/pose.hpp): x = finger-closing axis, y = finger depth, z = approach
// (towards the fingertips); origin at the centre of the fingertip plane. The gripper is Π-shaped:
// two fingers finger_width (x) × finger_depth (y) × finger_length (z), their inner faces at
// x = ±opening/2 and their tips at z = 0, and a palm spanning the outer width
// (opening + 2·finger_width) × finger_depth, from z = −(finger_length + palm_height) to
// z = −finger_length. All lengths in metres, from scene::GripperParameters.
#pragma once

#include <array>

#include "tabula/geometry/convex_solid.hpp"
#include "tabula/geometry/pose.hpp"
#include "tabula/scene/parameters.hpp"

namespace tabula::predicates {

inline constexpr int kGripperParts = 3;
/// Finger at −x, finger at +x, palm; each in the world frame.
using GripperSolids = std::array<geometry::ConvexSolid, kGripperParts>;

/// One part of the gripper: a box of this size (along its axes) centred at X_WP.
struct GripperPart {
  geometry::Vec3 size = geometry::Vec3::Zero();
  geometry::Pose X_WP = geometry::Pose::Identity();
};
using GripperParts = std::array<GripperPart, kGripperParts>;

/// The gripper's parts at pose X_WG with the given inner distance between the fingers (use
/// gripper.opening for the open gripper, gripper.closed_opening for the closed one).
GripperParts gripper_parts(const scene::GripperParameters& gripper, const geometry::Pose& X_WG,
                           double opening);
GripperSolids gripper_solids(const scene::GripperParameters& gripper, const geometry::Pose& X_WG,
                             double opening);
/// The solids of the parts (parts[0] and parts[1] must be the two fingers, as gripper_parts gives).
GripperSolids solids_of(const GripperParts& parts);

/// Every part translated by v_W / swept by v_W (see geometry::ConvexSolid::swept).
GripperSolids translated(const GripperSolids& parts, const geometry::Vec3& v_W);
GripperSolids swept(const GripperSolids& parts, const geometry::Vec3& v_W);

/// The pose of a gripper pointing down (G z = −W z) with its fingertip-plane centre at p_WG and
/// its closing axis G x along closing_axis_W (horizontal, not necessarily unit; its z is ignored).
/// Then G y = G z × G x.
geometry::Pose pointing_down_pose(const geometry::Vec3& p_WG, const geometry::Vec3& closing_axis_W);

}  // namespace tabula::predicates
