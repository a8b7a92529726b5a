#include "tabula/kinematics/inverse_kinematics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <ctime>
#include <cmath>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jacobian.hpp>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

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

// Refinement of an LMA result (see Workspace::refine). KDL measures orientation errors with
// Rotation::GetRotAngle, which reads angles below about 1e-6 rad as 0, so LMA "converges" with
// orientation errors up to that; and a redundant arm's solution past a limit often has
// neighbours on its self-motion manifold within the limits. Values measured with
// bench/kinematics_bench.cpp (margin 0.05 and 50 steps: 99.8% instead of 99.4% of the WAM's
// sampled poses found with 24 attempts; without the refinement 98.4%).
/// Results this close (m, and weighted rad) are refined: Gauss–Newton converges from there.
constexpr double kRefineRadius = 1e-3;
constexpr int kMaxRefineSteps = 50;
/// Joints past a limit are pulled towards this far inside it (rad or m); the refinement stops
/// as soon as every joint is within its limits.
constexpr double kLimitMargin = 0.05;
/// Largest change of one joint in one refinement step (rad or m): keeps steps near a
/// singularity from jumping to another branch.
constexpr double kMaxRefineStep = 0.3;
/// Tikhonov damping of J Jᵀ, so that the pseudo-inverse exists at singular configurations.
constexpr double kPseudoInverseDamping = 1e-12;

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
  if (!(options.time_budget_s > 0))
    throw std::invalid_argument("IkOptions: time_budget_s must be positive");
}

/// Moves every turning joint by a multiple of 2π into its limits where one fits, and otherwise
/// to the multiple nearest to them; true when every joint ends within its limits.
bool wrap_into_limits(const RobotModel::Impl& impl, Eigen::VectorXd& q) {
  bool within = true;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const JointLimits& limits = impl.limits[static_cast<std::size_t>(i)];
    double& angle = q(i);
    if (angle >= limits.lower && angle <= limits.upper) continue;
    if (!impl.revolute[static_cast<std::size_t>(i)] || !std::isfinite(angle)) {
      within = false;
      continue;
    }
    const double above_lower = angle + kFullTurn * std::ceil((limits.lower - angle) / kFullTurn);
    if (above_lower <= limits.upper) {
      angle = above_lower;
      continue;
    }
    within = false;
    const double below_lower = above_lower - kFullTurn;
    angle = above_lower - limits.upper < limits.lower - below_lower ? above_lower : below_lower;
  }
  return within;
}

bool within_limits(const RobotModel::Impl& impl, const Eigen::VectorXd& q) {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const JointLimits& limits = impl.limits[static_cast<std::size_t>(i)];
    if (!(q(i) >= limits.lower && q(i) <= limits.upper)) return false;
  }
  return true;
}

}  // namespace

struct IkSolver::Workspace {
  Workspace(const KDL::Chain& chain, const IkOptions& options)
      : lma(chain, task_weights(), lma_stop_error(options), options.max_iterations),
        fk(chain),
        jacobian_solver(chain),
        q_init(chain.getNrOfJoints()),
        q_out(chain.getNrOfJoints()),
        J_kdl(chain.getNrOfJoints()) {}

  /// Position and orientation error of q_out (m; rotation vector of R_target R_reachedᵀ, rad,
  /// in B), exact also below KDL's 1e-6 rad resolution.
  Eigen::Matrix<double, 6, 1> error_of_q_out(const geometry::Pose& X_BT) {
    KDL::Frame X_BT_reached;
    fk.JntToCart(q_out, X_BT_reached);
    const geometry::Pose reached = detail::to_pose(X_BT_reached);
    const Eigen::AngleAxisd rotation(X_BT.linear() * reached.linear().transpose());
    Eigen::Matrix<double, 6, 1> error;
    error << X_BT.translation() - reached.translation(), rotation.angle() * rotation.axis();
    return error;
  }

  void refine(const RobotModel::Impl& impl, const IkOptions& options, const geometry::Pose& X_BT);

  KDL::ChainIkSolverPos_LMA lma;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jacobian_solver;
  KDL::JntArray q_init;
  KDL::JntArray q_out;
  KDL::Jacobian J_kdl;
  std::mt19937_64 random;
};

