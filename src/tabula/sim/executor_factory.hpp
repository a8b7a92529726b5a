// tabula::sim — executors chosen by name: "kinematic" (kinematic_executor.hpp) and "mujoco"
// (mujoco/mujoco_executor.hpp). Part of the sim_mujoco library (the full program links it).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tabula/sim/executor.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace tabula::sim {

/// "kinematic", "mujoco".
const std::vector<std::string>& executor_names();

/// The executor of this name on this world (`kinematic` options are used by the kinematic one
/// only). Throws std::invalid_argument for another name (naming the known ones).
std::unique_ptr<Executor> make_executor(const std::string& name, scene::Scene world,
                                        const KinematicOptions& kinematic = {});

}  // namespace tabula::sim
