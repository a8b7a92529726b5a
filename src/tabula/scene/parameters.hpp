// tabula::scene — the named parameters of the gripper and of the geometric predicates, with the
// paper's (and the original implementation's) defaults. A scene file's "gripper" and "planning"
// objects override them field by field. Lengths in metres.
#pragma once

#include <string>

namespace tabula::scene {

/// The parallel-jaw gripper, Π-shaped. Gripper frame G: x = finger-closing axis, y = finger
/// depth, z = approach (towards the fingertips); origin at the centre of the fingertip plane.
struct GripperParameters {
  std::string preset = "default";
  double opening = 0.10;          ///< inner distance between open fingers ("original": 0.07)
  double closed_opening = 0.03;   ///< inner distance when closed (empty)
  double finger_width = 0.03;     ///< along x
  double finger_depth = 0.06;     ///< along y
  double finger_length = 0.045;   ///< along z: the closing region, from the fingertips up
  double palm_height = 0.055;     ///< palm from z = −(finger_length + palm_height) to −finger_length
  double width_margin = 0.005;    ///< an object fits when its width ≤ opening − 2·width_margin
};

/// "default" (opening 0.10, so the 8 cm cube fits) or "original" (opening 0.07, the paper's
/// robot). Throws std::invalid_argument for another name.
GripperParameters gripper_preset(const std::string& name);

struct PlanningParameters {
  double contact_tolerance = 0.002;   ///< overlap accepted as contact (settled physics)
  double grasp_clearance = 0.02;      ///< block_grasp when closer than this to the open gripper
  double grasp_depth = 0.0225;        ///< fingertips below the top face (at most height/2)
  double push_backoff = 0.045;        ///< gripper stands this far behind the object's face ...
  double push_gap = 0.03;             ///< ... plus this gap
  double push_tip_clearance = 0.015;  ///< fingertips at least this far above the table
  double push_below_top = 0.045;      ///< fingertips this far below the object's top, if higher
  double min_push = 0.02;             ///< shortest push considered
  double max_push = 0.6;              ///< longest push
  bool fixed_length_push = false;     ///< push by the object's extent along d instead of "until graspable"
  double cost_gain = 100.0;           ///< k in ⌈e^(k(n − d_min))⌉
  double safe_distance = 0.05;        ///< n: pushes with d_min ≥ n cost 1
};

}  // namespace tabula::scene
