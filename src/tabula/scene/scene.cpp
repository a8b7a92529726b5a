#include "tabula/scene/scene.hpp"

#include <vector>

namespace tabula::scene {

geometry::ConvexSolid solid_of(const SceneObject& object) {
  const Shape& shape = object.shape;
  switch (shape.kind) {
    case ShapeKind::Box:
      return geometry::make_box(shape.size, object.X_WO);
    case ShapeKind::Cylinder:
      return geometry::make_cylinder(shape.radius, shape.height, object.X_WO);
    case ShapeKind::Convex: {
      std::vector<geometry::Vec3> vertices_W;
      vertices_W.reserve(shape.vertices_O.size());
      for (const geometry::Vec3& p_O : shape.vertices_O) vertices_W.push_back(object.X_WO * p_O);
      return geometry::ConvexSolid::hull_of(vertices_W);
    }
  }
  return geometry::make_box(shape.size, object.X_WO);  // unreachable: every kind handled above
}

int find_object(const Scene& scene, const std::string& id) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace tabula::scene
