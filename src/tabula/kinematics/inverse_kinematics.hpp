// tabula::kinematics — inverse kinematics of a tool pose, within joint limits.
//
// KDL's Levenberg–Marquardt solver (ChainIkSolverPos_LMA) from the given seed, then from seeded
// random restarts inside the limits; LMA ignores limits, so a solution is first wrapped by ±2π
// into the limits where possible. A result near the target is then refined by a few
// Gauss–Newton steps of our own: they bring the orientation error below KDL's resolution
// (its rotation error reads angles under ~1e-6 rad as 0) and, for a joint past a limit, move
// along the Jacobian's null space (a redundant arm's self-motion, which keeps the pose) back
// inside; a result still outside the limits is rejected. A solution is accepted when FK of it
// is within position_tolerance and orientation_tolerance of the target (angle of R_target⁻¹R).
// Deterministic: restarts draw from a generator seeded with `options.seed` at every solve, and
// the attempt count, not the clock, ends a search normally; the time budget is a guard against
// pathological cases, in CPU time of the calling thread (so a loaded machine does not end a
// search early), set well above the normal give-up time.
// Positions beyond RobotModel::reach_bound() are NotFound at once (no attempt), and so are poses
// that put the wrist (the last turning joint's origin, fixed in the tool frame) farther from the
// first joint than the links between them reach.
#pragma once

#include <cstdint>
#include <memory>

#include "tabula/kinematics/robot_model.hpp"

namespace tabula::kinematics {

struct IkOptions {
  double position_tolerance = 1e-7;     ///< m
  double orientation_tolerance = 1e-7;  ///< rad
  /// Measured (bench/kinematics_bench.cpp): LMA from a random start within the limits converges
  /// in 12 to 18 iterations (99th percentile 23 for the WAM, 43 for the Panda), but about half
  /// the time to a solution outside the limits; with the refinement, 24 attempts of 30
  /// iterations find 99.7–99.9% of sampled reachable poses, and give up on an unreachable pose
  /// in about 5 ms of one core here.
  int max_attempts = 24;                ///< the seed, then random restarts
  int max_iterations = 30;              ///< LMA iterations per attempt
  double time_budget_s = 0.05;          ///< guard: give up past this much thread CPU time, s
  std::uint64_t seed = 1;               ///< restarts' random generator
};

enum class IkStatus { Found, NotFound };

struct IkResult {
  IkStatus status = IkStatus::NotFound;
  JointVector q;                 ///< the solution (within limits) when Found
  int attempts = 0;              ///< LMA runs made
  /// m, of q (or of the best attempt when NotFound; beyond the reach bound, how far beyond)
  double position_error = 0;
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
