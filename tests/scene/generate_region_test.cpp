// scene::generate_scene with a PlacementRegion: every object where the region says, the square
// around the region's centre, a region without room named in the message; without a region the
// scenes of before (tests/cli/generate_region_cli_test.cpp pins those byte for byte).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "tabula/scene/generate.hpp"

namespace tabula::scene {
namespace {

PlacementRegion left_of(double x_max) {
  PlacementRegion region;
  region.contains = [x_max](double x, double, double radius) { return x + radius <= x_max; };
  region.centre = geometry::Vec2(0.55, 0.0);
  region.min = geometry::Vec2(0.35, -0.5);
  region.max = geometry::Vec2(x_max, 0.5);
  region.description = "left of the line";
  return region;
}

TEST(GenerateRegion, EveryObjectIsInsideTheRegion) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    GenerateOptions options;
    options.objects = 25;
    options.seed = seed;
    options.stack_probability = 0.3;
    options.region = left_of(0.75);
    const Scene scene = generate_scene(options);
    ASSERT_EQ(scene.objects.size(), 25u);
    for (const SceneObject& object : scene.objects) {
      EXPECT_LE(object.X_WO.translation().x(), 0.75) << object.id;
      EXPECT_GE(object.X_WO.translation().x(), 0.35) << object.id;
    }
    options.region.reset();  // the same seed without the region: other places
    EXPECT_NE(generate_scene(options).objects[0].X_WO.translation().x(),
              scene.objects[0].X_WO.translation().x());
  }
}

TEST(GenerateRegion, ARegionWithoutRoomIsNamed) {
  GenerateOptions options;
  options.objects = 3;
  options.region = left_of(0.75);
  options.region->contains = [](double, double, double) { return false; };
  try {
    (void)generate_scene(options);
    FAIL() << "no room expected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no room found for the next in 20000 tries left of the line"),
              std::string::npos)
        << e.what();
  }
  options.region->contains = nullptr;
  EXPECT_THROW((void)generate_scene(options), std::invalid_argument);
}

}  // namespace
}  // namespace tabula::scene
