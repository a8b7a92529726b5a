// tabula::sim — executing an action on a world and observing the world again. The closed loop
// (clearing/clearing_loop.hpp) talks to a simulation or a real robot only through Executor.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tabula/geometry/pose.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::sim {

enum class ActionKind { Grasp, Push };

/// What a waypoint of an action is for (a physical executor moves between phases differently:
/// fast in free space, slowly in contact).
enum class Phase {
  Approach,  ///< free space, towards the object (grasp approach, above the push start)
  Contact,   ///< moving in contact or about to be: down to the grasp or push start, the push line
  Close,     ///< the fingers close here (the grasp pose)
  Lift,      ///< away from the table (grasp lift, above the push end)
};
const char* to_string(Phase phase);

/// One pose of the gripper (frame G of predicates/gripper.hpp) along an action.
struct ToolWaypoint {
  std::string label;  ///< "approach", "grasp", "lift", "above start", "push 0.030", ...
  geometry::Pose X_WG = geometry::Pose::Identity();
  Phase phase = Phase::Approach;
};

/// What the planner decided, in world terms (frame W, metres).
struct ActionCommand {
  ActionKind kind = ActionKind::Grasp;
  std::string object_id;
  geometry::Vec3 push_direction_W = geometry::Vec3::Zero();  ///< unit, horizontal (push)
  double push_length = 0;                                    ///< m (push)
  /// The grasp candidate used (0-based; 0 with the paper's model) and its pose (grasp).
  int grasp_candidate = 0;
  geometry::Pose X_WG_grasp = geometry::Pose::Identity();
  /// The arm's joint path through the action's waypoints (what a controller is sent).
  std::vector<Eigen::VectorXd> joint_waypoints;
  // ---- for a physical executor (each may be left empty; the executor derives it then) ----
  /// The tool poses of the action, in order, with labels and phases. Empty: from the joint
  /// waypoints through forward kinematics, or without those from the action's geometry.
  std::vector<ToolWaypoint> tool_waypoints;
  /// The inner distance between the open fingers before a grasp (m); 0: the scene's
  /// gripper.opening.
  double gripper_opening = 0;
  // ---- acting on geometry (the loop on perceived objects, whose ids the world does not know) ----
  /// false (the ground-truth loop): object_id names the world's object, which the executor acts
  /// on. true: the executor acts on whatever is at the action's gripper poses (action_target.hpp:
  /// a grasp takes the object at X_WG_grasp; a push moves the first object the closed gripper
  /// meets on its way from X_WG_push_start along push_direction_W over push_travel, by what is
  /// left of the travel after contact), and object_id is only a label for messages.
  bool by_geometry = false;
  geometry::Pose X_WG_push_start = geometry::Pose::Identity();  ///< the gripper at the push start
  double push_travel = 0;  ///< m the gripper moves along the push (push_length + the gap)
  /// A pull (a push that makes room as a drag, predicates::AsidePush::pull): the closed gripper
  /// pressed onto the object's top at X_WG_push_start moves it along push_direction_W by
  /// push_length. By geometry, the object under the gripper is pulled. The MuJoCo executor
  /// presses the fingers on the top with a bounded force (PhysicsParameters::pull_press_weights)
  /// and drags; an object that does not follow is reported Unmoved (the loop replans).
  bool pull = false;
};

/// What an action did to one object.
enum class ObjectResult {
  Removed,      ///< in the bin (a grasp that worked), gone from the table
  Moved,        ///< on the table, somewhere else (a push, or a neighbour pushed along)
  Dropped,      ///< was lifted, but fell back onto the table or a neighbour
  FellOff,      ///< left the table other than into the bin: lost
  GraspFailed,  ///< the gripper closed but did not lift it
  Unmoved,      ///< a pushed or grasped object that stayed where it was
};
const char* to_string(ObjectResult result);

struct ObjectOutcome {
  std::string id;
  ObjectResult result = ObjectResult::Moved;
  double moved = 0;   ///< m, how far its centre moved (horizontally and vertically)
  double turned = 0;  ///< rad, the angle of its rotation from before to after
};

struct ExecutionOutcome {
  bool changed = false;             ///< the world differs from before
  std::vector<std::string> events;  ///< "obj3 fell off the table", "obj3 stopped 0.021 m short"
  /// Per object that the action changed (the acted-on object always, when the executor reports
  /// per object; the kinematic executor leaves this empty).
  std::vector<ObjectOutcome> objects;
  double simulated_s = 0;           ///< simulated time the action took (physical executors)
};

class Executor {
 public:
  virtual ~Executor() = default;
  virtual std::string name() const = 0;
  /// The world as observed now (objects gone from the table are absent).
  virtual scene::Scene observe() = 0;
  /// Runs the action. Throws std::invalid_argument for an object that is not there.
  virtual ExecutionOutcome execute(const ActionCommand& action) = 0;
  /// The true world when observe() shows something else (the loop on perceived objects:
  /// perception/perceiving_executor.hpp), for reports and benchmarks only, never for planning;
  /// std::nullopt when observe() is the world.
  virtual std::optional<scene::Scene> hidden_world() { return std::nullopt; }
};

}  // namespace tabula::sim
