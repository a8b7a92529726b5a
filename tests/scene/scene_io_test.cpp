// Scene files: field validation with exact messages, unknown keys, invalid JSON, parameters.
#include "tabula/scene/scene_io.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "scene/scene_test_util.hpp"

namespace tabula::scene {
namespace {

using test::box;
using test::box_on_table;
using test::error_of;
using test::scene_text;
using ::testing::EndsWith;
using ::testing::StartsWith;

const std::string kCan =
    R"({"id": "can", "shape": "cylinder", "radius": 0.03, "height": 0.05,
        "pose": {"xyz": [0.9, 0.2, 0.765], "rpy": [0, 0, 0]}})";

std::string root_with(const std::string& members) {
  return R"({"format": "tabula-scene/1", )" + members + "}";
}

TEST(SceneIo, ParsesAMinimalScene) {
  const Scene scene = parse_scene(scene_text(box_on_table("a", 0.7, 0.0) + "," + kCan));
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.objects[0].id, "a");
  EXPECT_EQ(scene.objects[0].shape.kind, ShapeKind::Box);
  EXPECT_EQ(scene.objects[0].shape.size, geometry::Vec3(0.06, 0.06, 0.06));
  EXPECT_EQ(scene.objects[1].shape.kind, ShapeKind::Cylinder);
  EXPECT_EQ(scene.objects[1].shape.radius, 0.03);
  EXPECT_EQ(scene.objects[1].shape.height, 0.05);
  EXPECT_EQ(scene.objects[1].X_WO.translation(), geometry::Vec3(0.9, 0.2, 0.765));
  EXPECT_EQ(scene.table.top_z(), 0.74);
  EXPECT_EQ(scene.table.size, geometry::Vec2(0.9, 1.0));
  EXPECT_EQ(scene.robot.model, "wam");
  EXPECT_EQ(scene.robot.X_WB.translation(), geometry::Vec3(0.06, 0.0, 1.071));
  EXPECT_EQ(scene.gripper.preset, "default");
  EXPECT_EQ(scene.gripper.opening, 0.10);
  EXPECT_EQ(scene.planning.max_push, 0.6);
  EXPECT_TRUE(scene.notes.empty());
  EXPECT_EQ(find_object(scene, "can"), 1);
  EXPECT_EQ(find_object(scene, "a"), 0);
  EXPECT_EQ(find_object(scene, "b"), -1);
}

TEST(SceneIo, AcceptsNoObjects) { EXPECT_TRUE(parse_scene(scene_text("")).objects.empty()); }

TEST(SceneIo, RejectsABadFormat) {
  EXPECT_EQ(error_of(R"({"format": "tabula-scene/2"})"),
            R"(scene.json: format: expected "tabula-scene/1")");
  EXPECT_EQ(error_of(R"({"format": 1})"), R"(scene.json: format: expected "tabula-scene/1")");
  EXPECT_EQ(error_of(R"({"table": {}})"), "scene.json: format: missing");
  EXPECT_EQ(error_of("[1, 2]"), "scene.json: expected a JSON object");
}

TEST(SceneIo, NamesTheFileGivenInMessages) {
  try {
    (void)parse_scene("{}", "data/x.json");
    FAIL() << "no error";
  } catch (const SceneError& error) {
    EXPECT_STREQ(error.what(), "data/x.json: format: missing");
  }
}

TEST(SceneIo, RejectsMissingRequiredFields) {
  EXPECT_EQ(error_of(root_with(R"("objects": [], "robot": {})")),
            "scene.json: robot.model: missing");
  EXPECT_EQ(error_of(root_with(R"("objects": [])")), "scene.json: table: missing");
  EXPECT_EQ(error_of(root_with(R"("table": {"size": [1, 1]})")), "scene.json: table.pose: missing");
  EXPECT_EQ(error_of(root_with(R"("table": {"pose": {"xyz": [0, 0, 0]}})")),
            "scene.json: table.pose.rpy: missing");
  EXPECT_EQ(error_of(R"({"format": "tabula-scene/1",
    "table": {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0, 0, 0]}, "size": [0.9, 1.0]},
    "robot": {"model": "wam", "base": {"xyz": [0, 0, 1], "rpy": [0, 0, 0]}}})"),
            "scene.json: objects: missing");
  EXPECT_EQ(error_of(scene_text(R"({"id": "a", "shape": "box", "size": [1, 1, 1]})")),
            "scene.json: objects[0].pose: missing");
  EXPECT_EQ(error_of(scene_text(R"({"shape": "box"})")), "scene.json: objects[0].id: missing");
  EXPECT_EQ(error_of(scene_text(R"({"id": "a", "shape": "cylinder", "radius": 0.1,
                                    "pose": {"xyz": [0.8, 0, 0.8], "rpy": [0, 0, 0]}})")),
            "scene.json: objects[0].height: missing");
}

