// data/scenes/paper_fig1.json: the 7-object cluster of the paper's Fig. 1 (see
// data/scenes/README.md). The relations it is built for are checked by the predicates tests;
// here, the geometry they rest on: ids, sizes that fit the default gripper, 2–3 cm gaps.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "tabula/scene/scene_io.hpp"

namespace tabula::scene {
namespace {

const std::filesystem::path kFile = std::filesystem::path(TABULA_TEST_DATA_DIR) / ".." / ".." /
                                    "data" / "scenes" / "paper_fig1.json";
constexpr double kGraspableWidth = 0.10 - 2 * 0.005;  // default gripper
constexpr double kGapTolerance = 1e-9;

double narrow_side(const SceneObject& object) {
  return object.shape.kind == ShapeKind::Cylinder ? 2 * object.shape.radius
                                                  : object.shape.size.head<2>().minCoeff();
}

TEST(PaperFig1, SevenObjectsThatLoadUnchanged) {
  const Scene scene = read_scene_file(kFile);
  ASSERT_EQ(scene.objects.size(), 7u);
  EXPECT_TRUE(scene.notes.empty());
  int cylinders = 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    SCOPED_TRACE(object.id);
    EXPECT_EQ(object.id, "obj" + std::to_string(i));
    cylinders += object.shape.kind == ShapeKind::Cylinder ? 1 : 0;
    EXPECT_LE(narrow_side(object), kGraspableWidth);
    const geometry::ConvexSolid solid = solid_of(object);
    EXPECT_NEAR(solid.min_z(), scene.table.top_z(), kGapTolerance);  // nothing is stacked
    const double height = solid.max_z() - solid.min_z();
    EXPECT_GE(height, 0.04);
    EXPECT_LE(height, 0.15);
  }
  EXPECT_EQ(cylinders, 1);
  EXPECT_EQ(scene.gripper.preset, "default");
}

TEST(PaperFig1, NeighboursAreTwoToThreeCentimetresApart) {
  const Scene scene = read_scene_file(kFile);
  std::vector<geometry::ConvexSolid> solids;
  for (const SceneObject& object : scene.objects) solids.push_back(solid_of(object));
  for (std::size_t i = 0; i < solids.size(); ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < solids.size(); ++j) {
      if (j != i) nearest = std::min(nearest, geometry::distance(solids[i], solids[j]));
    }
    EXPECT_GE(nearest, 0.02 - kGapTolerance) << scene.objects[i].id;
    EXPECT_LE(nearest, 0.03 + kGapTolerance) << scene.objects[i].id;
  }
  // The pairs the relations rest on are exactly 2 cm apart.
  const auto gap = [&](const char* a, const char* b) {
    return geometry::distance(solids[find_object(scene, a)], solids[find_object(scene, b)]);
  };
  for (const auto& [a, b] : {std::pair{"obj0", "obj1"},
                             {"obj1", "obj2"},
                             {"obj0", "obj2"},
                             {"obj3", "obj6"},
                             {"obj5", "obj6"}}) {
    EXPECT_NEAR(gap(a, b), 0.02, 1e-9) << a << " " << b;
  }
  EXPECT_NEAR(gap("obj3", "obj4"), 0.03, 1e-3);  // the cylinder is a 32-sided prism
}

}  // namespace
}  // namespace tabula::scene
