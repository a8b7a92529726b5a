// tabula::sim — letting a scene come to rest in MuJoCo (`--settle`): objects that interpenetrate
// are pushed apart, floating ones fall, leaning ones lean; the scene is read back with the true
// poses and a note per object that moved (how far, how much it turned). Objects that end off the
// table are left out (noted). The gripper stays far above the table.
#pragma once

#include "tabula/scene/scene.hpp"
#include "tabula/sim/mujoco/mujoco_world.hpp"

namespace tabula::sim {

struct SettleOptions {
  PhysicsParameters physics;
  double rest_speed = 0.002;  ///< m/s: at rest when every object is slower (and turns slower)
  double min_time = 0.2;      ///< s simulated at least
  double max_time = 3.0;      ///< s simulated at most (then "not at rest after 3 s" is noted)
  /// Moves below these are not noted (m, rad): the contact softness of the simulation.
  double note_length = 0.0005;
  double note_angle = 0.0087;  // 0.5°
};

struct SettleResult {
  scene::Scene scene;       ///< the settled scene, its notes with one line per moved object
  double simulated_s = 0;
  bool at_rest = true;
  int moved = 0;            ///< objects noted as moved
  int lost = 0;             ///< objects that fell off the table
};

/// The scene at rest. Throws SimulationError when MuJoCo cannot build or run the world.
SettleResult settle_scene(const scene::Scene& scene, const SettleOptions& options = {});

}  // namespace tabula::sim
