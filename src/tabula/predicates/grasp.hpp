// tabula::predicates — the grasp pose of an object (the paper's top grasp). Frame W, metres.
//
// From above (G z = −W z, see gripper.hpp), fingertip-plane centre over the footprint's area
// centroid, fingertips grasp_fingertip_depth() below the object's top, the closing axis G x along
// whichever of the two push axes (d1, d3) has the narrower footprint extent (d1 on a tie). When
// that extent is wider than max_grasp_width() the other axis is tried; if neither fits, the
// object is ungraspable (the pose is still the narrow one, for drawing).
#pragma once

#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/parameters.hpp"

namespace tabula::predicates {

/// The widest object that fits between the open fingers: opening − 2·width_margin.
double max_grasp_width(const scene::GripperParameters& gripper);

/// How far below the object's top the fingertips go: min(grasp_depth, height/2).
double grasp_fingertip_depth(const ObjectModel& object, const scene::PlanningParameters& planning);

/// The grasp pose, the width across the fingers, and whether (or why not) it fits; no blockers.
GraspOption grasp_of(const ObjectModel& object, const scene::GripperParameters& gripper,
                     const scene::PlanningParameters& planning);

}  // namespace tabula::predicates
