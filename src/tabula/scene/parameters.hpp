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

// ---- physical ranges --------------------------------------------------------------------------
// Every length a scene file gives is checked against one of these ranges when the scene loads,
// so that nothing downstream meets a size its tolerances cannot handle: the geometry merges
// points and accepts contact to 1e-9 m (relative to a solid's extent for the hull), FCL's and
// the predicates' tolerances are 1e-9 m, the contact tolerance is millimetres.

/// The thinnest object, gripper part or push: 0.1 mm, thinner than anything a gripper handles
/// and still 10^5 times the geometry's 1e-9 m tolerances.
inline constexpr double kMinLength = 1e-4;
/// The largest object dimension (box edge, cylinder height, a convex object's vertex coordinate,
/// twice a cylinder's radius): 10 m, far beyond what a tabletop arm lifts, and where the hull's
/// relative tolerance (1e-9 of the extent) is still 1e-8 m.
inline constexpr double kMaxObjectDimension = 10.0;
/// Largest absolute world coordinate of a pose (table, objects, robot base): 1 km. Rounding
/// there (an ulp of 1000 is 1.1e-13 m) stays 10^4 times below the 1e-9 m tolerances.
inline constexpr double kMaxCoordinate = 1000.0;
/// Largest absolute roll, pitch or yaw (radians): more than a turn and a half either way, room
/// for every way of writing an orientation; larger angles only lose precision.
inline constexpr double kMaxAngle = 10.0;
/// The table's sides: from 10 cm (a shelf board) to 100 m (tens of thousands of objects laid
/// apart); the push scan (5 mm steps up to max_push) never depends on it.
inline constexpr double kMinTableSide = 0.1;
inline constexpr double kMaxTableSide = 100.0;
/// Gripper dimensions (opening, fingers, palm): at most 1 m, a large industrial gripper.
inline constexpr double kMaxGripperDimension = 1.0;
/// Distances of the predicates (clearances, back-off, gaps, safe distance): at most 1 m, the
/// reach of a tabletop arm.
inline constexpr double kMaxPlanningDistance = 1.0;
/// Overlap accepted as contact: at most 1 cm; beyond, real collisions would pass as contact.
inline constexpr double kMaxContactTolerance = 0.01;
/// The longest push: 10 m (2000 candidate lengths at the 5 mm scan step). A push is also at most
/// the table's longer side (it could not stay on the table otherwise).
inline constexpr double kMaxPushLength = 10.0;
/// cost_gain k in 1/m: from 0.001 (every push about as dear) to 10^4 (1 mm of clearance counts).
inline constexpr double kMinCostGain = 1e-3;
inline constexpr double kMaxCostGain = 1e4;
/// Largest k·n: the dearest push costs ⌈e^(k·n)⌉ ≤ e^21 ≈ 1.3e9, within the planner's action
/// costs (at most 2^31 − 1 ≈ e^21.49, planner/task.hpp), so that no cost is clipped (costs would
/// stop telling pushes apart) and every scene that loads can be planned. The paper's k·n is 5.
inline constexpr double kMaxCostExponent = 21.0;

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
