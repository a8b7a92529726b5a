#include "tabula/scene/world_state.hpp"

#include <utility>

namespace tabula::scene {

WorldState world_state_of(const Scene& scene) { return {scene.table, scene.objects}; }

SceneSetup setup_of(const Scene& scene, std::optional<SceneCamera> camera) {
  return {scene.robot, scene.gripper, scene.planning, std::move(camera)};
}

Scene compose_scene(const SceneSetup& setup, const WorldState& world) {
  Scene scene;
  scene.table = world.table;
  scene.objects = world.objects;
  scene.robot = setup.robot;
  scene.gripper = setup.gripper;
  scene.planning = setup.planning;
  return scene;
}

Scene validate_and_settle(const Scene& scene, const std::string& source,
                          const SceneLoadOptions& options) {
  // The file's checks are those of its reader (ranges) and of the settling after it: going
  // through the written text applies both exactly as to a file, with no second copy of either.
  return parse_scene(write_scene(scene), source, options);
}

}  // namespace tabula::scene
