#include "tabula/predicates/gripper.hpp"

#include <stdexcept>

namespace tabula::predicates {

using geometry::Pose;
using geometry::Vec3;

GripperSolids gripper_solids(const scene::GripperParameters& gripper, const Pose& X_WG,
                             double opening) {
  const double finger_offset_x = opening / 2 + gripper.finger_width / 2;
  const Vec3 finger_size(gripper.finger_width, gripper.finger_depth, gripper.finger_length);
  const Vec3 palm_size(opening + 2 * gripper.finger_width, gripper.finger_depth,
                       gripper.palm_height);
  const double finger_centre_z = -gripper.finger_length / 2;
  const double palm_centre_z = -gripper.finger_length - gripper.palm_height / 2;

  auto part_pose = [&X_WG](const Vec3& p_GC) {
    Pose X_GC = Pose::Identity();
    X_GC.translation() = p_GC;
    return X_WG * X_GC;
  };
  return {geometry::make_box(finger_size, part_pose(Vec3(-finger_offset_x, 0, finger_centre_z))),
          geometry::make_box(finger_size, part_pose(Vec3(finger_offset_x, 0, finger_centre_z))),
          geometry::make_box(palm_size, part_pose(Vec3(0, 0, palm_centre_z)))};
}

GripperSolids translated(const GripperSolids& parts, const Vec3& v_W) {
  return {parts[0].translated(v_W), parts[1].translated(v_W), parts[2].translated(v_W)};
}

GripperSolids swept(const GripperSolids& parts, const Vec3& v_W) {
  return {parts[0].swept(v_W), parts[1].swept(v_W), parts[2].swept(v_W)};
}

Pose pointing_down_pose(const Vec3& p_WG, const Vec3& closing_axis_W) {
  const Vec3 x_W = Vec3(closing_axis_W.x(), closing_axis_W.y(), 0);
  if (x_W.norm() == 0) throw std::invalid_argument("pointing_down_pose: closing axis is vertical");
  const Vec3 x_unit = x_W.normalized();
  const Vec3 z_unit = -Vec3::UnitZ();
  Pose X_WG = Pose::Identity();
  X_WG.linear().col(0) = x_unit;
  X_WG.linear().col(1) = z_unit.cross(x_unit);
  X_WG.linear().col(2) = z_unit;
  X_WG.translation() = p_WG;
  return X_WG;
}

}  // namespace tabula::predicates
