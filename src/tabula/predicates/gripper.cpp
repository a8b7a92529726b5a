#include "tabula/predicates/gripper.hpp"

#include <stdexcept>
#include <utility>

namespace tabula::predicates {

using geometry::Pose;
using geometry::Vec3;

GripperParts gripper_parts(const scene::GripperParameters& gripper, const Pose& X_WG,
                           double opening) {
  const double finger_offset_x = opening / 2 + gripper.finger_width / 2;
  const Vec3 finger_size(gripper.finger_width, gripper.finger_depth, gripper.finger_length);
  const Vec3 palm_size(opening + 2 * gripper.finger_width, gripper.finger_depth,
                       gripper.palm_height);
  const double finger_centre_z = -gripper.finger_length / 2;
  const double palm_centre_z = -gripper.finger_length - gripper.palm_height / 2;

  auto part = [&X_WG](const Vec3& size, const Vec3& p_GP) {
    Pose X_GP = Pose::Identity();
    X_GP.translation() = p_GP;
    return GripperPart{size, X_WG * X_GP};
  };
  return {part(finger_size, Vec3(-finger_offset_x, 0, finger_centre_z)),
          part(finger_size, Vec3(finger_offset_x, 0, finger_centre_z)),
          part(palm_size, Vec3(0, 0, palm_centre_z))};
}

GripperSolids solids_of(const GripperParts& parts) {
  // The fingers are the same box: build one and move it (cheaper than a second hull).
  geometry::ConvexSolid finger = geometry::make_box(parts[0].size, parts[0].X_WP);
  geometry::ConvexSolid other_finger =
      finger.translated(parts[1].X_WP.translation() - parts[0].X_WP.translation());
  return {std::move(finger), std::move(other_finger),
          geometry::make_box(parts[2].size, parts[2].X_WP)};
}

GripperSolids gripper_solids(const scene::GripperParameters& gripper, const Pose& X_WG,
                             double opening) {
  return solids_of(gripper_parts(gripper, X_WG, opening));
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
