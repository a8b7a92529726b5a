// The files a scene command reads besides the scene: outputs must not overwrite them either.
#pragma once

#include "tabula/clearing/pddl_problem.hpp"
#include "tabula/common/output_file.hpp"
#include "tabula/kinematics/robot_model.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::cli {

/// Adds the domain file and the scene's robot file (when the model is known) to `inputs`.
inline void add_bundled_inputs(common::InputFiles& inputs, const scene::Scene& scene) {
  try {
    inputs.add(clearing::domain_path());
  } catch (const std::runtime_error&) {  // not installed: reading it reports that
  }
  try {
    inputs.add(clearing::domain_path(predicates::ActionModel::extended()));
  } catch (const std::runtime_error&) {
  }
  try {
    inputs.add(kinematics::robot_file(scene.robot.model));
  } catch (const kinematics::RobotModelError&) {  // loading the robot reports that
  }
}

}  // namespace tabula::cli
