#include "tabula/kinematics/inverse_kinematics.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include <Eigen/Geometry>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>

#include "robot_model_impl.hpp"

namespace tabula::kinematics {
namespace {

constexpr double kFullTurn = 2 * std::numbers::pi;

/// LMA's task-space weights: metres for the position, and this many metres per radian for the
/// orientation (about a forearm's length, so that both errors matter alike for an arm of ~1 m).
constexpr double kRotationWeight = 0.3;
/// LMA stops when the weighted error is below eps; half the tightest tolerance leaves room for
/// the difference between its error measure and ours.
constexpr double kStopFraction = 0.5;

Eigen::Matrix<double, 6, 1> task_weights() {
  Eigen::Matrix<double, 6, 1> L;
  L << 1, 1, 1, kRotationWeight, kRotationWeight, kRotationWeight;
  return L;
}

double lma_stop_error(const IkOptions& options) {
  return kStopFraction *
         std::min(options.position_tolerance, kRotationWeight * options.orientation_tolerance);
}

void check_options(const IkOptions& options) {
  if (!(options.position_tolerance > 0) || !(options.orientation_tolerance > 0)) {
    throw std::invalid_argument("IkOptions: tolerances must be positive");
  }
  if (options.max_attempts < 1 || options.max_iterations < 1) {
    throw std::invalid_argument("IkOptions: max_attempts and max_iterations must be at least 1");
  }
  if (!(options.time_budget_s > 0)) throw std::invalid_argument("IkOptions: time_budget_s must be positive");
}

/// Moves every turning joint by a multiple of 2π into its limits; false when one cannot be
/// (outside and no multiple fits, or a prismatic joint outside).
bool wrap_into_limits(const RobotModel::Impl& impl, KDL::JntArray& q) {
  for (unsigned int i = 0; i < q.rows(); ++i) {
    const JointLimits& limits = impl.limits[i];
    double& angle = q(i);
    if (angle >= limits.lower && angle <= limits.upper) continue;
    if (!impl.revolute[i] || !std::isfinite(angle)) return false;
    const double wrapped = angle + kFullTurn * std::ceil((limits.lower - angle) / kFullTurn);
    if (!(wrapped >= limits.lower && wrapped <= limits.upper)) return false;
    angle = wrapped;
  }
  return true;
}

}  // namespace

struct IkSolver::Workspace {
  Workspace(const KDL::Chain& chain, const IkOptions& options)
      : lma(chain, task_weights(), lma_stop_error(options), options.max_iterations),
        fk(chain),
        q_init(chain.getNrOfJoints()),
        q_out(chain.getNrOfJoints()) {}

  KDL::ChainIkSolverPos_LMA lma;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::JntArray q_init;
  KDL::JntArray q_out;
  std::mt19937_64 random;
};

IkSolver::IkSolver(RobotModel robot, IkOptions options)
    : robot_(std::move(robot)), options_(options) {
  check_options(options_);
  workspace_ = std::make_unique<Workspace>(robot_.impl().chain, options_);
}

IkSolver::~IkSolver() = default;

IkResult IkSolver::solve(const geometry::Pose& X_BT, const JointVector& seed) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  detail::check_size(robot_, seed, "IkSolver::solve (seed)");
  const RobotModel::Impl& impl = robot_.impl();
  Workspace& ws = *workspace_;
  IkResult result;

  const double distance = (X_BT.translation() - impl.p_B_first_joint).norm();
  if (distance > impl.reach_bound + options_.position_tolerance) {
    result.position_error = distance - impl.reach_bound;  // a lower bound on any attempt's
    return result;
  }

  const KDL::Frame target = detail::to_kdl(X_BT);
  const Eigen::Matrix3d R_target_inverse = X_BT.linear().transpose();
  const auto budget = std::chrono::duration<double>(options_.time_budget_s);
  ws.random.seed(options_.seed);
  double best_error = std::numeric_limits<double>::infinity();
  result.position_error = std::numeric_limits<double>::infinity();
  result.orientation_error = std::numeric_limits<double>::infinity();

  for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
    if (attempt > 0 && Clock::now() - start > budget) break;
    for (unsigned int i = 0; i < ws.q_init.rows(); ++i) {
      const JointLimits& limits = impl.limits[i];
      if (attempt == 0) {
        ws.q_init(i) = std::clamp(seed(i), limits.lower, limits.upper);
      } else {
        ws.q_init(i) = std::uniform_real_distribution<double>(limits.lower, limits.upper)(ws.random);
      }
    }
    ++result.attempts;
    // The return code is not trusted either way: the tolerances below decide.
    ws.lma.CartToJnt(ws.q_init, target, ws.q_out);
    const bool within_limits = wrap_into_limits(impl, ws.q_out);

    KDL::Frame X_BT_reached;
    ws.fk.JntToCart(ws.q_out, X_BT_reached);
    const geometry::Pose reached = detail::to_pose(X_BT_reached);
    const double position_error = (reached.translation() - X_BT.translation()).norm();
    const double orientation_error =
        Eigen::AngleAxisd(R_target_inverse * reached.linear()).angle();
    const double error = std::hypot(position_error, kRotationWeight * orientation_error);
    if (error < best_error) {
      best_error = error;
      result.position_error = position_error;
      result.orientation_error = orientation_error;
    }
    if (within_limits && position_error <= options_.position_tolerance &&
        orientation_error <= options_.orientation_tolerance) {
      result.status = IkStatus::Found;
      result.q = ws.q_out.data;
      result.position_error = position_error;
      result.orientation_error = orientation_error;
      return result;
    }
  }
  return result;
}

}  // namespace tabula::kinematics
