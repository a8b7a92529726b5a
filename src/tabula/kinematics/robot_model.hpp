// tabula::kinematics — a serial arm read from URDF: joints, limits, forward kinematics, Jacobian.
//
// Frames: B is the URDF's root link (placed at the scene's robot.base, X_WB); T is the URDF link
// named "tool" (or the one given), the tool centre, which tabula identifies with the gripper
// frame G of predicates/gripper.hpp: z = approach (out of the fingertips), x = finger-closing
// axis, origin at the centre of the fingertip plane. So a grasp pose X_WG asks IK for
// X_BT = X_WB⁻¹ · X_WG. Metres, radians.
//
// The URDF is read with urdfdom and converted to a KDL chain by our own code (Debian's
// kdl-parser pulls in ROS): the chain from B to T, revolute and prismatic joints (continuous
// joints get limits ±2π) and fixed joints folded into the segments. Only `origin`,
// `axis`, `limit` and the link tree are read; inertias, visuals and collisions are ignored.
//
// RobotModel is constant after loading and cheap to copy (shared); scratch data for solvers
// lives in IkSolver (Pinocchio's Model / Data split).
#pragma once

#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tabula/geometry/pose.hpp"

namespace tabula::kinematics {

using JointVector = Eigen::VectorXd;          ///< one entry per moving joint, chain order
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// A URDF that cannot be used: the message starts with the file (or source name), e.g.
/// "wam.urdf: joint 'j3': revolute joint without <limit>".
class RobotModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct JointLimits {
  double lower = 0;  ///< rad (or m for prismatic)
  double upper = 0;
};

class RobotModel {
 public:
  /// Reads a URDF file; the chain runs from the root link to `tool_link`.
  static RobotModel from_urdf_file(const std::string& path, const std::string& tool_link = "tool");
  /// Same from URDF text; `source_name` prefixes error messages.
  static RobotModel from_urdf_string(const std::string& urdf_xml, const std::string& source_name,
                                     const std::string& tool_link = "tool");

  const std::string& name() const;                      ///< the URDF's robot name
  const std::string& base_link() const;                 ///< B
  const std::string& tool_link() const;                 ///< T
  int dof() const;                                      ///< moving joints in the chain
  const std::vector<std::string>& joint_names() const;  ///< chain order
  const std::vector<JointLimits>& limits() const;
  /// A neutral configuration used as the first IK seed: the middle of every joint's range.
  JointVector home() const;
  /// Every joint within its limits, allowing `tolerance` outside.
  bool within_limits(const JointVector& q, double tolerance = 0) const;
  /// An upper bound on the distance from the first joint's axis origin to T over all
  /// configurations (sum of the segment lengths), metres: beyond it IK gives up at once.
  double reach_bound() const;
  /// The first joint's origin in B.
  geometry::Vec3 p_B_first_joint() const;

  struct Impl;  ///< the KDL chain (internal)
  const Impl& impl() const { return *impl_; }

 private:
  explicit RobotModel(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

/// The URDF file of a bundled model: data/robots/<model>.urdf through common::data_file.
/// Throws RobotModelError for an unknown model (naming the models bundled).
std::filesystem::path robot_file(const std::string& model);

/// The bundled model ("wam", "panda") read from robot_file(model); tool link "tool".
/// Throws RobotModelError for an unknown model (naming the models bundled).
RobotModel load_robot(const std::string& model);

/// A configuration drawn uniformly within the limits, joint by joint in chain order (IK's
/// restarts, and sampling reachable poses as FK of such configurations).
JointVector random_configuration(const RobotModel& robot, std::mt19937_64& random);

/// X_BT: the tool frame in the base frame at configuration q (q.size() == dof()).
geometry::Pose forward_kinematics(const RobotModel& robot, const JointVector& q);

/// The geometric Jacobian at q, expressed in B, reference point the origin of T:
/// rows 0–2 linear velocity of T's origin, rows 3–5 angular velocity (d/dq of X_BT).
Jacobian jacobian(const RobotModel& robot, const JointVector& q);

}  // namespace tabula::kinematics
