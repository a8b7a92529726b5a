// tabula::kinematics (internal) — RobotModel::Impl, the KDL chain, and Eigen ↔ KDL conversions.
#pragma once

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <string>
#include <vector>

#include "tabula/kinematics/robot_model.hpp"

namespace tabula::kinematics {

struct RobotModel::Impl {
  std::string name;
  std::string base_link;
  std::string tool_link;
  KDL::Chain chain;  ///< B → T; fixed joints are Joint::None segments
  std::vector<std::string> joint_names;
  std::vector<JointLimits> limits;
  std::vector<bool> revolute;  ///< per moving joint: turns (so ±2π is the same angle) or slides
  double reach_bound = 0;
  /// The last moving joint's axis origin (the "wrist"), fixed in T; and an upper bound on its
  /// distance from the first joint's origin (reach_bound without the fixed links after it).
  geometry::Vec3 p_T_wrist = geometry::Vec3::Zero();
  double wrist_bound = 0;
  geometry::Vec3 p_B_first_joint = geometry::Vec3::Zero();
};

namespace detail {

inline KDL::Frame to_kdl(const geometry::Pose& X) {
  const Eigen::Matrix3d& R = X.linear();
  const geometry::Vec3& p = X.translation();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(p.x(), p.y(), p.z()));
}

inline geometry::Pose to_pose(const KDL::Frame& F) {
  geometry::Pose X = geometry::Pose::Identity();
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) X.linear()(row, col) = F.M(row, col);
    X.translation()(row) = F.p(row);
  }
  return X;
}

inline KDL::JntArray to_kdl(const JointVector& q) {
  KDL::JntArray array(static_cast<unsigned int>(q.size()));
  array.data = q;
  return array;
}

/// Throws std::invalid_argument unless q has one entry per moving joint.
void check_size(const RobotModel& robot, const JointVector& q, const char* what);

}  // namespace detail
}  // namespace tabula::kinematics