TEST(SceneIo, RejectsBadSizes) {
  const std::string good = box_on_table("a", 0.6, 0.0) + "," + box_on_table("b", 0.8, 0.0) + ",";
  const std::string pose = R"("pose": {"xyz": [1.0, 0.0, 0.77], "rpy": [0, 0, 0]})";
  for (const char* size : {"[0.06, -1, 0.06]", "[0.06, 0.06]", "[0.06, 0, 0.06]", "0.06",
                           R"([0.06, "a", 0.06])", "[0.06, 0.06, 0.06, 0.06]"}) {
    EXPECT_EQ(error_of(scene_text(good + R"({"id": "c", "shape": "box", "size": )" + size + ", " +
                                  pose + "}")),
              "scene.json: objects[2].size: expected 3 positive numbers")
        << size;
  }
  EXPECT_EQ(error_of(R"({"format": "tabula-scene/1", "table": {"size": [0.9, -1]}})"),
            "scene.json: table.size: expected 2 positive numbers");
  EXPECT_EQ(error_of(scene_text(R"({"id": "c", "shape": "cylinder", "radius": -0.03})")),
            "scene.json: objects[0].radius: expected a positive number");
}

TEST(SceneIo, RejectsBadPoses) {
  EXPECT_EQ(error_of(scene_text(R"({"id": "a", "shape": "box", "size": [1, 1, 1],
                                    "pose": {"xyz": [0.8, 0], "rpy": [0, 0, 0]}})")),
            "scene.json: objects[0].pose.xyz: expected 3 numbers");
  EXPECT_EQ(error_of(scene_text(R"({"id": "a", "shape": "box", "size": [1, 1, 1],
                                    "pose": {"xyz": [0.8, 0, 1], "rpy": [0, null, 0]}})")),
            "scene.json: objects[0].pose.rpy: expected 3 numbers");
  EXPECT_EQ(error_of(scene_text(R"({"id": "a", "shape": "box", "size": [1, 1, 1],
                                    "pose": [0.8, 0, 1]})")),
            "scene.json: objects[0].pose: expected an object");
  EXPECT_EQ(error_of(R"({"format": "tabula-scene/1",
    "table": {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0.1, 0, 0]}, "size": [0.9, 1.0]}})"),
            "scene.json: table.pose.rpy: expected roll and pitch 0");
}

TEST(SceneIo, RejectsDuplicateIds) {
  EXPECT_EQ(error_of(scene_text(box_on_table("a", 0.6, 0.0) + "," + kCan + "," +
                                box_on_table("can", 0.7, -0.2))),
            R"(scene.json: objects[2].id: duplicate id "can")");
  EXPECT_EQ(error_of(scene_text(kCan + "," + kCan)),
            R"(scene.json: objects[1].id: duplicate id "can")");
  EXPECT_EQ(error_of(scene_text(R"({"id": "", "shape": "box"})")),
            "scene.json: objects[0].id: expected a non-empty string");
}

TEST(SceneIo, RejectsUnknownShapes) {
  EXPECT_EQ(error_of(scene_text(R"({"id": "a", "shape": "sphere", "radius": 0.03})")),
            R"(scene.json: objects[0].shape: expected "box", "cylinder" or "convex")");
  EXPECT_EQ(error_of(scene_text(R"({"id": "a", "shape": 3})")),
            R"(scene.json: objects[0].shape: expected "box", "cylinder" or "convex")");
}

TEST(SceneIo, RejectsFieldsOfAnotherShape) {
  EXPECT_EQ(error_of(scene_text(R"({"id": "a", "shape": "box", "radius": 0.03})")),
            R"(scene.json: objects[0].radius: not a field of a "box")");
  EXPECT_EQ(error_of(scene_text(R"({"id": "a", "shape": "cylinder", "size": [1, 1, 1]})")),
            R"(scene.json: objects[0].size: not a field of a "cylinder")");
}