/// Gauss–Newton steps from a near solution q_out: each corrects the pose error to first order
/// (minimum-norm step J⁺e) and, for joints past a limit, moves along the Jacobian's null space
/// (the self-motion of a redundant arm, which keeps the pose to first order) towards the limits:
/// dq = J⁺e − (I − J⁺J)·v, v = how far each joint is past (its limit ∓ margin). Stops when q_out
/// is within the limits and within the tolerances (by kStopFraction).
void IkSolver::Workspace::refine(const RobotModel::Impl& impl, const IkOptions& options,
                                 const geometry::Pose& X_BT) {
  const Eigen::Index dof = q_out.data.size();
  Eigen::VectorXd past_limits(dof);
  for (int step = 0; step < kMaxRefineSteps; ++step) {
    const Eigen::Matrix<double, 6, 1> error = error_of_q_out(X_BT);
    bool within = true;
    for (Eigen::Index i = 0; i < dof; ++i) {
      const JointLimits& limits = impl.limits[static_cast<std::size_t>(i)];
      const double q = q_out(static_cast<unsigned int>(i));
      past_limits(i) = q > limits.upper - kLimitMargin   ? q - (limits.upper - kLimitMargin)
                       : q < limits.lower + kLimitMargin ? q - (limits.lower + kLimitMargin)
                                                         : 0;
      within = within && q >= limits.lower && q <= limits.upper;
    }
    if (within && error.head<3>().norm() <= kStopFraction * options.position_tolerance &&
        error.tail<3>().norm() <= kStopFraction * options.orientation_tolerance) {
      return;
    }
    jacobian_solver.JntToJac(q_out, J_kdl);
    const Eigen::Matrix<double, 6, Eigen::Dynamic>& J = J_kdl.data;
    Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
    JJt.diagonal().array() += kPseudoInverseDamping;
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> JJt_inverse(JJt);
    // J⁺e − (v − J⁺J v) = J⁺(e + J v) − v
    Eigen::VectorXd dq = J.transpose() * JJt_inverse.solve(error + J * past_limits) - past_limits;
    const double largest = dq.cwiseAbs().maxCoeff();
    if (!std::isfinite(largest)) return;
    if (largest > kMaxRefineStep) dq *= kMaxRefineStep / largest;
    q_out.data += dq;
  }
}

IkSolver::IkSolver(RobotModel robot, IkOptions options)
    : robot_(std::move(robot)), options_(options) {
  check_options(options_);
  workspace_ = std::make_unique<Workspace>(robot_.impl().chain, options_);
}

namespace {

/// CPU time of the calling thread: other processes on a loaded machine do not eat the budget.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

}  // namespace

IkSolver::~IkSolver() = default;

IkResult IkSolver::solve(const geometry::Pose& X_BT, const JointVector& seed) {
  const double start = thread_cpu_seconds();
  detail::check_size(robot_, seed, "IkSolver::solve (seed)");
  const RobotModel::Impl& impl = robot_.impl();
  Workspace& ws = *workspace_;
  IkResult result;

  const double distance = (X_BT.translation() - impl.p_B_first_joint).norm();
  if (distance > impl.reach_bound + options_.position_tolerance) {
    result.position_error = distance - impl.reach_bound;  // a lower bound on any attempt's
    return result;
  }
  // The wrist (the last joint's origin) is fixed in T, so the pose fixes where it must be.
  const double wrist_distance = (X_BT * impl.p_T_wrist - impl.p_B_first_joint).norm();
  if (wrist_distance > impl.wrist_bound + options_.position_tolerance) {
    result.position_error = wrist_distance - impl.wrist_bound;
    return result;
  }

  const KDL::Frame target = detail::to_kdl(X_BT);
  ws.random.seed(options_.seed);
  double best_error = std::numeric_limits<double>::infinity();
  result.position_error = std::numeric_limits<double>::infinity();
  result.orientation_error = std::numeric_limits<double>::infinity();

  for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
    if (attempt > 0 && thread_cpu_seconds() - start > options_.time_budget_s) break;
    if (attempt == 0) {
      for (unsigned int i = 0; i < ws.q_init.rows(); ++i) {
        ws.q_init(i) = std::clamp(seed(i), impl.limits[i].lower, impl.limits[i].upper);
      }
    } else {
      ws.q_init.data = random_configuration(robot_, ws.random);
    }
    ++result.attempts;
    // The return code is not trusted either way: the tolerances below decide.
    ws.lma.CartToJnt(ws.q_init, target, ws.q_out);
    bool within = wrap_into_limits(impl, ws.q_out.data);
    Eigen::Matrix<double, 6, 1> error_vector = ws.error_of_q_out(X_BT);
    double position_error = error_vector.head<3>().norm();
    double orientation_error = error_vector.tail<3>().norm();
    const bool accepted_as_is = within && position_error <= options_.position_tolerance &&
                                orientation_error <= options_.orientation_tolerance;
    if (!accepted_as_is &&
        std::hypot(position_error, kRotationWeight * orientation_error) <= kRefineRadius) {
      ws.refine(impl, options_, X_BT);
      within = within_limits(impl, ws.q_out.data);
      error_vector = ws.error_of_q_out(X_BT);
      position_error = error_vector.head<3>().norm();
      orientation_error = error_vector.tail<3>().norm();
    }
    const double error = std::hypot(position_error, kRotationWeight * orientation_error);
    if (error < best_error) {
      best_error = error;
      result.position_error = position_error;
      result.orientation_error = orientation_error;
    }
    if (within && position_error <= options_.position_tolerance &&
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
