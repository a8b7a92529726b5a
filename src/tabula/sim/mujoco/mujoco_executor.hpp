// tabula::sim — the MuJoCo executor: actions executed by the simulated gripper in a MuJoCo world
// (mujoco_world.hpp), their outcome judged from the simulated state.
//
// The tool poses of an action: the command's tool_waypoints; else the forward kinematics of its
// joint waypoints (the scene's robot.model at robot.base: what the reachability check computed,
// so what is executed is what was checked); else (no reachability checks) the action's geometry
// as the predicates and the reachability check define it: for a grasp the approach (grasp_approach
// back along G z), the grasp pose and the lift (grasp_lift up); for a push the pose push_above
// above the start, the start, the end (push_travel further along d) and push_above above it.
//
// Push: free move to above the start (fingers closed to gripper.closed_opening, held firmly),
// down to the start, along the line at push_speed, up. Pull (ActionCommand::pull; its tool
// poses from the geometry: predicates' pull_start_pose on the object's top, the end push_length
// along d): the same moves, but at the start the closed fingers press down on the top with the
// pull force (PhysicsParameters::pull_press_weights, a force controller on the hand's height)
// and keep pressing along the line (friction drags the object), then lift. Grasp: free move to the approach (fingers
// open), down to the grasp, close with the force limit, lift, carry to above the bin, open, up.
// Free moves go up to a safe height first, over everything, and down again. After an action the
// world settles (until every object is slower than rest_speed, at most max_settle_time).
//
// Outcome per object: the acted-on object and every object that moved more than kMovedLength or
// turned more than kTurnedAngle; an object whose centre ends inside the bin is removed (parked:
// it no longer costs simulation time), one that ends below the table top off the table fell off
// (parked; absent from observe()). observe(): the objects still on the table at their simulated
// poses.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tabula/sim/executor.hpp"
#include "tabula/sim/mujoco/mujoco_world.hpp"

namespace tabula::kinematics {
class RobotModel;
}

namespace tabula::sim {

/// A move longer than this (m) or a turn larger than this (rad) makes an object "moved".
inline constexpr double kMovedLength = 0.002;
inline constexpr double kTurnedAngle = 0.035;  // 2°

struct MujocoOptions {
  PhysicsParameters physics;
  // ---- motion: speeds (m/s) and times (s) ----
  double free_speed = 0.5;      ///< free space (over the table, to the bin): a tabletop arm's pace
  double approach_speed = 0.1;  ///< down to a grasp or push start, up after it
  double push_speed = 0.05;     ///< along the push: a few cm/s, so that the object does not skid
  double lift_speed = 0.2;      ///< lifting a grasped object off its support
  /// Carrying a grasped object to the bin: the cosine profile's peak acceleration over a 0.8 m
  /// carry is then 2.4 m/s², which 15 N per finger at μ = 1 holds for a block of a kilogram.
  double carry_speed = 0.4;
  double close_time = 0.5;      ///< fingers closing on an object
  double open_time = 0.4;       ///< fingers opening over the bin (the object falls in)
  double rest_speed = 0.005;    ///< m/s: the world is at rest when every object is slower
  double min_settle_time = 0.1; ///< after an action, at least this long
  double max_settle_time = 2.0; ///< and at most this long
  /// Height (m) above the highest object's top at which the gripper's fingertips travel in free
  /// space, and the release height of the fingertips above the bin's rim.
  double safe_clearance = 0.05;
  double release_height = 0.05;
  /// The waypoints' offsets when they come from the geometry (reachability's defaults).
  double grasp_approach = 0.10;
  double grasp_lift = 0.30;
  double push_above = 0.20;
};

class MujocoExecutor : public Executor {
 public:
  explicit MujocoExecutor(scene::Scene world, MujocoOptions options = {});
  ~MujocoExecutor() override;
  std::string name() const override { return "mujoco"; }
  scene::Scene observe() override;
  ExecutionOutcome execute(const ActionCommand& action) override;

  /// The world, for tests (the bin, object poses, time).
  const MujocoWorld& world() const { return *world_; }
  /// Simulated seconds so far.
  double simulated_time() const { return world_->time(); }
  /// The ids of the objects lost off the table so far, in order.
  const std::vector<std::string>& fell_off() const { return fell_off_; }
  /// The tool waypoints the executor would follow for this action now (what execute() derives
  /// when the command has none).
  std::vector<ToolWaypoint> tool_waypoints(const ActionCommand& action);

 private:
  int index_of(const std::string& id) const;
  /// Moves the hand from where it is to X_WG, straight, at `speed`, with a smooth start and stop.
  void move_to(const geometry::Pose& X_WG, double speed);
  /// Free move: up to the safe height, over, down to X_WG.
  void free_move_to(const geometry::Pose& X_WG);
  /// move_to while the hand presses down on object o with `force` (N): the hand's height
  /// follows the pose's by an offset (press_offset_) that a force controller adjusts every step.
  void pressing_move_to(const geometry::Pose& X_WG, double speed, int o, double force);
  /// One step of the press controller (pressing_move_to) with the hand's nominal pose X_WG.
  void press_step(const geometry::Pose& X_WG, int o, double force);
  void wait(double seconds);
  void settle();
  double safe_height() const;

  scene::Scene scene_;  ///< the scene as given: shapes, table, gripper, robot
  MujocoOptions options_;
  std::unique_ptr<MujocoWorld> world_;
  std::vector<bool> on_table_;  ///< per scene object: not removed, not fallen off
  std::vector<std::string> fell_off_;
  std::unique_ptr<kinematics::RobotModel> robot_;  ///< loaded at the first joint waypoints
  double press_offset_ = 0;  ///< m (≤ 0), the hand below its nominal pose while it presses
};

}  // namespace tabula::sim
