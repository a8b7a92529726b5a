// tabula::scene — the observed world state (table and objects) apart from the setup (robot,
// gripper, planning parameters, camera), and the validation and settling every scene goes
// through, public so that a scene that does not come from a file (perception's output, a
// world state observed by a camera composed with a known setup) is checked exactly as a scene
// file is (issue 9, item 7). Scene stays the planner's input: compose_scene puts the two back
// together.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tabula/scene/scene.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::scene {

/// What is observed: the table and the objects on it.
struct WorldState {
  Table table;
  std::vector<SceneObject> objects;
};

/// What is not observed but known: the robot, its gripper, the planning parameters and the
/// camera (std::nullopt: the renderer's default camera).
struct SceneSetup {
  RobotPlacement robot;
  GripperParameters gripper;
  PlanningParameters planning;
  std::optional<SceneCamera> camera;
};

WorldState world_state_of(const Scene& scene);
SceneSetup setup_of(const Scene& scene, std::optional<SceneCamera> camera = std::nullopt);
/// The scene of this setup and world state (no notes; the camera is not part of Scene).
Scene compose_scene(const SceneSetup& setup, const WorldState& world);

/// The scene as parse_scene would load it from a file holding it: every field checked against
/// its range, objects over the table, resting objects snapped onto their supports (a note each),
/// deeper interpenetration refused. Throws SceneError "SOURCE: objects[2] (\"obj3\"): off the
/// table", SOURCE naming where the scene came from (a cloud file, "observation 3").
Scene validate_and_settle(const Scene& scene, const std::string& source,
                          const SceneLoadOptions& options = {});

}  // namespace tabula::scene
