// `--settle` (plan, clear): the scene file read without the snapping and interpenetration rules
// and brought to rest in MuJoCo (sim/mujoco/settle.hpp); its notes say what moved and how far.
#pragma once

#include <cstdio>
#include <string>

#include "tabula/scene/scene_io.hpp"
#include "tabula/sim/mujoco/settle.hpp"

namespace tabula::cli {

inline constexpr const char* kSettleHelp =
    "let the scene come to rest in MuJoCo before planning (interpenetrating, floating or "
    "leaning objects load as physics leaves them; the notes say what moved and how far)";

/// The scene of `path`, settled when `settle`. Throws scene::SceneError for a bad file and
/// sim::SimulationError when MuJoCo cannot simulate it (the commands exit 32).
inline scene::Scene load_scene(const std::string& path, bool settle) {
  if (!settle) return scene::read_scene_file(path);
  scene::SceneLoadOptions options;
  options.leave_to_physics = true;
  const sim::SettleResult settled = sim::settle_scene(scene::read_scene_file(path, options));
  scene::Scene scene = settled.scene;
  char text[160];
  std::snprintf(text, sizeof text, "settled in MuJoCo: %.2f s simulated; objects moved: %d, lost: %d",
                settled.simulated_s, settled.moved, settled.lost);
  scene.notes.insert(scene.notes.begin(), text);
  return scene;
}

}  // namespace tabula::cli
