// tabula::geometry — poses and the frame conventions used throughout tabula.
//
// Frames (Drake's monogram notation): X_AB is the pose of frame B in frame A, so that
// p_A = X_AB * p_B. W is the world (metres, z up), T the table (origin at the centre of the top
// surface, z up), O an object (its shape's centre; a cylinder's axis along its z), G the gripper
// (see predicates/gripper.hpp), B a robot base. p_WQ is point Q in W; v_W a vector in W.
// Orientations in files are roll-pitch-yaw in radians with URDF's convention: fixed axes, roll
// about x, then pitch about y, then yaw about z, i.e. R = Rz(yaw) * Ry(pitch) * Rx(roll).
#pragma once

#include <Eigen/Geometry>

namespace tabula::geometry {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Pose = Eigen::Isometry3d;

/// The pose with translation xyz and rotation Rz(yaw) Ry(pitch) Rx(roll).
inline Pose pose_from_xyz_rpy(const Vec3& xyz, const Vec3& rpy) {
  Pose X = Pose::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
                   .toRotationMatrix();
  X.translation() = xyz;
  return X;
}

/// Roll, pitch, yaw of a rotation (pitch in [-pi/2, pi/2]); inverse of pose_from_xyz_rpy.
Vec3 rpy_from_rotation(const Eigen::Matrix3d& R);

}  // namespace tabula::geometry
