// tabula::kinematics — inverse kinematics of a tool pose, within joint limits.
//
// KDL's Levenberg–Marquardt solver (ChainIkSolverPos_LMA) from the given seed, then from seeded
// random restarts inside the limits; LMA ignores limits, so a solution is first wrapped by ±2π
// into the limits where possible and rejected otherwise. A solution is accepted when FK of it is
// within position_tolerance and orientation_tolerance of the target. Deterministic: restarts
// draw from a generator seeded with `options.seed` at every solve, and the attempt count, not
// the clock, ends a search normally; the time budget is a guard for slow machines.
// Positions beyond RobotModel::reach_bound() are NotFound at once (no attempt).
#pragma once

#include <cstdint>
#include <memory>

#include "tabula/kinematics/robot_model.hpp"

namespace tabula::kinematics {

struct IkOptions {
  double position_tolerance = 1e-7;     ///< m
  double orientation_tolerance = 1e-7;  ///< rad
  int max_attempts = 12;                ///< the seed, then random restarts
  int max_iterations = 200;             ///< LMA iterations per attempt
  double time_budget_s = 0.008;         ///< guard: give up past this wall-clock time
  std::uint64_t seed = 1;               ///< restarts' random generator
};

enum class IkStatus { Found, NotFound };

struct IkResult {
  IkStatus status = IkStatus::NotFound;
  JointVector q;                 ///< the solution (within limits) when Found
  int attempts = 0;              ///< LMA runs made
  double position_error = 0;     ///< m, of q (or of the best attempt when NotFound)
  double orientation_error = 0;  ///< rad
  bool found() const { return status == IkStatus::Found; }
};

/// Holds the solver's scratch data: one per thread. Not copyable.
class IkSolver {
 public:
  explicit IkSolver(RobotModel robot, IkOptions options = {});
  ~IkSolver();
  IkSolver(const IkSolver&) = delete;
  IkSolver& operator=(const IkSolver&) = delete;

  /// q with FK(q) = X_BT, starting from `seed` (size dof(); outside the limits it is clamped).
  IkResult solve(const geometry::Pose& X_BT, const JointVector& seed);

  const RobotModel& robot() const { return robot_; }
  const IkOptions& options() const { return options_; }

 private:
  struct Workspace;
  RobotModel robot_;
  IkOptions options_;
  std::unique_ptr<Workspace> workspace_;
};

}  // namespace tabula::kinematics