TEST(SceneIo, RejectsUnknownKeysEverywhere) {
  EXPECT_EQ(error_of(R"({"format": "tabula-scene/1", "objcts": []})"),
            "scene.json: objcts: unknown field");
  EXPECT_EQ(error_of(R"({"format": "tabula-scene/1", "table": {"sise": [1, 1]}})"),
            "scene.json: table.sise: unknown field");
  EXPECT_EQ(error_of(R"({"format": "tabula-scene/1",
    "table": {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0, 0, 0], "w": 1}, "size": [0.9, 1.0]}})"),
            "scene.json: table.pose.w: unknown field");
  EXPECT_EQ(error_of(scene_text(R"({"id": "a", "shape": "box", "colour": "red"})")),
            "scene.json: objects[0].colour: unknown field");
  EXPECT_EQ(error_of(scene_text("", R"(, "gripper": {"openin": 0.1})")),
            "scene.json: gripper.openin: unknown parameter");
  EXPECT_EQ(error_of(scene_text("", R"(, "planning": {"foo": 1})")),
            "scene.json: planning.foo: unknown parameter");
  EXPECT_EQ(error_of(R"({"format": "tabula-scene/1", "objects": [],
    "table": {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0, 0, 0]}, "size": [0.9, 1.0]},
    "robot": {"model": "wam", "bse": {}}})"),
            "scene.json: robot.bse: unknown field");
}

TEST(SceneIo, ReportsJsonSyntaxErrorsWithLineAndColumn) {
  const std::string text = "{\n  \"format\": \"tabula-scene/1\",\n    x\n}";
  const std::string error = error_of(text);
  EXPECT_THAT(error, StartsWith("scene.json: line 3, column 5: invalid JSON (syntax error"));
  EXPECT_THAT(error, EndsWith(")"));
  EXPECT_THAT(error_of("{\"format\": \"tabula-scene/1\",\n\n  \"table\": }"),
              StartsWith("scene.json: line 3, column 12: invalid JSON ("));
  EXPECT_THAT(error_of(""), StartsWith("scene.json: line 1, column 1: invalid JSON ("));
  EXPECT_EQ(error_of("[1e999]"), "scene.json: invalid JSON (number overflow parsing '1e999')");
}

TEST(SceneIo, ConvexObjectsNeedASolid) {
  const std::string flat = R"({"id": "p", "shape": "convex",
      "vertices": [[0, 0, 0], [0.05, 0, 0], [0, 0.05, 0], [0.05, 0.05, 0]],
      "pose": {"xyz": [0.8, 0, 0.74], "rpy": [0, 0, 0]}})";
  EXPECT_EQ(error_of(scene_text(flat)),
            "scene.json: objects[0].vertices: the points do not span a solid (all coplanar)");
  EXPECT_EQ(error_of(scene_text(R"({"id": "p", "shape": "convex", "vertices": [[0, 0, 0]]})")),
            "scene.json: objects[0].vertices: expected an array of at least 4 points");
  EXPECT_EQ(
      error_of(scene_text(
          R"({"id": "p", "shape": "convex", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1], [0, 0, 1]]})")),
      "scene.json: objects[0].vertices[2]: expected 3 numbers");
  // A tetrahedron with its base on the table.
  const Scene scene = parse_scene(scene_text(R"({"id": "p", "shape": "convex",
      "vertices": [[0, 0, 0], [0.05, 0, 0], [0, 0.05, 0], [0, 0, 0.05]],
      "pose": {"xyz": [0.8, 0, 0.74], "rpy": [0, 0, 0]}})"));
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].shape.vertices_O.size(), 4u);
  EXPECT_DOUBLE_EQ(solid_of(scene.objects[0]).max_z(), 0.79);
  EXPECT_TRUE(scene.notes.empty());
}

TEST(SceneIo, GripperPresetThenOverrides) {
  Scene scene = parse_scene(scene_text("", R"(, "gripper": {"preset": "original"})"));
  EXPECT_EQ(scene.gripper.preset, "original");
  EXPECT_EQ(scene.gripper.opening, 0.07);
  EXPECT_EQ(scene.gripper.finger_width, 0.03);
  // Overrides apply after the preset, whatever their order in the file.
  scene = parse_scene(scene_text("", R"(, "gripper": {"finger_width": 0.02, "preset": "original",
      "closed_opening": 0.01, "finger_depth": 0.05, "finger_length": 0.04, "palm_height": 0.06,
      "width_margin": 0})"));
  EXPECT_EQ(scene.gripper.preset, "original");
  EXPECT_EQ(scene.gripper.opening, 0.07);
  EXPECT_EQ(scene.gripper.finger_width, 0.02);
  EXPECT_EQ(scene.gripper.closed_opening, 0.01);
  EXPECT_EQ(scene.gripper.finger_depth, 0.05);
  EXPECT_EQ(scene.gripper.finger_length, 0.04);
  EXPECT_EQ(scene.gripper.palm_height, 0.06);
  EXPECT_EQ(scene.gripper.width_margin, 0.0);
  scene = parse_scene(scene_text("", R"(, "gripper": {"opening": 0.12})"));
  EXPECT_EQ(scene.gripper.preset, "default");
  EXPECT_EQ(scene.gripper.opening, 0.12);
}

