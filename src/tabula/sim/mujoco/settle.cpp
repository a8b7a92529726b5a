#include "tabula/sim/mujoco/settle.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

#include "tabula/predicates/gripper.hpp"

namespace tabula::sim {

namespace {

/// The gripper waits this high above the table top (m), out of the way.
constexpr double kHandHeight = 1.0;
/// An object whose centre is this far below the table top (m) fell off.
constexpr double kBelowTable = 0.01;
constexpr int kCheckSteps = 10;

}  // namespace

SettleResult settle_scene(const scene::Scene& scene, const SettleOptions& options) {
  const geometry::Pose X_WG = predicates::pointing_down_pose(
      scene.table.X_WT * geometry::Vec3(0, 0, kHandHeight), geometry::Vec3::UnitX());
  MujocoWorld world(scene, options.physics, X_WG);
  world.step(static_cast<int>(std::ceil(options.min_time / options.physics.timestep)));
  while (world.time() < options.max_time && world.max_object_speed() > options.rest_speed) {
    world.step(kCheckSteps);
  }
  SettleResult result;
  result.simulated_s = world.time();
  result.at_rest = world.max_object_speed() <= options.rest_speed;
  result.scene = scene;
  result.scene.objects.clear();
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    scene::SceneObject object = scene.objects[i];
    const geometry::Pose before = object.X_WO;
    object.X_WO = world.object_pose(static_cast<int>(i));
    const double moved = (object.X_WO.translation() - before.translation()).norm();
    const double turned = Eigen::AngleAxisd(before.linear().transpose() * object.X_WO.linear()).angle();
    char text[160];
    if (object.X_WO.translation().z() < scene.table.top_z() - kBelowTable) {
      result.scene.notes.push_back(object.id + ": fell off the table while settling (left out)");
      ++result.lost;
      continue;
    }
    if (moved > options.note_length || turned > options.note_angle) {
      std::snprintf(text, sizeof text, ": settled %.1f mm, turned %.1f°", moved * 1000,
                    turned * 180 / M_PI);
      result.scene.notes.push_back(object.id + text);
      ++result.moved;
    }
    result.scene.objects.push_back(std::move(object));
  }
  if (!result.at_rest) {
    char text[80];
    std::snprintf(text, sizeof text, "not at rest after %.1f s of simulated time", world.time());
    result.scene.notes.push_back(text);
  }
  return result;
}

}  // namespace tabula::sim
