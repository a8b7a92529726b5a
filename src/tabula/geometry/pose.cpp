// rpy_from_rotation: the inverse of pose_from_xyz_rpy (URDF: R = Rz(yaw) Ry(pitch) Rx(roll)).
#include "tabula/geometry/pose.hpp"

#include <cmath>

namespace tabula::geometry {

namespace {
/// Below this |cos(pitch)| roll and yaw are not separable (gimbal lock): only their sum
/// (pitch = +pi/2) or difference (pitch = -pi/2) is defined, and roll is set to 0.
constexpr double kGimbalLockCos = 1e-10;
}  // namespace

Vec3 rpy_from_rotation(const Eigen::Matrix3d& R) {
  // R = [cy cp, cy sp sr - sy cr, cy sp cr + sy sr;
  //      sy cp, sy sp sr + cy cr, sy sp cr - cy sr;
  //      -sp,   cp sr,            cp cr]
  const double cos_pitch = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), cos_pitch);
  if (cos_pitch > kGimbalLockCos) {
    return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
  }
  // Gimbal lock, roll = 0: then R(0,1) = -sin(yaw) and R(1,1) = cos(yaw) for either sign of pitch.
  return {0.0, pitch, std::atan2(-R(0, 1), R(1, 1))};
}

}  // namespace tabula::geometry
