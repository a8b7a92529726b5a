// tabula::predicates — the grasp pose of an object (the paper's top grasp). Frame W, metres.
//
// From above (G z = −W z, see gripper.hpp), fingertip-plane centre over the footprint's area
// centroid, fingertips grasp_fingertip_depth() below the object's top, the closing axis G x along
// whichever of the two push axes (d1, d3) has the narrower footprint extent (d1 on a tie). When
// that extent is wider than max_grasp_width() the other axis is tried; if neither fits, the
// object is ungraspable (the pose is still the narrow one, for drawing).
#pragma once

#include <array>
#include <numbers>
#include <optional>
#include <vector>

#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/parameters.hpp"

namespace tabula::predicates {

/// The widest object that fits between the open fingers: opening − 2·width_margin.
double max_grasp_width(const scene::GripperParameters& gripper);

/// How far below the object's top the fingertips go: min(grasp_depth, height/2).
double grasp_fingertip_depth(const ObjectModel& object, const scene::PlanningParameters& planning);

/// Offsets of the grasp candidates along the fingers' depth axis (G y) from the centroid, as
/// fractions of the object's extent along that axis: a quarter and a third either way (an
/// offset grasp reaches past a neighbour that blocks the centre; beyond a third the fingers
/// would hold a thin rim). Offered only where the fingers, finger_depth deep, stay on the
/// object: |offset| + finger_depth/2 ≤ the extent on that side.
inline constexpr std::array<double, 4> kGraspOffsetFractions = {0.25, -0.25, 1.0 / 3, -1.0 / 3};

/// The grasp pose, the width across the fingers, and whether (or why not) it fits; no blockers.
GraspOption grasp_of(const ObjectModel& object, const scene::GripperParameters& gripper,
                     const scene::PlanningParameters& planning);

/// Every grasp candidate of the object under `actions` (action_model.hpp), no blockers:
/// [0] = grasp_of (the paper's). With several grasp poses and a graspable object, then the
/// offsets of kGraspOffsetFractions across the same axis, then across the other principal axis
/// (when its width fits too) at the centroid and the offsets. All from above, fingertips at the
/// same depth as [0]'s. The tilted candidates (ActionModel::tilted_grasps) need the table and the
/// object's supports: compute_predicates adds them after these (predicates.cpp).
std::vector<GraspOption> grasp_candidates_of(const ObjectModel& object,
                                             const scene::GripperParameters& gripper,
                                             const scene::PlanningParameters& planning,
                                             const ActionModel& actions);

/// Pitch angles (radians) of the tilted grasp candidates, in the order they are offered: 22.5°
/// and 45° (an eighth and a quarter turn of the wrist's reach; the arm's last links lean
/// towards the base instead of standing vertical over the object, which reaches farther out).
inline constexpr std::array<double, 2> kTiltAngles = {std::numbers::pi / 8, std::numbers::pi / 4};
/// A vertical candidate is tilted only when the horizontal direction from the robot base to it is
/// within 30° of perpendicular to its closing axis (|G x · u| ≤ sin 30°): the rotation about
/// G x then points the approach (G z) roughly away from the base, the arm leaning over from its
/// side; across the other axis the tilt would swing the hand sideways.
inline constexpr double kTiltMaxClosingAxisCosine = 0.5;

/// The vertical grasp pose X_WG pitched by `angle` (radians, > 0) about its closing axis G x
/// (which stays horizontal), so that the approach G z leans away from the base at p_WB (the
/// gripper comes from the base's side); the fingertip-plane centre stays where it is. nullopt
/// when the base direction is not within the tolerance of perpendicular to G x (or the base is
/// right above the point).
std::optional<geometry::Pose> tilted_pose(const geometry::Pose& X_WG, const geometry::Vec3& p_WB,
                                          double angle);

}  // namespace tabula::predicates
