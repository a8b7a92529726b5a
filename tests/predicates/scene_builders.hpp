// Test helpers: scenes built directly in C++ (no scene file), on the authors' table (x 0.35 to
// 1.25, y −0.5 to 0.5, top at z 0.74) with the default gripper and planning parameters.
#pragma once

#include <string>

#include "tabula/geometry/pose.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::predicates::testing {

inline constexpr double kTableTopZ = 0.74;

inline scene::Scene empty_table() {
  scene::Scene scene;
  scene.table.X_WT = geometry::pose_from_xyz_rpy({0.8, 0.0, kTableTopZ}, {0, 0, 0});
  scene.table.size = {0.9, 1.0};
  return scene;
}

/// Height (m) of the WAM base in the authors' worlds (data/scenes/original).
inline constexpr double kWamBaseZ = 1.071;

/// `scene` with the WAM at (base_x, 0, kWamBaseZ), facing +x (the bundled scenes' robot).
inline scene::Scene with_wam(scene::Scene scene, double base_x = 0.1) {
  scene.robot.model = "wam";
  scene.robot.X_WB = geometry::pose_from_xyz_rpy({base_x, 0.0, kWamBaseZ}, {0, 0, 0});
  return scene;
}

/// A box of the given size standing with its bottom at bottom_z, centred at (x, y), turned by yaw.
inline int add_box(scene::Scene& scene, const std::string& id, const geometry::Vec3& size, double x,
                   double y, double yaw = 0, double bottom_z = kTableTopZ) {
  scene::SceneObject object;
  object.id = id;
  object.shape.kind = scene::ShapeKind::Box;
  object.shape.size = size;
  object.X_WO = geometry::pose_from_xyz_rpy({x, y, bottom_z + size.z() / 2}, {0, 0, yaw});
  scene.objects.push_back(object);
  return static_cast<int>(scene.objects.size()) - 1;
}

/// An upright cylinder standing on bottom_z.
inline int add_cylinder(scene::Scene& scene, const std::string& id, double radius, double height,
                        double x, double y, double yaw = 0, double bottom_z = kTableTopZ) {
  scene::SceneObject object;
  object.id = id;
  object.shape.kind = scene::ShapeKind::Cylinder;
  object.shape.radius = radius;
  object.shape.height = height;
  object.X_WO = geometry::pose_from_xyz_rpy({x, y, bottom_z + height / 2}, {0, 0, yaw});
  scene.objects.push_back(object);
  return static_cast<int>(scene.objects.size()) - 1;
}

}  // namespace tabula::predicates::testing
