// tabula::sim — executing an action on a world and observing the world again. The closed loop
// (clearing/clearing_loop.hpp) talks to a simulation or a real robot only through Executor.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "tabula/geometry/pose.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::sim {

enum class ActionKind { Grasp, Push };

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
};

struct ExecutionOutcome {
  bool changed = false;             ///< the world differs from before
  std::vector<std::string> events;  ///< "obj3 fell off the table", "obj3 stopped 0.021 m short"
};

class Executor {
 public:
  virtual ~Executor() = default;
  virtual std::string name() const = 0;
  /// The world as observed now (objects gone from the table are absent).
  virtual scene::Scene observe() = 0;
  /// Runs the action. Throws std::invalid_argument for an object that is not there.
  virtual ExecutionOutcome execute(const ActionCommand& action) = 0;
};

}  // namespace tabula::sim
