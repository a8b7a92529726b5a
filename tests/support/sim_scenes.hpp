// Test support: small scenes for the executors' tests (sim/): 5 cm cubes on a 1 m table.
#pragma once

#include <string>

#include "tabula/scene/scene.hpp"

namespace tabula::test {

inline constexpr double kSimTableTop = 0.74;  ///< m, the table top's height
inline constexpr double kSimCube = 0.05;      ///< m, the cubes' edge

/// A cube `id` standing on the table at (x, y).
inline scene::SceneObject sim_cube(const std::string& id, double x, double y) {
  scene::SceneObject o;
  o.id = id;
  o.shape.kind = scene::ShapeKind::Box;
  o.shape.size = geometry::Vec3(kSimCube, kSimCube, kSimCube);
  o.X_WO = geometry::pose_from_xyz_rpy(geometry::Vec3(x, y, kSimTableTop + kSimCube / 2),
                                       geometry::Vec3::Zero());
  return o;
}

/// A 1 m × 1 m table centred at (0.5, 0), cubes a at (0.5, 0) and b at (0.7, 0).
inline scene::Scene sim_two_cubes() {
  scene::Scene s;
  s.table.X_WT = geometry::pose_from_xyz_rpy(geometry::Vec3(0.5, 0, kSimTableTop),
                                             geometry::Vec3::Zero());
  s.table.size = geometry::Vec2(1.0, 1.0);
  s.objects = {sim_cube("a", 0.5, 0.0), sim_cube("b", 0.7, 0.0)};
  return s;
}

}  // namespace tabula::test
