// tabula::scene — a known tabletop scene: table, objects with shapes and poses, robot placement,
// gripper and planning parameters. World frame W, metres, z up (see geometry/pose.hpp).
#pragma once

#include <string>
#include <vector>

#include "tabula/geometry/convex_solid.hpp"
#include "tabula/geometry/pose.hpp"
#include "tabula/scene/parameters.hpp"

namespace tabula::scene {

enum class ShapeKind { Box, Cylinder, Convex };

struct Shape {
  ShapeKind kind = ShapeKind::Box;
  geometry::Vec3 size = geometry::Vec3::Zero();   ///< Box: edge lengths along the object's axes
  double radius = 0;                              ///< Cylinder
  double height = 0;                              ///< Cylinder: length along the object's z
  std::vector<geometry::Vec3> vertices_O;         ///< Convex: vertices in the object frame
};

struct SceneObject {
  std::string id;          ///< unique, as in the file
  Shape shape;
  geometry::Pose X_WO;     ///< the shape's centre
};

/// The table top: X_WT at the centre of the top surface, z up; size along T's x and y.
struct Table {
  geometry::Pose X_WT = geometry::Pose::Identity();
  geometry::Vec2 size = geometry::Vec2::Zero();
  double top_z() const { return X_WT.translation().z(); }
};

struct RobotPlacement {
  std::string model = "wam";
  geometry::Pose X_WB = geometry::Pose::Identity();  ///< the arm's base frame
};

struct Scene {
  Table table;
  std::vector<SceneObject> objects;
  RobotPlacement robot;
  GripperParameters gripper;
  PlanningParameters planning;
  /// Human-readable notes from loading (e.g. "can: snapped 0.8 mm down onto the table").
  std::vector<std::string> notes;
};

/// The object's solid in the world frame.
geometry::ConvexSolid solid_of(const SceneObject& object);

/// Index of the object with this id, or -1.
int find_object(const Scene& scene, const std::string& id);

}  // namespace tabula::scene
