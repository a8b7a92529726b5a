// The closed loop through the library: read a scene, clear it with the kinematic executor
// (replace it with your robot's Executor), print each executed action with its joint path.
//
//   clear_scene SCENE.json
#include <iostream>

#include "tabula/clearing/clearing_loop.hpp"
#include "tabula/scene/scene_io.hpp"
#include "tabula/sim/kinematic_executor.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: clear_scene SCENE.json\n";
    return 2;
  }
  try {
    tabula::sim::KinematicExecutor executor(tabula::scene::read_scene_file(argv[1]));
    const tabula::clearing::ClearingResult result = tabula::clearing::run_clearing(executor, {});
    for (const tabula::clearing::StepRecord& step : result.steps) {
      std::cout << step.index << ". " << step.action << " " << step.object_id << " (cost "
                << step.cost << ", " << step.waypoints.size() << " waypoints)\n";
    }
    std::cout << tabula::clearing::to_string(result.status) << "\n";
    for (const tabula::clearing::LeftObject& left : result.left) {
      std::cout << "left " << left.id << ": " << left.reason << "\n";
    }
    return result.status == tabula::clearing::ClearingStatus::Cleared ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
