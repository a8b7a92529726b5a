// tabula::sim — the kinematic executor: a grasp removes the object; a push slides it along the
// direction by the push length, optionally with noise, and stops it where it would run into
// another object (contact tolerance of the scene's planning parameters). An object whose centre
// leaves the table top falls off (it is removed, and the outcome says so).
#pragma once

#include <cstdint>
#include <random>

#include "tabula/sim/executor.hpp"

namespace tabula::sim {

struct KinematicOptions {
  /// Relative push noise σ: the distance moved is L·(1 + ε), ε ~ N(0, σ) (at least 0), and the
  /// object turns about the vertical through its centre by N(0, σ) rad. 0: exact pushes.
  double push_noise = 0;
  std::uint64_t seed = 0;  ///< of the noise
};

class KinematicExecutor : public Executor {
 public:
  explicit KinematicExecutor(scene::Scene world, KinematicOptions options = {});
  std::string name() const override { return "kinematic"; }
  scene::Scene observe() override { return world_; }
  /// By id, or with action.by_geometry on whatever is at the gripper's poses (action_target.hpp;
  /// a grasp or push that meets nothing changes nothing). By geometry, outcome.objects names the
  /// object a grasp removed.
  ExecutionOutcome execute(const ActionCommand& action) override;

 private:
  ExecutionOutcome execute_by_geometry(const ActionCommand& action);
  /// Object o slides along direction_W by length (noise, stops and falls as in the header).
  ExecutionOutcome push(int o, const geometry::Vec3& direction_W, double length);

  scene::Scene world_;
  KinematicOptions options_;
  std::mt19937_64 random_;
};

}  // namespace tabula::sim