TEST(SceneIo, RejectsBadGripperValues) {
  EXPECT_EQ(
      error_of(scene_text("", R"(, "gripper": {"preset": "x"})")),
      "scene.json: gripper.preset: unknown gripper preset 'x' (expected default or original)");
  EXPECT_EQ(error_of(scene_text("", R"(, "gripper": {"opening": 0})")),
            "scene.json: gripper.opening: expected a positive number");
  EXPECT_EQ(error_of(scene_text("", R"(, "gripper": {"opening": "wide"})")),
            "scene.json: gripper.opening: expected a positive number");
  EXPECT_EQ(error_of(scene_text("", R"(, "gripper": {"width_margin": -0.001})")),
            "scene.json: gripper.width_margin: expected a non-negative number");
  EXPECT_EQ(error_of(scene_text("", R"(, "gripper": {"closed_opening": 0.2})")),
            "scene.json: gripper.closed_opening: expected less than the opening");
  EXPECT_EQ(error_of(scene_text("", R"(, "gripper": "default")")),
            "scene.json: gripper: expected an object");
}

TEST(SceneIo, PlanningOverrides) {
  const Scene scene = parse_scene(scene_text("", R"(, "planning": {"contact_tolerance": 0.003,
      "grasp_clearance": 0.01, "grasp_depth": 0.02, "push_backoff": 0.04, "push_gap": 0.02,
      "push_tip_clearance": 0.01, "push_below_top": 0.04, "min_push": 0.01, "max_push": 0.5,
      "fixed_length_push": true, "cost_gain": 50, "safe_distance": 0.06})"));
  const PlanningParameters& p = scene.planning;
  EXPECT_EQ(p.contact_tolerance, 0.003);
  EXPECT_EQ(p.grasp_clearance, 0.01);
  EXPECT_EQ(p.grasp_depth, 0.02);
  EXPECT_EQ(p.push_backoff, 0.04);
  EXPECT_EQ(p.push_gap, 0.02);
  EXPECT_EQ(p.push_tip_clearance, 0.01);
  EXPECT_EQ(p.push_below_top, 0.04);
  EXPECT_EQ(p.min_push, 0.01);
  EXPECT_EQ(p.max_push, 0.5);
  EXPECT_TRUE(p.fixed_length_push);
  EXPECT_EQ(p.cost_gain, 50.0);
  EXPECT_EQ(p.safe_distance, 0.06);
}

TEST(SceneIo, RejectsBadPlanningValues) {
  EXPECT_EQ(error_of(scene_text("", R"(, "planning": {"max_push": -1})")),
            "scene.json: planning.max_push: expected a positive number");
  EXPECT_EQ(error_of(scene_text("", R"(, "planning": {"max_push": 0.01})")),
            "scene.json: planning.max_push: expected at least min_push");
  EXPECT_EQ(error_of(scene_text("", R"(, "planning": {"fixed_length_push": 1})")),
            "scene.json: planning.fixed_length_push: expected true or false");
  EXPECT_EQ(error_of(scene_text("", R"(, "planning": {"contact_tolerance": -0.002})")),
            "scene.json: planning.contact_tolerance: expected a non-negative number");
}

TEST(SceneIo, ReadsFiles) {
  const std::string path = ::testing::TempDir() + "/scene_io_test_scene.json";
  {
    std::ofstream out(path);
    out << scene_text(box_on_table("a", 0.7, 0.0, 0.001));
  }
  const Scene scene = read_scene_file(path);
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.notes, std::vector<std::string>{"a: snapped 1.0 mm up onto the table"});
  {
    std::ofstream out(path);
    out << "{}";
  }
  try {
    (void)read_scene_file(path);
    FAIL() << "no error";
  } catch (const SceneError& error) {
    EXPECT_EQ(std::string(error.what()), path + ": format: missing");
  }
  EXPECT_THROW((void)read_scene_file(path + ".missing"), SceneError);
}

}  // namespace
}  // namespace tabula::scene
