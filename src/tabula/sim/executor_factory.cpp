#include "tabula/sim/executor_factory.hpp"

#include <stdexcept>
#include <utility>

#include "tabula/sim/mujoco/mujoco_executor.hpp"

namespace tabula::sim {

const std::vector<std::string>& executor_names() {
  static const std::vector<std::string> names = {"kinematic", "mujoco"};
  return names;
}

std::unique_ptr<Executor> make_executor(const std::string& name, scene::Scene world,
                                        const KinematicOptions& kinematic) {
  if (name == "kinematic") return std::make_unique<KinematicExecutor>(std::move(world), kinematic);
  if (name == "mujoco") return std::make_unique<MujocoExecutor>(std::move(world));
  std::string known;
  for (const std::string& n : executor_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown executor '" + name + "' (known: " + known + ")");
}

}  // namespace tabula::sim
