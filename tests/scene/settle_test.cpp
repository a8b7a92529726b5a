// Physical validation on loading: snapping onto the table or a supporter within the contact
// tolerance, floating and sinking objects, interpenetration, objects off the table.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scene/scene_test_util.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::scene {
namespace {

using test::box;
using test::box_on_table;
using test::error_of;
using test::kTableTop;
using test::scene_text;
using Notes = std::vector<std::string>;

constexpr double kExact = 1e-12;

TEST(Settle, ExactContactNeedsNoSnap) {
  const Scene scene = parse_scene(scene_text(box_on_table("a", 0.7, 0.0)));
  EXPECT_TRUE(scene.notes.empty());
  EXPECT_EQ(scene.objects[0].X_WO.translation().z(), kTableTop + 0.03);
}

TEST(Settle, SinkingOneMillimetreIsSnappedUp) {
  const Scene scene = parse_scene(scene_text(box_on_table("a", 0.7, 0.0, 0.001)));
  EXPECT_EQ(scene.notes, Notes{"a: snapped 1.0 mm up onto the table"});
  EXPECT_NEAR(scene.objects[0].X_WO.translation().z(), kTableTop + 0.03, kExact);
  EXPECT_NEAR(solid_of(scene.objects[0]).min_z(), kTableTop, kExact);
  // Only z moves.
  EXPECT_EQ(scene.objects[0].X_WO.translation().x(), 0.7);
  EXPECT_EQ(scene.objects[0].X_WO.translation().y(), 0.0);
}

TEST(Settle, TinySnapsAreNotedAsLessThanATenth) {
  const Scene scene = parse_scene(scene_text(box_on_table("a", 0.7, 0.0, 0.00004)));
  EXPECT_EQ(scene.notes, Notes{"a: snapped <0.1 mm up onto the table"});
  EXPECT_NEAR(solid_of(scene.objects[0]).min_z(), kTableTop, kExact);
}

TEST(Settle, FloatingBelowTheToleranceIsSnappedDown) {
  const Scene scene = parse_scene(scene_text(box_on_table("a", 0.7, 0.0, -0.0008)));
  EXPECT_EQ(scene.notes, Notes{"a: snapped 0.8 mm down onto the table"});
  EXPECT_NEAR(solid_of(scene.objects[0]).min_z(), kTableTop, kExact);
}

TEST(Settle, SinkingThreeMillimetresIsAnError) {
  EXPECT_EQ(error_of(scene_text(box_on_table("a", 0.7, 0.0, 0.003))),
            R"(scene.json: objects[0] ("a"): sinks 3.0 mm into the table)");
  EXPECT_EQ(error_of(scene_text(box_on_table("a", 0.6, 0.0) + "," + box_on_table("b", 0.7, 0.2) +
                                "," + box_on_table("c", 0.8, 0.0, 0.004))),
            R"(scene.json: objects[2] ("c"): sinks 4.0 mm into the table)");
}

TEST(Settle, TheToleranceIsThePlanningContactTolerance) {
  const std::string objects = box_on_table("a", 0.7, 0.0, 0.003);
  const Scene scene =
      parse_scene(scene_text(objects, R"(, "planning": {"contact_tolerance": 0.005})"));
  EXPECT_EQ(scene.notes, Notes{"a: snapped 3.0 mm up onto the table"});
  EXPECT_EQ(error_of(scene_text(box_on_table("a", 0.7, 0.0, 0.0015),
                                R"(, "planning": {"contact_tolerance": 0.001})")),
            R"(scene.json: objects[0] ("a"): sinks 1.5 mm into the table)");
}

TEST(Settle, FloatingObjectIsAnError) {
  const std::string objects = box_on_table("a", 0.6, 0.0) + "," + box_on_table("b", 0.7, 0.2) +
                              "," + box_on_table("c", 0.8, 0.0) + "," +
                              box_on_table("cup", 0.9, -0.2, -0.005);
  EXPECT_EQ(error_of(scene_text(objects)),
            R"(scene.json: objects[3] ("cup"): floats 5.0 mm above its support)");
}

TEST(Settle, StackedObjectIsSnappedOntoItsSupporter) {
  // b (4 cm cube) on a (6 cm cube), 0.5 mm into it.
  const double a_top = kTableTop + 0.06;
  const std::string objects = box_on_table("a", 0.7, 0.0) + "," +
                              box("b", 0.7, 0.01, a_top + 0.02 - 0.0005, 0.04, 0.04, 0.04);
  const Scene scene = parse_scene(scene_text(objects));
  EXPECT_EQ(scene.notes, Notes{"b: snapped 0.5 mm up onto a"});
  EXPECT_NEAR(solid_of(scene.objects[1]).min_z(), a_top, kExact);
}

TEST(Settle, SupportersAreSnappedFirst) {
  // a sinks 1 mm into the table and b (listed first) 0.5 mm into a: a moves up 1 mm, then b
  // 1.5 mm. Notes are in the objects' order.
  const double a_top = kTableTop + 0.06 - 0.001;
  const std::string objects = box("b", 0.7, 0.0, a_top + 0.02 - 0.0005, 0.04, 0.04, 0.04) + "," +
                              box_on_table("a", 0.7, 0.0, 0.001);
  const Scene scene = parse_scene(scene_text(objects));
  EXPECT_EQ(scene.notes,
            (Notes{"b: snapped 1.5 mm up onto a", "a: snapped 1.0 mm up onto the table"}));
  EXPECT_NEAR(solid_of(scene.objects[0]).min_z(), kTableTop + 0.06, kExact);
}

TEST(Settle, ABridgeRestsOnTheHigherSupporter) {
  // A long box across a (6 cm high) and c (5 cm high) rests on a; it overlaps c's footprint too.
  const std::string objects =
      box_on_table("a", 0.7, 0.0) + "," + box("c", 0.8, 0.0, kTableTop + 0.025, 0.06, 0.06, 0.05) +
      "," + box("bridge", 0.75, 0.0, kTableTop + 0.06 + 0.02 + 0.001, 0.2, 0.04, 0.04);
  const Scene scene = parse_scene(scene_text(objects));
  EXPECT_EQ(scene.notes, Notes{"bridge: snapped 1.0 mm down onto a"});
}

TEST(Settle, StackedObjectFloatingOrSinkingIsAnError) {
  const double a_top = kTableTop + 0.06;
  EXPECT_EQ(error_of(scene_text(box_on_table("a", 0.7, 0.0) + "," +
                                box("b", 0.7, 0.0, a_top + 0.02 + 0.005, 0.04, 0.04, 0.04))),
            R"(scene.json: objects[1] ("b"): floats 5.0 mm above its support)");
  EXPECT_EQ(error_of(scene_text(box_on_table("a", 0.7, 0.0) + "," +
                                box("b", 0.7, 0.0, a_top + 0.02 - 0.004, 0.04, 0.04, 0.04))),
            R"(scene.json: objects[1] ("b"): sinks 4.0 mm into objects[0] ("a"))");
  // Beside a, not above it: 2 cm over the table with nothing under it.
  EXPECT_EQ(error_of(scene_text(box_on_table("a", 0.7, 0.0) + "," +
                                box("b", 0.8, 0.0, kTableTop + 0.02 + 0.02, 0.04, 0.04, 0.04))),
            R"(scene.json: objects[1] ("b"): floats 20.0 mm above its support)");
}

TEST(Settle, InterpenetrationDeeperThanTheToleranceIsAnError) {
  const std::string objects = box_on_table("z", 0.5, 0.3) + "," + box_on_table("a", 0.7, 0.0) +
                              "," + box_on_table("b", 0.7 + 0.06 - 0.0032, 0.0);
  EXPECT_EQ(error_of(scene_text(objects)),
            R"(scene.json: objects[1] ("a") and objects[2] ("b") interpenetrate by 3.2 mm)");
}

TEST(Settle, ContactAndShallowOverlapAreAccepted) {
  const std::string objects = box_on_table("a", 0.7, 0.0) + "," + box_on_table("b", 0.76, 0.0) +
                              "," + box_on_table("c", 0.7, 0.06 - 0.0015);
  const Scene scene = parse_scene(scene_text(objects));
  EXPECT_EQ(scene.objects.size(), 3u);
  EXPECT_TRUE(scene.notes.empty());
}

TEST(Settle, ObjectOffTheTableIsAnError) {
  const std::string objects = box_on_table("a", 0.6, 0.0) + "," + box_on_table("b", 0.7, 0.2) +
                              "," + box_on_table("c", 0.8, 0.0) + "," +
                              box_on_table("d", 0.9, -0.2) + "," + box_on_table("x", 1.3, 0.0);
  EXPECT_EQ(error_of(scene_text(objects)), R"(scene.json: objects[4] ("x"): off the table)");
  EXPECT_EQ(error_of(scene_text(box_on_table("y", 0.8, -0.52))),
            R"(scene.json: objects[0] ("y"): off the table)");
  // Overhanging the edge with the footprint's centre on the table is allowed.
  EXPECT_NO_THROW((void)parse_scene(scene_text(box_on_table("edge", 1.24, 0.0))));
}

TEST(Settle, RotatedObjectsRestOnTheirLowestPoint) {
  // A cube turned 45 degrees about x stands on an edge: its lowest point is half a diagonal down.
  const double half_diagonal = 0.03 * std::sqrt(2.0);
  const std::string tilted = R"({"id": "t", "shape": "box", "size": [0.06, 0.06, 0.06],
      "pose": {"xyz": [0.8, 0.0, )" +
                             test::number(kTableTop + half_diagonal - 0.001) +
                             R"(], "rpy": [0.7853981633974483, 0, 0.3]}})";
  const Scene scene = parse_scene(scene_text(tilted));
  EXPECT_EQ(scene.notes, Notes{"t: snapped 1.0 mm up onto the table"});
  EXPECT_NEAR(solid_of(scene.objects[0]).min_z(), kTableTop, kExact);
}

TEST(Settle, CylinderOnABox) {
  const std::string can = R"({"id": "can", "shape": "cylinder", "radius": 0.02, "height": 0.05,
      "pose": {"xyz": [0.7, 0.0, )" +
                          test::number(kTableTop + 0.06 + 0.025 + 0.0012) +
                          R"(], "rpy": [0, 0, 0]}})";
  const Scene scene = parse_scene(scene_text(box_on_table("a", 0.7, 0.0) + "," + can));
  EXPECT_EQ(scene.notes, Notes{"can: snapped 1.2 mm down onto a"});
}

}  // namespace
}  // namespace tabula::scene
